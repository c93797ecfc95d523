//! The lighting equation at one surface point.
//!
//! One body for both precisions, generic over [`Vector`]; `shade_items!`
//! only declares the public functions of each, which hand their arguments
//! over as the plain parts below.

use crate::float::{Real, Vector};
use crate::power::Power;

/// A light as the shared body reads it: the fields of either precision's `Light`.
#[derive(Clone, Copy)]
pub(crate) enum LightParts<V> {
    Point { position: V, intensity: V },
    Directional { to_light: V, intensity: V },
}

/// A precision's `Light`, read as its parts.
pub(crate) trait AsLightParts<V> {
    fn parts(&self) -> LightParts<V>;
}

/// A material as the shared body reads it: the fields of either precision's `Material`.
#[derive(Clone, Copy)]
pub(crate) struct MaterialParts<V: Vector> {
    pub(crate) ka: V,
    pub(crate) kd: V,
    pub(crate) ks: V,
    pub(crate) ke: V,
    pub(crate) shininess: V::S,
    pub(crate) illum: crate::Illum,
}

/// A surface point as the shared body reads it.
#[derive(Clone, Copy)]
pub(crate) struct PointParts<V> {
    pub(crate) position: V,
    pub(crate) normal: V,
    pub(crate) to_viewer: V,
}

/// Σ Il·max(0, L·N) and Σ Il·power(cos) over the lights with L·N > 0.
/// `cos` is `R·V = 2(L·N)(N·V) − L·V` (the same as forming
/// `R = 2(L·N)N − L`, one dot product cheaper) or `N·H = (L·N + N·V)/‖L + V‖`.
#[inline(always)]
#[expect(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "NaN must take the early return"
)]
fn accumulate<const SPECULAR: bool, const HALF: bool, V: Vector, L: AsLightParts<V>>(
    lights: &[L],
    point: &PointParts<V>,
    power: Power<V::S>,
) -> (V, V) {
    let zero = V::S::lit(0.0);
    let n = point.normal;
    let v = point.to_viewer;
    let n_dot_v = n.dot(v);
    let mut diffuse = V::ZERO;
    let mut specular = V::ZERO;
    for light in lights {
        let (dir, intensity) = match light.parts() {
            LightParts::Point {
                position,
                intensity,
            } => (position - point.position, intensity),
            LightParts::Directional {
                to_light,
                intensity,
            } => (to_light, intensity),
        };
        // Robust at any finite scale; `None` (no direction) for a zero vector.
        let Some(l) = dir.normalize() else { continue };
        let n_dot_l = n.dot(l);
        // Also skips a NaN from a non-finite normal.
        if !(n_dot_l > zero) {
            continue;
        }
        // ≤ 1 for unit vectors up to rounding; the bound keeps non-unit
        // normals from scaling the term (and ∞ from meeting a zero kd).
        diffuse += intensity * n_dot_l.min_(V::S::lit(1.0));
        if SPECULAR {
            let cos = if HALF {
                let h = l + v;
                let h2 = h.dot(h);
                if h2 > V::S::MIN_POSITIVE {
                    (n_dot_l + n_dot_v) / h2.sqrt_()
                } else {
                    // L = −V: no half vector.
                    zero
                }
            } else {
                V::S::lit(2.0) * n_dot_l * n_dot_v - l.dot(v)
            };
            specular += intensity * power.eval(cos);
        }
    }
    (diffuse, specular)
}

/// The body of `shade` for both precisions.
#[inline(always)]
pub(crate) fn shade<V: Vector, L: AsLightParts<V>>(
    m: &MaterialParts<V>,
    ambient: V,
    lights: &[L],
    point: &PointParts<V>,
    options: &crate::ShadeOptions,
) -> V {
    let specular = match m.illum {
        crate::Illum::Color => return m.kd,
        crate::Illum::Diffuse => false,
        crate::Illum::Specular => m.ks != V::ZERO,
    };
    let base = m.ke + m.ka * ambient;
    if !specular {
        let (diffuse, _) =
            accumulate::<false, false, V, L>(lights, point, Power::Powf(V::S::lit(0.0)));
        // NaN channels only where finite but huge inputs overflow to +∞ and
        // −∞ in one channel (the sum then has no meaning): 0.
        return (base + m.kd * diffuse).nan_to_zero();
    }
    let power = Power::new(m.shininess, options.power);
    // One loop per specular model; the power option is a branch inside
    // that does not change during the loop (well predicted).
    let (diffuse, spec) = match options.specular {
        crate::SpecularModel::Reflection => accumulate::<true, false, V, L>(lights, point, power),
        crate::SpecularModel::HalfVector => accumulate::<true, true, V, L>(lights, point, power),
    };
    (base + m.kd * diffuse + m.ks * spec).nan_to_zero()
}

/// The clamp of `shade_clamped` for both precisions: `min(1, max(0, c))` per channel.
#[inline(always)]
pub(crate) fn clamped<V: Vector>(c: V) -> V {
    c.clamp(V::ZERO, V::ONE)
}

