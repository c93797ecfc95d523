//! `slerp`, `nlerp`, `barycentric_nlerp`, `barycentric_slerp`.

use crate::common;

use common::{Dd, dd_unit, dpair_log_angle, max_abs_diff, max_dd_distance, unit_dvec3, unit_vec3};
use phong_math::glam::{DVec3, Vec3};
use phong_math::{angle_between, barycentric_nlerp, barycentric_slerp, nlerp, slerp};
use proptest::prelude::*;

/// Documented slerp bounds: length within 4ε of 1 …
const LEN_F32: f32 = 4.0 * f32::EPSILON;
const LEN_F64: f64 = 4.0 * f64::EPSILON;
/// … and angle from n̂0 within 4ε + 2ε·tθ of tθ (checked here with the
/// accurate `angle_between`, which adds ½ ulp of its own).
fn angle_tol_f32(t_theta: f32) -> f32 {
    5.0 * f32::EPSILON + 2.0 * f32::EPSILON * t_theta.abs()
}
/// Documented `barycentric_nlerp` bound: 6ε per component away from
/// cancellation.
const BARYCENTRIC_NLERP_F32: f64 = 6.0 * f32::EPSILON as f64;
const BARYCENTRIC_NLERP_F64: f64 = 6.0 * f64::EPSILON;
/// Inputs closer than this to antipodal are excluded from the angle tests
/// (the plane is determined only to ε/(π − θ) there; see the docs).
const NEAR_PI: f32 = 1e-3;

