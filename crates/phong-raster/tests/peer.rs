//! Our renders of the llvmpipe harness' three project scenes, and of the
//! repository's example scenes, against llvmpipe's own images
//! (`tests/data/peer/`, see `tests/data/README.md`).
//!
//! The scene files are read with `phong-scene` (a dev-dependency), as the
//! `phong` command reads them: the harness' scenes from
//! `tests/data/peer/<name>.json`, whose paths point into the harness'
//! folders, through a resolver that serves the file of that name from
//! `tests/data/`; the repository's `scenes/*.json` straight from disk. The
//! thresholds are the issue's: mean |d| ≤ 0.5/255 and at most 0.1 % of pixels
//! with a channel off by more than 2/255 (silhouette pixels included), and the
//! README's: no channel of any pixel off by more than 1/255 (measured: at most
//! 1/255, on at most 0.16 % of the pixels). On failure our image and an
//! expected | diff | ours strip are written to `target/peer/`.

mod common;

use std::path::{Path, PathBuf};

use phong_raster::{RenderOptions, Scene, Shading, render};
use phong_scene::LoadedScene;

/// The thresholds.
const MAX_MEAN_ABS: f64 = 0.5 / 255.0;
const MAX_OFF_FRACTION: f64 = 0.001;
const OFF_LIMIT: u8 = 2;
/// The README's claim, "to within 1/255": the largest channel difference of
/// any pixel, in 1/255 units.
const MAX_ABS: u8 = 1;

fn data(name: &str) -> std::path::PathBuf {
    common::tests_dir().join("data").join(name)
}

fn check_against_llvmpipe(name: &str, scene: &Scene, options: &RenderOptions) {
    assert_eq!(
        (options.width, options.height),
        (640, 480),
        "{name}: the llvmpipe images are 640×480"
    );
    let frame = render(scene, options).expect("the peer scenes are valid");
    let ours = common::Rgb8::from_frame(&frame);
    let theirs =
        common::Rgb8::load(&data(&format!("peer/{name}.png"))).expect("the llvmpipe image");
    let d = common::diff(&theirs, &ours, OFF_LIMIT);
    let d1 = common::diff(&theirs, &ours, 0);
    eprintln!(
        "{name}: mean |d| {:.4}/255, max {}/255, pixels > 2/255: {} ({:.3} %), pixels differing at all: {} ({:.3} %)",
        d.mean_abs * 255.0,
        d.max_abs,
        d.over,
        100.0 * d.over_fraction(),
        d1.over,
        100.0 * d1.over_fraction()
    );
    if d.mean_abs > MAX_MEAN_ABS || d.over_fraction() > MAX_OFF_FRACTION || d.max_abs > MAX_ABS {
        let dir = common::target_dir().join("peer");
        ours.save(&dir.join(format!("{name}.ours.png")));
        common::write_strip(&dir.join(format!("{name}.strip.png")), &theirs, &ours);
        panic!(
            "{name}: differs from llvmpipe beyond the thresholds (mean ≤ 0.5/255, ≤ 0.1 % over 2/255, max ≤ 1/255): {d:?}; \
             see {}",
            dir.display()
        );
    }
}

/// A harness scene, `tests/data/peer/<name>.json`: each file it names is served
/// from `tests/data/` by its file name.
fn harness_scene(name: &str) -> LoadedScene {
    let path = data(&format!("peer/{name}.json"));
    let text = std::fs::read_to_string(&path).expect("the harness scene");
    let serve = |p: &Path| {
        let file = p.file_name().expect("a file name");
        std::fs::read(data(&file.to_string_lossy()))
    };
    let loaded = phong_scene::parse(&text, &format!("{name}.json"), Path::new(""), serve)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(loaded.warnings.is_empty(), "{name}: {:?}", loaded.warnings);
    loaded
}

/// The repository's `scenes/<name>.json`, read as the `phong` command reads it.
fn repo_scene(name: &str) -> LoadedScene {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../scenes/{name}.json"));
    let loaded = phong_scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(loaded.warnings.is_empty(), "{name}: {:?}", loaded.warnings);
    loaded
}

/// `icosphere_gouraud.json`: icosphere level 2, "ruby", computed normals,
/// Gouraud, textbook specular.
#[test]
fn icosphere_gouraud_matches_llvmpipe() {
    let s = harness_scene("icosphere_gouraud");
    assert_eq!(s.options.shading, Shading::Gouraud, "read as written");
    check_against_llvmpipe("icosphere_gouraud", &s.scene, &s.options);
}

/// `bunny_phong_blinn.json`: the bunny rotated 30° about y, `example.mtl`
/// "clay", Phong shading with Blinn's half vector, three lights.
#[test]
fn bunny_phong_blinn_matches_llvmpipe() {
    let s = harness_scene("bunny_phong_blinn");
    assert_eq!(s.scene.lights.len(), 3, "three lights");
    check_against_llvmpipe("bunny_phong_blinn", &s.scene, &s.options);
}

/// `cornell_mixed.json`: the Cornell box OBJ with its own five materials
/// (scaled, rotated 180° about y, translated), an icosphere 4 in "Polished
/// Bronze" (computed normals) and a 16×32 UV sphere with an inline material
/// and `file` (exact) normals; Phong, textbook specular.
#[test]
fn cornell_mixed_matches_llvmpipe() {
    let s = harness_scene("cornell_mixed");
    assert_eq!(s.scene.meshes.len(), 3, "three objects");
    check_against_llvmpipe("cornell_mixed", &s.scene, &s.options);
}

/// `scenes/directional_flat.json`: icosphere 3 in "emerald", rotated,
/// flat shading under one directional light.
#[test]
fn our_directional_flat_matches_llvmpipe() {
    let s = repo_scene("directional_flat");
    check_against_llvmpipe("ours_directional_flat", &s.scene, &s.options);
}

/// `scenes/uvsphere_shiny.json`: a 32×64 UV sphere with exact normals and
/// shininess 500 under two point lights, Phong shading.
#[test]
fn our_uvsphere_shiny_matches_llvmpipe() {
    let s = repo_scene("uvsphere_shiny");
    check_against_llvmpipe("ours_uvsphere_shiny", &s.scene, &s.options);
}

/// `scenes/multi_objects.json`: the bunny in "clay", an icosphere 3 in
/// "jade" (computed normals) and a 12×24 UV sphere in "polished bronze"
/// (exact normals, rotated), Gouraud with the half vector.
#[test]
fn our_multi_objects_matches_llvmpipe() {
    let s = repo_scene("multi_objects");
    check_against_llvmpipe("ours_multi_objects", &s.scene, &s.options);
}
