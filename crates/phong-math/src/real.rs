//! The scalar shim: the few `f32`/`f64` functions the crate needs, taken from
//! `std` when the `std` feature is on and from `libm` otherwise, so that every
//! other file is written once for both precisions.

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("phong-math needs the `std` feature (default) or the `libm` feature");

use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// The scalar type of the shared bodies (`f32` or `f64`): arithmetic, the
/// few constants they need, the functions taken from `std` or `libm`, and
/// exact bit-level helpers written once over the type's layout.
pub(crate) trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Zero.
    const ZERO: Self;
    /// One.
    const ONE: Self;
    /// Machine epsilon (2⁻²³ or 2⁻⁵²).
    const EPSILON: Self;
    /// Smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// Largest finite number.
    const MAX: Self;
    /// π rounded to the type.
    const PI: Self;
    /// A quiet NaN.
    const NAN: Self;
    /// Stored mantissa bits (23 or 52).
    const MANT: u32;
    /// Exponent bits (8 or 11).
    const EBITS: u32;
    /// Exponent bias (127 or 1023).
    const BIAS: i32;
    /// A power of two that lifts every subnormal into the normal range.
    const LIFT: i32;

    /// A literal, rounded to the type (exact for every literal the shared
    /// bodies use, and folded at compile time).
    fn lit(x: f64) -> Self;
    /// Square root, correctly rounded (IEEE 754).
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// Fused multiply-add `self·a + b` with a single rounding (only used,
    /// and only compiled, when the target has a hardware FMA).
    #[cfg(target_feature = "fma")]
    fn fma(self, a: Self, b: Self) -> Self;
    /// Neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// The larger of two numbers (IEEE `maxNum`: a NaN operand is ignored).
    fn max(self, other: Self) -> Self;
    /// The bits of the number, zero-extended to 64.
    fn to_bits64(self) -> u64;
    /// The number with the given bits (the low `1 + EBITS + MANT` of `b`).
    fn from_bits64(b: u64) -> Self;
    /// Widen to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Round from `f64` to nearest.
    fn from_f64(x: f64) -> Self;

    /// Absolute value (bit operation, exact).
    #[inline(always)]
    fn abs(self) -> Self {
        Self::from_bits64(self.to_bits64() & !(1u64 << (Self::MANT + Self::EBITS)))
    }

    /// `2^k` for `k` in the normal exponent range of the type.
    #[inline(always)]
    fn exp2i(k: i32) -> Self {
        debug_assert!(
            k > -Self::BIAS && k <= Self::BIAS,
            "exp2i exponent out of range"
        );
        Self::from_bits64(((k + Self::BIAS) as u64) << Self::MANT)
    }

    /// Unbiased binary exponent `e` with `2^e ≤ |self| < 2^(e+1)`, for finite
    /// non-zero `self` (subnormals included).
    #[inline]
    fn exponent(self) -> i32 {
        let biased = ((self.to_bits64() >> Self::MANT) & ((1u64 << Self::EBITS) - 1)) as i32;
        if biased == 0 {
            // Subnormal: lift into the normal range first (exact).
            (self * Self::exp2i(Self::LIFT)).exponent() - Self::LIFT
        } else {
            biased - Self::BIAS
        }
    }

    /// `self · 2^k`, exact unless the result overflows or becomes subnormal.
    #[inline]
    fn ldexp(self, k: i32) -> Self {
        // Split the factor so that every partial factor is a normal power
        // of two; each multiplication is then exact unless the value itself
        // leaves the normal range.
        let step = Self::BIAS - 1;
        let mut x = self;
        let mut k = k;
        while k > step {
            x = x * Self::exp2i(step);
            k -= step;
        }
        while k < -step {
            x = x * Self::exp2i(-step);
            k += step;
        }
        x * Self::exp2i(k)
    }
}

/// A glam vector that can be widened to `DVec3` and rounded back.
pub(crate) trait Wide: Copy {
    /// Products of two widened components are exact (true for `f32`).
    const EXACT_PRODUCTS: bool;
    /// Widen to `DVec3` (exact).
    fn wide(self) -> glam::DVec3;
    /// Round each component of `w` to nearest.
    fn narrow(w: glam::DVec3) -> Self;
}

/// The vector type of the shared bodies (`Vec3` or `DVec3`): the glam
/// operations they use, forwarded to glam's inherent methods.
pub(crate) trait Vector:
    Wide
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Self::S, Output = Self>
    + Div<Self::S, Output = Self>
    + Neg<Output = Self>
    + AddAssign
{
    /// The scalar type.
    type S: Real;
    /// `(0, 0, 0)`.
    const ZERO: Self;
    /// `(1, 0, 0)`.
    const X: Self;
    /// `(0, 1, 0)`.
    const Y: Self;
    /// `(0, 0, 1)`.
    const Z: Self;
    /// The components `[x, y, z]`.
    fn to_array(self) -> [Self::S; 3];
    /// Dot product.
    fn dot(self, other: Self) -> Self::S;
    /// Euclidean length (glam's, no rescaling).
    fn length(self) -> Self::S;
    /// Component-wise absolute value.
    fn abs(self) -> Self;
    /// Every component finite.
    fn is_finite(self) -> bool;
}

impl Wide for glam::Vec3 {
    const EXACT_PRODUCTS: bool = true;
    #[inline(always)]
    fn wide(self) -> glam::DVec3 {
        self.as_dvec3()
    }
    #[inline(always)]
    fn narrow(w: glam::DVec3) -> Self {
        w.as_vec3()
    }
}

