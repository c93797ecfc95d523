//! Shared strategies and helpers for the integration tests.
//!
//! Unit vectors are built from a uniform height `z` and an azimuth `φ`
//! (Archimedes: uniform on the sphere), never by rejection, so that
//! shrinking stays on the sphere.

#![allow(dead_code, reason = "each test file uses a different subset")]

use phong_math::glam::{DQuat, DVec3, Vec3};
use proptest::prelude::*;

/// Uniform unit vector in `f64`.
pub(crate) fn unit_dvec3() -> impl Strategy<Value = DVec3> {
    (-1.0f64..=1.0, 0.0f64..core::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// Uniform unit vector in `f32` (`|v|` within 2⁻²² of 1).
pub(crate) fn unit_vec3() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A random rotation (unit quaternion from a uniform axis and angle).
pub(crate) fn rotation() -> impl Strategy<Value = DQuat> {
    (unit_dvec3(), -core::f64::consts::PI..core::f64::consts::PI)
        .prop_map(|(axis, angle)| DQuat::from_axis_angle(axis, angle))
}

/// A power of ten for `f32` vectors: 10^k, k in −35..=35.
pub(crate) fn f32_magnitude() -> impl Strategy<Value = f32> {
    (-35i32..=35).prop_map(|k| 10f32.powi(k))
}

/// An `f32` vector of any direction and a magnitude from 10⁻³⁵ to 10³⁵.
pub(crate) fn vec3_any_scale() -> impl Strategy<Value = Vec3> {
    (unit_vec3(), f32_magnitude()).prop_map(|(u, m)| u * m)
}

/// A point with coordinates in [−1, 1].
pub(crate) fn point() -> impl Strategy<Value = Vec3> {
    proptest::array::uniform3(-1.0f32..=1.0).prop_map(Vec3::from)
}

/// A point with coordinates in [−1, 1] (`f64`).
pub(crate) fn dpoint() -> impl Strategy<Value = DVec3> {
    proptest::array::uniform3(-1.0f64..=1.0).prop_map(DVec3::from)
}

/// Distance from `a` to the exact value `exact`, in ulps of `exact` rounded
/// to `f32` (subnormal spacing below `f32::MIN_POSITIVE`).
pub(crate) fn ulps_f32(a: f32, exact: f64) -> f64 {
    let e = exact as f32;
    let spacing = if e.abs() < f32::MIN_POSITIVE {
        f64::from(f32::MIN_POSITIVE) * f64::from(f32::EPSILON)
    } else {
        let bits = e.abs().to_bits();
        f64::from(f32::from_bits(bits + 1)) - f64::from(f32::from_bits(bits))
    };
    (f64::from(a) - exact).abs() / spacing
}

/// Largest per-component [`ulps_f32`] distance.
pub(crate) fn max_ulps_f32(a: Vec3, exact: DVec3) -> f64 {
    ulps_f32(a.x, exact.x)
        .max(ulps_f32(a.y, exact.y))
        .max(ulps_f32(a.z, exact.z))
}

/// Largest per-component absolute difference.
pub(crate) fn max_abs_diff(a: DVec3, b: DVec3) -> f64 {
    (a - b).abs().max_element()
}

/// The textbook normal in `f64`: `normalize((v1 − v0) × (v2 − v0))`. For `f32`
/// vertices the differences and products are exact in `f64`, so this is a
/// reference to about 10⁻¹⁶ × (aspect ratio), far below one `f32` ulp.
pub(crate) fn reference_normal(v0: Vec3, v1: Vec3, v2: Vec3) -> DVec3 {
    let (a, b, c) = (v0.as_dvec3(), v1.as_dvec3(), v2.as_dvec3());
    (b - a).cross(c - a).normalize()
}
