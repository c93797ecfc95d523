//! Property tests of `shade`: f32 against the f64 reference, bounds, additivity,
//! rotation invariance, and no NaN for any finite input.

mod common;

use common::{hemisphere_dvec3, rgb, rotate, shininess, to_f32, to_f64, unit_dvec3};
use glam::{DVec3, Vec3};
use phong_lighting::f64 as p64;
use phong_lighting::{
    Illum, Light, Material, ShadeOptions, SpecularModel, SpecularPower, SurfacePoint, shade,
};
use proptest::prelude::*;

const MODELS: [SpecularModel; 2] = [SpecularModel::Reflection, SpecularModel::HalfVector];
const POWERS: [SpecularPower; 4] = [
    SpecularPower::Powf,
    SpecularPower::Integer,
    SpecularPower::Fast,
    SpecularPower::Schlick,
];

/// One light, described in f64: a direction and, for a point light, a distance.
#[derive(Debug, Clone, Copy)]
struct TestLight {
    to_light: DVec3,
    /// `None`: directional; `Some(d)`: point light at `P + d·to_light`.
    distance: Option<f64>,
    intensity: DVec3,
}

fn test_light() -> impl Strategy<Value = TestLight> {
    (
        unit_dvec3(),
        prop_oneof![Just(None), (1.0f64..10.0).prop_map(Some)],
        rgb(),
    )
        .prop_map(|(to_light, distance, intensity)| TestLight {
            to_light,
            distance,
            intensity,
        })
}

fn material64() -> impl Strategy<Value = p64::Material> {
    (rgb(), rgb(), rgb(), rgb(), shininess(), 0usize..3).prop_map(|(ka, kd, ks, ke, n, i)| {
        p64::Material {
            ka,
            kd,
            ks,
            ke: ke * 0.1,
            // n ≥ 1: xⁿ is then Lipschitz with constant n on [0, 1], which the
            // tolerance below uses; n < 1 has an infinite slope at x = 0.
            shininess: n.max(1.0),
            illum: [Illum::Color, Illum::Diffuse, Illum::Specular][i],
        }
    })
}

fn to_f32_material(m: &p64::Material) -> Material {
    Material {
        ka: to_f32(m.ka),
        kd: to_f32(m.kd),
        ks: to_f32(m.ks),
        ke: to_f32(m.ke),
        shininess: m.shininess as f32,
        illum: m.illum,
    }
}

/// The f32 scene and the f64 scene built from exactly the same (f32) numbers.
fn both_lights(lights: &[TestLight], position: Vec3) -> (Vec<Light>, Vec<p64::Light>) {
    let l32: Vec<Light> = lights
        .iter()
        .map(|l| match l.distance {
            None => Light::Directional {
                to_light: to_f32(l.to_light),
                intensity: to_f32(l.intensity),
            },
            Some(d) => Light::Point {
                position: position + to_f32(l.to_light * d),
                intensity: to_f32(l.intensity),
            },
        })
        .collect();
    let l64 = l32
        .iter()
        .map(|l| match *l {
            Light::Directional {
                to_light,
                intensity,
            } => p64::Light::Directional {
                to_light: to_f64(to_light),
                intensity: to_f64(intensity),
            },
            Light::Point {
                position,
                intensity,
            } => p64::Light::Point {
                position: to_f64(position),
                intensity: to_f64(intensity),
            },
            other => panic!("a light type this test does not know: {other:?}"),
        })
        .collect();
    (l32, l64)
}

/// Tolerance of f32 against f64, per channel (the bound is stated per
/// channel: each channel's own coefficients and intensities).
///
/// Each cosine (L·N, R·V or N·H) is computed in f32 from inputs that are unit
/// only to f32 rounding: a normalisation, two or three dot products and the
/// R·V formula, fewer than 16 roundings of 2⁻²⁴ each, so |Δcos| ≤ 16·2⁻²⁴ = 8ε
/// (ε = `f32::EPSILON` = 2⁻²³); a point light's direction also carries the
/// rounding of the positions, ≤ ε·|position|/distance. On [0, 1] xⁿ moves by at
/// most n·|Δcos| (n ≥ 1), Fast adds its relative error 1e-5, the sums add a few
/// ε of the value. Margin ×2.
fn tolerance(
    m: &Material,
    lights: &[TestLight],
    position: Vec3,
    ia: Vec3,
    power: SpecularPower,
) -> Vec3 {
    let eps = f32::EPSILON;
    let mut tol = 8.0 * eps * (m.ke + m.ka * ia);
    for l in lights {
        let geometry = match l.distance {
            None => 1.0,
            Some(d) => 1.0 + (position.length() + d as f32) / d as f32,
        };
        let d_cos = 8.0 * eps * geometry;
        let il = to_f32(l.intensity);
        let fast = if power == SpecularPower::Fast {
            1e-5
        } else {
            0.0
        };
        tol += il
            * (m.kd * (d_cos + 4.0 * eps)
                + m.ks * ((1.0 + m.shininess) * d_cos + fast + 4.0 * eps));
    }
    2.0 * tol
}

