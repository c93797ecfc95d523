//! The llvmpipe harness's example scenes, rendered by `phong`, against the images llvmpipe
//! made from the same files: the two renderers must read every scene the same way.
//!
//! A different reading (a material name, an MTL default, a rotation convention, computed
//! against file normals, the uv-sphere layout) changes large areas of the image; rounding
//! differences between two correct rasterizers change a few pixels by one or two levels.
//! The thresholds separate the two.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Two correct renderers differ by float rounding (f32 on both sides, in a different
/// order): a value near a rounding boundary of `round(255·I)` lands one level apart.
const CHANNEL_TOLERANCE: u8 = 1;
/// The README's claim is "within 1/255": every channel of every pixel, so the scenes
/// must have no pixel above `CHANNEL_TOLERANCE` at all (measured on 2026-12-14: none, in
/// all six scenes; at most 0.16 % of the pixels differ by 1/255). A misread scene
/// changes tens of thousands of pixels by more; `a_misread_scene_fails_the_comparison`
/// requires at least `MISREAD_SHARE` of them, so that the comparison is known to see it.
const MISREAD_SHARE: f64 = 0.01;

fn data(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/harness")
        .join(rel)
}

/// The repository's own example scenes (`scenes/`) and the llvmpipe renders of them kept
/// by the renderer's peer tests.
fn repo_scene(name: &str) -> (PathBuf, PathBuf) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    (
        root.join(format!("scenes/{name}.json")),
        root.join(format!(
            "crates/phong-raster/tests/data/peer/ours_{name}.png"
        )),
    )
}

/// How far our render is from llvmpipe's.
#[derive(Debug, Clone, Copy)]
struct Off {
    /// Share of pixels differing by more than `CHANNEL_TOLERANCE` in some channel.
    share: f64,
    /// Largest channel difference of any pixel, in 1/255 units.
    max: u8,
}

/// The difference rendering `scene` (a harness example) with `extra` arguments.
fn share_off(scene: &str, extra: &[&str]) -> Off {
    share_off_files(
        scene,
        &data(&format!("{scene}.json")),
        &data(&format!("{scene}.png")),
        extra,
    )
}

fn share_off_files(scene: &str, json: &Path, reference: &Path, extra: &[&str]) -> Off {
    let tag: String = extra
        .concat()
        .chars()
        .filter(char::is_ascii_alphanumeric)
        .collect();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("harness-{scene}-{tag}.png"));
    let r = Command::new(env!("CARGO_BIN_EXE_phong"))
        .args(["render", "-q"])
        .args(extra)
        .arg("-o")
        .arg(&out)
        .arg(json)
        .output()
        .expect("the binary runs");
    assert!(
        r.status.success(),
        "{scene}: {}",
        String::from_utf8_lossy(&r.stderr)
    );
    let ours = image::open(&out).expect("our PNG").to_rgb8();
    let theirs = image::open(reference)
        .unwrap_or_else(|e| panic!("{}: {e}", reference.display()))
        .to_rgb8();
    assert_eq!(ours.dimensions(), theirs.dimensions(), "{scene}: size");
    let mut off = 0usize;
    let mut max = 0u8;
    for (a, b) in ours.pixels().zip(theirs.pixels()) {
        let d =
            a.0.iter()
                .zip(b.0.iter())
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap_or(0);
        max = max.max(d);
        if d > CHANNEL_TOLERANCE {
            off += 1;
        }
    }
    let share = off as f64 / f64::from(ours.width() * ours.height());
    eprintln!(
        "{scene} {extra:?}: {off} pixels off by more than {CHANNEL_TOLERANCE}/255 ({share:.5}), max {max}"
    );
    Off { share, max }
}

fn compare(scene: &str) {
    let off = share_off(scene, &[]);
    assert!(
        off.max <= CHANNEL_TOLERANCE,
        "{scene}: a channel differs by {}/255 (> {CHANNEL_TOLERANCE}/255) on {:.5} of the pixels",
        off.max,
        off.share
    );
}

#[test]
fn a_misread_scene_fails_the_comparison() {
    // The bunny scene asks for Blinn's half vector; (R·V)^n moves the highlights.
    let share = share_off("bunny_phong_blinn", &["--specular", "reflection"]).share;
    assert!(
        share > MISREAD_SHARE,
        "the comparison must see a different specular model: {share}"
    );
    // Gouraud read as Phong.
    let share = share_off("icosphere_gouraud", &["--shading", "phong"]).share;
    assert!(
        share > MISREAD_SHARE,
        "the comparison must see a different shading: {share}"
    );
}

#[test]
fn bunny_with_an_mtl_material_and_blinn_specular() {
    compare("bunny_phong_blinn");
}

#[test]
fn cornell_box_with_obj_materials_builtin_name_and_file_normals() {
    compare("cornell_mixed");
}

#[test]
fn icosphere_gouraud_with_a_builtin_material() {
    compare("icosphere_gouraud");
}

#[test]
fn repository_example_scenes() {
    for name in ["directional_flat", "multi_objects", "uvsphere_shiny"] {
        let (json, png) = repo_scene(name);
        let off = share_off_files(name, &json, &png, &[]);
        assert!(
            off.max <= CHANNEL_TOLERANCE,
            "scenes/{name}.json: a channel differs by {}/255 on {:.5} of the pixels",
            off.max,
            off.share
        );
    }
}
