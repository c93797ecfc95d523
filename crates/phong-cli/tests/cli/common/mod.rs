//! What the `phong` command's test binaries share: running the binary, its output as
//! text, and a fresh scratch folder per test.

#![allow(dead_code, reason = "each test binary uses a subset of the helpers")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `phong` binary with `args` and waits for it.
pub(crate) fn phong(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Bytes of standard output or error as text.
pub(crate) fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A path as an argument.
pub(crate) fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A fresh, empty scratch folder for one test's outputs, named after the test binary
/// (this module's path starts with it) so that binaries running at once never share one.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let binary = module_path!().split("::").next().unwrap_or("tests");
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("phong-{binary}-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
}
