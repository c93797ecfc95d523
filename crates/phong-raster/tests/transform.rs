//! `Transform`: the scene format's `p′ = T + Rz·Ry·Rx·(s·p)`.

use approx::assert_relative_eq;
use glam::{DVec3, Vec3};
use phong_raster::{Mesh, Transform};
use proptest::prelude::*;

/// f64 rotations by angles reduced to [−45°, 45°]: a few ULP (≈ 1e-16) per
/// entry, and |p| ≤ 1e3 in the properties below, so 1e-12 leaves a margin.
const F64_TOL: f64 = 1e-12;

/// One f32 rounding of a coordinate of magnitude ≤ 4: ½ ULP = 2⁻²² ≈ 2.4e-7.
const F32_ROUND_TOL: f32 = 2.5e-7;

fn rot(deg: [f64; 3]) -> Transform {
    Transform {
        rotate_deg: DVec3::from_array(deg),
        ..Transform::default()
    }
}

/// The rotation by `deg` takes `from` exactly to `to` (`what` names it).
fn assert_rotates(deg: [f64; 3], from: DVec3, to: DVec3, what: &str) {
    assert_eq!(rot(deg).transform_point(from), to, "{what}");
}

/// Rodrigues' rotation formula about a unit axis, written independently of
/// the matrix product under test: v cos θ + (k × v) sin θ + k (k·v)(1 − cos θ).
fn rodrigues(axis: DVec3, deg: f64, v: DVec3) -> DVec3 {
    let (s, c) = deg.to_radians().sin_cos();
    v * c + axis.cross(v) * s + axis * axis.dot(v) * (1.0 - c)
}

#[test]
fn ry_90_maps_x_to_minus_z() {
    // The harness' self-test [5]: right-hand rule about +y.
    assert_rotates([0.0, 90.0, 0.0], DVec3::X, DVec3::NEG_Z, "Ry(90°)·x");
}

#[test]
fn rotations_are_about_fixed_axes_x_then_y_then_z() {
    // [90, 90, 0]: Rx takes +y to +z, then Ry takes +z to +x.
    assert_rotates([90.0, 90.0, 0.0], DVec3::Y, DVec3::X, "[90, 90, 0]·y");
    assert_rotates([90.0, 0.0, 0.0], DVec3::Y, DVec3::Z, "Rx(90°)·y");
    assert_rotates([0.0, 0.0, 90.0], DVec3::X, DVec3::Y, "Rz(90°)·x");
    // [0, 90, 90]: Ry takes +x to −z, Rz leaves z.
    assert_rotates([0.0, 90.0, 90.0], DVec3::X, DVec3::NEG_Z, "[0, 90, 90]·x");
}

#[test]
fn default_is_the_identity() {
    let mut m = phong_raster::icosphere(1);
    let before = m.clone();
    Transform::default().apply(&mut m);
    assert_eq!(m, before, "identity transform changes nothing");
}

#[test]
fn scale_then_rotate_then_translate() {
    let t = Transform {
        scale: 2.0,
        rotate_deg: DVec3::new(0.0, 0.0, 90.0),
        translate: DVec3::new(10.0, 0.0, 0.0),
    };
    // 2·x → Rz(90°) → 2·y → + T.
    assert_eq!(
        t.transform_point(DVec3::X),
        DVec3::new(10.0, 2.0, 0.0),
        "T + R(s·p)"
    );
}

#[test]
fn negative_scale_keeps_outward_normals_and_front_faces() {
    let mut m = phong_raster::icosphere(1);
    Transform {
        scale: -1.0,
        ..Transform::default()
    }
    .apply(&mut m);
    let normals = m.normals.as_ref().expect("normals kept");
    for (p, n) in m.positions.iter().zip(normals) {
        assert!(p.dot(*n) > 0.99, "normal {n} at {p} must stay outward");
    }
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        assert!(
            (b - a).cross(c - a).dot(a + b + c) > 0.0,
            "triangle {t:?} must stay counter-clockwise from outside"
        );
    }
}

#[test]
fn zero_normals_stay_zero_and_nothing_is_nan() {
    let mut m = Mesh {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        normals: Some(vec![Vec3::ZERO, Vec3::Z, Vec3::Z]),
        triangles: vec![[0, 1, 2]],
        runs: Vec::new(),
    };
    rot([30.0, 40.0, 50.0]).apply(&mut m);
    let normals = m.normals.expect("normals kept");
    assert_eq!(
        normals[0],
        Vec3::ZERO,
        "a zero normal marks a vertex without a usable face"
    );
    assert!(
        m.positions.iter().chain(&normals).all(|v| v.is_finite()),
        "no NaN for finite input"
    );
}

fn angle() -> impl Strategy<Value = f64> {
    -720.0f64..720.0
}

fn point() -> impl Strategy<Value = DVec3> {
    (-1e3f64..1e3, -1e3f64..1e3, -1e3f64..1e3).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    #[test]
    fn the_product_equals_three_rodrigues_rotations(a in angle(), b in angle(), c in angle(), p in point()) {
        let got = rot([a, b, c]).transform_point(p);
        let want = rodrigues(DVec3::Z, c, rodrigues(DVec3::Y, b, rodrigues(DVec3::X, a, p)));
        prop_assert!((got - want).length() <= F64_TOL * (1.0 + p.length()), "{got} vs {want}");
    }

    #[test]
    fn rotations_are_orthonormal_with_determinant_one(a in angle(), b in angle(), c in angle()) {
        let r = rot([a, b, c]).rotation();
        assert_relative_eq!(r.determinant(), 1.0, epsilon = F64_TOL);
        let rtr = r.transpose() * r;
        for (i, col) in rtr.to_cols_array().iter().enumerate() {
            let want = if i % 4 == 0 { 1.0 } else { 0.0 };
            prop_assert!((col - want).abs() <= F64_TOL, "RᵀR[{}] = {}", i, col);
        }
    }

    #[test]
    fn apply_rounds_the_f64_transform_once(
        a in angle(), b in angle(), c in angle(),
        s in 0.1f64..2.0,
        t in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
    ) {
        let tr = Transform { scale: s, rotate_deg: DVec3::new(a, b, c), translate: DVec3::new(t.0, t.1, t.2) };
        let mut m = phong_raster::uv_sphere(5, 7);
        let before = m.clone();
        tr.apply(&mut m);
        let normals = m.normals.as_ref().expect("normals kept");
        for ((p0, p1), n1) in before.positions.iter().zip(&m.positions).zip(normals) {
            let want = tr.transform_point(p0.as_dvec3()).as_vec3();
            prop_assert!((*p1 - want).abs().max_element() <= F32_ROUND_TOL, "{} vs {}", p1, want);
            // Uniform scale: the rotated exact normal is the direction from the
            // new centre T to the point.
            let radial = (p1.as_dvec3() - tr.translate).normalize().as_vec3();
            prop_assert!((*n1 - radial).abs().max_element() <= 1e-5, "{} vs {}", n1, radial);
            prop_assert!((n1.length() - 1.0).abs() <= 2.0 * F32_ROUND_TOL, "|n| = {}", n1.length());
        }
        prop_assert_eq!(&m.triangles, &before.triangles);
    }
}
