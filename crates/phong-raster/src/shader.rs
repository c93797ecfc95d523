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

use glam::{Vec3, Vec4};
use phong_lighting::{
    LANES, LaneMask, Light, Material, ShadeOptions, SurfaceLanes, SurfacePoint, Vec3Lanes, shade,
    shade_lanes_with,
};
use pulp::{Simd, WithSimd};

use crate::simd::{SimdPath, any_word_set, dispatch};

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
        self.lit_toward(material, position, normal, unit(self.eye - position))
    }

    /// [`Lighting::lit`] with `to_viewer = unit(eye − position)` given.
    #[inline]
    fn lit_toward(&self, material: u32, position: Vec3, normal: Vec3, to_viewer: Vec3) -> Vec3 {
        let m = &self.materials[material as usize];
        let point = SurfacePoint {
            position,
            normal,
            to_viewer,
        };
        clamp01(shade(m, self.ambient, self.lights, &point, &self.options))
    }

    /// [`Lighting::lit`] before the clamp: the unclamped intensity.
    #[inline]
    pub(crate) fn unclamped(&self, material: u32, position: Vec3, normal: Vec3) -> Vec3 {
        let point = SurfacePoint {
            position,
            normal,
            to_viewer: unit(self.eye - position),
        };
        shade(
            &self.materials[material as usize],
            self.ambient,
            self.lights,
            &point,
            &self.options,
        )
    }
}

/// `v` clamped to [0, 1], NaN and −0 mapped to +0: the one clamp of every
/// shading path (scalar, four lanes, sixteen lanes), so all give the same bits.
#[inline(always)]
fn clamp_unit(v: f32) -> f32 {
    if v > 0.0 {
        if v < 1.0 { v } else { 1.0 }
    } else {
        0.0
    }
}

/// [`clamp_unit`] per channel.
#[inline]
pub(crate) fn clamp01(c: Vec3) -> Vec3 {
    Vec3::new(clamp_unit(c.x), clamp_unit(c.y), clamp_unit(c.z))
}

/// The squared lengths `‖v‖²` for which [`unit`] and its lane forms scale
/// by `1/√‖v‖²` directly: far from underflow and overflow.
const FAST_L2_MIN: f32 = 1e-30;
/// The upper end of the range of [`FAST_L2_MIN`].
const FAST_L2_MAX: f32 = 1e30;

/// `v/‖v‖` by one square root and one reciprocal where `‖v‖²` is far from
/// underflow and overflow (error ≤ 2 ULP per component), otherwise the robust
/// `phong_math::normalize`; zero for a zero or non-finite `v`.
#[inline]
pub(crate) fn unit(v: Vec3) -> Vec3 {
    let l2 = v.dot(v);
    if (FAST_L2_MIN..=FAST_L2_MAX).contains(&l2) {
        v * (1.0 / l2.sqrt())
    } else {
        phong_math::normalize(v).unwrap_or(Vec3::ZERO)
    }
}

/// [`unit`] of every lane: the same operations where `‖v‖²` is in range,
/// the scalar function in the other active lanes (inactive lanes:
/// anything), lane by lane: the definition [`unit_vectors`] is tested
/// against.
#[cfg(test)]
pub(crate) fn unit_lanes(v: Vec3Lanes, active: LaneMask) -> Vec3Lanes {
    let l2 = v.dot(v);
    let inv = l2.map(|l2| 1.0 / l2.sqrt());
    let mut out = Vec3Lanes {
        x: v.x * inv,
        y: v.y * inv,
        z: v.z * inv,
    };
    let slow = active.and_not(l2.test(|l2| (FAST_L2_MIN..=FAST_L2_MAX).contains(&l2)));
    if slow.any() {
        for i in 0..LANES {
            if slow.get(i) {
                out.set_lane(i, unit(v.lane(i)));
            }
        }
    }
    out
}

