//! The `weighting` and `crease_deg` keys: checked with the key and its line:column,
//! applied as the format says (the expected vertex counts and normals are the geometry's,
//! worked out by hand, not the code's), and written back.

use std::io;
use std::path::Path;

use glam::Vec3;
use phong_math::NormalWeighting;
use phong_scene::{NormalsName, SceneFile};
use proptest::prelude::*;

/// A unit cube, 8 vertices, each side split into two triangles along a diagonal, wound
/// counter-clockwise seen from outside.
const CUBE: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
                    f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n\
                    f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

fn serve(path: &Path) -> io::Result<Vec<u8>> {
    match path.to_str() {
        Some("cube.obj") => Ok(CUBE.as_bytes().to_vec()),
        _ => Err(io::Error::new(
            io::ErrorKind::NotFound,
            path.display().to_string(),
        )),
    }
}

/// A scene with one object: `{"mesh": MESH, EXTRA}`.
fn scene(mesh: &str, extra: &str) -> String {
    format!(
        "{{\"resolution\": [48, 32],\n \"camera\": {{\"eye\": [2, 1.5, 3], \"target\": [0.5, 0.5, 0.5], \"up\": [0, 1, 0], \"fovy_deg\": 45, \"near\": 0.1, \"far\": 100}},\n \"objects\": [\n  {{\"mesh\": {mesh}{extra}}}]}}"
    )
}

const CUBE_MESH: &str = r#"{"path": "cube.obj"}"#;
const ICOSAHEDRON: &str = r#"{"generator": "icosphere", "level": 0}"#;

fn parse(text: &str) -> Result<SceneFile, phong_scene::SceneError> {
    SceneFile::parse(text, "s.json", Path::new(""))
}

/// The error of `text`, with its line and column.
fn err(text: &str) -> (String, (usize, usize)) {
    let e = parse(text).expect_err("must be refused");
    let at = e.location().map_or((0, 0), |l| (l.line, l.column));
    (e.to_string(), at)
}

