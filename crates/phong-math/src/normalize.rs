//! `normalize`: a unit vector at any finite scale.

use crate::real::{Real, Vector};

/// The body of `normalize` for both precisions.
#[inline(always)]
pub(crate) fn normalize<V: Vector>(v: V) -> Option<V> {
    // Below MIN_L2 the smaller squares may have lost bits to underflow.
    let min_l2 = V::S::MIN_POSITIVE / V::S::EPSILON;
    let l2 = v.dot(v);
    if min_l2 <= l2 && l2 <= V::S::MAX {
        // Every output of this function has |n·n − 1| ≤ 6ε (4.5 half-ulps
        // per component, squared, plus the dot's own 3): idempotent.
        if (l2 - V::S::ONE).abs() <= V::S::lit(6.0) * V::S::EPSILON {
            return Some(v);
        }
        // One division and three products: ≤ 2ε still (tested), and
        // about twice as fast as three divisions.
        return Some(v * (V::S::ONE / l2.sqrt()));
    }
    normalize_rescaled(v)
}

#[cold]
fn normalize_rescaled<V: Vector>(v: V) -> Option<V> {
    if !v.is_finite() {
        return None;
    }
    let [x, y, z] = v.to_array();
    let m = x.abs().max(y.abs()).max(z.abs());
    if m == V::S::ZERO {
        return None;
    }
    let k = -m.exponent();
    let w = v * V::S::exp2i(k / 2) * V::S::exp2i(k - k / 2);
    Some(w / w.dot(w).sqrt())
}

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
        /// random vectors from 10⁻³⁸ to `MAX`, and `f64` per component against
        /// a double-double reference from subnormal to 2¹⁰²⁰; the worst
        /// measured `f32` error is 1.2ε (`docs/math-accuracy-and-speed.md`).
        #[inline]
        pub fn normalize(v: $V) -> Option<$V> {
            $crate::normalize::normalize(v)
        }
    };
}
pub(crate) use impl_normalize;
