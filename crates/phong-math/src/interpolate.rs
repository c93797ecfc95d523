//! Interpolation of unit normals: `slerp`, `nlerp` and their barycentric
//! (three-normal) versions for Phong shading.

use crate::normalize::normalize;
use crate::real::{Real, Vector};

/// The body of `slerp` for both precisions.
#[inline(always)]
pub(crate) fn slerp<V: Vector>(n0: V, n1: V, t: V::S) -> V {
    let (a, b) = match (normalize(n0), normalize(n1)) {
        (Some(a), Some(b)) => (a, b),
        (Some(a), None) => return a,
        (None, Some(b)) => return b,
        (None, None) => return V::ZERO,
    };
    if t == V::S::ZERO || !t.is_finite() {
        return a;
    }
    if t == V::S::ONE {
        return b;
    }
    let (w, theta) = great_circle(a, b);
    let (s, c) = ((t * theta).sin(), (t * theta).cos());
    a * c + w * s
}

/// The unit tangent `ŵ` at `a` towards `b` and the angle `θ` between unit
/// vectors `a` and `b` (`θ = 0`, `ŵ = 0` when they are equal).
#[inline]
fn great_circle<V: Vector>(a: V, b: V) -> (V, V::S) {
    let c = a.dot(b);
    // b⊥ = b − (a·b)a = v − (a·v)a for v = b ∓ a; the small v is exact.
    let v = if c >= V::S::ZERO { b - a } else { b + a };
    let p = v - a * a.dot(v);
    match normalize(p) {
        Some(w) => (w, p.dot(w).atan2(c)),
        None if c >= V::S::ZERO => (V::ZERO, V::S::ZERO),
        None => (antipodal_axis(a), V::S::PI),
    }
}

/// Deterministic unit vector orthogonal to the unit vector `a`, with
/// `antipodal_axis(−a) == antipodal_axis(a)`.
#[inline]
fn antipodal_axis<V: Vector>(a: V) -> V {
    let [x, y, z] = a.abs().to_array();
    let e = if x <= y && x <= z {
        V::X
    } else if y <= z {
        V::Y
    } else {
        V::Z
    };
    let p = e - a * a.dot(e);
    // |p|² = 1 − a_k² ≥ 2/3: always normalisable.
    normalize(p).unwrap_or(e)
}

/// The body of `nlerp` for both precisions.
#[inline(always)]
pub(crate) fn nlerp<V: Vector>(n0: V, n1: V, t: V::S) -> V {
    normalize(n0 * (V::S::ONE - t) + n1 * t).unwrap_or(V::ZERO)
}

/// The body of `barycentric_nlerp` for both precisions.
#[inline(always)]
pub(crate) fn barycentric_nlerp<V: Vector>(n: [V; 3], w: [V::S; 3]) -> V {
    normalize(n[0] * w[0] + n[1] * w[1] + n[2] * w[2]).unwrap_or(V::ZERO)
}

/// The body of `barycentric_slerp` for both precisions.
#[inline(always)]
pub(crate) fn barycentric_slerp<V: Vector>(n: [V; 3], w: [V::S; 3]) -> V {
    let zero = V::S::ZERO;
    let mut a = [V::ZERO; 3];
    let mut w = w;
    for i in 0..3 {
        match normalize(n[i]) {
            Some(v) if w[i].is_finite() => a[i] = v,
            _ => w[i] = zero,
        }
    }
    // Vertices and edges: reduce to the exact one- and two-normal cases.
    let nonzero = (w[0] != zero) as u8 + (w[1] != zero) as u8 + (w[2] != zero) as u8;
    match nonzero {
        0 => return V::ZERO,
        1 => {
            let i = if w[0] != zero {
                0
            } else if w[1] != zero {
                1
            } else {
                2
            };
            return if w[i] > zero { a[i] } else { -a[i] };
        }
        2 => {
            let (i, j) = if w[0] == zero {
                (1, 2)
            } else if w[1] == zero {
                (0, 2)
            } else {
                (0, 1)
            };
            let sum = w[i] + w[j];
            if sum == zero || !sum.is_finite() {
                return V::ZERO;
            }
            return slerp(a[i], a[j], w[j] / sum);
        }
        _ => {}
    }
    let sum = w[0] + w[1] + w[2];
    if sum == zero || !sum.is_finite() {
        return V::ZERO;
    }
    let w = [w[0] / sum, w[1] / sum, w[2] / sum];
    let Some(q) = normalize(a[0] * w[0] + a[1] * w[1] + a[2] * w[2]) else {
        return V::ZERO;
    };
    let mut u = V::ZERO;
    for i in 0..3 {
        let (t, theta) = great_circle(q, a[i]);
        u += t * (theta * w[i]);
    }
    let phi = u.length();
    q * phi.cos() + u * sinc(phi)
}

