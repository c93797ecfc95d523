//! The OpenGL materials table, parsed from the embedded TSV at compile time.
//!
//! The parser is a `const fn`: a malformed table is a compile error, and the
//! lookup functions read a `static` array with no parsing at run time.

/// The TSV text, as in the repository's `data/materials-opengl.tsv`.
pub(crate) const TSV: &str = include_str!("../data/materials-opengl.tsv");

/// The header line the parser expects (columns are read by position).
const HEADER: &str = "name\tambient_r\tambient_g\tambient_b\tdiffuse_r\tdiffuse_g\tdiffuse_b\t\
specular_r\tspecular_g\tspecular_b\tshininess_gl\tshininess_fraction\talpha\talpha_source\tsource";

/// One row, numbers as f64 (each the correctly rounded value of its decimal text).
#[derive(Debug, Clone, Copy)]
pub(crate) struct RawRow {
    pub(crate) name: &'static str,
    pub(crate) ambient: [f64; 3],
    pub(crate) diffuse: [f64; 3],
    pub(crate) specular: [f64; 3],
    pub(crate) shininess_gl: f64,
    pub(crate) alpha: f64,
}

const EMPTY_ROW: RawRow = RawRow {
    name: "",
    ambient: [0.0; 3],
    diffuse: [0.0; 3],
    specular: [0.0; 3],
    shininess_gl: 0.0,
    alpha: 0.0,
};

/// Number of materials (data lines after the header).
pub(crate) const ROWS: usize = count_rows(TSV.as_bytes());

/// The parsed table.
pub(crate) const RAW: [RawRow; ROWS] = parse_table(TSV.as_bytes());

const fn count_rows(bytes: &[u8]) -> usize {
    let mut lines = 0;
    let mut i = 0;
    let mut line_has_text = false;
    while i < bytes.len() {
        if bytes[i] == b'\n' {
            if line_has_text {
                lines += 1;
            }
            line_has_text = false;
        } else if bytes[i] != b'\r' {
            line_has_text = true;
        }
        i += 1;
    }
    if line_has_text {
        lines += 1;
    }
    lines - 1
}

