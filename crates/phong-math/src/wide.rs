//! `f64` kernels shared by both precisions.
//!
//! The `f32` entry points of [`triangle_normal`](crate::triangle_normal),
//! [`vertex_normals`](crate::vertex_normals),
//! [`split_creases`](crate::split_creases) and
//! [`angle_between`](crate::angle_between) widen their input to `f64`, run
//! these kernels and round once at the end. For `f32` input that is enough to
//! make every intermediate exact or nearly so: an `f32` × `f32` product is
//! exact in `f64`, and squared `f32` magnitudes (10⁻⁹⁰ … 10⁷⁷) never leave the
//! `f64` range. For `f64` input the same kernels add power-of-two rescaling
//! (exact) and a compensated difference of products.

use glam::DVec3;

use crate::real::Real;

/// Vectors whose largest component lies in `[2^-450, 2^450]` can be
/// squared, crossed and dotted without overflow or loss to underflow.
const SAFE_MIN: f64 = 3.5e-136; // 2^-450 rounded up
const SAFE_MAX: f64 = 2.9e135; // 2^450 rounded down

/// `a·b` as an unevaluated sum `hi + lo`, exactly (Dekker's product; with
/// a single FMA when the target has one at compile time). Exact while
/// `|a|, |b| < 2⁹⁹⁶` and the low part does not underflow.
#[inline(always)]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    #[cfg(target_feature = "fma")]
    {
        (p, Real::fma(a, b, -p))
    }
    #[cfg(not(target_feature = "fma"))]
    {
        // Veltkamp's split into two 26-bit halves (2²⁷ + 1).
        #[inline(always)]
        fn split(x: f64) -> (f64, f64) {
            let c = 134_217_729.0 * x;
            let hi = c - (c - x);
            (hi, x - hi)
        }
        let ((ah, al), (bh, bl)) = (split(a), split(b));
        (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
    }
}

/// `a·b − c·d` within 2 ulp of the exact value, from exact products
/// (Ogita, Rump & Oishi's compensated dot product, two terms). The leading
/// difference is exact by Sterbenz's lemma exactly when there is
/// cancellation, and every operation is antisymmetric, so
/// `dop(a, b, c, d) == −dop(c, d, a, b)` bit for bit: a triangle and its
/// reverse get exactly opposite normals.
#[inline(always)]
pub(crate) fn dop(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let (p, pe) = two_product(a, b);
    let (w, we) = two_product(c, d);
    (p - w) + (pe - we)
}

/// `u × v`. With `exact_products` (inputs widened from `f32`, whose products
/// are exact in `f64`) the plain formula, which is then within ½ ulp per
/// component; otherwise [`dop`] per component (within 2 ulp). Both are
/// exactly antisymmetric: `cross(u, v) == −cross(v, u)`.
#[inline(always)]
pub(crate) fn cross(u: DVec3, v: DVec3, exact_products: bool) -> DVec3 {
    if exact_products {
        u.cross(v)
    } else {
        DVec3::new(
            dop(u.y, v.z, u.z, v.y),
            dop(u.z, v.x, u.x, v.z),
            dop(u.x, v.y, u.y, v.x),
        )
    }
}

/// Largest absolute component (plain comparisons: a NaN component may be
/// ignored, which the callers tolerate because NaN propagates through the
/// later arithmetic).
#[inline(always)]
pub(crate) fn max_abs(v: DVec3) -> f64 {
    let (x, y, z) = (Real::abs(v.x), Real::abs(v.y), Real::abs(v.z));
    let m = if x > y { x } else { y };
    if m > z { m } else { z }
}

/// `v · 2^k` for a finite non-zero `v` so that its largest component lies in
/// `[1, 2)`; returns `v` unchanged when it is already in the safe range.
#[inline(always)]
pub(crate) fn into_safe_range(v: DVec3) -> DVec3 {
    let m = max_abs(v);
    if (SAFE_MIN..=SAFE_MAX).contains(&m) || m == 0.0 || !m.is_finite() {
        return v;
    }
    rescale(v, m)
}

#[cold]
#[inline(never)]
fn rescale(v: DVec3, m: f64) -> DVec3 {
    let k = -Real::exponent(m);
    let (k1, k2) = (k / 2, k - k / 2);
    v * f64::exp2i(k1) * f64::exp2i(k2)
}

/// `|v|` without overflow or underflow in the squares (power-of-two
/// rescaling outside the safe range); within 1 ulp.
#[inline]
pub(crate) fn length(v: DVec3) -> f64 {
    let m = max_abs(v);
    if (SAFE_MIN..=SAFE_MAX).contains(&m) || m == 0.0 || !m.is_finite() {
        return Real::sqrt(v.dot(v));
    }
    let e = Real::exponent(m);
    let w = v * f64::exp2i(-e / 2) * f64::exp2i(-e + e / 2);
    Real::ldexp(Real::sqrt(w.dot(w)), e)
}

