//! The built-in materials table against the TSV text it is parsed from.

use phong_lighting::{Illum, Material, builtin_materials, closest_material_names};

const TSV: &str = include_str!("../data/materials-opengl.tsv");

/// The data lines of the TSV, split into fields.
fn rows() -> Vec<Vec<&'static str>> {
    TSV.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split('\t').collect())
        .collect()
}

/// Every material of the table (`$table`, of `$material`s in `$t`) against its TSV
/// row, field by field, exactly: the table is parsed from the TSV text in the type's
/// own precision, so a value may not differ by even one unit in the last place.
macro_rules! round_trip_test {
    ($name:ident, $t:ty, $table:expr, $material:ty) => {
        #[test]
        fn $name() {
            let table = $table;
            let rows = rows();
            assert_eq!(table.len(), rows.len(), "one material per data line");
            assert_eq!(table.len(), 29, "29 materials (SOURCES.md)");
            for (entry, row) in table.iter().zip(&rows) {
                let f = |i: usize| -> $t { row[i].parse().expect("numeric column") };
                let e = entry.name;
                assert_eq!(e, row[0], "name");
                let m = &entry.material;
                assert_eq!(m.ka.to_array(), [f(1), f(2), f(3)], "ambient of {e}");
                assert_eq!(m.kd.to_array(), [f(4), f(5), f(6)], "diffuse of {e}");
                assert_eq!(m.ks.to_array(), [f(7), f(8), f(9)], "specular of {e}");
                assert_eq!(m.shininess, f(10), "shininess_gl of {e}");
                assert_eq!(entry.alpha, [f(12); 3], "alpha of {e}");
                assert_eq!(m.ke.to_array(), [0.0; 3], "no emission in {e}");
                assert_eq!(m.illum, Illum::Specular, "illum 2 in {e}");
                assert_eq!(<$material>::named(e), Some(*m), "lookup by the table name");
            }
        }
    };
}

round_trip_test!(
    every_row_round_trips_exactly_f32,
    f32,
    builtin_materials(),
    Material
);
round_trip_test!(
    every_row_round_trips_exactly_f64,
    f64,
    phong_lighting::f64::builtin_materials(),
    phong_lighting::f64::Material
);

/// GL shininess = fraction × 128 (teapots.c); the fraction column is rounded in the TSV.
#[test]
fn shininess_gl_is_128_times_the_fraction() {
    // The SIGGRAPH-only rows give the GL value to 5–10 significant digits.
    const REL: f64 = 1e-5;
    for row in rows() {
        let gl: f64 = row[10].parse().expect("shininess_gl");
        let fraction: f64 = row[11].parse().expect("shininess_fraction");
        assert!(
            ((gl - 128.0 * fraction) / gl).abs() < REL,
            "{}: {gl} vs 128·{fraction}",
            row[0]
        );
    }
}

#[test]
fn the_lectures_twelve_are_present() {
    for name in [
        "Emerald",
        "Jade",
        "Obsidian",
        "Pearl",
        "Ruby",
        "Turquoise",
        "Black Plastic",
        "Black Rubber",
        "Brass",
        "Bronze",
        "Polished Bronze",
        "Chrome",
    ] {
        assert!(Material::named(name).is_some(), "{name}");
    }
}

#[test]
fn lookup_is_case_insensitive_with_separators_alike() {
    let expected = Material::named("polished bronze").expect("in the table");
    for spelling in [
        "Polished Bronze",
        "Polished-Bronze",
        "POLISHED_BRONZE",
        "polished_bronze",
    ] {
        assert_eq!(Material::named(spelling), Some(expected), "{spelling}");
    }
    assert_eq!(expected.ka.x, 0.25, "ambient red of polished bronze");
    for not_a_name in [
        "",
        " polished bronze",
        "polished  bronze",
        "polishedbronze",
        "bronze ",
    ] {
        assert_eq!(Material::named(not_a_name), None, "{not_a_name:?}");
    }
    // Non-ASCII input: no match, no panic.
    assert_eq!(Material::named("jadé"), None, "non-ASCII");
    assert_eq!(
        Material::named("JADE"),
        Material::named("jade"),
        "upper case"
    );
}

#[test]
fn suggestions() {
    assert_eq!(
        closest_material_names("jade", 3)[0],
        "jade",
        "exact match first"
    );
    assert_eq!(
        closest_material_names("Gren-Plastic", 1),
        ["green plastic"],
        "one edit"
    );
    assert_eq!(
        closest_material_names("emrald", 2)[0],
        "emerald",
        "one deletion"
    );
    assert!(closest_material_names("jade", 0).is_empty(), "k = 0");
    assert!(
        closest_material_names("", 5).is_empty(),
        "nothing is close to nothing"
    );
    let plastics = closest_material_names("plastic", 10);
    assert!(plastics.len() <= 10, "at most k");
    assert!(
        plastics.iter().all(|n| n.ends_with("plastic")),
        "{plastics:?}"
    );
    // Long and non-ASCII input must not panic.
    let long = "x".repeat(10_000);
    assert!(
        closest_material_names(&long, 3).is_empty(),
        "far from everything"
    );
    let _ = closest_material_names("ruby\u{1F48E}", 3);
    assert_eq!(
        phong_lighting::f64::closest_material_names("rubby", 1),
        ["ruby"],
        "the same function in f64"
    );
}

#[test]
fn every_name_suggests_itself_first() {
    for entry in builtin_materials() {
        let upper = entry.name.to_uppercase().replace(' ', "-");
        assert_eq!(closest_material_names(&upper, 1), [entry.name], "{upper}");
    }
}

/// Extra letters in the query cost one edit each (Levenshtein deletions):
/// a table name followed by twelve more letters is 12 edits from it, beyond
/// the `max(2, |candidate|/2)` cut-off, so it is not suggested; with two
/// extra letters it is, at distance 2.
#[test]
fn extra_letters_in_the_query_each_cost_an_edit() {
    let far = closest_material_names("jadejadejadejade", 5);
    assert!(!far.contains(&"jade"), "12 deletions from jade: {far:?}");
    let near = closest_material_names("jadeee", 5);
    assert_eq!(
        near.first(),
        Some(&"jade"),
        "2 deletions from jade: {near:?}"
    );
}

/// The cut-off `max(2, |candidate|/2)` at work on long names, where it is
/// more than 2: "polished bronze" (15 bytes, cut-off 7) is suggested for a
/// query 3 edits away, and "yellow plastic" (14 bytes, cut-off 7) for a
/// query exactly 7 edits away ("yellow-": delete "plastic") but not for one
/// 8 edits away ("yellow"); "yellow rubber" (13 bytes, cut-off 6) likewise
/// at 6 and 7 edits. A cut-off of 2 for every name would suggest none of
/// these.
#[test]
fn long_names_are_suggested_up_to_half_their_length_in_edits() {
    let all = builtin_materials().len();
    assert_eq!(
        closest_material_names("polshd bronz", 1),
        ["polished bronze"],
        "3 edits from polished bronze, within its cut-off 7"
    );
    let at_cut_off = closest_material_names("yellow-", all);
    assert!(
        at_cut_off.contains(&"yellow plastic"),
        "7 edits from yellow plastic, its cut-off: {at_cut_off:?}"
    );
    assert!(
        at_cut_off.contains(&"yellow rubber"),
        "6 edits from yellow rubber, its cut-off: {at_cut_off:?}"
    );
    let beyond = closest_material_names("yellow", all);
    assert!(
        !beyond.contains(&"yellow plastic") && !beyond.contains(&"yellow rubber"),
        "8 and 7 edits, one beyond each cut-off: {beyond:?}"
    );
}
