//! Scratch folders and the kinds of file an output test looks at: what is in a
//! folder, named pipes with a reader on the other end, links that must stay links,
//! files and folders with given permissions.
//! The tests of `phong-output` and of the `phong` command share them.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::thread;

/// A fresh, empty folder at `d`: whatever a previous run left there (read-only
/// folders included) is removed first.
///
/// # Panics
/// If the folder cannot be removed or made.
pub fn scratch_dir(d: &Path) -> PathBuf {
    if d.exists() {
        make_writable(d);
        fs::remove_dir_all(d).expect("old scratch folder removed");
    }
    fs::create_dir_all(d).expect("scratch folder");
    d.to_path_buf()
}

/// Gives `d` and every folder under it its owner's write permission back.
fn make_writable(d: &Path) {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        for entry in folders(d) {
            let _ = fs::set_permissions(&entry, fs::Permissions::from_mode(0o755));
        }
    }
    #[cfg(not(unix))]
    let _ = d;
}

/// `d` and the folders under it (links are not followed).
fn folders(d: &Path) -> Vec<PathBuf> {
    let mut out = vec![d.to_path_buf()];
    if let Ok(entries) = fs::read_dir(d) {
        for e in entries.flatten() {
            if e.file_type().is_ok_and(|t| t.is_dir()) {
                out.extend(folders(&e.path()));
            }
        }
    }
    out
}

/// The names in folder `d`, sorted.
///
/// # Panics
/// If the folder cannot be listed.
pub fn sorted_names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(d)
        .expect("list the folder")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    v.sort();
    v
}

/// Makes a named pipe at `p` with the `mkfifo` tool; `false` (and a note) if the tool
/// is missing, so that the caller can skip its case.
///
/// # Panics
/// If `mkfifo` runs and fails.
pub fn mkfifo(p: &Path) -> bool {
    match std::process::Command::new("mkfifo").arg(p).status() {
        Ok(s) => {
            assert!(s.success(), "mkfifo {} failed", p.display());
            true
        }
        Err(e) => {
            eprintln!("note: mkfifo not available ({e}); named-pipe case skipped");
            false
        }
    }
}

/// Whether `p` itself (not what it points to) is a named pipe.
#[cfg(unix)]
pub fn is_fifo(p: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_fifo())
}

/// Whether `p` itself is a symbolic link.
pub fn is_symlink(p: &Path) -> bool {
    fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_symlink())
}

/// Reads everything from the named pipe at `p` on a thread; the receiver gets the
/// bytes once the writer closes it.
///
/// # Panics
/// On the thread, if the pipe cannot be opened or read.
pub fn pipe_reader(p: &Path) -> mpsc::Receiver<Vec<u8>> {
    let (tx, rx) = mpsc::channel();
    let p = p.to_path_buf();
    thread::spawn(move || {
        let mut bytes = Vec::new();
        fs::File::open(&p)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .expect("the reader reads the pipe");
        let _ = tx.send(bytes);
    });
    rx
}

/// Gives `p` (a file or a folder) the permission bits `mode`.
///
/// # Panics
/// If the permissions cannot be set.
#[cfg(unix)]
pub fn set_mode(p: &Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(p, fs::Permissions::from_mode(mode)).expect("chmod");
}

/// The permission bits of `p` (set-id and sticky bits included).
///
/// # Panics
/// If `p` cannot be looked at.
#[cfg(unix)]
pub fn mode_of(p: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    fs::metadata(p).expect("metadata").permissions().mode() & 0o7777
}

/// Writes `old` into a file at `p` and gives it the permission bits `mode`: a file
/// that an output test expects to be replaced, or to be left as it was.
///
/// # Panics
/// If the file cannot be written or its permissions set.
#[cfg(unix)]
pub fn old_file(p: &Path, mode: u32) {
    fs::write(p, b"old").expect("old file");
    set_mode(p, mode);
}

/// Makes the folder `ro` read-only (0o555), runs `check` unless this process ignores
/// file permissions (root, in CI: it can still create a file there; a note says the
/// check is skipped), then makes the folder writable again (0o755).
///
/// # Panics
/// If the permissions cannot be set, or where `check` panics.
#[cfg(unix)]
pub fn in_read_only_folder(ro: &Path, check: impl FnOnce()) {
    set_mode(ro, 0o555);
    let probe = ro.join(".can-i-write");
    let bypassed = fs::write(&probe, b"").is_ok();
    let _ = fs::remove_file(&probe);
    if bypassed {
        eprintln!("note: permissions are not enforced for this user (root); check skipped");
    } else {
        check();
    }
    set_mode(ro, 0o755);
}

/// The project's shared folder (test data, the llvmpipe harness' scenes):
/// `PHONG_SHARED_DIR` when it is set, else `../shared` beside the workspace.
/// `None` when that folder is absent.
///
/// The variable is for test runs from a copy of the workspace (cargo-mutants
/// builds one in a scratch folder, where nothing is beside it); `.ci/run`
/// sets it.
pub fn shared_dir() -> Option<PathBuf> {
    let p = std::env::var_os("PHONG_SHARED_DIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared"),
        PathBuf::from,
    );
    p.is_dir().then_some(p)
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn a_read_only_folder_is_read_only_during_the_check_and_writable_after_it() {
        let d = scratch_dir(
            &std::env::temp_dir().join(format!("phong-testkit-ro-{}", std::process::id())),
        );
        old_file(&d.join("kept"), 0o444);
        assert_eq!(mode_of(&d.join("kept")), 0o444, "the old file's mode");
        in_read_only_folder(&d, || assert_eq!(mode_of(&d), 0o555, "during the check"));
        assert_eq!(mode_of(&d), 0o755, "after the check");
        assert_eq!(sorted_names(&d), ["kept"], "the probe is gone");
        fs::remove_dir_all(&d).expect("clean up");
    }

    /// CI always has the shared folder (`.ci/run` names it by absolute path),
    /// so there a missing one is a failure; where it is found, it holds the
    /// test data the crates' tests read.
    #[test]
    fn shared_dir_is_found_in_ci_and_holds_the_data() {
        let in_ci = std::env::var("CI").is_ok_and(|v| v == "true" || v == "1");
        match shared_dir() {
            Some(d) => assert!(d.join("data").is_dir(), "{} has no data/", d.display()),
            None => assert!(!in_ci, "no shared folder, and CI always has it"),
        }
    }
}
