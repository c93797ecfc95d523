//! The analytic-sphere ground truth against closed-form images.

use glam::{DVec3, Vec3};
use phong_lighting::{Illum, Light, Material, SpecularModel};
use phong_raster::{
    AnalyticSphere, Camera, ReferenceImage, ReferenceOptions, Scene, raycast_sphere,
};
use proptest::prelude::*;

/// The closed forms below and the ray caster both run in f64 on coordinates
/// of size ≤ 10; their results agree to ~1e-14. The documented bound of
/// `raycast_sphere` is 1e-9, which is what is checked.
const EXACT_TOL: f64 = 1e-9;

/// Pixels whose centre ray is this close (in sin ψ) to the tangent cone are
/// not checked for coverage: there the classification is a rounding coin-flip.
const TANGENT_BAND: f64 = 1e-9;

fn scene(camera: Camera, ambient: Vec3, lights: Vec<Light>) -> Scene {
    Scene {
        camera,
        background: Vec3::new(0.1, 0.2, 0.3),
        ambient,
        lights,
        materials: Vec::new(),
        meshes: Vec::new(),
    }
}

/// A sphere of the default material.
fn plain_sphere(center: DVec3, radius: f64) -> AnalyticSphere {
    AnalyticSphere {
        center,
        radius,
        material: Material::default(),
    }
}

/// A `width × height` image with the default specular model.
fn size(width: u32, height: u32) -> ReferenceOptions {
    ReferenceOptions {
        width,
        height,
        ..Default::default()
    }
}

/// The material of the two lit cases below, with exponent `shininess`.
fn lit_material(shininess: f32) -> Material {
    Material {
        ka: Vec3::new(0.3, 0.2, 0.1),
        kd: Vec3::new(0.5, 0.25, 0.125),
        ks: Vec3::new(0.25, 0.5, 0.375),
        ke: Vec3::ZERO,
        shininess,
        illum: Illum::Specular,
    }
}

/// The centre of the sphere of the lit cases.
const LIT_CENTER: DVec3 = DVec3::new(0.3, 0.1, -0.2);
/// The radius of the sphere of the lit cases.
const LIT_RADIUS: f64 = 1.5;

/// The sphere at [`LIT_CENTER`] of radius [`LIT_RADIUS`] in `material`, as the
/// reference casts it into a `w × h` image with `specular` (the lit cases).
fn cast_lit_sphere(
    sc: &Scene,
    material: Material,
    (w, h): (u32, u32),
    specular: SpecularModel,
) -> ReferenceImage {
    let sphere = AnalyticSphere {
        center: LIT_CENTER,
        radius: LIT_RADIUS,
        material,
    };
    let options = ReferenceOptions {
        specular,
        ..size(w, h)
    };
    raycast_sphere(sc, &sphere, &options).expect("a valid camera")
}

fn oblique_camera() -> Camera {
    Camera {
        eye: Vec3::new(1.0, 2.0, 4.0),
        target: Vec3::new(0.2, -0.1, 0.3),
        up: Vec3::Y,
        fovy_deg: 50.0,
        near: 0.1,
        far: 100.0,
    }
}

/// The pixel-centre ray of `gluLookAt` + `gluPerspective`, written out here
/// independently: pixel (x, y) ↦ NDC (2(x+½)/W − 1, 1 − 2(y+½)/H).
fn pixel_ray(cam: &Camera, w: u32, h: u32, x: u32, y: u32) -> DVec3 {
    let eye = cam.eye.as_dvec3();
    let f = (cam.target.as_dvec3() - eye).normalize();
    let s = f.cross(cam.up.as_dvec3()).normalize();
    let u = s.cross(f);
    let t = (f64::from(cam.fovy_deg).to_radians() / 2.0).tan();
    let nx = 2.0 * (f64::from(x) + 0.5) / f64::from(w) - 1.0;
    let ny = 1.0 - 2.0 * (f64::from(y) + 0.5) / f64::from(h);
    (f + s * nx * t * f64::from(w) / f64::from(h) + u * ny * t).normalize()
}

