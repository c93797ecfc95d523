//! f32 values widened to the f64 reference types, exactly.
//!
//! Every `f32` is an `f64` ([IEEE 754-2019 §3.3]: binary32's values are a subset of
//! binary64's), so each conversion is exact: no rounding, and
//! `f64 → f32` of the result gives back the input bit for bit. This is how the
//! tests, the study and `phong_raster::raycast_sphere` evaluate the f32 scene in the
//! reference precision.
//!
//! [IEEE 754-2019 §3.3]: https://standards.ieee.org/ieee/754/6210/

use crate::{Light, Material, SurfacePoint, f64};

impl From<Material> for f64::Material {
    #[inline]
    fn from(m: Material) -> Self {
        f64::Material {
            ka: m.ka.as_dvec3(),
            kd: m.kd.as_dvec3(),
            ks: m.ks.as_dvec3(),
            ke: m.ke.as_dvec3(),
            shininess: m.shininess.into(),
            illum: m.illum,
        }
    }
}

impl From<Light> for f64::Light {
    #[inline]
    fn from(l: Light) -> Self {
        match l {
            Light::Point {
                position,
                intensity,
            } => f64::Light::Point {
                position: position.as_dvec3(),
                intensity: intensity.as_dvec3(),
            },
            Light::Directional {
                to_light,
                intensity,
            } => f64::Light::Directional {
                to_light: to_light.as_dvec3(),
                intensity: intensity.as_dvec3(),
            },
        }
    }
}

impl From<SurfacePoint> for f64::SurfacePoint {
    #[inline]
    fn from(p: SurfacePoint) -> Self {
        f64::SurfacePoint {
            position: p.position.as_dvec3(),
            normal: p.normal.as_dvec3(),
            to_viewer: p.to_viewer.as_dvec3(),
        }
    }
}
