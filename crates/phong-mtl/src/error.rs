//! Error types, split by who is at fault.

use crate::{Diagnostic, MtlLibrary};
use core::fmt;

/// One error found while reading an `.mtl` file.
///
/// The variants say who is at fault: the text does not follow the format
/// ([`Malformed`](Self::Malformed)), a readable value lies outside the range
/// the spec allows ([`OutOfRange`](Self::OutOfRange), only in
/// [`Strictness::Strict`](crate::Strictness::Strict)), or the file could not
/// be read ([`Io`](Self::Io)).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MtlError {
    /// The text does not follow the MTL grammar, for example
    /// `pippo.mtl:7:4: Kd: expected a number, found "0,3"`.
    #[error("{0}")]
    Malformed(Diagnostic),
    /// A value is outside the range of the spec (negative reflectance,
    /// `Ns` < 0, `illum` > 10 …); only reported as an error in strict mode.
    #[error("{0}")]
    OutOfRange(Diagnostic),
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// The path as given.
        file: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

impl MtlError {
    /// The diagnostic of a `Malformed` or `OutOfRange` error.
    pub fn diagnostic(&self) -> Option<&Diagnostic> {
        match self {
            Self::Malformed(d) | Self::OutOfRange(d) => Some(d),
            Self::Io { .. } => None,
        }
    }
}

/// Every error of one `.mtl` file, plus what could be read.
///
/// `Display` prints one error per line. `library` holds the materials with
/// the failing statements left out, and the warnings; a caller that wants to
/// go on anyway (as [`load_obj`](crate::load_obj) does in lenient mode) may
/// use it.
#[derive(Debug, thiserror::Error)]
pub struct MtlErrors {
    /// The errors, in file order (at least one).
    pub errors: Vec<MtlError>,
    /// What could be read, with its warnings.
    pub library: MtlLibrary,
}

impl fmt::Display for MtlErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.errors.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

/// Why an `.obj` file could not be loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ObjError {
    /// The OBJ text is malformed or its indices are out of range (each
    /// diagnostic names file, line and column). All errors of the file are
    /// listed, one per line.
    #[error("{}", list(.errors))]
    Malformed {
        /// The errors, in file order (at least one).
        errors: Vec<Diagnostic>,
        /// Warnings found before giving up.
        warnings: Vec<Diagnostic>,
    },
    /// A material library named by `mtllib` has errors (strict mode only;
    /// in lenient mode they become warnings).
    #[error(transparent)]
    Mtl(#[from] MtlErrors),
    /// The `.obj` file (or an `.mtl` file that exists) could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// The path as given.
        file: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The validated geometry could not be processed (computing normals met
    /// an index out of range). This is a bug in this crate.
    #[error("{file}: geometry loader failed: {message}")]
    Geometry {
        /// The file name as given.
        file: String,
        /// What went wrong.
        message: String,
    },
}

fn list(errors: &[Diagnostic]) -> String {
    let mut s = String::new();
    for (i, e) in errors.iter().enumerate() {
        if i > 0 {
            s.push('\n');
        }
        s.push_str(&e.to_string());
    }
    s
}
