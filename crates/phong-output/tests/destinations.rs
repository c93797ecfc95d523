//! Every kind of destination, each in its own scratch folder: regular files, links,
//! named pipes, refusals. The machine's own devices are never written: a named pipe
//! takes the same path through the code as `/dev/null`.

use std::fs;
#[cfg(unix)]
use std::os::unix::fs::symlink;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::thread;
use std::time::Duration;

use phong_output::{Destination, Reason, Target, check_one_stdout, check_stdout, write};
#[cfg(unix)]
use phong_testkit::{in_read_only_folder, is_fifo, mode_of, old_file};
use phong_testkit::{is_symlink, mkfifo, pipe_reader, scratch_dir, sorted_names as names};
use proptest::prelude::*;

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    scratch_dir(&Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("phong-output-{name}")))
}

fn dest(p: &Path) -> Destination {
    Destination::file(p)
}

#[test]
fn a_new_file_is_written_whole_and_no_temporary_is_left() {
    let d = scratch("new");
    let p = d.join("a.png");
    dest(&p)
        .check_writable()
        .expect("a new file may be written");
    assert!(names(&d).is_empty(), "the check leaves nothing behind");
    assert_eq!(
        dest(&p).target().expect("resolved"),
        Target::Replace(p.clone()),
        "a new path is replaced whole"
    );
    write(&dest(&p), b"first").expect("written");
    write(&dest(&p), b"second").expect("replaced");
    assert_eq!(fs::read(&p).expect("read back"), b"second", "content");
    assert_eq!(names(&d), ["a.png"], "no temporary left");
}

#[cfg(unix)]
#[test]
fn a_replaced_file_keeps_its_mode() {
    let d = scratch("mode");
    for mode in [0o640, 0o755, 0o600, 0o664] {
        let p = d.join(format!("m{mode:o}.txt"));
        old_file(&p, mode);
        write(&dest(&p), b"new").expect("replaced");
        let m = mode_of(&p);
        assert_eq!(m, mode, "mode {mode:o} kept, got {m:o}");
        assert_eq!(fs::read(&p).expect("read back"), b"new", "content");
    }
}

#[cfg(unix)]
#[test]
fn a_symlink_is_followed_and_stays_a_link() {
    let d = scratch("link");
    let target = d.join("target.png");
    let link = d.join("link.png");
    fs::write(&target, b"old").expect("target");
    symlink("target.png", &link).expect("link");
    dest(&link).check_writable().expect("a link to a file");
    assert_eq!(
        dest(&link).target().expect("resolved"),
        Target::Replace(d.join("target.png")),
        "the link's target is replaced"
    );
    write(&dest(&link), b"new bytes").expect("written through the link");
    assert!(is_symlink(&link), "the link is still a link");
    assert_eq!(
        fs::read_link(&link).expect("link"),
        Path::new("target.png"),
        "pointing where it did"
    );
    assert_eq!(fs::read(&target).expect("target"), b"new bytes", "target");
    assert_eq!(names(&d), ["link.png", "target.png"], "no temporary left");
}

#[cfg(unix)]
#[test]
fn a_chain_of_relative_and_absolute_links_is_followed_to_its_end() {
    let d = scratch("chain");
    fs::create_dir_all(d.join("sub")).expect("sub");
    fs::create_dir_all(d.join("real")).expect("real");
    let end = d.join("real/c.png");
    fs::write(&end, b"old").expect("end");
    // a.png → sub/b.png (relative) → <abs>/real/c.png (absolute)
    symlink(&end, d.join("sub/b.png")).expect("b");
    symlink("sub/b.png", d.join("a.png")).expect("a");
    write(&dest(&d.join("a.png")), b"through two links").expect("written");
    assert_eq!(fs::read(&end).expect("end"), b"through two links", "end");
    for l in ["a.png", "sub/b.png"] {
        assert!(is_symlink(&d.join(l)), "{l} is still a link");
    }
    assert_eq!(
        names(&d.join("real")),
        ["c.png"],
        "temporary beside the end"
    );
    assert_eq!(
        names(&d.join("sub")),
        ["b.png"],
        "nothing beside the middle link"
    );
}

#[cfg(unix)]
#[test]
fn a_dangling_link_creates_its_target() {
    let d = scratch("dangling");
    fs::create_dir_all(d.join("out")).expect("out");
    let link = d.join("latest.png");
    symlink("out/today.png", &link).expect("link");
    dest(&link).check_writable().expect("a dangling link");
    write(&dest(&link), b"new").expect("written");
    assert!(is_symlink(&link), "still a link");
    assert_eq!(
        fs::read(d.join("out/today.png")).expect("target"),
        b"new",
        "target"
    );

    // A dangling link into a folder that does not exist names the link and the folder.
    let lost = d.join("lost.png");
    symlink("nowhere/x.png", &lost).expect("link");
    let e = dest(&lost).check_writable().expect_err("missing folder");
    assert!(matches!(e.reason, Reason::MissingFolder(_)), "{e}");
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("{} (a link to ", lost.display())) && msg.contains("nowhere"),
        "{msg}"
    );
}