proptest! {
    #[test]
    fn slerp_is_unit_with_constant_speed(pair in dpair_log_angle(1e-6), t in -0.5f32..1.5) {
        // θ log-uniform from 10⁻⁶ to π: small angles, where the great-circle
        // basis has to come from an exact difference, are as common as large.
        let (a, b) = (pair.0.as_vec3(), pair.1.as_vec3());
        let theta = angle_between(a, b);
        let n = slerp(a, b, t);
        prop_assert!((n.length() - 1.0).abs() <= LEN_F32, "|n| = {}", n.length());
        if theta < core::f32::consts::PI - NEAR_PI && (0.0..=1.0).contains(&t) {
            let got = angle_between(a, n);
            prop_assert!((got - t * theta).abs() <= angle_tol_f32(t * theta), "{got} vs {}", t * theta);
            let rest = angle_between(n, b);
            prop_assert!((rest - (1.0 - t) * theta).abs() <= angle_tol_f32(theta), "to n1: {rest}");
        }
    }

    #[test]
    fn slerp_endpoints_are_exact_and_it_is_symmetric(a in unit_vec3(), b in unit_vec3(), t in 0.0f32..=1.0) {
        let (na, nb) = (phong_math::normalize(a).expect("unit"), phong_math::normalize(b).expect("unit"));
        prop_assert_eq!(slerp(a, b, 0.0), na);
        prop_assert_eq!(slerp(a, b, 1.0), nb);
        let (x, y) = (slerp(a, b, t), slerp(b, a, 1.0 - t));
        // 1 − t is rounded (½ ulp of 1), which moves the point by ≤ θ·ε/2.
        prop_assert!(max_abs_diff(x.as_dvec3(), y.as_dvec3()) <= 8.0 * f64::from(f32::EPSILON), "{x} vs {y}");
    }

    #[test]
    fn slerp_normalises_its_inputs(a in unit_vec3(), b in unit_vec3(), t in 0.0f32..=1.0, s in -20i32..20) {
        let k = 10f32.powi(s);
        let (x, y) = (slerp(a * k, b / k, t), slerp(a, b, t));
        // Normalising the scaled inputs rounds them (≤ 4ε each, 8ε for the
        // two), and that tilts the plane of the great circle by up to 8ε/sin θ:
        // the point at angle tθ then moves by 8ε·sin(tθ)/sin θ on top of the
        // 8ε, which matters near antipodal pairs (found by a proptest seed at
        // π − θ = 0.0087, now in the regression file).
        let theta = f64::from(angle_between(a, b));
        let tilt = (f64::from(t) * theta).sin().abs() / theta.sin().max(1e-30);
        let tol = 8.0 * f64::from(f32::EPSILON) * (1.0 + tilt);
        prop_assert!(max_abs_diff(x.as_dvec3(), y.as_dvec3()) <= tol, "{x} vs {y}");
    }

    #[test]
    fn slerp_f32_against_f64((a, b) in dpair_log_angle(1e-6), t in 0.0f64..=1.0) {
        let (af, bf) = (a.as_vec3(), b.as_vec3());
        let reference = phong_math::f64::slerp(af.as_dvec3(), bf.as_dvec3(), t);
        prop_assert!((reference.length() - 1.0).abs() <= LEN_F64, "f64 length");
        let theta = angle_between(af, bf);
        if theta < core::f32::consts::PI - NEAR_PI {
            let got = slerp(af, bf, t as f32).as_dvec3();
            // t rounds to f32 (½ ulp), moving the point by θ·ε/2 on top of the bound.
            prop_assert!(max_abs_diff(got, reference) <= 6.0 * f64::from(f32::EPSILON), "{got} vs {reference}");
        }
    }

    #[test]
    fn nlerp_is_unit_or_zero(a in unit_vec3(), b in unit_vec3(), t in 0.0f32..=1.0) {
        let n = nlerp(a, b, t);
        prop_assert!(n == Vec3::ZERO || (n.length() - 1.0).abs() <= LEN_F32, "{n}");
        prop_assert_eq!(nlerp(a, b, 0.0), phong_math::normalize(a).expect("unit"));
        prop_assert_eq!(nlerp(a, b, 1.0), phong_math::normalize(b).expect("unit"));
        // Documented bound: 5ε per component away from cancellation (here the
        // blend keeps at least half its length: θ ≤ 2π/3). The f64 reference
        // uses the f32 value of 1 − t, as the f32 code does.
        let exact = (a.as_dvec3() * f64::from(1.0 - t) + b.as_dvec3() * f64::from(t)).normalize();
        if angle_between(a, b) <= 2.0 * core::f32::consts::FRAC_PI_3 {
            prop_assert!(max_abs_diff(n.as_dvec3(), exact) <= 5.0 * f64::from(f32::EPSILON), "{n} vs {exact}");
        }
    }

    #[test]
    fn barycentric_nlerp_within_6_ulp_inside(
        c in unit_dvec3(),
        spread in proptest::array::uniform3(proptest::array::uniform3(-0.4f64..0.4)),
        w in proptest::array::uniform3(0.001f32..=1.0),
    ) {
        // Normals up to ~0.75 rad from a common centre and positive weights:
        // the blend keeps at least cos(0.75)·Σw of its length (no cancellation),
        // and every point is away from the vertices. The exact unit blend of
        // the given f32 inputs is taken in double-double.
        let n = spread.map(|d| (c + DVec3::from(d)).normalize().as_vec3());
        let got = barycentric_nlerp(n, w).as_dvec3();
        let blend: [Dd; 3] = core::array::from_fn(|k| {
            (0..3).fold(Dd::from_f64(0.0), |acc, i| {
                acc.add(Dd::product(f64::from(n[i][k]), f64::from(w[i])))
            })
        });
        let exact = dd_unit(blend);
        prop_assert!(max_dd_distance(got, exact) <= BARYCENTRIC_NLERP_F32, "{got} vs {exact:?}");
        // f64: the same inputs, the same bound in units of f64::EPSILON.
        let (nd, wd) = (n.map(|v| v.as_dvec3()), w.map(f64::from));
        let got = phong_math::f64::barycentric_nlerp(nd, wd);
        prop_assert!(max_dd_distance(got, exact) <= BARYCENTRIC_NLERP_F64, "f64 {got} vs {exact:?}");
    }

    #[test]
    fn barycentric_vertices_edges_and_symmetry(
        n in proptest::array::uniform3(unit_vec3()),
        w in proptest::array::uniform3(0.01f32..1.0),
    ) {
        for i in 0..3 {
            let mut e = [0.0; 3];
            e[i] = 0.7;
            let unit = phong_math::normalize(n[i]).expect("unit");
            prop_assert_eq!(barycentric_slerp(n, e), unit);
            let blend = barycentric_nlerp(n, e);
            prop_assert!(max_abs_diff(blend.as_dvec3(), unit.as_dvec3()) <= 2.0 * f64::from(f32::EPSILON), "{blend}");
        }
        // On edge 0–1 it is exactly slerp.
        prop_assert_eq!(barycentric_slerp(n, [w[0], w[1], 0.0]), slerp(n[0], n[1], w[1] / (w[0] + w[1])));
        let r = barycentric_slerp(n, w);
        prop_assert!(r == Vec3::ZERO || (r.length() - 1.0).abs() <= 6.0 * f32::EPSILON, "{r}");
        let p = barycentric_slerp([n[2], n[0], n[1]], [w[2], w[0], w[1]]);
        prop_assert!(max_abs_diff(r.as_dvec3(), p.as_dvec3()) <= 1e-5, "permuted: {r} vs {p}");
    }

    #[test]
    fn barycentric_slerp_is_near_the_spherical_average(
        c in unit_dvec3(),
        spread in proptest::array::uniform3(proptest::array::uniform3(-0.5f64..0.5)),
        w in proptest::array::uniform3(0.05f64..1.0),
    ) {
        // Three normals around c, up to ~1 rad apart: the typical Phong case and beyond.
        let n = spread.map(|d| (c + DVec3::from(d)).normalize());
        let got = phong_math::f64::barycentric_slerp(n, w);
        let reference = spherical_average(n, w);
        let theta = (0..3).map(|i| n[i].angle_between(n[(i + 1) % 3])).fold(0.0, f64::max);
        // One Buss–Fillmore step from the nlerp start: error ≲ θ⁴/100.
        let bound = 1e-14 + theta.powi(4) / 100.0;
        prop_assert!(got.angle_between(reference) <= bound, "{} > {bound}", got.angle_between(reference));
        let single = barycentric_slerp(n.map(|v| v.as_vec3()), w.map(|x| x as f32));
        prop_assert!(max_abs_diff(single.as_dvec3(), got) <= 1e-6, "f32 {single} vs f64 {got}");
    }
}

