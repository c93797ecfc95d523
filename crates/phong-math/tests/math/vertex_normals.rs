//! `vertex_normals`: the four weightings, degenerate input, errors.

use crate::common;

use common::{cube, max_abs_diff, max_ulps_f32, rotation, unit_dvec3};
use phong_math::glam::{DVec3, Vec3};
use phong_math::{IndexError, NormalWeighting, vertex_normals};
use proptest::prelude::*;

const ALL: [NormalWeighting; 4] = [
    NormalWeighting::Uniform,
    NormalWeighting::Area,
    NormalWeighting::Angle,
    NormalWeighting::Max,
];

/// Planar fans are built in f64 and rounded to f32, which lifts each point
/// off the plane by up to ½ ulp (6e-8 at radius 1); the face normals then
/// tilt by about that over the fan's smallest edge (≥ 0.05): ≲ 2e-6.
const PLANAR_F32: f64 = 5e-6;
/// f64 planar fans: the same argument with ε = 2⁻⁵².
const PLANAR_F64: f64 = 1e-13;
/// Max weighting on a sphere is exact in exact arithmetic; what remains is
/// the rounding of the sphere points (ε) amplified by the fan's shape.
const SPHERE_F64: f64 = 1e-12;

/// A fan of `k` triangles around `centre` in the plane with unit normal `n`.
fn planar_fan(n: DVec3, centre: DVec3, radii: &[f64]) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let (u, v) = n.any_orthonormal_pair();
    let k = radii.len();
    let mut positions = vec![centre];
    for (i, r) in radii.iter().enumerate() {
        let phi = core::f64::consts::TAU * i as f64 / k as f64;
        positions.push(centre + (u * phi.cos() + v * phi.sin()) * *r);
    }
    let triangles = (0..k as u32)
        .map(|i| [0, 1 + i, 1 + (i + 1) % k as u32])
        .collect();
    (positions, triangles)
}

fn to_f32(p: &[DVec3]) -> Vec<Vec3> {
    p.iter().map(|v| v.as_vec3()).collect()
}

