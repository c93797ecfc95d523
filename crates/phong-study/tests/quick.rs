//! The quick study, end to end: run, sanity of the numbers, written files.
//!
//! The thresholds are the expectations of numerical analysis for this scene
//! (first order for flat shading, second order for Gouraud and Phong shading),
//! with room for the pre-asymptotic behaviour of a 256×256 image; a rasterizer
//! bug in where lighting is evaluated or how it is interpolated breaks them.

use std::sync::OnceLock;

use glam::{DVec3, Vec3};
use phong_lighting::{Illum, Light, Material, SpecularPower};
use phong_raster::{Camera, Mesh, RenderOptions, Scene, Shading, render};
use phong_study::{
    ConvergenceFit, MeshSpec, StudyConfig, StudyReport, output_names, run, study_scene,
    write_outputs,
};

/// The quick report, computed once for all tests of this file.
fn report() -> &'static StudyReport {
    static REPORT: OnceLock<StudyReport> = OnceLock::new();
    REPORT.get_or_init(|| {
        run(&StudyConfig::quick(), &mut |line| {
            eprintln!("study: {line}")
        })
        .expect("quick study runs")
    })
}

fn rmse(mesh: MeshSpec, shading: Shading, n: f32) -> f64 {
    report()
        .find(mesh, shading, n, SpecularPower::Powf)
        .unwrap_or_else(|| panic!("{mesh:?} {shading:?} n={n} measured"))
        .error
        .rmse
}

const ICO: fn(u32) -> MeshSpec = |level| MeshSpec::Icosphere { level };

/// Asserts that the order of `fit` is strictly inside the band of its technique:
/// order 1 for flat shading (face normal off by O(h)), order 2 for Gouraud and
/// Phong; bands of ±0.3 (flat) and ±0.4 (smooth) leave room for pre-asymptotic
/// terms, and a wrong normal drops the order. `what` names the case.
fn assert_order_is_as_expected(fit: &ConvergenceFit, what: &str) {
    let (lo, hi) = if fit.shading == Shading::Flat {
        (0.7, 1.3)
    } else {
        (1.6, 2.4)
    };
    assert!(
        fit.order > lo && fit.order < hi,
        "{what}: order {} not in ({lo}, {hi}): {fit:?}",
        fit.order
    );
}

#[test]
fn every_candidate_is_measured_with_finite_numbers() {
    let r = report();
    assert_eq!(
        r.measurements.len(),
        r.config.candidates().len(),
        "one measurement each"
    );
    for m in &r.measurements {
        let e = &m.error;
        assert!(m.time.median.as_nanos() > 0, "{m:?}");
        assert_eq!(m.time.repeats, r.config.repeats, "{m:?}");
        assert!(m.triangles >= 20, "{m:?}");
        // The sphere covers about 30 % of the image: thousands of pixels at 256².
        assert!(e.pixels_compared > 10_000, "{m:?}");
        for v in [
            e.rmse,
            e.max_lsb,
            e.frac_over_lsb,
            e.peak_lsb,
            e.mean_delta_e,
        ] {
            assert!(v.is_finite() && v >= 0.0, "{m:?}");
        }
    }
}

#[test]
fn error_falls_with_tessellation() {
    let r = report();
    for &n in &r.config.shininess {
        for &sh in &r.config.shadings {
            // From 80 to 20,480 triangles every refinement helps (level 0, the bare
            // icosahedron, can be luckier than level 1 for a tiny highlight).
            for level in 1..5 {
                let (coarse, fine) = (rmse(ICO(level), sh, n), rmse(ICO(level + 1), sh, n));
                assert!(
                    fine < coarse,
                    "{sh:?} n={n}: ico{} {fine} !< ico{level} {coarse}",
                    level + 1
                );
            }
            for rings in [8, 16] {
                let (coarse, fine) = (
                    rmse(MeshSpec::UvSphere { rings }, sh, n),
                    rmse(MeshSpec::UvSphere { rings: 2 * rings }, sh, n),
                );
                assert!(
                    fine < coarse,
                    "{sh:?} n={n}: uv{} {fine} !< uv{rings} {coarse}",
                    2 * rings
                );
            }
        }
        // The silhouette converges too: fewer truth-only pixels on finer meshes.
        let lost = |level| {
            r.find(ICO(level), Shading::Phong, n, SpecularPower::Powf)
                .map(|m| m.error.reference_only)
        };
        assert!(
            lost(5) < lost(1),
            "silhouette pixels lost: {:?} vs {:?}",
            lost(5),
            lost(1)
        );
    }
}

