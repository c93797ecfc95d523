//! `triangle_normal`: orientation, invariances and the hard cases.

use crate::common;

use common::{exact_normal_i128, max_dd_distance, max_ulps_f32, point, reference_normal, rotation};
use phong_math::glam::{DVec3, Vec3};
use phong_math::triangle_normal;
use proptest::prelude::*;

/// The documented `f32` bound: 1 ulp per component against the exact normal.
const ULPS_F32: f64 = 1.0;
/// Orthogonality to the edges, as a cosine: the normal's own rounding (½ ulp
/// of 1 per component) is all that may remain.
const ORTHO_F32: f64 = 2.0 * f32::EPSILON as f64;
/// Rotating `f32` vertices rounds them (½ ulp each), which moves the normal
/// of a well-shaped triangle by a few ulps; 1e-5 leaves room for
/// moderately thin random triangles (we keep area ≥ 1e-2 below).
const ROTATION_F32: f64 = 1e-5;
/// `f64` bound for exactly representable cases: 2ε per component.
const EXACT_F64: f64 = 2.0 * f64::EPSILON;
/// The largest aspect ratio (longest edge / height) for which the `f32`
/// bound is documented.
const MAX_ASPECT_F32: f64 = 1e8;

/// Integer coordinates as a `DVec3` scaled by `2^k` (exact while they have
/// at most 53 significant bits and `k ≥ −1074`, subnormal results included:
/// the factor is applied in two halves, each a normal power of two).
fn dvec(v: [i64; 3], k: i32) -> DVec3 {
    DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64) * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
}

/// Aspect ratio of the integer triangle `v`: longest edge over the height
/// on it (exact cross product, so no rounding decides thinness).
fn aspect_i128(v: [[i64; 3]; 3]) -> f64 {
    let e = |a: [i64; 3], b: [i64; 3]| [0, 1, 2].map(|k| (b[k] - a[k]) as f64);
    let len2 = |e: [f64; 3]| e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    let longest = [e(v[0], v[1]), e(v[1], v[2]), e(v[2], v[0])]
        .map(len2)
        .into_iter()
        .fold(0.0, f64::max);
    let n = common::cross_i128(
        [0, 1, 2].map(|k| i128::from(v[1][k] - v[0][k])),
        [0, 1, 2].map(|k| i128::from(v[2][k] - v[0][k])),
    );
    let area2 = n.map(|c| c as f64);
    // height = |N| / longest; aspect = longest / height = longest² / |N|.
    longest / len2(area2).sqrt()
}

/// A needle of aspect ratio about `10^log_aspect` with exact `f32`
/// coordinates: `v0 = 0`, `v1 = 2^k·d` (the long edge along the integer
/// direction `d`), `v2 = j·d + o` (a small offset `o` off the line), all scaled
/// by `2^s`. Built without rejection: `k` follows from the wanted aspect.
fn needle_f32() -> impl Strategy<Value = [[i64; 3]; 3]> {
    (
        proptest::array::uniform3(1i64..=1000),
        proptest::array::uniform3(-3i64..=3),
        0i64..=8,
        4.0f64..=8.0,
    )
        .prop_map(|(d, o, j, log_aspect)| {
            // Make o independent of d: nudge one component that breaks parallelism.
            let o = if common::cross_i128(d.map(i128::from), o.map(i128::from)) == [0; 3] {
                [o[0] + 1, o[1], o[2] - 1]
            } else {
                o
            };
            let dl = ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) as f64).sqrt();
            let ol = ((o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) as f64).sqrt();
            // aspect ≈ |v1|² / |v1 × o| ≥ 2^k·|d| / |o|: take the largest k that stays
            // below the wanted aspect (and keeps 2^k·d exact in f32: k ≤ 30).
            let k = ((10f64.powf(log_aspect) * ol / dl).log2().floor() as i64).clamp(0, 30);
            let v1 = d.map(|c| c << k);
            let v2 = [0, 1, 2].map(|i| j * d[i] + o[i]);
            [[0; 3], v1, v2]
        })
}

