//! The lighting equation over [`LANES`] surface points at once.
//!
//! [`shade_lanes`] evaluates exactly the equation of [`shade`](crate::shade),
//! with every option and the same hard-case policy, for sixteen points held
//! as a structure of arrays ([`SurfaceLanes`]): one array per coordinate.
//! Its body is [`shade_lanes_with`](crate::shade_lanes_with) (`vector.rs`),
//! which takes a `pulp` SIMD token and works on whole vectors of its width
//! (one 512-bit register with AVX-512, two 256-bit ones with AVX2, one lane
//! at a time on `pulp::Scalar`, which `shade_lanes` passes). Every function
//! is `#[inline(always)]` and branch-free per lane (lanes are selected, not
//! branched on), so a caller that compiles its hot loop for several
//! instruction sets (as `phong-raster` does, with run-time dispatch) gets
//! each of them from this one body.
//!
//! # Bit-identical to `shade` where it can be
//!
//! Every lane performs the scalar path's operations in the scalar path's
//! order (no fused multiply-adds: Rust never contracts `a·b + c`), so for
//! [`SpecularPower::Integer`](crate::SpecularPower),
//! [`Fast`](crate::SpecularPower) and [`Schlick`](crate::SpecularPower),
//! and wherever no specular power is evaluated (`ks = 0`, `illum < 2`,
//! back-facing lights), each lane equals `shade` of the same point bit for
//! bit, on every instruction set. The one exception is
//! [`SpecularPower::Powf`](crate::SpecularPower): the scalar path calls the
//! platform's `powf`, which has no vector form, and the lanes evaluate
//! `xⁿ = 2^(n·log₂ x)` with polynomials instead ([`specular_power_lanes`]
//! states the bound). The tests check both claims.
//!
//! # Masked lanes
//!
//! Lanes outside the [`LaneMask`] give exactly zero; their inputs may hold
//! anything (they are computed, then discarded: no NaN or trap can escape).

use core::ops::{Add, Div, Mul, Sub};

use glam::Vec3;

use crate::power::Power;
use crate::{FLUSH_THRESHOLD, Light, Material, ShadeOptions};

/// The number of surface points [`shade_lanes`] evaluates at once.
///
/// Sixteen f32 lanes fill one AVX-512 register (two AVX2, four SSE2/NEON
/// registers): wide enough for the widest x86 vectors, narrow enough that
/// the partial batches at the end of a triangle's pixels waste little.
pub const LANES: usize = 16;

/// Sixteen `f32` values, one per lane.
///
/// A plain array with element-wise arithmetic (`+ − × ÷` between lanes and
/// with a scalar on the right); the compiler vectorises each operation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes(pub [f32; LANES]);

impl Lanes {
    /// All lanes zero.
    pub const ZERO: Self = Self([0.0; LANES]);

    /// The same value in every lane.
    #[inline(always)]
    #[must_use]
    pub const fn splat(v: f32) -> Self {
        Self([v; LANES])
    }

    /// `f` applied to every lane.
    #[inline(always)]
    #[must_use]
    pub fn map(self, f: impl Fn(f32) -> f32) -> Self {
        let mut r = [0.0; LANES];
        for (r, a) in r.iter_mut().zip(self.0) {
            *r = f(a);
        }
        Self(r)
    }

    /// `f` applied lane by lane to `self` and `other`.
    #[inline(always)]
    #[must_use]
    pub fn zip(self, other: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        let mut r = [0.0; LANES];
        for ((r, a), b) in r.iter_mut().zip(self.0).zip(other.0) {
            *r = f(a, b);
        }
        Self(r)
    }

    /// `if mask { self } else { other }`, lane by lane.
    #[inline(always)]
    #[must_use]
    pub fn select(mask: LaneMask, if_true: Self, if_false: Self) -> Self {
        let mut r = [0.0; LANES];
        // A mask lane is all ones or all zeros, so choosing by `m != 0` takes
        // the same bits as `(a & m) | (b & !m)`, in one blend instruction.
        for (((r, m), a), b) in r.iter_mut().zip(mask.0).zip(if_true.0).zip(if_false.0) {
            *r = if m != 0 { a } else { b };
        }
        Self(r)
    }

