//! `normalize`: unit length at every scale, `f32` against `f64`.

use crate::common;

use common::{
    Dd, dd_unit, max_abs_diff, max_dd_distance, unit_dvec3, vec3_any_scale, vec3_full_range,
};
use phong_math::glam::{DVec3, Vec3};
use phong_math::normalize;
use proptest::prelude::*;

/// The documented bound: 4ε per component and on the length (ε = EPSILON).
const BOUND_F32: f64 = 4.0 * f32::EPSILON as f64;
const BOUND_F64: f64 = 4.0 * f64::EPSILON;

proptest! {
    #[test]
    fn f32_matches_f64_at_every_scale(v in vec3_full_range()) {
        let n = normalize(v).expect("finite non-zero vector");
        let exact = v.as_dvec3().normalize();
        prop_assert!(max_abs_diff(n.as_dvec3(), exact) <= BOUND_F32, "{v} -> {n}");
        prop_assert!((n.as_dvec3().length() - 1.0).abs() <= BOUND_F32, "length of {n}");
    }

    #[test]
    fn f64_is_unit_at_every_scale(u in unit_dvec3(), k in -300i32..=300) {
        let v = u * 10f64.powi(k);
        let n = phong_math::f64::normalize(v).expect("finite non-zero vector");
        prop_assert!((n.length() - 1.0).abs() <= BOUND_F64, "length of {n}");
        // Power-of-two scaling is exact, so the direction must not depend on it.
        let s = if k >= 0 { 2f64.powi(-700) } else { 2f64.powi(700) };
        let m = phong_math::f64::normalize(v * s).expect("still representable");
        prop_assert!(max_abs_diff(m, n) <= BOUND_F64, "{m} vs {n}");
    }

    #[test]
    fn f64_each_component_within_4_ulp(
        c in proptest::array::uniform3(-1.0f64..=1.0),
        e in proptest::array::uniform3(-30i32..=30),
        k in -1040i32..=990,
    ) {
        // Components of unrelated magnitudes (up to 2³⁰ apart) and a scale
        // from subnormal to 2¹⁰²⁰. The reference is v/|v| in double-double
        // of v brought near 1 by a power of two (exact).
        let v = DVec3::new(c[0] * 2f64.powi(e[0]), c[1] * 2f64.powi(e[1]), c[2] * 2f64.powi(e[2]));
        let v = v * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
        let m = v.abs().max_element();
        if m == 0.0 {
            // Every component underflowed (k near the bottom of its range).
            prop_assert_eq!(phong_math::f64::normalize(v), None);
            return Ok(());
        }
        let got = phong_math::f64::normalize(v).expect("finite non-zero vector");
        let up = -m.log2().floor() as i32;
        let w = v * 2f64.powi(up / 2) * 2f64.powi(up - up / 2);
        let exact = dd_unit(w.to_array().map(Dd::from_f64));
        prop_assert!(max_dd_distance(got, exact) <= BOUND_F64, "{v} -> {got} vs {exact:?}");
    }

    #[test]
    fn idempotent(v in vec3_any_scale()) {
        let n = normalize(v).expect("finite non-zero vector");
        prop_assert_eq!(normalize(n), Some(n));
    }
}

#[test]
fn zero_and_non_finite_give_none() {
    assert_eq!(normalize(Vec3::ZERO), None, "zero");
    assert_eq!(normalize(Vec3::new(f32::NAN, 1.0, 0.0)), None, "NaN");
    assert_eq!(
        normalize(Vec3::new(f32::INFINITY, 0.0, 0.0)),
        None,
        "infinity"
    );
    assert_eq!(
        phong_math::f64::normalize(DVec3::new(0.0, f64::NEG_INFINITY, 0.0)),
        None,
        "f64 −∞"
    );
}

#[test]
fn extreme_scales_where_glam_fails() {
    // glam's normalize gives NaN below |v| ≈ 2.6e-23 and 0 above ≈ 1.8e19.
    for v in [
        Vec3::new(3e-38, 4e-38, 0.0),
        Vec3::new(3e-45, 4e-45, 0.0), // subnormal
        Vec3::new(3e30, 4e30, 0.0),
        Vec3::new(f32::MAX, f32::MAX, 0.0),
    ] {
        let n = normalize(v).expect("representable direction");
        let exact = v.as_dvec3().normalize();
        assert!(max_abs_diff(n.as_dvec3(), exact) <= BOUND_F32, "{v} -> {n}");
    }
    let n = phong_math::f64::normalize(DVec3::new(3.0, 4.0, 0.0) * 1e-310).expect("subnormal");
    // 3e-310 and 4e-310 are subnormal: only a few ulps of 0.6 and 0.8 survive.
    assert!(max_abs_diff(n, DVec3::new(0.6, 0.8, 0.0)) <= 1e-10, "{n}");
    let n = phong_math::f64::normalize(DVec3::new(f64::MAX, -f64::MAX, f64::MAX)).expect("huge");
    assert!(
        max_abs_diff(n, DVec3::new(1.0, -1.0, 1.0) / 3f64.sqrt()) <= BOUND_F64,
        "{n}"
    );
}