#[test]
fn orders_of_convergence_are_as_expected() {
    // n = 10: the highlight is wide, so 320..20,480 triangles are in the asymptotic regime.
    // Affine (not perspective-correct) interpolation does not drop the order:
    // on these small triangles its error is O(h²) as well and only raises the
    // constant (by about 10 %, measured), so
    // `phong_interpolation_is_perspective_correct` checks that directly.
    for sh in [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::PhongSlerp,
    ] {
        let f = report().fit(sh, "ico", 10.0).expect("fit exists");
        assert_order_is_as_expected(f, &format!("{sh:?}"));
    }
}

#[test]
fn phong_beats_gouraud_on_a_sharp_highlight() {
    let r = report();
    for level in [2, 3, 4] {
        let g = r
            .find(ICO(level), Shading::Gouraud, 500.0, SpecularPower::Powf)
            .unwrap();
        let p = r
            .find(ICO(level), Shading::Phong, 500.0, SpecularPower::Powf)
            .unwrap();
        assert!(
            p.error.rmse < g.error.rmse,
            "ico{level}: Phong {:?} vs Gouraud {:?}",
            p.error,
            g.error
        );
        assert!(
            p.error.peak_lsb < g.error.peak_lsb,
            "ico{level}: highlight peak"
        );
    }
    // Flat shading is the worst technique at every tessellation above the icosahedron.
    for level in 1..=5 {
        for n in [10.0, 500.0] {
            let flat = rmse(ICO(level), Shading::Flat, n);
            let phong = rmse(ICO(level), Shading::Phong, n);
            assert!(
                flat > phong,
                "ico{level} n={n}: flat {flat} vs Phong {phong}"
            );
        }
    }
}

#[test]
fn fine_phong_is_within_one_lsb_at_low_exponent() {
    // 20,480 triangles at 256²: each triangle spans a few pixels; the
    // interpolated normal is within ~1e-4 of the exact one.
    let m = report()
        .find(ICO(5), Shading::Phong, 10.0, SpecularPower::Powf)
        .unwrap();
    assert!(m.error.max_lsb < 1.0, "{:?}", m.error);
}

#[test]
fn slerp_and_nlerp_phong_agree_closely() {
    // Both interpolate unit normals between the same vertices; they differ by
    // O(θ³) in angle, far below the O(h²) shading error.
    for level in 2..=5 {
        for n in [10.0, 500.0] {
            let a = rmse(ICO(level), Shading::Phong, n);
            let b = rmse(ICO(level), Shading::PhongSlerp, n);
            assert!(
                (a - b).abs() < 0.25 * a.max(b),
                "ico{level} n={n}: nlerp {a} slerp {b}"
            );
        }
    }
}

/// `ks·ΣIl` of the study scene (`study_scene`: ks = 0.5, lights 0.7 and 0.25):
/// the largest specular contribution, in intensity units.
const KS_IL: f64 = 0.5 * (0.7 + 0.25);
/// `specular_power`'s documented error of `Fast`: 1e-5 relative to xⁿ ≤ 1.
const FAST_RELATIVE: f64 = 1e-5;
/// `specular_power`'s documented distance of Schlick's function from xⁿ for
/// n ≥ 1 (absolute, its limit as n → ∞).
const SCHLICK_ABSOLUTE: f64 = 0.2036;
/// f32 rendering noise between two renders that differ only in the power
/// option: a few ulps of values below 1.
const F32_NOISE: f64 = 1e-6;

