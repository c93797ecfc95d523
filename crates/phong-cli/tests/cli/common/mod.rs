//! What the `phong` command's test binaries share: running the binary and checking how
//! it ended, its output as text, this crate's files as arguments, PNG files, and a
//! fresh scratch folder per test.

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

/// Runs `phong` with `args` and asserts that it succeeded (standard error in the message).
#[track_caller]
pub(crate) fn ok(args: &[&str]) -> Output {
    let out = phong(args);
    assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
    out
}

/// Runs `phong` with `args` and asserts that it exits with `code`, without a panic, and
/// that standard error holds every one of `needles`.
#[track_caller]
pub(crate) fn fails_with(args: &[&str], code: i32, needles: &[&str]) -> Output {
    let out = phong(args);
    let err = text(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(code),
        "exit code of {args:?}; stderr: {err}"
    );
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {n:?} missing from: {err}");
    }
    out
}

/// Bytes of standard output or error as text.
pub(crate) fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A path as an argument.
pub(crate) fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// The file at `rel` in this crate (`scenes/bunny.obj`, `tests/data/…`) as an argument.
pub(crate) fn crate_file(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(rel)
        .display()
        .to_string()
}

/// The PNG at `path`, as RGB.
#[track_caller]
pub(crate) fn png(path: &Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
}

/// A fresh, empty scratch folder for one test's outputs, named after the test binary
/// (this module's path starts with it) so that binaries running at once never share one.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let binary = module_path!().split("::").next().unwrap_or("tests");
    phong_testkit::scratch_dir(
        &Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("phong-{binary}-{name}")),
    )
}