fn well_shaped(a: Vec3, b: Vec3, c: Vec3) -> bool {
    (b - a).cross(c - a).length() > 1e-2
}

proptest! {
    #[test]
    fn orthogonal_to_both_edges_and_within_one_ulp((a, b, c) in (point(), point(), point())) {
        prop_assume!(well_shaped(a, b, c));
        let n = triangle_normal(a, b, c).expect("non-degenerate");
        let exact = reference_normal(a, b, c);
        prop_assert!(max_ulps_f32(n, exact) <= ULPS_F32, "{n} vs {exact}");
        for e in [b - a, c - a, c - b] {
            let cos = n.as_dvec3().dot(e.as_dvec3()) / e.as_dvec3().length();
            prop_assert!(cos.abs() <= ORTHO_F32, "n·e/|e| = {cos}");
        }
    }

    #[test]
    fn winding_flips_exactly_and_rotation_of_corners_is_exact((a, b, c) in (point(), point(), point())) {
        let n = triangle_normal(a, b, c);
        prop_assert_eq!(triangle_normal(a, c, b), n.map(|n| -n));
        prop_assert_eq!(triangle_normal(b, c, a), n);
        prop_assert_eq!(triangle_normal(c, a, b), n);
    }

    #[test]
    fn exact_translations_change_nothing(
        v in proptest::array::uniform9(-1024i32..=1024),
        t in proptest::array::uniform3(-4096i32..=4096),
    ) {
        // Multiples of 2⁻⁸ below 2¹³: every sum is exact in f32.
        let p = |i: usize| Vec3::new(v[i] as f32, v[i + 1] as f32, v[i + 2] as f32) / 256.0;
        let t = Vec3::new(t[0] as f32, t[1] as f32, t[2] as f32);
        let (a, b, c) = (p(0), p(3), p(6));
        prop_assert_eq!(triangle_normal(a + t, b + t, c + t), triangle_normal(a, b, c));
    }

    #[test]
    fn rotation_invariant((a, b, c) in (point(), point(), point()), q in rotation()) {
        prop_assume!(well_shaped(a, b, c));
        let r = |v: Vec3| (q * v.as_dvec3()).as_vec3();
        let n = triangle_normal(a, b, c).expect("non-degenerate");
        let m = triangle_normal(r(a), r(b), r(c)).expect("non-degenerate");
        prop_assert!(((q * n.as_dvec3()) - m.as_dvec3()).length() <= ROTATION_F32, "{m}");
    }

    #[test]
    fn power_of_two_scaling_is_exact((a, b, c) in (point(), point(), point()), k in -100i32..=100) {
        let s = 2f32.powi(k);
        prop_assert_eq!(triangle_normal(a * s, b * s, c * s), triangle_normal(a, b, c));
    }

    #[test]
    fn f64_matches_an_exact_plane(
        u in proptest::array::uniform3(-1000i64..=1000),
        w in proptest::array::uniform2(-1000i64..=1000),
        k in -900i32..=900,
    ) {
        // Points on the plane x + 2y + 2z = 0, spanned by (2, −1, 0) and (0, 1, −1)
        // whose cross product is (1, 2, 2): integer coordinates, exact in f64.
        let (e1, e2) = (DVec3::new(2.0, -1.0, 0.0), DVec3::new(0.0, 1.0, -1.0));
        let p = |s: i64, t: i64| e1 * s as f64 + e2 * t as f64;
        let (a, b, c) = (p(u[0], u[1]), p(u[2], w[0]), p(w[1], u[0] + 1));
        let area = (b - a).cross(c - a);
        prop_assume!(area != DVec3::ZERO);
        let expected = area.normalize();
        let n = phong_math::f64::triangle_normal(a * 2f64.powi(k), b * 2f64.powi(k), c * 2f64.powi(k))
            .expect("non-degenerate");
        prop_assert!((n - expected).abs().max_element() <= EXACT_F64, "{n} vs {expected}");
    }
}

