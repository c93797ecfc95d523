//! Clipping in homogeneous clip space, before any division by `w`.
//!
//! ```text
//! inside ⇔  −w ≤ z ≤ w                 (near and far planes, as OpenGL)
//!          −gₓ·w ≤ x ≤ gₓ·w            (guard band, gₓ = 2·GUARD/width − 1 ≥ 3)
//!          −g_y·w ≤ y ≤ g_y·w
//! ```
//!
//! A triangle whose three vertices are outside one plane is rejected; one with
//! all vertices inside every plane passes untouched (the common case, tested
//! with a 6-bit outcode per vertex); the rest are clipped polygon by polygon
//! (Sutherland–Hodgman) and fanned back into at most 7 triangles.
//!
//! * The near plane guarantees `w ≥ near > 0` for every vertex that reaches
//!   the divide: behind-the-eye vertices can never be projected.
//! * The guard planes keep every window coordinate within ±`GUARD_PIXELS`, the
//!   range the fixed-point edge functions are exact for. Clipping only against
//!   the guard band rather than the viewport means almost no triangle is ever
//!   clipped in x and y (the rasterizer's bounding box and edge functions do
//!   the viewport scissoring for free), which is why a guard band was chosen
//!   over full frustum clipping.
//! * Each clipped vertex carries the barycentric coordinates, relative to the
//!   *original* triangle, of its position; attributes are interpolated from
//!   those, so clipping never changes an attribute's value (OpenGL 2.1 §2.14.8).
//! * An intersection is always computed from the inside endpoint towards the
//!   outside one, so the two triangles sharing a clipped edge produce
//!   bit-identical new vertices and stay watertight.

use glam::{DVec3, DVec4, Vec3, Vec4};

/// A vertex in clip space with its barycentric coordinates in the source triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ClipVertex {
    /// Clip-space position (x, y, z, w).
    pub(crate) pos: Vec4,
    /// Barycentric coordinates in the original triangle (sum 1).
    pub(crate) bary: Vec3,
}

/// Most vertices a triangle clipped by 6 planes can have.
pub(crate) const MAX_POLY: usize = 9;

/// Guard-band extents `(gₓ, g_y)` in NDC units for a framebuffer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GuardBand {
    gx: f32,
    gy: f32,
}

impl GuardBand {
    /// The guard band that keeps window coordinates of a `width`×`height`
    /// framebuffer within ±`guard` pixels (`x_w = (x_ndc + 1)·width/2`).
    pub(crate) fn new(width: u32, height: u32, guard: f32) -> Self {
        #[expect(clippy::cast_precision_loss, reason = "dimensions ≤ 16384 are exact")]
        let (w, h) = (width as f32, height as f32);
        GuardBand {
            gx: 2.0 * guard / w - 1.0,
            gy: 2.0 * guard / h - 1.0,
        }
    }

    /// Signed distances to the 6 planes, positive inside.
    #[inline]
    fn distances(&self, p: Vec4) -> [f32; 6] {
        [
            p.w + p.z,
            p.w - p.z,
            self.gx * p.w - p.x,
            self.gx * p.w + p.x,
            self.gy * p.w - p.y,
            self.gy * p.w + p.y,
        ]
    }

    /// One bit per plane the point is outside of.
    #[inline]
    pub(crate) fn outcode(&self, p: Vec4) -> u8 {
        let d = self.distances(p);
        let mut code = 0;
        for (k, dk) in d.iter().enumerate() {
            code |= u8::from(*dk < 0.0) << k;
        }
        code
    }

