//! Assertions on text: messages, reports, saved files.

/// Asserts that `haystack` contains `needle`; the panic names `what` and shows both.
///
/// # Panics
/// If `needle` is not in `haystack`.
#[track_caller]
pub fn assert_contains(haystack: &str, needle: &str, what: &str) {
    assert!(
        haystack.contains(needle),
        "{what}: {needle:?} missing from:\n{haystack}"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_present_needle_passes() {
        assert_contains("error: no such file", "no such", "message");
    }

    #[test]
    #[should_panic(expected = "message: \"absent\" missing from:\nerror: no such file")]
    fn a_missing_needle_fails_and_shows_both() {
        assert_contains("error: no such file", "absent", "message");
    }
}
