//! The hard cases of the MTL parser, one named test each, on the files in
//! `tests/data` (see its README for their sources). Expected values are
//! read off the files' text.

use glam::Vec3;
use phong_lighting::{Illum, Material};
use phong_mtl::{
    Channel, ColorSpec, Dissolve, MapKind, MtlError, MtlLibrary, ReflectionType, Severity,
    Strictness, parse_mtl, xyz_to_linear_srgb,
};
use phong_testkit::utf16_with_bom;

fn data(name: &str) -> Vec<u8> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn lenient(name: &str) -> MtlLibrary {
    parse_mtl(&data(name), name, Strictness::Lenient).unwrap_or_else(|e| panic!("{e}"))
}

fn strict(name: &str) -> Result<MtlLibrary, phong_mtl::MtlErrors> {
    parse_mtl(&data(name), name, Strictness::Strict)
}

fn rgb(r: f32, g: f32, b: f32) -> Option<ColorSpec> {
    Some(ColorSpec::Rgb(Vec3::new(r, g, b)))
}

fn dissolve(factor: f32, halo: bool) -> Option<Dissolve> {
    Some(Dissolve { factor, halo })
}

#[test]
fn pippo_values_are_exact() {
    let lib = strict("pippo.mtl").expect("valid file");
    assert!(lib.warnings.is_empty(), "{:?}", lib.warnings);
    let names: Vec<_> = lib.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["red", "blue"], "names in order");
    let red = &lib.materials[0];
    assert_eq!(red.ka, rgb(0.4, 0.4, 0.4), "Ka");
    assert_eq!(red.kd, rgb(0.3, 0.0, 0.0), "Kd");
    assert_eq!(red.ks, rgb(0.3, 0.3, 0.3), "Ks");
    assert_eq!(red.illum, Some(2), "illum");
    assert_eq!(red.ns, Some(60.0), "Ns");
    let (m, w) = red.to_material();
    assert!(w.is_empty(), "{w:?}");
    assert_eq!(
        m,
        Material {
            ka: Vec3::splat(0.4),
            kd: Vec3::new(0.3, 0.0, 0.0),
            ks: Vec3::splat(0.3),
            ke: Vec3::ZERO,
            shininess: 60.0,
            illum: Illum::Specular,
        },
        "converted"
    );
}

#[test]
fn error_names_file_line_column_statement() {
    let text = b"# 1\n# 2\n# 3\nnewmtl a\n\n\nKd 0,3 0 0\n";
    let err = parse_mtl(text, "pippo.mtl", Strictness::Lenient).expect_err("0,3 is not a number");
    assert_eq!(
        err.to_string(),
        "pippo.mtl:7:4: Kd: expected a number, found \"0,3\"",
        "the issue's example"
    );
    assert!(matches!(err.errors[0], MtlError::Malformed(_)), "malformed");
}

#[test]
fn all_errors_are_reported() {
    let text = b"newmtl a\nKd x 0 0\nNs y\nillum z\nKs 1 1\nnewmtl\n";
    let err = parse_mtl(text, "m.mtl", Strictness::Lenient).expect_err("five bad lines");
    let lines: Vec<u32> = err
        .errors
        .iter()
        .filter_map(|e| e.diagnostic().map(|d| d.line))
        .collect();
    assert_eq!(lines, [2, 3, 4, 5, 6], "{err}");
    assert_eq!(err.library.materials.len(), 1, "what could be read is kept");
}

#[test]
fn kd_with_one_value_means_grey() {
    // tobj 4.0.5 panics on this file.
    let lib = strict("kd_one.mtl").expect("valid per the spec");
    assert_eq!(lib.materials[0].kd, rgb(0.5, 0.5, 0.5), "g = b = r");
    for text in [&b"Kd"[..], b"newmtl a\nKd", b"newmtl a\nKd\n", b"Kd 0.5"] {
        let _ = parse_mtl(text, "short.mtl", Strictness::Lenient);
    }
    let err = parse_mtl(b"newmtl a\nKd\n", "k.mtl", Strictness::Lenient).expect_err("bare Kd");
    assert_eq!(
        err.errors[0].diagnostic().map(|d| (d.line, d.column)),
        Some((2, 1)),
        "{err}"
    );
}

