//! Running the study: the scene, the references, the renders and the timings.

use std::time::Instant;

use glam::{DVec3, Vec3};
use phong_lighting::{
    Illum, Light, Material, ShadeOptions, SpecularModel, SurfacePoint, shade_clamped,
};
use phong_raster::{
    AnalyticSphere, Camera, Frame, ReferenceImage, ReferenceOptions, RenderError, RenderOptions,
    Renderer, Scene, Shading, raycast_sphere, render,
};

use crate::StudyError;
use crate::config::{Candidate, MeshSpec, StudyConfig, power_name, shading_name};
use crate::metrics::{ErrorMetrics, compare};
use crate::report::{Measurement, StudyReport, VsPhong, fit_orders};
use crate::timing::RoundRobin;

/// Width in pixels of the band along the true silhouette that
/// `ErrorMetrics::interior_max_lsb` leaves out: 3 erosions of the coverage.
const SILHOUETTE_BAND: u32 = 3;

/// The study's scene without its mesh: one unit sphere at the origin seen from
/// `(0, 0, 4)`, a white point light up and to the right of the viewer and a
/// dim directional fill from the lower left, local viewer, black background.
///
/// ```text
/// camera     eye (0, 0, 4), target 0, up +Y, fovy 40°, near 0.5, far 10
/// ambient    Ia = 0.15 (grey)
/// lights     point (3, 4, 5), Il = 0.7;  directional to_light (−1, −0.3, 0.5), Il = 0.25
/// material   ka = kd = (0.55, 0.35, 0.25), ks = 0.5 (grey), shininess n, illum 2
/// ```
///
/// The brightest value, `ka·Ia + Il·(kd + ks) ≈ 0.82`, stays below 1, so clamping
/// never hides an error; the darkest covered value, `ka·Ia ≥ 0.0375` per channel,
/// stays above the black background, which is how covered pixels of a rendered
/// frame are told from the background.
pub fn study_scene(shininess: f32) -> Scene {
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
        materials: vec![study_material(shininess)],
        meshes: Vec::new(),
    }
}

/// The sphere's material; see [`study_scene`].
fn study_material(shininess: f32) -> Material {
    let base = Vec3::new(0.55, 0.35, 0.25);
    Material {
        ka: base,
        kd: base,
        ks: Vec3::splat(0.5),
        ke: Vec3::ZERO,
        shininess,
        illum: Illum::Specular,
    }
}

/// The ground truth of [`study_scene`]`(n)` at `width`×`height`: the unit sphere at
/// the origin, ray-cast in f64 with the Reflection model (`None`: invalid camera).
fn study_reference(scene: &Scene, n: f32, width: u32, height: u32) -> Option<ReferenceImage> {
    raycast_sphere(
        scene,
        &AnalyticSphere {
            center: DVec3::ZERO,
            radius: 1.0,
            material: study_material(n),
        },
        &ReferenceOptions {
            width,
            height,
            specular: SpecularModel::Reflection,
        },
    )
}

