//! Runs the speed-against-error study and writes its CSV, Markdown and SVG files.
//!
//! ```text
//! cargo run --release -p phong-study --example study -- --out docs/study [--quick]
//! ```
//!
//! The same as `phong study --out DIR [--quick]`, without the CLI crate.

use std::path::PathBuf;
use std::process::ExitCode;

use phong_study::{StudyConfig, run, write_outputs};

fn main() -> ExitCode {
    let mut out = None;
    let mut quick = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--out" => out = args.next().map(PathBuf::from),
            "--quick" => quick = true,
            _ => {
                eprintln!("usage: study --out DIR [--quick]  (unknown argument {arg:?})");
                return ExitCode::from(2);
            }
        }
    }
    let Some(out) = out else {
        eprintln!("usage: study --out DIR [--quick]");
        return ExitCode::from(2);
    };
    let config = if quick {
        StudyConfig::quick()
    } else {
        StudyConfig::full()
    };
    eprintln!(
        "study: {} candidates, {}×{}, {} repeats",
        config.candidates().len(),
        config.width,
        config.height,
        config.repeats
    );
    let report = match run(&config, &mut |line| eprintln!("study: {line}")) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("study failed: {e}");
            return ExitCode::FAILURE;
        }
    };
    if let Err(e) = write_outputs(&report, &out) {
        eprintln!("writing {} failed: {e}", out.display());
        return ExitCode::FAILURE;
    }
    eprintln!("study: wrote {}", out.display());
    ExitCode::SUCCESS
}
