//! The `phong` command's bad scene files (`crates/phong-cli/tests/data/bad/`), loaded
//! with the library: each error has the expected kind, names the file and the key, and
//! its location points at that key in the text.

use std::io;
use std::path::{Path, PathBuf};

use phong_scene::{ErrorKind, SceneError};

fn bad(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../phong-cli/tests/data/bad")
        .join(name)
}

fn load_err(name: &str) -> (SceneError, String) {
    let path = bad(name);
    let text = std::fs::read_to_string(&path).expect("test scene");
    match phong_scene::load(&path) {
        Ok(_) => panic!("{name} must be refused"),
        Err(e) => (e, text),
    }
}

/// The text at `e`'s location.
fn at_location<'t>(e: &SceneError, text: &'t str) -> &'t str {
    let l = e.location().unwrap_or_else(|| panic!("{e}: no location"));
    let line = text.lines().nth(l.line - 1).expect("the line exists");
    let start = line
        .char_indices()
        .nth(l.column - 1)
        .map_or(line.len(), |(i, _)| i);
    &line[start..]
}

#[test]
fn every_bad_file_has_its_kind_key_and_location() {
    use ErrorKind::*;
    let cases = [
        ("absurd_resolution.json", Invalid, Some("resolution")),
        ("broken_mtl.json", Asset, Some("objects[0].material.mtl")),
        ("broken_obj.json", Asset, Some("objects[0].mesh.path")),
        ("duplicate_key.json", Invalid, Some("camera.fovy_deg")),
        ("light_type.json", Invalid, Some("lights[0].type")),
        ("missing_camera_key.json", Invalid, Some("camera.far")),
        ("missing_mtl.json", Asset, Some("objects[0].material.mtl")),
        ("missing_obj.json", Asset, Some("objects[0].mesh.path")),
        ("mtl_name.json", Asset, Some("objects[0].material.name")),
        ("nan.json", Syntax, None),
        ("not_an_object.json", Invalid, None),
        (
            "scale_zero.json",
            Invalid,
            Some("objects[0].transform.scale"),
        ),
        ("truncated.json", Syntax, None),
        ("unknown_key.json", Invalid, Some("objects[0].trasform")),
        (
            "unknown_material.json",
            UnknownMaterial,
            Some("objects[0].material"),
        ),
        (
            "uv_sphere_params.json",
            Invalid,
            Some("objects[0].mesh.segments"),
        ),
        (
            "wrong_type.json",
            Invalid,
            Some("objects[0].transform.scale"),
        ),
        ("zero_resolution.json", Invalid, Some("resolution[0]")),
    ];
    for (name, kind, key) in cases {
        let (e, text) = load_err(name);
        assert_eq!(e.kind, kind, "{name}: {e}");
        assert_eq!(e.key.as_deref(), key, "{name}: {e}");
        assert!(e.file.ends_with(name), "{name}: names the file: {e}");
        assert!(e.to_string().starts_with(&e.file), "{name}: {e}");
        let here = at_location(&e, &text);
        match (kind, key) {
            (Syntax, _) => {}
            (_, None) => assert!(here.starts_with('['), "{name}: the document: {here}"),
            (_, Some(_)) if e.message.starts_with("required key is missing") => {
                assert!(
                    here.starts_with('{'),
                    "{name}: the object lacking it: {here}"
                );
            }
            (_, Some(k)) => {
                let last = k.rsplit('.').next().unwrap_or(k);
                let expected = match last.split_once('[') {
                    // `resolution[0]`: the element itself.
                    Some(_) => None,
                    None => Some(format!("\"{last}\"")),
                };
                if let Some(quoted) = expected {
                    assert!(here.starts_with(&quoted), "{name}: at {quoted}: {here}");
                } else {
                    assert!(
                        here.starts_with(|c: char| c.is_ascii_digit()),
                        "{name}: {here}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_duplicate_points_at_its_second_occurrence() {
    let (e, text) = load_err("duplicate_key.json");
    let l = e.location().expect("located");
    let (line, first) = text
        .lines()
        .enumerate()
        .find_map(|(i, t)| t.find("\"fovy_deg\"").map(|c| (i + 1, c + 1)))
        .expect("the key is there");
    assert!(
        (l.line, l.column) > (line, first),
        "{l} is after the first, at {line}:{first}"
    );
    assert!(
        at_location(&e, &text).starts_with("\"fovy_deg\": 60"),
        "the second"
    );
}

#[test]
fn a_syntax_error_has_the_json_parsers_position() {
    let (e, _) = load_err("truncated.json");
    let l = e.location().expect("located");
    assert!(
        e.message
            .contains(&format!("line {} column {}", l.line, l.column)),
        "the message and the location agree: {e} / {l}"
    );
}

#[test]
fn a_missing_scene_file_is_a_read_error() {
    let e = phong_scene::load("no/such/scene.json").expect_err("missing");
    assert_eq!(e.kind, ErrorKind::Read, "{e}");
    assert_eq!(
        e.to_string(),
        "no/such/scene.json: cannot read the scene file: no such file or directory",
        "message"
    );
    assert_eq!(e.location(), None, "no text, no location");
}

#[test]
fn a_resolver_error_other_than_not_found_is_reported_as_such() {
    let text = r#"{"resolution": [8, 8],
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 10},
      "objects": [{"mesh": {"path": "m.obj"}}]}"#;
    let denied =
        |_: &Path| -> io::Result<Vec<u8>> { Err(io::Error::from(io::ErrorKind::PermissionDenied)) };
    let e = phong_scene::parse(text, "s.json", Path::new("d"), denied).expect_err("denied");
    assert_eq!(e.kind, ErrorKind::Asset, "{e}");
    assert_eq!(
        e.to_string(),
        format!(
            "s.json: key 'objects[0].mesh.path': {}: cannot read: permission denied",
            Path::new("d").join("m.obj").display()
        ),
        "names the key and the file as resolved"
    );
    assert_eq!(
        e.location().map(|l| (l.line, l.column)),
        Some((3, 29)),
        "where the key is written"
    );
    let none = |p: &Path| -> io::Result<Vec<u8>> {
        Err(io::Error::new(
            io::ErrorKind::NotFound,
            p.display().to_string(),
        ))
    };
    let e = phong_scene::parse(text, "s.json", Path::new("d"), none).expect_err("missing");
    assert_eq!(
        e.to_string(),
        "s.json: key 'objects[0].mesh.path': OBJ file \"m.obj\" not found (paths are relative to the scene file)",
        "not found"
    );
}

#[test]
fn locations_are_one_based_even_at_the_end_of_the_text() {
    let none = |_: &Path| -> io::Result<Vec<u8>> { Err(io::ErrorKind::NotFound.into()) };
    for text in ["", "{\n", "{\"resolution\": [1, 2],\n"] {
        let e = phong_scene::parse(text, "s.json", Path::new(""), none).expect_err("truncated");
        assert_eq!(e.kind, ErrorKind::Syntax, "{e}");
        let l = e.location().expect("located");
        assert!(l.line >= 1 && l.column >= 1, "{text:?}: {l}");
    }
}
