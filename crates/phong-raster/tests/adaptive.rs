//! `Shading::Adaptive` against per-pixel Phong: the bound of `adaptive.rs`
//! must hold at every pixel, on random triangles and on the hard cases.
//!
//! The claim checked: every channel of every pixel of the adaptive frame is
//! within `B/255` of the Phong frame's (linear, clamped), and after
//! `round(255·I)` within `⌊B⌋ + 1` steps (the rounding step: two values
//! less than one step apart can round to neighbouring bytes).

mod common;

use glam::Vec3;
use phong_lighting::{Light, Material, SpecularModel, SpecularPower};
use phong_raster::{
    Budget, Camera, Frame, Mesh, RenderOptions, Scene, Shading, SimdPath, Technique,
    adaptive_choices, icosphere, render,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// One random (or hand-made) single-triangle scene.
#[derive(Clone, Debug)]
struct Case {
    positions: [Vec3; 3],
    normals: [Vec3; 3],
    lights: Vec<Light>,
    eye: Vec3,
    material: Material,
    specular: SpecularModel,
    /// How `xⁿ` is evaluated (`Powf` except in
    /// `other_specular_powers_are_within_budget`).
    power: SpecularPower,
    budget: f64,
}

impl Case {
    fn scene(&self) -> Scene {
        let c = (self.positions[0] + self.positions[1] + self.positions[2]) / 3.0;
        let up = if (self.eye - c).normalize().y.abs() > 0.9 {
            Vec3::X
        } else {
            Vec3::Y
        };
        // The view frames the triangle (its circumscribing sphere about the
        // centroid, plus a margin), so that it covers hundreds of the 40×40
        // pixels: triangles under `SMALL_TRIANGLE_PIXELS` (32) pixels are
        // lit per pixel without their bound, which would leave the bound
        // untested.
        let rho = self
            .positions
            .iter()
            .map(|p| (*p - c).length())
            .fold(0.0f32, f32::max);
        let d = (self.eye - c).length();
        let fovy_deg = (2.0 * (1.15 * rho / d).atan().to_degrees()).clamp(1.0, 120.0);
        Scene {
            camera: Camera {
                eye: self.eye,
                target: c,
                up,
                fovy_deg,
                near: 0.05,
                far: 100.0,
            },
            background: Vec3::ZERO,
            ambient: Vec3::splat(0.2),
            lights: self.lights.clone(),
            materials: vec![self.material],
            meshes: vec![Mesh {
                positions: self.positions.to_vec(),
                normals: Some(self.normals.to_vec()),
                triangles: vec![[0, 1, 2]],
                runs: vec![],
            }],
        }
    }

    fn options(&self, shading: Shading) -> RenderOptions {
        RenderOptions {
            width: 40,
            height: 40,
            shading,
            specular: self.specular,
            power: self.power,
            threads: Some(1),
            ..RenderOptions::default()
        }
    }

    /// The adaptive frame at `scale·budget`, the Phong frame, and the
    /// technique the triangle got.
    fn render(&self, scale: f64) -> (Frame, Frame, Technique) {
        let scene = self.scene();
        let budget = Budget::new(self.budget * scale).expect("budget in range");
        let adaptive = self.options(Shading::Adaptive(budget));
        let a = render(&scene, &adaptive).expect("valid scene");
        let p = render(&scene, &self.options(Shading::Phong)).expect("valid scene");
        let choice = adaptive_choices(&scene, &adaptive).expect("valid scene")[0][0];
        (a, p, choice)
    }
}

/// The largest difference between two frames in 8-bit steps of the linear
/// value, and in bytes after rounding.
fn difference(a: &Frame, b: &Frame) -> (f64, u8) {
    let linear = f64::from(common::max_difference(a, b)) * 255.0;
    (linear, common::max_byte_difference(a, b))
}

/// Checks the claim for `case` with the bound loosened by `scale` (the
/// frame is rendered with `scale·B`, judged against `B`): `Err` names the
/// worst pixel's error.
fn check(case: &Case, scale: f64) -> Result<(Technique, f64), String> {
    let (a, p, choice) = case.render(scale);
    let (linear, bytes) = difference(&a, &p);
    let b = case.budget;
    // ⌊B⌋ + 1: the rounding step.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "B ≤ 255"
    )]
    let step = b.floor() as u8 + 1;
    if linear > b || bytes > step {
        return Err(format!(
            "{choice:?}: {linear:.3} steps (linear), {bytes} in bytes, budget {b}"
        ));
    }
    if choice == Technique::Phong && linear != 0.0 {
        return Err(format!("a Phong triangle differs from Phong by {linear}"));
    }
    Ok((choice, linear))
}

fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
        .prop_map(|(x, y, z)| Vec3::new(x, y, z))
        .prop_filter("a direction", |v| v.length() > 0.1)
        .prop_map(Vec3::normalize)
}

