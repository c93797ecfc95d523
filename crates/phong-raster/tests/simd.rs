//! Every instruction-set path against the others and against the scalar
//! reference, and the reusable renderer against `render`.
//!
//! The lane paths (baseline, AVX2, AVX-512) run the same operations in the
//! same order without fused multiply-adds, so their images must be equal
//! bit for bit on every CPU. Against `SimdPath::Scalar` (one scalar `shade`
//! per pixel) they are equal bit for bit except for `SpecularPower::Powf`,
//! where the lanes' polynomial power carries the bound of
//! `phong_lighting::shade_lanes`.

mod common;

use common::max_difference;
use glam::Vec3;
use phong_lighting::{Light, Material, SpecularModel, SpecularPower};
use phong_raster::{
    Camera, Frame, Mesh, RenderError, RenderOptions, Renderer, Scene, Shading, SimdPath, icosphere,
    render, uv_sphere,
};
use proptest::prelude::*;

/// `shade_lanes`' bound for `Powf` (Σ|ks·Il|·7.1ε + 2 ULP of |I|) with
/// |ks| ≤ 1, Σ Il ≤ 2 and |I| ≤ 1 after the clamp, plus the clamp's and the
/// interpolation's exact agreement: 20ε is above it.
const POWF_LANES_TOL: f32 = 20.0 * f32::EPSILON;

fn camera() -> Camera {
    Camera {
        eye: Vec3::new(0.3, 0.4, 3.2),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fovy_deg: 40.0,
        near: 0.1,
        far: 100.0,
    }
}

/// Two spheres with two materials (one run each), a shiny one and a dull
/// one, two point lights and a directional light, a non-zero background.
fn scene(n: f32) -> Scene {
    let mut a = icosphere(3);
    let mut b = uv_sphere(12, 24);
    for p in &mut a.positions {
        *p = *p * 0.8 + Vec3::new(-0.6, 0.0, 0.0);
    }
    for p in &mut b.positions {
        *p = *p * 0.7 + Vec3::new(0.7, 0.1, -0.4);
    }
    // One mesh, two materials: the runs change inside tiles.
    let offset = u32::try_from(a.positions.len()).expect("small mesh");
    let mut mesh = Mesh {
        positions: [a.positions, b.positions].concat(),
        normals: Some([a.normals.expect("exact"), b.normals.expect("exact")].concat()),
        triangles: a.triangles.clone(),
        runs: vec![],
    };
    let first_b = u32::try_from(mesh.triangles.len()).expect("small mesh");
    mesh.triangles
        .extend(b.triangles.iter().map(|t| t.map(|i| i + offset)));
    let count_b = u32::try_from(b.triangles.len()).expect("small mesh");
    mesh.runs = vec![common::run(0, first_b, 0), common::run(first_b, count_b, 1)];
    Scene {
        camera: camera(),
        background: Vec3::new(0.05, 0.1, 0.15),
        ambient: Vec3::splat(0.2),
        lights: vec![
            Light::Point {
                position: Vec3::new(3.0, 3.0, 4.0),
                intensity: Vec3::splat(0.8),
            },
            Light::Point {
                position: Vec3::new(-2.0, 0.5, 2.0),
                intensity: Vec3::new(0.3, 0.25, 0.4),
            },
            Light::Directional {
                to_light: Vec3::new(0.0, 1.0, 0.3),
                intensity: Vec3::splat(0.15),
            },
        ],
        materials: vec![
            Material {
                ks: Vec3::splat(0.7),
                shininess: n,
                ..Material::default()
            },
            Material {
                kd: Vec3::new(0.3, 0.6, 0.2),
                ks: Vec3::splat(0.4),
                shininess: 12.0,
                ..Material::default()
            },
        ],
        meshes: vec![mesh],
    }
}

fn options(shading: Shading, specular: SpecularModel, power: SpecularPower) -> RenderOptions {
    RenderOptions {
        width: 160,
        height: 120,
        shading,
        specular,
        power,
        ..RenderOptions::default()
    }
}

/// Phong shading, the reflection model and `powf`: the options of the
/// tests that need one frame.
fn phong_options() -> RenderOptions {
    options(
        Shading::Phong,
        SpecularModel::Reflection,
        SpecularPower::Powf,
    )
}

fn frame(scene: &Scene, o: &RenderOptions, simd: SimdPath) -> Frame {
    render(scene, &RenderOptions { simd, ..*o }).expect("renders")
}

fn bits(f: &Frame) -> Vec<[u32; 3]> {
    f.color
        .iter()
        .map(|c| c.to_array().map(f32::to_bits))
        .collect()
}

