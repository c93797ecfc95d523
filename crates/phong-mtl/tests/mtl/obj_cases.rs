//! The hard cases of the OBJ loader, one named test each, on the files in
//! `tests/data` (see its README for their sources).

use glam::Vec3;
use phong_math::NormalWeighting;
use phong_mtl::{
    MaterialRun, Normals, ObjError, ObjModel, ObjOptions, Strictness, load_obj, parse_obj,
};
use phong_testkit::utf16_with_bom as utf16;

fn path(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn load(name: &str) -> ObjModel {
    load_obj(path(name), &ObjOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// Asserts that the file `name` loads to the triangles `expected`; `what`
/// names the case.
fn assert_triangles(name: &str, expected: &[[u32; 3]], what: &str) {
    assert_eq!(load(name).triangles, expected, "{name}: {what}");
}

fn strict() -> ObjOptions {
    ObjOptions {
        strictness: Strictness::Strict,
        ..ObjOptions::default()
    }
}

fn error(name: &str) -> String {
    match load_obj(path(name), &ObjOptions::default()) {
        Ok(_) => panic!("{name} should fail"),
        Err(e) => e.to_string(),
    }
}

/// Unit normals from a cross product and a normalisation of small
/// integer vectors: a few f32 roundings of 6e-8 each.
const NORMAL_TOL: f32 = 1e-6;

fn no_mtl(_: &str) -> std::io::Result<Vec<u8>> {
    Err(std::io::ErrorKind::NotFound.into())
}

#[test]
fn pippo_has_two_runs() {
    let m = load("pippo.obj");
    assert_eq!(m.positions.len(), 4, "4 v");
    assert_eq!(m.triangles, [[0, 1, 2], [1, 3, 2]], "triangles");
    let names: Vec<_> = m.materials.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["red", "blue"], "materials");
    assert_eq!(
        m.runs,
        [
            MaterialRun {
                first: 0,
                count: 1,
                material: Some(0)
            },
            MaterialRun {
                first: 1,
                count: 1,
                material: Some(1)
            }
        ],
        "runs"
    );
    assert_eq!(m.materials[1].1.kd, Vec3::new(0.0, 0.0, 0.3), "blue Kd");
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
}

#[test]
fn polygons_are_fans_from_the_first_vertex() {
    assert_triangles("obj_quad.obj", &[[0, 1, 2], [0, 2, 3]], "quad");
    let pentagon = [[0, 1, 2], [0, 2, 3], [0, 3, 4]];
    assert_triangles("obj_pentagon.obj", &pentagon, "pentagon");
    // Concave at vertex 4 (index 3): the fan from vertex 1 still covers the
    // outline here, because vertex 1 sees every other vertex.
    assert_triangles("obj_concave_pentagon.obj", &pentagon, "concave: same fan");
}

#[test]
fn negative_indices() {
    assert_triangles("obj_negative_indices.obj", &[[0, 1, 2]], "relative");
    let e = error("obj_negative_index_out_of_range.obj");
    assert!(
        e.contains("obj_negative_index_out_of_range.obj:4:3: f: relative vertex index -4"),
        "{e}"
    );
}

#[test]
fn bad_indices_are_errors_with_line_and_column() {
    let e = error("obj_index_zero.obj");
    assert!(
        e.contains("obj_index_zero.obj:4:3: f: vertex index 0"),
        "{e}"
    );
    let e = error("obj_float_index.obj");
    assert!(
        e.contains("obj_float_index.obj:4:3: f: expected an integer vertex index, found \"1.0\""),
        "{e}"
    );
    let e = error("obj_normal_index_too_big.obj");
    assert!(
        e.contains("obj_normal_index_too_big.obj:5:8: f: normal index 2 is out of range"),
        "{e}"
    );
    let e = error("obj_normal_index_zero.obj");
    assert_eq!(e.lines().count(), 3, "every corner: {e}");
    let e = error("obj_normal_negative_out_of_range.obj");
    assert!(e.contains(":5:3: f: relative normal index -5"), "{e}");
}

/// A corner with three slashes, or with nothing before its first one, is
/// not one of the four corner forms: the error says so and quotes it.
#[test]
fn corners_of_no_known_form_are_errors() {
    for corner in ["1/2/3/4", "/2", "//3", "1//3/"] {
        let text = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1 {corner} 3\n");
        let e = match parse_obj(text.as_bytes(), "c.obj", &ObjOptions::default(), no_mtl) {
            Ok(_) => panic!("{corner}: should fail"),
            Err(e) => e.to_string(),
        };
        let want = format!("c.obj:6:5: f: expected v, v/vt, v//vn or v/vt/vn, found \"{corner}\"");
        assert!(e.contains(&want), "{corner}: {e}");
    }
}

#[test]
fn normal_indices_without_normals_are_dropped_in_lenient_mode() {
    let m = load("smoothing-group-two-squares.obj");
    assert!(
        m.normal_indices.iter().flatten().all(Option::is_none),
        "no normals"
    );
    assert_eq!(m.warnings.len(), 1, "one warning: {:?}", m.warnings);
    assert!(
        load_obj(path("smoothing-group-two-squares.obj"), &strict()).is_err(),
        "strict"
    );
    assert_eq!(m.smoothing_groups, [1, 1, 1], "one `s 1` before both faces");
}

#[test]
fn mixed_normals_keep_none() {
    let m = load("obj_mixed_normals.obj");
    assert_eq!(m.normals, [Vec3::Z], "one vn");
    assert_eq!(
        m.normal_indices,
        [[Some(0); 3], [None; 3]],
        "second face has none"
    );
}

#[test]
fn computed_normals() {
    let opts = ObjOptions {
        normals: Normals::Computed(NormalWeighting::Uniform),
        ..ObjOptions::default()
    };
    let m = load_obj(path("obj_mixed_normals.obj"), &opts).expect("loads");
    assert_eq!(m.normals, [Vec3::Z; 4], "flat square, counter-clockwise");
    assert_eq!(
        m.normal_indices[1],
        [Some(1), Some(3), Some(2)],
        "per position"
    );
}

#[test]
fn smoothing_groups() {
    assert_eq!(
        load("obj_smoothing_groups.obj").smoothing_groups,
        [1, 0],
        "s 1, s off"
    );
}

#[test]
fn usemtl_cases() {
    let before = load("obj_usemtl_before_mtllib.obj");
    assert_eq!(
        before.runs[0].material,
        Some(0),
        "usemtl before mtllib resolves"
    );
    let tab = load("obj_usemtl_tab.obj");
    assert_eq!(tab.runs[0].material, Some(0), "usemtl<TAB>red");
    let unknown = load("obj_usemtl_unknown.obj");
    assert_eq!(unknown.runs[0].material, None, "default material");
    assert!(
        unknown.warnings[0]
            .to_string()
            .contains("obj_usemtl_unknown.obj:5:8: usemtl: unknown material \"green\""),
        "{:?}",
        unknown.warnings
    );
}

#[test]
fn missing_mtl_is_a_warning_naming_it() {
    let m = load("obj_missing_mtl.obj");
    assert!(
        m.warnings[0]
            .message
            .contains("\"does_not_exist.mtl\" not found"),
        "{:?}",
        m.warnings
    );
    assert_eq!(m.runs[0].material, None, "default material");
}

#[test]
fn mtl_errors_fail_strict_and_warn_lenient() {
    let m = load("obj_mtl_parse_error.obj");
    assert!(
        m.warnings
            .iter()
            .any(|w| w.to_string().starts_with("kd_malformed.mtl:2:8: Kd:")),
        "{:?}",
        m.warnings
    );
    assert_eq!(m.runs[0].material, Some(0), "material a, without its Kd");
    match load_obj(path("obj_mtl_parse_error.obj"), &strict()) {
        Err(ObjError::Mtl(e)) => assert!(e.to_string().contains("kd_malformed.mtl:2:8"), "{e}"),
        other => panic!("expected an MTL error, got {other:?}"),
    }
}

#[test]
fn two_libraries_on_one_line() {
    let m = load("obj_mtllib_two_files.obj");
    assert_eq!(
        m.materials.len(),
        3,
        "red, blue from pippo.mtl, a from kd_one.mtl"
    );
    assert_eq!(m.runs[0].material, Some(0), "red");
}

#[test]
fn line_continuation_and_w() {
    assert_triangles("obj_line_continuation.obj", &[[0, 1, 2]], "joined");
    let w = load("obj_vertex_w.obj");
    assert_eq!(
        w.positions[3],
        Vec3::new(1.0, 1.0, 0.0),
        "w ignored, not divided"
    );
    assert_eq!(w.warnings.len(), 1, "{:?}", w.warnings);
}

#[test]
fn empty_nan_and_garbage_files_are_errors() {
    let opts = ObjOptions::default();
    let e = parse_obj(b"", "empty.obj", &opts, no_mtl).expect_err("empty");
    assert!(e.to_string().starts_with("empty.obj:1: no faces"), "{e}");
    let e = parse_obj(
        b"v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n",
        "nan.obj",
        &opts,
        no_mtl,
    )
    .expect_err("NaN");
    assert_eq!(
        e.to_string(),
        "nan.obj:3:3: v: expected a finite number, found \"nan\"",
        "NaN"
    );
    let e = parse_obj(b"v 0 0\nf 1 1 1\n", "short.obj", &opts, no_mtl).expect_err("2 values");
    assert!(
        e.to_string()
            .starts_with("short.obj:1:1: v: expected 3 numbers, found 2"),
        "{e}"
    );
    let e = parse_obj(b"\xff\xfe\x00garbage\n", "bin.obj", &opts, no_mtl).expect_err("binary");
    assert!(e.to_string().contains("bin.obj"), "{e}");
}

#[test]
fn real_files() {
    let r#box = load("box.obj");
    assert_eq!(
        (r#box.positions.len(), r#box.triangles.len()),
        (8, 12),
        "Blender cube"
    );
    assert_eq!(r#box.runs.len(), 2, "two materials");
    assert!(
        r#box.normal_indices.iter().flatten().all(Option::is_some),
        "file normals"
    );
    let cornell = load("cornell_box.obj");
    assert_eq!(
        (cornell.triangles.len(), cornell.materials.len()),
        (36, 5),
        "cornell box"
    );
    let covered: u32 = cornell.runs.iter().map(|r| r.count).sum();
    assert_eq!(covered, 36, "runs cover all triangles");
}

#[test]
fn runs_merge_consecutive_faces_of_one_material() {
    let obj = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl a\nf 1 2 3\n\
usemtl nope\nf 1 2 3\nusemtl b\nf 1 2 3\nf 1 2 3\n";
    let mtl = b"newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n";
    let m = parse_obj(
        obj,
        "runs.obj",
        &ObjOptions::default(),
        |_| Ok(mtl.to_vec()),
    )
    .expect("loads");
    assert_eq!(
        m.runs,
        [
            MaterialRun {
                first: 0,
                count: 2,
                material: Some(0)
            },
            MaterialRun {
                first: 2,
                count: 1,
                material: None
            },
            MaterialRun {
                first: 3,
                count: 2,
                material: Some(1)
            },
        ],
        "runs"
    );
    assert_eq!(
        m.warnings.len(),
        1,
        "one unknown material: {:?}",
        m.warnings
    );
}

#[test]
fn smoothing_groups_make_hard_edges() {
    // Two triangles meeting at 90° along the edge v1–v2; face normals
    // (v2−v1)×(v4−v1) = −z and (v3−v1)×(v2−v1) = +y.
    let fold = |s1: &str, s2: &str| {
        format!("v 0 0 0\nv 1 0 0\nv 0 0 1\nv 0 -1 0\ns {s1}\nf 1 2 4\ns {s2}\nf 1 3 2\n")
    };
    let opts = ObjOptions {
        normals: Normals::SmoothingGroups(NormalWeighting::Uniform),
        ..ObjOptions::default()
    };
    let normal = |m: &ObjModel, t: usize, c: usize| {
        m.normals[m.normal_indices[t][c].expect("computed") as usize]
    };
    let same = parse_obj(fold("1", "1").as_bytes(), "fold.obj", &opts, no_mtl).expect("loads");
    let hard = parse_obj(fold("1", "2").as_bytes(), "fold.obj", &opts, no_mtl).expect("loads");
    let flat = parse_obj(fold("off", "off").as_bytes(), "fold.obj", &opts, no_mtl).expect("loads");
    let n0 = normal(&hard, 0, 0);
    let n1 = normal(&hard, 1, 0);
    assert!(
        (n0.dot(n1)).abs() < NORMAL_TOL,
        "hard edge: the two face normals, 90° apart: {n0} {n1}"
    );
    let shared = normal(&same, 0, 0);
    assert_eq!(
        shared,
        normal(&same, 1, 0),
        "one group: vertex 1 shares one normal"
    );
    let expect = (n0 + n1).normalize();
    assert!(
        (shared - expect).length() < NORMAL_TOL,
        "uniform average of the two faces: {shared} vs {expect}"
    );
    assert_eq!(normal(&flat, 0, 0), n0, "group 0 is flat");
    assert_eq!(normal(&flat, 1, 2), n1, "group 0 is flat");
    assert_eq!(flat.normals.len(), 6, "three normals per flat triangle");
    assert_eq!(hard.positions.len(), 4, "positions stay one per v");
}

#[test]
fn utf16_obj_with_bom_reads_like_utf8() {
    // As Windows tools write it: BOM, CRLF, a material library in UTF-16 too.
    let obj =
        "# exported\r\nmtllib m.mtl\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nusemtl red\r\nf 1 2 3\r\n";
    let mtl = utf16("newmtl red\r\nKd 1 0 0\r\n", true);
    for big_endian in [false, true] {
        let m = parse_obj(
            &utf16(obj, big_endian),
            "u16.obj",
            &ObjOptions::default(),
            |_| Ok(mtl.clone()),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(m.triangles, [[0, 1, 2]], "big-endian {big_endian}");
        assert_eq!(m.positions[1], Vec3::X, "big-endian {big_endian}");
        assert_eq!(m.materials[0].1.kd, Vec3::X, "the UTF-16 MTL is read too");
        assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    }
    // Line numbers are those of the text: the bad number on line 4 is reported there.
    let bad = utf16("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 1 x 0\nf 1 2 3\n", false);
    let err = parse_obj(&bad, "u16.obj", &ObjOptions::default(), no_mtl).expect_err("x");
    assert_eq!(
        err.to_string(),
        "u16.obj:4:5: v: expected a number, found \"x\"",
        "line and column in the decoded text"
    );
}

#[test]
fn utf32_obj_is_named_not_nothing_to_draw() {
    let mut b = vec![0xFF, 0xFE, 0, 0];
    for c in "v 0 0 0\n".chars() {
        b.extend((c as u32).to_le_bytes());
    }
    let err = parse_obj(&b, "u32.obj", &ObjOptions::default(), no_mtl).expect_err("UTF-32");
    assert_eq!(
        err.to_string(),
        "u32.obj: the file is UTF-32 (little-endian), which is not read; save it as UTF-8 (or UTF-16)"
    );
}

#[test]
fn coordinate_beyond_f32_says_too_large_not_infinite() {
    let obj = b"v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let err = parse_obj(obj, "big.obj", &ObjOptions::default(), no_mtl).expect_err("1e39");
    assert_eq!(
        err.to_string(),
        "big.obj:1:3: v: the number \"1e39\" is too large: values are 32-bit floats, at most ±3.4028235e38"
    );
    // The largest f32 itself is accepted; a literal infinity keeps its message.
    let ok = b"v 3.4028235e38 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    assert!(
        parse_obj(ok, "max.obj", &ObjOptions::default(), no_mtl).is_ok(),
        "f32::MAX"
    );
    let inf = b"v inf 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let err = parse_obj(inf, "inf.obj", &ObjOptions::default(), no_mtl).expect_err("inf");
    assert_eq!(
        err.to_string(),
        "inf.obj:1:3: v: expected a finite number, found \"inf\""
    );
}
