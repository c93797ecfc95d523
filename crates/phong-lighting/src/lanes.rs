//! The lighting equation over [`LANES`] surface points at once.
//!
//! [`shade_lanes`] evaluates exactly the equation of [`shade`](crate::shade),
//! with every option and the same hard-case policy, for sixteen points held
//! as a structure of arrays ([`SurfaceLanes`]): one array per coordinate, so
//! each operation of the equation is one loop over sixteen lanes that the
//! compiler turns into vector instructions of whatever width the calling
//! function is compiled for (one 512-bit register with AVX-512, two with
//! AVX2, four with SSE2 or NEON). Every function here is
//! `#[inline(always)]` and branch-free per lane (lanes are selected, not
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
use phong_math::normalize;

use crate::float::Real;
use crate::power::Power;
use crate::{FLUSH_THRESHOLD, Illum, Light, Material, ShadeOptions, SpecularModel};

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
        let mut r = [0; LANES];
        for (i, r) in r.iter_mut().enumerate() {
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

/// `phong_math::normalize` of every lane: the same operations where `‖v‖²`
/// is in its fast range (`v` unchanged within 6ε of unit length, otherwise
/// `v·(1/√‖v‖²)`), the scalar function itself in the other active lanes.
/// The mask tells which lanes have a direction (`normalize` gave `Some`).
#[inline(always)]
fn normalize_lanes(v: Vec3Lanes, active: LaneMask) -> (Vec3Lanes, LaneMask) {
    const MIN_L2: f32 = f32::MIN_POSITIVE / f32::EPSILON;
    let l2 = v.dot(v);
    let fast = l2.test(|l2| (MIN_L2..=f32::MAX).contains(&l2));
    let near_unit = l2.test(|l2| (l2 - 1.0).abs() <= 6.0 * f32::EPSILON);
    let s = l2.map(|l2| 1.0 / Real::sqrt_(l2));
    let scaled = Vec3Lanes {
        x: v.x * s,
        y: v.y * s,
        z: v.z * s,
    };
    let mut out = Vec3Lanes::select(near_unit, v, scaled);
    let mut ok = fast;
    let slow = active.and_not(fast);
    if slow.any() {
        for i in 0..LANES {
            if slow.get(i)
                && let Some(u) = normalize(v.lane(i))
            {
                out.set_lane(i, u);
                ok.0[i] = u32::MAX;
            }
        }
    }
    (out, ok)
}

/// `x ≥ 1 → 1`, `x ≤ 0 or NaN → 0`, else `inner`: the policy shared by every option.
#[inline(always)]
fn power_policy(x: f32, inner: f32) -> f32 {
    if x >= 1.0 {
        1.0
    } else if x > 0.0 {
        inner
    } else {
        0.0
    }
}

/// Results below [`FLUSH_THRESHOLD`] become exactly 0.
#[inline(always)]
fn flush(p: f32) -> f32 {
    if p < FLUSH_THRESHOLD { 0.0 } else { p }
}

/// `(e, m)` with `x = 2ᵉ·m`, `m ∈ [√½, √2)`, for finite `x > 0` (subnormals
/// lifted first); any other input gives some finite pair.
#[inline(always)]
fn split_exponent(x: f32) -> (f32, f32) {
    const MANT_MASK: u32 = (1 << 23) - 1;
    const LIFT: f32 = 33_554_432.0; // 2²⁵: lifts subnormals into the normal range
    let small = x < f32::MIN_POSITIVE;
    let xl = if small { x * LIFT } else { x };
    let lifted: i32 = if small { 25 } else { 0 };
    let bits = xl.to_bits();
    #[expect(clippy::cast_possible_wrap, reason = "a 9-bit field")]
    let mut e = (bits >> 23) as i32 - 127 - lifted;
    let mut m = f32::from_bits((bits & MANT_MASK) | (127 << 23));
    let big = m > core::f32::consts::SQRT_2;
    m = if big { m * 0.5 } else { m };
    e += i32::from(big);
    #[expect(clippy::cast_precision_loss, reason = "|e| < 2⁸ is exact")]
    let e = e as f32;
    (e, m)
}

/// `2ʸ` for `y ∈ [−32, 0]` (other `y` are first replaced by 0):
/// `2ᵏ·2ᶠ`, `k = ⌈y − ½⌉`, `f ∈ (−½, ½]`, degree-7 Taylor polynomial of
/// `e^(f·ln 2)` (truncation ≤ 5.3e-9 relative). The operations of the
/// scalar `SpecularPower::Fast` path, in its order.
#[inline(always)]
fn exp2_poly(y: f32) -> f32 {
    // 2²³: adding it rounds a value in [0, 2²²] to an integer (ties to even).
    const MAGIC: f32 = 8_388_608.0;
    let y = if (-32.0..=0.0).contains(&y) { y } else { 0.0 };
    // The scalar path's k = (y − ½) as i32 (towards zero), without a
    // float-to-int conversion: u = −(y − ½) ∈ [½, 32.5] (negation is exact
    // and rounds symmetrically), k = −⌊u⌋, ⌊u⌋ from round-to-nearest.
    let u = -(y - 0.5);
    let r = (u + MAGIC) - MAGIC;
    let floor_u = if r > u { r - 1.0 } else { r };
    let k = -floor_u;
    let f = (y - k) * core::f32::consts::LN_2;
    const P2: f32 = 1.0 / 2.0;
    const P3: f32 = 1.0 / 6.0;
    const P4: f32 = 1.0 / 24.0;
    const P5: f32 = 1.0 / 120.0;
    const P6: f32 = 1.0 / 720.0;
    const P7: f32 = 1.0 / 5040.0;
    let p = 1.0 + f * (1.0 + f * (P2 + f * (P3 + f * (P4 + f * (P5 + f * (P6 + f * P7))))));
    // 2ᵏ from its exponent field k + 127 ∈ [94, 127], an exact small integer.
    let biased = (127.0 - floor_u) + MAGIC;
    let scale = f32::from_bits(biased.to_bits().wrapping_sub(MAGIC.to_bits()) << 23);
    p * scale
}

const C1: f32 = 2.0 / core::f32::consts::LN_2;
const C3: f32 = C1 / 3.0;
const C5: f32 = C1 / 5.0;
const C7: f32 = C1 / 7.0;
const C9: f32 = C1 / 9.0;

/// The scalar `SpecularPower::Fast` power, lane by lane, bit for bit.
#[inline(always)]
fn pow_fast(x: f32, n: f32) -> f32 {
    let (e, m) = split_exponent(x);
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    let series = t * (C1 + t2 * (C3 + t2 * (C5 + t2 * C7)));
    let y = n * (e + series);
    let r = exp2_poly(y);
    power_policy(x, if y >= -32.0 { r } else { 0.0 })
}

/// `xⁿ` for `SpecularPower::Powf` in lanes: `2^(n·log₂ x)`, with one more
/// term of the `log₂` series than `Fast` (truncation ≤ 2.4e-9 relative)
/// and the reference's flush of results below [`FLUSH_THRESHOLD`].
#[inline(always)]
fn pow_accurate(x: f32, n: f32) -> f32 {
    let (e, m) = split_exponent(x);
    // m − 1 is exact (Sterbenz), so t keeps full relative accuracy near x = 1.
    let t = (m - 1.0) / (m + 1.0);
    let t2 = t * t;
    let series = t * (C1 + t2 * (C3 + t2 * (C5 + t2 * (C7 + t2 * C9))));
    let y = n * (e + series);
    // 2ʸ < 2⁻³² = FLUSH_THRESHOLD exactly when y < −32 (also catches NaN).
    let r = if y >= -32.0 { flush(exp2_poly(y)) } else { 0.0 };
    power_policy(x, r)
}

/// `xᵉ` by squaring in f64, lanes flushed to 0 as soon as they fall below
/// [`FLUSH_THRESHOLD`]: the scalar `SpecularPower::Integer` path's products
/// in its order, so bit for bit the same result.
#[inline(always)]
fn pow_integer(x: Lanes, mut e: u32) -> Lanes {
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
        *r = power_policy(x, a);
    }
    Lanes(r)
}

