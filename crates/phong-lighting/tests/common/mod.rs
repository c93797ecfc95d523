//! Shared proptest strategies (f64, the reference precision; cast to f32 where needed).

#![allow(dead_code, reason = "each test file uses a subset of the strategies")]

use glam::{DVec3, Vec3};
use proptest::prelude::*;

/// A unit vector, uniform on the sphere, without rejection (shrinks on the sphere).
pub(crate) fn unit_dvec3() -> impl Strategy<Value = DVec3> {
    (-1.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A unit vector in the hemisphere around +z (z ≥ 0), without rejection.
pub(crate) fn hemisphere_dvec3() -> impl Strategy<Value = DVec3> {
    (0.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// An RGB value with channels in [0, 1].
pub(crate) fn rgb() -> impl Strategy<Value = DVec3> {
    (0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(r, g, b)| DVec3::new(r, g, b))
}

/// A shininess in [0, 10⁴], log-uniform above 1 (and exact integers a third of the time).
pub(crate) fn shininess() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0.0f64..=4.0).prop_map(|e| 10f64.powf(e)),
        (0u32..=512).prop_map(f64::from),
        0.0f64..=1.0,
    ]
}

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