/// `sin(x)/x`, accurate for every `x` (Taylor series below 2⁻⁵, where the
/// series error is under 10⁻¹⁷ relative).
#[inline]
fn sinc<F: Real>(x: F) -> F {
    let one = F::ONE;
    let x2 = x * x;
    if x2 < one / F::lit(1024.0) {
        one - x2 / F::lit(6.0) * (one - x2 / F::lit(20.0) * (one - x2 / F::lit(42.0)))
    } else {
        x.sin() / x
    }
}

macro_rules! impl_interpolate {
    ($F:ident, $V:ident) => {
        /// Spherical linear interpolation of two normals (the lecture's SLERP).
        ///
        /// ```text
        /// n(t) = ( sin(θ(1−t))·n̂0 + sin(θt)·n̂1 ) / sin θ,   cos θ = n̂0·n̂1
        ///      = cos(θt)·n̂0 + sin(θt)·ŵ,   ŵ = unit(n̂1 − (n̂0·n̂1)·n̂0)
        /// ```
        ///
        /// The second form (an orthonormal basis of the great circle) is the
        /// one evaluated: it never divides by `sin θ`, so there is no
        /// threshold and no cliff as `θ → 0`. `ŵ` and `θ` come from the
        /// *small* one of `n̂1 − n̂0` and `n̂1 + n̂0` (exact differences
        /// near 0 and near π) and `θ = atan2(|n̂1⊥|, n̂0·n̂1)`.
        ///
        /// - Inputs of any length are normalised first (glam's `slerp`
        ///   interpolates lengths). If one input is zero or non-finite the
        ///   other (normalised) is returned; if both are, `ZERO`.
        /// - Exact endpoints: `t = 0` returns `normalize(n0)` and `t = 1`
        ///   returns `normalize(n1)`, bit for bit (unit inputs come back
        ///   unchanged). A non-finite `t` also returns `normalize(n0)`.
        /// - Constant angular speed: the angle from `n̂0` is `t·θ`; `t`
        ///   outside `[0, 1]` keeps rotating along the same great circle.
        /// - Antipodal inputs (`n̂1 = −n̂0` exactly): the plane is undefined;
        ///   the rotation is deterministic, towards
        ///   `p̂ = unit(e_k − (n̂0·e_k)·n̂0)`, `e_k` the axis of the smallest
        ///   `|n̂0_k|` (first on ties). `p̂` is the same for `n̂0` and
        ///   `−n̂0`, so `slerp(a, b, t) = slerp(b, a, 1 − t)` still holds.
        ///
        /// Source: K. Shoemake, "Animating rotation with quaternion curves",
        /// SIGGRAPH 1985.
        ///
        /// # Error bound
        ///
        /// Length within 4ε of 1; angle from `n̂0` within 4ε + 2ε·t·θ of
        /// `t·θ` (ε = `EPSILON`), except within 10³ε of antipodal, where the
        /// plane of `n̂0` and `n̂1` itself is determined only to ε/(π − θ).
        /// Property tests check both, `f32` against `f64`.
        #[inline]
        pub fn slerp(n0: $V, n1: $V, t: $F) -> $V {
            $crate::interpolate::slerp(n0, n1, t)
        }

        /// Normalised linear interpolation: `lerp` then renormalise.
        ///
        /// ```text
        /// n(t) = unit((1 − t)·n0 + t·n1)
        /// ```
        ///
        /// The inputs are used as given (pass unit normals: their lengths act
        /// as weights). The result is unit length, but not evenly spaced in
        /// angle: for normals `θ` apart its angular speed varies by a factor
        /// `1/cos(θ/2)` between the ends and the middle (see `slerp`).
        /// `t = 0` gives `normalize(n0)`, `t = 1` gives `normalize(n1)`.
        /// Returns `ZERO` when the blend is zero (e.g. `n1 = −n0`, `t = ½`) or
        /// not finite (non-finite input or `t`).
        ///
        /// # Error bound
        ///
        /// Each component within 5ε of the exact unit blend (ε = `EPSILON`):
        /// the bound of [`normalize`] plus the blend's rounding, away from
        /// cancellation (tested for normals up to 2π/3 apart).
        #[inline]
        pub fn nlerp(n0: $V, n1: $V, t: $F) -> $V {
            $crate::interpolate::nlerp(n0, n1, t)
        }

        /// Normal at a point with barycentric weights `w` inside a triangle
        /// with vertex normals `n`, by normalised linear blending (the
        /// classic Phong-shading interpolation).
        ///
        /// ```text
        /// n = unit(w0·n0 + w1·n1 + w2·n2)
        /// ```
        ///
        /// The weights need not sum to 1 (only their ratios matter). Returns
        /// `ZERO` when the blend is zero or not finite.
        ///
        /// # Error bound
        ///
        /// Each component within 6ε of the exact unit blend (ε = `EPSILON`),
        /// away from cancellation.
        #[inline(always)]
        pub fn barycentric_nlerp(n: [$V; 3], w: [$F; 3]) -> $V {
            $crate::interpolate::barycentric_nlerp(n, w)
        }

        /// Normal at a point with barycentric weights `w` inside a triangle
        /// with vertex normals `n`, by spherical interpolation.
        ///
        /// Method: one fixed-point step of the spherical weighted average of
        /// Buss & Fillmore, started at the linear blend:
        ///
        /// ```text
        /// q = unit(Σ wᵢ·n̂ᵢ)                        (the nlerp point)
        /// u = Σ wᵢ·log_q(n̂ᵢ),  log_q(n) = θ_qn·ŵ_qn    (tangent at q)
        /// n = cos|u|·q + sin|u|·u/|u|                 (exp map back)
        /// ```
        ///
        /// with the weights normalised to sum to 1. On an edge (one weight
        /// zero) this is exactly [`slerp`] between the two vertex normals,
        /// and at a vertex it returns that vertex's normalised normal bit for
        /// bit, so neighbouring triangles agree along shared edges. Inside,
        /// it is symmetric in the three (normal, weight) pairs and lies
        /// within about `θ⁴/100` rad of the true spherical average, for
        /// normals up to `θ` apart (one step of a quadratically converging
        /// iteration from a start `O(θ²)` away).
        ///
        /// Cost: 4 normalisations, 3 `atan2`, 1 `sin`/`cos` pair; about 3× a
        /// [`slerp`] (see `docs/math-accuracy-and-speed.md`). The full
        /// iteration (or two chained slerps, which are not symmetric) were
        /// turned down as too slow per pixel.
        ///
        /// Non-finite or zero normals, and non-finite weights, get weight 0.
        /// A single weight left that is negative gives the opposite normal
        /// (as [`barycentric_nlerp`] does). Returns `ZERO` if no
        /// weight is left, or if the weights sum to 0 or the blend `q`
        /// vanishes (the average is then undefined).
        ///
        /// Source: S. R. Buss, J. P. Fillmore, "Spherical averages and
        /// applications to spherical splines and interpolation", ACM
        /// Transactions on Graphics 20(2), 2001, 95–126.
        ///
        /// # Error bound
        ///
        /// Length within 6ε of 1 (ε = `EPSILON`); on edges, the bound of
        /// [`slerp`]. The tests compare `f32` with `f64` and the result with
        /// the converged iteration.
        #[inline]
        pub fn barycentric_slerp(n: [$V; 3], w: [$F; 3]) -> $V {
            $crate::interpolate::barycentric_slerp(n, w)
        }
    };
}
pub(crate) use impl_interpolate;