fn built(text: &str) -> phong_scene::LoadedScene {
    phong_scene::parse(text, "s.json", Path::new(""), serve).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn defaults_are_uniform_and_no_splitting() {
    let f = parse(&scene(CUBE_MESH, "")).expect("parses");
    assert_eq!(
        f.objects[0].weighting,
        NormalWeighting::Uniform,
        "weighting"
    );
    assert_eq!(f.objects[0].crease_deg, None, "crease_deg");
    let w = built(&scene(CUBE_MESH, ""));
    assert_eq!(w.scene.meshes[0].positions.len(), 8, "one vertex per v");
    assert_eq!(w.objects[0].split_vertices, 0, "nothing split");
}

#[test]
fn every_weighting_word_parses_and_others_are_named() {
    for w in NormalWeighting::ALL {
        let f = parse(&scene(
            CUBE_MESH,
            &format!(", \"weighting\": \"{}\"", w.name()),
        ))
        .expect("parses");
        assert_eq!(f.objects[0].weighting, w, "{}", w.name());
    }
    let (e, at) = err(&scene(CUBE_MESH, ", \"weighting\": \"cotan\""));
    assert_eq!(
        e,
        "s.json: key 'objects[0].weighting': expected one of \"uniform\", \"area\", \"angle\", \"max\", got the string \"cotan\"",
        "unknown word"
    );
    assert_eq!(at, (4, 34), "the key's line and column");
    let (e, _) = err(&scene(CUBE_MESH, ", \"weighting\": \"Angle\""));
    assert!(
        e.contains("key 'objects[0].weighting'"),
        "words are exact: {e}"
    );
    let (e, _) = err(&scene(CUBE_MESH, ", \"weighting\": 2"));
    assert!(e.contains("got the number 2"), "{e}");
}

#[test]
fn crease_deg_is_checked_with_key_and_location() {
    for (value, message) in [
        ("0", "must be > 0, got 0"),
        ("-30", "must be > 0, got -30"),
        ("180.5", "must be at most 180, got 180.5"),
        ("\"30\"", "expected a finite number, got the string \"30\""),
        ("null", "expected a finite number, got null"),
    ] {
        let (e, at) = err(&scene(CUBE_MESH, &format!(", \"crease_deg\": {value}")));
        assert_eq!(
            e,
            format!("s.json: key 'objects[0].crease_deg': {message}"),
            "{value}"
        );
        assert_eq!(at, (4, 34), "{value}: located at the key");
    }
    for ok in ["180", "0.5", "30"] {
        let f = parse(&scene(CUBE_MESH, &format!(", \"crease_deg\": {ok}"))).expect(ok);
        assert_eq!(f.objects[0].crease_deg, ok.parse().ok(), "{ok}");
    }
    let (e, at) = err(&scene(
        CUBE_MESH,
        ", \"normals\": \"file\", \"crease_deg\": 30",
    ));
    assert_eq!(
        e,
        "s.json: key 'objects[0].crease_deg': needs normals \"computed\" (with \"file\" the OBJ's vn say where the edges are)",
        "file normals"
    );
    assert_eq!(at, (4, 53), "at crease_deg, not at normals");
    let (e, _) = err(&scene(CUBE_MESH, ", \"crease_dge\": 30"));
    assert!(e.contains("did you mean 'crease_deg'?"), "{e}");
}

/// The unit face normals of the cube's six sides.
const SIDES: [Vec3; 6] = [
    Vec3::X,
    Vec3::NEG_X,
    Vec3::Y,
    Vec3::NEG_Y,
    Vec3::Z,
    Vec3::NEG_Z,
];

#[test]
fn a_cube_split_at_30_degrees_has_24_vertices_with_the_side_normals() {
    for w in NormalWeighting::ALL {
        let text = scene(
            CUBE_MESH,
            &format!(", \"crease_deg\": 30, \"weighting\": \"{}\"", w.name()),
        );
        let loaded = built(&text);
        let m = &loaded.scene.meshes[0];
        assert_eq!(m.positions.len(), 24, "{}: 4 corners a side", w.name());
        assert_eq!(loaded.objects[0].split_vertices, 16, "8 + 16");
        assert_eq!(loaded.objects[0].vertices, 24, "counted in vertices");
        let normals = m.normals.as_ref().expect("computed");
        for (t, tri) in m.triangles.iter().enumerate() {
            // The side's normal: the triangle's own (its three corners lie in one side).
            let side = SIDES
                .iter()
                .find(|s| {
                    tri.iter()
                        .all(|&i| (m.positions[i as usize] - Vec3::splat(0.5)).dot(**s) == 0.5)
                })
                .unwrap_or_else(|| panic!("triangle {t} lies in no side"));
            for &i in tri {
                assert_eq!(normals[i as usize], *side, "{}: flat sides", w.name());
            }
        }
    }
}

#[test]
fn a_cube_split_at_90_or_more_stays_whole() {
    // Neighbouring sides meet at 90°: not sharper than 90, 120 or 180.
    for deg in ["90", "120", "180"] {
        let loaded = built(&scene(CUBE_MESH, &format!(", \"crease_deg\": {deg}")));
        assert_eq!(loaded.scene.meshes[0].positions.len(), 8, "{deg}");
        assert_eq!(loaded.objects[0].split_vertices, 0, "{deg}");
    }
    let loaded = built(&scene(CUBE_MESH, ", \"crease_deg\": 89.9"));
    assert_eq!(loaded.scene.meshes[0].positions.len(), 24, "just below 90");
}

#[test]
fn angle_weighting_gives_the_cube_corner_diagonal_whatever_the_triangulation() {
    // Tolerance: f32 normals of a sum computed in f64, a few ulps of 1.
    const TOL: f32 = 1e-6;
    let loaded = built(&scene(CUBE_MESH, ", \"weighting\": \"angle\""));
    let m = &loaded.scene.meshes[0];
    let normals = m.normals.as_ref().expect("computed");
    for (p, n) in m.positions.iter().zip(normals) {
        let diagonal = ((*p - Vec3::splat(0.5)) * 2.0).normalize();
        assert!((*n - diagonal).length() < TOL, "corner {p}: {n}");
    }
    // The uniform sum counts a side twice at the corners its diagonal reaches.
    let loaded = built(&scene(CUBE_MESH, ""));
    let m = &loaded.scene.meshes[0];
    let normals = m.normals.as_ref().expect("computed");
    let off = m
        .positions
        .iter()
        .zip(normals)
        .filter(|(p, n)| (**n - ((**p - Vec3::splat(0.5)) * 2.0).normalize()).length() > 0.05)
        .count();
    assert!(
        off >= 2,
        "uniform weighting leans towards doubled sides ({off} corners)"
    );
}

#[test]
fn the_icosahedron_splits_below_its_dihedral_angle_only() {
    // Neighbouring faces of a regular icosahedron: normals 41.81° apart (180° − 138.19°).
    let whole = built(&scene(ICOSAHEDRON, ", \"crease_deg\": 42"));
    assert_eq!(whole.scene.meshes[0].positions.len(), 12, "42° > 41.81°");
    let split = built(&scene(ICOSAHEDRON, ", \"crease_deg\": 41.5"));
    let m = &split.scene.meshes[0];
    assert_eq!(m.positions.len(), 60, "every face on its own");
    assert_eq!(split.objects[0].split_vertices, 48, "60 − 12");
    let normals = m.normals.as_ref().expect("computed");
    // Tolerance: a face normal from f32 positions, to f32 rounding.
    const TOL: f32 = 1e-6;
    for tri in &m.triangles {
        let [a, b, c] = tri.map(|i| m.positions[i as usize]);
        let face = (b - a).cross(c - a).normalize();
        for &i in tri {
            assert!((normals[i as usize] - face).length() < TOL, "flat faces");
        }
    }
}

#[test]
fn file_normals_fall_back_to_the_weighted_computed_ones() {
    // The cube has no vn: `file` falls back to computed normals, with the weighting.
    let file = built(&scene(
        CUBE_MESH,
        ", \"normals\": \"file\", \"weighting\": \"angle\"",
    ));
    assert_eq!(file.file.objects[0].normals, NormalsName::File, "file");
    let m = &file.scene.meshes[0];
    let normals = m.normals.as_ref().expect("fallback normals");
    const TOL: f32 = 1e-6;
    for (p, n) in m.positions.iter().zip(normals) {
        let diagonal = ((*p - Vec3::splat(0.5)) * 2.0).normalize();
        assert!((*n - diagonal).length() < TOL, "corner {p}: {n}");
    }
}

#[test]
fn the_keys_are_saved_and_read_back() {
    let text = scene(CUBE_MESH, ", \"weighting\": \"max\", \"crease_deg\": 37.5");
    let f = parse(&text).expect("parses");
    let saved = phong_scene::save(&f);
    assert!(saved.contains("\"weighting\": \"max\""), "{saved}");
    assert!(saved.contains("\"crease_deg\": 37.5"), "{saved}");
    assert_eq!(parse(&saved).expect("saved parses"), f, "the same scene");
    let plain = phong_scene::save(&parse(&scene(CUBE_MESH, "")).expect("parses"));
    assert!(
        plain.contains("\"weighting\": \"uniform\""),
        "every key explicit"
    );
    assert!(
        !plain.contains("crease_deg"),
        "absent stays absent: {plain}"
    );
}

proptest! {
    /// Whatever JSON value `weighting` or `crease_deg` gets, the scene parses with that
    /// value read as the format says, or the error blames that key, located at it.
    #[test]
    fn any_value_is_read_or_blamed_on_its_key(
        key in proptest::sample::select(vec!["weighting", "crease_deg"]),
        value in prop_oneof![
            Just("null".to_owned()),
            any::<bool>().prop_map(|b| b.to_string()),
            (-400.0f64..400.0).prop_map(|x| format!("{x:?}")),
            (-400i64..400).prop_map(|i| i.to_string()),
            "[a-z]{0,8}".prop_map(|s| format!("{s:?}")),
            proptest::sample::select(vec!["\"uniform\"", "\"area\"", "\"angle\"", "\"max\"", "[]", "{}"])
                .prop_map(str::to_owned),
        ],
    ) {
        let text = scene(CUBE_MESH, &format!(", \"{key}\": {value}"));
        match parse(&text) {
            Ok(f) => {
                let o = &f.objects[0];
                if key == "weighting" {
                    let word = value.trim_matches('"');
                    prop_assert_eq!(Some(o.weighting), NormalWeighting::from_name(word));
                } else {
                    let deg: f64 = value.parse().map_err(|_| {
                        TestCaseError::fail(format!("{value} accepted"))
                    })?;
                    prop_assert!(deg > 0.0 && deg <= 180.0, "{}", deg);
                    prop_assert_eq!(o.crease_deg, Some(deg));
                }
            }
            Err(e) => {
                let expected = format!("objects[0].{key}");
                prop_assert_eq!(e.key.as_deref(), Some(expected.as_str()));
                let at = e.location().map(|l| (l.line, l.column));
                prop_assert_eq!(at, Some((4, 34)), "{}", e);
            }
        }
    }
}
