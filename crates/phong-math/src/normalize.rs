//! `normalize`: a unit vector at any finite scale.

macro_rules! impl_normalize {
    ($F:ident, $V:ident) => {
        /// The unit vector along `v`, at any finite scale; `None` for the zero
        /// vector and for any non-finite component.
        ///
        /// ```text
        /// n̂ = v / |v|,   |v| = √(x² + y² + z²)
        /// ```
        ///
        /// Fast path: `v / √(v·v)` whenever `v·v` is a normal, finite number.
        /// Otherwise `v` is first multiplied by the power of two that brings
        /// its largest component into `[1, 2)` (exact), so tiny and huge
        /// vectors normalise as accurately as unit ones. glam's
        /// `Vec3::normalize` returns NaN below `|v| ≈ 2.6·10⁻²³` and zero above
        /// `|v| ≈ 1.8·10¹⁹` (`f32`); `try_normalize` returns `None` there.
        ///
        /// Idempotent: a vector whose computed squared length is within 6ε of
        /// 1 is returned unchanged (every result of `normalize` is), so
        /// `normalize(normalize(v)) == normalize(v)` bit for bit and unit
        /// normals pass through untouched.
        ///
        /// # Error bound
        ///
        /// Each component is within 4ε of the exact `v/|v|` and the length
        /// is within 4ε of 1 (ε = `EPSILON`: 2⁻²³ for `f32`, 2⁻⁵² for `f64`;
        /// 2.25ε from the computation, up to 3.75ε for inputs returned
        /// unchanged). The tests check `f32` against the `f64` result for
        /// random vectors from 10⁻³⁸ to 10³⁸; the worst measured error is
        /// 1.2ε (`docs/math-accuracy-and-speed.md`).
        #[inline]
        pub fn normalize(v: $V) -> Option<$V> {
            // Below MIN_L2 the smaller squares may have lost bits to underflow.
            const MIN_L2: $F = $F::MIN_POSITIVE / $F::EPSILON;
            let l2 = v.dot(v);
            if (MIN_L2..=$F::MAX).contains(&l2) {
                // Every output of this function has |n·n − 1| ≤ 6ε (4.5 half-ulps
                // per component, squared, plus the dot's own 3): idempotent.
                if Real::abs(l2 - 1.0) <= 6.0 * $F::EPSILON {
                    return Some(v);
                }
                // One division and three products: ≤ 2ε still (tested), and
                // about twice as fast as three divisions.
                return Some(v * (1.0 / Real::sqrt(l2)));
            }
            normalize_rescaled(v)
        }

        #[cold]
        fn normalize_rescaled(v: $V) -> Option<$V> {
            if !v.is_finite() {
                return None;
            }
            let m = Real::abs(v.x).max(Real::abs(v.y)).max(Real::abs(v.z));
            if m == 0.0 {
                return None;
            }
            let k = -Real::exponent(m);
            let w = v * <$F as Real>::exp2i(k / 2) * <$F as Real>::exp2i(k - k / 2);
            Some(w / Real::sqrt(w.dot(w)))
        }
    };
}
pub(crate) use impl_normalize;
