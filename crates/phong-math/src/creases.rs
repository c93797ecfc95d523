//! `split_creases`: duplicate vertices along sharp edges (the lecture's
//! "duplicate the vertices"), so that smooth shading keeps real edges.

use alloc::vec;
use alloc::vec::Vec;

use glam::DVec3;

use crate::error::{IndexError, check_indices};
use crate::real::{Real, Vector, Wide};
use crate::wide;

/// The `f64` kernel: new triangles and, for each vertex appended after the
/// original `positions.len()`, the original vertex it copies.
pub(crate) fn split_creases_wide<T: Wide>(
    positions: &[T],
    triangles: &[[u32; 3]],
    max_angle: f64,
) -> Result<(Vec<[u32; 3]>, Vec<u32>), IndexError> {
    check_indices(triangles, positions.len())?;
    let normals: Vec<Option<DVec3>> = triangles
        .iter()
        .map(|tri| {
            wide::triangle_normal(tri.map(|i| positions[i as usize].wide()), T::EXACT_PRODUCTS)
        })
        .collect();

    // Every edge of every usable face, keyed by its sorted endpoints, with
    // the corner slots of those endpoints in that face.
    let mut edges: Vec<([u32; 2], u32, [u8; 2])> = Vec::with_capacity(3 * triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        if normals[t].is_none() {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let (ka, kb) = (k as u8, ((k + 1) % 3) as u8);
            if a < b {
                edges.push(([a, b], t as u32, [ka, kb]));
            } else {
                edges.push(([b, a], t as u32, [kb, ka]));
            }
        }
    }
    edges.sort_unstable_by_key(|e| (e.0, e.1));

    // Union the corners of faces that meet smoothly across an edge.
    let mut sets = DisjointSets::new(3 * triangles.len());
    let corner = |t: u32, k: u8| 3 * t as usize + k as usize;
    for group in edges.chunk_by(|x, y| x.0 == y.0) {
        for (i, &(_, t1, k1)) in group.iter().enumerate() {
            for &(_, t2, k2) in &group[i + 1..] {
                let (Some(n1), Some(n2)) = (normals[t1 as usize], normals[t2 as usize]) else {
                    continue;
                };
                let angle = wide::angle_between(n1, n2, false).unwrap_or(0.0);
                // A NaN threshold compares as "not a crease": it splits nothing.
                let crease = angle.partial_cmp(&max_angle) == Some(core::cmp::Ordering::Greater);
                if !crease {
                    sets.union(corner(t1, k1[0]), corner(t2, k2[0]));
                    sets.union(corner(t1, k1[1]), corner(t2, k2[1]));
                }
            }
        }
    }

    // Each smooth fan of a vertex becomes one output vertex; the first fan
    // (in corner order) keeps the original index, later fans are appended.
    let n = positions.len();
    let mut used = vec![false; n];
    let mut assigned = vec![u32::MAX; 3 * triangles.len()];
    let mut source = Vec::new();
    let mut out = Vec::with_capacity(triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        let mut new = *tri;
        if normals[t].is_some() {
            for k in 0..3 {
                let root = sets.find(3 * t + k);
                if assigned[root] == u32::MAX {
                    let v = tri[k] as usize;
                    assigned[root] = if used[v] {
                        source.push(tri[k]);
                        // Output meshes beyond 2³² vertices are not supported.
                        (n + source.len() - 1) as u32
                    } else {
                        used[v] = true;
                        tri[k]
                    };
                }
                new[k] = assigned[root];
            }
        }
        // Degenerate faces keep their original indices: they have no area,
        // so which copy they use does not show.
        out.push(new);
    }
    Ok((out, source))
}

/// The body of `split_creases` for both precisions: the output positions,
/// triangles and sources of a `CreaseSplit`.
#[expect(clippy::type_complexity, reason = "the three fields of `CreaseSplit`")]
pub(crate) fn split_creases<V: Vector>(
    positions: &[V],
    triangles: &[[u32; 3]],
    max_angle_rad: V::S,
) -> Result<(Vec<V>, Vec<[u32; 3]>, Vec<u32>), IndexError> {
    let (triangles, copies) = split_creases_wide(positions, triangles, max_angle_rad.to_f64())?;
    let n = positions.len();
    let mut out = Vec::with_capacity(n + copies.len());
    out.extend_from_slice(positions);
    out.extend(copies.iter().map(|&i| positions[i as usize]));
    let source = (0..n as u32).chain(copies.iter().copied()).collect();
    Ok((out, triangles, source))
}

/// Union–find with path halving and union by size.
struct DisjointSets {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl DisjointSets {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] as usize != x {
            let grandparent = self.parent[self.parent[x] as usize];
            self.parent[x] = grandparent;
            x = grandparent as usize;
        }
        x
    }

    fn union(&mut self, a: usize, b: usize) {
        let (mut a, mut b) = (self.find(a), self.find(b));
        if a == b {
            return;
        }
        if self.size[a] < self.size[b] {
            core::mem::swap(&mut a, &mut b);
        }
        self.parent[b] = a as u32;
        self.size[a] += self.size[b];
    }
}

macro_rules! impl_creases {
    ($F:ident, $V:ident) => {
        /// A mesh after [`split_creases`]: vertices duplicated along creases.
        #[derive(Clone, Debug, Default, PartialEq)]
        pub struct CreaseSplit {
            /// The input positions, unchanged and in order, followed by the
            /// copies (`positions[i] == input[source[i]]`).
            pub positions: Vec<$V>,
            /// The input triangles, re-indexed; same count and order.
            pub triangles: Vec<[u32; 3]>,
            /// For every output vertex, the input vertex it copies
            /// (`source[i] == i` for `i < input.len()`).
            pub source: Vec<u32>,
        }

        /// Duplicates vertices along every edge whose dihedral angle exceeds
        /// `max_angle_rad`, so that [`vertex_normals`] keeps real edges sharp
        /// (the lecture's "duplicate the vertices").
        ///
        /// ```text
        /// crease(f, g) ⇔ angle(n̂_f, n̂_g) > max_angle,   angle = atan2(|n̂_f × n̂_g|, n̂_f·n̂_g)
        /// ```
        ///
        /// Around each vertex, faces that share an edge and do not meet at a
        /// crease form one smooth fan; each fan gets its own copy of the
        /// vertex. The first fan (in triangle order) keeps the original index,
        /// so a mesh without creases comes back unchanged. Face normals follow
        /// the winding (counter-clockwise, [`triangle_normal`]): two faces of
        /// opposite winding meet at ≈ π and are split. Edges shared by more
        /// than two faces are tested pairwise. Degenerate faces neither join
        /// nor split fans, and keep their original indices. A NaN threshold
        /// splits nothing; a negative one splits every edge.
        ///
        /// Typical thresholds: 30°–60° (`0.5`–`1.0` rad). Face normals and
        /// angles are computed in `f64`.
        ///
        /// # Errors
        ///
        /// [`IndexError`] for the first out-of-range index; nothing is
        /// computed then.
        ///
        /// # Error bound
        ///
        /// Dihedral angles are within 4·10⁻¹⁶ rad of those of the exact face
        /// normals, so only edges within that of the threshold can go either
        /// way.
        pub fn split_creases(
            positions: &[$V],
            triangles: &[[u32; 3]],
            max_angle_rad: $F,
        ) -> Result<CreaseSplit, IndexError> {
            let (positions, triangles, source) =
                $crate::creases::split_creases(positions, triangles, max_angle_rad)?;
            Ok(CreaseSplit {
                positions,
                triangles,
                source,
            })
        }
    };
}
pub(crate) use impl_creases;
