//! Unit spheres: the icosphere and the UV sphere of the scene format.
//!
//! Both generators reproduce, vertex for vertex and triangle for triangle, the
//! layout of the llvmpipe reference harness (`icosphere()` and `uvsphere()` in
//! its `gl_reference.py`, including the final orientation check), so that a
//! scene renders the same triangles on both sides. Positions are computed in
//! f64 and rounded once to f32; the normals are the exact sphere normals
//! (equal to the f64 positions, rounded the same way).

use std::collections::HashMap;

use glam::{DVec3, Vec3};

use crate::scene::Mesh;

/// Largest icosphere level [`icosphere`] builds; larger levels are clamped to it.
///
/// Level 10 has 10 485 762 vertices and 20 971 520 triangles (about 0.5 GB
/// of mesh, plus a transient edge map): the largest mesh worth building on
/// purpose. Level 16 would overflow `u32` vertex indices.
const ICOSPHERE_MAX_LEVEL: u32 = 10;

/// Smallest number of latitude bands of a UV sphere (two pole fans).
const UV_SPHERE_MIN_RINGS: u32 = 2;
/// Largest number of latitude bands of a UV sphere.
const UV_SPHERE_MAX_RINGS: u32 = 2048;
/// Smallest number of vertices per ring of a UV sphere (a triangular prism).
const UV_SPHERE_MIN_SEGMENTS: u32 = 3;
/// Largest number of vertices per ring of a UV sphere.
const UV_SPHERE_MAX_SEGMENTS: u32 = 4096;