/// Unit vector along `v`, or `None` for a zero or non-finite `v`.
///
/// Direct `v/|v|` inside the safe range, power-of-two rescaling outside it.
/// Each component is within 2 ulp of `v/|v|`.
#[inline(always)]
pub(crate) fn normalize(v: DVec3) -> Option<DVec3> {
    let v = into_safe_range(v);
    let l2 = v.dot(v);
    if l2 > 0.0 && l2.is_finite() {
        Some(v / Real::sqrt(l2))
    } else {
        None
    }
}

/// A triangle, prepared: its edge vectors `e[i] = v[i+1] − v[i]` and the
/// index of the vertex opposite its longest edge.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edges {
    /// `e[i] = v[(i+1) % 3] − v[i]`, possibly all scaled by one power of two.
    pub(crate) e: [DVec3; 3],
    /// The vertex opposite the longest edge; the cross product is taken there.
    pub(crate) origin: usize,
}

impl Edges {
    /// Edges of `(v0, v1, v2)`; `None` if any coordinate is not finite.
    ///
    /// The edges are exact whenever the coordinate differences are (always
    /// for `f32` input widened to `f64`, and for translations that are exact),
    /// so the result is then exactly translation-invariant. If a difference
    /// overflows, all edges are computed from halved coordinates instead.
    #[inline(always)]
    pub(crate) fn new(v: [DVec3; 3], scale: f64) -> Option<Self> {
        if !(v[0].is_finite() && v[1].is_finite() && v[2].is_finite()) {
            return None;
        }
        let mut e = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
        if !(e[0].is_finite() && e[1].is_finite() && e[2].is_finite()) {
            let h = [v[0] * 0.5, v[1] * 0.5, v[2] * 0.5];
            e = [h[1] - h[0], h[2] - h[1], h[0] - h[2]];
        }
        if scale != 1.0 {
            e = [e[0] * scale, e[1] * scale, e[2] * scale];
        }
        let l = [
            e[0].length_squared(),
            e[1].length_squared(),
            e[2].length_squared(),
        ];
        // Longest edge e[i] is opposite vertex i+2. Ties are broken by the
        // position of the vertex, not by its slot, so that a triangle and
        // its reverse pick the same origin (exactly opposite normals).
        let origin = if l[0] != l[1] && l[1] != l[2] && l[0] != l[2] {
            let j = if l[1] > l[0] { 1 } else { 0 };
            let j = if l[2] > l[j] { 2 } else { j };
            (j + 2) % 3
        } else {
            origin_on_tie(v, l)
        };
        Some(Self { e, origin })
    }

    /// The edge from the origin to the next vertex and to the previous one,
    /// in the triangle's winding order.
    #[inline(always)]
    pub(crate) fn origin_edges(&self) -> (DVec3, DVec3) {
        let e = &self.e;
        match self.origin {
            0 => (e[0], -e[2]),
            1 => (e[1], -e[0]),
            _ => (e[2], -e[1]),
        }
    }

    /// The counter-clockwise cross product `(v_next − v_o) × (v_prev − v_o)`
    /// at the origin, each edge first brought into the safe range (so the
    /// magnitude is scaled, the direction exact to 1.5 ulp per component).
    #[inline(always)]
    pub(crate) fn cross_direction(&self, exact_products: bool) -> DVec3 {
        let (a, b) = self.origin_edges();
        cross(into_safe_range(a), into_safe_range(b), exact_products)
    }

    /// The cross product at the origin without per-edge rescaling (its
    /// length is twice the area in the units of `e`).
    #[inline(always)]
    pub(crate) fn cross_unscaled(&self, exact_products: bool) -> DVec3 {
        let (a, b) = self.origin_edges();
        cross(a, b, exact_products)
    }
}

/// Vertex opposite the longest edge when two lengths are equal: among the
/// candidates, the lexicographically smallest vertex.
#[cold]
fn origin_on_tie(v: [DVec3; 3], l: [f64; 3]) -> usize {
    let mut origin = 2;
    let mut best = l[0];
    for (i, &li) in l.iter().enumerate().skip(1) {
        let cand = (i + 2) % 3;
        if li > best || (li == best && lex_less(v[cand], v[origin])) {
            best = li;
            origin = cand;
        }
    }
    origin
}

fn lex_less(a: DVec3, b: DVec3) -> bool {
    (a.x, a.y, a.z) < (b.x, b.y, b.z)
}

/// Unit normal of the counter-clockwise triangle `v`, or `None`.
#[inline(always)]
pub(crate) fn triangle_normal(v: [DVec3; 3], exact_products: bool) -> Option<DVec3> {
    Edges::new(v, 1.0).and_then(|e| normalize(e.cross_direction(exact_products)))
}

/// Angle between two vectors of any finite length, `atan2(|a×b|, a·b)` with
/// the accurate cross product; `None` if either is zero or not finite.
#[inline]
pub(crate) fn angle_between(a: DVec3, b: DVec3, exact_products: bool) -> Option<f64> {
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (a, b) = (into_safe_range(a), into_safe_range(b));
    if a == DVec3::ZERO || b == DVec3::ZERO {
        return None;
    }
    let s = length(cross(a, b, exact_products));
    let c = a.dot(b);
    Some(Real::atan2(s, c))
}