/// Buss & Fillmore's iteration run to convergence (test-side, written from the
/// paper with glam only).
fn spherical_average(n: [DVec3; 3], w: [f64; 3]) -> DVec3 {
    let s: f64 = w.iter().sum();
    let mut q = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]).normalize();
    for _ in 0..100 {
        let mut u = DVec3::ZERO;
        for i in 0..3 {
            let c = q.dot(n[i]).clamp(-1.0, 1.0);
            let perp = n[i] - q * c;
            let len = perp.length();
            if len > 0.0 {
                u += perp / len * len.atan2(c) * (w[i] / s);
            }
        }
        let phi = u.length();
        if phi < 1e-17 {
            break;
        }
        q = (q * phi.cos() + u / phi * phi.sin()).normalize();
    }
    q
}

#[test]
fn slerp_tiny_angle_has_no_cliff() {
    for theta in [1e-6f64, 1e-7, 1e-8, 3e-8] {
        let a = DVec3::X;
        let b = DVec3::new(theta.cos(), theta.sin(), 0.0);
        for t in [0.25, 0.5, 0.75] {
            let n = phong_math::f64::slerp(a, b, t);
            let got = n.y.atan2(n.x);
            assert!(
                (got - t * theta).abs() <= 4.0 * f64::EPSILON * theta,
                "θ = {theta}, t = {t}: {got}"
            );
            assert!((n.length() - 1.0).abs() <= LEN_F64, "length");
        }
    }
    // f32: a 1e-6 rad pair (the smallest f32 angle near X is ~6e-8).
    let (a, b) = (Vec3::X, Vec3::new(1.0, 1e-6, 0.0));
    let n = slerp(a, b, 0.5);
    assert!((n.y - 5e-7).abs() <= 1e-12 && n.x == 1.0, "{n}");
    assert_eq!(slerp(a, a, 0.3), a, "equal inputs");
}