/// [`clamp01_lanes`] with `simd`'s vector operations: [`clamp_unit`]'s
/// two comparisons and selections per lane, so the same bits. (As a loop
/// over the lanes, the optimiser took the lanes apart and put them back
/// together one by one, about forty instructions a block.)
#[inline(always)]
pub(crate) fn clamp01_vectors<S: Simd>(simd: S, mut c: Vec3Lanes) -> Vec3Lanes {
    let (zero, one) = (simd.splat_f32s(0.0), simd.splat_f32s(1.0));
    for l in [&mut c.x, &mut c.y, &mut c.z] {
        for v in S::as_mut_simd_f32s(&mut l.0).0 {
            let below_one = simd.select_f32s(simd.less_than_f32s(*v, one), *v, one);
            *v = simd.select_f32s(simd.greater_than_f32s(*v, zero), below_one, zero);
        }
    }
    c
}

/// [`unit`] of every lane with `simd`'s vector operations: `v·(1/√‖v‖²)`
/// where `‖v‖²` is in range, the scalar function in the other `active`
/// lanes (inactive lanes: anything), so the same bits as [`unit_lanes`].
#[inline(always)]
pub(crate) fn unit_vectors<S: Simd>(simd: S, v: &Vec3Lanes, active: LaneMask) -> Vec3Lanes {
    let (lo, hi, one) = (
        simd.splat_f32s(FAST_L2_MIN),
        simd.splat_f32s(FAST_L2_MAX),
        simd.splat_f32s(1.0),
    );
    let (none, all) = (simd.splat_u32s(0), simd.splat_u32s(u32::MAX));
    let mut out = Vec3Lanes::ZERO;
    let mut slow = none;
    {
        let (x, y, z) = (
            S::as_simd_f32s(&v.x.0).0,
            S::as_simd_f32s(&v.y.0).0,
            S::as_simd_f32s(&v.z.0).0,
        );
        let act = S::as_simd_u32s(active.words()).0;
        let (ox, oy, oz) = (
            S::as_mut_simd_f32s(&mut out.x.0).0,
            S::as_mut_simd_f32s(&mut out.y.0).0,
            S::as_mut_simd_f32s(&mut out.z.0).0,
        );
        for k in 0..x.len() {
            let (x, y, z) = (x[k], y[k], z[k]);
            // Vec3::dot's order: (x·x + y·y) + z·z.
            let l2 = simd.add_f32s(
                simd.add_f32s(simd.mul_f32s(x, x), simd.mul_f32s(y, y)),
                simd.mul_f32s(z, z),
            );
            let inv = simd.div_f32s(one, simd.sqrt_f32s(l2));
            ox[k] = simd.mul_f32s(x, inv);
            oy[k] = simd.mul_f32s(y, inv);
            oz[k] = simd.mul_f32s(z, inv);
            let fits = simd.and_m32s(
                simd.greater_than_or_equal_f32s(l2, lo),
                simd.less_than_or_equal_f32s(l2, hi),
            );
            slow = simd.or_u32s(
                slow,
                simd.and_u32s(act[k], simd.select_u32s(fits, none, all)),
            );
        }
    }
    if any_word_set(simd, slow) {
        unit_slow(v, &mut out, active);
    }
    out
}

/// Every active lane of [`unit_vectors`] through [`unit`] itself, when
/// some `‖v‖²` is out of range (rare: lengths near underflow or overflow).
/// In range `unit` is the vectors' formula, so those lanes keep their bits.
#[cold]
#[inline(never)]
fn unit_slow(v: &Vec3Lanes, out: &mut Vec3Lanes, active: LaneMask) {
    for i in (0..LANES).filter(|&i| active.get(i)) {
        out.set_lane(i, unit(v.lane(i)));
    }
}