#[test]
fn kd_malformed_points_at_the_bad_token() {
    let err = strict("kd_malformed.mtl").expect_err("abc");
    assert_eq!(
        err.to_string(),
        "kd_malformed.mtl:2:8: Kd: expected a number, found \"abc\"",
        "message"
    );
    let err =
        parse_mtl(b"newmtl a\nKd 1 2\n", "two.mtl", Strictness::Lenient).expect_err("2 values");
    assert_eq!(
        err.to_string(),
        "two.mtl:2:6: Kd: expected 1 or 3 values, found 2",
        "count"
    );
}

#[test]
fn spectral_and_xyz_forms_are_kept() {
    let lib = strict("spectral_xyz.mtl").expect("spec forms");
    let m = &lib.materials[0];
    assert_eq!(
        m.ka,
        Some(ColorSpec::Spectral {
            file: "ident.rfl".into(),
            factor: 1.0
        }),
        "spectral"
    );
    assert_eq!(m.kd, Some(ColorSpec::Xyz(Vec3::splat(0.5))), "xyz");
    let (mat, warnings) = m.to_material();
    assert_eq!(
        mat.ka,
        Material::default().ka,
        "spectral falls back to the default"
    );
    assert_eq!(
        mat.kd,
        xyz_to_linear_srgb(Vec3::splat(0.5)),
        "xyz converted"
    );
    assert_eq!(warnings.len(), 2, "one warning per form: {warnings:?}");
    let one = parse_mtl(
        b"newmtl a\nKd xyz 0.25\nKs spectral s.rfl 2\n",
        "x.mtl",
        Strictness::Strict,
    )
    .expect("short forms");
    assert_eq!(
        one.materials[0].kd,
        Some(ColorSpec::Xyz(Vec3::splat(0.25))),
        "y = z = x"
    );
    assert_eq!(
        one.materials[0].ks,
        Some(ColorSpec::Spectral {
            file: "s.rfl".into(),
            factor: 2.0
        }),
        "factor"
    );
}

#[test]
fn dissolve_halo_and_tr() {
    let halo = strict("d_halo.mtl").expect("d -halo");
    assert_eq!(halo.materials[0].d, dissolve(0.5, true), "halo");
    let both = strict("d_and_tr.mtl").expect("d and Tr");
    assert_eq!(both.materials[0].d, dissolve(0.75, false), "d");
    assert_eq!(both.materials[0].tr, Some(0.5), "Tr kept as written");
}

#[test]
fn illum_written_as_a_decimal() {
    let lib = lenient("illum_float.mtl");
    assert_eq!(lib.materials[0].illum, Some(2), "read as 2");
    assert_eq!(lib.warnings.len(), 1, "with a warning");
    assert!(
        strict("illum_float.mtl").is_err(),
        "an error in strict mode"
    );
}

#[test]
fn illum_fallbacks() {
    for (n, want, warns) in [
        (0, Illum::Color, 0),
        (1, Illum::Diffuse, 0),
        (2, Illum::Specular, 0),
        (3, Illum::Specular, 1),
        (7, Illum::Specular, 1),
        (10, Illum::Specular, 1),
    ] {
        let text = format!("newmtl a\nillum {n}\n");
        let lib = parse_mtl(text.as_bytes(), "i.mtl", Strictness::Strict).expect("in range");
        let (m, w) = lib.materials[0].to_material();
        assert_eq!(m.illum, want, "illum {n}");
        assert_eq!(w.len(), warns, "illum {n}: {w:?}");
    }
    let err = parse_mtl(b"newmtl a\nillum 11\n", "i.mtl", Strictness::Strict).expect_err("11");
    assert!(
        matches!(err.errors[0], MtlError::OutOfRange(_)),
        "out of range"
    );
    let lib = parse_mtl(b"newmtl a\nillum 11\n", "i.mtl", Strictness::Lenient).expect("clamped");
    assert_eq!(lib.materials[0].illum, Some(10), "clamped to 10");
}

