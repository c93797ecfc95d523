//! `triangle_normal`: the unit normal of one triangle.

use crate::real::Wide;

/// The body of `triangle_normal` for both precisions.
#[inline(always)]
pub(crate) fn triangle_normal<V: Wide>(v0: V, v1: V, v2: V) -> Option<V> {
    crate::wide::triangle_normal([v0.wide(), v1.wide(), v2.wide()], V::EXACT_PRODUCTS)
        .map(V::narrow)
}

macro_rules! impl_triangle_normal {
    ($F:ident, $V:ident) => {
        /// Unit normal of the counter-clockwise triangle `(v0, v1, v2)`;
        /// `None` for zero area (collinear or coincident vertices) and for
        /// any non-finite coordinate.
        ///
        /// ```text
        /// N = (v1 − v0) × (v2 − v0),   n̂ = N / |N|
        /// ```
        ///
        /// Counter-clockwise as seen from the side `n̂` points to (OpenGL and
        /// Wavefront OBJ front faces, right-handed axes). The lecture writes
        /// `N = (V2 − V0) × (V1 − V0)`: the same normal for *clockwise*
        /// order, since `b × a = −(a × b)`.
        ///
        /// How it stays accurate (see `docs/math.md`):
        /// - the cross product is taken at the vertex opposite the longest
        ///   edge (the two shortest edges carry the least rounding);
        /// - `f32` input is widened to `f64`, where the edge differences and
        ///   their products are exact, and rounded once at the end;
        /// - each `f64` cross component is a compensated difference of exact
        ///   (Dekker) products, within 2 ulp, exactly antisymmetric, so reversing the
        ///   winding negates the result bit for bit;
        /// - edges are rescaled by powers of two (exact), so any scale from
        ///   the smallest subnormal to `MAX` works.
        ///
        /// The result depends only on the three edge vectors, so it is
        /// exactly translation-invariant whenever the translated coordinates
        /// are exact (always the case when `v + t` is representable in `f32`).
        ///
        /// # Error bound
        ///
        /// `f32`: each component within 1 ulp (of the component) of the exact
        /// normal of the given `f32` triangle, up to aspect ratios of 10⁸
        /// (tests: needles of aspect 10⁴ … 10⁸ and scales 2^±100 against an
        /// exact integer reference, scales 10⁻³⁰ … 10³⁰ against the `f64`
        /// result). `f64`: within 2ε per component (ε = 2⁻⁵²) whenever the
        /// edge differences are exact (tests: random integer triangles whose
        /// edge products need up to 82 bits, slivers up to about 1:10¹², at
        /// scales 2^±900, against an exact reference); otherwise the rounding
        /// of the edges adds about ε·(longest edge / height).
        #[inline]
        pub fn triangle_normal(v0: $V, v1: $V, v2: $V) -> Option<$V> {
            $crate::triangle_normal::triangle_normal(v0, v1, v2)
        }
    };
}
pub(crate) use impl_triangle_normal;
