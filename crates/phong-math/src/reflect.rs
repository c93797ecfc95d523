//! `reflect`: the lecture's mirror direction R.

use crate::real::{Real, Vector};

/// The body of `reflect` for both precisions.
#[inline(always)]
pub(crate) fn reflect<V: Vector>(to_light: V, normal: V) -> V {
    let r = normal * (V::S::lit(2.0) * to_light.dot(normal)) - to_light;
    if r.is_finite() {
        r
    } else {
        reflect_huge(to_light, normal)
    }
}

/// `2(L·N)` overflowed for a huge finite `L`: evaluate at `L/4` (exact) and
/// scale back, so that the result is finite (or ±∞ where a component of R
/// itself exceeds `MAX`), never NaN.
#[cold]
fn reflect_huge<V: Vector>(to_light: V, normal: V) -> V {
    let two = V::S::lit(2.0);
    if !(to_light.is_finite() && normal.is_finite()) {
        return normal * (two * to_light.dot(normal)) - to_light;
    }
    let l = to_light * V::S::lit(0.25);
    (normal * (two * l.dot(normal)) - l) * V::S::lit(4.0)
}

macro_rules! impl_reflect {
    ($F:ident, $V:ident) => {
        /// Mirror direction of `to_light` about `normal` (the lecture's R).
        ///
        /// ```text
        /// R = 2(L·N)N − L
        /// ```
        ///
        /// Derivation: `L∥ = (L·N)N`, `L⊥ = L − L∥`, `R = L∥ − L⊥`. Both `L`
        /// and `R` point *away* from the surface. `normal` must be unit
        /// length (every normal this crate returns is); `to_light` may have
        /// any length and `|R| = |L|`, also for `|L|` near `MAX` (no NaN from
        /// an overflowing `2(L·N)`). For a zero `normal` the result is `−L`.
        ///
        /// glam's `Vec3::reflect(d, n) = d − 2(d·n)n` reflects an *incident*
        /// direction `d` (pointing *into* the surface): `(-to_light).reflect(normal)`
        /// is `R`, while `to_light.reflect(normal)` is `−R`. Passing `L`
        /// where glam expects `d` is the classic sign error.
        ///
        /// # Error bound
        ///
        /// Each component within 3ε·|L| of the exact `2(L·N)N − L` for the
        /// given `N` (ε = `EPSILON`), up to `|L| = MAX`; `R·N = L·N` and
        /// `|R| = |L|` to the same tolerance plus `2η·|L|` for a normal with
        /// `|N|² = 1 + η` (a rounded unit normal has `|η|` up to about 2ε),
        /// checked by property tests.
        #[inline]
        pub fn reflect(to_light: $V, normal: $V) -> $V {
            $crate::reflect::reflect(to_light, normal)
        }
    };
}
pub(crate) use impl_reflect;