#[cfg(unix)]
#[test]
fn a_loop_of_links_is_refused() {
    let d = scratch("loop");
    symlink("b", d.join("a")).expect("a");
    symlink("a", d.join("b")).expect("b");
    let e = write(&dest(&d.join("a")), b"x").expect_err("a loop");
    assert!(
        e.to_string().contains("too many levels of symbolic links"),
        "{e}"
    );
    assert_eq!(names(&d), ["a", "b"], "nothing created");
}

/// Runs `f` on a thread and fails (rather than hangs) if it blocks.
fn within<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(20))
        .unwrap_or_else(|_| panic!("{what} blocked"))
}

/// A fresh scratch folder `name` with a named pipe in it, `pipe`: the folder and the
/// pipe, or `None` where no pipe can be made (the caller skips its case).
#[cfg(unix)]
fn scratch_with_pipe(name: &str) -> Option<(PathBuf, PathBuf)> {
    let d = scratch(name);
    let p = d.join("pipe");
    mkfifo(&p).then_some((d, p))
}

/// Writes `bytes` to the pipe at `p` (through `via`) with a reader on the other end and
/// returns what the reader got.
#[cfg(unix)]
fn through_pipe(p: &Path, via: &Path, bytes: &[u8]) -> Vec<u8> {
    let rx = pipe_reader(p);
    let (via, owned) = (via.to_path_buf(), bytes.to_vec());
    within("writing to the pipe", move || {
        write(&Destination::file(via), &owned)
    })
    .expect("written to the pipe");
    // If the pipe had been replaced, the reader would wait for ever: do not wait for it.
    assert!(is_fifo(p), "the pipe is still a pipe");
    rx.recv_timeout(Duration::from_secs(20))
        .expect("the reader finished")
}

#[cfg(unix)]
#[test]
fn a_named_pipe_receives_the_whole_output() {
    let Some((d, p)) = scratch_with_pipe("fifo") else {
        return;
    };
    assert_eq!(
        dest(&p).target().expect("resolved"),
        Target::Stream(p.clone()),
        "a pipe is written directly"
    );
    // Opening the pipe would block without a reader: the check must not open it.
    let q = p.clone();
    within("checking the pipe", move || dest(&q).check_writable()).expect("a pipe is writable");
    assert_eq!(names(&d), ["pipe"], "nothing created beside the pipe");
    // Bigger than a pipe's buffer (64 KiB), so the writer waits on the reader.
    let bytes: Vec<u8> = (0..300_000_u32).map(|i| (i * 7 % 251) as u8).collect();
    assert_eq!(through_pipe(&p, &p, &bytes), bytes, "every byte arrives");
    assert_eq!(names(&d), ["pipe"], "nothing created beside the pipe");
}

#[cfg(unix)]
#[test]
fn a_link_to_a_named_pipe_is_written_through() {
    let Some((d, p)) = scratch_with_pipe("fifo-link") else {
        return;
    };
    let link = d.join("out.png");
    symlink("pipe", &link).expect("link");
    assert_eq!(
        through_pipe(&p, &link, b"via a link"),
        b"via a link",
        "bytes"
    );
    assert!(is_symlink(&link), "the link is still a link");
    assert_eq!(names(&d), ["out.png", "pipe"], "nothing created");
}

#[cfg(unix)]
#[test]
fn a_read_only_folder_is_refused_and_its_file_left_as_it_was() {
    let d = scratch("read-only-folder");
    let ro = d.join("ro");
    fs::create_dir_all(&ro).expect("folder");
    let p = ro.join("a.png");
    fs::write(&p, b"old").expect("old file");
    in_read_only_folder(&ro, || {
        let e = dest(&p).check_writable().expect_err("read-only folder");
        assert_eq!(
            e.to_string(),
            format!(
                "{}: cannot write the output: permission denied",
                p.display()
            ),
            "message"
        );
        let e = write(&dest(&p), b"new").expect_err("read-only folder");
        assert!(e.to_string().ends_with("permission denied"), "{e}");
        assert_eq!(fs::read(&p).expect("old file"), b"old", "left as it was");
        assert_eq!(names(&ro), ["a.png"], "nothing left behind");
    });
}

#[cfg(unix)]
#[test]
fn a_read_only_file_is_refused_even_for_root() {
    let d = scratch("read-only-file");
    let p = d.join("keep.png");
    old_file(&p, 0o444);
    let e = dest(&p).check_writable().expect_err("read-only file");
    assert!(matches!(e.reason, Reason::ReadOnly), "{e}");
    assert!(e.to_string().ends_with("the file is read-only"), "{e}");
    write(&dest(&p), b"new").expect_err("read-only file");
    assert_eq!(fs::read(&p).expect("old file"), b"old", "left as it was");
    assert_eq!(names(&d), ["keep.png"], "nothing left behind");
}

