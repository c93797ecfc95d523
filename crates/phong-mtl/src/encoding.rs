//! The text encoding of an OBJ or MTL file: UTF-8 (with or without a byte-order
//! mark), or UTF-16 with a byte-order mark, which some Windows tools write.
//!
//! A UTF-16 file read as bytes is every other byte NUL: no statement is recognised
//! and the file seems to hold nothing. With a byte-order mark (`FF FE` little-endian,
//! `FE FF` big-endian) the encoding is unambiguous, so such a file is converted to
//! UTF-8 and parsed as usual: the same lines, the same line numbers, and columns counted
//! in characters as for UTF-8. An unpaired surrogate becomes U+FFFD (flagged as a
//! lossy line by the lexer, like invalid UTF-8). A trailing odd byte becomes U+FFFD
//! too. A UTF-32 byte-order mark (`FF FE 00 00`, `00 00 FE FF`) is not read: the file
//! is taken as it is, and [`unsupported`] names the encoding for the error message.

use std::borrow::Cow;

use crate::{Diagnostic, Severity};

/// `bytes` as UTF-8: unchanged unless they start with a UTF-16 byte-order mark, in
/// which case they are decoded (the mark dropped).
pub(crate) fn to_utf8(bytes: &[u8]) -> Cow<'_, [u8]> {
    if unsupported(bytes).is_some() {
        return Cow::Borrowed(bytes);
    }
    let big_endian = match bytes {
        [0xFF, 0xFE, ..] => false,
        [0xFE, 0xFF, ..] => true,
        _ => return Cow::Borrowed(bytes),
    };
    let body = &bytes[2..];
    let units = body.chunks_exact(2).map(|p| {
        if big_endian {
            u16::from_be_bytes([p[0], p[1]])
        } else {
            u16::from_le_bytes([p[0], p[1]])
        }
    });
    let mut text: String = char::decode_utf16(units)
        .map(|c| c.unwrap_or(char::REPLACEMENT_CHARACTER))
        .collect();
    if body.len() % 2 == 1 {
        text.push(char::REPLACEMENT_CHARACTER);
    }
    Cow::Owned(text.into_bytes())
}

/// The name of an encoding these parsers do not read, recognised by its byte-order
/// mark (UTF-32), for the message of a file in which no statement was found.
pub(crate) fn unsupported(bytes: &[u8]) -> Option<&'static str> {
    match bytes {
        [0xFF, 0xFE, 0, 0, ..] => Some("UTF-32 (little-endian)"),
        [0, 0, 0xFE, 0xFF, ..] => Some("UTF-32 (big-endian)"),
        _ => None,
    }
}

/// The error for a file in an encoding [`unsupported`] names (no line: the whole file).
pub(crate) fn error(file: &str, encoding: &str) -> Diagnostic {
    Diagnostic::new(
        file,
        0,
        0,
        "",
        format!("the file is {encoding}, which is not read; save it as UTF-8 (or UTF-16)"),
        Severity::Error,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_testkit::utf16_with_bom as utf16;

    #[test]
    fn utf16_both_byte_orders_decode() {
        let text = "v 0 0 0\r\nf 1 2 3 # é\n";
        assert_eq!(&*to_utf8(&utf16(text, false)), text.as_bytes(), "LE");
        assert_eq!(&*to_utf8(&utf16(text, true)), text.as_bytes(), "BE");
    }

    #[test]
    fn utf8_is_borrowed_unchanged() {
        let b = b"\xEF\xBB\xBFv 1 2 3\n";
        assert!(
            matches!(to_utf8(b), Cow::Borrowed(x) if x == b),
            "UTF-8 untouched"
        );
    }

    #[test]
    fn unpaired_surrogate_and_odd_byte_become_replacement() {
        // 'v', a lone high surrogate D800, then one stray byte.
        let b = [0xFF, 0xFE, b'v', 0, 0x00, 0xD8, 0x41];
        assert_eq!(&*to_utf8(&b), "v\u{FFFD}\u{FFFD}".as_bytes(), "lossy");
    }

    #[test]
    fn utf32_is_named_not_decoded() {
        let b = [0xFF, 0xFE, 0, 0, b'v', 0, 0, 0];
        assert_eq!(unsupported(&b), Some("UTF-32 (little-endian)"), "LE");
        assert!(
            matches!(to_utf8(&b), Cow::Borrowed(_)),
            "not decoded as UTF-16"
        );
        assert_eq!(
            unsupported(&[0, 0, 0xFE, 0xFF]),
            Some("UTF-32 (big-endian)"),
            "BE"
        );
        assert_eq!(unsupported(b"v 1 2 3"), None, "plain text");
    }
}