/// With a point light at the eye, L = V, so R·V = 2(N·L)² − 1 and N·H = N·L;
/// and N·L = cos i = √(1 − (D·sin ψ / r)²) where ψ is the angle between the
/// ray and the direction to the centre and D the distance to it.
fn light_at_eye_case(specular: SpecularModel) {
    let cam = oblique_camera();
    let (w, h) = (61, 47);
    let (center, radius) = (LIT_CENTER, LIT_RADIUS);
    let m = lit_material(7.0);
    let (ia, il) = (Vec3::new(0.5, 0.25, 1.0), Vec3::new(0.75, 1.0, 0.5));
    let sc = scene(
        cam,
        ia,
        vec![Light::Point {
            position: cam.eye,
            intensity: il,
        }],
    );
    let img = cast_lit_sphere(&sc, m, (w, h), specular);
    let to_center = center - cam.eye.as_dvec3();
    let dist = to_center.length();
    let (mut hits, mut checked) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            let d = pixel_ray(&cam, w, h, x, y);
            let sin_psi = d.cross(to_center).length() / dist;
            if (sin_psi - radius / dist).abs() < TANGENT_BAND {
                continue;
            }
            checked += 1;
            let inside = sin_psi < radius / dist;
            assert_eq!(img.covered[i], inside, "coverage of pixel ({x}, {y})");
            let want = if inside {
                hits += 1;
                let cos_i = (1.0 - (dist * sin_psi / radius).powi(2)).max(0.0).sqrt();
                let spec_base = match specular {
                    SpecularModel::Reflection => (2.0 * cos_i * cos_i - 1.0).max(0.0),
                    SpecularModel::HalfVector => cos_i,
                    other => panic!("no closed form for {other:?}"),
                };
                (m.ka.as_dvec3() * ia.as_dvec3()
                    + il.as_dvec3()
                        * (m.kd.as_dvec3() * cos_i + m.ks.as_dvec3() * spec_base.powf(7.0)))
                .clamp(DVec3::ZERO, DVec3::ONE)
            } else {
                sc.background.as_dvec3()
            };
            let err = (img.color[i] - want).abs().max_element();
            assert!(
                err <= EXACT_TOL,
                "{specular:?}, pixel ({x}, {y}): {} vs {want}",
                img.color[i]
            );
        }
    }
    assert!(
        hits > 300 && checked > w * h - 10,
        "the sphere is in view ({hits} hits)"
    );
}

/// The textbook Phong equation for one surface point, written out naively in
/// f64 with no code of `phong-lighting`: the independent judge of the
/// reference's lighting (which uses `phong_lighting::f64::shade`, the same
/// equation as the code the reference judges).
///
/// ```text
/// I = clamp(ka·Ia + Σ Il·(kd·max(N·L, 0) + ks·max(S, 0)ⁿ), 0, 1)   (terms only if N·L > 0)
/// S = R·V with R = 2(N·L)N − L (Phong) or N·H with H = (L + V)/|L + V| (Blinn)
/// ```
fn naive_phong(
    m: &Material,
    ia: DVec3,
    lights: &[(DVec3, DVec3)],
    n: DVec3,
    v: DVec3,
    specular: SpecularModel,
) -> DVec3 {
    let (ka, kd, ks) = (m.ka.as_dvec3(), m.kd.as_dvec3(), m.ks.as_dvec3());
    let mut i = ka * ia;
    for &(l, il) in lights {
        let n_dot_l = n.x * l.x + n.y * l.y + n.z * l.z;
        if n_dot_l <= 0.0 {
            continue;
        }
        let s = match specular {
            SpecularModel::Reflection => {
                let r = n * (2.0 * n_dot_l) - l;
                r.x * v.x + r.y * v.y + r.z * v.z
            }
            SpecularModel::HalfVector => {
                let h = l + v;
                (n.x * h.x + n.y * h.y + n.z * h.z) / (h.x * h.x + h.y * h.y + h.z * h.z).sqrt()
            }
            other => panic!("no closed form for {other:?}"),
        };
        let spec = if s > 0.0 {
            s.min(1.0).powf(f64::from(m.shininess))
        } else {
            0.0
        };
        i += il * (kd * n_dot_l + ks * spec);
    }
    i.clamp(DVec3::ZERO, DVec3::ONE)
}