fn light() -> impl Strategy<Value = Light> {
    (unit(), 1.2f32..8.0, prop::bool::ANY, 0.2f32..1.0).prop_map(|(d, r, point, i)| {
        if point {
            Light::Point {
                position: d * r,
                intensity: Vec3::splat(i),
            }
        } else {
            Light::Directional {
                to_light: d,
                intensity: Vec3::splat(i),
            }
        }
    })
}

fn color(max: f32) -> impl Strategy<Value = Vec3> {
    (0.0..=max, 0.0..=max, 0.0..=max).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// `n` from 0 to 10⁴: log-uniform, with 0, 1 and 10⁴ themselves.
fn shininess() -> impl Strategy<Value = f32> {
    prop_oneof![
        1 => Just(0.0f32),
        1 => Just(1.0f32),
        1 => Just(10_000.0f32),
        6 => (0.0f32..4.0).prop_map(|e| 10f32.powf(e)),
    ]
}

fn case() -> impl Strategy<Value = Case> {
    let corners = (unit(), unit(), unit(), 0.05f32..0.8);
    let normals = (
        unit(),
        unit(),
        unit(),
        prop_oneof![Just(0.0f32), 0.0f32..0.6],
    );
    let material = (
        color(0.3),
        color(1.0),
        prop_oneof![Just(Vec3::ZERO), color(1.0)],
        shininess(),
    )
        .prop_map(|(ka, kd, ks, shininess)| Material {
            ka,
            kd,
            ks,
            shininess,
            ..Material::default()
        });
    (
        corners,
        normals,
        prop::collection::vec(light(), 1..3),
        (unit(), 1.5f32..6.0),
        material,
        prop::bool::ANY,
        prop::sample::select(vec![0.25, 0.5, 1.0, 2.0, 8.0]),
    )
        .prop_map(
            |(
                (a, b, c, size),
                (r0, r1, r2, spread),
                lights,
                (eye, dist),
                material,
                half,
                budget,
            )| {
                let positions = [a * size, b * size, c * size];
                let face = (positions[1] - positions[0])
                    .cross(positions[2] - positions[0])
                    .normalize_or_zero();
                let face = if face == Vec3::ZERO { Vec3::Z } else { face };
                let n = |r: Vec3| (face + r * spread).normalize();
                Case {
                    power: SpecularPower::Powf,
                    positions,
                    normals: [n(r0), n(r1), n(r2)],
                    lights,
                    eye: eye * dist,
                    material,
                    specular: if half {
                        SpecularModel::HalfVector
                    } else {
                        SpecularModel::Reflection
                    },
                    budget,
                }
            },
        )
}

fn config(default: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(400))]

    /// The bound holds at every pixel of random triangles, normals, lights,
    /// viewers and materials (n up to 10⁴).
    #[test]
    fn adaptive_is_within_budget_of_phong(c in case()) {
        if let Err(e) = check(&c, 1.0) {
            return Err(TestCaseError::fail(e));
        }
    }
}

proptest! {
    #![proptest_config(config(150))]

    /// The same claim with the other ways of evaluating `xⁿ`: the bound
    /// raises its cosine bound with the configured power and never takes
    /// less than `powf` (`Schlick`'s lobe is far wider than `xⁿ`, so no
    /// shortcut that holds for `xⁿ` may be used for it).
    #[test]
    fn other_specular_powers_are_within_budget(
        c in case(),
        power in prop::sample::select(vec![
            SpecularPower::Integer,
            SpecularPower::Fast,
            SpecularPower::Schlick,
        ]),
    ) {
        if let Err(e) = check(&Case { power, ..c }, 1.0) {
            return Err(TestCaseError::fail(e));
        }
    }
}

