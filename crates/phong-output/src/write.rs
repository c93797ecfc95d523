//! [`write()`]: the one routine that writes an output.

use std::fs;
use std::io::{self, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

use crate::target::{Resolved, folder_of, resolve};
use crate::{Destination, OutputError, Reason, Target, check_stdout};

/// Temporary and probe files made by this process so far (part of their names).
static SERIAL: AtomicU32 = AtomicU32::new(0);

/// Names tried before giving up when a temporary file's name is taken.
const NAME_ATTEMPTS: u32 = 64;

/// Writes `bytes` to `destination`, in the way its [`Target`] says:
///
/// - [`Target::Replace`] (a regular file or a new path, at the end of its symbolic
///   links): the bytes go to a new temporary file in the same folder
///   (`.NAME.part-PID-N`), which gets the permissions (and, where allowed, the owner)
///   of the file it replaces, is flushed to disk and renamed over the file. A reader
///   never sees half a file; on any failure the temporary file is removed and the old
///   file is left as it was. A symbolic link stays a link. Other hard links to the old
///   file keep the old content.
/// - [`Target::Stream`] (a device, a named pipe, a socket): opened for writing, without
///   creating or truncating anything, and written. Opening a named pipe waits until a
///   reader opens it, as for any Unix tool.
/// - [`Target::Stdout`]: written to standard output, unless it is a terminal.
///
/// ```
/// use phong_output::{Destination, Target};
///
/// # fn main() -> Result<(), phong_output::OutputError> {
/// let dir = std::env::temp_dir().join(format!("phong-output-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).expect("a scratch folder");
/// let out = Destination::file(dir.join("a.txt"));
/// assert_eq!(out.target()?, Target::Replace(dir.join("a.txt")));
/// out.check_writable()?;
/// out.write(b"first")?;
/// out.write(b"second")?;
/// assert_eq!(std::fs::read(dir.join("a.txt")).expect("written"), b"second");
/// # std::fs::remove_dir_all(&dir).expect("clean up");
/// # Ok(())
/// # }
/// ```
///
/// # Errors
/// An [`OutputError`] naming the destination (and the link's target) and the reason:
/// the refusals of [`Destination::target`], standard output being a terminal, or the
/// I/O error of creating, writing or renaming the file.
pub fn write(destination: &Destination, bytes: &[u8]) -> Result<(), OutputError> {
    let resolved = resolve(destination)?;
    let result = match &resolved.target {
        Target::Stdout => {
            check_stdout(io::stdout().is_terminal())?;
            write_stdout(bytes)
        }
        Target::Stream(path) => write_stream(path, bytes),
        Target::Replace(path) => replace_whole(path, &resolved, bytes),
    };
    result.map_err(|reason| resolved.error(destination, reason))
}

fn write_stdout(bytes: &[u8]) -> Result<(), Reason> {
    let mut out = io::stdout().lock();
    out.write_all(bytes)
        .and_then(|()| out.flush())
        .map_err(Reason::Write)
}

fn write_stream(path: &Path, bytes: &[u8]) -> Result<(), Reason> {
    let mut f = fs::OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(Reason::Write)?;
    f.write_all(bytes)
        .and_then(|()| f.flush())
        .map_err(Reason::Write)
}

/// A new file beside `path` named `.NAME.TAG-PID-N`, created (never opened if it exists).
pub(crate) fn create_beside(path: &Path, tag: &str) -> io::Result<(PathBuf, fs::File)> {
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let folder = folder_of(path);
    let mut last = None;
    for _ in 0..NAME_ATTEMPTS {
        let n = SERIAL.fetch_add(1, Ordering::Relaxed);
        let candidate = folder.join(format!(".{name}.{tag}-{}-{n}", std::process::id()));
        match fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&candidate)
        {
            Ok(f) => return Ok((candidate, f)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| io::Error::from(io::ErrorKind::AlreadyExists)))
}

fn replace_whole(path: &Path, resolved: &Resolved, bytes: &[u8]) -> Result<(), Reason> {
    let (tmp, mut f) = create_beside(path, "part").map_err(Reason::Write)?;
    let written = (|| {
        f.write_all(bytes)?;
        if let Some(old) = &resolved.existing {
            keep_owner(&f, old);
            f.set_permissions(old.permissions())?;
        }
        f.sync_all()
    })();
    drop(f);
    if let Err(e) = written {
        let _ = fs::remove_file(&tmp);
        return Err(Reason::Write(e));
    }
    if let Err(e) = fs::rename(&tmp, path) {
        let _ = fs::remove_file(&tmp);
        return Err(Reason::Replace(e));
    }
    Ok(())
}

/// Gives the new file the owner and group of the old one where the system allows it
/// (as root, or the group for a member of it); otherwise it keeps the writer's.
#[cfg(unix)]
fn keep_owner(f: &fs::File, old: &fs::Metadata) {
    use std::os::unix::fs::{MetadataExt, fchown};
    let Ok(new) = f.metadata() else { return };
    if (new.uid(), new.gid()) == (old.uid(), old.gid()) {
        return;
    }
    if fchown(f, Some(old.uid()), Some(old.gid())).is_err() {
        let _ = fchown(f, None, Some(old.gid()));
    }
}

/// Owners are not copied off Unix.
#[cfg(not(unix))]
fn keep_owner(_: &fs::File, _: &fs::Metadata) {}
