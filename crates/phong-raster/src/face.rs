//! The face normal of flat shading, computed every frame for every face.
//!
//! `phong_math::triangle_normal` is robust at any scale and shape (it picks
//! the vertex opposite the longest edge, rescales the edges by powers of two
//! and normalises robustly), at a few hundred instructions a face. For `f32`
//! input a shorter route is as accurate wherever the triangle is not a
//! sliver:
//!
//! ```text
//! e₁ = p₁ − p₀,  e₂ = p₂ − p₀   (in f64)
//! N  = e₁ × e₂,  n̂ = N / |N|   (in f64, rounded once to f32)
//! ```
//!
//! **Why no rescaling is needed.** Finite `f32` coordinates lie in
//! [2⁻¹⁴⁹, 2¹²⁸); in `f64` their differences lie below 2¹²⁹, the cross
//! components below 2²⁵⁹ and `|N|²` below 2⁵¹⁹, and the nonzero ones stay
//! above 2⁻²⁹⁸ and 2⁻⁵⁹⁶: no overflow or underflow anywhere (f64 spans
//! 2⁻¹⁰²² … 2¹⁰²⁴).
//!
//! **Error bound.** A difference of two `f32` values is exact in `f64` unless
//! their magnitudes differ by more than 2²⁹, and then its relative error is
//! at most 2⁻⁵³; so each edge is within 2⁻⁵³ relative. Each cross component
//! `a·b − c·d` is then within 4·2⁻⁵³·(|a·b| + |c·d|) ≤ 2⁻⁵⁰·|e₁||e₂|
//! of the exact one, and the direction of `N` within √3·2⁻⁵⁰/sin θ radians,
//! θ the angle at `p₀`. The fast route is taken only when
//! `|N|² ≥ 2⁻⁴⁰·|e₁|²|e₂|²` (sin θ ≥ 2⁻²⁰), so the direction is within
//! √3·2⁻³⁰ < 2⁻²⁹ radians before the final rounding (the f64 normalisation
//! adds a few 2⁻⁵³): each component of the result is within
//! half an `f32` ulp of the exact unit normal plus 2⁻²⁹ (absolute). Slivers,
//! degenerate and non-finite triangles go to `phong_math::triangle_normal`.
//! For lighting the absolute error is what counts: 2⁻²⁹ in `N·L` is less
//! than a millionth of one 8-bit step.

use glam::Vec3;

/// `sin² θ` below which the face is left to the robust routine: 2⁻⁴⁰.
const SLIVER_SIN2: f64 = 1.0 / (1u64 << 40) as f64;

/// The unit normal of the counter-clockwise face `(p₀, p₁, p₂)`, zero for a
/// degenerate or non-finite face: the module's fast route where it is as
/// accurate, `phong_math::triangle_normal` elsewhere.
#[inline]
pub(crate) fn face_normal(p: [Vec3; 3]) -> Vec3 {
    fast_route(p).unwrap_or_else(|| {
        let [p0, p1, p2] = p;
        phong_math::triangle_normal(p0, p1, p2).unwrap_or(Vec3::ZERO)
    })
}

