//! Edge functions in exact integer arithmetic, with the top-left fill rule.
//!
//! ```text
//! E_pq(s) = (q.x − p.x)·(s.y − p.y) − (q.y − p.y)·(s.x − p.x)
//!         = a·s.x + b·s.y + c,   a = p.y − q.y,  b = q.x − p.x,  c = −a·p.x − b·p.y
//! ```
//!
//! Coordinates are window coordinates in 1/256 pixel (`fixed`), y down, row 0
//! at the top. Triangles are reordered so that `E_01(v₂) > 0` (clockwise on
//! screen); a sample `s` is inside when all three edge functions are ≥ 0 after
//! the fill-rule bias.
//!
//! **Top-left rule** (Direct3D/OpenGL convention, in y-down coordinates): a
//! sample exactly on an edge belongs to the triangle only if that edge is a
//! *top* edge (horizontal, the triangle below it: `dy = 0, dx > 0` in this
//! orientation) or a *left* edge (`dy < 0`). This is folded into `c` as a bias
//! of −1 for the other edges, so the inner loop tests `E ≥ 0` only:
//! `E > 0 ∨ (E = 0 ∧ top-left)  ⇔  E − [¬top-left] ≥ 0` for integer `E`.
//! Because the two triangles sharing an edge see it with opposite direction,
//! exactly one of them is top-left: each sample on a shared edge is covered
//! exactly once.
//!
//! The incremental form steps `a·256` per pixel to the right and `b·256` per
//! row down, with no rounding at all, so incremental and direct evaluation
//! agree bit for bit (a unit test checks it).

use crate::fixed::{Fixed, ONE};

/// One biased edge function `E(s) = a·s.x + b·s.y + c` (`c` includes the bias).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Edge {
    /// ∂E/∂x per fixed-point unit.
    pub(crate) a: i64,
    /// ∂E/∂y per fixed-point unit.
    pub(crate) b: i64,
    /// Constant, including the fill-rule bias.
    pub(crate) c: i64,
}

impl Edge {
    /// The edge from `p` to `q` of a triangle with positive orientation.
    pub(crate) fn new(p: [Fixed; 2], q: [Fixed; 2]) -> Self {
        let (px, py, qx, qy) = (p[0].0, p[1].0, q[0].0, q[1].0);
        let a = py - qy;
        let b = qx - px;
        let bias = i64::from(!is_top_left(qx - px, qy - py));
        Edge {
            a,
            b,
            c: -a * px - b * py - bias,
        }
    }

    /// `E` at the centre of pixel (`x`, `y`).
    #[inline]
    pub(crate) fn at_pixel(&self, x: i32, y: i32) -> i64 {
        self.a * Fixed::pixel_centre(x).0 + self.b * Fixed::pixel_centre(y).0 + self.c
    }

    /// Change of `E` for one pixel to the right.
    #[inline]
    pub(crate) fn step_x(&self) -> i64 {
        self.a * ONE
    }

    /// Change of `E` for one row down.
    #[inline]
    pub(crate) fn step_y(&self) -> i64 {
        self.b * ONE
    }
}

/// Top-left rule for an edge with direction (`dx`, `dy`) of a triangle with
/// positive orientation in y-down coordinates.
pub(crate) fn is_top_left(dx: i64, dy: i64) -> bool {
    dy < 0 || (dy == 0 && dx > 0)
}

