//! Shared proptest strategies (f64, the reference precision; cast to f32 where needed).

#![allow(dead_code, reason = "each test file uses a subset of the strategies")]
#![allow(
    unused_imports,
    reason = "each test file uses a subset of the shared strategies"
)]

use glam::{DVec3, Vec3};

pub(crate) mod powf_lanes;

/// The strategies every crate's tests share.
pub(crate) use phong_testkit::{hemisphere_dvec3, rgb, shininess, unit_dvec3};

/// f64 → f32, component-wise (the f32 input of a comparison).
pub(crate) fn to_f32(v: DVec3) -> Vec3 {
    v.as_vec3()
}

/// f32 → f64 exactly (the f64 input of the same comparison).
pub(crate) fn to_f64(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

/// The exact rotation about the unit `axis` by `angle` (Rodrigues), applied to `v`.
pub(crate) fn rotate(v: DVec3, axis: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    v * c + axis.cross(v) * s + axis * axis.dot(v) * (1.0 - c)
}