#[cfg(test)]
mod tests {
    use super::sinc;

    #[test]
    fn sinc_is_accurate_on_both_sides_of_the_series_threshold() {
        // The series is used below x² = 2⁻¹⁰ (x = 2⁻⁵ = 0.03125), sin(x)/x
        // above. Reference: f64 sin(x)/x (within 1.5 ulp of f64); the
        // tolerance is 4 ulp of the type (both sides' rounding).
        for x in [
            1e-20f64, 1e-8, 1e-4, 0.01, 0.03, 0.031_25, 0.031_3, 0.1, 0.5, 1.0, 2.0, 3.0,
        ] {
            let want = x.sin() / x;
            let got = sinc(x);
            assert!(
                (got - want).abs() <= 4.0 * f64::EPSILON * want,
                "f64 sinc({x}) = {got}, sin(x)/x = {want}"
            );
            let xf = x as f32;
            let want = f64::from(xf).sin() / f64::from(xf);
            let got = f64::from(sinc(xf));
            assert!(
                (got - want).abs() <= 4.0 * f64::from(f32::EPSILON) * want,
                "f32 sinc({xf}) = {got}, sin(x)/x = {want}"
            );
        }
        assert_eq!(sinc(0.0f64), 1.0, "sinc(0) = 1, not 0/0");
        assert_eq!(sinc(0.0f32), 1.0, "sinc(0) = 1, not 0/0 (f32)");
    }
}
