//! The sphere generators against the llvmpipe harness' exported meshes, and
//! their geometric invariants.

mod common;

use std::collections::HashMap;

use glam::Vec3;
use phong_raster::{Mesh, icosphere, uv_sphere};
use proptest::prelude::*;

/// The harness prints coordinates with `%.9g`, which round-trips f32, and our
/// generator rounds the same f64 value to f32; the only possible difference is
/// a double rounding (f64 → 9 digits → f32) landing one ULP away. One f32 ULP
/// at |x| ≤ 1 is at most 2⁻²⁴ ≈ 6e-8.
const OBJ_COORD_TOL: f32 = 6e-8;

/// ‖p‖ of an f32-rounded unit vector: each coordinate is within ½ ULP
/// (≤ 2⁻²⁵ for |x| < 1, 2⁻²⁴ at |x| = 1), so ‖p‖ is within about 2⁻²³ of 1.
const UNIT_TOL: f32 = 1.2e-7;

fn assert_matches_obj(mesh: &Mesh, file: &str) {
    let obj = common::read_obj(file);
    assert_eq!(
        mesh.positions.len(),
        obj.positions.len(),
        "{file}: vertex count"
    );
    assert_eq!(
        mesh.triangles.len(),
        obj.triangles.len(),
        "{file}: triangle count"
    );
    for (i, (ours, theirs)) in mesh.positions.iter().zip(&obj.positions).enumerate() {
        let d = (*ours - *theirs).abs().max_element();
        assert!(d <= OBJ_COORD_TOL, "{file}: vertex {i}: {ours} vs {theirs}");
    }
    for (i, (ours, theirs)) in mesh.triangles.iter().zip(&obj.triangles).enumerate() {
        assert_eq!(ours, theirs, "{file}: triangle {i}");
    }
    let normals = mesh
        .normals
        .as_ref()
        .expect("generators provide exact normals");
    assert_eq!(normals.len(), obj.normals.len(), "{file}: normal count");
    for (i, (ours, theirs)) in normals.iter().zip(&obj.normals).enumerate() {
        let d = (*ours - *theirs).abs().max_element();
        assert!(d <= OBJ_COORD_TOL, "{file}: normal {i}: {ours} vs {theirs}");
    }
}

#[test]
fn icosphere_levels_1_to_3_match_the_harness_vertex_by_vertex() {
    for level in 1..=3 {
        assert_matches_obj(&icosphere(level), &format!("icosphere_{level}.obj"));
    }
}

#[test]
fn uv_sphere_16x32_matches_the_harness_vertex_by_vertex() {
    assert_matches_obj(&uv_sphere(16, 32), "uvsphere_16x32.obj");
}

/// Closed, consistently oriented, outward: every directed edge appears once
/// and its reverse once; every face normal points away from the centre; every
/// vertex is used.
fn assert_closed_outward_sphere(mesh: &Mesh, what: &str) {
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    let mut used = vec![false; mesh.positions.len()];
    for t in &mesh.triangles {
        for k in 0..3 {
            *edges.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            used[t[k] as usize] = true;
        }
        let [a, b, c] = t.map(|i| mesh.positions[i as usize].as_dvec3());
        let n = (b - a).cross(c - a);
        assert!(n.length() > 0.0, "{what}: degenerate triangle {t:?}");
        assert!(
            n.dot(a + b + c) > 0.0,
            "{what}: triangle {t:?} faces inwards"
        );
    }
    for (&(i, j), &count) in &edges {
        assert_eq!(count, 1, "{what}: directed edge ({i}, {j}) repeated");
        assert_eq!(
            edges.get(&(j, i)),
            Some(&1),
            "{what}: edge ({i}, {j}) is a border"
        );
    }
    assert!(used.iter().all(|&u| u), "{what}: unused vertex");
    // Euler characteristic of a sphere: V − E + F = 2.
    let (v, e, f) = (mesh.positions.len(), edges.len() / 2, mesh.triangles.len());
    assert_eq!(v + f, e + 2, "{what}: V − E + F ≠ 2");
}