proptest! {
    #[test]
    fn f32_needles_up_to_aspect_1e8(v in needle_f32(), s in -100i32..=100) {
        let aspect = aspect_i128(v);
        let f = |p: [i64; 3]| dvec(p, s).as_vec3();
        let n = triangle_normal(f(v[0]), f(v[1]), f(v[2])).expect("thin but not degenerate");
        let exact = exact_normal_i128(v);
        let exact = DVec3::new(exact[0].0, exact[1].0, exact[2].0);
        if aspect <= MAX_ASPECT_F32 {
            prop_assert!(max_ulps_f32(n, exact) <= ULPS_F32, "aspect {aspect:e}: {n} vs {exact}");
        }
    }

    #[test]
    fn f64_within_2_ulp_where_products_are_inexact(
        v in proptest::array::uniform3(proptest::array::uniform3(-(1i64 << 40)..=(1i64 << 40))),
        shift in proptest::array::uniform3(-(1i64 << 45)..=(1i64 << 45)),
        k in -1074i32..=900,
    ) {
        // Coordinates below 2⁴⁶: every edge difference is exact in f64, but
        // the products of two edges need up to 82 bits, so only the
        // compensated (Dekker) cross product can keep the bound. Scales from
        // 2⁻¹⁰⁷⁴ (subnormal coordinates, exact) to 2⁹⁰⁰: the power-of-two
        // rescaling must bring every edge into range without losing a bit.
        let v = v.map(|p| [0, 1, 2].map(|i| p[i] + shift[i]));
        let n = phong_math::f64::triangle_normal(dvec(v[0], k), dvec(v[1], k), dvec(v[2], k));
        let exact = exact_normal_i128(v);
        match n {
            Some(n) => prop_assert!(max_dd_distance(n, exact) <= EXACT_F64, "{n} vs {exact:?}"),
            None => prop_assert!(exact[0].0.is_nan(), "degenerate only if the exact area is 0"),
        }
    }

    #[test]
    fn f64_slivers_within_2_ulp(
        v0 in proptest::array::uniform3(-(1i64 << 44)..=(1i64 << 44)),
        d in proptest::array::uniform3(-(1i64 << 40)..=(1i64 << 40)),
        h in proptest::array::uniform3(-16i64..=16),
        k in -1074i32..=900,
    ) {
        // v2 is near the midpoint of the edge v0–v1 of length up to 2⁴¹: aspect
        // ratios up to ~10¹²; the cross product cancels almost completely.
        let v1 = [0, 1, 2].map(|i| v0[i] + d[i]);
        let v2 = [0, 1, 2].map(|i| v0[i] + d[i] / 2 + h[i]);
        let v = [v0, v1, v2];
        let n = phong_math::f64::triangle_normal(dvec(v0, k), dvec(v1, k), dvec(v2, k));
        let exact = exact_normal_i128(v);
        match n {
            Some(n) => prop_assert!(max_dd_distance(n, exact) <= EXACT_F64, "{n} vs {exact:?}"),
            None => prop_assert!(exact[0].0.is_nan(), "degenerate only if the exact area is 0"),
        }
    }
}

#[test]
fn counter_clockwise_faces_the_viewer_and_the_lecture_formula_is_clockwise() {
    let (v0, v1, v2) = (Vec3::ZERO, Vec3::X, Vec3::Y);
    assert_eq!(
        triangle_normal(v0, v1, v2),
        Some(Vec3::Z),
        "CCW in the xy-plane faces +z"
    );
    // Lecture: N = (V2 − V0) × (V1 − V0), the outward normal of a clockwise triangle.
    let lecture = (v2 - v0).cross(v1 - v0).normalize();
    assert_eq!(
        triangle_normal(v0, v2, v1),
        Some(lecture),
        "clockwise order"
    );
}