const SHADINGS: [Shading; 4] = [
    Shading::Flat,
    Shading::Gouraud,
    Shading::Phong,
    Shading::PhongSlerp,
];

#[test]
fn resolve_names_and_availability() {
    assert_ne!(SimdPath::Auto.resolve(), SimdPath::Auto, "auto resolves");
    assert_eq!(
        SimdPath::Scalar.resolve(),
        SimdPath::Scalar,
        "scalar always runs"
    );
    assert_eq!(
        SimdPath::Baseline.resolve(),
        SimdPath::Baseline,
        "baseline always runs"
    );
    for p in SimdPath::ALL {
        assert_eq!(SimdPath::from_name(p.name()), Some(p), "{p:?} round-trips");
        assert!(
            p.resolve().is_available(),
            "{p:?} resolves to an available path"
        );
    }
    assert_eq!(SimdPath::from_name("sse9"), None, "unknown name");
    let stats = render(
        &scene(50.0),
        &options(
            Shading::Phong,
            SpecularModel::Reflection,
            SpecularPower::Powf,
        ),
    )
    .expect("renders")
    .stats;
    assert_eq!(
        stats.simd,
        SimdPath::Auto.resolve(),
        "the stats name the path that ran"
    );
}

/// Every lane path gives the baseline's image bit for bit, for every
/// technique, specular model and power.
#[test]
fn every_lane_path_is_bit_identical() {
    let s = scene(80.0);
    let paths: Vec<SimdPath> = SimdPath::ALL
        .into_iter()
        .filter(|p| *p != SimdPath::Scalar && p.is_available())
        .collect();
    assert!(
        paths.contains(&SimdPath::Baseline),
        "the baseline is always there"
    );
    for shading in SHADINGS {
        for specular in [SpecularModel::Reflection, SpecularModel::HalfVector] {
            for power in [SpecularPower::Powf, SpecularPower::Fast] {
                let o = options(shading, specular, power);
                let base = bits(&frame(&s, &o, SimdPath::Baseline));
                for &p in &paths {
                    assert!(
                        bits(&frame(&s, &o, p)) == base,
                        "{p:?} {o:?} differs from the baseline"
                    );
                }
            }
        }
    }
}

/// Against the scalar reference: bit for bit where no `powf` is evaluated,
/// within the documented bound where it is.
#[test]
fn lanes_match_the_scalar_reference() {
    let s = scene(300.0);
    for shading in SHADINGS {
        for specular in [SpecularModel::Reflection, SpecularModel::HalfVector] {
            for power in [
                SpecularPower::Powf,
                SpecularPower::Integer,
                SpecularPower::Fast,
                SpecularPower::Schlick,
            ] {
                let o = options(shading, specular, power);
                let lanes = frame(&s, &o, SimdPath::Auto);
                let scalar = frame(&s, &o, SimdPath::Scalar);
                // Flat and Gouraud light their faces and vertices in lanes too.
                if power == SpecularPower::Powf {
                    let worst = max_difference(&lanes, &scalar);
                    assert!(
                        worst <= POWF_LANES_TOL,
                        "{o:?}: worst {worst:e} > {POWF_LANES_TOL:e}"
                    );
                    let (a8, b8) = (lanes.to_rgba8(), scalar.to_rgba8());
                    let off = a8.iter().zip(&b8).filter(|(a, b)| a != b).count();
                    assert!(
                        a8.iter().zip(&b8).all(|(a, b)| a.abs_diff(*b) <= 1),
                        "{o:?}: an 8-bit value moved by more than 1"
                    );
                    assert!(off * 1000 < a8.len(), "{o:?}: {off} bytes differ");
                } else {
                    assert!(
                        bits(&lanes) == bits(&scalar),
                        "{o:?}: lanes differ from the scalar path"
                    );
                }
            }
        }
    }
}

/// The injected fault a lane test must catch: the image of a changed
/// exponent differs from the reference by far more than the tolerance.
#[test]
fn the_tolerance_detects_a_wrong_exponent() {
    let o = phong_options();
    let a = frame(&scene(300.0), &o, SimdPath::Auto);
    let b = frame(&scene(301.0), &o, SimdPath::Scalar);
    let worst = max_difference(&a, &b);
    assert!(
        worst > 100.0 * POWF_LANES_TOL,
        "n = 300 vs 301 differ by {worst:e}"
    );
}