/// Renders and measures every candidate of `config`; see the crate docs for the method.
///
/// `progress` receives one line per phase (references, error measurement, each
/// timing round), for a terminal or a log.
///
/// # Errors
/// [`StudyError::InvalidConfig`] if [`StudyConfig::validate`] fails or the
/// thread pool cannot be built, [`StudyError::Render`] if a render fails, and
/// [`StudyError::Reference`] if the reference cannot be ray-cast.
pub fn run(
    config: &StudyConfig,
    progress: &mut dyn FnMut(&str),
) -> Result<StudyReport, StudyError> {
    config.validate()?;
    let start = Instant::now();
    let candidates = config.candidates();

    // References, one per exponent, on all cores (they are not timed).
    let mut references: Vec<(f32, ReferenceImage, Vec<bool>)> = Vec::new();
    let mut f32_floor = Vec::new();
    for c in &candidates {
        if references.iter().any(|(n, _, _)| *n == c.shininess) {
            continue;
        }
        let n = c.shininess;
        let scene = study_scene(n);
        let reference =
            study_reference(&scene, n, config.width, config.height).ok_or(StudyError::Reference)?;
        let interior = reference.interior(SILHOUETTE_BAND);
        let (floor, floor_cov) = f32_exact_geometry(&scene, config.width, config.height);
        f32_floor.push((
            n,
            compare(
                &reference.color,
                &reference.covered,
                &interior,
                &floor,
                &floor_cov,
            )?,
        ));
        references.push((n, reference, interior));
    }
    progress(&format!(
        "ray-cast {} reference image(s) of {}×{}",
        references.len(),
        config.width,
        config.height
    ));

    // One scene per mesh; the material's exponent is set before each render.
    let mut specs: Vec<MeshSpec> = candidates.iter().map(|c| c.mesh).collect();
    specs.sort_unstable();
    specs.dedup();
    let mut scenes: Vec<(MeshSpec, Scene)> = specs
        .iter()
        .map(|&spec| {
            let mut scene = study_scene(1.0);
            scene.meshes.push(spec.build());
            (spec, scene)
        })
        .collect();
    progress(&format!("built {} meshes", scenes.len()));

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(config.threads.unwrap_or(0))
        .build()
        .map_err(|e| StudyError::InvalidConfig(format!("thread pool: {e}")))?;

    let total = candidates.len();
    let mut errors = vec![ErrorMetrics::default(); total];
    let mut triangles = vec![0usize; total];
    let mut vs_phong: Vec<Option<VsPhong>> = vec![None; total];
    let options_for = |c: &Candidate| RenderOptions {
        width: config.width,
        height: config.height,
        shading: c.shading,
        specular: SpecularModel::Reflection,
        power: c.power,
        cull_backfaces: true,
        supersample: 1,
        // The renders run inside `pool` (one `install` per chunk or round),
        // whose size is `config.threads`; `None` makes the renderer use it.
        threads: None,
        simd: phong_raster::SimdPath::Auto,
    };
    // Renders candidate `c` of `scene`, an error naming it.
    let render_candidate =
        |scene: &Scene, c: &Candidate| render(scene, &options_for(c)).map_err(render_failed(c));

    // Warm-up round (not timed): the error of every candidate, in chunks so
    // that progress can be reported between them.
    const CHUNK: usize = 40;
    for first in (0..total).step_by(CHUNK) {
        let last = (first + CHUNK).min(total);
        pool.install(|| -> Result<(), StudyError> {
            for i in first..last {
                let c = &candidates[i];
                let scene = scene_for(&mut scenes, c);
                let frame = render_candidate(scene, c)?;
                let (_, reference, interior) = references
                    .iter()
                    .find(|(n, _, _)| *n == c.shininess)
                    .ok_or(StudyError::Reference)?;
                // Covered pixels are never black (see `study_scene`).
                let covered: Vec<bool> =
                    frame.color.iter().map(|p| *p != scene.background).collect();
                errors[i] = compare(
                    &reference.color,
                    &reference.covered,
                    interior,
                    &frame.color,
                    &covered,
                )?;
                triangles[i] = frame.stats.triangles;
                if let Shading::Adaptive(budget) = c.shading {
                    let p = render_candidate(
                        scene,
                        &Candidate {
                            shading: Shading::Phong,
                            ..*c
                        },
                    )?;
                    let g = render_candidate(
                        scene,
                        &Candidate {
                            shading: Shading::Gouraud,
                            ..*c
                        },
                    )?;
                    vs_phong[i] = Some(versus_phong(&frame, &p, &g, budget.lsb()));
                }
            }
            Ok(())
        })?;
        progress(&format!("measured the error of {last}/{total} candidates"));
    }

    // Timed rounds, interleaved over all candidates. One renderer and one
    // frame for all of them (every candidate has the study's size), so no
    // timed frame allocates a frame buffer: what is timed is the technique,
    // not the allocator and the page faults of a new 3 MiB buffer.
    let mut rr = RoundRobin::new(total);
    let mut renderer = Renderer::default();
    let mut frame = Frame::default();
    for round in 0..config.repeats {
        pool.install(|| {
            rr.round(|i| {
                let c = &candidates[i];
                let scene = scene_for(&mut scenes, c);
                renderer
                    .render_into(scene, &options_for(c), &mut frame)
                    .map_err(render_failed(c))?;
                std::hint::black_box(&frame);
                Ok::<(), StudyError>(())
            })
        })?;
        progress(&format!("timing round {}/{}", round + 1, config.repeats));
    }
    let timings = rr.stats();

    let measurements: Vec<Measurement> = candidates
        .iter()
        .enumerate()
        .map(|(i, &candidate)| Measurement {
            candidate,
            triangles: triangles[i],
            time: timings[i],
            error: errors[i],
            vs_phong: vs_phong[i],
        })
        .collect();
    let fits = fit_orders(config, &measurements, config.fit_min_triangles);
    let fine_fits = fit_orders(config, &measurements, config.fine_fit_min_triangles);
    progress(&format!("done in {:.1} s", start.elapsed().as_secs_f64()));
    Ok(StudyReport {
        config: config.clone(),
        measurements,
        fits,
        fine_fits,
        f32_floor,
        elapsed: start.elapsed(),
    })
}