/// `Schlick` far from the highlight: a deterministic run of cases aimed at
/// it (`ks` and every light's intensity 1, n in [20, 400], budget 0.25).
/// Where `n·(1 − x) ≥ 40`, `xⁿ` is negligible and the bound skips its
/// power, but `Schlick`'s `x/(n − n·x + x)` is not; a bound that took the
/// shortcut for it too puts a pixel over budget in this run (checked by
/// hand: a Gouraud triangle 0.285 steps off), where the general property
/// tests do not. A fixed seed and count, whatever `PROPTEST_CASES` says
/// (4,000 cases were not enough to catch it).
#[test]
fn schlick_far_from_the_highlight() {
    let aimed = (case(), 20.0f32..400.0).prop_map(|(mut c, n)| {
        c.power = SpecularPower::Schlick;
        c.material.ks = Vec3::ONE;
        c.material.shininess = n;
        c.budget = 0.25;
        for l in &mut c.lights {
            if let Light::Point { intensity, .. } | Light::Directional { intensity, .. } = l {
                *intensity = Vec3::ONE;
            }
        }
        c
    });
    let config = Config {
        cases: 20000,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let result = runner.run(&aimed, |c| {
        check(&c, 1.0).map(|_| ()).map_err(TestCaseError::fail)
    });
    assert!(result.is_ok(), "{result:?}");
}

/// The property test can fail: with the bound loosened 64 times (each
/// triangle judged against a budget 64 times larger than the one checked),
/// a deterministic run of the same generator finds a pixel over budget.
/// It also shows that the random cases take every technique, so the test
/// above does not pass by choosing Phong everywhere.
#[test]
fn a_loosened_bound_is_caught() {
    let rng = || TestRng::deterministic_rng(RngAlgorithm::ChaCha);
    let counts = std::cell::Cell::new([0usize; 3]);
    let mut runner = TestRunner::new_with_rng(config(400), rng());
    let honest = runner.run(&case(), |c| {
        let (t, _) = check(&c, 1.0).map_err(TestCaseError::fail)?;
        let mut k = counts.get();
        k[Technique::ALL.iter().position(|x| *x == t).unwrap_or(2)] += 1;
        counts.set(k);
        Ok(())
    });
    assert!(honest.is_ok(), "the honest bound holds: {honest:?}");
    let counts = counts.get();
    println!(
        "random cases: flat {}, Gouraud {}, Phong {}",
        counts[0], counts[1], counts[2]
    );
    assert!(
        counts[0] > 0 && counts[1] > 10 && counts[2] > 10,
        "every technique: {counts:?}"
    );
    // The slack: the smallest factor that a run catches.
    let mut caught = None;
    for scale in [2.0, 4.0, 8.0, 16.0, 32.0, 64.0] {
        let mut runner = TestRunner::new_with_rng(config(400), rng());
        let loosened = runner.run(&case(), |c| {
            check(&c, scale).map(|_| ()).map_err(TestCaseError::fail)
        });
        if loosened.is_err() {
            println!("loosened {scale}×: caught: {loosened:?}");
            caught = Some(scale);
            break;
        }
        println!("loosened {scale}×: not caught");
    }
    assert!(
        caught.is_some(),
        "a bound 64 times too small must be caught"
    );
}

/// Every scene of `scenes/`, of the harness copies in `tests/data/peer/`
/// and of `../shared/peers/scenes/` (when the shared folder is there),
/// rendered adaptive at each budget of the study and per-pixel Phong: the
/// largest difference must be within the budget. Prints the table of
/// `docs/adaptive-shading.md` (`--nocapture`).
#[test]
fn every_scene_is_within_budget() {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let shared = phong_testkit::shared_dir().unwrap_or_else(|| root.join("../shared"));
    let mut files: Vec<std::path::PathBuf> = Vec::new();
    for dir in [
        root.join("scenes"),
        root.join("crates/phong-raster/tests/data/peer"),
        shared.join("peers/scenes"),
        shared.join("peers/scenes/project"),
    ] {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            println!("{}: not found, skipped", dir.display());
            continue;
        };
        let mut found: Vec<_> = entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        found.sort();
        files.extend(found);
    }
    assert!(
        files.len() >= 3,
        "the repository's scenes at least: {files:?}"
    );
    println!(
        "| scene | triangles | budget | max vs Phong (LSB, linear) | max (8-bit) | flat px | Gouraud px | Phong px | Gouraud over budget |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for path in files {
        let loaded = match phong_scene::load(&path) {
            Ok(l) => l,
            Err(e) => {
                // A harness copy may name files served from elsewhere.
                println!("{}: {e}: skipped", path.display());
                continue;
            }
        };
        let base = RenderOptions {
            threads: Some(1),
            ..loaded.options
        };
        let phong = render(
            &loaded.scene,
            &RenderOptions {
                shading: Shading::Phong,
                ..base
            },
        )
        .expect("renders");
        let gouraud = render(
            &loaded.scene,
            &RenderOptions {
                shading: Shading::Gouraud,
                ..base
            },
        )
        .expect("renders");
        for b in [0.25, 0.5, 1.0, 2.0] {
            let budget = Budget::new(b).expect("in range");
            let a = render(
                &loaded.scene,
                &RenderOptions {
                    shading: Shading::Adaptive(budget),
                    ..base
                },
            )
            .expect("renders");
            let (linear, bytes) = difference(&a, &phong);
            let s = &a.stats;
            let name = path
                .strip_prefix(&root)
                .unwrap_or(&path)
                .display()
                .to_string();
            // Pixels where plain Gouraud is off Phong by more than the
            // budget (printed, not asserted: the claim checked is `linear`
            // above): no correct choice can shade one of them Gouraud, so
            // they show how far the bound is from the least per-pixel work.
            let over = gouraud
                .color
                .iter()
                .zip(&phong.color)
                .filter(|(g, p)| f64::from((**g - **p).abs().max_element()) * 255.0 > b)
                .count();
            println!(
                "| {name} | {} | {b} | {linear:.3} | {bytes} | {} | {} | {} | {over} |",
                s.triangles, s.flat.pixels, s.gouraud.pixels, s.phong.pixels
            );

            assert!(linear <= b, "{name} at {b}: {linear}");
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "b ≤ 2"
            )]
            let step = b.floor() as u8 + 1;
            assert!(bytes <= step, "{name} at {b}: {bytes} bytes");
            assert_eq!(
                s.flat.pixels + s.gouraud.pixels + s.phong.pixels,
                s.pixels_shaded,
                "{name}: the techniques' pixels add up"
            );
        }
    }
}

