//! `phong`: see `phong --help` and `docs/cli.md`.

use std::process::ExitCode;

use clap::Parser;

/// Exit code of a bad input or a failed output.
const EXIT_ERROR: u8 = 1;
/// Exit code of a command line clap rejects (its convention).
const EXIT_USAGE: u8 = 2;
/// Exit code of `phong diff` and `phong check` when a threshold is exceeded (as `cmp`).
const EXIT_DIFFERENT: u8 = 1;
/// Exit code of `phong diff` and `phong check` for any other error (as `cmp`: trouble).
const EXIT_DIFF_TROUBLE: u8 = 2;
/// Exit code of an internal error (a bug): a panic caught at the top.
const EXIT_INTERNAL: u8 = 3;

fn main() -> ExitCode {
    // One line instead of a backtrace, should a bug ever panic.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".to_owned());
        eprintln!("error: internal error (a bug in phong, please report it): {msg}");
    }));
    let cli = match phong_cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(EXIT_USAGE)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let compares = matches!(
        cli.command,
        phong_cli::Command::Diff(_) | phong_cli::Command::Check(_)
    );
    match std::panic::catch_unwind(|| phong_cli::run(cli)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) if e.is::<phong_cli::ThresholdsExceeded>() => {
            eprintln!("{e}");
            ExitCode::from(EXIT_DIFFERENT)
        }
        Ok(Err(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(if compares {
                EXIT_DIFF_TROUBLE
            } else {
                EXIT_ERROR
            })
        }
        Err(_) => ExitCode::from(EXIT_INTERNAL),
    }
}
