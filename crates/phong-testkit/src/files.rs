//! Scratch folders and the kinds of file an output test looks at: what is in a
//! folder, named pipes with a reader on the other end, links that must stay links.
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