/// A triangle of the unit sphere around `centre` (unit), of angular radius
/// `size` (radians), with its exact normals.
fn sphere_triangle(centre: Vec3, size: f32) -> ([Vec3; 3], [Vec3; 3]) {
    let a = centre.any_orthonormal_vector();
    let b = centre.cross(a);
    let corner = |k: f32| {
        let t = k * std::f32::consts::TAU / 3.0;
        (centre + (a * t.cos() + b * t.sin()) * size.tan()).normalize()
    };
    let p = [corner(0.0), corner(1.0), corner(2.0)];
    (p, p)
}

/// A shiny material: ks 1, n as given.
fn shiny(n: f32) -> Material {
    Material {
        ka: Vec3::splat(0.1),
        kd: Vec3::new(0.5, 0.3, 0.2),
        ks: Vec3::ONE,
        shininess: n,
        ..Material::default()
    }
}

/// The sphere triangle around `Z`, lit by a directional light and viewed so
/// that the mirror direction of the point `at` (on the flat triangle, normal
/// `normal`) points exactly at the eye: the highlight is centred on `at`.
fn highlight_case(size: f32, at: impl Fn(&[Vec3; 3]) -> (Vec3, Vec3), n: f32) -> Case {
    let (positions, normals) = sphere_triangle(Vec3::Z, size);
    let (point, normal) = at(&positions);
    let to_eye = (Vec3::new(0.3, 0.2, 1.0)).normalize();
    let eye = point + to_eye * 3.0;
    let v = (eye - point).normalize();
    let to_light = normal * (2.0 * normal.dot(v)) - v;
    Case {
        power: SpecularPower::Powf,
        positions,
        normals,
        lights: vec![Light::Directional {
            to_light,
            intensity: Vec3::ONE,
        }],
        eye,
        material: shiny(n),
        specular: SpecularModel::Reflection,
        budget: 0.5,
    }
}

/// The interpolated (normalised) normal at barycentrics `b` of the sphere
/// triangle, and the point.
fn at_barycentrics(p: &[Vec3; 3], b: [f32; 3]) -> (Vec3, Vec3) {
    let point = p[0] * b[0] + p[1] * b[1] + p[2] * b[2];
    (point, point.normalize())
}

/// The Gouraud frame of a case, and its largest difference from Phong in steps.
fn gouraud_miss(c: &Case) -> f64 {
    let scene = c.scene();
    let g = render(&scene, &c.options(Shading::Gouraud)).expect("renders");
    let p = render(&scene, &c.options(Shading::Phong)).expect("renders");
    difference(&g, &p).0
}

#[test]
fn highlight_centred_on_a_vertex() {
    let c = highlight_case(0.3, |p| (p[0], p[0]), 500.0);
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(
        t,
        Technique::Phong,
        "a highlight on a vertex falls off inside"
    );
}

#[test]
fn highlight_centred_on_an_edge() {
    let c = highlight_case(0.3, |p| at_barycentrics(p, [0.5, 0.5, 0.0]), 500.0);
    assert!(gouraud_miss(&c) > 20.0, "Gouraud misses the edge highlight");
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Phong);
}

#[test]
fn highlight_inside_a_large_triangle() {
    let c = highlight_case(0.6, |p| at_barycentrics(p, [1.0 / 3.0; 3]), 100.0);
    assert!(
        gouraud_miss(&c) > 100.0,
        "Gouraud misses the whole highlight"
    );
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Phong);
}

/// The viewer exactly along the reflection of a point light at the
/// centroid (both local: L and V vary over the triangle).
#[test]
fn viewer_along_the_reflection() {
    let (positions, normals) = sphere_triangle(Vec3::Z, 0.2);
    let (point, normal) = at_barycentrics(&positions, [1.0 / 3.0; 3]);
    let v = Vec3::new(-0.4, 0.1, 1.0).normalize();
    let l = normal * (2.0 * normal.dot(v)) - v;
    let c = Case {
        power: SpecularPower::Powf,
        positions,
        normals,
        lights: vec![Light::Point {
            position: point + l * 2.0,
            intensity: Vec3::splat(0.8),
        }],
        eye: point + v * 2.5,
        material: shiny(50.0),
        specular: SpecularModel::Reflection,
        budget: 1.0,
    };
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Phong);
}

/// A light at 89° to the centre normal: the terminator crosses the triangle.
#[test]
fn grazing_light() {
    let (positions, normals) = sphere_triangle(Vec3::Z, 0.15);
    let to_light = Vec3::new(
        1.0,
        0.0,
        89f32.to_radians().cos() / 89f32.to_radians().sin(),
    );
    for n in [10.0, 500.0] {
        for specular in [SpecularModel::Reflection, SpecularModel::HalfVector] {
            let c = Case {
                power: SpecularPower::Powf,
                positions,
                normals,
                lights: vec![Light::Directional {
                    to_light,
                    intensity: Vec3::ONE,
                }],
                eye: Vec3::new(-0.5, 0.2, 3.0),
                material: shiny(n),
                specular,
                budget: 0.5,
            };
            check(&c, 1.0).unwrap_or_else(|e| panic!("n = {n}, {specular:?}: {e}"));
        }
    }
}

