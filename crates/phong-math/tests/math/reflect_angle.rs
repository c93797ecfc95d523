//! `reflect` and `angle_between`.

use crate::common;

use common::{
    Dd, cross_i128, rotation, ulps_f32, unit_dvec3, unit_vec3, vec3_any_scale, vec3_full_range,
};
use phong_math::glam::{DVec3, Vec3};
use phong_math::{angle_between, reflect};
use proptest::prelude::*;

/// The documented `reflect` bound: 3ε·|L| per component (ε = `f32::EPSILON`);
/// |R| and R·N get the same. In `f64`: every comparison is made there.
const REFLECT: f64 = 3.0 * f32::EPSILON as f64;
/// The documented `angle_between` bound for `f32`: 1 ulp of the exact angle.
const ANGLE_ULPS: f64 = 1.0;
/// `f64` angles against the analytic value: relative 4ε (the test's own
/// sin/cos rounding of the constructed vector contributes ε).
const ANGLE_F64_REL: f64 = 4.0 * f64::EPSILON;

/// Two f32 unit vectors `θ` apart, returned with the exact angle between the
/// rounded vectors (computed independently in f64: products of f32 values are
/// exact there, so `atan2(|a×b|, a·b)` is correct to ~10⁻¹⁶ relative).
fn pair_at(axis: DVec3, theta: f64) -> (Vec3, Vec3, f64) {
    let (u, v) = axis.any_orthonormal_pair();
    let a = u.as_vec3();
    let b = (u * theta.cos() + v * theta.sin()).as_vec3();
    let (ad, bd) = (a.as_dvec3(), b.as_dvec3());
    (a, b, ad.cross(bd).length().atan2(ad.dot(bd)))
}

