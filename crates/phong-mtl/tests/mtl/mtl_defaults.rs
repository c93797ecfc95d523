//! `MtlDefaults`: every row of its table, for both policies, and `parse_obj` applying it
//! to every library, each read once.

use glam::Vec3;
use phong_lighting::{Illum, Material};
use phong_mtl::{
    MtlDefaults, MtlMaterial, ObjOptions, Strictness, parse_mtl, parse_obj, xyz_to_linear_srgb,
};

fn one(text: &str) -> MtlMaterial {
    parse_mtl(text.as_bytes(), "t.mtl", Strictness::Lenient)
        .expect("valid MTL")
        .materials
        .remove(0)
}

/// The material and the warning messages under both policies: (grey, scene format).
fn both(m: &MtlMaterial) -> ((Material, Vec<String>), (Material, Vec<String>)) {
    let read = |d| {
        let (m, w) = m.to_material_with(d);
        (m, w.into_iter().map(|w| w.message).collect::<Vec<_>>())
    };
    (read(MtlDefaults::Grey), read(MtlDefaults::SceneFormat))
}

#[test]
fn a_block_without_statements_takes_each_policys_material() {
    let ((grey, gw), (scene, sw)) = both(&one("newmtl m\n"));
    assert_eq!(grey, Material::DEFAULT, "grey");
    assert_eq!(grey, MtlDefaults::Grey.material(), "grey policy");
    assert_eq!(scene, MtlDefaults::SceneFormat.material(), "scene policy");
    assert_eq!(
        (scene.ka, scene.kd, scene.ks, scene.ke),
        (Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
        "scene format: missing colours are 0"
    );
    assert_eq!(
        (scene.shininess, scene.illum),
        (1.0, Illum::Specular),
        "missing Ns is 1, illum 2"
    );
    assert!(gw.is_empty() && sw.is_empty(), "nothing to say");
    assert_eq!(MtlDefaults::default(), MtlDefaults::Grey, "the default");
    assert_eq!(
        one("newmtl m\nKd 1 0 0\n").to_material(),
        one("newmtl m\nKd 1 0 0\n").to_material_with(MtlDefaults::Grey),
        "to_material is the grey policy"
    );
}

#[test]
fn given_rgb_values_are_read_alike() {
    let text = "newmtl m\nKa 0.1 0.2 0.3\nKd 0.4\nKs 0.5 0.6 0.7\nNs 40\nillum 1\n";
    let ((grey, _), (scene, _)) = both(&one(text));
    assert_eq!(grey, scene, "only what is missing or unreadable differs");
    assert_eq!(grey.kd, Vec3::splat(0.4), "Kd r is r r r");
    assert_eq!(
        (grey.shininess, grey.illum),
        (40.0, Illum::Diffuse),
        "Ns, illum"
    );
}

#[test]
fn emission_is_kept_by_grey_and_ignored_by_the_scene_format() {
    let ((grey, gw), (scene, sw)) = both(&one("newmtl m\nKe 0.1 0.2 0.3\n"));
    assert_eq!(grey.ke, Vec3::new(0.1, 0.2, 0.3), "grey keeps Ke");
    assert_eq!(scene.ke, Vec3::ZERO, "the scene format has no emission");
    assert!(
        gw.is_empty() && sw.is_empty(),
        "nothing to say: {gw:?} {sw:?}"
    );
}

#[test]
fn xyz_colours_are_converted_or_refused_and_that_is_said() {
    let ((grey, gw), (scene, sw)) = both(&one("newmtl m\nKd xyz 0.5 0.4 0.3\n"));
    assert_eq!(
        grey.kd,
        xyz_to_linear_srgb(Vec3::new(0.5, 0.4, 0.3)),
        "grey converts"
    );
    assert_eq!(scene.kd, Vec3::ZERO, "the scene format reads no XYZ");
    assert!(
        gw.len() == 1 && gw[0].contains("converted to linear sRGB"),
        "{gw:?}"
    );
    assert!(
        sw.len() == 1 && sw[0].contains("is not read by the scene format"),
        "{sw:?}"
    );
}

#[test]
fn spectral_colours_take_the_missing_value() {
    let ((grey, gw), (scene, sw)) = both(&one("newmtl m\nKd spectral curve.rfl\n"));
    assert_eq!(grey.kd, Vec3::splat(0.8), "grey: the default Kd");
    assert_eq!(scene.kd, Vec3::ZERO, "scene format: 0");
    assert_eq!(
        (gw.len(), sw.len()),
        (1, 1),
        "said once each: {gw:?} {sw:?}"
    );
}

#[test]
fn what_the_phong_model_cannot_draw_is_said_alike() {
    let text = "newmtl m\nKd 1 1 1\nillum 5\nd 0.5\nmap_Kd t.png\n";
    let ((grey, gw), (scene, sw)) = both(&one(text));
    assert_eq!(
        (grey.illum, scene.illum),
        (Illum::Specular, Illum::Specular),
        "illum 5 → 2"
    );
    assert_eq!(gw, sw, "the same warnings");
    assert_eq!(gw.len(), 3, "illum, d, map: {gw:?}");
}

#[test]
fn a_negative_exponent_built_by_hand_is_zero_in_the_scene_format() {
    let m = MtlMaterial {
        ns: Some(-3.0),
        ..one("newmtl m\n")
    };
    let ((grey, _), (scene, _)) = both(&m);
    assert_eq!((grey.shininess, scene.shininess), (-3.0, 0.0), "Ns");
}

#[test]
fn parse_obj_reads_every_library_once_with_the_chosen_policy() {
    let obj = b"mtllib a.mtl b.mtl\nmtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n\
                usemtl x\nf 1 2 3\nusemtl y\nf 1 3 2\n";
    let a = b"newmtl x\nKd xyz 0.5\nKe 1 0 0\n".to_vec();
    let b = b"newmtl y\nKs 1 1 1\n".to_vec();
    for defaults in [MtlDefaults::Grey, MtlDefaults::SceneFormat] {
        let mut reads = Vec::new();
        let opts = ObjOptions {
            mtl_defaults: defaults,
            ..ObjOptions::default()
        };
        let model = parse_obj(obj, "t.obj", &opts, |lib| {
            reads.push(lib.to_owned());
            match lib {
                "a.mtl" => Ok(a.clone()),
                "b.mtl" => Ok(b.clone()),
                // `mtllib a.mtl b.mtl` is first tried as one name with a blank.
                _ => Err(std::io::Error::from(std::io::ErrorKind::NotFound)),
            }
        })
        .expect("loads");
        assert_eq!(
            reads,
            ["a.mtl b.mtl", "a.mtl", "b.mtl"],
            "each library read once"
        );
        let expect = |bytes: &[u8], file: &str| {
            let lib = parse_mtl(bytes, file, Strictness::Lenient).expect("valid");
            lib.materials[0].to_material_with(defaults)
        };
        let (x, xw) = expect(&a, "a.mtl");
        let (y, _) = expect(&b, "b.mtl");
        assert_eq!(model.materials[0], ("x".to_owned(), x), "{defaults:?}: x");
        assert_eq!(model.materials[1], ("y".to_owned(), y), "{defaults:?}: y");
        for w in &xw {
            assert!(
                model.warnings.contains(w),
                "{defaults:?}: the policy's warning {w} is the model's"
            );
        }
    }
}