/// Lenient mode clamps a value outside the spec's range with a warning that
/// names the bound; strict mode makes the same problem an out-of-range error.
#[test]
fn out_of_range_values_name_the_bound_they_are_clamped_to() {
    for (statement, warning) in [
        ("Ns -5", "2:4: Ns: -5 is below the minimum 0; clamped to 0"),
        (
            "Ni 0",
            "2:4: Ni: 0 is below the minimum 0.001; clamped to 0.001",
        ),
        (
            "Ni 20",
            "2:4: Ni: 20 is above the maximum 10; clamped to 10",
        ),
        (
            "Tr 1.5",
            "2:4: Tr: 1.5 is above the maximum 1; clamped to 1",
        ),
        (
            "d -0.5",
            "2:3: d: -0.5 is below the minimum 0; clamped to 0",
        ),
        (
            "Kd 1 -2 0",
            "2:6: Kd: -2 is below the minimum 0; clamped to 0",
        ),
        (
            "illum -1",
            "2:7: illum: -1 is below the minimum 0; clamped to 0",
        ),
        (
            "illum 11",
            "2:7: illum: 11 is above the maximum 10; clamped to 10",
        ),
        (
            "illum 99999999999",
            "2:7: illum: 99999999999 is above the maximum 10; clamped to 10",
        ),
    ] {
        let text = format!("newmtl a\n{statement}\n");
        let lib = parse_mtl(text.as_bytes(), "r.mtl", Strictness::Lenient).expect(statement);
        let warnings: Vec<String> = lib.warnings.iter().map(ToString::to_string).collect();
        assert_eq!(warnings, [format!("r.mtl:{warning}")], "{statement}");
        assert!(
            lib.warnings.iter().all(|w| w.severity == Severity::Warning),
            "{statement}: a clamp in lenient mode is a warning, not an error"
        );
        let err = parse_mtl(text.as_bytes(), "r.mtl", Strictness::Strict).expect_err(statement);
        let (problem, _) = warning.split_once(';').expect("problem; action");
        assert_eq!(err.to_string(), format!("r.mtl:{problem}"), "{statement}");
        assert!(
            matches!(err.errors[..], [MtlError::OutOfRange(_)]),
            "{statement}: {err}"
        );
    }
}

#[test]
fn nan_infinity_and_negative_values() {
    for mode in [Strictness::Strict, Strictness::Lenient] {
        let err = parse_mtl(&data("nan.mtl"), "nan.mtl", mode).expect_err("NaN");
        assert_eq!(
            err.errors[0].to_string(),
            "nan.mtl:2:4: Kd: expected a finite number, found \"NaN\"",
            "{mode:?}"
        );
    }
    let strict = parse_mtl(&data("nan.mtl"), "nan.mtl", Strictness::Strict).expect_err("Ns -5");
    assert!(
        matches!(strict.errors[1], MtlError::OutOfRange(_)),
        "{strict}"
    );
    let lenient = parse_mtl(
        b"newmtl a\nKd -0.5 0.5 2\nNs -5\n",
        "n.mtl",
        Strictness::Lenient,
    )
    .expect("clamped");
    assert_eq!(
        lenient.materials[0].kd,
        rgb(0.0, 0.5, 2.0),
        "negative clamped, > 1 kept"
    );
    assert_eq!(lenient.materials[0].ns, Some(0.0), "Ns clamped");
    assert_eq!(lenient.warnings.len(), 2, "{:?}", lenient.warnings);
}

#[test]
fn latin1_name_is_converted_with_a_warning() {
    let lib = strict("latin1.mtl").expect("a name may be lossy");
    assert_eq!(lib.materials[0].name, "caf\u{fffd}", "lossy");
    assert_eq!(lib.warnings.len(), 1, "warned");
    assert_eq!(lib.materials[0].kd, rgb(1.0, 0.0, 0.0), "the rest is read");
    let err = parse_mtl(b"newmtl a\nKd 1\xe9 0 0\n", "b.mtl", Strictness::Lenient)
        .expect_err("a number with a bad byte");
    assert_eq!(err.errors.len(), 1, "{err}");
}

