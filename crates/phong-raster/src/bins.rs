//! Which triangles of a setup chunk touch each tile.

use crate::setup::{SetupTri, TILE};

/// The local indices of a chunk's triangles whose bounding box touches each
/// tile (row-major), in submission order, as one flat list: a counting sort
/// of the triangles' tile rectangles by tile. Three allocations per chunk
/// and frame, where a growable list per tile made thousands (an
/// 81,920-triangle mesh at 1080p: ten chunks of 2,040 tiles).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Bins {
    /// Where each tile's list starts in `items`; one more entry than tiles,
    /// the last being `items.len()`.
    start: Vec<u32>,
    /// Every tile's list, one after the other.
    items: Vec<u16>,
}

impl Bins {
    /// The bins of `tris` (local index = position, < 2¹⁶) over a grid of
    /// `tiles_x`×`tiles_y` tiles; every bounding box must lie inside the
    /// frame the grid covers.
    pub(crate) fn of(tris: &[SetupTri], tiles_x: usize, tiles_y: usize) -> Bins {
        let tiles = tiles_x * tiles_y;
        // Setup clamps every box to the frame, so its tiles are in the grid.
        let rect = |t: &SetupTri| {
            let [x0, y0, x1, y1] = t.bbox.map(|c| c.unsigned_abs() as usize / TILE as usize);
            (x0..=x1, y0..=y1)
        };
        let mut start = vec![0u32; tiles + 1];
        for t in tris {
            let (xs, ys) = rect(t);
            for ty in ys {
                for tx in xs.clone() {
                    start[ty * tiles_x + tx + 1] += 1;
                }
            }
        }
        for k in 1..=tiles {
            start[k] += start[k - 1];
        }
        let mut next = start[..tiles].to_vec();
        let mut items = vec![0u16; start[tiles] as usize];
        for (l, t) in tris.iter().enumerate() {
            let l = u16::try_from(l).unwrap_or(u16::MAX);
            let (xs, ys) = rect(t);
            for ty in ys {
                for tx in xs.clone() {
                    let at = &mut next[ty * tiles_x + tx];
                    items[*at as usize] = l;
                    *at += 1;
                }
            }
        }
        Bins { start, items }
    }

    /// The triangles touching tile `tile`, in submission order (none for a
    /// tile outside the grid).
    #[inline(always)]
    pub(crate) fn get(&self, tile: usize) -> &[u16] {
        match (self.start.get(tile), self.start.get(tile + 1)) {
            (Some(&a), Some(&b)) => &self.items[a as usize..b as usize],
            _ => &[],
        }
    }

    /// The number of (triangle, tile) entries.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.items.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge::Edge;
    use crate::setup::{Payload, Plane};
    use proptest::prelude::*;

    fn boxed(bbox: [i32; 4]) -> SetupTri {
        let e = Edge { a: 0, b: 0, c: 0 };
        SetupTri {
            edges: [e; 3],
            bbox,
            z: Plane::default(),
            q: Plane::default(),
            qb1: Plane::default(),
            qb2: Plane::default(),
            payload: Payload::Flat(glam::Vec3::ZERO),
        }
    }

    proptest! {
        /// Each tile's list is exactly the triangles whose box touches it, in
        /// index order: the lists a push per (triangle, tile) in submission
        /// order would build.
        #[test]
        fn bins_list_the_triangles_touching_each_tile(
            (tiles_x, tiles_y) in (1usize..6, 1usize..6),
            boxes in prop::collection::vec((0i32..192, 0i32..192, 0i32..64, 0i32..64), 0..40),
        ) {
            let t = TILE;
            #[expect(clippy::cast_possible_truncation, clippy::cast_possible_wrap, reason = "small")]
            let (w, h) = ((tiles_x as i32) * t, (tiles_y as i32) * t);
            let tris: Vec<SetupTri> = boxes
                .iter()
                .map(|&(x, y, dx, dy)| {
                    let (x0, y0) = (x % w, y % h);
                    boxed([x0, y0, (x0 + dx).min(w - 1), (y0 + dy).min(h - 1)])
                })
                .collect();
            let bins = Bins::of(&tris, tiles_x, tiles_y);
            let mut want = vec![Vec::new(); tiles_x * tiles_y];
            for (l, tri) in tris.iter().enumerate() {
                for ty in 0..tiles_y {
                    for tx in 0..tiles_x {
                        #[expect(clippy::cast_possible_truncation, clippy::cast_possible_wrap, reason = "small")]
                        let (x0, y0) = (tx as i32 * t, ty as i32 * t);
                        let [a, b, c, d] = tri.bbox;
                        if a < x0 + t && c >= x0 && b < y0 + t && d >= y0 {
                            want[ty * tiles_x + tx].push(u16::try_from(l).unwrap_or(0));
                        }
                    }
                }
            }
            for (k, want) in want.iter().enumerate() {
                prop_assert_eq!(bins.get(k), &want[..], "tile {}", k);
            }
            prop_assert_eq!(bins.get(tiles_x * tiles_y), &[] as &[u16], "past the grid");
            prop_assert_eq!(bins.len(), want.iter().map(Vec::len).sum::<usize>());
        }
    }
}