#[test]
fn renderer_reuses_buffers_and_matches_render() {
    let s = scene(40.0);
    for threads in [None, Some(1), Some(2)] {
        for supersample in [1, 2] {
            let o = RenderOptions {
                threads,
                supersample,
                ..options(
                    Shading::Phong,
                    SpecularModel::HalfVector,
                    SpecularPower::Powf,
                )
            };
            let once = render(&s, &o).expect("renders");
            let mut r = Renderer::new(&o).expect("a renderer");
            let mut f = r.render(&s, &o).expect("first frame");
            assert!(
                f == once,
                "Renderer::render equals render ({threads:?}, ss {supersample})"
            );
            let ptr = f.color.as_ptr();
            r.render_into(&s, &o, &mut f).expect("second frame");
            assert!(f == once, "a second frame is the same image");
            assert_eq!(
                f.color.as_ptr(),
                ptr,
                "the second frame reuses the allocation"
            );
            let mut rgba = vec![7u8; 160 * 120 * 4];
            let stats = r.render_rgba8(&s, &o, &mut rgba).expect("rgba8");
            assert_eq!(
                rgba,
                once.to_rgba8(),
                "render_rgba8 = to_rgba8 of the frame"
            );
            assert_eq!(stats.pixels_shaded, once.stats.pixels_shaded, "same count");
            // Twice into the same buffer: nothing of the first frame remains.
            r.render_rgba8(&s, &o, &mut rgba).expect("rgba8 again");
            assert_eq!(rgba, once.to_rgba8(), "second rgba8 frame");
        }
    }
}

#[test]
fn render_rgba8_checks_the_buffer_first() {
    let s = scene(40.0);
    let o = phong_options();
    let mut r = Renderer::new(&o).expect("a renderer");
    let mut short = vec![9u8; 10];
    let e = r.render_rgba8(&s, &o, &mut short).expect_err("wrong size");
    assert_eq!(
        e,
        RenderError::BufferSize {
            expected: 160 * 120 * 4,
            actual: 10
        },
        "names both sizes"
    );
    assert!(short.iter().all(|&b| b == 9), "buffer untouched");
    let bad = RenderOptions {
        threads: Some(0),
        ..o
    };
    assert!(Renderer::new(&bad).is_err(), "zero threads refused");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Random cameras, lights and exponents: every lane path equals the
    /// baseline, and the scalar reference within the bound.
    #[test]
    fn random_views_agree(
        yaw in -3.0f32..3.0,
        pitch in -1.2f32..1.2,
        dist in 1.6f32..6.0,
        n in 1.0f32..2000.0,
        light in (-5.0f32..5.0, -5.0f32..5.0, 0.5f32..5.0),
        half in any::<bool>(),
    ) {
        let mut s = scene(n);
        s.camera.eye = Vec3::new(dist * yaw.sin() * pitch.cos(), dist * pitch.sin(), dist * yaw.cos() * pitch.cos());
        s.lights[0] = Light::Point { position: Vec3::new(light.0, light.1, light.2), intensity: Vec3::splat(0.9) };
        let specular = if half { SpecularModel::HalfVector } else { SpecularModel::Reflection };
        let o = options(Shading::Phong, specular, SpecularPower::Powf);
        let base = frame(&s, &o, SimdPath::Baseline);
        let auto = frame(&s, &o, SimdPath::Auto);
        prop_assert!(bits(&auto) == bits(&base), "auto equals baseline");
        let scalar = frame(&s, &o, SimdPath::Scalar);
        let worst = max_difference(&base, &scalar);
        prop_assert!(worst <= POWF_LANES_TOL, "worst {:e}", worst);
    }
}

/// A frame that cannot be rendered leaves the caller's buffers as they were.
#[test]
fn a_refused_frame_touches_no_buffer() {
    let good = scene(40.0);
    let o = phong_options();
    let mut r = Renderer::new(&o).expect("a renderer");
    let mut frame = r.render(&good, &o).expect("first frame");
    let before = frame.clone();
    let mut bad = good.clone();
    bad.lights[0] = Light::Point {
        position: Vec3::new(f32::NAN, 0.0, 0.0),
        intensity: Vec3::ONE,
    };
    let larger = RenderOptions {
        width: 320,
        height: 240,
        ..o
    };
    assert!(
        r.render_into(&bad, &larger, &mut frame).is_err(),
        "NaN light refused"
    );
    assert!(frame == before, "the frame is unchanged");
    assert_eq!(frame.color.len(), 160 * 120, "and keeps its size");
    let mut rgba = vec![3u8; 160 * 120 * 4];
    assert!(r.render_rgba8(&bad, &o, &mut rgba).is_err(), "refused");
    assert!(rgba.iter().all(|&b| b == 3), "the RGBA buffer is untouched");
}