#[test]
fn texture_options_are_parsed() {
    let lib = strict("map_opts.mtl").expect("options");
    let map = lib.materials[0].map(MapKind::Diffuse).expect("map_Kd");
    assert_eq!(map.file, "tex.png", "file");
    assert_eq!(map.options.scale, Some(Vec3::ONE), "-s");
    assert_eq!(map.options.offset, Some(Vec3::ZERO), "-o");
    assert_eq!(map.options.clamp, Some(true), "-clamp");

    let lib = lenient("texture-options-issue-85.mtl");
    let bm2 = &lib.materials[1];
    let bump = bm2.map(MapKind::Bump).expect("map_bump");
    assert_eq!(bump.file, "bumpmap2.jpg", "options after the file name");
    assert_eq!(
        bump.options.bump_multiplier,
        Some(1.5),
        "-bm after the name"
    );
    assert_eq!(bump.options.channel, Some(Channel::Red), "-imfchan");
    assert_eq!(
        bm2.map(MapKind::Shininess).map(|m| m.options.range),
        Some(Some([0.1, 0.3])),
        "-mm"
    );
    let bm3 = &lib.materials[2];
    assert_eq!(
        bm3.map(MapKind::Displacement)
            .and_then(|m| m.options.reflection_type),
        Some(ReflectionType::CubeBack),
        "-type"
    );
    let default = &lib.materials[0];
    assert_eq!(
        default.map(MapKind::Specular).and_then(|m| m.options.scale),
        Some(Vec3::new(0.1, 0.2, 1.0)),
        "missing w of -s is 1"
    );
}

#[test]
fn spec_full_statement_list_keeps_everything() {
    let lib = strict("spec_full_statement_list.mtl").expect("the spec's sample");
    assert!(lib.warnings.is_empty(), "{:?}", lib.warnings);
    let m = &lib.materials[0];
    assert_eq!(m.tf, rgb(0.9885, 0.9885, 0.9885), "Tf");
    assert_eq!(m.illum, Some(6), "illum");
    assert_eq!(m.d, dissolve(0.66, true), "d -halo");
    assert_eq!(m.sharpness, Some(60.0), "sharpness");
    assert_eq!(m.ni, Some(1.19713), "Ni");
    assert_eq!(
        m.maps.len(),
        9,
        "map_Ka Kd Ks Ns d, disp, decal, bump, refl"
    );
    let refl = m.map(MapKind::Reflection).expect("refl");
    assert_eq!(
        refl.options.reflection_type,
        Some(ReflectionType::Sphere),
        "type"
    );
    assert_eq!(refl.file, "clouds.mpc", "refl file");
    assert_eq!(
        m.map(MapKind::Bump).and_then(|b| b.options.bump_multiplier),
        Some(1.0),
        "-bm"
    );
    assert_eq!(
        m.map(MapKind::Displacement).and_then(|b| b.options.scale),
        Some(Vec3::new(1.0, 1.0, 0.5)),
        "disp -s"
    );
    let (_, w) = m.to_material();
    // illum 6, Tf, d -halo 0.66, maps.
    assert_eq!(w.len(), 4, "{w:?}");
}

#[test]
fn keyword_case_tabs_crlf_comments() {
    let case = lenient("case.mtl");
    assert_eq!(case.materials[0].kd, rgb(1.0, 0.0, 0.0), "KD");
    assert_eq!(case.materials[0].ka, rgb(1.0, 1.0, 1.0), "ka");
    assert_eq!(case.warnings.len(), 2, "both respelled");
    assert_eq!(
        lenient("tabs.mtl").materials[0].kd,
        rgb(1.0, 0.0, 0.0),
        "tabs"
    );
    let crlf = lenient("crlf.mtl");
    assert_eq!(
        (crlf.materials[0].name.as_str(), crlf.materials[0].ns),
        ("a", Some(10.0)),
        "CRLF"
    );
    let comments = strict("comments.mtl").expect("comments");
    assert_eq!(
        comments.materials[0].kd,
        rgb(1.0, 0.0, 0.0),
        "inline comment"
    );
}

#[test]
fn duplicate_names_and_statements_before_newmtl() {
    let dup = lenient("dup_names.mtl");
    assert_eq!(dup.materials.len(), 2, "both kept");
    assert_eq!(
        dup.get("a").and_then(|m| m.kd.clone()),
        rgb(0.0, 1.0, 0.0),
        "the later wins"
    );
    assert!(strict("dup_names.mtl").is_err(), "strict");
    let before = lenient("props_before_newmtl.mtl");
    assert_eq!(before.materials[0].kd, None, "ignored");
    assert_eq!(before.materials[0].ks, rgb(1.0, 1.0, 1.0), "after newmtl");
    assert!(strict("props_before_newmtl.mtl").is_err(), "strict");
    for mode in [Strictness::Strict, Strictness::Lenient] {
        assert!(
            parse_mtl(&data("empty_name.mtl"), "e.mtl", mode).is_err(),
            "{mode:?}"
        );
    }
}