proptest! {
    #[test]
    fn reflect_keeps_length_and_the_normal_component(l in vec3_any_scale(), n in unit_vec3()) {
        let r = reflect(l, n);
        // |L|, |R|, R·N and L·N in f64 (exact products of f32 values), so that
        // only the rounding of R itself is measured (and the f32 squares of a
        // 1e-24 vector would underflow).
        let (ld, rd, nd) = (l.as_dvec3(), r.as_dvec3(), n.as_dvec3());
        let len = ld.length();
        // An f32 "unit" normal has |N|² = 1 + η, |η| ≤ 2⁻²¹: the exact
        // 2(L·N)N − L then has R·N = L·N·(1 + 2η) and |R|² = |L|² + 4(L·N)²η,
        // so both move by up to 2|L|·|η| before any rounding.
        let eta = (nd.length_squared() - 1.0).abs();
        let tol = REFLECT * len + 2.0 * eta * len;
        prop_assert!((rd.length() - len).abs() <= tol, "|R| = {} vs {len}", rd.length());
        prop_assert!((rd.dot(nd) - ld.dot(nd)).abs() <= tol, "R·N");
        // Reflecting twice: two roundings of 3ε·|L| each, and the exact
        // double reflection is L + 4η(1 + η)(L·N)N.
        let back = reflect(r, n).as_dvec3();
        let tol2 = 2.0 * REFLECT * len + 4.0 * eta * (1.0 + eta) * len;
        prop_assert!((back - ld).abs().max_element() <= tol2, "R(R(L)) = L");
        // glam's reflect takes the incident direction d = −L: R = (−L).reflect(N),
        // and L.reflect(N) = −R. glam rounds as we do (3ε·|L|), so the two
        // results differ by at most the sum of the two bounds.
        let incident = (-l).reflect(n).as_dvec3();
        prop_assert!((rd - incident).abs().max_element() <= 2.0 * REFLECT * len, "glam, incident");
        let wrong_way = l.reflect(n).as_dvec3();
        prop_assert!((rd + wrong_way).abs().max_element() <= 2.0 * REFLECT * len, "glam, to_light");
    }

    #[test]
    fn reflect_f32_against_f64(l in vec3_any_scale(), n in unit_vec3()) {
        // f64 on the same inputs is exact to ~1e-16: the f32 result must be
        // within the documented 3ε·|L| per component.
        let exact = phong_math::f64::reflect(l.as_dvec3(), n.as_dvec3());
        let got = reflect(l, n).as_dvec3();
        let len = l.as_dvec3().length();
        prop_assert!((got - exact).abs().max_element() <= REFLECT * len, "{got} vs {exact}");
    }

    #[test]
    fn reflect_up_to_f32_max(l in vec3_full_range(), n in unit_vec3()) {
        // Up to |L| = MAX, where 2(L·N) overflows: finite and within 3ε·|L|
        // wherever the exact component is representable, ±∞ (never NaN) only
        // where it is not (|R| = |L| ≤ MAX, but a component of R may round up
        // to MAX·(1 + ε/2) and beyond only if it is within 3ε·|L| of MAX).
        let exact = phong_math::f64::reflect(l.as_dvec3(), n.as_dvec3());
        let got = reflect(l, n);
        let len = l.as_dvec3().length();
        let max = f64::from(f32::MAX);
        for (g, e) in got.to_array().into_iter().zip(exact.to_array()) {
            prop_assert!(!g.is_nan(), "NaN for {l}");
            if g.is_infinite() {
                prop_assert!(e.abs() + REFLECT * len >= max && g.signum() as f64 == e.signum(), "{g} vs {e}");
            } else {
                prop_assert!((f64::from(g) - e).abs() <= REFLECT * len, "{g} vs {e} for {l}");
            }
        }
    }

    #[test]
    fn reflect_gives_equal_angles_of_incidence(l in unit_vec3(), n in unit_vec3()) {
        let r = reflect(l, n);
        let (in_angle, out_angle) = (angle_between(l, n), angle_between(r, n));
        // For the exact R of the given N the two angles differ only because
        // |N| ≠ 1 (by η = | |N|² − 1 |, at most 2⁻²² here): that moves the angle by
        // η·sin θ·cos θ ≤ η/2. R's rounding (3ε·|L| per component, |R| ≈ 1)
        // moves it by at most |δR| ≤ 3√3·ε, and each angle_between is within
        // 1 ulp of its exact angle.
        let eta = (n.as_dvec3().length_squared() - 1.0).abs();
        let ulp = |x: f32| f64::from(f32::from_bits(x.to_bits() + 1) - x);
        let tol = 0.5 * eta + 3.0 * 3f64.sqrt() * f64::from(f32::EPSILON) + ulp(in_angle) + ulp(out_angle);
        prop_assert!(f64::from((in_angle - out_angle).abs()) <= tol, "{in_angle} vs {out_angle} (tolerance {tol})");
    }

    #[test]
    fn angle_within_one_ulp_from_tiny_to_almost_pi(axis in unit_dvec3(), e in -6.0f64..0.0, near_pi: bool) {
        let small = 10f64.powf(e);
        let theta = if near_pi { core::f64::consts::PI - small } else { small };
        let (a, b, exact) = pair_at(axis, theta);
        let got = angle_between(a, b);
        prop_assert!(ulps_f32(got, exact) <= ANGLE_ULPS, "{got} vs {exact}");
        prop_assert_eq!(angle_between(b, a), got);
    }

    #[test]
    fn angle_ignores_lengths_and_rotations(a in unit_vec3(), b in unit_vec3(), q in rotation(), s in -30i32..30) {
        let exact = {
            let (ad, bd) = (a.as_dvec3(), b.as_dvec3());
            ad.cross(bd).length().atan2(ad.dot(bd))
        };
        let k = 10f32.powi(s);
        let (sa, sb) = ((a * k).as_dvec3(), (b / k).as_dvec3());
        // Scaling rounds the components, so the reference is the scaled pair's own angle.
        let scaled_exact = sa.cross(sb).length().atan2(sa.dot(sb));
        prop_assert!(ulps_f32(angle_between(a * k, b / k), scaled_exact) <= ANGLE_ULPS, "scaled");
        let (ra, rb) = ((q * a.as_dvec3()).as_vec3(), (q * b.as_dvec3()).as_vec3());
        // Rotated inputs are rounded (½ ulp per component): the angle moves by ≤ 2ε rad.
        prop_assert!((angle_between(ra, rb) as f64 - exact).abs() <= 1e-6, "rotated");
    }

    #[test]
    fn f64_angle_is_accurate_for_exactly_known_angles(e in -12.0f64..0.49, axes in 0usize..3, near_pi: bool, k in -280i32..300) {
        // b = (±cos θ, sin θ, 0) rounded; its exact angle to +x is atan2(b.y, b.x)
        // (one correctly rounded libm call), whatever the rounding of b. The
        // scale 10^k keeps sin θ·10^k normal (k ≥ −280).
        let theta = 10f64.powf(e);
        let b = DVec3::new(if near_pi { -theta.cos() } else { theta.cos() }, theta.sin(), 0.0);
        let exact = b.y.atan2(b.x);
        let rot = |v: DVec3| match axes { 0 => v, 1 => DVec3::new(v.z, v.x, v.y), _ => DVec3::new(v.y, v.z, v.x) };
        let got = phong_math::f64::angle_between(rot(DVec3::X) * 3.0, rot(b) * 10f64.powi(k));
        prop_assert!((got - exact).abs() <= ANGLE_F64_REL * exact, "{got} vs {exact}");
    }
}