#[test]
fn slerp_antipodal_is_deterministic_and_symmetric() {
    let a = Vec3::new(0.6, 0.0, 0.8);
    let n = slerp(a, -a, 0.5);
    // Smallest |component| of a is y, so the rotation goes through +y.
    assert!((n - Vec3::Y).length() <= 2.0 * f32::EPSILON, "{n}");
    // cos(π/2) rounds to −4.4e-8, so the midpoints agree to that, not bit for bit.
    assert!(
        (slerp(-a, a, 0.5) - n).length() <= 2.0 * f32::EPSILON,
        "same midpoint from the other side"
    );
    for t in [0.1f32, 0.3, 0.7] {
        let (x, y) = (slerp(a, -a, t), slerp(-a, a, 1.0 - t));
        assert!((x - y).length() <= 4.0 * f32::EPSILON, "t = {t}");
        assert!(
            (angle_between(a, x) - t * core::f32::consts::PI).abs() <= 1e-6,
            "speed"
        );
    }
    let d = phong_math::f64::slerp(DVec3::Z, -DVec3::Z, 0.5);
    assert!((d - DVec3::X).length() <= 2.0 * f64::EPSILON, "{d}");
}

#[test]
fn slerp_degenerate_inputs() {
    assert_eq!(
        slerp(Vec3::ZERO, Vec3::Y * 2.0, 0.5),
        Vec3::Y,
        "zero n0: n̂1"
    );
    assert_eq!(
        slerp(Vec3::X * 3.0, Vec3::splat(f32::NAN), 0.5),
        Vec3::X,
        "NaN n1: n̂0"
    );
    assert_eq!(
        slerp(Vec3::ZERO, Vec3::ZERO, 0.5),
        Vec3::ZERO,
        "both unusable"
    );
    assert_eq!(slerp(Vec3::X, Vec3::Y, f32::NAN), Vec3::X, "NaN t");
    assert_eq!(
        slerp(Vec3::X, Vec3::Y, f32::INFINITY),
        Vec3::X,
        "infinite t"
    );
    let n = slerp(Vec3::X * 1e30, Vec3::Y * 1e-30, 0.5);
    assert!(
        (n - Vec3::new(1.0, 1.0, 0.0).normalize()).length() <= 2.0 * f32::EPSILON,
        "non-unit: {n}"
    );
    assert_eq!(nlerp(Vec3::X, -Vec3::X, 0.5), Vec3::ZERO, "nlerp cancels");
    assert_eq!(
        barycentric_nlerp([Vec3::X, -Vec3::X, Vec3::ZERO], [1.0, 1.0, 1.0]),
        Vec3::ZERO,
        "blend cancels"
    );
    assert_eq!(
        barycentric_slerp([Vec3::X, Vec3::Y, Vec3::Z], [0.0; 3]),
        Vec3::ZERO,
        "no weight"
    );
    assert_eq!(
        barycentric_slerp([Vec3::X, Vec3::Y, Vec3::Z], [1.0, -1.0, 0.0]),
        Vec3::ZERO,
        "weights sum to 0"
    );
    let n = barycentric_slerp([Vec3::X, Vec3::splat(f32::NAN), Vec3::Y], [1.0, 1.0, 1.0]);
    assert_eq!(
        n,
        slerp(Vec3::X, Vec3::Y, 0.5),
        "unusable normal gets weight 0"
    );
}