    /// The lanes where `f` holds.
    #[inline(always)]
    #[must_use]
    pub fn test(self, f: impl Fn(f32) -> bool) -> LaneMask {
        let mut r = [0; LANES];
        for (r, a) in r.iter_mut().zip(self.0) {
            *r = if f(a) { u32::MAX } else { 0 };
        }
        LaneMask(r)
    }
}

macro_rules! lanes_op {
    ($Tr:ident, $f:ident, $op:tt) => {
        impl $Tr for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $f(self, o: Lanes) -> Lanes {
                self.zip(o, |a, b| a $op b)
            }
        }
        impl $Tr<f32> for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $f(self, o: f32) -> Lanes {
                self.map(|a| a $op o)
            }
        }
    };
}
lanes_op!(Add, add, +);
lanes_op!(Sub, sub, -);
lanes_op!(Mul, mul, *);
lanes_op!(Div, div, /);

/// Which lanes are active: active lanes are evaluated, the others give 0.
///
/// Held as one all-ones or all-zeros 32-bit word per lane, the form vector
/// comparisons produce, so selecting by a mask is a bitwise blend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LaneMask([u32; LANES]);

impl LaneMask {
    /// Every lane active.
    pub const ALL: Self = Self([u32::MAX; LANES]);
    /// No lane active.
    pub const NONE: Self = Self([0; LANES]);

    /// The first `n` lanes active (all of them for `n ≥ LANES`).
    #[inline(always)]
    #[must_use]
    pub fn first(n: usize) -> Self {
        // Compared as u32 (one vector compare with the lane numbers; as
        // usize it took 64-bit compares and packing).
        #[expect(clippy::cast_possible_truncation, reason = "at most LANES")]
        let n = n.min(LANES) as u32;
        let mut r = [0; LANES];
        for (i, r) in (0u32..).zip(r.iter_mut()) {
            *r = if i < n { u32::MAX } else { 0 };
        }
        Self(r)
    }

    /// The mask with lane `i` active exactly where `active[i]`.
    #[inline(always)]
    #[must_use]
    pub fn from_array(active: [bool; LANES]) -> Self {
        let mut r = [0; LANES];
        for (r, a) in r.iter_mut().zip(active) {
            *r = if a { u32::MAX } else { 0 };
        }
        Self(r)
    }

    /// Whether lane `i` is active (`false` for `i ≥ LANES`).
    #[inline(always)]
    #[must_use]
    pub fn get(self, i: usize) -> bool {
        self.0.get(i).is_some_and(|&m| m != 0)
    }

    /// The number of active lanes.
    #[inline(always)]
    #[must_use]
    pub fn count(self) -> usize {
        self.0.iter().filter(|&&m| m != 0).count()
    }

    /// Lanes active in both.
    #[inline(always)]
    #[must_use]
    pub fn and(self, o: Self) -> Self {
        let mut r = [0; LANES];
        for ((r, a), b) in r.iter_mut().zip(self.0).zip(o.0) {
            *r = a & b;
        }
        Self(r)
    }

    /// Lanes active in `self` but not in `o`.
    #[inline(always)]
    #[must_use]
    pub fn and_not(self, o: Self) -> Self {
        let mut r = [0; LANES];
        for ((r, a), b) in r.iter_mut().zip(self.0).zip(o.0) {
            *r = a & !b;
        }
        Self(r)
    }

    /// Whether any lane is active.
    #[inline(always)]
    #[must_use]
    pub fn any(self) -> bool {
        self.0.iter().fold(0, |a, &b| a | b) != 0
    }

    /// The lanes' words: all ones for an active lane, all zeros for the
    /// others (the form vector comparisons produce, so a caller with vector
    /// operations can combine masks without taking them apart).
    #[inline(always)]
    #[must_use]
    pub fn words(&self) -> &[u32; LANES] {
        &self.0
    }

    /// The lanes' words, to write (all ones or all zeros each).
    #[inline(always)]
    pub(crate) fn words_mut(&mut self) -> &mut [u32; LANES] {
        &mut self.0
    }