/// The exact angle between two integer vectors, to about 1 ulp: `|a×b|²` and
/// `a·b` are exact in `i128`, the square root is taken in double-double and
/// the `atan2` of the rounded pair is corrected to first order, so what is
/// left is the error of the library `atan2` (below 1 ulp).
fn exact_angle_i128(a: [i64; 3], b: [i64; 3]) -> f64 {
    let (a, b) = (a.map(i128::from), b.map(i128::from));
    let c = cross_i128(a, b);
    let s = Dd::from_i128(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    let d = Dd::from_i128(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
    let theta = s.0.atan2(d.0);
    // dθ = (c·ds − s·dc)/(s² + c²) for the dropped low parts.
    theta + (d.0 * s.1 - s.0 * d.1) / (s.0 * s.0 + d.0 * d.0)
}

/// The reference of [`exact_angle_i128`] is within 1 ulp (the library `atan2`).
const ANGLE_F64_REFERENCE: f64 = f64::EPSILON;

proptest! {
    #[test]
    fn f64_angle_is_accurate_where_products_are_inexact(
        a in proptest::array::uniform3(-(1i64 << 30)..=(1i64 << 30)),
        d in proptest::array::uniform3(-1024i64..=1024),
        lift in 0u32..=20,
        near_pi: bool,
        k in proptest::array::uniform2(-1074i32..=900),
    ) {
        // Components up to 2³⁰: their products need up to 60 bits, so a plain
        // cross product rounds each term and loses everything to cancellation
        // at small angles; the compensated (Dekker) one must not. b = ±a + d·2^lift
        // sweeps the angle from ~10⁻¹² (|d| = 1, |a| = 2³⁰) to ~1 and near π.
        let sign = if near_pi { -1 } else { 1 };
        let b: [i64; 3] = core::array::from_fn(|i| sign * a[i] + (d[i] << lift));
        let exact = exact_angle_i128(a, b);
        // 2^k in two normal halves: exact down to subnormal results (k ≥ −1074).
        let to_f64 = |v: [i64; 3], k: i32| {
            DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64) * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
        };
        let got = phong_math::f64::angle_between(to_f64(a, k[0]), to_f64(b, k[1]));
        if a == [0; 3] || b == [0; 3] {
            prop_assert_eq!(got, 0.0, "a zero vector");
        } else {
            let tol = (ANGLE_F64_REL + ANGLE_F64_REFERENCE) * exact;
            prop_assert!((got - exact).abs() <= tol, "{got} vs {exact}: {} ε", (got - exact).abs() / exact / f64::EPSILON);
        }
    }
}

#[test]
fn tiny_angle_where_glam_says_zero() {
    let (a, b, exact) = pair_at(DVec3::Z, 1e-4);
    assert!(
        ulps_f32(angle_between(a, b), exact) <= ANGLE_ULPS,
        "1e-4 rad"
    );
    let (a, b, exact) = pair_at(DVec3::new(1.0, 2.0, 3.0).normalize(), 1e-6);
    assert!(
        ulps_f32(angle_between(a, b), exact) <= ANGLE_ULPS,
        "1e-6 rad"
    );
}

#[test]
fn opposite_and_degenerate() {
    assert_eq!(
        angle_between(Vec3::X, -Vec3::X),
        core::f32::consts::PI,
        "antipodal"
    );
    assert_eq!(angle_between(Vec3::X, Vec3::X * 5.0), 0.0, "parallel");
    assert_eq!(angle_between(Vec3::ZERO, Vec3::X), 0.0, "zero vector");
    assert!(
        angle_between(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::X).is_nan(),
        "NaN in, NaN out"
    );
    assert_eq!(
        angle_between(Vec3::new(f32::MAX, 0.0, 0.0), Vec3::new(0.0, f32::MAX, 0.0)),
        core::f32::consts::FRAC_PI_2,
        "huge"
    );
    assert_eq!(
        angle_between(Vec3::new(1e-45, 0.0, 0.0), Vec3::new(0.0, 1e-45, 0.0)),
        core::f32::consts::FRAC_PI_2,
        "subnormal"
    );
}

#[test]
fn reflect_examples() {
    let n = Vec3::Z;
    assert_eq!(
        reflect(Vec3::new(1.0, 0.0, 1.0), n),
        Vec3::new(-1.0, 0.0, 1.0),
        "45°"
    );
    assert_eq!(reflect(n, n), n, "light along the normal");
    assert_eq!(reflect(Vec3::X, n), -Vec3::X, "grazing light");
    assert_eq!(
        phong_math::f64::reflect(DVec3::new(0.0, 3.0, -4.0), DVec3::Y),
        DVec3::new(0.0, 3.0, 4.0),
        "f64"
    );
}
