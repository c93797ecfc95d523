//! Messages that point at a place in a file.

use core::fmt;

/// How bad a [`Diagnostic`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The file was read, but something in it was ignored, replaced or
    /// clamped; the message says what.
    Warning,
    /// The statement could not be used; the load fails.
    Error,
}

/// A message about one place in a file.
///
/// `Display` gives the compiler-style form
///
/// ```text
/// file:line:column: statement: message
/// ```
///
/// for example `pippo.mtl:7:4: Kd: expected a number, found "0,3"`. `line`
/// and `column` are 1-based; `column` counts characters (not bytes) of the
/// line, with invalid UTF-8 sequences counted as one character each. A
/// message about a whole file (for example "no faces") has line 0 and column
/// 0 and prints as `file: statement: message`. `statement` is the keyword as
/// written in the file (`Kd`, `usemtl`), or empty for a whole-file message.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Diagnostic {
    /// The file name as the caller gave it.
    pub file: String,
    /// 1-based line number, or 0 for a whole-file message.
    pub line: u32,
    /// 1-based column in characters, or 0 when there is none.
    pub column: u32,
    /// The statement keyword as written.
    pub statement: String,
    /// What was wrong, and for a warning what was done about it.
    pub message: String,
    /// Warning or error.
    pub severity: Severity,
}

impl Diagnostic {
    pub(crate) fn new(
        file: &str,
        line: u32,
        column: u32,
        statement: &str,
        message: impl Into<String>,
        severity: Severity,
    ) -> Self {
        Self {
            file: file.to_owned(),
            line,
            column,
            statement: statement.to_owned(),
            message: message.into(),
            severity,
        }
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.file)?;
        if self.line > 0 {
            write!(f, ":{}", self.line)?;
            if self.column > 0 {
                write!(f, ":{}", self.column)?;
            }
        }
        f.write_str(": ")?;
        if !self.statement.is_empty() {
            write!(f, "{}: ", self.statement)?;
        }
        f.write_str(&self.message)
    }
}

/// How a parser treats values that are well formed but outside the range the
/// MTL spec gives, and text that the spec does not allow but whose meaning is
/// clear.
///
/// | input | `Strict` | `Lenient` (default) |
/// |---|---|---|
/// | negative `Ka`/`Kd`/`Ks`/`Ke`/`Tf` component, `Ns` < 0 | error | clamped to 0, warning |
/// | `illum` outside 0–10 | error | clamped to 0–10, warning |
/// | `d`, `Tr` outside [0, 1]; `Ni` outside [0.001, 10]; `sharpness` outside [0, 1000] | error | clamped, warning |
/// | `illum 2.0` (integral number written as a decimal) | error | read as 2, warning |
/// | extra values after a statement | error | ignored, warning |
/// | a statement before the first `newmtl` | error | ignored, warning |
/// | two materials with one name | error | both kept, the later one is used by `usemtl`, warning |
/// | `s foo` or a face with fewer than 3 vertices in an OBJ | error | ignored, warning |
/// | OBJ `vt`/`vn` indices in a file with no `vt`/`vn` at all | error | dropped, warning |
/// | an `.mtl` file with errors, named by an OBJ's `mtllib` | error | its errors become warnings |
///
/// Text that cannot be read at all (`Kd 0,3`, a missing value, NaN or
/// infinity, an empty `newmtl`) is an error in both modes, and unknown
/// statements, non-standard keyword case (`KD`), names with blanks, lossy
/// UTF-8 names and features a local model cannot render are warnings in
/// both.
///
/// `Lenient` is the default because `load_*` is mostly used on files written
/// by exporters, which do write values outside the spec's ranges (for
/// example `Ni 0.000000`); use `Strict` to validate files you write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Strictness {
    /// Every deviation from the spec is an error.
    Strict,
    /// Recoverable deviations are clamped or ignored with a warning.
    #[default]
    Lenient,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_forms() {
        let d = Diagnostic::new(
            "pippo.mtl",
            7,
            4,
            "Kd",
            "expected a number, found \"0,3\"",
            Severity::Error,
        );
        assert_eq!(
            d.to_string(),
            "pippo.mtl:7:4: Kd: expected a number, found \"0,3\"",
            "full form"
        );
        let whole = Diagnostic::new("a.obj", 0, 0, "", "no faces", Severity::Error);
        assert_eq!(whole.to_string(), "a.obj: no faces", "whole-file form");
    }
}
