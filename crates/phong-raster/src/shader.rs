//! Where lighting is evaluated: per face, per vertex or per pixel.
//!
//! The lighting equation itself is `phong_lighting::shade`; this module only
//! decides *where* it runs and with which position and normal, so the four
//! techniques can differ only by interpolation:
//!
//! | technique | at setup | per pixel |
//! |---|---|---|
//! | Flat | one `shade` per face (centroid, face normal), clamped | copy |
//! | Gouraud | one `shade_clamped` per vertex (vertex normal) | `Σ βᵢcᵢ` |
//! | Phong | vertex normals | `p = Σ βᵢpᵢ`, `N = normalize(Σ βᵢNᵢ)`, `shade`, clamp |
//! | Phong-SLERP | vertex normals | `N = barycentric_slerp(Nᵢ, βᵢ)`, `shade`, clamp |
//!
//! `V = normalize(eye − p)` at the point being lit (local viewer). Flat
//! shading computes no vertex normals at all, and the material decides inside
//! `shade` which terms are evaluated (no specular work where `ks = 0` or
//! `illum < 2`).

use glam::Vec3;
use phong_lighting::{Light, Material, ShadeOptions, SurfacePoint, shade};

use crate::options::Shading;
use crate::setup::{Chunk, Payload, SetupTri};

/// Everything the lighting equation needs besides the surface point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lighting<'a> {
    /// Scene materials.
    pub(crate) materials: &'a [Material],
    /// `Ia`.
    pub(crate) ambient: Vec3,
    /// The lights.
    pub(crate) lights: &'a [Light],
    /// Specular model and power.
    pub(crate) options: ShadeOptions,
    /// Camera position.
    pub(crate) eye: Vec3,
}

impl Lighting<'_> {
    /// `clamp(shade(material, p, n, normalize(eye − p)))`, NaN mapped to 0.
    #[inline]
    pub(crate) fn lit(&self, material: u32, position: Vec3, normal: Vec3) -> Vec3 {
        let to_viewer = unit(self.eye - position);
        let m = &self.materials[material as usize];
        let point = SurfacePoint {
            position,
            normal,
            to_viewer,
        };
        clamp01(shade(m, self.ambient, self.lights, &point, &self.options))
    }
}

/// Clamp to [0, 1] per channel, NaN mapped to 0.
#[inline]
pub(crate) fn clamp01(c: Vec3) -> Vec3 {
    let c = Vec3::select(c.cmpeq(c), c, Vec3::ZERO);
    c.clamp(Vec3::ZERO, Vec3::ONE)
}

/// `v/‖v‖` by one square root and one reciprocal where `‖v‖²` is far from
/// underflow and overflow (error ≤ 2 ULP per component), otherwise the robust
/// `phong_math::normalize`; zero for a zero or non-finite `v`.
#[inline]
pub(crate) fn unit(v: Vec3) -> Vec3 {
    let l2 = v.dot(v);
    if (1e-30..=1e30).contains(&l2) {
        v * (1.0 / l2.sqrt())
    } else {
        phong_math::normalize(v).unwrap_or(Vec3::ZERO)
    }
}

/// The per-pixel stage.
#[derive(Debug)]
pub(crate) struct PixelShader<'a> {
    /// Technique.
    pub(crate) shading: Shading,
    /// Lighting context.
    pub(crate) lighting: Lighting<'a>,
}

impl PixelShader<'_> {
    /// The colour of pixel (`x`, `y`) covered by `t` of `chunk`.
    #[inline]
    pub(crate) fn shade(&self, chunk: &Chunk, t: &SetupTri, x: i32, y: i32) -> Vec3 {
        match t.payload {
            Payload::Flat(c) => c,
            Payload::Gouraud(c) => {
                let b = t.barycentrics(x, y);
                clamp01(c[0] * b[0] + c[1] * b[1] + c[2] * b[2])
            }
            Payload::Phong { attr, material } => {
                let b = t.barycentrics(x, y);
                let a = &chunk.phong[attr as usize];
                let p = a.p0 + a.e1 * b[1] + a.e2 * b[2];
                let n = if self.shading == Shading::PhongSlerp {
                    phong_math::barycentric_slerp(a.n, b)
                } else {
                    unit(a.n[0] * b[0] + a.n[1] * b[1] + a.n[2] * b[2])
                };
                self.lighting.lit(material, p, n)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamp_maps_nan_to_zero() {
        let c = clamp01(Vec3::new(f32::NAN, 2.0, -1.0));
        assert_eq!(c, Vec3::new(0.0, 1.0, 0.0), "NaN → 0, 2 → 1, −1 → 0");
    }

    /// 1/√ then a multiply: at most a few ULP from the exactly rounded unit vector.
    const UNIT_TOL: f32 = 4.0 * f32::EPSILON;

    #[test]
    fn unit_is_accurate_and_total() {
        for v in [
            Vec3::new(3.0, 4.0, 0.0),
            Vec3::new(1e-20, 0.0, 1e-20),
            Vec3::new(1e20, -1e20, 3e19),
            Vec3::splat(0.1),
        ] {
            let exact = v.as_dvec3().normalize();
            let u = unit(v).as_dvec3();
            assert!(
                (u - exact).abs().max_element() < f64::from(UNIT_TOL),
                "{v}: {u} vs {exact}"
            );
        }
        assert_eq!(unit(Vec3::ZERO), Vec3::ZERO, "zero");
        assert_eq!(unit(Vec3::new(f32::NAN, 0.0, 0.0)), Vec3::ZERO, "NaN");
        assert_eq!(unit(Vec3::new(f32::INFINITY, 0.0, 0.0)), Vec3::ZERO, "∞");
    }
}