/// A cosine below which the power is flushed to 0 for certain:
/// `2^(−32/n)·(1 − 10⁻⁴)` for n ≥ 1 (`xⁿ < 2⁻³²·(1 − 10⁻⁴)ⁿ` there, below
/// the threshold by more than any option's error), else 0 (no skipping);
/// 0 for Schlick's rational lobe, which is not a power.
#[inline(always)]
fn power_floor(power: Power<f32>) -> f32 {
    let n = match power {
        Power::Powf(n) | Power::Fast(n) => n,
        #[expect(clippy::cast_precision_loss, reason = "a bound, rounded down below")]
        Power::Integer(e) => e as f32,
        Power::Schlick(_) => return 0.0,
    };
    if n >= 1.0 {
        exp2_poly(-32.0 / n) * (1.0 - 1e-4)
    } else {
        0.0
    }
}

/// The power for one material, evaluated in every lane.
#[inline(always)]
fn eval_power(x: Lanes, power: Power<f32>) -> Lanes {
    match power {
        Power::Powf(n) => x.map(|x| pow_accurate(x, n)),
        Power::Integer(e) => pow_integer(x, e),
        Power::Fast(n) => x.map(|x| pow_fast(x, n)),
        Power::Schlick(n) => x.map(|x| power_policy(x, flush(x / (n * (1.0 - x) + x)))),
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
    eval_power(x, Power::new(n, power))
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
    let m = material;
    let specular = match m.illum {
        Illum::Color => {
            return Vec3Lanes::select(active, Vec3Lanes::splat(m.kd), Vec3Lanes::ZERO);
        }
        Illum::Diffuse => false,
        Illum::Specular => m.ks != Vec3::ZERO,
    };
    let base = m.ke + m.ka * ambient;
    let power = Power::new(m.shininess, options.power);
    let floor = power_floor(power);
    let half = options.specular == SpecularModel::HalfVector;
    let n = points.normal;
    let v = points.to_viewer;
    let n_dot_v = n.dot(v);
    let mut diffuse = Vec3Lanes::ZERO;
    let mut spec = Vec3Lanes::ZERO;
    for light in lights {
        let (l, has_direction, intensity) = match *light {
            Light::Point {
                position,
                intensity,
            } => {
                let (l, ok) = normalize_lanes(Vec3Lanes::splat(position) - points.position, active);
                (l, ok, intensity)
            }
            Light::Directional {
                to_light,
                intensity,
            } => match normalize(to_light) {
                Some(l) => (Vec3Lanes::splat(l), LaneMask::ALL, intensity),
                None => continue,
            },
        };
        let n_dot_l = n.dot(l);
        // Also excludes a NaN from a non-finite normal.
        let lit = has_direction.and(n_dot_l.test(|c| c > 0.0));
        // ≤ 1 for unit vectors up to rounding, as in `shade`.
        let c = n_dot_l.map(|c| if c < 1.0 { c } else { 1.0 });
        diffuse = accumulate(lit, diffuse, c, intensity);
        if specular {
            let cos = if half {
                let h = l + v;
                let h2 = h.dot(h);
                let s = (n_dot_l + n_dot_v) / h2.map(Real::sqrt_);
                Lanes::select(h2.test(|h2| h2 > f32::MIN_POSITIVE), s, Lanes::ZERO)
            } else {
                n_dot_l * 2.0 * n_dot_v - l.dot(v)
            };
            // Below `floor` every option but Schlick's flushes the power to
            // 0: skip the power when no lit lane reaches it (the shiny case).
            if lit.and(cos.test(|c| c >= floor)).any() {
                spec = accumulate(lit, spec, eval_power(cos, power), intensity);
            }
        }
    }
    let ch = |c: fn(Vec3) -> f32, d: Lanes, s: Lanes| {
        channel(c(base), c(m.kd), specular.then(|| (c(m.ks), s)), d, active)
    };
    Vec3Lanes {
        x: ch(|v| v.x, diffuse.x, spec.x),
        y: ch(|v| v.y, diffuse.y, spec.y),
        z: ch(|v| v.z, diffuse.z, spec.z),
    }
}

/// `acc + t·Il` in the lanes where the light is `lit`, `acc` elsewhere.
#[inline(always)]
fn accumulate(lit: LaneMask, acc: Vec3Lanes, t: Lanes, intensity: Vec3) -> Vec3Lanes {
    Vec3Lanes {
        x: Lanes::select(lit, acc.x + t * intensity.x, acc.x),
        y: Lanes::select(lit, acc.y + t * intensity.y, acc.y),
        z: Lanes::select(lit, acc.z + t * intensity.z, acc.z),
    }
}

/// One channel of the sum, `(base + kd·diffuse) + ks·specular` (the scalar
/// order), NaN → 0, inactive lanes 0.
#[inline(always)]
fn channel(base: f32, kd: f32, ks: Option<(f32, Lanes)>, d: Lanes, active: LaneMask) -> Lanes {
    let lit = Lanes::splat(base) + d * kd;
    let total = match ks {
        Some((ks, s)) => lit + s * ks,
        None => lit,
    };
    let finite = total.map(|c| if c.is_nan() { 0.0 } else { c });
    Lanes::select(active, finite, Lanes::ZERO)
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
