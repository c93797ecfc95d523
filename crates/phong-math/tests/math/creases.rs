//! `split_creases`: vertices duplicated along sharp edges only.

use crate::common::cube;
use phong_math::glam::Vec3;
use phong_math::{IndexError, NormalWeighting, split_creases, triangle_normal, vertex_normals};
use proptest::prelude::*;

/// A gently curved height field: no edge sharper than a few degrees.
fn bumpy_grid(n: u32) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f32 / n as f32, j as f32 / n as f32);
            p.push(Vec3::new(x, y, 0.05 * (3.0 * x).sin() * (2.0 * y).cos()));
        }
    }
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            t.push([a, a + 1, a + n + 2]);
            t.push([a, a + n + 2, a + n + 1]);
        }
    }
    (p, t)
}

#[test]
fn cube_splits_into_flat_sides() {
    let (p, t) = cube(0);
    let split = split_creases(&p, &t, 45f32.to_radians()).expect("valid cube");
    assert_eq!(
        split.positions.len(),
        24,
        "each corner belongs to three sides"
    );
    assert_eq!(split.triangles.len(), 12, "triangles are kept");
    let normals = vertex_normals(&split.positions, &split.triangles, NormalWeighting::Uniform)
        .expect("valid");
    for tri in &split.triangles {
        let [a, b, c] = tri.map(|i| split.positions[i as usize]);
        let face = triangle_normal(a, b, c).expect("cube face");
        for &i in tri {
            assert_eq!(normals[i as usize], face, "vertex {i} is flat-shaded");
        }
    }
}

#[test]
fn smooth_mesh_is_unchanged() {
    let (p, t) = bumpy_grid(6);
    let split = split_creases(&p, &t, 30f32.to_radians()).expect("valid grid");
    assert_eq!(split.positions, p, "no vertex added");
    assert_eq!(split.triangles, t, "indices unchanged");
    assert_eq!(
        split.source,
        (0..p.len() as u32).collect::<Vec<_>>(),
        "identity source"
    );
}

#[test]
fn nan_threshold_splits_nothing_and_negative_splits_everything() {
    let (p, t) = cube(0);
    let none = split_creases(&p, &t, f32::NAN).expect("valid");
    assert_eq!(none.positions.len(), 8, "NaN: nothing split");
    let all = split_creases(&p, &t, -1.0).expect("valid");
    assert_eq!(all.positions.len(), 36, "every corner on its own");
}

#[test]
fn opposite_winding_is_a_crease() {
    let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 0.0)];
    // Same plane, second triangle wound the other way: normals at π.
    let split = split_creases(&p, &[[0, 1, 2], [1, 2, 3]], 1.0).expect("valid");
    assert_eq!(split.positions.len(), 6, "the shared edge 1–2 is split");
    assert_eq!(&split.source[4..], &[1, 2], "copies of the shared vertices");
}

#[test]
fn degenerate_faces_neither_join_nor_split() {
    let (mut p, mut t) = cube(0);
    p.push(Vec3::new(2.0, 0.0, 0.0));
    t.push([0, 1, 8]); // collinear: zero area
    let split = split_creases(&p, &t, 45f32.to_radians()).expect("valid");
    assert_eq!(
        split.positions.len(),
        25,
        "24 cube copies + the extra vertex"
    );
    assert_eq!(
        split.triangles[12],
        [0, 1, 8],
        "degenerate face keeps its indices"
    );
}

#[test]
fn out_of_range_is_an_error() {
    let (p, mut t) = cube(0);
    t[5][2] = 8;
    assert_eq!(
        split_creases(&p, &t, 1.0),
        Err(IndexError {
            triangle: 5,
            corner: 2,
            index: 8,
            vertex_count: 8
        }),
        "first bad corner"
    );
}

proptest! {
    #[test]
    fn output_is_a_reindexing_of_the_input(
        heights in proptest::collection::vec(-1.0f32..1.0, 16),
        max_angle in 0.0f32..3.2,
    ) {
        // A 3×3-quad grid with random heights: creases wherever it folds.
        let p: Vec<Vec3> = (0..16).map(|i| Vec3::new((i % 4) as f32, (i / 4) as f32, heights[i])).collect();
        let mut t = Vec::new();
        for j in 0..3u32 {
            for i in 0..3u32 {
                let a = j * 4 + i;
                t.push([a, a + 1, a + 5]);
                t.push([a, a + 5, a + 4]);
            }
        }
        let split = split_creases(&p, &t, max_angle).expect("valid grid");
        prop_assert_eq!(split.positions.len(), split.source.len());
        prop_assert_eq!(&split.positions[..16], &p[..]);
        for (i, &s) in split.source.iter().enumerate() {
            prop_assert_eq!(split.positions[i], p[s as usize]);
        }
        for (old, new) in t.iter().zip(&split.triangles) {
            prop_assert_eq!(old.map(|i| p[i as usize]), new.map(|i| split.positions[i as usize]));
        }
        // Smooth edges are never split: faces that meet across an input edge
        // within the threshold still share that edge's two output vertices.
        // (The converse does not hold: a crease that ends inside a smooth
        // region cannot be opened by duplicating vertices.)
        let n = |t: &[u32; 3]| {
            let [x, y, z] = t.map(|i| p[i as usize]);
            triangle_normal(x, y, z).expect("grid faces are not degenerate")
        };
        for (a, ta) in t.iter().enumerate() {
            for (b, tb) in t.iter().enumerate().skip(a + 1) {
                let shared: Vec<usize> = (0..3).filter(|&k| tb.contains(&ta[k])).collect();
                if shared.len() == 2 && phong_math::angle_between(n(ta), n(tb)) < max_angle - 1e-6 {
                    for k in shared {
                        let kb = tb.iter().position(|&i| i == ta[k]).expect("shared vertex");
                        prop_assert_eq!(split.triangles[a][k], split.triangles[b][kb]);
                    }
                }
            }
        }
    }
}