/// n = 0: the specular term is 1 wherever `R·V > 0` (a step); only Phong
/// gets its edge right, and the bound must not take it for a smooth term.
#[test]
fn shininess_zero() {
    for at in [[1.0 / 3.0; 3], [0.0, 0.5, 0.5]] {
        let mut c = highlight_case(0.3, |p| at_barycentrics(p, at), 0.0);
        c.material.ks = Vec3::splat(0.3);
        check(&c, 1.0).expect("within budget");
    }
}

/// n = 10⁴: a highlight a fraction of a pixel wide. Where it falls the
/// triangle is Phong; a triangle 20° away from it is not (xⁿ underflows).
#[test]
fn shininess_ten_thousand() {
    let c = highlight_case(0.2, |p| at_barycentrics(p, [0.2, 0.3, 0.5]), 10_000.0);
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Phong, "on the highlight");
    // No diffuse term: only the specular bound can keep it from Phong.
    let mut away = c.clone();
    away.material.kd = Vec3::ZERO;
    let r = glam::Quat::from_rotation_y(20f32.to_radians());
    away.positions = away.positions.map(|p| r * p);
    away.normals = away.normals.map(|n| r * n);
    let (t, _) = check(&away, 1.0).expect("within budget");
    assert_ne!(
        t,
        Technique::Phong,
        "20° away the bound proves no highlight"
    );
}

/// A small curved triangle of the unit sphere, diffuse only (`ks = 0`),
/// under a point light, seen from a local eye, at budget 0.5: the bound
/// passes it as Gouraud.
fn curved_diffuse_case() -> Case {
    let (positions, normals) = sphere_triangle(Vec3::new(0.3, 0.2, 1.0).normalize(), 0.04);
    Case {
        power: SpecularPower::Powf,
        positions,
        normals,
        lights: vec![Light::Point {
            position: Vec3::new(3.0, 3.0, 4.0),
            intensity: Vec3::ONE,
        }],
        eye: Vec3::new(0.0, 0.0, 3.0),
        material: Material {
            ks: Vec3::ZERO,
            ..shiny(10.0)
        },
        specular: SpecularModel::Reflection,
        budget: 0.5,
    }
}

/// ks = 0: a curved triangle needs no per-pixel lighting, a plane under a
/// directional light not even per-vertex lighting.
#[test]
fn no_specular() {
    let mut c = curved_diffuse_case();
    let positions = c.positions;
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Gouraud, "a small curved diffuse triangle");
    let face = (positions[1] - positions[0])
        .cross(positions[2] - positions[0])
        .normalize();
    c.normals = [face; 3];
    c.lights = vec![Light::Directional {
        to_light: Vec3::new(1.0, 1.0, 2.0),
        intensity: Vec3::ONE,
    }];
    let (t, linear) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Flat, "a plane under a directional light");
    assert!(linear < 0.1, "flat is exact there: {linear}");
}

/// A triangle the bound passes as Gouraud when it covers hundreds of pixels
/// is lit per pixel, without its bound, when it covers fewer than
/// `SMALL_TRIANGLE_PIXELS` (32): the frame is then the Phong frame bit for
/// bit, and `adaptive_choices` says so too.
#[test]
fn small_triangles_are_lit_per_pixel() {
    let c = curved_diffuse_case();
    let (t, _) = check(&c, 1.0).expect("within budget");
    assert_eq!(t, Technique::Gouraud, "framed: hundreds of pixels");
    let adaptive = c.options(Shading::Adaptive(Budget::new(c.budget).expect("in range")));
    let phong = c.options(Shading::Phong);
    // A view narrow enough for 32 pixels or more: still the bound's choice.
    let mut scene = c.scene();
    scene.camera.fovy_deg = 6.0;
    let a = render(&scene, &adaptive).expect("valid scene");
    assert!(a.stats.pixels_shaded >= 32, "{}", a.stats.pixels_shaded);
    assert_eq!(a.stats.gouraud.triangles, 1, "{:?}", a.stats);
    // The view widened until the triangle covers fewer than 32 pixels.
    for fovy_deg in [10.0, 14.0, 20.0] {
        let mut scene = c.scene();
        scene.camera.fovy_deg = fovy_deg;
        let a = render(&scene, &adaptive).expect("valid scene");
        let p = render(&scene, &phong).expect("valid scene");
        assert!(a.stats.pixels_shaded > 0, "visible at {fovy_deg}°");
        assert!(
            a.stats.pixels_shaded < 32,
            "{} pixels at {fovy_deg}°",
            a.stats.pixels_shaded
        );
        assert_eq!(a.stats.phong.triangles, 1, "at {fovy_deg}°");
        assert!(a.color == p.color, "the Phong frame at {fovy_deg}°");
        let choice = adaptive_choices(&scene, &adaptive).expect("valid scene")[0][0];
        assert_eq!(choice, Technique::Phong, "at {fovy_deg}°");
    }
}

