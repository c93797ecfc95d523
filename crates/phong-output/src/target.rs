//! [`Target`]: what a destination turns out to be once its links are followed.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use crate::{Destination, OutputError, Reason};

/// Links followed before giving up, as Linux's `MAXSYMLINKS`.
const MAX_LINKS: usize = 40;

/// How a [`Destination`] is written, decided from what is on the file system.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Target {
    /// Standard output: the bytes are written to it directly.
    Stdout,
    /// A regular file, or a path where nothing exists yet (possibly the target of a
    /// dangling link): written whole to a temporary file in this path's folder, then
    /// renamed over it. The path is the end of the chain of symbolic links, so a link
    /// stays a link and the file it points to gets the new bytes.
    Replace(PathBuf),
    /// A character or block device, a named pipe or a socket (Unix only): opened for
    /// writing and written directly, never truncated, created or renamed over. The path
    /// is the one given; the system follows its links when it is opened.
    Stream(PathBuf),
}

/// A destination resolved: its target and, for a file to be replaced, the file's metadata.
#[derive(Debug)]
pub(crate) struct Resolved {
    /// How it is written.
    pub(crate) target: Target,
    /// The metadata of the regular file a [`Target::Replace`] replaces (`None`: a new file).
    pub(crate) existing: Option<fs::Metadata>,
    /// The end of the chain of links, when the destination is a link (for messages).
    pub(crate) link_target: Option<PathBuf>,
}

impl Resolved {
    /// An error about this destination, naming the link's target if there is one.
    pub(crate) fn error(&self, destination: &Destination, reason: Reason) -> OutputError {
        OutputError {
            target: self.link_target.clone(),
            ..OutputError::new(destination, reason)
        }
    }
}

/// The folder a file at `path` lives in (`.` for a bare file name).
pub(crate) fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Whether a file of this type is written directly: a device, a named pipe or a socket.
#[cfg(unix)]
fn is_stream(t: fs::FileType) -> bool {
    use std::os::unix::fs::FileTypeExt;
    t.is_char_device() || t.is_block_device() || t.is_fifo() || t.is_socket()
}

/// Whether a file of this type is written directly: never, off Unix.
#[cfg(not(unix))]
fn is_stream(_: fs::FileType) -> bool {
    false
}

/// Follows the chain of symbolic links from `path`: the last path and its metadata
/// (`None` if nothing exists there: a new file or a dangling link), and the number of
/// links followed.
fn follow_links(path: &Path) -> Result<(PathBuf, Option<fs::Metadata>, usize), io::Error> {
    let mut current = path.to_path_buf();
    for hops in 0..=MAX_LINKS {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let next = fs::read_link(&current)?;
                // A relative link is relative to the folder that holds it.
                current = match current.parent() {
                    Some(folder) if next.is_relative() => folder.join(next),
                    _ => next,
                };
            }
            Ok(m) => return Ok((current, Some(m), hops)),
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok((current, None, hops)),
            Err(e) => return Err(e),
        }
    }
    // The message the system gives for ELOOP.
    Err(io::Error::other("too many levels of symbolic links"))
}

/// Resolves `destination`: follows its links and decides how it is written; refuses what
/// cannot be written at all (see [`Destination::target`]).
pub(crate) fn resolve(destination: &Destination) -> Result<Resolved, OutputError> {
    let path = match destination {
        Destination::Stdout => {
            return Ok(Resolved {
                target: Target::Stdout,
                existing: None,
                link_target: None,
            });
        }
        Destination::Path(p) => p,
    };
    let fail = |reason| OutputError::new(destination, reason);
    if path.as_os_str().is_empty() {
        return Err(fail(Reason::EmptyPath));
    }
    let stream = |existing| Resolved {
        target: Target::Stream(path.clone()),
        existing,
        link_target: None,
    };
    // Asked of the system first: links such as /dev/stdout → /proc/self/fd/1 → "pipe:[…]"
    // lead to names that only the system can follow.
    match fs::metadata(path) {
        Ok(m) if is_stream(m.file_type()) => return Ok(stream(None)),
        Ok(_) => {}
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(fail(Reason::Write(e))),
    }
    let (end, meta, hops) = follow_links(path).map_err(|e| fail(Reason::Write(e)))?;
    let resolved = Resolved {
        target: Target::Replace(end.clone()),
        existing: None,
        link_target: (hops > 0).then(|| end.clone()),
    };
    match meta {
        Some(m) if m.is_dir() => Err(resolved.error(destination, Reason::IsADirectory)),
        Some(m) if is_stream(m.file_type()) => Ok(stream(None)),
        Some(m) => {
            if m.permissions().readonly() {
                return Err(resolved.error(destination, Reason::ReadOnly));
            }
            Ok(Resolved {
                existing: Some(m),
                ..resolved
            })
        }
        None => {
            let folder = folder_of(&end);
            if folder.is_dir() {
                Ok(resolved)
            } else {
                Err(resolved.error(destination, Reason::MissingFolder(folder)))
            }
        }
    }
}
