//! Splitting `.mtl` / `.obj` bytes into logical lines and tokens.
//!
//! Both formats are line based. A logical line ends at `\n` (an optional `\r`
//! before it is dropped, so CRLF files read the same); a line whose last
//! non-blank character is `\` continues on the next physical line (OBJ spec,
//! "line continuation"), and the logical line keeps the number of its first
//! physical line. Tokens are separated by ASCII blanks (space, tab, vertical
//! tab, form feed, carriage return). A token that starts with `#` starts a
//! comment that runs to the end of the line, so `Kd 1 0 0 # red` is `Kd 1 0 0`
//! while `map_Kd tex#1.png` keeps its `#`.
//!
//! Lines that are not valid UTF-8 are converted lossily (each invalid
//! sequence becomes U+FFFD) and flagged, so the caller can decide per
//! statement whether that matters (a name: warning; a number: error).

use std::borrow::Cow;

/// One logical line.
#[derive(Debug)]
pub(crate) struct Line<'a> {
    /// 1-based number of the first physical line.
    pub(crate) number: u32,
    /// The text, without the line terminator.
    pub(crate) text: Cow<'a, str>,
    /// True when the bytes were not valid UTF-8 and were converted lossily.
    pub(crate) lossy: bool,
}

/// One token of a line.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Token<'a> {
    /// The token text.
    pub(crate) text: &'a str,
    /// 1-based column (in characters) of the first character.
    pub(crate) column: u32,
    /// Byte offset of the first byte in the line text.
    pub(crate) start: usize,
    /// Byte offset one past the last byte in the line text.
    pub(crate) end: usize,
}

/// True for the blanks that separate tokens.
pub(crate) fn is_blank(c: char) -> bool {
    u8::try_from(c).is_ok_and(is_blank_byte)
}

/// [`is_blank`] of one byte: space, tab, vertical tab, form feed, carriage
/// return.
fn is_blank_byte(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\x0b' | b'\x0c' | b'\r')
}

/// Iterator over the logical lines of a file.
#[derive(Debug)]
pub(crate) struct Lines<'a> {
    rest: &'a [u8],
    next_number: u32,
}

/// Splits `bytes` into logical lines (a UTF-8 byte-order mark is skipped).
pub(crate) fn lines(bytes: &[u8]) -> Lines<'_> {
    let rest = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    Lines {
        rest,
        next_number: 1,
    }
}

fn split_physical(rest: &[u8]) -> (&[u8], &[u8]) {
    match rest.iter().position(|&b| b == b'\n') {
        Some(i) => (&rest[..i], &rest[i + 1..]),
        None => (rest, &[]),
    }
}

fn strip_cr(line: &[u8]) -> &[u8] {
    line.strip_suffix(b"\r").unwrap_or(line)
}

/// If the line ends in `\` (after trailing blanks), the part before it.
fn continued(line: &[u8]) -> Option<&[u8]> {
    let end = line.iter().rposition(|&b| !is_blank_byte(b))?;
    (line[end] == b'\\').then(|| &line[..end])
}

impl<'a> Iterator for Lines<'a> {
    type Item = Line<'a>;

    fn next(&mut self) -> Option<Line<'a>> {
        if self.rest.is_empty() {
            return None;
        }
        let number = self.next_number;
        let (first, rest) = split_physical(self.rest);
        self.rest = rest;
        self.next_number = self.next_number.saturating_add(1);
        let first = strip_cr(first);
        let bytes: Cow<'a, [u8]> = match continued(first) {
            None => Cow::Borrowed(first),
            Some(head) => {
                let mut joined = head.to_vec();
                loop {
                    if self.rest.is_empty() {
                        break;
                    }
                    let (next, rest) = split_physical(self.rest);
                    self.rest = rest;
                    self.next_number = self.next_number.saturating_add(1);
                    let next = strip_cr(next);
                    joined.push(b' ');
                    match continued(next) {
                        Some(head) => {
                            joined.extend_from_slice(head);
                        }
                        None => {
                            joined.extend_from_slice(next);
                            break;
                        }
                    }
                }
                Cow::Owned(joined)
            }
        };
        let (text, lossy) = match bytes {
            Cow::Borrowed(b) => match std::str::from_utf8(b) {
                Ok(s) => (Cow::Borrowed(s), false),
                Err(_) => (Cow::Owned(String::from_utf8_lossy(b).into_owned()), true),
            },
            Cow::Owned(b) => match String::from_utf8(b) {
                Ok(s) => (Cow::Owned(s), false),
                Err(e) => (
                    Cow::Owned(String::from_utf8_lossy(e.as_bytes()).into_owned()),
                    true,
                ),
            },
        };
        Some(Line {
            number,
            text,
            lossy,
        })
    }
}