/// The threshold is "fewer than 32 pixels": a triangle of exactly 32 (8 by
/// 8 pixels, half of it, at a 90° field of view on a 64×64 frame, its
/// corners on pixel boundaries, so snapping leaves them in place) is
/// bounded, and as a plane under a directional light it is flat.
#[test]
fn a_triangle_of_exactly_32_pixels_is_bounded() {
    let scene = Scene {
        camera: Camera {
            eye: Vec3::ZERO,
            target: Vec3::new(0.0, 0.0, -1.0),
            up: Vec3::Y,
            fovy_deg: 90.0,
            near: 0.05,
            far: 10.0,
        },
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        lights: vec![Light::Directional {
            to_light: Vec3::new(0.2, 0.3, 1.0),
            intensity: Vec3::ONE,
        }],
        materials: vec![Material {
            ks: Vec3::ZERO,
            ..Material::default()
        }],
        meshes: vec![Mesh {
            // Window corners (32, 32), (40, 32), (32, 24): 8·8/2 pixels.
            positions: vec![
                Vec3::new(0.0, 0.0, -1.0),
                Vec3::new(0.25, 0.0, -1.0),
                Vec3::new(0.0, 0.25, -1.0),
            ],
            normals: Some(vec![Vec3::Z; 3]),
            triangles: vec![[0, 1, 2]],
            runs: vec![],
        }],
    };
    let options = RenderOptions {
        width: 64,
        height: 64,
        shading: adaptive(0.5),
        threads: Some(1),
        ..RenderOptions::default()
    };
    let a = render(&scene, &options).expect("valid scene");
    assert_eq!(a.stats.flat.triangles, 1, "{:?}", a.stats);
    let choice = adaptive_choices(&scene, &options).expect("valid scene")[0][0];
    assert_eq!(choice, Technique::Flat);
}

fn sphere_scene(n: f32) -> Scene {
    let mut mesh = icosphere(3);
    mesh.compute_normals(phong_math::NormalWeighting::Uniform)
        .expect("indices in range");
    let material = Material {
        ka: Vec3::splat(0.2),
        kd: Vec3::new(0.6, 0.45, 0.3),
        ks: Vec3::splat(0.4),
        shininess: n,
        ..Material::default()
    };
    common::point_lit_scene(0.2, material, mesh)
}

/// 320×320: the sphere's triangles cover about 70 pixels each, above
/// `SMALL_TRIANGLE_PIXELS`, so their bounds are evaluated.
fn sphere_options(shading: Shading) -> RenderOptions {
    RenderOptions {
        width: 320,
        height: 320,
        shading,
        ..RenderOptions::default()
    }
}

/// `scene` rendered with [`sphere_options`] and `shading`.
fn sphere_frame(scene: &Scene, shading: Shading) -> Frame {
    render(scene, &sphere_options(shading)).expect("renders")
}

/// Adaptive shading at a budget of `b` steps.
fn adaptive(b: f64) -> Shading {
    Shading::Adaptive(Budget::new(b).expect("in range"))
}

/// The 1,280-triangle sphere at n = 500 (the study's case): within budget
/// at every budget of the study; at 2 steps most of it is not lit per pixel.
#[test]
fn sphere_at_n_500_is_within_budget_and_mostly_not_per_pixel_at_2() {
    let scene = sphere_scene(500.0);
    for b in [0.25, 0.5, 1.0, 2.0] {
        let a = sphere_frame(&scene, adaptive(b));
        let p = sphere_frame(&scene, Shading::Phong);
        let (linear, bytes) = difference(&a, &p);
        let s = a.stats;
        println!(
            "budget {b}: {linear:.3} steps, {bytes} bytes; flat {:?}, Gouraud {:?}, Phong {:?}",
            s.flat, s.gouraud, s.phong
        );
        assert!(
            linear <= b && f64::from(bytes) <= b.floor() + 1.0,
            "{b}: {linear} {bytes}"
        );
        assert_eq!(
            s.flat.pixels + s.gouraud.pixels + s.phong.pixels,
            s.pixels_shaded
        );
        assert!(s.phong.triangles > 0, "the highlight is lit per pixel");
        let choices = adaptive_choices(&scene, &sphere_options(adaptive(b))).expect("valid");
        assert_eq!(choices[0].len(), 1280);
        let phong = choices[0]
            .iter()
            .filter(|t| **t == Technique::Phong)
            .count();
        assert!(
            phong >= s.phong.triangles,
            "every visible Phong triangle is chosen Phong"
        );
        if b == 2.0 {
            assert!(
                s.phong.pixels * 2 < s.pixels_shaded,
                "Phong where the highlight is only"
            );
        }
    }
}