proptest! {
    #[test]
    fn planar_fan_gives_the_plane_normal(
        n in unit_dvec3(),
        centre in proptest::array::uniform3(-10.0f64..10.0),
        radii in proptest::collection::vec(0.2f64..2.0, 3..9),
    ) {
        let (p, t) = planar_fan(n, DVec3::from(centre), &radii);
        for w in ALL {
            for v in phong_math::f64::vertex_normals(&p, &t, w).expect("valid indices") {
                prop_assert!(max_abs_diff(v, n) <= PLANAR_F64, "{w:?}: {v} vs {n}");
            }
            for v in vertex_normals(&to_f32(&p), &t, w).expect("valid indices") {
                prop_assert!(max_abs_diff(v.as_dvec3(), n) <= PLANAR_F32, "{w:?}: {v} vs {n}");
            }
        }
    }

    #[test]
    fn max_weighting_is_exact_on_a_sphere(
        q in rotation(),
        ring in proptest::collection::vec((0.05f64..0.6, 0.2f64..1.0), 3..8),
    ) {
        // A vertex at the pole and a ring of neighbours at random heights,
        // every point on the unit sphere, then rotated.
        let k = ring.len();
        let pole = DVec3::Z;
        let mut positions = vec![pole];
        for (i, &(polar, jitter)) in ring.iter().enumerate() {
            let phi = core::f64::consts::TAU * (i as f64 + 0.4 * jitter) / k as f64;
            positions.push(DVec3::new(polar.sin() * phi.cos(), polar.sin() * phi.sin(), polar.cos()));
        }
        let positions: Vec<DVec3> = positions.into_iter().map(|p| q * p).collect();
        let triangles: Vec<[u32; 3]> = (0..k as u32).map(|i| [0, 1 + i, 1 + (i + 1) % k as u32]).collect();
        let n = phong_math::f64::vertex_normals(&positions, &triangles, NormalWeighting::Max)
            .expect("valid indices")[0];
        prop_assert!(max_abs_diff(n, q * pole) <= SPHERE_F64, "{n} vs {}", q * pole);
    }

    #[test]
    fn f32_is_the_rounded_f64_result(
        pts in proptest::collection::vec(proptest::array::uniform3(-1.0f32..1.0), 4..12),
        tris in proptest::collection::vec(proptest::array::uniform3(0u32..4), 1..12),
        scale_exp in -30i32..=30,
    ) {
        let s = 10f32.powi(scale_exp);
        let p: Vec<Vec3> = pts.iter().map(|a| Vec3::from(*a) * s).collect();
        let wide: Vec<DVec3> = p.iter().map(|v| v.as_dvec3()).collect();
        for w in ALL {
            let single = vertex_normals(&p, &tris, w).expect("indices below 4");
            let double = phong_math::f64::vertex_normals(&wide, &tris, w).expect("indices below 4");
            for (a, b) in single.iter().zip(&double) {
                // Unit or exactly zero, never NaN; f32 is f64 rounded (≤ ½ ulp, 1 ulp bound).
                prop_assert!(*a == Vec3::ZERO || (a.length() - 1.0).abs() <= 2.0 * f32::EPSILON, "{a}");
                prop_assert!(max_ulps_f32(*a, *b) <= 1.0, "{w:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn never_nan_with_broken_input(
        pts in proptest::collection::vec(
            proptest::array::uniform3(prop_oneof![
                4 => -1.0f32..1.0,
                1 => Just(f32::NAN),
                1 => Just(f32::INFINITY),
                1 => Just(0.0f32),
            ]),
            3..8,
        ),
        tris in proptest::collection::vec(proptest::array::uniform3(0u32..3), 0..10),
    ) {
        let p: Vec<Vec3> = pts.iter().map(|a| Vec3::from(*a)).collect();
        for w in ALL {
            for v in vertex_normals(&p, &tris, w).expect("indices below 3") {
                prop_assert!(v == Vec3::ZERO || (v.length() - 1.0).abs() <= 2.0 * f32::EPSILON, "{v}");
            }
        }
    }
}

#[test]
fn cube_corner_with_angle_weighting() {
    let expected = -Vec3::ONE.as_dvec3().normalize();
    for diagonals in 0..64 {
        let (p, t) = cube(diagonals);
        let n = vertex_normals(&p, &t, NormalWeighting::Angle).expect("valid cube")[0];
        assert!(
            max_ulps_f32(n, expected) <= 1.0,
            "diagonals {diagonals:06b}: {n}"
        );
        // Every corner is the normalised sum of its three sides' normals.
        for (i, v) in vertex_normals(&p, &t, NormalWeighting::Angle)
            .expect("valid cube")
            .iter()
            .enumerate()
        {
            let corner = p[i].as_dvec3() * 2.0 - DVec3::ONE;
            assert!(
                max_ulps_f32(*v, corner.normalize()) <= 1.0,
                "corner {i}: {v}"
            );
        }
    }
    // Uniform weighting is not triangulation-independent: with side 0 split
    // the other way, it touches the origin once while the others touch it twice.
    let (p, t) = cube(1);
    let n = vertex_normals(&p, &t, NormalWeighting::Uniform).expect("valid cube")[0];
    assert!(
        max_abs_diff(n.as_dvec3(), expected) > 0.1,
        "uniform at the origin corner: {n}"
    );
}

#[test]
fn cancelling_faces_give_exactly_zero() {
    let p = [
        Vec3::new(0.1, 0.2, 0.3),
        Vec3::new(1.3, -0.4, 0.2),
        Vec3::new(-0.2, 0.9, 1.1),
    ];
    // A triangle and its reversed copy, also with the copy's corners rotated.
    for t in [[[0, 1, 2], [0, 2, 1]], [[0, 1, 2], [1, 0, 2]]] {
        for w in ALL {
            assert_eq!(
                vertex_normals(&p, &t, w).expect("valid"),
                vec![Vec3::ZERO; 3],
                "{t:?} {w:?}"
            );
        }
    }
}

#[test]
fn zero_area_neighbour_changes_nothing() {
    let p = vec![
        Vec3::ZERO,
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.2),
        Vec3::new(-1.0, 0.1, 0.0),
        Vec3::new(2.0, 0.0, 0.0), // collinear with 0 and 1
    ];
    let good = vec![[0, 1, 2], [0, 2, 3]];
    let mut with_sliver = good.clone();
    with_sliver.push([0, 4, 1]);
    with_sliver.push([2, 2, 3]);
    for w in ALL {
        let a = vertex_normals(&p, &good, w).expect("valid");
        let b = vertex_normals(&p, &with_sliver, w).expect("valid");
        assert_eq!(&a[..4], &b[..4], "{w:?}");
        assert_eq!(
            b[4],
            Vec3::ZERO,
            "{w:?}: vertex 4 has only a degenerate face"
        );
    }
}

#[test]
fn isolated_vertices_and_empty_meshes_give_zero() {
    let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
    let n = vertex_normals(&p, &[[0, 1, 2]], NormalWeighting::Area).expect("valid");
    assert_eq!(
        n,
        vec![Vec3::Z, Vec3::Z, Vec3::Z, Vec3::ZERO],
        "vertex 3 is unused"
    );
    assert_eq!(
        vertex_normals(&[], &[], NormalWeighting::Max),
        Ok(vec![]),
        "empty mesh"
    );
}

#[test]
fn out_of_range_index_is_an_error() {
    let p = [Vec3::ZERO, Vec3::X, Vec3::Y];
    let err = vertex_normals(&p, &[[0, 1, 2], [2, 3, 0]], NormalWeighting::Angle).unwrap_err();
    assert_eq!(
        err,
        IndexError {
            triangle: 1,
            corner: 1,
            index: 3,
            vertex_count: 3
        },
        "first bad corner"
    );
    assert!(
        err.to_string()
            .contains("triangle 1, corner 1: vertex index 3"),
        "{err}"
    );
    let err = vertex_normals(&[], &[[0, 0, 0]], NormalWeighting::Uniform).unwrap_err();
    assert!(
        err.to_string()
            .ends_with("(the mesh has 0 vertices, so no index is valid)"),
        "{err}"
    );
    let err =
        phong_math::f64::vertex_normals(&[DVec3::ZERO], &[[0, 0, u32::MAX]], NormalWeighting::Max)
            .unwrap_err();
    assert_eq!(err.index, u32::MAX, "f64 path reports too");
}

#[test]
fn uniform_is_the_lecture_formula() {
    // Independent reference: N = Σ N̂ᵢ with the textbook normal, then normalise.
    let p = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.1, 0.0),
        DVec3::new(0.2, 1.0, 0.3),
        DVec3::new(-1.0, 0.2, 0.5),
        DVec3::new(0.1, -1.0, 0.4),
    ];
    let t = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]];
    let mut sum = DVec3::ZERO;
    for f in t {
        let [a, b, c] = f.map(|i| p[i as usize]);
        sum += (b - a).cross(c - a).normalize();
    }
    let n = phong_math::f64::vertex_normals(&p, &t, NormalWeighting::Uniform).expect("valid")[0];
    assert!(
        max_abs_diff(n, sum.normalize()) <= 4.0 * f64::EPSILON,
        "{n}"
    );
}

