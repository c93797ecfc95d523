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
use crate::setup::{Payload, SetupTri};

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
        let to_viewer = phong_math::normalize(self.eye - position).unwrap_or(Vec3::ZERO);
        let m = &self.materials[material as usize];
        let point = SurfacePoint {
            position,
            normal,
            to_viewer,
        };
        clamp01(shade(m, self.ambient, self.lights, &point, &self.options))
    }
}

/// Clamp to [0, 1] per channel; `f32::max` maps NaN to 0.
#[inline]
pub(crate) fn clamp01(c: Vec3) -> Vec3 {
    Vec3::new(
        c.x.max(0.0).min(1.0),
        c.y.max(0.0).min(1.0),
        c.z.max(0.0).min(1.0),
    )
}

/// The per-mesh arrays a Phong pixel looks up.
#[derive(Clone, Copy, Debug)]
pub(crate) struct MeshAttributes<'a> {
    /// World positions.
    pub(crate) positions: &'a [Vec3],
    /// Unit (or zero) vertex normals.
    pub(crate) normals: &'a [Vec3],
    /// Triangles.
    pub(crate) triangles: &'a [[u32; 3]],
}

/// The per-pixel stage.
#[derive(Debug)]
pub(crate) struct PixelShader<'a> {
    /// Technique.
    pub(crate) shading: Shading,
    /// Lighting context.
    pub(crate) lighting: Lighting<'a>,
    /// Per-mesh attributes (only used by Phong and Phong-SLERP).
    pub(crate) meshes: Vec<MeshAttributes<'a>>,
    /// Colour of uncovered pixels (clamped).
    pub(crate) background: Vec3,
}

impl PixelShader<'_> {
    /// The colour of pixel (`x`, `y`) covered by `t`.
    #[inline]
    pub(crate) fn shade(&self, t: &SetupTri, x: i32, y: i32) -> Vec3 {
        match t.payload {
            Payload::Flat(c) => c,
            Payload::Gouraud(c) => {
                let b = t.barycentrics(x, y);
                clamp01(c[0] * b[0] + c[1] * b[1] + c[2] * b[2])
            }
            Payload::Phong {
                mesh,
                tri,
                material,
            } => {
                let b = t.barycentrics(x, y);
                let m = &self.meshes[mesh as usize];
                let [i0, i1, i2] = m.triangles[tri as usize].map(|i| i as usize);
                let p = m.positions[i0] * b[0] + m.positions[i1] * b[1] + m.positions[i2] * b[2];
                let ns = [m.normals[i0], m.normals[i1], m.normals[i2]];
                let n = if self.shading == Shading::PhongSlerp {
                    phong_math::barycentric_slerp(ns, b)
                } else {
                    phong_math::normalize(ns[0] * b[0] + ns[1] * b[1] + ns[2] * b[2])
                        .unwrap_or(Vec3::ZERO)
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
}
