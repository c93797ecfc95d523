//! [`OutputError`]: which output could not be written, and why.

use std::fmt;
use std::io;
use std::path::PathBuf;

use crate::Destination;

/// An output that cannot be written: the destination as given, the file a symbolic link
/// led to (if any) and the reason.
///
/// Its `Display` is one line in the style of Unix tools, the path first:
///
/// ```text
/// out.png: cannot write the output: permission denied
/// out/x.png: cannot write the output: folder out does not exist
/// link.png (a link to /data/x.png): cannot write the output: the file is read-only
/// ```
///
/// The reason's I/O error (if any) is described in that line already, so it is not
/// repeated as [`std::error::Error::source`]; [`OutputError::io_error`] gives it.
#[derive(Debug)]
#[non_exhaustive]
pub struct OutputError {
    /// The destination as the user gave it.
    pub destination: Destination,
    /// The file at the end of the chain of symbolic links, when the destination is one.
    pub target: Option<PathBuf>,
    /// What went wrong.
    pub reason: Reason,
}

/// Why an output cannot be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Reason {
    /// The path is empty.
    #[error("empty output path")]
    EmptyPath,
    /// The path (or the target of its links) is a folder.
    #[error("is a directory; give a file name such as out.png")]
    IsADirectory,
    /// The folder the file would be written in does not exist.
    #[error("cannot write the output: folder {} does not exist", .0.display())]
    MissingFolder(PathBuf),
    /// The file to be replaced has no write permission (renaming over it would work on
    /// Unix; it is refused so that `chmod -w` protects a file).
    #[error("cannot write the output: the file is read-only")]
    ReadOnly,
    /// Standard output is a terminal, where a binary file would be garbage.
    #[error(
        "is a terminal; redirect it (`> out.png`) or pipe it into a program, or give a file name"
    )]
    StdoutIsTerminal,
    /// Two outputs of one command are both standard output.
    #[error("given to both {first} and {second}; only one output can be `-`")]
    StdoutTwice {
        /// The first option naming standard output (e.g. `-o`).
        first: String,
        /// The second one (e.g. `--stats-json`).
        second: String,
    },
    /// Opening, writing or checking the file (or its temporary file) failed.
    #[error("cannot write the output: {}", describe_io(.0))]
    Write(io::Error),
    /// The temporary file could not be renamed over the destination.
    #[error("cannot replace the output: {}", describe_io(.0))]
    Replace(io::Error),
}

impl OutputError {
    /// An error about `destination`, not (yet) resolved through links.
    pub(crate) fn new(destination: &Destination, reason: Reason) -> OutputError {
        OutputError {
            destination: destination.clone(),
            target: None,
            reason,
        }
    }

    /// The I/O error behind the reason, if there is one.
    pub fn io_error(&self) -> Option<&io::Error> {
        match &self.reason {
            Reason::Write(e) | Reason::Replace(e) => Some(e),
            _ => None,
        }
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.destination, &self.reason) {
            (Destination::Path(p), Reason::EmptyPath) if p.as_os_str().is_empty() => {}
            (d, _) => {
                write!(f, "{d}")?;
                if let Some(t) = &self.target {
                    write!(f, " (a link to {})", t.display())?;
                }
                f.write_str(": ")?;
            }
        }
        write!(f, "{}", self.reason)
    }
}

impl std::error::Error for OutputError {}

/// A short, lower-case reason for an I/O error, as the messages of [`OutputError`] give
/// it: "permission denied", "no such file or directory", "read-only file system" (the
/// system's message without its error number). For messages about other files too.
///
/// ```
/// let e = std::io::Error::from(std::io::ErrorKind::NotFound);
/// assert_eq!(phong_output::describe_io(&e), "no such file or directory");
/// ```
pub fn describe_io(e: &io::Error) -> String {
    match e.kind() {
        io::ErrorKind::NotFound => "no such file or directory".to_owned(),
        io::ErrorKind::PermissionDenied => "permission denied".to_owned(),
        io::ErrorKind::IsADirectory => "is a directory".to_owned(),
        io::ErrorKind::BrokenPipe => "broken pipe (the reader closed it)".to_owned(),
        _ => {
            let s = e.to_string();
            // "Read-only file system (os error 30)" → "read-only file system"
            let s = s.split(" (os error").next().unwrap_or(&s);
            let mut c = s.chars();
            c.next().map_or_else(String::new, |first| {
                first.to_lowercase().collect::<String>() + c.as_str()
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn io_reasons_are_short_and_lower_case() {
        let e = io::Error::from_raw_os_error(30);
        assert_eq!(describe_io(&e), "read-only file system", "{e}");
        let e = io::Error::from(io::ErrorKind::PermissionDenied);
        assert_eq!(describe_io(&e), "permission denied", "{e}");
    }

    #[test]
    fn message_names_the_path_the_target_and_the_reason() {
        let d = Destination::file("out.png");
        let e = OutputError::new(
            &d,
            Reason::Write(io::Error::from(io::ErrorKind::PermissionDenied)),
        );
        assert_eq!(
            e.to_string(),
            "out.png: cannot write the output: permission denied",
            "plain file"
        );
        let e = OutputError {
            target: Some(PathBuf::from("data/x.png")),
            ..OutputError::new(&Destination::file("link.png"), Reason::ReadOnly)
        };
        assert_eq!(
            e.to_string(),
            "link.png (a link to data/x.png): cannot write the output: the file is read-only",
            "link"
        );
        let e = OutputError::new(&Destination::file(""), Reason::EmptyPath);
        assert_eq!(e.to_string(), "empty output path", "empty path");
        let e = OutputError::new(&Destination::Stdout, Reason::StdoutIsTerminal);
        assert!(
            e.to_string().starts_with("standard output: "),
            "standard output is named: {e}"
        );
    }
}