/// The study's error for a failed render of candidate `c`.
fn render_failed(c: &Candidate) -> impl FnOnce(RenderError) -> StudyError + '_ {
    |source| StudyError::Render {
        candidate: describe(c),
        source,
    }
}

/// An adaptive frame against the Phong frame of the same candidate (and
/// the Gouraud frame against the Phong frame, for the least share of pixels
/// any correct choice must light per pixel).
fn versus_phong(
    adaptive: &phong_raster::Frame,
    phong: &phong_raster::Frame,
    gouraud: &phong_raster::Frame,
    budget: f64,
) -> VsPhong {
    let max_linear_lsb = adaptive
        .color
        .iter()
        .zip(&phong.color)
        .map(|(a, p)| f64::from((*a - *p).abs().max_element()) * 255.0)
        .fold(0.0, f64::max);
    let max_byte = adaptive
        .to_rgba8()
        .iter()
        .zip(phong.to_rgba8())
        .map(|(a, p)| a.abs_diff(p))
        .max()
        .unwrap_or(0);
    let st = &adaptive.stats;
    #[expect(clippy::cast_precision_loss, reason = "pixel counts < 2⁵³")]
    let share = |n: usize| n as f64 / st.pixels_shaded.max(1) as f64;
    let gouraud_over = gouraud
        .color
        .iter()
        .zip(&phong.color)
        .filter(|(g, p)| f64::from((**g - **p).abs().max_element()) * 255.0 > budget)
        .count();
    VsPhong {
        max_linear_lsb,
        max_byte,
        phong_pixels: share(st.phong.pixels),
        flat_pixels: share(st.flat.pixels),
        gouraud_over_budget: share(gouraud_over),
    }
}

/// The scene of a candidate's mesh, with the candidate's exponent.
fn scene_for<'a>(scenes: &'a mut [(MeshSpec, Scene)], c: &Candidate) -> &'a Scene {
    let idx = scenes.iter().position(|(s, _)| *s == c.mesh).unwrap_or(0);
    let scene = &mut scenes[idx].1;
    scene.materials[0].shininess = c.shininess;
    scene
}

/// `phong/ico3/n=500/powf` style description for error messages.
fn describe(c: &Candidate) -> String {
    format!(
        "{}/{}/n={}/{}",
        shading_name(c.shading),
        c.mesh.label(),
        c.shininess,
        power_name(c.power)
    )
}