/// Twice the signed area `E_01(v₂)` of a snapped triangle (positive:
/// clockwise on screen in y-down coordinates, i.e. a back face of a
/// counter-clockwise OpenGL front face).
pub(crate) fn doubled_area(v: &[[Fixed; 2]; 3]) -> i64 {
    let (e1x, e1y) = (v[1][0].0 - v[0][0].0, v[1][1].0 - v[0][1].0);
    let (e2x, e2y) = (v[2][0].0 - v[0][0].0, v[2][1].0 - v[0][1].0);
    e1x * e2y - e1y * e2x
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn px(x: f32, y: f32) -> [Fixed; 2] {
        [Fixed::from_pixels(x), Fixed::from_pixels(y)]
    }

    /// Pixels of a positively oriented triangle, by brute force.
    fn covered(v: [[Fixed; 2]; 3], w: i32, h: i32) -> Vec<(i32, i32)> {
        let e = [
            Edge::new(v[0], v[1]),
            Edge::new(v[1], v[2]),
            Edge::new(v[2], v[0]),
        ];
        let mut out = Vec::new();
        for y in 0..h {
            for x in 0..w {
                if e.iter().all(|e| e.at_pixel(x, y) >= 0) {
                    out.push((x, y));
                }
            }
        }
        out
    }

    /// Reorders a triangle to positive orientation, or `None` if degenerate.
    fn oriented(mut v: [[Fixed; 2]; 3]) -> Option<[[Fixed; 2]; 3]> {
        match doubled_area(&v) {
            0 => None,
            a if a < 0 => {
                v.swap(1, 2);
                Some(v)
            }
            _ => Some(v),
        }
    }

    #[test]
    fn top_left_classification() {
        // Positive orientation: v0 top-left, v1 top-right, v2 bottom-left.
        assert!(is_top_left(10, 0), "top edge 0→1");
        assert!(!is_top_left(-10, 10), "right edge 1→2");
        assert!(is_top_left(0, -10), "left edge 2→0");
        assert!(!is_top_left(-10, 0), "bottom edge");
        assert!(!is_top_left(0, 10), "vertical right edge");
    }

    #[test]
    fn fill_rule_on_a_pixel_aligned_square() {
        // Square from (1,1) to (3,3) through pixel centres? No: corners at
        // integers, so the edges pass between centres; use centres instead:
        // square (0.5,0.5)-(2.5,2.5) has edges exactly on centres.
        let a = px(0.5, 0.5);
        let b = px(2.5, 0.5);
        let c = px(2.5, 2.5);
        let d = px(0.5, 2.5);
        let t1 = oriented([a, b, c]).unwrap();
        let t2 = oriented([a, c, d]).unwrap();
        let mut all = covered(t1, 4, 4);
        all.extend(covered(t2, 4, 4));
        all.sort_unstable();
        // Top-left: rows 0..2 and columns 0..2 (top and left edges in, bottom and right out).
        assert_eq!(all, vec![(0, 0), (0, 1), (1, 0), (1, 1)], "each pixel once");
    }

    #[test]
    fn incremental_equals_direct() {
        let e = Edge::new(px(3.3, -7.1), px(-100.7, 55.5));
        let mut row = e.at_pixel(-5, -5);
        for y in -5..20 {
            let mut v = row;
            for x in -5..20 {
                assert_eq!(v, e.at_pixel(x, y), "({x},{y})");
                v += e.step_x();
            }
            row += e.step_y();
        }
    }

    #[test]
    fn extreme_coordinates_do_not_overflow() {
        let lim = crate::fixed::GUARD_PIXELS;
        let v = oriented([px(-lim, -lim), px(lim, -lim), px(0.0, lim)]).unwrap();
        let e = Edge::new(v[1], v[2]);
        // |E| ≤ 2⁵⁰ at any on-screen pixel.
        assert!(e.at_pixel(16_000, 16_000).abs() < 1 << 51, "in range");
        assert_eq!(covered(v, 8, 8).len(), 64, "covers the screen");
    }

    /// Grid cells per side of the jittered mesh, and the cell size in pixels.
    const CELLS: usize = 5;
    const CELL: f32 = 4.0;

    proptest! {
        /// A jittered, randomly triangulated grid whose border lies outside a
        /// 16×16 screen covers every pixel exactly once: no cracks, no double
        /// hits, whatever the vertex positions at 1/256 pixel and whichever
        /// diagonal each quad uses.
        #[test]
        fn jittered_mesh_covers_every_pixel_once(
            jitter in prop::collection::vec((-0.25f32..0.25, -0.25f32..0.25), (CELLS + 1) * (CELLS + 1)),
            diagonals in prop::collection::vec(any::<bool>(), CELLS * CELLS),
        ) {
            let n = CELLS + 1;
            let vert = |i: usize, j: usize| {
                let interior = i > 0 && j > 0 && i < CELLS && j < CELLS;
                let (jx, jy) = if interior { jitter[j * n + i] } else { (0.0, 0.0) };
                #[expect(clippy::cast_precision_loss, reason = "small grid indices")]
                let (fi, fj) = (i as f32, j as f32);
                px((fi + jx) * CELL - 2.0, (fj + jy) * CELL - 2.0)
            };
            let mut count = [[0u8; 16]; 16];
            for j in 0..CELLS {
                for i in 0..CELLS {
                    let (a, b, c, d) = (vert(i, j), vert(i + 1, j), vert(i + 1, j + 1), vert(i, j + 1));
                    let tris = if diagonals[j * CELLS + i] { [[a, b, c], [a, c, d]] } else { [[a, b, d], [b, c, d]] };
                    for t in tris {
                        let t = oriented(t).expect("jitter < ¼ cell keeps triangles non-degenerate");
                        for (x, y) in covered(t, 16, 16) {
                            count[usize::try_from(y).unwrap()][usize::try_from(x).unwrap()] += 1;
                        }
                    }
                }
            }
            for (y, row) in count.iter().enumerate() {
                for (x, &c) in row.iter().enumerate() {
                    prop_assert_eq!(c, 1, "pixel ({}, {})", x, y);
                }
            }
        }
    }
}