#[test]
fn f64_slerp_tiny_angles_in_a_general_direction() {
    // Not axis-aligned, so that b − a, a·v, the tangent and the result all
    // round. The documented bound is absolute, 4ε + 2ε·tθ: rounding the
    // result's components alone moves its angle from a by ~ε, so no relative
    // bound can hold at θ = 10⁻⁸ in a general direction (the axis-aligned
    // `slerp_tiny_angle_has_no_cliff` can ask for one).
    let a = DVec3::new(0.48, 0.6, 0.64);
    let w = DVec3::new(0.8, -0.36, -0.2625).normalize();
    let w = (w - a * a.dot(w)).normalize();
    let eps = f64::EPSILON;
    // angle_between, the judge, adds 4ε relative of its own.
    let tol = |x: f64| 4.0 * eps + 2.0 * eps * x + 4.0 * eps * x;
    for theta in [1e-8f64, 3e-7, 1e-5, 1e-3, 0.5, 3.0] {
        let b = a * theta.cos() + w * theta.sin();
        let exact = phong_math::f64::angle_between(a, b);
        for t in [0.25, 0.5, 0.75] {
            let n = phong_math::f64::slerp(a, b, t);
            assert!((n.length() - 1.0).abs() <= LEN_F64, "length");
            let got = phong_math::f64::angle_between(a, n);
            assert!(
                (got - t * exact).abs() <= tol(t * exact),
                "θ = {theta}, t = {t}: {got} vs {}",
                t * exact
            );
        }
    }
}

#[test]
fn slerp_antipodal_stays_on_a_great_circle_for_any_axis() {
    // No zero component: the rotation axis e_k is not already orthogonal to a,
    // so its projection p = e_k − (a·e_k)a must be taken for the path to stay
    // on a great circle through a.
    let a = Vec3::new(0.48, 0.6, 0.64);
    let mid = slerp(a, -a, 0.5);
    assert!(
        (mid.length() - 1.0).abs() <= LEN_F32,
        "unit midpoint: {mid}"
    );
    assert!(
        mid.dot(a).abs() <= 4.0 * f32::EPSILON,
        "the midpoint is orthogonal to a: {mid}"
    );
    for t in [0.2f32, 0.5, 0.9] {
        let n = slerp(a, -a, t);
        let got = angle_between(a, n);
        assert!(
            (got - t * core::f32::consts::PI).abs() <= angle_tol_f32(t * core::f32::consts::PI),
            "t = {t}: {got}"
        );
    }
}

#[test]
fn barycentric_slerp_drops_non_finite_weights_and_keeps_the_sign_of_one_weight() {
    let n = [Vec3::X, Vec3::Y, Vec3::Z];
    for bad in [f32::NAN, f32::INFINITY] {
        assert_eq!(
            barycentric_slerp(n, [1.0, bad, 1.0]),
            slerp(Vec3::X, Vec3::Z, 0.5),
            "a non-finite weight counts as 0 ({bad})"
        );
    }
    // One weight left, negative: the blend −n̂ (as barycentric_nlerp gives).
    assert_eq!(barycentric_slerp(n, [0.0, -2.0, 0.0]), -Vec3::Y, "negative");
    assert_eq!(
        barycentric_nlerp(n, [0.0, -2.0, 0.0]),
        -Vec3::Y,
        "nlerp agrees"
    );
}

#[test]
fn barycentric_slerp_of_equal_normals_is_that_normal() {
    // All three tangents are zero, so the exp map is evaluated at |u| = 0
    // (sinc(0) must be 1, not 0/0).
    let n = Vec3::new(0.48, 0.6, 0.64);
    let got = barycentric_slerp([n; 3], [0.2, 0.3, 0.5]);
    assert!(
        max_abs_diff(got.as_dvec3(), n.as_dvec3()) <= 2.0 * f64::from(f32::EPSILON),
        "{got}"
    );
}