#[test]
fn exporter_files() {
    let fuze = strict("fuze.obj.mtl").expect("MeshLab");
    let m = &fuze.materials[0];
    assert_eq!(m.name, "a-super-duper-material", "tab-separated name");
    assert_eq!(
        m.map(MapKind::Diffuse).map(|t| t.file.as_str()),
        Some("fuze uv.jpg"),
        "blank in name"
    );
    assert_eq!(m.tr, Some(1.0), "Tr kept, not interpreted");
    let rabbit = strict("rabbit.mtl").expect("Wings 3D");
    assert_eq!(rabbit.materials[0].kd, rgb(1.0, 0.0, 1.0), "Kd");
    let r#box = strict("box.mtl").expect("Blender");
    assert_eq!(r#box.materials[0].ns, Some(323.999_994), "Ns");
    assert_eq!(r#box.materials[0].ni, Some(1.45), "Ni");
    let spec = lenient("spec_examples.mtl");
    assert_eq!(spec.materials.len(), 16, "16 examples");
    let pbr = lenient("pbr-mat-ext.mtl");
    assert_eq!(pbr.materials[0].unknown.len(), 11, "PBR statements kept");
    assert!(
        pbr.warnings.iter().all(|w| w.severity == Severity::Warning),
        "warnings"
    );
}

#[test]
fn missing_statements_take_the_defaults() {
    let lib = strict("map_ns.mtl").expect("valid");
    let (m, w) = lib.materials[0].to_material();
    let d = Material::default();
    assert_eq!(
        (m.ka, m.ks, m.ke, m.illum),
        (d.ka, d.ks, d.ke, d.illum),
        "defaults"
    );
    assert_eq!((m.kd, m.shininess), (Vec3::X, 10.0), "given");
    assert_eq!(w.len(), 1, "the map is not applied: {w:?}");
}

#[test]
fn load_mtl_reports_io_errors_and_names_the_path() {
    let missing =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/no_such_file.mtl");
    let err = phong_mtl::load_mtl(&missing, Strictness::Lenient).expect_err("missing");
    assert!(matches!(err.errors[0], MtlError::Io { .. }), "{err}");
    assert!(
        err.to_string().contains("no_such_file.mtl: cannot read"),
        "{err}"
    );
    let ok = phong_mtl::load_mtl(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/pippo.mtl"),
        Strictness::Strict,
    )
    .expect("readable");
    assert_eq!(ok.materials.len(), 2, "both materials");
}

#[test]
fn utf16_mtl_with_bom_reads_like_utf8() {
    let text = "newmtl red\r\nKd 1 0 0\r\nNs 60\r\n";
    for big_endian in [false, true] {
        let b = utf16_with_bom(text, big_endian);
        let lib = parse_mtl(&b, "u16.mtl", Strictness::Strict).expect("UTF-16 is read");
        assert_eq!(lib.materials[0].name, "red", "big-endian {big_endian}");
        assert_eq!(lib.materials[0].kd, rgb(1.0, 0.0, 0.0), "Kd");
        assert_eq!(lib.materials[0].ns, Some(60.0), "Ns");
    }
}

#[test]
fn utf32_mtl_is_named() {
    let b = [0u8, 0, 0xFE, 0xFF, 0, 0, 0, b'K'];
    let err = parse_mtl(&b, "u32.mtl", Strictness::Lenient).expect_err("UTF-32");
    assert_eq!(
        err.errors[0].to_string(),
        "u32.mtl: the file is UTF-32 (big-endian), which is not read; save it as UTF-8 (or UTF-16)"
    );
}

#[test]
fn number_beyond_f32_says_too_large() {
    let err = parse_mtl(b"newmtl a\nNs 1e39\n", "big.mtl", Strictness::Lenient).expect_err("1e39");
    assert_eq!(
        err.errors[0].to_string(),
        "big.mtl:2:4: Ns: the number \"1e39\" is too large: values are 32-bit floats, at most ±3.4028235e38"
    );
}
