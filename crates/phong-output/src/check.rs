//! Checks made before any work, so that a bad output fails in milliseconds.

use std::fs;
use std::io::{self, IsTerminal};

use crate::target::resolve;
use crate::write::create_beside;
use crate::{Destination, OutputError, Reason, Target};

/// Checks that [`write()`](crate::write()) to `destination` can succeed, before any work:
///
/// - [`Target::Replace`]: the path is not a folder, its folder exists, the file (if
///   any) is not read-only, and the folder accepts a new file: a probe file
///   `.NAME.probe-PID-N` is created there and removed at once.
/// - [`Target::Stream`] (a device, a named pipe): nothing is opened (opening a named
///   pipe would wait for a reader) and nothing is created beside it.
/// - [`Target::Stdout`]: standard output is not a terminal ([`check_stdout`]).
///
/// # Errors
/// An [`OutputError`] naming the path and the reason.
pub fn check_writable(destination: &Destination) -> Result<(), OutputError> {
    let resolved = resolve(destination)?;
    match &resolved.target {
        Target::Stdout => check_stdout(io::stdout().is_terminal()),
        Target::Stream(_) => Ok(()),
        Target::Replace(path) => match create_beside(path, "probe") {
            Ok((probe, f)) => {
                drop(f);
                let _ = fs::remove_file(&probe);
                Ok(())
            }
            Err(e) => Err(resolved.error(destination, Reason::Write(e))),
        },
    }
}

/// The decision for standard output: refused when it is a terminal, where a binary
/// file would be garbage (and text mixed with messages). Pass
/// `std::io::stdout().is_terminal()`.
///
/// ```
/// assert!(phong_output::check_stdout(false).is_ok());
/// let e = phong_output::check_stdout(true).unwrap_err();
/// assert!(e.to_string().starts_with("standard output: is a terminal"));
/// ```
///
/// # Errors
/// [`Reason::StdoutIsTerminal`] when `is_terminal`.
pub fn check_stdout(is_terminal: bool) -> Result<(), OutputError> {
    if is_terminal {
        Err(OutputError::new(
            &Destination::Stdout,
            Reason::StdoutIsTerminal,
        ))
    } else {
        Ok(())
    }
}

/// Refuses two outputs of one command that are both standard output: `outputs` are
/// the options and their destinations, e.g. `[("-o", &out), ("--stats-json", &json)]`.
///
/// ```
/// use phong_output::{Destination, check_one_stdout};
///
/// let (png, json) = (Destination::parse("-"), Destination::parse("t.json"));
/// assert!(check_one_stdout(&[("-o", &png), ("--stats-json", &json)]).is_ok());
/// let e = check_one_stdout(&[("-o", &png), ("--stats-json", &png)]).unwrap_err();
/// assert_eq!(
///     e.to_string(),
///     "standard output: given to both -o and --stats-json; only one output can be `-`"
/// );
/// ```
///
/// # Errors
/// [`Reason::StdoutTwice`] naming the first two options that are `-`.
pub fn check_one_stdout(outputs: &[(&str, &Destination)]) -> Result<(), OutputError> {
    let mut named = outputs.iter().filter(|(_, d)| d.is_stdout());
    match (named.next(), named.next()) {
        (Some((first, _)), Some((second, _))) => Err(OutputError::new(
            &Destination::Stdout,
            Reason::StdoutTwice {
                first: (*first).to_owned(),
                second: (*second).to_owned(),
            },
        )),
        _ => Ok(()),
    }
}
