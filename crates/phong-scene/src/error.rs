//! [`SceneError`]: why a scene file cannot be used, naming the file, the key and where
//! the key is written.

use std::fmt;

/// Who is at fault when a scene cannot be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The scene file itself could not be read (missing, unreadable).
    Read,
    /// The text is not a JSON document: not UTF-8, a syntax error, `NaN`.
    Syntax,
    /// The JSON is not a scene: an unknown, duplicate or missing key, a wrong type, a
    /// value out of range.
    Invalid,
    /// A file the scene names (an OBJ model, an MTL library) is missing, unreadable or
    /// malformed, or the MTL library lacks the material named.
    Asset,
    /// A built-in material name that the table does not have.
    UnknownMaterial,
}

/// A position in the scene file: 1-based line, and 1-based column in characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Location {
    /// Line, from 1.
    pub line: usize,
    /// Column in characters (Unicode scalar values), from 1.
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// A scene file that cannot be used: the file, the key (if one is to blame), where it is
/// written and why.
///
/// The message is one line, `file: key 'path': reason`, for example
///
/// ```text
/// s.json: key 'objects[1].transform.scale': expected a finite number, got the string "0.5"
/// s.json: invalid JSON at line 3 column 17: expected `,` or `}` (NaN and Infinity are ...)
/// ```
///
/// [`SceneError::location`] says where in the file: the syntax error's position, or where
/// the key is written (for a missing key, the object that lacks it). The message does not
/// repeat it, so that it stays the same whether or not the text is at hand.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {}{message}", key_prefix(.key.as_deref()))]
#[non_exhaustive]
pub struct SceneError {
    /// The file, as given (`--material` for the command line's material override).
    pub file: String,
    /// The key path, `objects[1].transform.scale`, if the error is about one key.
    pub key: Option<String>,
    /// Where the key (or the syntax error) is in the file, when known.
    pub location: Option<Location>,
    /// Who is at fault.
    pub kind: ErrorKind,
    /// What is wrong, without the file and the key.
    pub message: String,
}

/// `key 'objects[1].mesh': ` before the message, or nothing.
fn key_prefix(key: Option<&str>) -> String {
    key.map_or_else(String::new, |k| format!("key '{k}': "))
}

impl SceneError {
    /// An error of `kind` about `key` (empty: the whole file) of `file`.
    pub(crate) fn new(
        kind: ErrorKind,
        file: &str,
        key: &str,
        message: impl Into<String>,
    ) -> SceneError {
        SceneError {
            file: file.to_owned(),
            key: (!key.is_empty()).then(|| key.to_owned()),
            location: None,
            kind,
            message: message.into(),
        }
    }

    /// Where in the file: line and column, when known.
    pub fn location(&self) -> Option<Location> {
        self.location
    }

    /// Fills in [`SceneError::location`] from the text of the file, if it is not set.
    pub(crate) fn located(mut self, text: &str) -> SceneError {
        if self.location.is_none() {
            self.location = crate::locate::locate(text, self.key.as_deref().unwrap_or(""));
        }
        self
    }
}
