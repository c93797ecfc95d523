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

impl f64::Light {
    /// The same light in f32, each component rounded to the nearest `f32`
    /// (`glam`'s `as_vec3`): within half an f32 ULP, relative, of the f64 value
    /// (2⁻²⁴), exact for a light that was widened from f32. A component beyond
    /// `f32::MAX` becomes infinite, which `phong_raster::render` refuses.
    ///
    /// This is how a scene file, whose numbers are f64, becomes the renderer's
    /// f32 scene.
    #[inline]
    #[must_use]
    pub fn to_f32(&self) -> Light {
        match *self {
            f64::Light::Point {
                position,
                intensity,
            } => Light::Point {
                position: position.as_vec3(),
                intensity: intensity.as_vec3(),
            },
            f64::Light::Directional {
                to_light,
                intensity,
            } => Light::Directional {
                to_light: to_light.as_vec3(),
                intensity: intensity.as_vec3(),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::{DVec3, Vec3};
    use proptest::prelude::*;

    use crate::{Light, f64};

    /// Half an f32 ULP, relative: the rounding of one f64 → f32 conversion.
    const HALF_ULP: ::core::primitive::f64 = 1.0 / 16_777_216.0;

    fn parts(l: &f64::Light) -> (bool, DVec3, DVec3) {
        match *l {
            f64::Light::Point {
                position,
                intensity,
            } => (true, position, intensity),
            f64::Light::Directional {
                to_light,
                intensity,
            } => (false, to_light, intensity),
        }
    }

    fn within_half_ulp(a: DVec3, b: DVec3) -> bool {
        (a - b)
            .abs()
            .cmple(
                b.abs() * HALF_ULP + DVec3::splat(::core::primitive::f64::from(f32::from_bits(1))),
            )
            .all()
    }

    proptest! {
        #[test]
        fn to_f32_rounds_once_and_keeps_the_kind(
            point: bool,
            a in proptest::array::uniform3(-1e30f64..1e30),
            b in proptest::array::uniform3(0.0f64..1e3),
        ) {
            let (a, b) = (DVec3::from(a), DVec3::from(b));
            let l = if point {
                f64::Light::Point { position: a, intensity: b }
            } else {
                f64::Light::Directional { to_light: a, intensity: b }
            };
            let back = f64::Light::from(l.to_f32());
            let (k0, a0, b0) = parts(&l);
            let (k1, a1, b1) = parts(&back);
            prop_assert_eq!(k0, k1, "the kind");
            prop_assert!(within_half_ulp(a1, a0) && within_half_ulp(b1, b0), "{l:?} -> {back:?}");
        }

        #[test]
        fn to_f32_is_exact_for_a_widened_light(
            a in proptest::array::uniform3(-1e30f32..1e30),
            b in proptest::array::uniform3(0.0f32..1e3),
        ) {
            let l = Light::Point { position: Vec3::from(a), intensity: Vec3::from(b) };
            prop_assert_eq!(f64::Light::from(l).to_f32(), l, "narrow(widen(l)) = l");
        }
    }

    #[test]
    fn to_f32_of_a_value_beyond_f32_is_infinite_not_nan() {
        let l = f64::Light::Directional {
            to_light: DVec3::new(1e300, -1e300, 0.5),
            intensity: DVec3::ONE,
        };
        let Light::Directional { to_light, .. } = l.to_f32() else {
            panic!("the kind changed")
        };
        assert_eq!(to_light.x, f32::INFINITY, "overflow to +inf");
        assert_eq!(to_light.y, f32::NEG_INFINITY, "overflow to -inf");
        assert_eq!(to_light.z, 0.5, "exact");
    }
}