    /// Clips triangle `v` against the planes in `planes` (a union of outcodes)
    /// into `out`, returning the number of polygon vertices (0 or 3..=9).
    ///
    /// The clipping runs in f64: a vertex far outside the guard band (|x| ≫ w)
    /// makes `a + t·(b − a)` cancel, and in f32 that cancellation alone would
    /// move the new vertex by many pixels.
    pub(crate) fn clip(
        &self,
        v: [ClipVertex; 3],
        planes: u8,
        out: &mut [ClipVertex; MAX_POLY],
    ) -> usize {
        let wide = |c: ClipVertex| (c.pos.as_dvec4(), c.bary.as_dvec3());
        let mut a = [wide(v[0]); MAX_POLY];
        for k in 0..3 {
            a[k] = wide(v[k]);
        }
        let mut n = 3;
        let mut b = a;
        let (gx, gy) = (f64::from(self.gx), f64::from(self.gy));
        let dist = |p: DVec4, k: usize| match k {
            0 => p.w + p.z,
            1 => p.w - p.z,
            2 => gx * p.w - p.x,
            3 => gx * p.w + p.x,
            4 => gy * p.w - p.y,
            _ => gy * p.w + p.y,
        };
        for k in 0..6 {
            if planes & (1 << k) == 0 {
                continue;
            }
            let mut m = 0;
            for i in 0..n {
                let cur = a[i];
                let next = a[(i + 1) % n];
                let dc = dist(cur.0, k);
                let dn = dist(next.0, k);
                let (cin, nin) = (dc >= 0.0, dn >= 0.0);
                if cin {
                    b[m] = cur;
                    m += 1;
                }
                if cin != nin {
                    // From the inside endpoint, so a shared edge clips identically.
                    b[m] = if cin {
                        intersect(cur, dc, next, dn)
                    } else {
                        intersect(next, dn, cur, dc)
                    };
                    m += 1;
                }
            }
            n = m;
            if n < 3 {
                return 0;
            }
            a[..n].copy_from_slice(&b[..n]);
        }
        for (o, (pos, bary)) in out.iter_mut().zip(&a[..n]) {
            *o = ClipVertex {
                pos: pos.as_vec4(),
                bary: bary.as_vec3(),
            };
        }
        n
    }
}

