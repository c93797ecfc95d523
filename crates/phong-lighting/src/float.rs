//! The scalar and vector shim: what the shared bodies of `power.rs` and
//! `shade.rs` need from `f32`/`f64` and `Vec3`/`DVec3`, with `sqrt` and `powf`
//! from `std` or from the `libm` crate, so that each body is written once for
//! both precisions.

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("phong-lighting needs the `std` feature (default) or the `libm` feature");

use core::ops::{Add, AddAssign, Div, Mul, Sub};

/// The scalar type of the shared bodies (`f32` or `f64`).
///
/// The constants are computed in the type's own precision, as the
/// `macro_rules!` bodies they replace computed them (`2/ln 2` rounded in
/// f32 is not `2/ln 2` rounded in f64 and then to f32), so the results are
/// bit for bit those of the former per-type code.
pub(crate) trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
{
    /// Stored mantissa bits (23 or 52).
    const MANT: u32;
    /// Exponent bias (127 or 1023).
    const BIAS: i32;
    /// `(1 << MANT) − 1`: the mantissa field.
    const MANT_MASK: u64;
    /// `2^(MANT + 2)`: lifts every subnormal into the normal range.
    const LIFT: Self;
    /// Smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// `√2` rounded to the type.
    const SQRT_2: Self;
    /// `ln 2` rounded to the type.
    const LN_2: Self;
    /// The crate's `FLUSH_THRESHOLD` (2⁻³²) in this type.
    const FLUSH_THRESHOLD: Self;
    /// `2/ln 2`, `C1/3`, `C1/5`, `C1/7` in the type: the `log₂` series.
    const LOG2_SERIES: [Self; 4];
    /// `1/2!, 1/3!, …, 1/7!` in the type: the `exp₂` polynomial.
    const EXP2_SERIES: [Self; 6];

    /// A literal, rounded to the type (exact for every literal the shared
    /// bodies use, and folded at compile time).
    fn lit(x: f64) -> Self;
    /// `√x` (correctly rounded, IEEE 754).
    fn sqrt_(self) -> Self;
    /// `selfⁿ` from the platform's `powf`/`pow` (glibc and `libm`: below 1 ULP).
    fn pow_(self, n: Self) -> Self;
    /// The smaller of two numbers (`f32::min`: a NaN operand is ignored).
    fn min_(self, other: Self) -> Self;
    /// The bits of the number, zero-extended to 64.
    fn to_bits64(self) -> u64;
    /// The number with the given bits (the low 32 for `f32`).
    fn from_bits64(b: u64) -> Self;
    /// Widen to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Round from `f64` to nearest (`as`).
    fn from_f64(x: f64) -> Self;
    /// `i32` to the type (`as`: exact for |k| < 2²⁴).
    fn from_i32(k: i32) -> Self;
    /// `u32` to the type (`as`: rounded to nearest).
    fn from_u32(k: u32) -> Self;
    /// Towards zero to `i32` (`as`: saturating, NaN → 0).
    fn to_i32(self) -> i32;
    /// Towards zero to `u32` (`as`: saturating, NaN → 0).
    fn to_u32(self) -> u32;
}

/// The vector type of the shared bodies (`Vec3` or `DVec3`): the glam
/// operations `shade` uses, forwarded to glam's inherent methods.
pub(crate) trait Vector:
    Copy
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<Self::S, Output = Self>
    + AddAssign
{
    /// The scalar type.
    type S: Real;
    /// `(0, 0, 0)`.
    const ZERO: Self;
    /// `(1, 1, 1)`.
    const ONE: Self;
    /// Dot product.
    fn dot(self, other: Self) -> Self::S;
    /// `phong_math::normalize` of this precision.
    fn normalize(self) -> Option<Self>;
    /// Each NaN component replaced by 0 (glam's `select` on `cmpeq`).
    fn nan_to_zero(self) -> Self;
    /// Each component clamped to `[lo, hi]` (glam's `clamp`).
    fn clamp(self, lo: Self, hi: Self) -> Self;
}