/// Whether `got` is within `tol` of `reference` in every channel.
fn within(got: Vec3, reference: DVec3, tol: Vec3) -> bool {
    (to_f64(got) - reference).abs().cmple(to_f64(tol)).all()
}

/// A surface point near the highlight of one light, for shininess 100 … 10⁴:
/// V is R rotated by δ with cos δ = s^(1/n), s log-uniform in [2⁻³⁰, 1], so the
/// specular power (≈ s for Phong, larger for Blinn, whose N·H is cos(≈δ/2))
/// is above the flush threshold: the (1 + n)·8ε part of the tolerance is the
/// one exercised. L is kept at least 3° above the horizon. No rejection.
#[derive(Debug, Clone, Copy)]
struct Highlight {
    normal: DVec3,
    to_light: DVec3,
    to_viewer: DVec3,
    shininess: f64,
}

fn highlight() -> impl Strategy<Value = Highlight> {
    (
        unit_dvec3(),
        0.05f64..=1.0,
        0.0f64..std::f64::consts::TAU,
        2.0f64..=4.0,
        0.0f64..=30.0,
        0.0f64..std::f64::consts::TAU,
    )
        .prop_map(|(normal, cos_l, phi_l, log_n, s_bits, phi_v)| {
            let (u, w) = normal.any_orthonormal_pair();
            let sin_l = (1.0 - cos_l * cos_l).sqrt();
            let to_light = normal * cos_l + (u * phi_l.cos() + w * phi_l.sin()) * sin_l;
            let r = normal * (2.0 * to_light.dot(normal)) - to_light;
            let shininess = 10f64.powf(log_n);
            let delta = 2f64.powf(-s_bits / shininess).min(1.0).acos();
            let (a, b) = r.any_orthonormal_pair();
            let to_viewer = r * delta.cos() + (a * phi_v.cos() + b * phi_v.sin()) * delta.sin();
            Highlight {
                normal,
                to_light,
                to_viewer,
                shininess,
            }
        })
}

/// Whether any light is within `margin` of a discontinuity of the model in f64:
/// L·N = 0 (the specular term switches on with its full value) or L = −V.
fn near_discontinuity(
    n: DVec3,
    v: DVec3,
    lights: &[p64::Light],
    position: DVec3,
    margin: f64,
) -> bool {
    lights.iter().any(|l| {
        let dir = match *l {
            p64::Light::Directional { to_light, .. } => to_light,
            p64::Light::Point { position: q, .. } => q - position,
            other => panic!("a light type this test does not know: {other:?}"),
        }
        .normalize();
        n.dot(dir).abs() < margin || (dir + v).length() < margin
    })
}

/// The inputs of the no-NaN tests in the precision of `$lib` (`phong_lighting`
/// or `phong_lighting::f64`, vectors `$V`), from 25 numbers `$v`, three a
/// vector: a material of illum `$illum`, a point and a directional light, a
/// surface point, and the ambient intensity.
macro_rules! finite_inputs {
    ($lib:path, $V:ident, $v:expr, $illum:expr) => {{
        use $lib::{Light, Material, SurfacePoint};
        let v = &$v;
        let vec = |i: usize| $V::new(v[i], v[i + 1], v[i + 2]);
        let m = Material {
            ka: vec(0),
            kd: vec(3),
            ks: vec(6),
            ke: vec(9),
            shininess: v[12],
            illum: Illum::from_mtl($illum).0,
        };
        let lights = [
            Light::Point {
                position: vec(13),
                intensity: vec(16),
            },
            Light::Directional {
                to_light: vec(19),
                intensity: vec(16),
            },
        ];
        let p = SurfacePoint {
            position: vec(22),
            normal: vec(19),
            to_viewer: vec(13),
        };
        (m, lights, p, vec(3))
    }};
}