#[test]
fn power_options_cost_error_as_documented() {
    // Every option renders the same pixels, and |rmse(a) − rmse(b)| ≤ rmse(a − b)
    // ≤ max |a − b| (the triangle inequality over the same pixel set), and
    // |a − b| ≤ ks·Il·|p_a − p_b| per light: so each option's rmse is within
    // its documented power error (times ks·ΣIl) of the exact power's rmse.
    for n in [10.0, 500.0] {
        let phong = |power| {
            report()
                .find(ICO(3), Shading::Phong, n, power)
                .unwrap_or_else(|| panic!("n={n}: {power:?} measured"))
        };
        let exact = phong(SpecularPower::Powf);
        for (power, bound) in [
            // Integer powers are exact powers for integer n: ≤ 2 ulp, the same
            // image up to f32 rounding.
            (SpecularPower::Integer, F32_NOISE),
            (SpecularPower::Fast, FAST_RELATIVE * KS_IL + F32_NOISE),
        ] {
            let other = phong(power);
            let d = (other.error.rmse - exact.error.rmse).abs();
            assert!(
                d <= bound,
                "n={n}: {power:?} moves the rmse by {d:e}: {:?} vs powf {:?}",
                other.error,
                exact.error
            );
        }
        // Schlick is a different lobe: it moves the error by up to its
        // documented distance, and (the reference uses xⁿ) it does add error.
        let schlick = phong(SpecularPower::Schlick);
        let d = schlick.error.rmse - exact.error.rmse;
        assert!(
            d.abs() <= SCHLICK_ABSOLUTE * KS_IL,
            "n={n}: Schlick moves the rmse by {d:e}"
        );
        assert!(
            schlick.error.rmse > exact.error.rmse,
            "n={n}: Schlick's wider lobe is further from the xⁿ reference: {:?} vs {:?}",
            schlick.error,
            exact.error
        );
    }
}

/// The unit direction of the ray through the centre of pixel `(x, y)`, the
/// convention of `phong_raster::raycast_sphere`, written out in f64.
fn pixel_ray(camera: &Camera, w: u32, h: u32, x: u32, y: u32) -> DVec3 {
    let eye = camera.eye.as_dvec3();
    let forward = (camera.target.as_dvec3() - eye).normalize();
    let side = forward.cross(camera.up.as_dvec3()).normalize();
    let up = side.cross(forward);
    let t = (f64::from(camera.fovy_deg).to_radians() * 0.5).tan();
    let (wf, hf) = (f64::from(w), f64::from(h));
    let xi = (2.0 * (f64::from(x) + 0.5) / wf - 1.0) * t * wf / hf;
    let eta = (1.0 - 2.0 * (f64::from(y) + 0.5) / hf) * t;
    (forward + xi * side + eta * up).normalize()
}

/// Rendered against exact within this much (intensity units), a quarter of an
/// 8-bit step: the rasterizer snaps vertices to a 1/256-pixel grid, which
/// moves the interpolated normal by up to |∇n|·(1/512 px); at the far end of
/// the quad n turns by ~0.03 per pixel, so the shade moves by ~1e-4, and f32
/// rounding adds ~1e-6. Affine interpolation is off by 10⁻¹ there.
const PERSPECTIVE_TOLERANCE: f64 = 0.25 / 255.0;

