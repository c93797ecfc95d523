//! The few `libm` functions the crate needs, from `std` or from the `libm` crate.

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("phong-lighting needs the `std` feature (default) or the `libm` feature");

/// Square root and power for one float type.
pub(crate) trait Real: Copy {
    /// `√x` (correctly rounded, IEEE 754).
    fn sqrt_(self) -> Self;
    /// `selfⁿ` from the platform's `powf`/`pow` (glibc and `libm`: below 1 ULP).
    fn pow_(self, n: Self) -> Self;
}

#[cfg(feature = "std")]
impl Real for f32 {
    #[inline(always)]
    fn sqrt_(self) -> Self {
        self.sqrt()
    }
    #[inline(always)]
    fn pow_(self, n: Self) -> Self {
        self.powf(n)
    }
}

#[cfg(feature = "std")]
impl Real for f64 {
    #[inline(always)]
    fn sqrt_(self) -> Self {
        self.sqrt()
    }
    #[inline(always)]
    fn pow_(self, n: Self) -> Self {
        self.powf(n)
    }
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
impl Real for f32 {
    #[inline(always)]
    fn sqrt_(self) -> Self {
        libm::sqrtf(self)
    }
    #[inline(always)]
    fn pow_(self, n: Self) -> Self {
        libm::powf(self, n)
    }
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
impl Real for f64 {
    #[inline(always)]
    fn sqrt_(self) -> Self {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn pow_(self, n: Self) -> Self {
        libm::pow(self, n)
    }
}
