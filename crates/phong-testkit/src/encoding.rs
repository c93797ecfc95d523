//! Test input in other text encodings.

/// `text` as UTF-16 with a byte-order mark: big-endian (`FE FF`) or little-endian
/// (`FF FE`), as Windows tools write it.
pub fn utf16_with_bom(text: &str, big_endian: bool) -> Vec<u8> {
    let mut out = if big_endian {
        vec![0xFE, 0xFF]
    } else {
        vec![0xFF, 0xFE]
    };
    for u in text.encode_utf16() {
        out.extend(if big_endian {
            u.to_be_bytes()
        } else {
            u.to_le_bytes()
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_and_byte_orders_are_the_standard_ones() {
        // "é" is U+00E9; "𝄞" is the surrogate pair D834 DD1E.
        assert_eq!(utf16_with_bom("é", true), [0xFE, 0xFF, 0x00, 0xE9], "BE");
        assert_eq!(utf16_with_bom("é", false), [0xFF, 0xFE, 0xE9, 0x00], "LE");
        assert_eq!(
            utf16_with_bom("𝄞", true),
            [0xFE, 0xFF, 0xD8, 0x34, 0xDD, 0x1E],
            "a surrogate pair"
        );
    }
}