/// [`clamp01`] of every lane (NaN and −0 → +0, then at most 1), lane by
/// lane: the definition [`clamp01_vectors`] is tested against.
#[cfg(test)]
pub(crate) fn clamp01_lanes(c: Vec3Lanes) -> Vec3Lanes {
    let f = |v: phong_lighting::Lanes| v.map(clamp_unit);
    Vec3Lanes {
        x: f(c.x),
        y: f(c.y),
        z: f(c.z),
    }
}

/// `clamp(shade(material, pᵢ, nᵢ, unit(eye − pᵢ)))` for every point, into
/// `out`: [`Lighting::lit`] of each, sixteen at a time through
/// `shade_lanes` (one `lit` call each on [`SimdPath::Scalar`]). With
/// `normalize`, each `nᵢ` first goes through `phong_math::normalize` (zero
/// where it has no direction), as the per-vertex path does.
///
/// Used for the per-vertex colours of Gouraud shading and the per-face
/// colours of flat shading, where the points are vertices or centroids.
pub(crate) fn light_points(
    lighting: &Lighting<'_>,
    material: u32,
    positions: &[Vec3],
    normals: &[Vec3],
    normalize: bool,
    out: &mut [Vec3],
    simd: SimdPath,
) {
    light_points_as(
        lighting,
        material,
        (positions, normals),
        normalize,
        true,
        out,
        simd,
    );
}

/// [`light_points`] without the clamp: the unclamped intensities, which
/// adaptive shading's bound takes at the corners (their clamps are the
/// Gouraud colours, bit for bit those of [`light_points`]).
pub(crate) fn light_points_unclamped(
    lighting: &Lighting<'_>,
    material: u32,
    positions: &[Vec3],
    normals: &[Vec3],
    out: &mut [Vec3],
    simd: SimdPath,
) {
    light_points_as(
        lighting,
        material,
        (positions, normals),
        true,
        false,
        out,
        simd,
    );
}

/// [`light_points`] with the clamp optional.
fn light_points_as(
    lighting: &Lighting<'_>,
    material: u32,
    (positions, normals): (&[Vec3], &[Vec3]),
    normalize: bool,
    clamp: bool,
    out: &mut [Vec3],
    simd: SimdPath,
) {
    let unit_normal = |n: Vec3| {
        if normalize {
            phong_math::normalize(n).unwrap_or(Vec3::ZERO)
        } else {
            n
        }
    };
    if simd == SimdPath::Scalar {
        for ((o, &p), &n) in out.iter_mut().zip(positions).zip(normals) {
            let c = lighting.unclamped(material, p, unit_normal(n));
            *o = if clamp { clamp01(c) } else { c };
        }
        return;
    }
    dispatch(
        simd,
        LightPoints {
            lighting,
            material,
            positions,
            normals,
            unit_normal,
            clamp,
            out,
        },
    );
}

/// [`light_points`] as one operation for [`dispatch`].
struct LightPoints<'a, 'b, F> {
    lighting: &'a Lighting<'b>,
    material: u32,
    positions: &'a [Vec3],
    normals: &'a [Vec3],
    unit_normal: F,
    /// Clamp each result to [0, 1] ([`clamp01_vectors`]).
    clamp: bool,
    out: &'a mut [Vec3],
}