/// Budget 0: every triangle Phong (the bound is never 0), the frame bit for
/// bit Phong's; the other shadings report their technique for every pixel.
#[test]
fn budget_zero_is_phong_bit_for_bit() {
    let scene = sphere_scene(50.0);
    let a = sphere_frame(&scene, adaptive(0.0));
    let p = sphere_frame(&scene, Shading::Phong);
    assert!(a.color == p.color, "bit for bit");
    assert_eq!(a.stats.phong.pixels, a.stats.pixels_shaded);
    assert_eq!(p.stats.phong, a.stats.phong, "Phong counts as Phong");
    let g = sphere_frame(&scene, Shading::Gouraud);
    assert_eq!(g.stats.gouraud.pixels, g.stats.pixels_shaded);
    assert_eq!(g.stats.phong.pixels + g.stats.flat.pixels, 0);
    let f = sphere_frame(&scene, Shading::Flat);
    assert_eq!(f.stats.flat.pixels, f.stats.pixels_shaded);
    assert!(
        f.stats.flat.triangles > 600,
        "the visible half: {:?}",
        f.stats.flat
    );
}

/// A mesh of two materials (the sphere's two halves by triangle order, the
/// second a blue diffuse one): each material's corner colours are lit for
/// its own vertices only, and the frame is within budget of Phong's at
/// every budget, with Gouraud triangles in both materials' runs.
#[test]
fn two_materials_in_one_mesh_are_within_budget() {
    let mut scene = sphere_scene(500.0);
    let half = u32::try_from(scene.meshes[0].triangles.len() / 2).expect("small mesh");
    scene.materials.push(Material {
        ka: Vec3::splat(0.1),
        kd: Vec3::new(0.1, 0.3, 0.7),
        ks: Vec3::ZERO,
        ..Material::default()
    });
    scene.meshes[0].runs = vec![common::run(0, half, 0), common::run(half, half, 1)];
    for b in [0.5, 2.0] {
        let a = sphere_frame(&scene, adaptive(b));
        let p = sphere_frame(&scene, Shading::Phong);
        let (linear, bytes) = difference(&a, &p);
        assert!(
            linear <= b && f64::from(bytes) <= b.floor() + 1.0,
            "{b}: {linear} {bytes}"
        );
        let choices = adaptive_choices(&scene, &sphere_options(adaptive(b))).expect("valid");
        let gouraud = |run: std::ops::Range<usize>| {
            choices[0][run]
                .iter()
                .filter(|t| **t == Technique::Gouraud)
                .count()
        };
        let n = choices[0].len();
        assert!(gouraud(0..n / 2) > 0 && gouraud(n / 2..n) > 0, "budget {b}");
    }
}

/// Without specular light everything fits a budget of 255 flat: each pixel
/// is the flat frame's bit for bit (same centroid, face normal and
/// lighting), except on the triangles under `SMALL_TRIANGLE_PIXELS`
/// (32 pixels: here the ones seen edge-on at the silhouette), which are lit
/// per pixel without a bound and are the Phong frame's.
#[test]
fn diffuse_at_a_large_budget_is_the_flat_frame() {
    let mut scene = sphere_scene(10.0);
    scene.materials[0].ks = Vec3::ZERO;
    let a = sphere_frame(&scene, adaptive(255.0));
    let f = sphere_frame(&scene, Shading::Flat);
    let p = sphere_frame(&scene, Shading::Phong);
    let neither = (0..a.color.len())
        .filter(|&i| a.color[i] != f.color[i] && a.color[i] != p.color[i])
        .count();
    assert_eq!(neither, 0, "pixels neither flat nor Phong");
    assert_eq!(a.stats.gouraud.triangles, 0);
    assert_eq!(
        a.stats.flat.pixels + a.stats.phong.pixels,
        a.stats.pixels_shaded
    );
    // Most of the sphere faces the eye: its triangles are large enough.
    assert!(
        a.stats.phong.pixels * 10 < a.stats.pixels_shaded,
        "{:?}",
        a.stats
    );
    assert!(
        a.stats.flat.triangles > 3 * a.stats.phong.triangles,
        "{:?}",
        a.stats
    );
}

/// The same bits for every thread count and every lane path.
#[test]
fn adaptive_is_the_same_for_every_thread_count_and_lane_path() {
    let scene = sphere_scene(500.0);
    let opts = |threads, simd| RenderOptions {
        threads: Some(threads),
        simd,
        ..sphere_options(Shading::Adaptive(Budget::DEFAULT))
    };
    let reference = render(&scene, &opts(1, SimdPath::Baseline)).expect("renders");
    for (t, simd) in [
        (2, SimdPath::Baseline),
        (3, SimdPath::Avx2),
        (1, SimdPath::Avx512),
        (2, SimdPath::Auto),
    ] {
        let f = render(&scene, &opts(t, simd)).expect("renders");
        assert!(f == reference, "{t} threads, {simd:?}");
    }
    // The scalar reference path: the same choices, pixels within the lane bound.
    let s = render(&scene, &opts(1, SimdPath::Scalar)).expect("renders");
    assert_eq!(s.stats.phong, reference.stats.phong, "same choices");
    let (linear, _) = difference(&s, &reference);
    assert!(linear < 0.01, "scalar vs lanes: {linear}");
}

