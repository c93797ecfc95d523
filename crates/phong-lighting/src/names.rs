//! Material names: normalised comparison and "did you mean" suggestions.

use alloc::vec::Vec;

use crate::table::{RAW, ROWS};

/// The byte a name is compared by: ASCII lower case, with `-`, `_` and space
/// all mapped to a space.
#[inline]
const fn fold(b: u8) -> u8 {
    match b {
        b'-' | b'_' => b' ',
        _ => b.to_ascii_lowercase(),
    }
}

/// Whether `query` names `table_name` (case-insensitive, `-`, `_` and space alike).
pub(crate) fn same_name(query: &str, table_name: &str) -> bool {
    query.len() == table_name.len()
        && query
            .bytes()
            .zip(table_name.bytes())
            .all(|(a, b)| fold(a) == fold(b))
}

/// Index of the built-in material called `name`, if any.
pub(crate) fn find(name: &str) -> Option<usize> {
    RAW.iter().position(|row| same_name(name, row.name))
}

/// Longest table name the distance computation supports (all are far shorter).
const MAX_NAME: usize = 64;

/// Levenshtein distance between `query` and `candidate` after [`fold`]ing both
/// (unit cost for insertion, deletion, substitution; bytes, so a non-ASCII
/// character counts as several edits). O(|query|·|candidate|) time, no allocation.
fn distance(query: &str, candidate: &str) -> usize {
    let cand = candidate.as_bytes();
    debug_assert!(cand.len() < MAX_NAME, "table names are short");
    let m = cand.len().min(MAX_NAME - 1);
    let mut row = [0usize; MAX_NAME];
    for (j, slot) in row.iter_mut().enumerate().take(m + 1) {
        *slot = j;
    }
    for (i, q) in query.bytes().enumerate() {
        let q = fold(q);
        let mut diagonal = row[0];
        row[0] = i + 1;
        for j in 1..=m {
            let above = row[j];
            let substitution = diagonal + usize::from(fold(cand[j - 1]) != q);
            row[j] = substitution.min(above + 1).min(row[j - 1] + 1);
            diagonal = above;
        }
    }
    row[m]
}

/// Up to `k` built-in material names closest to `name`, best first, for
/// "did you mean …?" messages.
///
/// ```text
/// d(name, candidate) = Levenshtein distance of the names folded to ASCII lower
///                      case with `-`, `_` and space alike
/// kept when d ≤ max(2, |candidate| / 2); sorted by d, ties in table order
/// ```
///
/// An exact match (d = 0) comes first. Names that share too little with the
/// query are left out, so the result may be empty; `k = 0` gives an empty list.
/// The same names are returned by the f64 module (it is one function).
///
/// ```
/// use phong_lighting::closest_material_names;
/// assert_eq!(closest_material_names("Polished Bronz", 1), ["polished bronze"]);
/// assert!(closest_material_names("xyzzy-plugh-quux", 3).is_empty());
/// ```
#[must_use]
pub fn closest_material_names(name: &str, k: usize) -> Vec<&'static str> {
    let mut scored: Vec<(usize, usize)> = RAW
        .iter()
        .enumerate()
        .filter_map(|(index, row)| {
            let d = distance(name, row.name);
            (d <= (row.name.len() / 2).max(2)).then_some((d, index))
        })
        .collect();
    scored.sort_unstable();
    scored.truncate(k);
    debug_assert!(scored.len() <= ROWS, "at most one entry per row");
    scored
        .into_iter()
        .map(|(_, index)| RAW[index].name)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_known_values() {
        assert_eq!(distance("kitten", "sitting"), 3, "classic example");
        assert_eq!(distance("", "jade"), 4, "insert all");
        assert_eq!(distance("jade", ""), 4, "delete all");
        assert_eq!(distance("Polished-Bronze", "polished bronze"), 0, "folded");
        assert_eq!(
            distance("gren plastic", "green plastic"),
            1,
            "one insertion"
        );
    }

    #[test]
    fn same_name_folds_separators_and_case() {
        assert!(same_name("POLISHED_bronze", "polished bronze"), "folded");
        assert!(
            !same_name("polished  bronze", "polished bronze"),
            "no collapsing"
        );
        assert!(
            !same_name("polishedbronze", "polished bronze"),
            "separator needed"
        );
    }
}
