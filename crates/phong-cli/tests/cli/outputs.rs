//! Where the `phong` binary writes: standard output, named pipes, symbolic links,
//! replaced files. Each case has its own scratch folder; the machine's own devices are
//! never written (a named pipe takes the same path through the code as `/dev/null`).

use std::fs;
#[cfg(unix)]
use std::os::unix::fs::symlink;
use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

use crate::common;
use common::{crate_file, fails_with, ok, s, text};
use phong_testkit::{assert_contains, is_symlink, mkfifo, pipe_reader, sorted_names as names};
#[cfg(unix)]
use phong_testkit::{in_read_only_folder, is_fifo, mode_of, old_file};

/// The 8-byte PNG signature.
const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
/// The last chunk of every PNG: length 0, `IEND`, its CRC.
const PNG_END: &[u8] = b"\0\0\0\0IEND\xae\x42\x60\x82";

fn scene() -> String {
    crate_file("tests/data/ok/sphere.json")
}

/// A fresh scratch folder for one test's outputs.
fn scratch(name: &str) -> PathBuf {
    common::scratch(&format!("outputs-{name}"))
}

/// Asserts that `bytes` are exactly one PNG (signature first, `IEND` last) that decodes
/// to a `w`×`h` image.
fn assert_exactly_a_png(bytes: &[u8], w: u32, h: u32) -> image::RgbImage {
    assert!(
        bytes.starts_with(PNG_SIGNATURE),
        "starts with the PNG signature"
    );
    assert!(
        bytes.ends_with(PNG_END),
        "ends with the IEND chunk: nothing after the PNG"
    );
    let img = image::load_from_memory_with_format(bytes, image::ImageFormat::Png)
        .expect("a valid PNG")
        .to_rgb8();
    assert_eq!(img.dimensions(), (w, h), "size");
    img
}

#[test]
fn dash_writes_exactly_the_png_to_standard_output_and_messages_to_standard_error() {
    let dir = scratch("stdout");
    let file = dir.join("a.png");
    ok(&["render", &scene(), "-o", s(&file)]);
    let r = ok(&["render", &scene(), "-o", "-", "--stats"]);
    assert_exactly_a_png(&r.stdout, 96, 64);
    assert_eq!(
        r.stdout,
        fs::read(&file).expect("the file"),
        "the same bytes as the file"
    );
    let err = text(&r.stderr);
    assert_contains(&err, "triangles      332", "--stats on stderr");
    assert_contains(&err, "wrote standard output (96x64", "the message");
    assert_eq!(names(&dir), ["a.png"], "no file named '-'");

    // The figures too.
    let r = ok(&[
        "shininess",
        "-o",
        "-",
        "--size",
        "24x24",
        "--exponents",
        "5,50",
        "-q",
    ]);
    assert!(r.stdout.starts_with(PNG_SIGNATURE), "a PNG");
    assert!(r.stderr.is_empty(), "quiet: {}", text(&r.stderr));
}