#[test]
fn phong_interpolation_is_perspective_correct() {
    // A floor quad y = −0.5 receding from z = 2 to z = −5.5 (eye depth 2 to 9.5,
    // inside the far plane at 10) in front of the
    // study's camera, with four different vertex normals, lit by one
    // directional light (diffuse only, so only the normal matters). Phong
    // shading must give, at each pixel, the normal interpolated with the
    // barycentrics of the *world* point the pixel's ray hits, as the test
    // computes here in f64. Screen-space (affine) barycentrics differ from
    // those by a large fraction of the quad on such a slanted plane.
    let corners = [
        Vec3::new(-3.0, -0.5, 2.0),
        Vec3::new(3.0, -0.5, 2.0),
        Vec3::new(3.0, -0.5, -5.5),
        Vec3::new(-3.0, -0.5, -5.5),
    ];
    let normals = [
        Vec3::new(0.6, 0.8, 0.0),
        Vec3::new(-0.48, 0.8, 0.36),
        Vec3::new(0.0, 0.6, -0.8),
        Vec3::new(-0.36, 0.48, 0.8),
    ];
    let triangles = [[0u32, 1, 2], [0, 2, 3]];
    let material = Material {
        ka: Vec3::ZERO,
        kd: Vec3::new(0.8, 0.6, 0.4),
        ks: Vec3::ZERO,
        ke: Vec3::ZERO,
        shininess: 1.0,
        illum: Illum::Diffuse,
    };
    let to_light = Vec3::new(0.3, 1.0, 0.2);
    let scene = Scene {
        meshes: vec![Mesh {
            positions: corners.to_vec(),
            normals: Some(normals.to_vec()),
            triangles: triangles.to_vec(),
            runs: Vec::new(),
        }],
        materials: vec![material],
        lights: vec![Light::Directional {
            to_light,
            intensity: Vec3::ONE,
        }],
        ambient: Vec3::ZERO,
        ..study_scene(1.0)
    };
    let (w, h) = (128, 128);
    let options = RenderOptions {
        width: w,
        height: h,
        shading: Shading::Phong,
        ..RenderOptions::default()
    };
    let frame = render(&scene, &options).expect("a valid scene");
    let l = to_light.as_dvec3().normalize();
    let eye = scene.camera.eye.as_dvec3();
    let (mut checked, mut worst) = (0, 0.0f64);
    for y in 0..h {
        for x in 0..w {
            let d = pixel_ray(&scene.camera, w, h, x, y);
            if d.y >= 0.0 {
                continue;
            }
            let p = eye + d * ((-0.5 - eye.y) / d.y);
            for tri in triangles {
                let [a, b, c] = tri.map(|i| corners[i as usize].as_dvec3());
                // Barycentrics in the plane y = −0.5 (the xz coordinates).
                let area = |u: DVec3, v: DVec3, q: DVec3| {
                    (v.x - u.x) * (q.z - u.z) - (q.x - u.x) * (v.z - u.z)
                };
                let full = area(a, b, c);
                let wts = [
                    area(p, b, c) / full,
                    area(a, p, c) / full,
                    area(a, b, p) / full,
                ];
                // Away from the edges (coverage there is the rasterizer's business).
                if wts.iter().any(|&t| t < 1e-3) {
                    continue;
                }
                let n = tri
                    .iter()
                    .zip(wts)
                    .fold(DVec3::ZERO, |acc, (&i, t)| {
                        acc + normals[i as usize].as_dvec3() * t
                    })
                    .normalize();
                let expected = material.kd.as_dvec3() * n.dot(l).max(0.0);
                let got = frame.color[(y * w + x) as usize].as_dvec3();
                let err = (got - expected).abs().max_element();
                worst = worst.max(err);
                checked += 1;
                assert!(
                    err <= PERSPECTIVE_TOLERANCE,
                    "pixel ({x}, {y}): {got} vs {expected} (world point {p})"
                );
            }
        }
    }
    assert!(checked > 2_000, "the quad covers many pixels: {checked}");
    eprintln!("perspective-correct Phong: {checked} pixels, worst {worst:e}");
}

#[test]
fn f32_arithmetic_floor_is_far_below_one_lsb() {
    let r = report();
    assert_eq!(
        r.f32_floor.len(),
        r.config.shininess.len(),
        "one floor per exponent"
    );
    for (n, e) in &r.f32_floor {
        // f32 lighting at exact geometry: a few ULP of values below 1, i.e. ~1e-6.
        assert!(e.max_lsb < 0.05, "n={n}: {e:?}");
        assert!(e.pixels_compared > 10_000, "n={n}: {e:?}");
        // Same rays as the reference: coverage may differ only on tangent rays.
        assert!(e.reference_only + e.candidate_only <= 4, "n={n}: {e:?}");
    }
}

#[test]
fn mesh_silhouette_lies_inside_the_true_circle() {
    // Vertices on the sphere, edges inside it: almost no pixel is covered by the
    // mesh only (a few may round either way at the edges).
    for m in &report().measurements {
        assert!(
            m.error.candidate_only <= 8,
            "{:?} {:?}",
            m.candidate,
            m.error
        );
    }
}