/// Splits a line into tokens, stopping at a token that starts with `#`.
pub(crate) fn tokens(text: &str) -> Vec<Token<'_>> {
    // Room for the longest common statements (`f` with four `v/vt/vn`
    // corners is five tokens) in one allocation.
    let mut out = Vec::with_capacity(8);
    if text.is_ascii() {
        ascii_tokens(text, &mut out);
    } else {
        char_tokens(text, &mut out);
    }
    out
}

/// [`tokens`] of any line, character by character (columns count
/// characters).
fn char_tokens<'a>(text: &'a str, out: &mut Vec<Token<'a>>) {
    let mut column: u32 = 0;
    let mut start: Option<(usize, u32)> = None;
    for (i, c) in text.char_indices() {
        column = column.saturating_add(1);
        if is_blank(c) {
            if let Some((s, col)) = start.take() {
                out.push(Token {
                    text: &text[s..i],
                    column: col,
                    start: s,
                    end: i,
                });
            }
        } else if start.is_none() {
            if c == '#' {
                return;
            }
            start = Some((i, column));
        }
    }
    if let Some((s, col)) = start {
        out.push(Token {
            text: &text[s..],
            column: col,
            start: s,
            end: text.len(),
        });
    }
}

/// [`tokens`] of an ASCII line, byte by byte: each character is one byte,
/// so a token's column is its byte offset plus one.
fn ascii_tokens<'a>(text: &'a str, out: &mut Vec<Token<'a>>) {
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if is_blank_byte(bytes[i]) {
            i += 1;
            continue;
        }
        if bytes[i] == b'#' {
            return;
        }
        let start = i;
        while i < bytes.len() && !is_blank_byte(bytes[i]) {
            i += 1;
        }
        out.push(Token {
            text: &text[start..i],
            column: u32::try_from(start + 1).unwrap_or(u32::MAX),
            start,
            end: i,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(line: &str) -> Vec<&str> {
        tokens(line).iter().map(|t| t.text).collect()
    }

    #[test]
    fn comments_start_only_at_token_start() {
        assert_eq!(
            texts("Kd 1 0 0 # red"),
            ["Kd", "1", "0", "0"],
            "inline comment"
        );
        assert_eq!(texts("#Kd 1"), Vec::<&str>::new(), "comment line");
        assert_eq!(
            texts("map_Kd a#b.png"),
            ["map_Kd", "a#b.png"],
            "# inside a name"
        );
    }

    #[test]
    fn columns_count_characters() {
        let t = tokens("\tKd  é 3");
        assert_eq!(t[0].column, 2, "after a tab");
        assert_eq!(t[1].column, 6, "two spaces");
        assert_eq!(t[2].column, 8, "é is one column");
    }

    #[test]
    fn crlf_continuation_and_numbers() {
        let ls: Vec<_> = lines(b"a\r\nf 1 2 \\\r\n 3\nlast").collect();
        assert_eq!(ls.len(), 3, "three logical lines");
        assert_eq!(ls[0].text, "a", "CR dropped");
        assert_eq!(texts(&ls[1].text), ["f", "1", "2", "3"], "joined");
        assert_eq!(ls[1].number, 2, "number of the first physical line");
        assert_eq!(ls[2].number, 4, "numbering continues after the join");
    }

    #[test]
    fn invalid_utf8_is_flagged() {
        let ls: Vec<_> = lines(b"newmtl caf\xe9\n").collect();
        assert!(ls[0].lossy, "flagged");
        assert_eq!(ls[0].text, "newmtl caf\u{fffd}", "lossy text");
    }

    proptest::proptest! {
        /// The ASCII scan gives the tokens, columns and offsets of the
        /// character scan.
        #[test]
        fn ascii_tokens_are_char_tokens(text in "[ \t\x0b\x0c\r#/a-z0-9.-]{0,40}") {
            let (mut fast, mut slow) = (Vec::new(), Vec::new());
            ascii_tokens(&text, &mut fast);
            char_tokens(&text, &mut slow);
            let key = |t: &Token<'_>| (t.text.to_owned(), t.column, t.start, t.end);
            proptest::prop_assert_eq!(
                fast.iter().map(key).collect::<Vec<_>>(),
                slow.iter().map(key).collect::<Vec<_>>()
            );
        }
    }

    #[test]
    fn bom_is_skipped() {
        let ls: Vec<_> = lines(b"\xEF\xBB\xBFnewmtl a").collect();
        assert_eq!(ls[0].text, "newmtl a", "no BOM");
    }
}
