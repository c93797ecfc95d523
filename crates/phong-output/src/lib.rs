//! Output files that behave like any Unix tool's: a regular file is replaced whole, a
//! symbolic link is followed and its target replaced, a device or a named pipe is
//! written directly, and `-` is standard output.
//!
//! Every file the `phong` workspace writes goes through [`write()`] (or
//! [`Destination::write`]), after [`check_writable`] has refused a bad destination
//! before any work:
//!
//! | destination | [`Target`] | how it is written |
//! |---|---|---|
//! | a regular file, a new path | [`Target::Replace`] | a temporary file in the same folder, flushed, renamed over it; the old file's permissions kept |
//! | a symbolic link (a chain, or a dangling one) | [`Target::Replace`] of the link's final target | the same, beside the target: the link stays a link |
//! | a character or block device, a named pipe, a socket (Unix) | [`Target::Stream`] | opened for writing and written; never created, truncated or renamed over |
//! | `-` | [`Target::Stdout`] | standard output, refused when it is a terminal |
//!
//! ```
//! use phong_output::{Destination, Target};
//!
//! # fn main() -> Result<(), phong_output::OutputError> {
//! let dir = std::env::temp_dir().join(format!("phong-output-lib-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).expect("a scratch folder");
//! let out = Destination::parse(dir.join("report.csv"));
//! out.check_writable()?; // before the work
//! out.write(b"a,b\n1,2\n")?; // whole or not at all
//! assert_eq!(Destination::parse("-").target()?, Target::Stdout);
//!
//! // Errors name the path and the reason.
//! let missing = Destination::parse(dir.join("no/such/folder/x.png"));
//! let e = missing.check_writable().unwrap_err();
//! assert!(e.to_string().ends_with("/no/such/folder does not exist"), "{e}");
//! # std::fs::remove_dir_all(&dir).expect("clean up");
//! # Ok(())
//! # }
//! ```
//!
//! # Feature flags
//!
//! None. The crate uses only `std` (and `thiserror` for its error type).

mod check;
mod destination;
mod error;
mod target;
mod write;

pub use check::{check_one_stdout, check_stdout, check_writable};
pub use destination::Destination;
pub use error::{OutputError, Reason, describe_io};
pub use target::Target;
pub use write::write;

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