/// The unit icosphere of the scene format: an icosahedron whose triangles are
/// split in four `level` times, each new edge midpoint pushed onto the sphere.
///
/// ```text
/// vertices  V(L) = 10·4ᴸ + 2
/// triangles F(L) = 20·4ᴸ
/// level 0: the 12 vertices (±1, ±t, 0), (0, ±1, ±t), (±t, 0, ±1) / √(1 + t²),
///          t = (1 + √5)/2, and the 20 faces of the harness, in its order
/// level L+1: every face (a, b, c) becomes (a, ab, ca), (b, bc, ab),
///          (c, ca, bc), (ab, bc, ca), where ab = (a + b)/‖a + b‖ is appended
///          the first time the edge {a, b} is met
/// ```
///
/// Triangles are counter-clockwise seen from outside (the harness flips all
/// of them if the signed volume comes out negative; so does this function).
/// `normals` holds the exact sphere normal of every vertex, which is its
/// position; `runs` is empty (material 0).
///
/// Positions and normals are computed in f64 and rounded once to f32, so each
/// coordinate is within ½ ULP (f32) of the exact f64 construction, and
/// `|‖p‖ − 1| ≤ 2⁻²³` (checked by the tests against the harness' exported OBJ
/// files, vertex by vertex and face by face).
///
/// Levels above 10 (21 million triangles) are clamped to 10; this function
/// never panics and allocates at most that mesh.
///
/// # Example
///
/// ```
/// let mesh = phong_raster::icosphere(1);
/// assert_eq!(mesh.positions.len(), 42);
/// assert_eq!(mesh.triangles.len(), 80);
/// ```
#[must_use]
pub fn icosphere(level: u32) -> Mesh {
    let level = level.min(ICOSPHERE_MAX_LEVEL);
    let t = (1.0 + 5.0f64.sqrt()) / 2.0;
    let corners = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let final_vertices = 10 * 4usize.pow(level) + 2;
    let mut verts: Vec<DVec3> = Vec::with_capacity(final_vertices);
    verts.extend(corners.iter().map(|&c| unit(DVec3::from_array(c))));
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        // Every edge is shared by two faces: 3F/2 midpoints per level.
        let mut cache: HashMap<(u32, u32), u32> = HashMap::with_capacity(faces.len() * 3 / 2);
        let mut mid = |i: u32, j: u32, verts: &mut Vec<DVec3>| -> u32 {
            let key = (i.min(j), i.max(j));
            *cache.entry(key).or_insert_with(|| {
                let m = verts[i as usize] + verts[j as usize];
                verts.push(unit(m));
                // At most 10·4¹⁰ + 2 < 2³² vertices (level is clamped).
                u32::try_from(verts.len() - 1).unwrap_or(u32::MAX)
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for &[a, b, c] in &faces {
            let ab = mid(a, b, &mut verts);
            let bc = mid(b, c, &mut verts);
            let ca = mid(c, a, &mut verts);
            next.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    finish(&verts, faces)
}

/// The unit UV sphere of the scene format: poles on ±y, `rings` latitude
/// bands, `segments` vertices per ring.
///
/// ```text
/// vertex 0              north pole (0, 1, 0)
/// vertex 1 + (i−1)·S + j  i = 1 … R−1, j = 0 … S−1:
///                       θ = π·i/R, φ = 2π·j/S,
///                       (sin θ·cos φ, cos θ, −sin θ·sin φ)
/// last vertex           south pole (0, −1, 0)
/// vertices  2 + S·(R − 1),  triangles 2·S·(R − 1)
/// faces: the north fan (0, r(1, j), r(1, j+1)); for each band i = 1 … R−2
///        the quads a = r(i, j), b = r(i+1, j), c = r(i+1, j+1), d = r(i, j+1)
///        as (a, b, c), (a, c, d); the south fan (south, r(R−1, j+1), r(R−1, j)),
///        with r(i, j) = 1 + (i−1)·S + (j mod S)
/// ```
///
/// This is `uvsphere(stacks = R, slices = S)` of the llvmpipe harness, in the
/// same order. Seam vertices are shared, the poles are fans, no triangle is
/// degenerate. Triangles are counter-clockwise seen from outside; `normals`
/// holds the exact sphere normals (the positions); `runs` is empty.
///
/// Positions and normals are computed in f64 and rounded once to f32 (each
/// coordinate within ½ ULP of the f64 construction; the tests check them
/// against the harness' exported OBJ file).
///
/// `rings` is clamped to 2 ..= 2048 and `segments` to 3 ..= 4096 (fewer do
/// not make a closed surface; more are over 16 million triangles); this
/// function never panics.
///
/// # Example
///
/// ```
/// let mesh = phong_raster::uv_sphere(16, 32);
/// assert_eq!(mesh.positions.len(), 2 + 32 * 15);
/// assert_eq!(mesh.triangles.len(), 2 * 32 * 15);
/// ```
#[must_use]
pub fn uv_sphere(rings: u32, segments: u32) -> Mesh {
    let stacks = rings.clamp(UV_SPHERE_MIN_RINGS, UV_SPHERE_MAX_RINGS);
    let slices = segments.clamp(UV_SPHERE_MIN_SEGMENTS, UV_SPHERE_MAX_SEGMENTS);
    let mut verts = Vec::with_capacity(2 + (slices * (stacks - 1)) as usize);
    verts.push(DVec3::Y);
    for i in 1..stacks {
        // Same operation order as the harness: (π·i)/R, (2π·j)/S.
        let th = std::f64::consts::PI * f64::from(i) / f64::from(stacks);
        let (st, ct) = th.sin_cos();
        for j in 0..slices {
            let ph = 2.0 * std::f64::consts::PI * f64::from(j) / f64::from(slices);
            let (sp, cp) = ph.sin_cos();
            verts.push(DVec3::new(st * cp, ct, -st * sp));
        }
    }
    verts.push(DVec3::NEG_Y);
    let south = slices * (stacks - 1) + 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * slices + (j % slices);
    let mut faces = Vec::with_capacity((2 * slices * (stacks - 1)) as usize);
    for j in 0..slices {
        faces.push([0, ring(1, j), ring(1, j + 1)]);
    }
    for i in 1..stacks - 1 {
        for j in 0..slices {
            let (a, b, c, d) = (
                ring(i, j),
                ring(i + 1, j),
                ring(i + 1, j + 1),
                ring(i, j + 1),
            );
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    for j in 0..slices {
        faces.push([south, ring(stacks - 1, j + 1), ring(stacks - 1, j)]);
    }
    finish(&verts, faces)
}

/// `v / ‖v‖` in f64, as the harness does (`v / np.linalg.norm(v)`).
fn unit(v: DVec3) -> DVec3 {
    v / v.dot(v).sqrt()
}

/// Applies the harness' `_orient_outward` (flip every face if the signed
/// volume `Σ a·(b × c) / 6` is negative) and rounds to an f32 mesh whose
/// normals are the positions.
fn finish(verts: &[DVec3], mut faces: Vec<[u32; 3]>) -> Mesh {
    let volume: f64 = faces
        .iter()
        .map(|&[a, b, c]| {
            let (a, b, c) = (verts[a as usize], verts[b as usize], verts[c as usize]);
            a.dot(b.cross(c))
        })
        .sum::<f64>()
        / 6.0;
    if volume < 0.0 {
        for f in &mut faces {
            f.swap(1, 2);
        }
    }
    let positions: Vec<Vec3> = verts.iter().map(|v| v.as_vec3()).collect();
    Mesh {
        normals: Some(positions.clone()),
        positions,
        triangles: faces,
        runs: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn icosphere_counts_follow_the_formula() {
        for level in 0..=4 {
            let m = icosphere(level);
            assert_eq!(
                m.positions.len(),
                10 * 4usize.pow(level) + 2,
                "level {level}"
            );
            assert_eq!(m.triangles.len(), 20 * 4usize.pow(level), "level {level}");
        }
    }

    #[test]
    fn degenerate_uv_sizes_are_clamped_not_panicking() {
        let m = uv_sphere(0, 0);
        assert_eq!(m.positions.len(), 2 + 3, "clamped to 2 rings, 3 segments");
        assert_eq!(m.triangles.len(), 2 * 3, "clamped to 2 rings, 3 segments");
    }
}