impl Wide for glam::DVec3 {
    const EXACT_PRODUCTS: bool = false;
    #[inline(always)]
    fn wide(self) -> glam::DVec3 {
        self
    }
    #[inline(always)]
    fn narrow(w: glam::DVec3) -> Self {
        w
    }
}

macro_rules! impl_vector {
    ($V:ident, $F:ident) => {
        impl Vector for glam::$V {
            type S = $F;
            const ZERO: Self = glam::$V::ZERO;
            const X: Self = glam::$V::X;
            const Y: Self = glam::$V::Y;
            const Z: Self = glam::$V::Z;
            #[inline(always)]
            fn to_array(self) -> [$F; 3] {
                glam::$V::to_array(&self)
            }
            #[inline(always)]
            fn dot(self, other: Self) -> $F {
                glam::$V::dot(self, other)
            }
            #[inline(always)]
            fn length(self) -> $F {
                glam::$V::length(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                glam::$V::abs(self)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                glam::$V::is_finite(self)
            }
        }
    };
}

impl_vector!(Vec3, f32);
impl_vector!(DVec3, f64);

/// Methods of [`Real`] on `Self`: `fn name(self, args) = method | function`
/// calls the `std` method `method` of `$F` with the `std` feature, and the
/// `libm` function `function` of `$F` without it.
macro_rules! std_or_libm {
    ($F:ident: $(
        $(#[$attr:meta])*
        fn $name:ident(self $(, $arg:ident)*) = $method:ident | $libm:ident;
    )*) => {
        $(
            $(#[$attr])*
            #[inline(always)]
            fn $name(self $(, $arg: Self)*) -> Self {
                #[cfg(feature = "std")]
                return std::primitive::$F::$method(self $(, $arg)*);
                #[cfg(not(feature = "std"))]
                return libm::Libm::<$F>::$libm(self $(, $arg)*);
            }
        )*
    };
}

macro_rules! impl_real {
    ($F:ident, $bits:ident, lift = $lift:expr) => {
        impl Real for $F {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const EPSILON: Self = $F::EPSILON;
            const MIN_POSITIVE: Self = $F::MIN_POSITIVE;
            const MAX: Self = $F::MAX;
            const PI: Self = core::$F::consts::PI;
            const NAN: Self = $F::NAN;
            // The layout of the IEEE 754 type: the leading bit is not stored,
            // and the exponent field is what the sign and mantissa leave.
            const MANT: u32 = $F::MANTISSA_DIGITS - 1;
            const EBITS: u32 = $bits::BITS - 1 - Self::MANT;
            const BIAS: i32 = $F::MAX_EXP - 1;
            const LIFT: i32 = $lift;
            #[inline(always)]
            fn lit(x: f64) -> Self {
                x as $F
            }
            std_or_libm! {
                $F:
                fn sqrt(self) = sqrt | sqrt;
                fn sin(self) = sin | sin;
                fn cos(self) = cos | cos;
                fn atan2(self, x) = atan2 | atan2;
                #[cfg(target_feature = "fma")]
                fn fma(self, a, b) = mul_add | fma;
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $F::is_finite(self)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                $F::max(self, other)
            }
            #[inline(always)]
            fn to_bits64(self) -> u64 {
                u64::from($F::to_bits(self))
            }
            #[inline(always)]
            fn from_bits64(b: u64) -> Self {
                $F::from_bits(b as $bits)
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self.into()
            }
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $F
            }
        }
    };
}

impl_real!(f32, u32, lift = 64);
impl_real!(f64, u64, lift = 128);

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn layouts_are_ieee_binary32_and_binary64() {
        assert_eq!((f32::MANT, f32::EBITS, f32::BIAS), (23, 8, 127), "f32");
        assert_eq!((f64::MANT, f64::EBITS, f64::BIAS), (52, 11, 1023), "f64");
    }

    #[test]
    fn exponent_and_ldexp_cover_subnormals() {
        assert_eq!(Real::exponent(1.0f32), 0, "exponent of 1");
        assert_eq!(Real::exponent(1.5e-45f32), -149, "smallest f32 subnormal");
        assert_eq!(
            Real::exponent(f64::MIN_POSITIVE / 4.0),
            -1024,
            "f64 subnormal"
        );
        assert_eq!(Real::exponent(f32::MAX), 127, "largest f32");
        assert_eq!(Real::ldexp(1.0f32, -149), 1.5e-45f32, "ldexp to subnormal");
        assert_eq!(
            Real::ldexp(1.0f64, 1023),
            2f64.powi(1023),
            "ldexp to the top"
        );
        assert_eq!(
            Real::ldexp(f64::MAX, -2200),
            0.0,
            "ldexp underflows to zero"
        );
        assert_eq!(Real::abs(-0.0f32).to_bits(), 0, "abs clears the sign");
        // Factors beyond one normal power of two: split into several steps.
        let tiny = f64::MIN_POSITIVE * f64::EPSILON; // 2⁻¹⁰⁷⁴
        assert_eq!(Real::ldexp(tiny, 2000), 2f64.powi(926), "up by 2000");
        assert_eq!(Real::ldexp(3.0 * tiny, 3000), f64::INFINITY, "overflows");
        assert_eq!(
            Real::ldexp(2f64.powi(1000), -2000),
            2f64.powi(-500) * 2f64.powi(-500),
            "down by 2000"
        );
        assert_eq!(
            Real::ldexp(1.5e-45f32, 250),
            2f32.powi(101),
            "f32 up by 250"
        );
        assert_eq!(
            Real::ldexp(3.0f32, -140),
            3.0 * 2f32.powi(-70) * 2f32.powi(-70),
            "f32 to a subnormal"
        );
    }
}
