//! `angle_between`: the angle between two directions, accurate near 0 and π.

use crate::real::{Real, Vector};

/// The body of `angle_between` for both precisions.
#[inline(always)]
pub(crate) fn angle_between<V: Vector>(a: V, b: V) -> V::S {
    if !(a.is_finite() && b.is_finite()) {
        return V::S::NAN;
    }
    match crate::wide::angle_between(a.wide(), b.wide(), V::EXACT_PRODUCTS) {
        Some(theta) => V::S::from_f64(theta),
        None => V::S::ZERO,
    }
}

macro_rules! impl_angle {
    ($F:ident, $V:ident) => {
        /// Angle in radians, in `[0, π]`, between two vectors of any finite
        /// length.
        ///
        /// ```text
        /// θ = atan2(|a × b|, a · b)
        /// ```
        ///
        /// `acos(â·b̂)` (glam's `angle_between`) loses everything near 0
        /// and π: its slope is infinite there, so one rounding of the dot
        /// product moves the angle by √ε (glam returns 0 for a 10⁻⁴ rad
        /// angle in `f32`). The `atan2` form is well-conditioned everywhere.
        /// `f32` input is evaluated in `f64` (its products are exact there);
        /// `f64` input uses a compensated cross product (exact Dekker products)
        /// and power-of-two rescaling.
        ///
        /// Returns 0 if either vector is zero and NaN if any component is
        /// not finite.
        ///
        /// # Error bound
        ///
        /// `f32`: within 1 ulp of the exact angle of the given vectors
        /// (tests: random pairs at angles from 10⁻⁶ to π − 10⁻⁶, compared
        /// with `f64`). `f64`: relative error ≤ 4ε (ε = 2⁻⁵²) for angles from
        /// 10⁻¹² to π − 10⁻¹² at any scale (tests against `atan2` of exactly
        /// constructed pairs).
        #[inline]
        pub fn angle_between(a: $V, b: $V) -> $F {
            $crate::angle::angle_between(a, b)
        }
    };
}
pub(crate) use impl_angle;