#[test]
fn missing_folders_directories_and_empty_paths_are_refused() {
    let d = scratch("refuse");
    let missing = d.join("no/such/dir/a.png");
    let e = dest(&missing).check_writable().expect_err("missing folder");
    assert_eq!(
        e.to_string(),
        format!(
            "{}: cannot write the output: folder {} does not exist",
            missing.display(),
            d.join("no/such/dir").display()
        ),
        "message"
    );
    let e = write(&dest(&missing), b"x").expect_err("missing folder");
    assert!(e.to_string().contains("does not exist"), "{e}");
    let e = dest(&d).check_writable().expect_err("a directory");
    assert!(
        e.to_string()
            .ends_with("is a directory; give a file name such as out.png"),
        "{e}"
    );
    let e = write(&Destination::file(""), b"x").expect_err("empty");
    assert_eq!(e.to_string(), "empty output path", "empty");
    assert!(names(&d).is_empty(), "nothing created");
}

#[test]
fn dash_is_standard_output_and_only_once() {
    assert_eq!(Destination::parse("-"), Destination::Stdout, "-");
    assert_eq!(
        Destination::parse("./-"),
        Destination::file("./-"),
        "./- is a file"
    );
    assert_eq!(
        Destination::file("-"),
        Destination::Path("-".into()),
        "file(-)"
    );
    let from_os: Destination = std::ffi::OsString::from("-").into();
    assert!(from_os.is_stdout(), "From<OsString> parses too");
    assert_eq!(
        Destination::Stdout.target().expect("resolved"),
        Target::Stdout,
        "target"
    );
    assert!(check_stdout(false).is_ok(), "a pipe or a file is fine");
    let e = check_stdout(true).expect_err("a terminal");
    assert!(matches!(e.reason, Reason::StdoutIsTerminal), "{e}");
    let (a, b, c) = (
        Destination::Stdout,
        Destination::file("t.json"),
        Destination::Stdout,
    );
    assert!(
        check_one_stdout(&[("-o", &a), ("--stats-json", &b)]).is_ok(),
        "one"
    );
    let e = check_one_stdout(&[("-o", &a), ("--stats-json", &b), ("--save-scene", &c)])
        .expect_err("two");
    assert_eq!(
        e.to_string(),
        "standard output: given to both -o and --save-scene; only one output can be `-`",
        "message"
    );
}

/// The kinds of destination a byte string is written through in the property test.
#[derive(Clone, Copy, Debug)]
enum Kind {
    New,
    Replaced,
    Link,
    Dangling,
    Pipe,
}

fn kinds() -> impl Strategy<Value = Kind> {
    prop_oneof![
        Just(Kind::New),
        Just(Kind::Replaced),
        Just(Kind::Link),
        Just(Kind::Dangling),
        Just(Kind::Pipe),
    ]
}

/// Writes `bytes` through a fresh destination of `kind` in `d`; what arrived.
#[cfg(unix)]
fn round_trip(d: &Path, kind: Kind, bytes: &[u8]) -> Option<Vec<u8>> {
    let _ = fs::remove_dir_all(d);
    fs::create_dir_all(d).expect("folder");
    let p = d.join("out");
    let got = match kind {
        Kind::New => {
            write(&dest(&p), bytes).expect("written");
            fs::read(&p).expect("read back")
        }
        Kind::Replaced => {
            fs::write(&p, b"an older and longer content than some").expect("old");
            write(&dest(&p), bytes).expect("written");
            fs::read(&p).expect("read back")
        }
        Kind::Link | Kind::Dangling => {
            if let Kind::Link = kind {
                fs::write(&p, b"old").expect("old");
            }
            symlink("out", d.join("link")).expect("link");
            write(&dest(&d.join("link")), bytes).expect("written");
            assert!(is_symlink(&d.join("link")), "still a link");
            fs::read(&p).expect("read back")
        }
        Kind::Pipe => {
            if !mkfifo(&p) {
                return None;
            }
            through_pipe(&p, &p, bytes)
        }
    };
    let expected = if let Kind::Link | Kind::Dangling = kind {
        vec!["link".to_owned(), "out".to_owned()]
    } else {
        vec!["out".to_owned()]
    };
    assert_eq!(names(d), expected, "no temporary left");
    Some(got)
}

#[cfg(unix)]
proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn any_bytes_arrive_unchanged_through_every_kind_of_destination(
        bytes in proptest::collection::vec(any::<u8>(), 0..70_000),
        kind in kinds(),
    ) {
        let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
            "phong-output-prop-{}",
            std::process::id()
        ));
        if let Some(got) = round_trip(&d, kind, &bytes) {
            prop_assert_eq!(got, bytes, "{:?}", kind);
        }
        let _ = fs::remove_dir_all(&d);
    }
}