    /// Makes lane `i` active.
    #[inline(always)]
    pub(crate) fn set(&mut self, i: usize) {
        self.0[i] = u32::MAX;
    }
}

/// Sixteen 3-vectors, structure of arrays: lane `i` is `(x[i], y[i], z[i])`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vec3Lanes {
    /// x of every lane.
    pub x: Lanes,
    /// y of every lane.
    pub y: Lanes,
    /// z of every lane.
    pub z: Lanes,
}

impl Vec3Lanes {
    /// All lanes zero.
    pub const ZERO: Self = Self {
        x: Lanes::ZERO,
        y: Lanes::ZERO,
        z: Lanes::ZERO,
    };

    /// The same vector in every lane.
    #[inline(always)]
    #[must_use]
    pub const fn splat(v: Vec3) -> Self {
        Self {
            x: Lanes::splat(v.x),
            y: Lanes::splat(v.y),
            z: Lanes::splat(v.z),
        }
    }

    /// Lane `i` as a `Vec3`.
    #[inline(always)]
    #[must_use]
    pub fn lane(&self, i: usize) -> Vec3 {
        Vec3::new(self.x.0[i], self.y.0[i], self.z.0[i])
    }

    /// Sets lane `i` to `v`.
    #[inline(always)]
    pub fn set_lane(&mut self, i: usize, v: Vec3) {
        self.x.0[i] = v.x;
        self.y.0[i] = v.y;
        self.z.0[i] = v.z;
    }