fn assert_unit_with_exact_normals(mesh: &Mesh, what: &str) {
    let normals = mesh
        .normals
        .as_ref()
        .expect("generators provide exact normals");
    assert_eq!(
        normals.len(),
        mesh.positions.len(),
        "{what}: one normal per vertex"
    );
    for (p, n) in mesh.positions.iter().zip(normals) {
        assert!((p.length() - 1.0).abs() <= UNIT_TOL, "{what}: |{p}| ≠ 1");
        assert_eq!(
            p, n,
            "{what}: the exact normal of a unit sphere is the position"
        );
    }
    assert!(mesh.runs.is_empty(), "{what}: one material");
}

#[test]
fn icosahedron_is_level_zero() {
    let m = icosphere(0);
    assert_eq!(
        (m.positions.len(), m.triangles.len()),
        (12, 20),
        "icosahedron counts"
    );
    // All 30 edges of the regular icosahedron have the same length 1/sin(2π/5).
    let edge = 1.0 / (2.0 * std::f64::consts::PI / 5.0).sin();
    for t in &m.triangles {
        for k in 0..3 {
            let d = m.positions[t[k] as usize].as_dvec3()
                - m.positions[t[(k + 1) % 3] as usize].as_dvec3();
            // f32 rounding of the vertices: about 1e-7 per coordinate.
            assert!(
                (d.length() - edge).abs() < 4e-7,
                "edge {} vs {edge}",
                d.length()
            );
        }
    }
    assert_closed_outward_sphere(&m, "icosahedron");
}

#[test]
fn uv_sphere_poles_and_ring_layout() {
    let (rings, segments) = (4, 6);
    let m = uv_sphere(rings, segments);
    assert_eq!(m.positions[0], Vec3::Y, "north pole first");
    assert_eq!(
        *m.positions.last().expect("vertices"),
        Vec3::NEG_Y,
        "south pole last"
    );
    // Ring i = 1, vertex j = 1: θ = π/4, φ = π/3 → (sin θ cos φ, cos θ, −sin θ sin φ).
    let (th, ph) = (std::f32::consts::FRAC_PI_4, std::f32::consts::FRAC_PI_3);
    let want = Vec3::new(th.sin() * ph.cos(), th.cos(), -th.sin() * ph.sin());
    assert!(
        (m.positions[2] - want).abs().max_element() < 1e-6,
        "{} vs {want}",
        m.positions[2]
    );
    assert_closed_outward_sphere(&m, "uv 4x6");
}

#[test]
fn absurd_sizes_are_clamped_without_panicking() {
    let m = uv_sphere(1, 2);
    assert_eq!(
        (m.positions.len(), m.triangles.len()),
        (5, 6),
        "clamped to 2 rings × 3 segments"
    );
    assert_closed_outward_sphere(&m, "uv clamped");
    let m = uv_sphere(u32::MAX, 3);
    assert_eq!(m.positions.len(), 2 + 3 * 2047, "clamped to 2048 rings");
}

proptest! {
    #![proptest_config(common::cases(24))]

    #[test]
    fn icospheres_are_closed_unit_and_outward(level in 0u32..=4) {
        let m = icosphere(level);
        prop_assert_eq!(m.positions.len(), 10 * 4usize.pow(level) + 2);
        prop_assert_eq!(m.triangles.len(), 20 * 4usize.pow(level));
        assert_closed_outward_sphere(&m, &format!("icosphere {level}"));
        assert_unit_with_exact_normals(&m, &format!("icosphere {level}"));
    }

    #[test]
    fn uv_spheres_are_closed_unit_and_outward(rings in 2u32..40, segments in 3u32..40) {
        let m = uv_sphere(rings, segments);
        prop_assert_eq!(m.positions.len() as u32, 2 + segments * (rings - 1));
        prop_assert_eq!(m.triangles.len() as u32, 2 * segments * (rings - 1));
        let what = format!("uv {rings}x{segments}");
        assert_closed_outward_sphere(&m, &what);
        assert_unit_with_exact_normals(&m, &what);
    }
}