impl<F: Fn(Vec3) -> Vec3> WithSimd for LightPoints<'_, '_, F> {
    type Output = ();
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let l = self.lighting;
        let m = &l.materials[self.material as usize];
        let eye = Vec3Lanes::splat(l.eye);
        let n = self
            .out
            .len()
            .min(self.positions.len())
            .min(self.normals.len());
        let mut k = 0;
        while k < n {
            let count = (n - k).min(LANES);
            let mut position = Vec3Lanes::ZERO;
            let mut normal = Vec3Lanes::ZERO;
            for i in 0..count {
                position.set_lane(i, self.positions[k + i]);
                normal.set_lane(i, (self.unit_normal)(self.normals[k + i]));
            }
            let active = LaneMask::first(count);
            let points = SurfaceLanes {
                position,
                normal,
                to_viewer: unit_vectors(simd, &(eye - position), active),
            };
            let c = shade_lanes_with(simd, m, l.ambient, l.lights, &points, active, &l.options);
            let c = if self.clamp {
                clamp01_vectors(simd, c)
            } else {
                c
            };
            for (i, o) in self.out[k..k + count].iter_mut().enumerate() {
                *o = c.lane(i);
            }
            k += count;
        }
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

/// Four lanes of 3-vectors, structure of arrays: lane `i` is
/// `(x[i], y[i], z[i])`.
#[derive(Clone, Copy, Debug)]
struct Soa3 {
    x: Vec4,
    y: Vec4,
    z: Vec4,
}

impl Soa3 {
    #[inline]
    fn splat(v: Vec3) -> Self {
        Soa3 {
            x: Vec4::splat(v.x),
            y: Vec4::splat(v.y),
            z: Vec4::splat(v.z),
        }
    }

    /// `a·s + b·t + c·u` per lane, summed left to right as `Vec3` arithmetic
    /// does, so every lane is bit-identical to the scalar expression.
    #[inline]
    fn combine(a: Vec3, s: Vec4, b: Vec3, t: Vec4, c: Vec3, u: Vec4) -> Self {
        Soa3 {
            x: Vec4::splat(a.x) * s + Vec4::splat(b.x) * t + Vec4::splat(c.x) * u,
            y: Vec4::splat(a.y) * s + Vec4::splat(b.y) * t + Vec4::splat(c.y) * u,
            z: Vec4::splat(a.z) * s + Vec4::splat(b.z) * t + Vec4::splat(c.z) * u,
        }
    }

    #[inline]
    fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    /// [`unit`] per lane: the same operations in the same order where
    /// `‖v‖²` is in range, the scalar fallback in the lanes where it is not.
    #[inline]
    fn unit(self) -> [Vec3; 4] {
        let l2 = self.x * self.x + self.y * self.y + self.z * self.z;
        let inv = Vec4::ONE / l2.map(f32::sqrt);
        let (x, y, z) = (self.x * inv, self.y * inv, self.z * inv);
        let ok = l2.cmpge(Vec4::splat(FAST_L2_MIN)) & l2.cmple(Vec4::splat(FAST_L2_MAX));
        let mut out = [
            Vec3::new(x.x, y.x, z.x),
            Vec3::new(x.y, y.y, z.y),
            Vec3::new(x.z, y.z, z.z),
            Vec3::new(x.w, y.w, z.w),
        ];
        if !ok.all() {
            for (i, o) in out.iter_mut().enumerate() {
                if !ok.test(i) {
                    *o = unit(self.lane(i));
                }
            }
        }
        out
    }