fn naive_case(specular: SpecularModel) {
    // A local viewer, an off-axis point light and a directional fill: no special
    // geometry (the closed forms above need L = V).
    let cam = oblique_camera();
    let (w, h) = (53, 41);
    let (center, radius) = (LIT_CENTER, LIT_RADIUS);
    let material = lit_material(23.0);
    let ia = Vec3::new(0.5, 0.25, 1.0);
    let lamp = Vec3::new(-3.0, 4.0, 2.5);
    let sun = Vec3::new(1.0, -0.5, 2.0);
    let (il_lamp, il_sun) = (Vec3::new(0.75, 1.0, 0.5), Vec3::new(0.2, 0.1, 0.3));
    let sc = scene(
        cam,
        ia,
        vec![
            Light::Point {
                position: lamp,
                intensity: il_lamp,
            },
            Light::Directional {
                to_light: sun,
                intensity: il_sun,
            },
        ],
    );
    let img = cast_lit_sphere(&sc, material, (w, h), specular);
    let eye = cam.eye.as_dvec3();
    let mut checked = 0;
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            let d = pixel_ray(&cam, w, h, x, y);
            // |eye + t·d − c|² = r²: t² + 2(d·oc)t + |oc|² − r² = 0, nearer root.
            let oc = eye - center;
            let (b, c) = (d.dot(oc), oc.dot(oc) - radius * radius);
            let disc = b * b - c;
            if disc <= 1e-6 {
                continue; // a miss, or too close to the tangent to judge coverage
            }
            let t = -b - disc.sqrt();
            let p = eye + d * t;
            let n = (p - center) / radius;
            let v = (eye - p).normalize();
            let lights = [
                ((lamp.as_dvec3() - p).normalize(), il_lamp.as_dvec3()),
                (sun.as_dvec3().normalize(), il_sun.as_dvec3()),
            ];
            // The specular term switches on at N·L = 0 with its full value: a
            // pixel within rounding of that edge may go either way.
            if lights.iter().any(|(l, _)| n.dot(*l).abs() < 1e-9) {
                continue;
            }
            assert!(img.covered[i], "pixel ({x}, {y}) is on the sphere");
            let want = naive_phong(&material, ia.as_dvec3(), &lights, n, v, specular);
            let err = (img.color[i] - want).abs().max_element();
            assert!(
                err <= EXACT_TOL,
                "{specular:?}, pixel ({x}, {y}): {} vs naive {want}",
                img.color[i]
            );
            checked += 1;
        }
    }
    assert!(checked > 300, "the sphere is in view ({checked} pixels)");
}

/// Both specular models, each on its own (a failure names the model).
const MODELS: [SpecularModel; 2] = [SpecularModel::Reflection, SpecularModel::HalfVector];

#[test]
fn general_scene_matches_a_naive_textbook_evaluation() {
    MODELS.into_iter().for_each(naive_case);
}

#[test]
fn light_at_the_eye_matches_the_closed_form() {
    MODELS.into_iter().for_each(light_at_eye_case);
}

#[test]
fn rows_start_at_the_top_and_x_grows_to_the_right() {
    let cam = Camera {
        eye: Vec3::new(0.0, 0.0, 5.0),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fovy_deg: 60.0,
        near: 0.1,
        far: 100.0,
    };
    let sc = scene(cam, Vec3::ONE, Vec::new());
    let sphere = plain_sphere(DVec3::new(1.0, 1.0, 0.0), 0.3);
    let img = raycast_sphere(&sc, &sphere, &size(40, 40)).expect("a valid camera");
    let covered: Vec<(usize, usize)> = (0..40 * 40)
        .filter(|&i| img.covered[i])
        .map(|i| (i % 40, i / 40))
        .collect();
    assert!(!covered.is_empty(), "the sphere is in view");
    assert!(
        covered.iter().all(|&(x, y)| x > 20 && y < 20),
        "+x right, +y up = the top rows"
    );
}

#[test]
fn a_sphere_behind_the_near_plane_shows_its_back_side_or_nothing() {
    let cam = Camera {
        eye: Vec3::ZERO,
        target: Vec3::NEG_Z,
        up: Vec3::Y,
        fovy_deg: 90.0,
        near: 1.0,
        far: 3.0,
    };
    let sc = scene(cam, Vec3::ONE, Vec::new());
    let opts = size(9, 9);
    // The eye is inside the sphere: every ray hits its far side, at depth
    // ≈ 2 in [near, far].
    let around = plain_sphere(DVec3::new(0.0, 0.0, -0.5), 2.0);
    let img = raycast_sphere(&sc, &around, &opts).expect("a valid camera");
    assert!(
        img.covered.iter().all(|&c| c),
        "the far side of an enclosing sphere covers the view"
    );
    // Entirely closer than the near plane: nothing.
    let close = plain_sphere(DVec3::new(0.0, 0.0, -0.5), 0.25);
    let img = raycast_sphere(&sc, &close, &opts).expect("a valid camera");
    assert!(img.covered.iter().all(|&c| !c), "clipped by the near plane");
    // Entirely beyond the far plane: nothing.
    let far = plain_sphere(DVec3::new(0.0, 0.0, -10.0), 1.0);
    let img = raycast_sphere(&sc, &far, &opts).expect("a valid camera");
    assert!(img.covered.iter().all(|&c| !c), "clipped by the far plane");
}