/// The image of the exact unit sphere with the f32 lighting of `phong-lighting`
/// at the exact hit points and normals (computed in f64, rounded once to f32),
/// and its coverage.
///
/// Rays follow the pixel-centre convention of `phong_raster::raycast_sphere`:
///
/// ```text
/// ξ = (2(x + ½)/W − 1)·tan(fovy/2)·W/H,   η = (1 − 2(y + ½)/H)·tan(fovy/2)
/// d = normalize(f + ξ·s + η·u),  hit: the nearer root of ‖eye + t·d‖ = 1
/// ```
///
/// Comparing it with the f64 reference isolates the error of f32 arithmetic
/// in the lighting from every geometric approximation.
fn f32_exact_geometry(scene: &Scene, width: u32, height: u32) -> (Vec<Vec3>, Vec<bool>) {
    let cam = &scene.camera;
    let eye = cam.eye.as_dvec3();
    let f = (cam.target.as_dvec3() - eye).normalize_or_zero();
    let s = f.cross(cam.up.as_dvec3()).normalize_or_zero();
    let u = s.cross(f);
    let t = (f64::from(cam.fovy_deg).to_radians() * 0.5).tan();
    let (wf, hf) = (f64::from(width.max(1)), f64::from(height.max(1)));
    let options = ShadeOptions::default();
    let n = (width as usize) * (height as usize);
    let mut color = vec![scene.background; n];
    let mut covered = vec![false; n];
    for y in 0..height {
        for x in 0..width {
            let xi = (2.0 * (f64::from(x) + 0.5) / wf - 1.0) * t * wf / hf;
            let eta = (1.0 - 2.0 * (f64::from(y) + 0.5) / hf) * t;
            let d = (f + xi * s + eta * u).normalize();
            let b = d.dot(eye);
            let q = eye - b * d;
            let disc = (1.0 - q.length()) * (1.0 + q.length());
            if disc <= 0.0 {
                continue;
            }
            let p = eye + (-b - disc.sqrt()) * d;
            let point = SurfacePoint {
                position: p.as_vec3(),
                normal: p.normalize_or_zero().as_vec3(),
                to_viewer: (eye - p).normalize_or_zero().as_vec3(),
            };
            let i = (y as usize) * (width as usize) + x as usize;
            color[i] = shade_clamped(
                &scene.materials[0],
                scene.ambient,
                &scene.lights,
                &point,
                &options,
            );
            covered[i] = true;
        }
    }
    (color, covered)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scene's documented range of values: covered pixels are never black
    /// (so coverage can be read from the colour) and never clamped.
    #[test]
    fn study_scene_stays_between_background_and_one() {
        for n in [1.0, 10.0, 500.0] {
            let scene = study_scene(n);
            let image = study_reference(&scene, n, 96, 96).expect("valid camera");
            let covered: Vec<DVec3> = image
                .color
                .iter()
                .zip(&image.covered)
                .filter_map(|(c, &k)| k.then_some(*c))
                .collect();
            assert!(
                covered.len() > 2000,
                "the sphere fills a good part of the image"
            );
            let lo = covered
                .iter()
                .map(|c| c.min_element())
                .fold(f64::INFINITY, f64::min);
            let hi = covered.iter().map(|c| c.max_element()).fold(0.0, f64::max);
            // ka·Ia in the blue channel: 0.25·0.15 = 0.0375, exactly the floor.
            assert!(lo >= 0.0375 - 1e-9, "n={n}: darkest {lo}");
            assert!(hi < 0.9, "n={n}: brightest {hi} (must stay unclamped)");
        }
    }

    #[test]
    fn f32_exact_geometry_matches_the_reference_coverage() {
        let scene = study_scene(10.0);
        let (color, covered) = f32_exact_geometry(&scene, 64, 48);
        let image = raycast_sphere(
            &scene,
            &AnalyticSphere {
                center: DVec3::ZERO,
                radius: 1.0,
                material: study_material(10.0),
            },
            &ReferenceOptions {
                width: 64,
                height: 48,
                specular: SpecularModel::Reflection,
            },
        )
        .expect("valid camera");
        assert_eq!(covered, image.covered, "same rays, same hits");
        let interior = image.interior(0);
        let m = compare(&image.color, &image.covered, &interior, &color, &covered).unwrap();
        // f32 lighting of values below 1: a few ULP (1e-7), far below 1/255.
        assert!(m.max_lsb < 1e-3, "{m:?}");
    }

    #[test]
    fn invalid_configuration_is_an_error_not_a_panic() {
        let mut c = StudyConfig::quick();
        c.width = 0;
        assert!(
            matches!(run(&c, &mut |_| {}), Err(StudyError::InvalidConfig(_))),
            "zero width"
        );
    }
}