proptest! {
    #[test]
    fn f32_matches_the_f64_reference(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in unit_dvec3(),
        position in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_map(|(x, y, z)| DVec3::new(x, y, z)),
        lights in prop::collection::vec(test_light(), 0..4),
        ia in rgb(),
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let m32 = to_f32_material(&m);
        let m64 = p64::Material { shininess: f64::from(m32.shininess), ..m };
        let m64 = p64::Material { ka: to_f64(m32.ka), kd: to_f64(m32.kd), ks: to_f64(m32.ks), ke: to_f64(m32.ke), ..m64 };
        let (n32, v32, p32, ia32) = (to_f32(normal), to_f32(to_viewer), to_f32(position), to_f32(ia));
        let (l32, l64) = both_lights(&lights, p32);
        let point64 = p64::SurfacePoint { position: to_f64(p32), normal: to_f64(n32), to_viewer: to_f64(v32) };
        prop_assume!(!near_discontinuity(point64.normal, point64.to_viewer, &l64, point64.position, 1e-4));
        let got = shade(&m32, ia32, &l32, &SurfacePoint { position: p32, normal: n32, to_viewer: v32 }, &options);
        let reference = p64::shade(&m64, to_f64(ia32), &l64, &point64, &options);
        let tol = tolerance(&m32, &lights, p32, ia32, POWERS[power]);
        prop_assert!(within(got, reference, tol), "error {} > {tol}: {got} vs {reference}", (to_f64(got) - reference).abs());
    }

    #[test]
    fn f32_matches_the_f64_reference_near_the_highlight(
        h in highlight(),
        ks in rgb(),
        intensity in rgb(),
        distance in prop_oneof![Just(None), (1.0f64..10.0).prop_map(Some)],
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let m32 = Material {
            ka: Vec3::ZERO, kd: Vec3::ZERO, ks: to_f32(ks), ke: Vec3::ZERO,
            shininess: h.shininess as f32, illum: Illum::Specular,
        };
        let m64 = p64::Material {
            ka: DVec3::ZERO, kd: DVec3::ZERO, ks: to_f64(m32.ks), ke: DVec3::ZERO,
            shininess: f64::from(m32.shininess), illum: Illum::Specular,
        };
        let lights = [TestLight { to_light: h.to_light, distance, intensity }];
        let (n32, v32) = (to_f32(h.normal), to_f32(h.to_viewer));
        let (l32, l64) = both_lights(&lights, Vec3::ZERO);
        let point64 = p64::SurfacePoint { position: DVec3::ZERO, normal: to_f64(n32), to_viewer: to_f64(v32) };
        let got = shade(&m32, Vec3::ZERO, &l32, &SurfacePoint { position: Vec3::ZERO, normal: n32, to_viewer: v32 }, &options);
        let reference = p64::shade(&m64, DVec3::ZERO, &l64, &point64, &options);
        let tol = tolerance(&m32, &lights, Vec3::ZERO, Vec3::ZERO, POWERS[power]);
        prop_assert!(within(got, reference, tol), "n {}: error {} > {tol}: {got} vs {reference}", h.shininess, (to_f64(got) - reference).abs());
    }

    #[test]
    fn each_term_lies_between_zero_and_k_times_i(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in unit_dvec3(),
        light in test_light(),
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let m = p64::Material { illum: Illum::Specular, ke: DVec3::ZERO, ..m };
        let lights = [p64::Light::Directional { to_light: light.to_light, intensity: light.intensity }];
        let p = p64::SurfacePoint { position: DVec3::ZERO, normal, to_viewer };
        // Rounding of unit vectors lets a cosine exceed 1 by a few ULP; it is clamped.
        const SLACK: f64 = 1e-12;
        let diffuse = p64::shade(&p64::Material { ka: DVec3::ZERO, ks: DVec3::ZERO, ..m }, DVec3::ONE, &lights, &p, &options);
        prop_assert!(diffuse.cmpge(DVec3::ZERO).all(), "diffuse ≥ 0: {diffuse}");
        prop_assert!(diffuse.cmple(m.kd * light.intensity + SLACK).all(), "diffuse ≤ kd·Il: {diffuse}");
        let specular = p64::shade(&p64::Material { ka: DVec3::ZERO, kd: DVec3::ZERO, ..m }, DVec3::ONE, &lights, &p, &options);
        prop_assert!(specular.cmpge(DVec3::ZERO).all(), "specular ≥ 0: {specular}");
        prop_assert!(specular.cmple(m.ks * light.intensity + SLACK).all(), "specular ≤ ks·Il: {specular}");
        let ambient = p64::shade(&p64::Material { kd: DVec3::ZERO, ks: DVec3::ZERO, ..m }, DVec3::ONE, &lights, &p, &options);
        prop_assert_eq!(ambient, m.ka, "ambient = ka·Ia");
    }

    #[test]
    fn lights_add(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in hemisphere_dvec3(),
        lights in prop::collection::vec(test_light(), 1..5),
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let p = p64::SurfacePoint { position: DVec3::ZERO, normal, to_viewer };
        let (_, l64) = both_lights(&lights, Vec3::ZERO);
        let ia = DVec3::splat(0.3);
        let base = p64::shade(&m, ia, &[], &p, &options);
        let all = p64::shade(&m, ia, &l64, &p, &options);
        let sum = l64.iter().fold(base, |acc, l| acc + p64::shade(&m, ia, core::slice::from_ref(l), &p, &options) - base);
        // Sums of ≤ 5 terms ≤ 2 each, in f64.
        const TOL: f64 = 1e-13;
        if m.illum == Illum::Color {
            prop_assert_eq!(all, m.kd, "illum 0 ignores the lights");
        } else {
            prop_assert!((all - sum).abs().max_element() <= TOL, "{all} vs {sum}");
        }
    }

    #[test]
    fn rotating_n_l_v_together_changes_nothing(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in unit_dvec3(),
        lights in prop::collection::vec(test_light(), 1..4),
        axis in unit_dvec3(),
        angle in 0.0f64..std::f64::consts::TAU,
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let make = |rot: &dyn Fn(DVec3) -> DVec3| {
            let ls: Vec<p64::Light> = lights.iter().map(|l| match l.distance {
                None => p64::Light::Directional { to_light: rot(l.to_light), intensity: l.intensity },
                Some(d) => p64::Light::Point { position: rot(l.to_light * d), intensity: l.intensity },
            }).collect();
            let p = p64::SurfacePoint { position: DVec3::ZERO, normal: rot(normal), to_viewer: rot(to_viewer) };
            (ls, p)
        };
        let (l0, p0) = make(&|v| v);
        let (l1, p1) = make(&|v| rotate(v, axis, angle));
        prop_assume!(!near_discontinuity(p0.normal, p0.to_viewer, &l0, DVec3::ZERO, 1e-6));
        let ia = DVec3::splat(0.2);
        let a = p64::shade(&m, ia, &l0, &p0, &options);
        let b = p64::shade(&m, ia, &l1, &p1, &options);
        // The rotation moves each cosine by a few f64 ULP; xⁿ by n times that.
        let tol = 64.0 * f64::EPSILON * (1.0 + m.shininess) * (1.0 + lights.len() as f64);
        prop_assert!((a - b).abs().max_element() <= tol, "{a} vs {b}");
    }

    /// Any finite f32 input (`v32`) and any finite f64 input (`v64`), each
    /// with the same illum, model and power: no NaN from `shade` in either
    /// precision, and `shade_clamped` (f32) in [0, 1].
    #[test]
    fn no_nan_for_any_finite_input(
        v32 in prop::collection::vec(
            proptest::num::f32::NORMAL | proptest::num::f32::SUBNORMAL | proptest::num::f32::ZERO, 25),
        v64 in prop::collection::vec(
            proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO, 25),
        illum in 0u32..3,
        model in 0usize..2,
        power in 0usize..4,
    ) {
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let (m, lights, p, ia) = finite_inputs!(phong_lighting, Vec3, v32, illum);
        let i = shade(&m, ia, &lights, &p, &options);
        prop_assert!(!i.is_nan(), "f32: {i}");
        let c = phong_lighting::shade_clamped(&m, ia, &lights, &p, &options);
        prop_assert!(c.cmpge(Vec3::ZERO).all() && c.cmple(Vec3::ONE).all(), "f32 clamped: {c}");
        let (m, lights, p, ia) = finite_inputs!(phong_lighting::f64, DVec3, v64, illum);
        let i = p64::shade(&m, ia, &lights, &p, &options);
        prop_assert!(!i.is_nan(), "f64: {i}");
    }

    #[test]
    fn unit_scale_inputs_give_finite_results(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in unit_dvec3(),
        lights in prop::collection::vec(test_light(), 0..4),
        scale_exp in -30i32..30,
        model in 0usize..2,
        power in 0usize..4,
    ) {
        // Point lights at any distance from 1e-30 to 1e30: the robust normalisation.
        let s = 10f64.powi(scale_exp);
        let ls: Vec<Light> = lights.iter().map(|l| Light::Point {
            position: to_f32(l.to_light * s), intensity: to_f32(l.intensity) }).collect();
        let p = SurfacePoint { position: Vec3::ZERO, normal: to_f32(normal), to_viewer: to_f32(to_viewer) };
        let options = ShadeOptions { specular: MODELS[model], power: POWERS[power] };
        let i = shade(&to_f32_material(&m), Vec3::splat(0.2), &ls, &p, &options);
        prop_assert!(i.is_finite(), "{i}");
        let at_unit: Vec<Light> = lights.iter().map(|l| Light::Point {
            position: to_f32(l.to_light), intensity: to_f32(l.intensity) }).collect();
        let j = shade(&to_f32_material(&m), Vec3::splat(0.2), &at_unit, &p, &options);
        let tol = tolerance(&to_f32_material(&m), &lights, Vec3::ZERO, Vec3::splat(0.2), POWERS[power]);
        prop_assume!(!near_discontinuity(to_f64(p.normal), to_f64(p.to_viewer),
            &both_lights(&lights, Vec3::ZERO).1, DVec3::ZERO, 1e-4));
        prop_assert!((i - j).abs().cmple(2.0 * tol).all(), "scale {s:e}: {i} vs {j}");
    }
}