/// The module's fast route: the normal when the face is no sliver
/// (sin θ ≥ 2⁻²⁰ at `p₀`) and finite, else `None`.
#[inline]
fn fast_route([p0, p1, p2]: [Vec3; 3]) -> Option<Vec3> {
    let (a, b, c) = (p0.as_dvec3(), p1.as_dvec3(), p2.as_dvec3());
    let (e1, e2) = (b - a, c - a);
    let n = e1.cross(e2);
    let n2 = n.length_squared();
    // Rounded once to f32 (`as_vec3`).
    (n2 > 0.0 && n2.is_finite() && n2 >= SLIVER_SIN2 * e1.length_squared() * e2.length_squared())
        .then(|| (n / n2.sqrt()).as_vec3())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use glam::DVec3;
    use proptest::prelude::*;

    /// The bound of the module docs: half an f32 ulp of a unit component
    /// (2⁻²⁴) plus 2⁻²⁹.
    const BOUND: f64 = 1.0 / (1u64 << 24) as f64 + 1.0 / (1u64 << 29) as f64;

    /// The reference: the f64 robust normal of the same (exactly widened)
    /// triangle, within 2ε per component of the exact one.
    fn exact(p: [Vec3; 3]) -> Option<DVec3> {
        let [a, b, c] = p.map(Vec3::as_dvec3);
        phong_math::f64::triangle_normal(a, b, c)
    }

    /// Where the fast route is taken, its result is within the bound of
    /// the reference; elsewhere the result is `phong_math::triangle_normal`'s
    /// bit for bit (whose own bound, in `phong-math`, holds up to aspect
    /// ratios of 10⁸; beyond them the f64 reference of inexact edges is no
    /// reference either).
    fn check(p: [Vec3; 3]) -> Result<(), TestCaseError> {
        let Some(fast) = fast_route(p) else {
            let robust = phong_math::triangle_normal(p[0], p[1], p[2]).unwrap_or(Vec3::ZERO);
            prop_assert_eq!(face_normal(p), robust, "the robust route for {:?}", p);
            return Ok(());
        };
        prop_assert_eq!(face_normal(p), fast);
        let got = fast.as_dvec3();
        match exact(p) {
            Some(want) => {
                for k in 0..3 {
                    prop_assert!(
                        (got[k] - want[k]).abs() <= BOUND,
                        "component {k}: {} vs {} for {p:?}",
                        got[k],
                        want[k]
                    );
                }
            }
            None => prop_assert_eq!(got, DVec3::ZERO, "degenerate {:?}", p),
        }
        Ok(())
    }

    fn coord(scale: f32) -> impl Strategy<Value = f32> {
        (-1.0f32..1.0).prop_map(move |x| x * scale)
    }

    proptest! {
        /// Random faces at scales from 2⁻¹²⁰ to 2¹²⁰ and anywhere in space,
        /// against the robust f64 normal, within the documented bound.
        #[test]
        fn within_the_bound_at_any_scale(
            e in -120i32..120,
            offset in prop::array::uniform3(coord(1.0)),
            shift in -40i32..40,
            v in prop::array::uniform3(prop::array::uniform3(coord(1.0))),
        ) {
            let s = 2f32.powi(e);
            let o = Vec3::from(offset) * 2f32.powi(e + shift);
            let p = v.map(|c| Vec3::from(c) * s + o);
            check(p)?;
        }

        /// Needles and slivers (one vertex within a relative 10⁻¹⁰ … 10⁻¹
        /// of the opposite edge): the fast route where sin θ ≥ 2⁻²⁰, the
        /// robust one below, both within the bound.
        #[test]
        fn within_the_bound_on_slivers(
            a in prop::array::uniform3(coord(10.0)),
            b in prop::array::uniform3(coord(10.0)),
            t in 0.0f32..1.0,
            lift in -10.0f64..-1.0,
            dir in prop::array::uniform3(coord(1.0)),
        ) {
            let (a, b) = (Vec3::from(a), Vec3::from(b));
            #[expect(clippy::cast_possible_truncation, reason = "test input")]
            let h = 10f64.powf(lift) as f32;
            let c = a.lerp(b, t) + Vec3::from(dir) * h * (b - a).length();
            check([a, b, c])?;
            check([c, a, b])?;
        }

        /// Slivers whose coordinates mix magnitudes (each component
        /// `m·2^e`, e from −40 to 0; one vertex near the origin at 2⁻³⁰; the
        /// third vertex twice the second, nudged in one component by one
        /// of its last bits), so the angle at the vertex near the origin
        /// goes down to 2⁻⁴⁵, the f64 edges round and the cross product
        /// cancels. (Even without the `SLIVER_SIN2` test, the fast route
        /// stays within the bound on these: its products are almost always
        /// exact, and the analysis of the module docs is a worst case. The
        /// test keeps that analysis the whole proof.)
        #[test]
        fn within_the_bound_on_mixed_magnitude_slivers(
            a in prop::array::uniform3(coord(1.0)),
            b in prop::array::uniform3((coord(1.0), -40i32..=0)),
            k in 0usize..3,
            nudge in 1u32..8,
        ) {
            let a = Vec3::from(a) * 2f32.powi(-30);
            let b = Vec3::from(b.map(|(m, e)| m * 2f32.powi(e)));
            let mut c = b * 2.0;
            c[k] = f32::from_bits(c[k].to_bits() + nudge);
            check([a, b, c])?;
            check([b, c, a])?;
        }
    }

    /// Reversing the winding negates the normal; a face and a translated
    /// copy (coordinates in multiples of 2⁻¹⁰, so the translation is exact
    /// in f32) have the same normal.
    #[test]
    fn winding_and_translation() {
        let p = [
            Vec3::new(0.125, 0.25, 0.375),
            Vec3::new(1.625, -0.375, 0.25),
            Vec3::new(-0.3125, 0.875, 1.0625),
        ];
        let n = face_normal(p);
        assert_eq!(face_normal([p[0], p[2], p[1]]), -n);
        let t = Vec3::new(4.0, -8.0, 16.0);
        assert_eq!(face_normal(p.map(|q| q + t)), n);
        assert_abs_diff_eq!(n.length(), 1.0, epsilon = 2.0 * f32::EPSILON);
    }

    /// A needle of aspect about 10⁹ (one vertex 10⁻⁹ from the origin, the
    /// other two nearly collinear with it, one coordinate subnormal), found
    /// by the mixed-magnitude property test: it takes the robust route.
    #[test]
    fn a_needle_takes_the_robust_route() {
        let p = [
            Vec3::new(1.230_166e-10, 8.351_322_4e-10, 8.692_948e-10),
            Vec3::new(0.0, -0.621_329_84, -0.584_494_1),
            Vec3::new(f32::from_bits(1), -1.242_659_7, -1.168_988_2),
        ];
        assert_eq!(fast_route(p), None);
        let robust = phong_math::triangle_normal(p[0], p[1], p[2]).unwrap_or(Vec3::ZERO);
        assert_eq!(face_normal(p), robust);
    }

    /// Degenerate and non-finite faces give zero, as the robust routine's
    /// `None`; the largest and smallest finite coordinates do not overflow.
    #[test]
    fn degenerate_non_finite_and_extreme() {
        let z = Vec3::ZERO;
        assert_eq!(face_normal([z, z, z]), Vec3::ZERO);
        assert_eq!(face_normal([z, Vec3::X, Vec3::X * 2.0]), Vec3::ZERO);
        assert_eq!(
            face_normal([z, Vec3::X, Vec3::new(f32::NAN, 0.0, 0.0)]),
            Vec3::ZERO
        );
        assert_eq!(
            face_normal([z, Vec3::X, Vec3::Y * f32::INFINITY]),
            Vec3::ZERO
        );
        let big = [z, Vec3::X * f32::MAX, Vec3::Y * f32::MAX];
        assert_eq!(face_normal(big), Vec3::Z);
        let tiny = f32::from_bits(1);
        assert_eq!(face_normal([z, Vec3::X * tiny, Vec3::Y * tiny]), Vec3::Z);
        let big_neg = [Vec3::X * f32::MAX, Vec3::X * -f32::MAX, Vec3::Y * f32::MAX];
        assert_eq!(face_normal(big_neg), -Vec3::Z);
    }
}