    /// The four lanes as `Vec3`s.
    #[inline]
    fn lanes(&self) -> [Vec3; 4] {
        let (x, y, z) = (self.x, self.y, self.z);
        [
            Vec3::new(x.x, y.x, z.x),
            Vec3::new(x.y, y.y, z.y),
            Vec3::new(x.z, y.z, z.z),
            Vec3::new(x.w, y.w, z.w),
        ]
    }
}

/// [`clamp01`] of four colours at once ([`clamp_unit`] per lane).
#[inline]
fn clamp01_soa(c: Soa3) -> [Vec3; 4] {
    let f = |v: Vec4| v.map(clamp_unit);
    let c = Soa3 {
        x: f(c.x),
        y: f(c.y),
        z: f(c.z),
    };
    c.lanes()
}

impl PixelShader<'_> {
    /// The colours of the four pixels (`x`..`x + 3`, `y`), all covered by `t`:
    /// bit for bit `[shade(x), shade(x + 1), shade(x + 2), shade(x + 3)]`,
    /// with the interpolation done four pixels at a time.
    #[inline]
    pub(crate) fn shade4(&self, chunk: &Chunk, t: &SetupTri, x: i32, y: i32) -> [Vec3; 4] {
        match t.payload {
            Payload::Flat(c) => [c; 4],
            Payload::Gouraud(c) => {
                let [b0, b1, b2] = t.barycentrics4(x, y);
                clamp01_soa(Soa3::combine(c[0], b0, c[1], b1, c[2], b2))
            }
            Payload::Phong { attr, material } if self.shading != Shading::PhongSlerp => {
                let [b0, b1, b2] = t.barycentrics4(x, y);
                let a = &chunk.phong[attr as usize];
                // p = p₀ + e₁β₁ + e₂β₂, as the scalar path.
                let p = Soa3 {
                    x: Vec4::splat(a.p0.x) + Vec4::splat(a.e1.x) * b1 + Vec4::splat(a.e2.x) * b2,
                    y: Vec4::splat(a.p0.y) + Vec4::splat(a.e1.y) * b1 + Vec4::splat(a.e2.y) * b2,
                    z: Vec4::splat(a.p0.z) + Vec4::splat(a.e1.z) * b1 + Vec4::splat(a.e2.z) * b2,
                };
                let n = Soa3::combine(a.n[0], b0, a.n[1], b1, a.n[2], b2).unit();
                let eye = Soa3::splat(self.lighting.eye);
                let v = Soa3 {
                    x: eye.x - p.x,
                    y: eye.y - p.y,
                    z: eye.z - p.z,
                }
                .unit();
                let p = p.lanes();
                let l = &self.lighting;
                [
                    l.lit_toward(material, p[0], n[0], v[0]),
                    l.lit_toward(material, p[1], n[1], v[1]),
                    l.lit_toward(material, p[2], n[2], v[2]),
                    l.lit_toward(material, p[3], n[3], v[3]),
                ]
            }
            Payload::Phong { .. } => std::array::from_fn(|i| {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_possible_wrap,
                    reason = "i < 4"
                )]
                let xi = x + i as i32;
                self.shade(chunk, t, xi, y)
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use glam::Vec4;
    use phong_lighting::Material;

    use crate::setup::{Corner, PhongAttrs, Source, Viewport, setup_chunk};

    /// `shade4` must equal four calls of `shade` bit for bit (the image may
    /// not depend on how a row is split into runs), for every payload,
    /// including lanes whose normal is zero (the `unit` fallback).
    #[test]
    fn shade4_is_bit_identical_to_shade() {
        let vp = Viewport::new(64, 64, false);
        // A perspective triangle (different w per corner) covering a large area.
        let corners = [
            Vec4::new(-0.9, -0.9, 0.1, 1.0),
            Vec4::new(2.7, -1.5, 0.9, 3.0),
            Vec4::new(-1.0, 3.6, 0.2, 2.0),
        ];
        let materials = [Material::default()];
        let lights = phong_testkit::harness_lights();
        let lighting = Lighting {
            materials: &materials,
            ambient: Vec3::splat(0.2),
            lights: &lights,
            options: ShadeOptions::default(),
            eye: Vec3::new(0.0, 0.0, 3.0),
        };
        let normals = [
            [Vec3::Z, Vec3::X, Vec3::new(0.0, 0.6, 0.8)],
            // Opposite normals: their interpolation passes through zero.
            [Vec3::X, -Vec3::X, Vec3::X],
        ];
        let sources = [
            Source::Ready(Payload::Flat(Vec3::new(0.1, 0.2, 0.3))),
            Source::Ready(Payload::Gouraud([
                Vec3::new(1.5, 0.0, 0.2),
                Vec3::new(0.0, 0.7, -0.3),
                Vec3::new(0.3, 0.3, 1.0),
            ])),
        ]
        .into_iter()
        .chain(normals.iter().map(|&n| {
            Source::Phong(
                PhongAttrs {
                    p0: Vec3::new(-1.0, -1.0, 0.0),
                    e1: Vec3::new(2.0, 0.0, -0.5),
                    e2: Vec3::new(0.0, 2.0, 0.3),
                    n,
                },
                0,
            )
        }));
        let mut checked = 0;
        for source in sources {
            let chunk = setup_chunk(&vp, 1, |_| corners.map(|p| Corner::new(&vp, p)), |_| source);
            let t = &chunk.tris[0];
            for shading in [Shading::Gouraud, Shading::Phong, Shading::PhongSlerp] {
                let shader = PixelShader { shading, lighting };
                for y in t.bbox[1]..=t.bbox[3] {
                    for x in t.bbox[0]..=t.bbox[2] - 3 {
                        let four = shader.shade4(&chunk, t, x, y);
                        for (i, c) in (0..).zip(four) {
                            let one = shader.shade(&chunk, t, x + i, y);
                            assert_eq!(
                                c.to_array().map(f32::to_bits),
                                one.to_array().map(f32::to_bits),
                                "{shading:?} ({}, {y}): {c} vs {one}",
                                x + i
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(
            checked > 10_000,
            "the triangle covers many pixels: {checked}"
        );
    }

    /// [`light_points`] on [`SimdPath::Scalar`] is `Lighting::lit` of each
    /// point bit for bit (the scalar path is the reference the lane paths
    /// are judged against), and on the baseline lane path it is
    /// `shade_lanes` of each block of sixteen bit for bit: the two paths
    /// may not be swapped. The points are the vertices of a shiny sphere
    /// under the harness lights (highlights, grazing and unlit points),
    /// 200 of them so the last block is partial; with a high non-integer
    /// exponent the lanes' `x^n` differs from `powf` in the last bits at
    /// some of them, so a swap changes some colour.
    #[test]
    fn light_points_scalar_is_lit_and_lanes_are_shade_lanes() {
        let materials = [Material {
            ks: Vec3::splat(0.9),
            shininess: 523.7,
            ..Material::default()
        }];
        let lights = phong_testkit::harness_lights();
        let lighting = Lighting {
            materials: &materials,
            ambient: Vec3::splat(0.1),
            lights: &lights,
            options: ShadeOptions::default(),
            eye: Vec3::new(0.0, 0.0, 3.0),
        };
        let count = 200;
        let (positions, normals): (Vec<Vec3>, Vec<Vec3>) = (0..count)
            .map(|i| {
                let t = i as f32 / count as f32;
                let (theta, phi) = (t * 3.1, t * 61.0);
                let n = Vec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                );
                // Unnormalised normals: `light_points` normalises them.
                (0.5 * n, 1.5 * n)
            })
            .unzip();
        let unit_n: Vec<Vec3> = normals
            .iter()
            .map(|&n| phong_math::normalize(n).unwrap_or(Vec3::ZERO))
            .collect();

        let mut scalar = vec![Vec3::ZERO; count];
        light_points(
            &lighting,
            0,
            &positions,
            &normals,
            true,
            &mut scalar,
            SimdPath::Scalar,
        );
        for i in 0..count {
            let lit = lighting.lit(0, positions[i], unit_n[i]);
            assert_eq!(
                scalar[i].to_array().map(f32::to_bits),
                lit.to_array().map(f32::to_bits),
                "point {i}: scalar path {} vs lit {lit}",
                scalar[i]
            );
        }

        let mut lanes = vec![Vec3::ZERO; count];
        light_points(
            &lighting,
            0,
            &positions,
            &normals,
            true,
            &mut lanes,
            SimdPath::Baseline,
        );
        for start in (0..count).step_by(LANES) {
            let n = (count - start).min(LANES);
            let mut points = SurfaceLanes {
                position: Vec3Lanes::ZERO,
                normal: Vec3Lanes::ZERO,
                to_viewer: Vec3Lanes::ZERO,
            };
            for i in 0..n {
                let p = positions[start + i];
                points.position.set_lane(i, p);
                points.normal.set_lane(i, unit_n[start + i]);
                points.to_viewer.set_lane(i, unit(lighting.eye - p));
            }
            let active = LaneMask::first(n);
            let expected = clamp01_lanes(phong_lighting::shade_lanes(
                &materials[0],
                lighting.ambient,
                &lights,
                &points,
                active,
                &lighting.options,
            ));
            for i in 0..n {
                assert_eq!(
                    lanes[start + i].to_array().map(f32::to_bits),
                    expected.lane(i).to_array().map(f32::to_bits),
                    "point {}: baseline path vs shade_lanes",
                    start + i
                );
            }
        }
        assert_ne!(
            scalar, lanes,
            "the test needs points where the lanes and `lit` differ in some bit"
        );
    }

    /// `Soa3::unit` is [`unit`] of each lane bit for bit, with in-range and
    /// out-of-range lanes mixed in one call: zero (the zero normal between
    /// opposite vertex normals), a length² below 1e-30 and one above 1e30
    /// (both taken by the scalar fallback, which rescales), and ordinary
    /// vectors. Lane by lane, in every position.
    #[test]
    fn soa3_unit_is_unit_per_lane() {
        let vectors = [
            Vec3::ZERO,
            Vec3::new(3e-16, -4e-16, 0.0),
            Vec3::new(3e15, 4e15, -1e15),
            Vec3::new(0.3, -0.4, 1.2),
            Vec3::new(-2.0, 0.5, 0.25),
            Vec3::new(1e-10, 0.0, 0.0),
        ];
        for shift in 0..vectors.len() {
            let four: [Vec3; 4] = core::array::from_fn(|i| vectors[(i + shift) % vectors.len()]);
            let soa = Soa3 {
                x: Vec4::from_array(four.map(|v| v.x)),
                y: Vec4::from_array(four.map(|v| v.y)),
                z: Vec4::from_array(four.map(|v| v.z)),
            };
            for (i, (got, v)) in soa.unit().into_iter().zip(four).enumerate() {
                assert_eq!(
                    got.to_array().map(f32::to_bits),
                    unit(v).to_array().map(f32::to_bits),
                    "lane {i} of shift {shift}: unit({v}) = {got}, expected {}",
                    unit(v)
                );
            }
        }
    }

    #[test]
    fn clamp_maps_nan_to_zero() {
        let c = clamp01(Vec3::new(f32::NAN, 2.0, -1.0));
        assert_eq!(c, Vec3::new(0.0, 1.0, 0.0), "NaN → 0, 2 → 1, −1 → 0");
    }

    /// −0 (a lit channel of exactly zero times a negative factor) becomes +0,
    /// as documented, so that every path stores the same bits; `==` cannot
    /// tell the two zeros apart, the bits can.
    #[test]
    fn clamp_maps_negative_zero_to_positive_zero() {
        let c = clamp01(Vec3::new(-0.0, 0.0, f32::MIN_POSITIVE));
        assert_eq!(
            c.to_array().map(f32::to_bits),
            [0.0f32, 0.0, f32::MIN_POSITIVE].map(f32::to_bits),
            "−0 → +0, +0 and the smallest normal kept: {c}"
        );
        let lanes = clamp01_lanes(Vec3Lanes::splat(Vec3::new(-0.0, 1.0, -0.0)));
        assert_eq!(
            lanes.lane(0).to_array().map(f32::to_bits),
            [0.0f32, 1.0, 0.0].map(f32::to_bits),
            "the same in lanes"
        );
    }

    /// `clamp01_vectors` on every instruction set of this machine equals
    /// the lane-by-lane clamp bit for bit, on the values where a clamp can
    /// go wrong (NaN, both zeros, subnormals, 1 and its neighbours, infinities).
    #[test]
    fn clamp_vectors_equal_the_clamp_of_each_lane() {
        struct Op(Vec3Lanes);
        impl WithSimd for Op {
            type Output = Vec3Lanes;
            #[inline(always)]
            fn with_simd<S: Simd>(self, simd: S) -> Vec3Lanes {
                clamp01_vectors(simd, self.0)
            }
        }
        let special = [
            f32::NAN,
            -f32::NAN,
            0.0,
            -0.0,
            f32::from_bits(1),
            -f32::from_bits(1),
            f32::MIN_POSITIVE,
            0.5,
            f32::from_bits(1.0f32.to_bits() - 1),
            1.0,
            f32::from_bits(1.0f32.to_bits() + 1),
            2.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -1.0,
            f32::MAX,
        ];
        let mut c = Vec3Lanes::ZERO;
        for (i, &v) in special.iter().enumerate() {
            let j = special[(i + 5) % LANES];
            c.set_lane(i, Vec3::new(v, j, -v));
        }
        let expected = clamp01_lanes(c);
        let bits = |l: &Vec3Lanes| [l.x.0, l.y.0, l.z.0].map(|a| a.map(f32::to_bits));
        for path in SimdPath::ALL {
            if path.is_available() {
                let got = dispatch(path, Op(c));
                assert_eq!(bits(&got), bits(&expected), "{path:?}");
            }
        }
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

    /// `unit_vectors` on every instruction set of this machine equals the
    /// lane-by-lane `unit_lanes` bit for bit in the active lanes, at
    /// squared lengths inside, at and past both ends of the fast range
    /// (10⁻³⁰ and 10³⁰), zero, subnormal, huge and non-finite vectors. (The
    /// ends are conservative: near them both formulas give the same bits,
    /// so moving an end tenfold changes nothing; lengths whose square
    /// underflows or overflows are what the fallback is for.)
    #[test]
    fn unit_vectors_equal_the_unit_of_each_lane() {
        struct Op(Vec3Lanes, LaneMask);
        impl WithSimd for Op {
            type Output = Vec3Lanes;
            #[inline(always)]
            fn with_simd<S: Simd>(self, simd: S) -> Vec3Lanes {
                unit_vectors(simd, &self.0, self.1)
            }
        }
        let edge = 1e-15f32; // its square is about 1e-30
        let vectors = [
            Vec3::new(0.3, -0.4, 1.2),
            Vec3::ZERO,
            Vec3::new(edge, 0.0, 0.0),
            Vec3::new(f32::from_bits(edge.to_bits() - 1), 0.0, 0.0),
            Vec3::new(f32::from_bits(edge.to_bits() + 1), 0.0, 0.0),
            Vec3::new(1e15, 0.0, 0.0),
            Vec3::new(f32::from_bits(1e15f32.to_bits() + 1), 0.0, 0.0),
            Vec3::new(1e-20, 2e-20, -3e-20),
            Vec3::new(f32::from_bits(1), 0.0, 0.0),
            Vec3::new(3e19, -4e19, 0.0),
            Vec3::splat(f32::MAX),
            Vec3::new(f32::NAN, 1.0, 0.0),
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            Vec3::new(-2.0, 0.5, 0.25),
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(0.0, 0.0, -7.0),
        ];
        let mut v = Vec3Lanes::ZERO;
        for (i, &u) in vectors.iter().enumerate() {
            v.set_lane(i, u);
        }
        let bits = |u: Vec3| u.to_array().map(f32::to_bits);
        for active in [LaneMask::ALL, LaneMask::first(9)] {
            let expected = unit_lanes(v, active);
            for path in SimdPath::ALL {
                if path.is_available() {
                    let got = dispatch(path, Op(v, active));
                    for i in (0..LANES).filter(|&i| active.get(i)) {
                        assert_eq!(
                            bits(got.lane(i)),
                            bits(expected.lane(i)),
                            "{path:?} lane {i}: {:?}",
                            vectors[i]
                        );
                    }
                }
            }
        }
    }
}
