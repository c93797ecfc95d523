//! [`Destination`]: where an output goes, as the user named it.

use std::convert::Infallible;
use std::ffi::{OsStr, OsString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;

use crate::{OutputError, Target};

/// Where one output goes: standard output or a path.
///
/// [`Destination::parse`] (and `From<OsString>`, which `clap` uses, and `FromStr`) reads
/// `-` as standard output, as Unix tools do; `./-` names a file called `-`.
/// [`Destination::file`] takes a path as it is, for paths a program makes itself.
///
/// ```
/// use phong_output::Destination;
///
/// assert_eq!(Destination::parse("-"), Destination::Stdout);
/// assert_eq!(Destination::parse("./-"), Destination::file("./-"));
/// assert_eq!(Destination::parse("out.png").to_string(), "out.png");
/// assert_eq!(Destination::Stdout.to_string(), "standard output");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Destination {
    /// Standard output (`-` on the command line).
    Stdout,
    /// A path: a regular file, a new file, a symbolic link, a device or a named pipe.
    Path(PathBuf),
}

impl Destination {
    /// Reads a command-line argument: `-` is standard output, anything else a path.
    pub fn parse(arg: impl AsRef<OsStr>) -> Destination {
        let arg = arg.as_ref();
        if arg == "-" {
            Destination::Stdout
        } else {
            Destination::Path(PathBuf::from(arg))
        }
    }

    /// The path `path`, taken as it is (`-` too).
    pub fn file(path: impl Into<PathBuf>) -> Destination {
        Destination::Path(path.into())
    }

    /// Whether this is standard output.
    pub fn is_stdout(&self) -> bool {
        matches!(self, Destination::Stdout)
    }

    /// The path, unless this is standard output.
    pub fn as_path(&self) -> Option<&Path> {
        match self {
            Destination::Stdout => None,
            Destination::Path(p) => Some(p),
        }
    }

    /// How this destination would be written now (see [`Target`]): its symbolic links
    /// followed, its kind read from the file system. Creates and opens nothing.
    ///
    /// # Errors
    /// An [`OutputError`] when it cannot be written at all: an empty path, a folder, a
    /// missing folder, a read-only file, a link that cannot be read, a loop of links.
    pub fn target(&self) -> Result<Target, OutputError> {
        crate::target::resolve(self).map(|r| r.target)
    }

    /// Checks, before any work, that [`write()`](Self::write) can succeed: see
    /// [`check_writable`](crate::check_writable).
    ///
    /// # Errors
    /// An [`OutputError`] naming the path and the reason.
    pub fn check_writable(&self) -> Result<(), OutputError> {
        crate::check::check_writable(self)
    }

    /// Writes `bytes` to this destination: see [`write()`](crate::write()).
    ///
    /// # Errors
    /// An [`OutputError`] naming the path and the reason.
    pub fn write(&self, bytes: &[u8]) -> Result<(), OutputError> {
        crate::write::write(self, bytes)
    }
}

/// `-` is standard output (as [`Destination::parse`]).
impl From<OsString> for Destination {
    fn from(arg: OsString) -> Destination {
        Destination::parse(arg)
    }
}

/// `-` is standard output (as [`Destination::parse`]).
impl From<&OsStr> for Destination {
    fn from(arg: &OsStr) -> Destination {
        Destination::parse(arg)
    }
}

/// `-` is standard output (as [`Destination::parse`]); never fails.
impl FromStr for Destination {
    type Err = Infallible;

    fn from_str(s: &str) -> Result<Destination, Infallible> {
        Ok(Destination::parse(s))
    }
}

/// The path as given (lossily, as [`Path::display`]) or `standard output`.
impl fmt::Display for Destination {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Destination::Stdout => f.write_str("standard output"),
            Destination::Path(p) => write!(f, "{}", p.display()),
        }
    }
}
