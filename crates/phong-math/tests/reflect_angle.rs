//! `reflect` and `angle_between`.

mod common;

use common::{rotation, ulps_f32, unit_dvec3, unit_vec3, vec3_any_scale};
use phong_math::glam::{DVec3, Vec3};
use phong_math::{angle_between, reflect};
use proptest::prelude::*;

/// `reflect` bound: 3ε·|L| per component; |R| and R·N get the same.
const REFLECT: f32 = 4.0 * f32::EPSILON;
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
        // |L| in f64: the f32 squares of a 1e-24 vector underflow.
        let len = l.as_dvec3().length() as f32;
        let rlen = r.as_dvec3().length() as f32;
        prop_assert!((rlen - len).abs() <= REFLECT * len, "|R| = {rlen} vs {len}");
        prop_assert!((r.dot(n) - l.dot(n)).abs() <= REFLECT * len, "R·N");
        prop_assert!((reflect(r, n) - l).abs().max_element() <= 2.0 * REFLECT * len, "R(R(L)) = L");
        // glam's reflect takes the incident direction d = −L: R = (−L).reflect(N),
        // and L.reflect(N) = −R.
        prop_assert!((r - (-l).reflect(n)).abs().max_element() <= REFLECT * len, "glam, incident");
        prop_assert!((r + l.reflect(n)).abs().max_element() <= REFLECT * len, "glam, to_light");
    }

    #[test]
    fn reflect_f32_against_f64(l in vec3_any_scale(), n in unit_vec3()) {
        // f64 on the same inputs is exact to ~1e-16: the f32 result must be
        // within the documented 3ε·|L| per component.
        let exact = phong_math::f64::reflect(l.as_dvec3(), n.as_dvec3());
        let got = reflect(l, n).as_dvec3();
        let len = l.as_dvec3().length();
        prop_assert!((got - exact).abs().max_element() <= 3.0 * f64::from(f32::EPSILON) * len, "{got} vs {exact}");
    }

    #[test]
    fn reflect_gives_equal_angles_of_incidence(l in unit_vec3(), n in unit_vec3()) {
        let r = reflect(l, n);
        let (in_angle, out_angle) = (angle_between(l, n), angle_between(r, n));
        prop_assert!((in_angle - out_angle).abs() <= 1e-3f32.max(8.0 * f32::EPSILON / in_angle.sin().max(1e-3)), "{in_angle} vs {out_angle}");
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
    fn f64_angle_is_accurate(e in -12.0f64..0.49, axes in 0usize..3, near_pi: bool, k in -280i32..300) {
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