#[test]
fn sliver_one_to_a_million() {
    // Needles and a cap with aspect ratio 10⁶, at the origin (length 1) and far
    // from it (length 1000, so that the 10⁻³ height is still representable).
    let cases = |l: f32, h: f32| {
        [
            (Vec3::ZERO, Vec3::new(l, 0.0, 0.0), Vec3::new(l, h, 0.0)),
            (Vec3::ZERO, Vec3::new(l, 0.0, 0.0), Vec3::new(0.5 * l, h, h)),
            (
                Vec3::ZERO,
                Vec3::new(l, l, l),
                Vec3::new(0.5 * l, 0.5 * l, 0.5 * l + h),
            ),
        ]
    };
    let far = Vec3::new(1000.0, -2000.0, 500.0);
    for (shift, (a, b, c)) in cases(1.0, 1e-6)
        .map(|t| (Vec3::ZERO, t))
        .into_iter()
        .chain(cases(1000.0, 1e-3).map(|t| (far, t)))
    {
        let (a, b, c) = (a + shift, b + shift, c + shift);
        let n = triangle_normal(a, b, c).expect("thin but not degenerate");
        let exact = reference_normal(a, b, c);
        assert!(
            max_ulps_f32(n, exact) <= ULPS_F32,
            "{a} {b} {c}: {n} vs {exact}"
        );
    }
}

#[test]
fn f64_sliver_is_exact() {
    // Plane x + 2y + 2z = 0 again: a needle of aspect 2⁴⁰ ≈ 10¹², shifted far away.
    let (e1, e2) = (DVec3::new(2.0, -1.0, 0.0), DVec3::new(0.0, 1.0, -1.0));
    let m = 2f64.powi(40);
    let shift = e1 * 3e6 + e2 * 7e6;
    let (a, b, c) = (shift, shift + e1 * m, shift + e1 * (m / 2.0) + e2);
    let n = phong_math::f64::triangle_normal(a, b, c).expect("thin but exact");
    let expected = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    assert!((n - expected).abs().max_element() <= EXACT_F64, "{n}");
}

#[test]
fn scales_from_1e_minus_30_to_1e30() {
    let (a, b, c) = (
        Vec3::new(0.1, 0.2, 0.3),
        Vec3::new(-0.7, 0.4, 0.9),
        Vec3::new(0.3, -0.8, 0.05),
    );
    for s in [1e-30f32, 1e-20, 1.0, 1e20, 1e30] {
        let (a, b, c) = (a * s, b * s, c * s);
        let n = triangle_normal(a, b, c).expect("scaled triangle");
        let exact = reference_normal(a, b, c);
        assert!(
            max_ulps_f32(n, exact) <= ULPS_F32,
            "scale {s}: {n} vs {exact}"
        );
    }
    // The full f64 range: the scaled exact plane normal (1, 2, 2)/3.
    let (e1, e2) = (DVec3::new(2.0, -1.0, 0.0), DVec3::new(0.0, 1.0, -1.0));
    for s in [1e-300, 1e-200, 1e-30, 1e30, 1e200, 1e300] {
        let n = phong_math::f64::triangle_normal(DVec3::ZERO, e1 * s, e2 * s).expect("scaled");
        let expected = DVec3::new(1.0, 2.0, 2.0) / 3.0;
        assert!(
            (n - expected).abs().max_element() <= 4.0 * EXACT_F64,
            "scale {s}: {n}"
        );
    }
    // Differences that overflow: coordinates near ±MAX.
    let big = f64::MAX / 2.0;
    let n = phong_math::f64::triangle_normal(
        DVec3::new(-big, -big, 0.0),
        DVec3::new(big, -big, 0.0),
        DVec3::new(0.0, big, 0.0),
    );
    assert_eq!(n, Some(DVec3::Z), "overflowing edges");
}