#[test]
fn stats_json_goes_to_standard_output_alone() {
    let dir = scratch("stats-stdout");
    let png = dir.join("a.png");
    let r = ok(&[
        "render",
        &scene(),
        "-o",
        s(&png),
        "--stats-json",
        "-",
        "--stats",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).expect("stdout is JSON alone");
    assert_eq!(v["triangles"], 332, "triangles");
    assert_contains(
        &text(&r.stderr),
        "triangles      332",
        "--stats moved to stderr",
    );
    assert_exactly_a_png(&fs::read(&png).expect("the PNG"), 96, 64);
}

#[test]
fn two_outputs_on_standard_output_are_refused() {
    let dir = scratch("stdout-twice");
    let scene_out = dir.join("s.json");
    for (args, needle) in [
        (
            vec!["-o", "-", "--stats-json", "-"],
            "standard output: given to both -o and --stats-json; only one output can be `-`",
        ),
        (
            vec!["-o", "-", "--save-scene", "-"],
            "standard output: given to both -o and --save-scene",
        ),
        (
            vec![
                "-o",
                s(&scene_out),
                "--stats-json",
                "-",
                "--save-scene",
                "-",
            ],
            "given to both --stats-json and --save-scene",
        ),
    ] {
        let scene = scene();
        let mut all = vec!["render", scene.as_str()];
        all.extend(&args);
        let r = fails_with(&all, 1, &[needle]);
        assert!(r.stdout.is_empty(), "{args:?}: nothing on stdout");
    }
    assert!(names(&dir).is_empty(), "nothing written");
    // The built-in scene needs its bunny beside the saved scene.
    let b = dir.join("b.png");
    fails_with(
        &["render", "-o", s(&b), "--save-scene", "-"],
        1,
        &["bunny.obj"],
    );
    assert!(names(&dir).is_empty(), "nothing written");
}

#[cfg(unix)]
#[test]
fn dash_is_refused_on_a_terminal() {
    // `script` runs the command on a pseudo-terminal; skipped where it is missing.
    let dir = scratch("terminal");
    let cmd = format!(
        "'{}' render '{}' -o - --size 8x8",
        env!("CARGO_BIN_EXE_phong"),
        scene()
    );
    let typescript = dir.join("typescript");
    let Ok(r) = Command::new("script")
        .args(["-q", "-e", "-c", &cmd, s(&typescript)])
        .output()
    else {
        eprintln!("note: `script` not available; terminal case skipped");
        return;
    };
    let shown = text(&r.stdout);
    if !r.status.success() && shown.is_empty() {
        eprintln!("note: `script` could not run here: {}", text(&r.stderr));
        return;
    }
    assert_eq!(r.status.code(), Some(1), "refused: {shown}");
    assert!(
        shown.contains("error: standard output: is a terminal"),
        "{shown}"
    );
    assert!(!shown.contains("PNG"), "no PNG on the terminal: {shown}");
}

#[cfg(unix)]
#[test]
fn a_named_pipe_receives_the_whole_png() {
    let dir = scratch("fifo");
    let pipe = dir.join("png.fifo");
    if !mkfifo(&pipe) {
        return;
    }
    let rx = pipe_reader(&pipe);
    ok(&["render", &scene(), "-o", s(&pipe), "--size", "200x150"]);
    assert!(is_fifo(&pipe), "the pipe is still a pipe");
    let bytes = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("the reader got everything");
    assert_exactly_a_png(&bytes, 200, 150);
    assert_eq!(names(&dir), ["png.fifo"], "nothing created beside the pipe");
}

#[cfg(unix)]
#[test]
fn a_symlinked_output_stays_a_link_and_its_target_gets_the_image() {
    let dir = scratch("link");
    fs::create_dir_all(dir.join("renders")).expect("folder");
    let target = dir.join("renders/today.png");
    fs::write(&target, b"old").expect("old target");
    let link = dir.join("latest.png");
    symlink("renders/today.png", &link).expect("link");
    ok(&["render", &scene(), "-o", s(&link)]);
    assert!(is_symlink(&link), "still a link");
    assert_exactly_a_png(&fs::read(&target).expect("target"), 96, 64);
    assert_eq!(names(&dir.join("renders")), ["today.png"], "no temporary");

    // A dangling link, for a figure: the target is created.
    let figure = dir.join("figure.png");
    symlink("renders/shininess.png", &figure).expect("link");
    ok(&[
        "shininess",
        "-o",
        s(&figure),
        "--size",
        "24x24",
        "--exponents",
        "5",
    ]);
    assert!(is_symlink(&figure), "still a link");
    let bytes = fs::read(dir.join("renders/shininess.png")).expect("target created");
    assert!(bytes.starts_with(PNG_SIGNATURE), "a PNG");
}

#[cfg(unix)]
#[test]
fn a_replaced_output_keeps_its_mode() {
    let dir = scratch("mode");
    let out = dir.join("a.png");
    let json = dir.join("t.json");
    for p in [&out, &json] {
        old_file(p, 0o640);
    }
    ok(&["render", &scene(), "-o", s(&out), "--stats-json", s(&json)]);
    for p in [&out, &json] {
        assert_eq!(mode_of(p), 0o640, "{} keeps its mode", p.display());
    }
    assert_exactly_a_png(&fs::read(&out).expect("the PNG"), 96, 64);
}

#[cfg(unix)]
#[test]
fn a_read_only_folder_or_file_is_refused_before_rendering() {
    let dir = scratch("read-only");
    let ro = dir.join("ro");
    fs::create_dir_all(&ro).expect("folder");
    let kept = dir.join("kept.png");
    old_file(&kept, 0o444);
    fails_with(
        &["render", &scene(), "-o", s(&kept)],
        1,
        &["kept.png: cannot write the output: the file is read-only"],
    );
    assert_eq!(fs::read(&kept).expect("kept"), b"old", "left as it was");

    in_read_only_folder(&ro, || {
        let out = ro.join("a.png");
        let denied = format!(
            "{}: cannot write the output: permission denied",
            out.display()
        );
        fails_with(&["render", &scene(), "-o", s(&out)], 1, &[&denied]);
        assert!(names(&ro).is_empty(), "nothing left in the folder");
    });
}

#[test]
fn a_missing_folder_is_refused_before_rendering() {
    let dir = scratch("missing");
    let out = dir.join("no/such/folder/out.png");
    let missing = format!(
        "{}: cannot write the output: folder {} does not exist",
        out.display(),
        dir.join("no/such/folder").display()
    );
    fails_with(&["render", &scene(), "-o", s(&out)], 1, &[&missing]);
    assert!(names(&dir).is_empty(), "nothing created");
}