#[test]
fn extreme_scales_keep_every_weighting() {
    let (p, t) = cube(0b101010);
    let reference: Vec<Vec<Vec3>> = ALL
        .iter()
        .map(|&w| vertex_normals(&p, &t, w).expect("valid"))
        .collect();
    for s in [2f32.powi(-120), 2f32.powi(100)] {
        let q: Vec<Vec3> = p.iter().map(|v| *v * s).collect();
        for (w, r) in ALL.iter().zip(&reference) {
            assert_eq!(
                &vertex_normals(&q, &t, *w).expect("valid"),
                r,
                "{w:?} at scale {s}"
            );
        }
    }
    let pd: Vec<DVec3> = p
        .iter()
        .map(|v| v.as_dvec3() * 1e300 + DVec3::splat(1e303))
        .collect();
    for (w, r) in ALL.iter().zip(&reference) {
        let n = phong_math::f64::vertex_normals(&pd, &t, *w).expect("valid");
        for (a, b) in n.iter().zip(r) {
            assert!(max_abs_diff(*a, b.as_dvec3()) <= 1e-7, "{w:?}: {a} vs {b}");
        }
    }
}

#[test]
fn faces_far_below_the_mesh_extent_fall_back_to_uniform_weights() {
    // A huge triangle (2⁶⁰⁰) and a tiny one (2⁻³⁰⁰) in one f64 mesh: in units of
    // the mesh's extent the tiny face's area (2⁻¹⁸⁰⁰) and Max weight underflow
    // to 0, so its vertices use uniform weights: its own face normal, −y.
    let (big, tiny) = (2f64.powi(600), 2f64.powi(-300));
    let positions = [
        DVec3::new(big, 0.0, 0.0),
        DVec3::new(0.0, big, 0.0),
        DVec3::new(big, big, 0.0),
        DVec3::ZERO,
        DVec3::new(tiny, 0.0, 0.0),
        DVec3::new(0.0, 0.0, tiny),
    ];
    let triangles = [[0, 2, 1], [3, 4, 5]];
    for weighting in [
        NormalWeighting::Area,
        NormalWeighting::Max,
        NormalWeighting::Angle,
    ] {
        let n = phong_math::f64::vertex_normals(&positions, &triangles, weighting).expect("valid");
        for (i, expected) in [
            (0, DVec3::Z),
            (3, -DVec3::Y),
            (4, -DVec3::Y),
            (5, -DVec3::Y),
        ] {
            assert!(
                (n[i] - expected).abs().max_element() <= 4.0 * f64::EPSILON,
                "{weighting:?} vertex {i}: {}",
                n[i]
            );
        }
    }
}

#[test]
fn cancellation_threshold_is_16_epsilon_times_the_weights() {
    // Two faces sharing the vertices 0 and 1, folded back onto each other:
    // normals +z and (0, z, −1)/√(1 + z²), so the uniform sum at a shared vertex
    // has length ≈ z against Σw = 2 faces: ZERO when z ≤ 16ε·2 = 7.1e-15.
    let normal_at_shared = |z: f64| {
        let positions = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(0.0, 1.0, z)];
        let n = phong_math::f64::vertex_normals(
            &positions,
            &[[0, 1, 2], [0, 3, 1]],
            NormalWeighting::Uniform,
        )
        .expect("valid");
        n[0]
    };
    assert_eq!(
        normal_at_shared(4e-15),
        DVec3::ZERO,
        "below the threshold: cancelled"
    );
    let n = normal_at_shared(1e-13);
    assert!(
        (n - DVec3::Y).abs().max_element() <= 1e-2,
        "above it: the direction of the remainder, +y: {n}"
    );
}