/// The point where segment inside→outside crosses the plane (`d_in ≥ 0 > d_out`).
fn intersect(
    inside: (DVec4, DVec3),
    d_in: f64,
    outside: (DVec4, DVec3),
    d_out: f64,
) -> (DVec4, DVec3) {
    let t = d_in / (d_in - d_out);
    (
        inside.0 + (outside.0 - inside.0) * t,
        inside.1 + (outside.1 - inside.1) * t,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cv(x: f32, y: f32, z: f32, w: f32, i: usize) -> ClipVertex {
        let mut bary = Vec3::ZERO;
        bary[i] = 1.0;
        ClipVertex {
            pos: Vec4::new(x, y, z, w),
            bary,
        }
    }

    /// Relative f32 error of a few operations on O(1..10) values.
    const PLANE_TOL: f32 = 1e-5;

    fn guard() -> GuardBand {
        GuardBand::new(640, 480, crate::fixed::GUARD_PIXELS)
    }

    /// The guard planes scale with `w` (`|x| ≤ gₓ·w`): a point 1 % inside
    /// or outside each of them at several depths gets the right bit.
    #[test]
    fn guard_planes_scale_with_w() {
        let g = guard();
        for w in [0.25f32, 1.0, 4.0, 100.0] {
            for (axis, extent, bits) in [(0usize, g.gx, [4u8, 8]), (1, g.gy, [16, 32])] {
                for (sign, bit) in [(1.0f32, bits[0]), (-1.0, bits[1])] {
                    let at = |f: f32| {
                        let mut p = Vec4::new(0.0, 0.0, 0.0, w);
                        p[axis] = sign * f * extent * w;
                        g.outcode(p)
                    };
                    assert_eq!(at(0.99), 0, "w = {w}, axis {axis}, sign {sign}: inside");
                    assert_eq!(at(1.01), bit, "w = {w}, axis {axis}, sign {sign}: outside");
                }
            }
        }
    }

    /// The planes are inclusive, as OpenGL's clip volume `−w ≤ z ≤ w` is: a
    /// point exactly on a plane (distance 0, exact in f32 here) is not
    /// outside it, so a triangle lying in the near plane is drawn, not
    /// rejected as outside.
    #[test]
    fn a_point_on_a_plane_is_inside_it() {
        let g = guard();
        let on = [
            Vec4::new(0.0, 0.0, -1.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
            Vec4::new(g.gx, 0.0, 0.0, 1.0),
            Vec4::new(-g.gx, 0.0, 0.0, 1.0),
            Vec4::new(0.0, g.gy, 0.0, 1.0),
            Vec4::new(0.0, -g.gy, 0.0, 1.0),
        ];
        for (k, p) in on.into_iter().enumerate() {
            assert_eq!(g.distances(p)[k], 0.0, "plane {k}: {p} is on it");
            assert_eq!(g.outcode(p), 0, "plane {k}: {p} is inside");
        }
    }

    #[test]
    fn inside_triangle_has_no_outcode() {
        let g = guard();
        assert_eq!(g.outcode(Vec4::new(0.5, -0.5, 0.0, 1.0)), 0, "inside");
        assert_eq!(g.outcode(Vec4::new(0.0, 0.0, -2.0, 1.0)), 1, "before near");
        assert_eq!(g.outcode(Vec4::new(0.0, 0.0, 2.0, 1.0)), 2, "beyond far");
        assert_eq!(
            g.outcode(Vec4::new(1e6, 0.0, 0.0, 1.0)),
            4,
            "right of guard"
        );
        // Behind the eye: w < 0 is outside near (z ≥ −w fails for z = −w·(something)).
        assert_ne!(
            g.outcode(Vec4::new(0.0, 0.0, 0.5, -1.0)) & 1,
            0,
            "behind the eye"
        );
    }

    #[test]
    fn near_clip_keeps_w_positive_and_barycentrics_consistent() {
        let g = guard();
        // One vertex behind the eye (w < 0).
        let v = [
            cv(0.0, 0.0, 0.5, 1.0, 0),
            cv(1.0, 0.0, 0.5, 1.0, 1),
            cv(0.0, 1.0, -3.0, -2.0, 2),
        ];
        let codes = v.map(|v| g.outcode(v.pos));
        let mut out = [v[0]; MAX_POLY];
        let n = g.clip(v, codes[0] | codes[1] | codes[2], &mut out);
        assert_eq!(n, 4, "one corner cut off gives a quad");
        for c in &out[..n] {
            assert!(c.pos.w > 0.0, "w > 0 after the near clip: {c:?}");
            assert!(c.pos.z + c.pos.w >= -PLANE_TOL, "inside near: {c:?}");
            // The position is the barycentric combination of the originals.
            let p = v[0].pos * c.bary.x + v[1].pos * c.bary.y + v[2].pos * c.bary.z;
            assert!(
                (p - c.pos).abs().max_element() < PLANE_TOL,
                "{p} vs {}",
                c.pos
            );
            assert!((c.bary.element_sum() - 1.0).abs() < PLANE_TOL, "sum 1");
        }
    }

    #[test]
    fn fully_outside_one_plane_is_rejected_by_outcodes() {
        let g = guard();
        let v = [
            cv(0.0, 0.0, 0.5, -1.0, 0),
            cv(1.0, 0.0, 0.5, -1.0, 1),
            cv(0.0, 1.0, 0.5, -1.0, 2),
        ];
        let codes = v.map(|v| g.outcode(v.pos));
        assert_ne!(codes[0] & codes[1] & codes[2], 0, "common bit");
    }

    #[test]
    fn huge_triangle_is_clipped_to_the_guard_band() {
        let g = guard();
        let v = [
            cv(-1e7, -1e7, 0.0, 1.0, 0),
            cv(1e7, -1e7, 0.0, 1.0, 1),
            cv(0.0, 1e7, 0.0, 1.0, 2),
        ];
        let codes = v.map(|v| g.outcode(v.pos));
        let mut out = [v[0]; MAX_POLY];
        let n = g.clip(v, codes[0] | codes[1] | codes[2], &mut out);
        assert!(n >= 3, "screen is inside the triangle");
        for c in &out[..n] {
            let x = (c.pos.x / c.pos.w + 1.0) * 320.0;
            let y = (c.pos.y / c.pos.w + 1.0) * 240.0;
            let lim = crate::fixed::GUARD_PIXELS * (1.0 + PLANE_TOL);
            assert!(
                x.abs() <= lim && y.abs() <= lim,
                "({x}, {y}) within the guard band"
            );
        }
    }

    /// Clipping happens in homogeneous space, so it cannot depend on the
    /// scale of `(x, y, z, w)`: the huge triangle with every vertex scaled by
    /// `w` (the same points, seen at another depth) clips to the same
    /// polygon after the divide, and every new vertex lies on a guard plane
    /// `|x| = gₓ·w` or `|y| = g_y·w`.
    #[test]
    fn guard_clipping_is_the_same_at_any_w() {
        let g = guard();
        let corners = [(-1e7, -1e7), (1e7, -1e7), (0.0, 1e7)];
        let clip_at = |w: f32| {
            let v: [ClipVertex; 3] =
                core::array::from_fn(|i| cv(corners[i].0 * w, corners[i].1 * w, 0.0, w, i));
            let codes = v.map(|v| g.outcode(v.pos));
            let mut out = [v[0]; MAX_POLY];
            let n = g.clip(v, codes[0] | codes[1] | codes[2], &mut out);
            out[..n].to_vec()
        };
        let unit = clip_at(1.0);
        assert!(unit.len() >= 4, "cut by the guard planes: {unit:?}");
        for w in [0.25f32, 2.0, 7.5] {
            let scaled = clip_at(w);
            assert_eq!(scaled.len(), unit.len(), "w {w}: {scaled:?}");
            for (a, b) in unit.iter().zip(&scaled) {
                let (pa, pb) = (a.pos / a.pos.w, b.pos / b.pos.w);
                let scale = g.gx.max(g.gy);
                assert!(
                    (pa - pb).abs().max_element() <= PLANE_TOL * scale,
                    "w {w}: {pa} vs {pb}"
                );
                assert!(
                    (a.bary - b.bary).abs().max_element() <= PLANE_TOL,
                    "w {w}: {} vs {}",
                    a.bary,
                    b.bary
                );
                let on_plane = [b.pos.x.abs() / (g.gx * w), b.pos.y.abs() / (g.gy * w)]
                    .iter()
                    .any(|r| (r - 1.0).abs() <= PLANE_TOL);
                let original = corners
                    .iter()
                    .any(|c| (c.0 * w, c.1 * w) == (b.pos.x, b.pos.y));
                assert!(on_plane || original, "w {w}: {b:?} on a guard plane");
            }
        }
    }

    /// Each of the six planes on its own: a triangle with one corner outside
    /// plane `k` only (near, far, right, left, top, bottom) and `planes` =
    /// that plane's bit alone is cut into a quadrilateral whose every vertex
    /// is inside all six planes, and whose two new vertices lie on plane `k`.
    /// (Clipping against a wrong plane, or skipping the one asked for, leaves
    /// the outside corner in the polygon.)
    #[test]
    fn each_plane_alone_cuts_off_its_corner() {
        let g = guard();
        let inside = [cv(0.5, 0.3, 0.2, 1.0, 1), cv(-0.4, -0.5, -0.1, 1.0, 2)];
        let outside = [
            cv(0.0, 0.0, -2.0, 1.0, 0),
            cv(0.0, 0.0, 2.0, 1.0, 0),
            cv(2.0 * g.gx, 0.0, 0.0, 1.0, 0),
            cv(-2.0 * g.gx, 0.0, 0.0, 1.0, 0),
            cv(0.0, 2.0 * g.gy, 0.0, 1.0, 0),
            cv(0.0, -2.0 * g.gy, 0.0, 1.0, 0),
        ];
        for (k, out_corner) in outside.into_iter().enumerate() {
            assert_eq!(
                g.outcode(out_corner.pos),
                1 << k,
                "plane {k}: one plane out"
            );
            let v = [out_corner, inside[0], inside[1]];
            let mut out = [v[0]; MAX_POLY];
            let n = g.clip(v, 1 << k, &mut out);
            assert_eq!(n, 4, "plane {k}: one corner cut off: {:?}", &out[..n]);
            // Each plane's distances are O(1) (near, far) or O(gₓ), O(g_y).
            let scale = [1.0, 1.0, g.gx, g.gx, g.gy, g.gy].map(|s| s * PLANE_TOL);
            let mut on_plane = 0;
            for c in &out[..n] {
                let d = g.distances(c.pos);
                assert!(
                    d.iter().zip(scale).all(|(&dk, tol)| dk >= -tol),
                    "plane {k}: {c:?} inside every plane ({d:?})"
                );
                if d[k].abs() <= scale[k] {
                    on_plane += 1;
                }
            }
            assert_eq!(on_plane, 2, "plane {k}: two new vertices on the plane");
        }
    }

    #[test]
    fn shared_edge_clips_to_identical_vertices() {
        let g = guard();
        let a = cv(0.3, 0.1, 0.5, 1.0, 0);
        let b = cv(-0.2, 0.4, -5.0, -3.0, 1);
        let c1 = cv(1.0, -1.0, 0.0, 1.0, 2);
        let c2 = cv(-1.0, 1.0, 0.0, 1.0, 2);
        let run = |v: [ClipVertex; 3]| {
            let codes = v.map(|v| g.outcode(v.pos));
            let mut out = [v[0]; MAX_POLY];
            let n = g.clip(v, codes[0] | codes[1] | codes[2], &mut out);
            out[..n].iter().map(|v| v.pos).collect::<Vec<_>>()
        };
        // Edge a→b in one triangle, b→a in the other.
        let p1 = run([a, b, c1]);
        let p2 = run([b, a, c2]);
        let shared: Vec<_> = p1.iter().filter(|p| p2.contains(p)).collect();
        assert!(
            shared.len() >= 2,
            "a and the near-plane point are shared exactly: {p1:?} {p2:?}"
        );
    }
}