#[test]
fn degenerate_and_non_finite_give_none() {
    let (a, b) = (Vec3::new(1.0, 2.0, 3.0), Vec3::new(-2.0, 0.5, 4.0));
    assert_eq!(triangle_normal(a, b, a + (b - a) * 2.0), None, "collinear");
    assert_eq!(triangle_normal(a, a, b), None, "two coincident vertices");
    assert_eq!(triangle_normal(a, a, a), None, "three coincident vertices");
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        assert_eq!(
            triangle_normal(a, b, Vec3::new(0.0, bad, 0.0)),
            None,
            "{bad}"
        );
    }
    assert_eq!(
        phong_math::f64::triangle_normal(DVec3::ZERO, DVec3::X, DVec3::new(f64::NAN, 0.0, 0.0)),
        None,
        "f64 NaN"
    );
    assert_eq!(
        phong_math::f64::triangle_normal(DVec3::ZERO, DVec3::X, DVec3::X * 3.0),
        None,
        "f64 collinear"
    );
}

/// An isosceles integer triangle: base `m ± d`, apex `m + s·(d × w)`, so the
/// two legs have exactly equal lengths (a tie for the longest-edge rule when
/// the legs are longer than the base), in a random corner order. The
/// coordinates reach 2⁴⁵, so that in `f64` the edge products are inexact and
/// the cross product's rounding depends on the vertex it is taken at.
fn isosceles() -> impl Strategy<Value = [[i64; 3]; 3]> {
    (
        proptest::array::uniform3(-(1i64 << 40)..=(1i64 << 40)),
        proptest::array::uniform3(-(1i64 << 20)..=(1i64 << 20)),
        proptest::array::uniform3(-(1i64 << 20)..=(1i64 << 20)),
        1i64..=16,
        0usize..6,
    )
        .prop_map(|(m, d, w, s, order)| {
            let d = if d == [0; 3] { [1, 2, 3] } else { d };
            let e = common::cross_i128(d.map(i128::from), w.map(i128::from));
            // w parallel to d: any integer vector orthogonal to d instead.
            let e = if e == [0; 3] {
                [-(d[1] as i128), d[0] as i128, 0]
            } else {
                e
            };
            let e = if e == [0; 3] {
                [0, -(d[2] as i128), d[1] as i128]
            } else {
                e
            };
            let e = e.map(|c| c as i64);
            let base0 = [0, 1, 2].map(|i| m[i] - d[i]);
            let base1 = [0, 1, 2].map(|i| m[i] + d[i]);
            let apex = [0, 1, 2].map(|i| m[i] + s * e[i]);
            let v = [base0, base1, apex];
            let perm = [
                [0, 1, 2],
                [1, 2, 0],
                [2, 0, 1],
                [0, 2, 1],
                [2, 1, 0],
                [1, 0, 2],
            ][order];
            perm.map(|i| v[i])
        })
}

proptest! {
    #[test]
    fn ties_between_edges_keep_winding_and_corner_order_exact(v in isosceles()) {
        // Two equal edges: the origin is chosen by the tie rule, which must
        // pick the same vertex for every corner order and for the reverse
        // winding, so that the normals are exactly equal or opposite.
        let g = |p: [i64; 3]| dvec(p, 0);
        let (a, b, c) = (g(v[0]), g(v[1]), g(v[2]));
        let n = phong_math::f64::triangle_normal(a, b, c);
        prop_assert_eq!(phong_math::f64::triangle_normal(b, c, a), n, "corner rotation");
        prop_assert_eq!(phong_math::f64::triangle_normal(c, a, b), n, "corner rotation");
        prop_assert_eq!(phong_math::f64::triangle_normal(a, c, b), n.map(|n| -n), "reversed winding");
        let exact = exact_normal_i128(v);
        prop_assert!(max_dd_distance(n.expect("area"), exact) <= EXACT_F64, "{n:?} vs {exact:?}");
        // f32: the rounded coordinates are no longer isosceles, but corner order
        // and winding must still not matter.
        let (a, b, c) = (a.as_vec3(), b.as_vec3(), c.as_vec3());
        let n = triangle_normal(a, b, c);
        prop_assert_eq!(triangle_normal(b, c, a), n, "f32 corner rotation");
        prop_assert_eq!(triangle_normal(a, c, b), n.map(|n| -n), "f32 reversed winding");
    }
}
