//! The scalar shim: the few `f32`/`f64` functions the crate needs, taken from
//! `std` when the `std` feature is on and from `libm` otherwise, so that every
//! other file is written once for both precisions.

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("phong-math needs the `std` feature (default) or the `libm` feature");

/// Scalar operations used by the shared (macro-instantiated) bodies.
pub(crate) trait Real: Copy {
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
    /// Absolute value (bit operation, exact).
    fn abs(self) -> Self;
    /// `2^k` for `k` in the normal exponent range of the type.
    fn exp2i(k: i32) -> Self;
    /// Unbiased binary exponent `e` with `2^e ≤ |self| < 2^(e+1)`, for finite
    /// non-zero `self` (subnormals included).
    fn exponent(self) -> i32;
    /// `self · 2^k`, exact unless the result overflows or becomes subnormal.
    fn ldexp(self, k: i32) -> Self;
    /// Widen to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Round from `f64` to nearest.
    fn from_f64(x: f64) -> Self;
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

macro_rules! impl_real {
    ($F:ident, $bits:ty, mant = $mant:expr, ebits = $ebits:expr, bias = $bias:expr,
     lift = $lift:expr, std = $std:ident, libm = [$sqrt:ident, $sin:ident, $cos:ident,
     $atan2:ident, $fma:ident]) => {
        impl Real for $F {
            #[inline(always)]
            fn sqrt(self) -> Self {
                #[cfg(feature = "std")]
                return $std::primitive::$F::sqrt(self);
                #[cfg(not(feature = "std"))]
                return libm::$sqrt(self);
            }
            #[inline(always)]
            fn sin(self) -> Self {
                #[cfg(feature = "std")]
                return $std::primitive::$F::sin(self);
                #[cfg(not(feature = "std"))]
                return libm::$sin(self);
            }
            #[inline(always)]
            fn cos(self) -> Self {
                #[cfg(feature = "std")]
                return $std::primitive::$F::cos(self);
                #[cfg(not(feature = "std"))]
                return libm::$cos(self);
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                #[cfg(feature = "std")]
                return $std::primitive::$F::atan2(self, x);
                #[cfg(not(feature = "std"))]
                return libm::$atan2(self, x);
            }
            #[cfg(target_feature = "fma")]
            #[inline(always)]
            fn fma(self, a: Self, b: Self) -> Self {
                #[cfg(feature = "std")]
                return $std::primitive::$F::mul_add(self, a, b);
                #[cfg(not(feature = "std"))]
                return libm::$fma(self, a, b);
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $F::from_bits(self.to_bits() & !((1 as $bits) << ($mant + $ebits)))
            }
            #[inline(always)]
            fn exp2i(k: i32) -> Self {
                debug_assert!(k > -$bias && k <= $bias, "exp2i exponent out of range");
                $F::from_bits(((k + $bias) as $bits) << $mant)
            }
            #[inline]
            fn exponent(self) -> i32 {
                let biased = ((self.to_bits() >> $mant) & (((1 as $bits) << $ebits) - 1)) as i32;
                if biased == 0 {
                    // Subnormal: lift into the normal range first (exact).
                    (self * Self::exp2i($lift)).exponent() - $lift
                } else {
                    biased - $bias
                }
            }
            #[inline]
            fn ldexp(self, k: i32) -> Self {
                // Split the factor so that every partial factor is a normal
                // power of two; each multiplication is then exact unless the
                // value itself leaves the normal range.
                let step = $bias - 1;
                let mut x = self;
                let mut k = k;
                while k > step {
                    x *= Self::exp2i(step);
                    k -= step;
                }
                while k < -step {
                    x *= Self::exp2i(-step);
                    k += step;
                }
                x * Self::exp2i(k)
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

impl_real!(
    f32,
    u32,
    mant = 23,
    ebits = 8,
    bias = 127,
    lift = 64,
    std = std,
    libm = [sqrtf, sinf, cosf, atan2f, fmaf]
);
impl_real!(
    f64,
    u64,
    mant = 52,
    ebits = 11,
    bias = 1023,
    lift = 128,
    std = std,
    libm = [sqrt, sin, cos, atan2, fma]
);

#[cfg(test)]
mod tests {
    use super::Real;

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
    }
}
