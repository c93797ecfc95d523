//! Where a key path (`objects[1].transform.scale`) is written in a scene file's text.
//!
//! The checked tree ([`crate::json::Json`]) keeps no positions: `serde_json` gives none to
//! a visitor. An error is rare, so rather than carry a position on every value, the text
//! is scanned again when one is reported, following the path: `.name` is the member of
//! that name (the last one, so a duplicate points at its second occurrence), `[i]` the
//! `i`-th element. The position is that of the member's key (or the element); for a key
//! that is missing, that of the object lacking it.
//!
//! The scan only runs on text `serde_json` has accepted, and gives up (`None`) on
//! anything it does not expect rather than guess.

use crate::error::Location;

/// One step of a key path.
#[derive(Debug, PartialEq)]
enum Step<'k> {
    /// `.name` (or the first name).
    Member(&'k str),
    /// `[i]`.
    Element(usize),
}

/// `objects[1].mesh` → `Member("objects"), Element(1), Member("mesh")`.
fn steps(key: &str) -> Option<Vec<Step<'_>>> {
    let mut out = Vec::new();
    for part in key.split('.').filter(|p| !p.is_empty()) {
        let (name, mut rest) = part.split_once('[').map_or((part, ""), |(n, r)| (n, r));
        if !name.is_empty() {
            out.push(Step::Member(name));
        }
        while !rest.is_empty() {
            let (index, after) = rest.split_once(']')?;
            out.push(Step::Element(index.parse().ok()?));
            rest = after.strip_prefix('[').unwrap_or(after);
        }
    }
    Some(out)
}

/// A cursor over the text, in bytes.
struct Scan<'t> {
    text: &'t [u8],
    at: usize,
}

impl<'t> Scan<'t> {
    fn blank(&mut self) {
        while self
            .text
            .get(self.at)
            .is_some_and(|b| b.is_ascii_whitespace())
        {
            self.at += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.text.get(self.at).copied()
    }

    /// Skips a string starting at `"`; returns its raw contents (escapes not decoded).
    fn string(&mut self) -> Option<&'t [u8]> {
        if self.peek()? != b'"' {
            return None;
        }
        let start = self.at + 1;
        let mut i = start;
        loop {
            match *self.text.get(i)? {
                b'\\' => i += 2,
                b'"' => break,
                _ => i += 1,
            }
        }
        self.at = i + 1;
        self.text.get(start..i)
    }

    /// Skips one value of any kind.
    fn value(&mut self) -> Option<()> {
        self.blank();
        match self.peek()? {
            b'"' => self.string().map(|_| ()),
            open @ (b'{' | b'[') => {
                let close = if open == b'{' { b'}' } else { b']' };
                self.at += 1;
                loop {
                    self.blank();
                    match self.peek()? {
                        b if b == close => {
                            self.at += 1;
                            return Some(());
                        }
                        b',' | b':' => self.at += 1,
                        _ => self.value()?,
                    }
                }
            }
            _ => {
                // A number or a literal: up to the next delimiter.
                let start = self.at;
                while self
                    .peek()
                    .is_some_and(|b| !b.is_ascii_whitespace() && !b",]}".contains(&b))
                {
                    self.at += 1;
                }
                (self.at > start).then_some(())
            }
        }
    }

    /// Inside the object starting at the cursor: moves to the value of the last member
    /// named `name` and returns where its key starts; `None` if there is none.
    fn member(&mut self, name: &str) -> Option<usize> {
        self.blank();
        if self.peek()? != b'{' {
            return None;
        }
        self.at += 1;
        let mut found = None;
        loop {
            self.blank();
            match self.peek()? {
                b'}' => break,
                b',' => self.at += 1,
                b'"' => {
                    let key_at = self.at;
                    let key = self.string()?;
                    self.blank();
                    if self.peek()? != b':' {
                        return None;
                    }
                    self.at += 1;
                    self.blank();
                    // Keys are compared raw: the scene format's keys need no escapes.
                    if key == name.as_bytes() {
                        found = Some((key_at, self.at));
                    }
                    self.value()?;
                }
                _ => return None,
            }
        }
        let (key_at, value_at) = found?;
        self.at = value_at;
        Some(key_at)
    }

    /// Inside the array starting at the cursor: moves to element `index` and returns where
    /// it starts.
    fn element(&mut self, index: usize) -> Option<usize> {
        self.blank();
        if self.peek()? != b'[' {
            return None;
        }
        self.at += 1;
        let mut seen = 0;
        loop {
            self.blank();
            match self.peek()? {
                b']' => return None,
                b',' => self.at += 1,
                _ if seen == index => return Some(self.at),
                _ => {
                    self.value()?;
                    seen += 1;
                }
            }
        }
    }
}

/// Line and column of byte `at` of `text`.
fn location(text: &str, at: usize) -> Location {
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    Location { line, column }
}

/// Where `key` is written in `text` (see the module docs); the empty key is the document.
pub(crate) fn locate(text: &str, key: &str) -> Option<Location> {
    let steps = steps(key)?;
    let mut scan = Scan {
        text: text.as_bytes(),
        at: 0,
    };
    scan.blank();
    // Where the deepest step found so far is written, and where its value starts.
    let mut best = scan.at;
    for step in &steps {
        let value_at = scan.at;
        let found = match step {
            Step::Member(name) => scan.member(name),
            Step::Element(i) => scan.element(*i),
        };
        match found {
            Some(at) => best = at,
            None => {
                // A missing key: the object that lacks it.
                best = value_at;
                break;
            }
        }
    }
    (best < text.len()).then(|| location(text, best))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "{\"a\": 1,\n \"objects\": [{\"mesh\": 2},\n  {\"mesh\": {\"level\": \"x\"}, \"é\": [1, [2, 3]]}]}";

    fn at(key: &str) -> Option<(usize, usize)> {
        locate(TEXT, key).map(|l| (l.line, l.column))
    }

    #[test]
    fn paths_are_followed_to_the_key() {
        assert_eq!(at(""), Some((1, 1)), "the document");
        assert_eq!(at("a"), Some((1, 2)), "a top-level key");
        assert_eq!(at("objects"), Some((2, 2)), "second line");
        assert_eq!(at("objects[0]"), Some((2, 14)), "an element");
        assert_eq!(
            at("objects[1].mesh"),
            Some((3, 4)),
            "a member of an element"
        );
        assert_eq!(at("objects[1].mesh.level"), Some((3, 13)), "nested");
    }

    #[test]
    fn a_missing_key_points_at_its_object() {
        assert_eq!(
            at("objects[1].mesh.rings"),
            Some((3, 12)),
            "the mesh object"
        );
        assert_eq!(at("objects[5]"), Some((2, 13)), "the array");
        assert_eq!(at("nope"), Some((1, 1)), "the document");
    }

    #[test]
    fn duplicates_point_at_the_last_and_columns_count_characters() {
        let text = "{\"é\": 1, \"k\": 1, \"k\": 2}";
        assert_eq!(
            locate(text, "k").map(|l| l.column),
            Some(18),
            "second k, after a two-byte character"
        );
    }

    #[test]
    fn odd_paths_give_nothing_rather_than_a_guess() {
        assert_eq!(at("objects[x]"), None, "not an index");
        assert_eq!(locate("", "a"), None, "no text");
    }
}