/// Frames much wider than the spheres, and one with no mesh at all: rows of
/// empty tiles hundreds of pixels long, whose background the RGBA8 sink
/// writes as one span per row (block copies past the first 64 pixels),
/// into a buffer full of other bytes; the result must be the float frame's
/// `to_rgba8`, pixel for pixel (widths that are and are not multiples of a
/// tile and of the 64-pixel first block).
#[test]
fn long_background_spans_are_written_whole() {
    let spheres = scene(40.0);
    let empty = Scene {
        meshes: vec![],
        ..scene(40.0)
    };
    for s in [&spheres, &empty] {
        for (width, height) in [(1000, 70), (997, 33), (130, 40)] {
            let o = RenderOptions {
                width,
                height,
                ..phong_options()
            };
            let want = render(s, &o).expect("renders").to_rgba8();
            let mut rgba = vec![7u8; want.len()];
            Renderer::new(&o)
                .expect("a renderer")
                .render_rgba8(s, &o, &mut rgba)
                .expect("rgba8");
            assert!(
                rgba == want,
                "{width}x{height}, {} meshes: render_rgba8 = to_rgba8",
                s.meshes.len()
            );
        }
    }
}

/// The RGBA8 sink stores a short flat or Gouraud run as a whole block of
/// sixteen pixels, past the run's end, where the rest of its frame row is
/// written afterwards; never past the row's end. Spheres cut by the right
/// and bottom edges of frames whose width is not a multiple of sixteen or
/// of a tile, in front of a wall that reaches the left edge (long runs,
/// runs at the start of a band), with a triangle whose edge crosses the
/// last tile diagonally (runs of every length ending at the row's end),
/// into a buffer full of other bytes: the result must be the float frame's
/// `to_rgba8`, pixel for pixel.
#[test]
fn runs_at_the_right_edge_of_the_frame_are_written_exactly() {
    let mut s = scene(40.0);
    s.camera.target = Vec3::new(-1.8, 0.6, 0.0);
    s.camera.eye = Vec3::new(-1.5, 1.0, 2.6);
    // And a wall of two large triangles behind them reaching the frame's
    // left edge: runs as wide as a tile, starting at the first pixel of
    // each band.
    s.meshes.push(Mesh {
        positions: vec![
            Vec3::new(-6.0, -3.0, -1.5),
            Vec3::new(-0.5, -3.0, -1.5),
            Vec3::new(-0.5, 4.0, -1.5),
            Vec3::new(-6.0, 4.0, -1.5),
        ],
        normals: None,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        runs: vec![],
    });
    // And a triangle on the right whose left edge crosses the frame's right
    // edge diagonally: runs of every length up to a tile's width that end at
    // the row's end, so the second block of a run longer than sixteen pixels
    // is where the rest of the row is too short for a whole block.
    s.meshes.push(Mesh {
        positions: vec![
            Vec3::new(-1.2, -1.0, -1.4),
            Vec3::new(6.0, -1.0, -1.4),
            Vec3::new(-0.4, 2.5, -1.4),
        ],
        normals: None,
        triangles: vec![[0, 1, 2]],
        runs: vec![],
    });
    let adaptive = Shading::Adaptive(phong_raster::Budget::new(1.0).expect("in range"));
    for shading in [Shading::Flat, Shading::Gouraud, adaptive] {
        for (width, height) in [(101, 37), (160, 120), (77, 64), (17, 9), (81, 50)] {
            let o = RenderOptions {
                width,
                height,
                ..options(shading, SpecularModel::Reflection, SpecularPower::Powf)
            };
            let want = render(&s, &o).expect("renders").to_rgba8();
            let empty = Scene {
                meshes: vec![],
                ..s.clone()
            };
            let background = render(&empty, &o).expect("renders").to_rgba8()[..4].to_vec();
            let last_column = (0..height as usize)
                .map(|y| &want[4 * (y * width as usize + width as usize - 1)..][..4])
                .filter(|px| *px != background)
                .count();
            assert!(
                last_column > 0,
                "{shading:?} {width}x{height}: the spheres reach the right edge"
            );
            let mut rgba = vec![7u8; want.len()];
            Renderer::new(&o)
                .expect("a renderer")
                .render_rgba8(&s, &o, &mut rgba)
                .expect("rgba8");
            assert!(
                rgba == want,
                "{shading:?} {width}x{height}: render_rgba8 = to_rgba8"
            );
        }
    }
}