/// The study's scene (`phong_study::study_scene`, restated: this crate
/// cannot depend on the study): the unit icosphere of level 3 seen from
/// (0, 0, 4), a point and a directional light, the study's material.
fn study_scene(n: f32) -> Scene {
    let base = Vec3::new(0.55, 0.35, 0.25);
    Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 0.0, 4.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fovy_deg: 40.0,
            near: 0.5,
            far: 10.0,
        },
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.15),
        lights: vec![
            Light::Point {
                position: Vec3::new(3.0, 4.0, 5.0),
                intensity: Vec3::splat(0.7),
            },
            Light::Directional {
                to_light: Vec3::new(-1.0, -0.3, 0.5),
                intensity: Vec3::splat(0.25),
            },
        ],
        materials: vec![Material {
            ka: base,
            kd: base,
            ks: Vec3::splat(0.5),
            shininess: n,
            ..Material::default()
        }],
        meshes: vec![icosphere(3)],
    }
}

/// Pixels per technique over a mesh's triangles.
#[derive(Debug, Default)]
struct Tally {
    flat: usize,
    gouraud: usize,
    phong: usize,
}

impl Tally {
    fn add(&mut self, technique: Technique, pixels: usize) {
        *match technique {
            Technique::Flat => &mut self.flat,
            Technique::Gouraud => &mut self.gouraud,
            Technique::Phong => &mut self.phong,
        } += pixels;
    }
}

/// The choice against the best choice any per-triangle rule could make:
/// each triangle of the study's sphere rendered alone, flat, Gouraud and
/// Phong, gives its true largest error of flat and of Gouraud shading at
/// its own pixels (exactly as the frame computes them), and so the
/// cheapest technique within budget. The bound's choice must never be
/// cheaper than that (it holds triangle by triangle), and, at budget 2, it
/// may light per pixel at most 1.6× (n = 500) and 2.2× (n = 10) the pixels
/// the best choice lights per pixel: a bound that grows looser fails here,
/// as one that grows too tight fails `a_loosened_bound_is_caught`.
/// Triangles under `SMALL_TRIANGLE_PIXELS` are Phong in both (the rule
/// that skips their bound is part of the choice). `--nocapture` prints the
/// pixel counts.
#[test]
fn the_choice_against_the_best_per_triangle_choice() {
    let b = 2.0;
    let options = |shading| RenderOptions {
        width: 512,
        height: 512,
        shading,
        cull_backfaces: true,
        threads: Some(1),
        ..RenderOptions::default()
    };
    let mut renderer = phong_raster::Renderer::new(&options(Shading::Phong)).expect("renderer");
    let mut frames = [Frame::default(), Frame::default(), Frame::default()];
    for (n, most) in [(500.0, 1.6), (10.0, 2.2)] {
        let scene = study_scene(n);
        let chosen = adaptive_choices(&scene, &options(adaptive(b))).expect("valid")[0].clone();
        let mesh = &scene.meshes[0];
        let normals = mesh.normals.as_ref().expect("the icosphere has normals");
        let (mut ours, mut best) = (Tally::default(), Tally::default());
        for (t, corners) in mesh.triangles.iter().enumerate() {
            let mut alone = scene.clone();
            alone.meshes = vec![Mesh {
                positions: corners.map(|i| mesh.positions[i as usize]).to_vec(),
                normals: Some(corners.map(|i| normals[i as usize]).to_vec()),
                triangles: vec![[0, 1, 2]],
                runs: vec![],
            }];
            let shadings = [Shading::Flat, Shading::Gouraud, Shading::Phong];
            for (frame, shading) in frames.iter_mut().zip(shadings) {
                renderer
                    .render_into(&alone, &options(shading), frame)
                    .expect("renders");
            }
            let pixels = frames[2].stats.pixels_shaded;
            if pixels == 0 {
                continue;
            }
            let error = |f: &Frame| f64::from(common::max_difference(f, &frames[2])) * 255.0;
            let (flat, gouraud) = (error(&frames[0]), error(&frames[1]));
            let small = pixels < 32;
            let cheapest = if small {
                Technique::Phong
            } else if flat <= b {
                Technique::Flat
            } else if gouraud <= b {
                Technique::Gouraud
            } else {
                Technique::Phong
            };
            let ours_t = chosen[t];
            match ours_t {
                Technique::Flat => assert!(flat <= b, "n = {n}, triangle {t}: flat off by {flat}"),
                Technique::Gouraud => {
                    assert!(
                        gouraud <= b,
                        "n = {n}, triangle {t}: Gouraud off by {gouraud}"
                    );
                }
                Technique::Phong => {}
            }
            ours.add(ours_t, pixels);
            best.add(cheapest, pixels);
        }
        println!("n = {n}, budget {b}: chosen {ours:?}, best per triangle {best:?}");
        assert!(best.phong > 0, "n = {n}: the highlight needs Phong");
        #[expect(clippy::cast_precision_loss, reason = "pixel counts")]
        let ratio = ours.phong as f64 / best.phong as f64;
        assert!(
            ratio <= most,
            "n = {n}: {ratio:.2}× the best choice's Phong pixels (at most {most})"
        );
    }
}