#[test]
fn invalid_cameras_and_huge_images_give_none() {
    let sphere = plain_sphere(DVec3::ZERO, 1.0);
    let opts = size(8, 8);
    let good = oblique_camera();
    let bad = [
        Camera {
            target: good.eye,
            ..good
        },
        Camera {
            up: Vec3::ZERO,
            ..good
        },
        Camera {
            up: good.target - good.eye,
            ..good
        },
        Camera {
            fovy_deg: 180.0,
            ..good
        },
        Camera { near: 0.0, ..good },
        Camera { far: 0.05, ..good },
        Camera {
            eye: Vec3::NAN,
            ..good
        },
    ];
    for cam in bad {
        assert!(
            raycast_sphere(&scene(cam, Vec3::ONE, Vec::new()), &sphere, &opts).is_none(),
            "{cam:?}"
        );
    }
    let huge = size(1 << 16, 1 << 16);
    assert!(
        raycast_sphere(&scene(good, Vec3::ONE, Vec::new()), &sphere, &huge).is_none(),
        "2³² pixels"
    );
    let empty = size(0, 5);
    let img = raycast_sphere(&scene(good, Vec3::ONE, Vec::new()), &sphere, &empty)
        .expect("an empty image");
    assert!(
        img.color.is_empty() && img.covered.is_empty(),
        "0 × 5 pixels"
    );
    let nothing = AnalyticSphere {
        radius: -1.0,
        ..sphere
    };
    let img = raycast_sphere(&scene(good, Vec3::ONE, Vec::new()), &nothing, &opts)
        .expect("a valid camera");
    assert!(
        img.covered.iter().all(|&c| !c),
        "a negative radius covers nothing"
    );
}

#[test]
fn compare_splits_interior_and_silhouette() {
    let sc = scene(oblique_camera(), Vec3::splat(0.5), Vec::new());
    let sphere = plain_sphere(DVec3::new(0.3, 0.1, -0.2), 0.7);
    let img = raycast_sphere(&sc, &sphere, &size(32, 24)).expect("a valid camera");
    let same: Vec<Vec3> = img.color.iter().map(|c| c.as_vec3()).collect();
    let d = img.compare(&same, 1).expect("same size");
    // f32 rounding of values in [0, 1]: ≤ 2⁻²⁵.
    assert!(d.rmse < 3e-8 && d.max_interior < 3e-8, "{d:?}");
    let interior = img.interior(1);
    let n_in = interior.iter().filter(|&&b| b).count();
    assert_eq!(d.interior_pixels, n_in, "interior count");
    assert!(
        n_in > 0 && n_in < img.covered.iter().filter(|&&b| b).count(),
        "erosion removes the rim"
    );
    // Offsetting only the interior by 0.1 puts all the error there.
    let shifted: Vec<Vec3> = same
        .iter()
        .zip(&interior)
        .map(|(&c, &i)| if i { c + Vec3::splat(0.1) } else { c })
        .collect();
    let d = img.compare(&shifted, 1).expect("same size");
    assert!(
        (d.rmse_interior - 0.1).abs() < 1e-6 && d.rmse_outside < 3e-8,
        "{d:?}"
    );
    let expected_all = 0.1 * (n_in as f64 / img.color.len() as f64).sqrt();
    assert!(
        (d.rmse - expected_all).abs() < 1e-6,
        "{d:?} vs {expected_all}"
    );
    assert!(img.compare(&same[1..], 1).is_none(), "size mismatch");
}

fn unit_vec() -> impl Strategy<Value = DVec3> {
    (-1.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

proptest! {

    /// Any valid camera and sphere: colours are finite and in [0, 1], the
    /// background is exact where nothing is hit, and the centre ray hits a
    /// sphere that sits on the view axis in front of the near plane.
    #[test]
    fn images_are_finite_clamped_and_see_what_is_in_front(
        dir in unit_vec(),
        dist in 1.5f64..50.0,
        radius in 0.01f64..1.0,
        fovy in 5.0f32..170.0,
        light in unit_vec(),
        shininess in 0.0f32..500.0,
    ) {
        let eye = (dir * dist).as_vec3();
        let up = if dir.y.abs() > 0.9 { Vec3::X } else { Vec3::Y };
        let cam = Camera { eye, target: Vec3::ZERO, up, fovy_deg: fovy, near: 0.1, far: 100.0 };
        let sc = scene(cam, Vec3::splat(0.2), vec![
            Light::Directional { to_light: light.as_vec3(), intensity: Vec3::ONE },
            Light::Point { position: (light * 3.0).as_vec3(), intensity: Vec3::splat(0.5) },
        ]);
        let material = Material { ks: Vec3::splat(0.5), shininess, ..Material::default() };
        let sphere = AnalyticSphere { center: DVec3::ZERO, radius, material };
        let img = raycast_sphere(&sc, &sphere, &size(15, 11))
            .expect("a valid camera");
        for (c, &cov) in img.color.iter().zip(&img.covered) {
            prop_assert!(c.is_finite() && c.min_element() >= 0.0 && c.max_element() <= 1.0, "{}", c);
            if !cov {
                prop_assert_eq!(*c, sc.background.as_dvec3());
            }
        }
        prop_assert!(img.covered[5 * 15 + 7], "the centre pixel looks at the sphere");
    }
}
