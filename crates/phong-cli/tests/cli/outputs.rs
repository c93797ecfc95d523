//! Where the `phong` binary writes: standard output, named pipes, symbolic links,
//! replaced files. Each case has its own scratch folder; the machine's own devices are
//! never written (a named pipe takes the same path through the code as `/dev/null`).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use crate::common;
use common::{phong, s, text};
#[cfg(unix)]
use phong_testkit::is_fifo;
use phong_testkit::{is_symlink, mkfifo, pipe_reader, scratch_dir, sorted_names as names};

/// The 8-byte PNG signature.
const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
/// The last chunk of every PNG: length 0, `IEND`, its CRC.
const PNG_END: &[u8] = b"\0\0\0\0IEND\xae\x42\x60\x82";

fn scene() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/ok/sphere.json")
        .to_str()
        .expect("utf-8 path")
        .to_owned()
}

/// A fresh scratch folder for one test's outputs.
fn scratch(name: &str) -> PathBuf {
    scratch_dir(&Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("phong-cli-outputs-{name}")))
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
    let r = phong(&["render", &scene(), "-o", s(&file)]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let r = phong(&["render", &scene(), "-o", "-", "--stats"]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert_exactly_a_png(&r.stdout, 96, 64);
    assert_eq!(
        r.stdout,
        fs::read(&file).expect("the file"),
        "the same bytes as the file"
    );
    let err = text(&r.stderr);
    assert!(
        err.contains("triangles      332"),
        "--stats on stderr: {err}"
    );
    assert!(err.contains("wrote standard output (96x64"), "{err}");
    assert_eq!(names(&dir), ["a.png"], "no file named '-'");

    // The figures too.
    let r = phong(&[
        "shininess",
        "-o",
        "-",
        "--size",
        "24x24",
        "--exponents",
        "5,50",
        "-q",
    ]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(r.stdout.starts_with(PNG_SIGNATURE), "a PNG");
    assert!(r.stderr.is_empty(), "quiet: {}", text(&r.stderr));
}

#[test]
fn stats_json_goes_to_standard_output_alone() {
    let dir = scratch("stats-stdout");
    let png = dir.join("a.png");
    let r = phong(&[
        "render",
        &scene(),
        "-o",
        s(&png),
        "--stats-json",
        "-",
        "--stats",
    ]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).expect("stdout is JSON alone");
    assert_eq!(v["triangles"], 332, "triangles");
    assert!(
        text(&r.stderr).contains("triangles      332"),
        "--stats moved to stderr"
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
        let r = phong(&all);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {}", text(&r.stderr));
        assert!(
            text(&r.stderr).contains(needle),
            "{args:?}: {}",
            text(&r.stderr)
        );
        assert!(r.stdout.is_empty(), "{args:?}: nothing on stdout");
    }
    assert!(names(&dir).is_empty(), "nothing written");
    // The built-in scene needs its bunny beside the saved scene.
    let r = phong(&["render", "-o", s(&dir.join("b.png")), "--save-scene", "-"]);
    assert_eq!(r.status.code(), Some(1), "{}", text(&r.stderr));
    assert!(text(&r.stderr).contains("bunny.obj"), "{}", text(&r.stderr));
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
    let r = phong(&["render", &scene(), "-o", s(&pipe), "--size", "200x150"]);
    assert!(r.status.success(), "{}", text(&r.stderr));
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
    use std::os::unix::fs::symlink;
    let dir = scratch("link");
    fs::create_dir_all(dir.join("renders")).expect("folder");
    let target = dir.join("renders/today.png");
    fs::write(&target, b"old").expect("old target");
    let link = dir.join("latest.png");
    symlink("renders/today.png", &link).expect("link");
    let r = phong(&["render", &scene(), "-o", s(&link)]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(is_symlink(&link), "still a link");
    assert_exactly_a_png(&fs::read(&target).expect("target"), 96, 64);
    assert_eq!(names(&dir.join("renders")), ["today.png"], "no temporary");

    // A dangling link, for a figure: the target is created.
    let figure = dir.join("figure.png");
    symlink("renders/shininess.png", &figure).expect("link");
    let r = phong(&[
        "shininess",
        "-o",
        s(&figure),
        "--size",
        "24x24",
        "--exponents",
        "5",
    ]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    assert!(is_symlink(&figure), "still a link");
    let bytes = fs::read(dir.join("renders/shininess.png")).expect("target created");
    assert!(bytes.starts_with(PNG_SIGNATURE), "a PNG");
}

#[cfg(unix)]
#[test]
fn a_replaced_output_keeps_its_mode() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("mode");
    let out = dir.join("a.png");
    let json = dir.join("t.json");
    for p in [&out, &json] {
        fs::write(p, b"old").expect("old file");
        fs::set_permissions(p, fs::Permissions::from_mode(0o640)).expect("chmod");
    }
    let r = phong(&["render", &scene(), "-o", s(&out), "--stats-json", s(&json)]);
    assert!(r.status.success(), "{}", text(&r.stderr));
    for p in [&out, &json] {
        let mode = fs::metadata(p).expect("metadata").permissions().mode() & 0o777;
        assert_eq!(mode, 0o640, "{} keeps its mode", p.display());
    }
    assert_exactly_a_png(&fs::read(&out).expect("the PNG"), 96, 64);
}

#[cfg(unix)]
#[test]
fn a_read_only_folder_or_file_is_refused_before_rendering() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch("read-only");
    let ro = dir.join("ro");
    fs::create_dir_all(&ro).expect("folder");
    let kept = dir.join("kept.png");
    fs::write(&kept, b"old").expect("old file");
    fs::set_permissions(&kept, fs::Permissions::from_mode(0o444)).expect("chmod");
    let r = phong(&["render", &scene(), "-o", s(&kept)]);
    assert_eq!(r.status.code(), Some(1), "{}", text(&r.stderr));
    assert!(
        text(&r.stderr).contains("kept.png: cannot write the output: the file is read-only"),
        "{}",
        text(&r.stderr)
    );
    assert_eq!(fs::read(&kept).expect("kept"), b"old", "left as it was");

    fs::set_permissions(&ro, fs::Permissions::from_mode(0o555)).expect("chmod");
    let probe = ro.join("probe");
    let bypassed = fs::write(&probe, b"").is_ok();
    let _ = fs::remove_file(&probe);
    if bypassed {
        eprintln!("note: permissions are not enforced for this user (root); check skipped");
    } else {
        let out = ro.join("a.png");
        let r = phong(&["render", &scene(), "-o", s(&out)]);
        assert_eq!(r.status.code(), Some(1), "{}", text(&r.stderr));
        assert!(
            text(&r.stderr).contains(&format!(
                "{}: cannot write the output: permission denied",
                out.display()
            )),
            "{}",
            text(&r.stderr)
        );
        assert!(names(&ro).is_empty(), "nothing left in the folder");
    }
    fs::set_permissions(&ro, fs::Permissions::from_mode(0o755)).expect("chmod back");
}

#[test]
fn a_missing_folder_is_refused_before_rendering() {
    let dir = scratch("missing");
    let out = dir.join("no/such/folder/out.png");
    let r = phong(&["render", &scene(), "-o", s(&out)]);
    assert_eq!(r.status.code(), Some(1), "{}", text(&r.stderr));
    assert!(
        text(&r.stderr).contains(&format!(
            "{}: cannot write the output: folder {} does not exist",
            out.display(),
            dir.join("no/such/folder").display()
        )),
        "{}",
        text(&r.stderr)
    );
    assert!(names(&dir).is_empty(), "nothing created");
}