/// `bytes[start..end]` in a `const fn`.
const fn sub(bytes: &'static [u8], start: usize, end: usize) -> &'static [u8] {
    bytes.split_at(end).0.split_at(start).1
}

const fn eq(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Parses `[-]digits[.digits]` as the correctly rounded f64: the digits form an
/// integer m < 2⁵³ and the scale 10ᵏ (k ≤ 22) is exact in f64, so `m / 10ᵏ` is
/// one correctly rounded IEEE division.
const fn parse_decimal(text: &[u8]) -> f64 {
    let mut i = 0;
    let negative = !text.is_empty() && text[0] == b'-';
    if negative {
        i = 1;
    }
    let mut mantissa: u64 = 0;
    let mut digits = 0;
    let mut fraction_digits = 0;
    let mut seen_point = false;
    while i < text.len() {
        let c = text[i];
        if c == b'.' {
            assert!(
                !seen_point,
                "two decimal points in a number of the materials table"
            );
            seen_point = true;
        } else {
            assert!(
                c.is_ascii_digit(),
                "a number of the materials table has a non-digit"
            );
            mantissa = mantissa * 10 + (c - b'0') as u64;
            digits += 1;
            if seen_point {
                fraction_digits += 1;
            }
        }
        i += 1;
    }
    assert!(digits > 0, "empty number in the materials table");
    assert!(
        mantissa < (1 << 53),
        "too many digits in the materials table"
    );
    assert!(
        fraction_digits <= 22,
        "too many decimals in the materials table"
    );
    let mut scale = 1.0;
    let mut k = 0;
    while k < fraction_digits {
        scale *= 10.0;
        k += 1;
    }
    let value = mantissa as f64 / scale;
    if negative { -value } else { value }
}

const fn parse_table(bytes: &'static [u8]) -> [RawRow; ROWS] {
    let mut rows = [EMPTY_ROW; ROWS];
    let mut row = 0;
    let mut line_start = 0;
    let mut header_seen = false;
    while line_start < bytes.len() {
        let mut line_end = line_start;
        while line_end < bytes.len() && bytes[line_end] != b'\n' {
            line_end += 1;
        }
        let next = line_end + 1;
        if line_end > line_start && bytes[line_end - 1] == b'\r' {
            line_end -= 1;
        }
        if line_end > line_start {
            let line = sub(bytes, line_start, line_end);
            if !header_seen {
                assert!(
                    eq(line, HEADER.as_bytes()),
                    "unexpected materials table header"
                );
                header_seen = true;
            } else {
                rows[row] = parse_row(line);
                row += 1;
            }
        }
        line_start = next;
    }
    assert!(row == ROWS, "materials table row count");
    rows
}

const fn parse_row(line: &'static [u8]) -> RawRow {
    // The start and end of each of the 15 tab-separated fields.
    let mut bounds = [(0usize, 0usize); 15];
    let mut field = 0;
    let mut start = 0;
    let mut i = 0;
    while i <= line.len() {
        if i == line.len() || line[i] == b'\t' {
            assert!(field < 15, "too many columns in the materials table");
            bounds[field] = (start, i);
            field += 1;
            start = i + 1;
        }
        i += 1;
    }
    assert!(field == 15, "too few columns in the materials table");
    let name = match core::str::from_utf8(sub(line, bounds[0].0, bounds[0].1)) {
        Ok(name) => name,
        Err(_) => panic!("material name is not UTF-8"),
    };
    let mut values = [0.0; 15];
    let mut f = 1;
    while f <= 12 {
        values[f] = parse_decimal(sub(line, bounds[f].0, bounds[f].1));
        f += 1;
    }
    RawRow {
        name,
        ambient: [values[1], values[2], values[3]],
        diffuse: [values[4], values[5], values[6]],
        specular: [values[7], values[8], values[9]],
        shininess_gl: values[10],
        alpha: values[12],
    }
}

#[cfg(test)]
mod tests {
    //! The parser on inputs the embedded file does not contain (CR LF line
    //! ends, blank lines, no final newline, negative numbers): the file
    //! could be saved that way, and must then give the same table.

    use alloc::string::String;

    use super::*;

    /// Field by field, exactly (each number is one correctly rounded value).
    fn assert_same_rows(got: &[RawRow; ROWS], what: &str) {
        for (g, w) in got.iter().zip(&RAW) {
            assert_eq!(g.name, w.name, "{what}: name");
            assert_eq!(g.ambient, w.ambient, "{what}: ambient of {}", w.name);
            assert_eq!(g.diffuse, w.diffuse, "{what}: diffuse of {}", w.name);
            assert_eq!(g.specular, w.specular, "{what}: specular of {}", w.name);
            assert_eq!(
                g.shininess_gl, w.shininess_gl,
                "{what}: shininess of {}",
                w.name
            );
            assert_eq!(g.alpha, w.alpha, "{what}: alpha of {}", w.name);
        }
    }

    fn leak(text: String) -> &'static [u8] {
        text.leak().as_bytes()
    }

    #[test]
    fn crlf_blank_lines_and_no_final_newline_give_the_same_table() {
        assert!(
            TSV.ends_with('\n') && !TSV.contains('\r'),
            "the file as stored"
        );
        assert_eq!(RAW.len(), 29, "the rows parsed at compile time");
        let crlf = TSV.replace('\n', "\r\n");
        assert_same_rows(&parse_table(leak(crlf.clone())), "CR LF");
        let blank = String::from("\n\r\n") + &TSV.replace('\n', "\n\n\r\n");
        assert_same_rows(&parse_table(leak(blank)), "blank lines");
        let unterminated = String::from(TSV.trim_end_matches('\n'));
        assert_same_rows(&parse_table(leak(unterminated)), "no final newline");
        let crlf_unterminated = String::from(crlf.trim_end_matches("\r\n"));
        assert_same_rows(
            &parse_table(leak(crlf_unterminated)),
            "CR LF, no final newline",
        );
    }

    #[test]
    fn count_rows_counts_lines_with_text_after_the_header() {
        assert_eq!(count_rows(b"h\na\n"), 1, "one data line");
        assert_eq!(count_rows(b"h\na"), 1, "no final newline");
        assert_eq!(count_rows(b"h\r\na\r\n"), 1, "CR LF");
        assert_eq!(
            count_rows(b"\nh\n\na\r\n\r\nb"),
            2,
            "blank and CR-only lines"
        );
        assert_eq!(count_rows(TSV.as_bytes()), 29, "the embedded file");
    }

    #[test]
    fn eq_compares_every_byte() {
        assert!(eq(b"name\tambient", b"name\tambient"), "equal");
        assert!(!eq(b"abc", b"abd"), "last byte differs");
        assert!(!eq(b"xbc", b"abc"), "first byte differs");
        assert!(!eq(b"ab", b"abc"), "lengths differ");
        assert!(eq(b"", b""), "empty");
    }

    #[test]
    fn parse_decimal_reads_signs_and_decimals() {
        assert_eq!(parse_decimal(b"-0.5"), -0.5, "negative");
        assert_eq!(parse_decimal(b"-3"), -3.0, "negative integer");
        assert_eq!(parse_decimal(b"12.8"), 12.8, "correctly rounded 12.8");
        assert_eq!(parse_decimal(b"0.727811"), 0.727_811, "six decimals");
        assert_eq!(parse_decimal(b"7"), 7.0, "no point");
    }
}