/// Declares `shade` and `shade_clamped` for one float type, forwarding to
/// the shared bodies.
macro_rules! shade_items {
    ($t:ident, $V:ident, $path:literal) => {
        impl crate::shade::AsLightParts<$V> for Light {
            #[inline(always)]
            fn parts(&self) -> crate::shade::LightParts<$V> {
                match *self {
                    Light::Point {
                        position,
                        intensity,
                    } => crate::shade::LightParts::Point {
                        position,
                        intensity,
                    },
                    Light::Directional {
                        to_light,
                        intensity,
                    } => crate::shade::LightParts::Directional {
                        to_light,
                        intensity,
                    },
                }
            }
        }

        impl Material {
            /// The fields the shared body reads.
            #[inline(always)]
            fn parts(&self) -> crate::shade::MaterialParts<$V> {
                crate::shade::MaterialParts {
                    ka: self.ka,
                    kd: self.kd,
                    ks: self.ks,
                    ke: self.ke,
                    shininess: self.shininess,
                    illum: self.illum,
                }
            }
        }

        impl SurfacePoint {
            /// The fields the shared body reads.
            #[inline(always)]
            fn parts(&self) -> crate::shade::PointParts<$V> {
                crate::shade::PointParts {
                    position: self.position,
                    normal: self.normal,
                    to_viewer: self.to_viewer,
                }
            }
        }

        /// The Phong illumination model at one surface point, unclamped.
        ///
        /// ```text
        /// I = ke + ka·Ia + Σᵢ Ilᵢ · ( kd·max(0, Lᵢ·N) + ks·sᵢ )
        /// sᵢ = max(0, Rᵢ·V)ⁿ,  Rᵢ = 2(Lᵢ·N)N − Lᵢ        SpecularModel::Reflection (Phong 1975)
        /// sᵢ = max(0, N·Hᵢ)ⁿ,  Hᵢ = (Lᵢ + V)/‖Lᵢ + V‖     SpecularModel::HalfVector (Blinn 1977)
        /// only lights with Lᵢ·N > 0 contribute (diffuse and specular)
        /// ```
        ///
        /// `ambient` is `Ia`; n is `material.shininess`; the power is evaluated as
        /// `options.power` says (see `specular_power` for its policy: `cos ≤ 0`
        /// gives 0 for every n, `cos ≥ 1` gives exactly 1, results below
        /// `FLUSH_THRESHOLD` are 0). The cosine `L·N` is bounded by 1 (it can
        /// exceed it only by rounding for unit vectors).
        ///
        /// What each `illum` computes (MTL spec): [`Illum::Color`](crate::Illum)
        /// returns `kd`, ignoring lights, ambient and `ke`; `Diffuse` drops the
        /// specular sum; `Specular` with `ks = 0` also drops it (no specular
        /// work is done in either case). A zero `normal` gives `ke + ka·Ia`.
        /// No NaN for any finite input (channels where finite inputs overflow to
        /// both +∞ and −∞ give 0); the result is finite unless a product overflows.
        ///
        /// Accuracy of the f32 path against the f64 path on the same inputs
        /// (unit vectors, directional lights, n ≥ 1, ε = 2⁻²³), per channel:
        ///
        /// ```text
        /// |I₃₂ − I₆₄| ≤ 2·[ 8ε·(ke + ka·Ia) + Σᵢ Ilᵢ·( kd·12ε + ks·((1 + n)·8ε + 4ε + f) ) ]
        /// f = 1e-5 for SpecularPower::Fast, else 0
        /// ```
        ///
        /// The term in n is inherent to f32: a cosine near 1 is known to 2⁻²⁴ and
        /// xⁿ has slope n there. Point lights add the rounding of the positions
        /// (`ε·|P|/distance` per cosine). The property tests check this bound.
        ///
        #[doc = concat!("```\nuse ", $path, "::{shade, Light, Material, ShadeOptions, SurfacePoint};")]
        #[doc = concat!("use glam::", stringify!($V), ";\n")]
        #[doc = concat!("let m = Material { ks: ", stringify!($V), "::splat(0.5), shininess: 10.0, ..Material::default() };")]
        #[doc = concat!("let z = ", stringify!($V), "::Z;")]
        #[doc = concat!("let light = Light::Directional { to_light: z, intensity: ", stringify!($V), "::ONE };")]
        #[doc = concat!("let p = SurfacePoint { position: ", stringify!($V), "::ZERO, normal: z, to_viewer: z };")]
        #[doc = concat!("let i = shade(&m, ", stringify!($V), "::ZERO, &[light], &p, &ShadeOptions::default());")]
        #[doc = concat!("assert_eq!(i, ", stringify!($V), "::splat(0.8 + 0.5)); // kd + ks: unclamped\n```")]
        #[inline]
        #[must_use]
        pub fn shade(
            material: &Material,
            ambient: $V,
            lights: &[Light],
            point: &SurfacePoint,
            options: &ShadeOptions,
        ) -> $V {
            crate::shade::shade(&material.parts(), ambient, lights, &point.parts(), options)
        }

        /// [`shade`] clamped to [0, 1] per channel, as stored in an 8-bit image.
        ///
        /// ```text
        /// I_clamped = min(1, max(0, I))   per channel
        /// ```
        #[inline]
        #[must_use]
        pub fn shade_clamped(
            material: &Material,
            ambient: $V,
            lights: &[Light],
            point: &SurfacePoint,
            options: &ShadeOptions,
        ) -> $V {
            crate::shade::clamped(shade(material, ambient, lights, point, options))
        }
    };
}

pub(crate) use shade_items;