/// The lighting equation written out directly in f64, with `R` from
/// `phong_math::f64::reflect` and `H` normalised explicitly: an independent
/// evaluation of what `shade` computes with the identity R·V = 2(L·N)(N·V) − L·V.
fn direct(
    m: &p64::Material,
    ia: DVec3,
    lights: &[p64::Light],
    p: &p64::SurfacePoint,
    half: bool,
) -> DVec3 {
    if m.illum == Illum::Color {
        return m.kd;
    }
    let mut i = m.ke + m.ka * ia;
    for light in lights {
        let (l, il) = match *light {
            p64::Light::Directional {
                to_light,
                intensity,
            } => (to_light.normalize(), intensity),
            p64::Light::Point {
                position,
                intensity,
            } => ((position - p.position).normalize(), intensity),
            other => panic!("a light type this test does not know: {other:?}"),
        };
        let n_dot_l = p.normal.dot(l);
        if n_dot_l <= 0.0 {
            continue;
        }
        i += il * m.kd * n_dot_l.min(1.0);
        if m.illum == Illum::Specular {
            let cos = if half {
                p.normal.dot((l + p.to_viewer).normalize())
            } else {
                phong_math::f64::reflect(l, p.normal).dot(p.to_viewer)
            };
            let s = if cos > 0.0 {
                cos.min(1.0).powf(m.shininess)
            } else {
                0.0
            };
            // The flush of tiny powers (2⁻³²) is part of the model.
            let s = if s < p64::FLUSH_THRESHOLD { 0.0 } else { s };
            i += il * m.ks * s;
        }
    }
    i
}

proptest! {
    #[test]
    fn f64_matches_a_direct_evaluation(
        m in material64(),
        normal in unit_dvec3(),
        to_viewer in unit_dvec3(),
        lights in prop::collection::vec(test_light(), 0..4),
        model in 0usize..2,
    ) {
        let (_, l64) = both_lights(&lights, Vec3::ZERO);
        let p = p64::SurfacePoint { position: DVec3::ZERO, normal, to_viewer };
        prop_assume!(!near_discontinuity(normal, to_viewer, &l64, DVec3::ZERO, 1e-9));
        let options = ShadeOptions { specular: MODELS[model], power: SpecularPower::Powf };
        let ia = DVec3::splat(0.2);
        let got = p64::shade(&m, ia, &l64, &p, &options);
        let expected = direct(&m, ia, &l64, &p, model == 1);
        // Both evaluate the same cosines to a few f64 ULP; xⁿ moves by n times
        // that (a power just at the flush threshold may flip: 2⁻³² ≪ tolerance).
        let tol = 32.0 * f64::EPSILON * (1.0 + m.shininess) * (1.0 + lights.len() as f64) + 1e-9;
        prop_assert!((got - expected).abs().max_element() <= tol, "{got} vs {expected}");
    }
}