    /// `a·b` per lane, summed as `Vec3::dot` does: `(x·x' + y·y') + z·z'`.
    #[inline(always)]
    #[must_use]
    pub fn dot(self, o: Self) -> Lanes {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// `if mask { a } else { b }`, lane by lane.
    #[inline(always)]
    #[must_use]
    pub fn select(mask: LaneMask, a: Self, b: Self) -> Self {
        Self {
            x: Lanes::select(mask, a.x, b.x),
            y: Lanes::select(mask, a.y, b.y),
            z: Lanes::select(mask, a.z, b.z),
        }
    }
}

impl Add for Vec3Lanes {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl Sub for Vec3Lanes {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

/// Sixteen [`SurfacePoint`](crate::SurfacePoint)s, structure of arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceLanes {
    /// World-space positions (used by point lights).
    pub position: Vec3Lanes,
    /// Unit normals N (or zero), as `SurfacePoint::normal`.
    pub normal: Vec3Lanes,
    /// Unit directions V towards the viewer, as `SurfacePoint::to_viewer`.
    pub to_viewer: Vec3Lanes,
}

/// `xᵉ` by squaring in f64, lanes flushed to 0 as soon as they fall below
/// [`FLUSH_THRESHOLD`]: the scalar `SpecularPower::Integer` path's products
/// in its order, so bit for bit the same result.
#[inline(always)]
pub(crate) fn pow_integer(x: Lanes, mut e: u32) -> Lanes {
    let threshold = f64::from(FLUSH_THRESHOLD);
    let mut base = [0.0f64; LANES];
    for (b, x) in base.iter_mut().zip(x.0) {
        // Lanes outside (0, 1) are replaced by the policy afterwards.
        *b = if x > 0.0 && x < 1.0 {
            f64::from(x)
        } else {
            0.5
        };
    }
    let mut acc = [1.0f64; LANES];
    loop {
        if e & 1 == 1 {
            for (a, b) in acc.iter_mut().zip(base) {
                let p = *a * b;
                *a = if p < threshold { 0.0 } else { p };
            }
        }
        e >>= 1;
        if e == 0 {
            break;
        }
        for b in &mut base {
            let s = if *b < threshold { 0.0 } else { *b };
            *b = s * s;
        }
    }
    let mut r = [0.0f32; LANES];
    for ((r, a), x) in r.iter_mut().zip(acc).zip(x.0) {
        #[expect(clippy::cast_possible_truncation, reason = "acc ∈ [0, 1]")]
        let a = a as f32;
        // The policy: x ≥ 1 → 1, x ≤ 0 or NaN → 0.
        *r = if x >= 1.0 {
            1.0
        } else if x > 0.0 {
            a
        } else {
            0.0
        };
    }
    Lanes(r)
}

/// A cosine below which the power is flushed to 0 for certain:
/// `2^(−32/n)·(1 − 10⁻⁴)` for n ≥ 1 (`xⁿ < 2⁻³²·(1 − 10⁻⁴)ⁿ` there, below
/// the threshold by more than any option's error), else 0 (no skipping);
/// 0 for Schlick's rational lobe, which is not a power.
#[inline(always)]
pub(crate) fn power_floor(power: Power<f32>) -> f32 {
    let n = match power {
        Power::Powf(n) | Power::Fast(n) => n,
        #[expect(clippy::cast_precision_loss, reason = "a bound, rounded down below")]
        Power::Integer(e) => e as f32,
        Power::Schlick(_) => return 0.0,
    };
    if n >= 1.0 {
        crate::vector::exp2_scalar(-32.0 / n) * (1.0 - 1e-4)
    } else {
        0.0
    }
}

/// [`specular_power`](crate::specular_power) in every lane.
///
/// Policy, as the scalar function: `x ≤ 0` (and NaN) gives 0, `x ≥ 1`
/// gives exactly 1, `n < 0` (and NaN) counts as 0, results below
/// [`FLUSH_THRESHOLD`] are 0. `Integer`, `Fast` and `Schlick` equal the
/// scalar function bit for bit in every lane. `Powf` has no vector form in
/// any libm; the lanes use
///
/// ```text
/// xⁿ = 2^(n·log₂ x),  x = 2ᵉ·m, m ∈ [√½, √2),  t = (m − 1)/(m + 1)
/// log₂ m = (2/ln 2)·(t + t³/3 + t⁵/5 + t⁷/7 + t⁹/9)        |t| ≤ 0.1716
/// 2ʸ = 2ᵏ·Σ₀⁷ (f·ln 2)ʲ/j!,   k = ⌈y − ½⌉, f = y − k ∈ (−½, ½]
/// ```
///
/// Error against the exact `xⁿ` (x in (0, 1), n in [0, 10⁴]), as the tests
/// check it against f64, with `y = n·log₂ x` (|y| ≤ 32 where the result is
/// not flushed) and ε = 2⁻²³:
///
/// ```text
/// |p − xⁿ| ≤ xⁿ·(4 + 2·|y|)·ε
/// ```
///
/// The `|y|` term is the rounding of `n·log₂ x` (a relative error δ of y
/// is a relative error `ln 2·|y|·δ` of the result), inherent to any f32
/// evaluation through logarithms. In absolute terms `xⁿ·|y| = 2ʸ·|y| ≤
/// 1/(e·ln 2) < 0.54`, so the result is within 1.1ε + 4ε·xⁿ of the exact
/// value: at most 5.1 f32 ULP of 1, far below an 8-bit step (2¹⁵ times
/// smaller), and inside the `(1 + n)·8ε` term that `shade`'s f32 bound
/// already allows for its cosine.
#[inline(always)]
#[must_use]
pub fn specular_power_lanes(x: Lanes, n: f32, power: crate::SpecularPower) -> Lanes {
    crate::vector::power_lanes(&x, Power::new(n, power))
}

/// [`shade`](crate::shade) at sixteen surface points at once: the unclamped
/// Phong (or Blinn) intensity of every active lane, zero in the others.
///
/// ```text
/// I = ke + ka·Ia + Σᵢ Ilᵢ · ( kd·max(0, Lᵢ·N) + ks·sᵢ ),  per lane
/// ```
///
/// The same equation, options and policy as `shade` (see it for the
/// details): `illum 0` gives `kd`; `illum 1` and `ks = 0` do no specular
/// work; only lights with `L·N > 0` contribute; a light with no direction
/// (a point light at the point, a zero `to_light`) contributes nothing; a
/// zero normal gives `ke + ka·Ia`; no NaN for any finite input.
///
/// Accuracy: every lane equals `shade` of the same point bit for bit,
/// except with `SpecularPower::Powf`, where each specular power carries the
/// bound of [`specular_power_lanes`] instead of `powf`'s: per channel
///
/// ```text
/// |I_lanes − I_shade| ≤ Σᵢ |ks·Ilᵢ|·(1.1ε + 6ε·sᵢ)  + 2 ULP of |I|   (ε = 2⁻²³)
/// ```
///
/// (the power's error plus the scalar `powf`'s own ≤ 2 ULP, and the
/// rounding of the sum they enter). `shade`'s documented bound against the
/// f64 reference holds for the lanes as well.
///
/// ```
/// use glam::Vec3;
/// use phong_lighting::{
///     LaneMask, Light, Material, ShadeOptions, SpecularPower, SurfaceLanes, SurfacePoint,
///     Vec3Lanes, shade, shade_lanes,
/// };
///
/// let m = Material { ks: Vec3::splat(0.5), shininess: 10.0, ..Material::default() };
/// let lights = [Light::Point { position: Vec3::new(1.0, 2.0, 3.0), intensity: Vec3::ONE }];
/// let options = ShadeOptions { power: SpecularPower::Integer, ..ShadeOptions::default() };
/// let points = SurfaceLanes {
///     position: Vec3Lanes::splat(Vec3::ZERO),
///     normal: Vec3Lanes::splat(Vec3::Z),
///     to_viewer: Vec3Lanes::splat(Vec3::new(0.0, 0.6, 0.8)),
/// };
/// let i = shade_lanes(&m, Vec3::splat(0.2), &lights, &points, LaneMask::first(3), &options);
/// let p = SurfacePoint { position: Vec3::ZERO, normal: Vec3::Z, to_viewer: Vec3::new(0.0, 0.6, 0.8) };
/// assert_eq!(i.lane(0), shade(&m, Vec3::splat(0.2), &lights, &p, &options));
/// assert_eq!(i.lane(3), Vec3::ZERO); // masked off
/// ```
#[inline(always)]
#[must_use]
pub fn shade_lanes(
    material: &Material,
    ambient: Vec3,
    lights: &[Light],
    points: &SurfaceLanes,
    active: LaneMask,
    options: &ShadeOptions,
) -> Vec3Lanes {
    crate::vector::shade_lanes_with(
        pulp::Scalar::new(),
        material,
        ambient,
        lights,
        points,
        active,
        options,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{SpecularPower, specular_power};

    /// Every cosine below the skipping floor is flushed by every option it
    /// applies to (scalar and lanes), and the floor is close to the first
    /// cosine that is not (so the skip is worth it).
    #[test]
    fn below_the_floor_every_power_is_zero() {
        for option in [
            SpecularPower::Powf,
            SpecularPower::Integer,
            SpecularPower::Fast,
        ] {
            for n in [1.0f32, 2.0, 5.0, 16.0, 76.8, 500.0, 2000.0, 1e4] {
                let floor = power_floor(Power::new(n, option));
                assert!(
                    floor > 0.0 && floor < 1.0,
                    "{option:?} n {n}: floor {floor}"
                );
                // The largest floats below the floor, and a sweep down to 0.
                let mut x = floor;
                for k in 0..2000 {
                    x = if k < 1000 {
                        f32::from_bits(x.to_bits() - 1)
                    } else {
                        x * 0.99
                    };
                    assert_eq!(specular_power(x, n, option), 0.0, "{option:?} n {n} x {x}");
                    let lanes = specular_power_lanes(Lanes::splat(x), n, option);
                    assert_eq!(lanes.0[0], 0.0, "lanes {option:?} n {n} x {x}");
                }
                // Just above 2^(−32/n) the power is not flushed.
                let above = floor / (1.0 - 1e-4) * (1.0 + 1e-4);
                if above < 1.0 {
                    assert!(
                        specular_power(above, n, option) > 0.0,
                        "{option:?} n {n}: {above} is above the flush"
                    );
                }
            }
        }
        assert_eq!(
            power_floor(Power::new(0.5, SpecularPower::Powf)),
            0.0,
            "n < 1: no floor"
        );
        assert_eq!(
            power_floor(Power::new(50.0, SpecularPower::Schlick)),
            0.0,
            "Schlick is not flushed by a floor"
        );
    }
}