#[test]
fn outputs_are_written() {
    let r = report();
    let dir = std::env::temp_dir().join(format!("phong-study-quick-{}", std::process::id()));
    write_outputs(r, &dir).expect("outputs written");
    let mut written: Vec<String> = std::fs::read_dir(&dir)
        .expect("the folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    let mut expected = output_names(r);
    expected.sort();
    assert_eq!(written, expected, "the named files and no temporary file");
    for name in output_names(r) {
        let text = std::fs::read_to_string(dir.join(&name)).expect("file exists");
        if name.ends_with(".svg") {
            assert!(text.starts_with("<svg"), "{name} is an SVG");
            assert!(text.contains("phong"), "{name} has a legend");
        } else if name.ends_with(".csv") {
            assert_eq!(text.lines().count(), r.measurements.len() + 1, "CSV rows");
        } else {
            assert!(
                text.contains("## Orders of convergence"),
                "Markdown sections"
            );
        }
    }
    std::fs::remove_dir_all(&dir).expect("cleanup");
}

#[cfg(unix)]
#[test]
fn outputs_follow_links_and_name_the_file_they_cannot_write() {
    use std::os::unix::fs::{PermissionsExt, symlink};
    let r = report();
    let dir = std::env::temp_dir().join(format!("phong-study-links-{}", std::process::id()));
    let kept = dir.join("kept");
    std::fs::create_dir_all(&kept).expect("folders");
    symlink("kept/results.csv", dir.join("study.csv")).expect("a dangling link");
    write_outputs(r, &dir).expect("outputs written");
    assert!(
        std::fs::symlink_metadata(dir.join("study.csv")).is_ok_and(|m| m.file_type().is_symlink()),
        "study.csv is still a link"
    );
    let csv = std::fs::read_to_string(kept.join("results.csv")).expect("the link's target");
    assert_eq!(csv.lines().count(), r.measurements.len() + 1, "CSV rows");

    std::fs::set_permissions(dir.join("study.md"), std::fs::Permissions::from_mode(0o444))
        .expect("chmod");
    let e = write_outputs(r, &dir).expect_err("a read-only study.md");
    assert!(
        matches!(e, phong_study::StudyError::Output(_)),
        "an output error: {e:?}"
    );
    assert_eq!(
        e.to_string(),
        format!(
            "{}: cannot write the output: the file is read-only",
            dir.join("study.md").display()
        ),
        "the message names the file and the reason"
    );
    std::fs::remove_dir_all(&dir).expect("cleanup");
}

#[test]
fn phong_worst_pixels_are_at_the_silhouette() {
    // Near the silhouette a pixel's ray meets the mesh and the sphere at different
    // surface points (the mesh lies inside the sphere by the sagitta ≈ h²/8, and a
    // grazing ray turns that into a large tangential offset); away from it Phong
    // shading's error is the O(h²) interpolation error, several times smaller.
    for level in 3..=5 {
        let m = report()
            .find(ICO(level), Shading::Phong, 10.0, SpecularPower::Powf)
            .unwrap();
        assert!(
            m.error.interior_max_lsb < 0.5 * m.error.max_lsb,
            "ico{level}: {:?}",
            m.error
        );
    }
}

#[test]
fn fine_meshes_show_the_asymptotic_orders() {
    // At n = 500 Phong is already asymptotic on 5,000–20,000 triangles.
    for (sh, n) in [
        (Shading::Flat, 10.0),
        (Shading::Gouraud, 10.0),
        (Shading::Phong, 10.0),
        (Shading::Phong, 500.0),
    ] {
        let f = report()
            .fine_fits
            .iter()
            .find(|f| f.shading == sh && f.family == "ico" && f.shininess == n)
            .expect("fine fit exists");
        assert_order_is_as_expected(f, &format!("fine fit of {sh:?} at n={n}"));
    }
}

/// Adaptive shading is measured at the four budgets, each within its budget
/// of the Phong frame (linear) and within the rounding step after 8 bits.
#[test]
fn adaptive_is_within_budget_of_phong_in_the_study() {
    let r = report();
    let mut seen = 0;
    for m in &r.measurements {
        let Shading::Adaptive(b) = m.candidate.shading else {
            assert!(m.vs_phong.is_none(), "only adaptive is compared with Phong");
            continue;
        };
        let v = m.vs_phong.expect("adaptive is compared with Phong");
        assert!(v.max_linear_lsb <= b.lsb(), "{m:?}");
        assert!(f64::from(v.max_byte) <= b.lsb().floor() + 1.0, "{m:?}");
        assert!((0.0..=1.0).contains(&v.phong_pixels), "{m:?}");
        assert!((0.0..=1.0).contains(&v.gouraud_over_budget), "{m:?}");
        if m.candidate.shininess == 500.0 && m.triangles == 1280 {
            // Gouraud misses the highlight of the 1,280-triangle sphere by
            // far more than any budget measured.
            assert!(v.gouraud_over_budget > 0.001, "{m:?}");
        }
        seen += 1;
    }
    assert!(seen >= 4, "every budget measured: {seen}");
    // Compared with the Phong frame, not with itself: at the larger budgets
    // some triangles are Gouraud or flat, so some pixel differs.
    assert!(
        r.measurements
            .iter()
            .filter_map(|m| m.vs_phong)
            .any(|v| v.max_linear_lsb > 0.0 && v.phong_pixels < 1.0),
        "an adaptive frame that differs from Phong"
    );
    let md = r.to_markdown();
    assert!(
        md.contains("## Adaptive against per-pixel Phong"),
        "the table is written"
    );
    assert!(md.contains("adaptive-0.25"), "named by budget");
}