/// `Real` for one float type; `$sqrt` and `$pow` from `std` or `libm`.
macro_rules! impl_real {
    ($t:ident, $mant:literal, $bias:literal, $sqrt:path, $pow:path) => {
        impl Real for $t {
            const MANT: u32 = $mant;
            const BIAS: i32 = $bias;
            const MANT_MASK: u64 = (1 << $mant) - 1;
            const LIFT: Self = (1u64 << ($mant + 2)) as $t;
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;
            const SQRT_2: Self = core::$t::consts::SQRT_2;
            const LN_2: Self = core::$t::consts::LN_2;
            const FLUSH_THRESHOLD: Self = 1.0 / 4_294_967_296.0;
            const LOG2_SERIES: [Self; 4] = {
                let c1 = 2.0 / core::$t::consts::LN_2;
                [c1, c1 / 3.0, c1 / 5.0, c1 / 7.0]
            };
            const EXP2_SERIES: [Self; 6] = [
                1.0 / 2.0,
                1.0 / 6.0,
                1.0 / 24.0,
                1.0 / 120.0,
                1.0 / 720.0,
                1.0 / 5040.0,
            ];

            #[inline(always)]
            fn lit(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn sqrt_(self) -> Self {
                $sqrt(self)
            }
            #[inline(always)]
            fn pow_(self, n: Self) -> Self {
                $pow(self, n)
            }
            #[inline(always)]
            fn min_(self, other: Self) -> Self {
                self.min(other)
            }
            #[inline(always)]
            fn to_bits64(self) -> u64 {
                u64::from(self.to_bits())
            }
            #[inline(always)]
            #[allow(
                clippy::cast_possible_truncation,
                reason = "the low bits of the type's width"
            )]
            fn from_bits64(b: u64) -> Self {
                $t::from_bits(b as _)
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline(always)]
            #[allow(clippy::cast_possible_truncation, reason = "rounding is the point")]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            #[allow(clippy::cast_precision_loss, reason = "as documented")]
            fn from_i32(k: i32) -> Self {
                k as $t
            }
            #[inline(always)]
            #[allow(clippy::cast_precision_loss, reason = "as documented")]
            fn from_u32(k: u32) -> Self {
                k as $t
            }
            #[inline(always)]
            #[allow(clippy::cast_possible_truncation, reason = "as documented")]
            fn to_i32(self) -> i32 {
                self as i32
            }
            #[inline(always)]
            #[allow(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "as documented"
            )]
            fn to_u32(self) -> u32 {
                self as u32
            }
        }
    };
}

#[cfg(feature = "std")]
impl_real!(f32, 23, 127, f32::sqrt, f32::powf);
#[cfg(feature = "std")]
impl_real!(f64, 52, 1023, f64::sqrt, f64::powf);
#[cfg(all(not(feature = "std"), feature = "libm"))]
impl_real!(f32, 23, 127, libm::sqrtf, libm::powf);
#[cfg(all(not(feature = "std"), feature = "libm"))]
impl_real!(f64, 52, 1023, libm::sqrt, libm::pow);

/// `Vector` for one glam vector type and its `normalize`.
macro_rules! impl_vector {
    ($V:ident, $t:ident, $normalize:path) => {
        impl Vector for glam::$V {
            type S = $t;
            const ZERO: Self = glam::$V::ZERO;
            const ONE: Self = glam::$V::ONE;
            #[inline(always)]
            fn dot(self, other: Self) -> $t {
                glam::$V::dot(self, other)
            }
            #[inline(always)]
            fn normalize(self) -> Option<Self> {
                $normalize(self)
            }
            #[inline(always)]
            fn nan_to_zero(self) -> Self {
                glam::$V::select(self.cmpeq(self), self, glam::$V::ZERO)
            }
            #[inline(always)]
            fn clamp(self, lo: Self, hi: Self) -> Self {
                glam::$V::clamp(self, lo, hi)
            }
        }
    };
}

impl_vector!(Vec3, f32, phong_math::normalize);
impl_vector!(DVec3, f64, phong_math::f64::normalize);
