//! Triangle setup and binning: clip-space triangles → snapped, oriented
//! screen triangles with edge functions and attribute planes, sorted into
//! tiles.
//!
//! Each submitted triangle is
//! 1. rejected if a vertex is non-finite or all three are outside one clip plane;
//! 2. clipped (`clip`) if it crosses the near, far or a guard-band plane;
//! 3. projected (`x_w = (x/w + 1)·W/2`, `y_w = (1 − y/w)·H/2`, row 0 at the top),
//!    snapped to 1/256 pixel, and dropped if its snapped area is zero or, with
//!    culling, if it faces away (clockwise in OpenGL's y-up window space);
//! 4. reoriented to positive area, given three edge functions and four
//!    attribute planes, and appended to the bins of every tile its bounding
//!    box touches.
//!
//! **Attribute planes.** Everything the raster stage interpolates is an
//! affine function of the window position `(x, y)`:
//!
//! ```text
//! z/w,   q = 1/w,   q·β₁,   q·β₂          (β = barycentrics in the source triangle)
//! f(x, y) = f₀ + ∂f/∂x·(x − x₀) + ∂f/∂y·(y − y₀)
//! ```
//!
//! The perspective-correct barycentrics of a pixel are then
//! `β₁ = (qβ₁)/q`, `β₂ = (qβ₂)/q`, `β₀ = 1 − β₁ − β₂` (OpenGL 2.1 eq. 3.8), and
//! every attribute (position, normal, colour) is `Σ βᵢ·aᵢ` of the *source*
//! triangle's corners, whether or not it was clipped. The planes are solved
//! in f64 and stored in f32 relative to the centre of the top-left pixel of
//! the bounding box, so the per-pixel evaluation adds small, exact integer
//! offsets and never cancels large numbers. Four planes per triangle instead
//! of one per attribute component (llvmpipe's way) keep the setup cost
//! independent of the shading mode: 14 values for Phong would cost more per
//! triangle than the 2 divisions per pixel they save, for the small triangles
//! of a dense mesh.
//!
//! **Binning.** Triangles are set up in chunks of at most [`CHUNK_TRIS`] source
//! triangles, about an eighth of a smaller mesh each ([`setup_jobs`]: the scene
//! alone decides, not the number of threads, so the output does not depend on it);
//! each chunk keeps its own per-tile lists of local indices, and a tile walks
//! the chunks in submission order, which is what makes the depth test's
//! tie-breaking (first drawn wins under `GL_LESS`) deterministic.

use glam::{Vec3, Vec4};

use crate::bins::Bins;
use crate::clip::{ClipVertex, GuardBand, MAX_POLY};
use crate::edge::{Edge, doubled_area};
use crate::fixed::{Fixed, GUARD_PIXELS};

/// Tile edge in pixels. 32×32 tiles keep a tile's depth and visibility
/// buffers (8 KiB) in L1 and give enough bands to balance two cores at 480 p.
pub(crate) const TILE: i32 = 32;

/// Bounding boxes of at most this many pixels are tested for coverage
/// during setup (see `emit`).
const SMALL_BBOX_PIXELS: i32 = 4;

/// Most source triangles per setup chunk (local indices after clipping stay < 2¹⁶).
const CHUNK_TRIS: usize = 8192;

/// Fewest source triangles per setup chunk of a mesh that has more: a chunk costs
/// every tile a walk of its lists, so a few hundred triangles is the least worth one.
const MIN_CHUNK_TRIS: usize = 512;

/// A mesh below `SPLIT · CHUNK_TRIS` triangles is set up in about this many chunks.
const SPLIT: usize = 8;

/// Source triangles per setup chunk for a mesh of `triangles`: [`CHUNK_TRIS`] for
/// a large mesh; for a smaller one about `triangles / 8` (at least
/// [`MIN_CHUNK_TRIS`]), so that its setup (and adaptive shading's choice, which
/// is setup work) is shared between threads instead of running as one chunk on
/// one thread. It depends on the mesh alone, never on the number of threads, so
/// the image does not either.
fn chunk_len(triangles: usize) -> usize {
    triangles.div_ceil(SPLIT).clamp(MIN_CHUNK_TRIS, CHUNK_TRIS)
}

/// Most setup chunks per frame (a pixel's triangle id stores the chunk in 16 bits).
const MAX_CHUNKS: usize = 1 << 16;

/// The setup chunks `(mesh, first triangle, end)` of meshes of `counts` triangles, in
/// draw order: each mesh in [`chunk_len`] chunks, or, where that would make more than
/// [`MAX_CHUNKS`] (tens of thousands of small meshes), every mesh in chunks of
/// [`CHUNK_TRIS`], so the most a frame can index stays 2¹⁶ chunks of 8,192. `None`
/// when even that is too many. Like `chunk_len`, it depends on the scene alone.
pub(crate) fn setup_jobs(counts: &[usize]) -> Option<Vec<(usize, usize, usize)>> {
    let split = |len_of: fn(usize) -> usize| -> Vec<(usize, usize, usize)> {
        counts
            .iter()
            .enumerate()
            .flat_map(|(mi, &n)| {
                let len = len_of(n);
                (0..n).step_by(len).map(move |s| (mi, s, (s + len).min(n)))
            })
            .collect()
    };
    let jobs = split(chunk_len);
    if jobs.len() <= MAX_CHUNKS {
        return Some(jobs);
    }
    let jobs = split(|_| CHUNK_TRIS);
    (jobs.len() <= MAX_CHUNKS).then_some(jobs)
}

/// An affine function of the pixel position, relative to an origin pixel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Plane {
    /// Value at the centre of the origin pixel.
    pub(crate) c: f32,
    /// Change per pixel to the right.
    pub(crate) dx: f32,
    /// Change per row down.
    pub(crate) dy: f32,
}

impl Plane {
    /// Value at the pixel `(dx, dy)` away from the origin pixel.
    #[inline]
    pub(crate) fn at(&self, dx: f32, dy: f32) -> f32 {
        self.c + self.dx * dx + self.dy * dy
    }
}

/// What a set-up triangle carries for shading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Payload {
    /// One colour for the whole face.
    Flat(Vec3),
    /// The clamped colours of the source triangle's three corners.
    Gouraud([Vec3; 3]),
    /// Per-pixel lighting with the source triangle's attributes
    /// `Chunk::phong[attr]` and material `material`.
    Phong {
        /// Index into [`Chunk::phong`].
        attr: u32,
        /// Material index.
        material: u32,
    },
}

/// The source-triangle attributes a Phong pixel interpolates, gathered once
/// per triangle so the per-pixel stage does no index lookups.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PhongAttrs {
    /// Corner 0 position (world).
    pub(crate) p0: Vec3,
    /// `p₁ − p₀`.
    pub(crate) e1: Vec3,
    /// `p₂ − p₀`.
    pub(crate) e2: Vec3,
    /// Corner normals.
    pub(crate) n: [Vec3; 3],
}

/// What the caller of [`setup_chunk`] supplies for a source triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Source {
    /// A finished payload (flat or Gouraud).
    Ready(Payload),
    /// Phong attributes and the material index.
    Phong(PhongAttrs, u32),
}

/// A triangle ready for the rasterizer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SetupTri {
    /// Biased edge functions; a pixel is covered when all three are ≥ 0.
    pub(crate) edges: [Edge; 3],
    /// Inclusive pixel bounding box `[x0, y0, x1, y1]`, inside the framebuffer.
    pub(crate) bbox: [i32; 4],
    /// NDC depth `z/w`.
    pub(crate) z: Plane,
    /// `1/w` (this and the two below are zero for a flat payload, which
    /// interpolates nothing).
    pub(crate) q: Plane,
    /// `β₁/w`.
    pub(crate) qb1: Plane,
    /// `β₂/w`.
    pub(crate) qb2: Plane,
    /// What to shade with.
    pub(crate) payload: Payload,
}

impl SetupTri {
    /// Perspective-correct barycentrics `[β₀, β₁, β₂]` at pixel (`x`, `y`).
    #[inline]
    pub(crate) fn barycentrics(&self, x: i32, y: i32) -> [f32; 3] {
        let (dx, dy) = self.offset(x, y);
        let w = 1.0 / self.q.at(dx, dy);
        let b1 = self.qb1.at(dx, dy) * w;
        let b2 = self.qb2.at(dx, dy) * w;
        [1.0 - b1 - b2, b1, b2]
    }

    /// [`SetupTri::barycentrics`] of the four pixels (`x`..`x + 3`, `y`),
    /// one lane each: the same operations per lane, so bit-identical.
    #[inline]
    pub(crate) fn barycentrics4(&self, x: i32, y: i32) -> [Vec4; 3] {
        let (dx, dy) = self.offset(x, y);
        let dx = Vec4::splat(dx) + Vec4::new(0.0, 1.0, 2.0, 3.0);
        // Plane::at: (c + ∂x·dx) + ∂y·dy.
        let at = |p: &Plane| Vec4::splat(p.c) + Vec4::splat(p.dx) * dx + Vec4::splat(p.dy * dy);
        let w = Vec4::ONE / at(&self.q);
        let b1 = at(&self.qb1) * w;
        let b2 = at(&self.qb2) * w;
        [Vec4::ONE - b1 - b2, b1, b2]
    }

    /// Offset of pixel (`x`, `y`) from the plane origin (exact small integers).
    #[inline]
    #[expect(clippy::cast_precision_loss, reason = "|offset| ≤ 16384 is exact")]
    pub(crate) fn offset(&self, x: i32, y: i32) -> (f32, f32) {
        ((x - self.bbox[0]) as f32, (y - self.bbox[1]) as f32)
    }
}

/// The set-up triangles of one chunk and its tile bins.
#[derive(Debug, Default)]
pub(crate) struct Chunk {
    /// Set-up triangles, in submission order.
    pub(crate) tris: Vec<SetupTri>,
    /// For each tile (row-major), the local indices of the triangles touching it.
    pub(crate) bins: Bins,
    /// Attributes of the Phong payloads.
    pub(crate) phong: Vec<PhongAttrs>,
}

/// Framebuffer-wide setup parameters.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Viewport {
    /// Internal framebuffer width (after supersampling).
    pub(crate) width: u32,
    /// Internal framebuffer height.
    pub(crate) height: u32,
    /// Tiles per row.
    pub(crate) tiles_x: usize,
    /// Tile rows.
    pub(crate) tiles_y: usize,
    /// Discard back faces.
    pub(crate) cull: bool,
    /// Guard band of this framebuffer.
    pub(crate) guard: GuardBand,
}

impl Viewport {
    /// The viewport of a `width`×`height` framebuffer (both ≥ 1).
    pub(crate) fn new(width: u32, height: u32, cull: bool) -> Self {
        let t = TILE.unsigned_abs();
        Viewport {
            width,
            height,
            tiles_x: width.div_ceil(t) as usize,
            tiles_y: height.div_ceil(t) as usize,
            cull,
            guard: GuardBand::new(width, height, GUARD_PIXELS),
        }
    }
}

/// A mesh vertex as setup takes it: its clip position, and what setup
/// computes from it alone, once per vertex and frame instead of once per
/// triangle using it (about six on a closed mesh).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Corner {
    /// Clip coordinates.
    pub(crate) pos: Vec4,
    /// Every coordinate finite.
    finite: bool,
    /// The guard band's outcode.
    code: u8,
    /// The projection, for a vertex inside the guard band (`code == 0`).
    screen: Screen,
}

impl Corner {
    /// The corner at clip position `pos` in viewport `vp`.
    #[inline]
    pub(crate) fn new(vp: &Viewport, pos: Vec4) -> Corner {
        let finite = pos.is_finite();
        let code = vp.guard.outcode(pos);
        let screen = if finite && code == 0 {
            Screen::of(vp, pos)
        } else {
            Screen::default()
        };
        Corner {
            pos,
            finite,
            code,
            screen,
        }
    }
}

/// The area in pixels of the triangle with corners `c` as projected, when
/// all three are inside the guard band (`None` otherwise: such a triangle is
/// clipped first, and its pieces are not known here). From the snapped
/// corners, as setup sees them; either winding.
pub(crate) fn projected_area(c: &[Corner; 3]) -> Option<f64> {
    // `snapped` is `Some` only for a finite corner inside the guard band and
    // in front of the eye (`Corner::new`, `Screen::of`).
    let (Some(a), Some(b), Some(d)) = (
        c[0].screen.snapped,
        c[1].screen.snapped,
        c[2].screen.snapped,
    ) else {
        return None;
    };
    // Snapped coordinates are below 2^24 in magnitude: the doubled area is
    // below 2^49, exact in f64.
    #[expect(clippy::cast_precision_loss, reason = "exact below 2^53")]
    let doubled = doubled_area(&[a, b, d]).unsigned_abs() as f64;
    #[expect(clippy::cast_precision_loss, reason = "a power of two")]
    let unit = (crate::fixed::ONE * crate::fixed::ONE) as f64;
    Some(doubled / (2.0 * unit))
}

/// A vertex projected to the framebuffer: snapped pixel position, NDC depth
/// `z/w` and `1/w`; `None` in `snapped` where `w ≤ 0`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Screen {
    snapped: Option<[Fixed; 2]>,
    z: f32,
    q: f32,
}

impl Screen {
    /// The projection of clip position `p`.
    #[inline]
    fn of(vp: &Viewport, p: Vec4) -> Screen {
        if p.w <= 0.0 {
            // Unreachable after the near clip in exact arithmetic; never divide by it.
            return Screen::default();
        }
        #[expect(clippy::cast_precision_loss, reason = "dimensions ≤ 16384 are exact")]
        let (w, h) = (vp.width as f32, vp.height as f32);
        let inv_w = 1.0 / p.w;
        let xw = (p.x * inv_w + 1.0) * 0.5 * w;
        let yw = (1.0 - p.y * inv_w) * 0.5 * h;
        Screen {
            snapped: Some([Fixed::from_pixels(xw), Fixed::from_pixels(yw)]),
            z: p.z * inv_w,
            q: inv_w,
        }
    }
}

/// Sets up and bins `count` source triangles; `corners(i)` gives the
/// corners of triangle `i`, `payload(i)` its shading payload (called at
/// most once per triangle, only for triangles that produce pixels).
pub(crate) fn setup_chunk(
    vp: &Viewport,
    count: usize,
    corners: impl Fn(usize) -> [Corner; 3],
    mut payload: impl FnMut(usize) -> Source,
) -> Chunk {
    let mut chunk = Chunk {
        tris: Vec::with_capacity(count),
        bins: Bins::default(),
        phong: Vec::new(),
    };
    let mut poly = [ClipVertex {
        pos: Vec4::ZERO,
        bary: Vec3::ZERO,
    }; MAX_POLY];
    for i in 0..count {
        let c = corners(i);
        if !(c[0].finite && c[1].finite && c[2].finite) {
            continue;
        }
        let codes = c.map(|c| c.code);
        if codes[0] & codes[1] & codes[2] != 0 {
            continue;
        }
        let mut pay = None;
        let planes = codes[0] | codes[1] | codes[2];
        if planes == 0 {
            let screen = c.map(|c| c.screen);
            emit(vp, &mut chunk, screen, IDENTITY, &mut pay, &mut || {
                payload(i)
            });
            continue;
        }
        let v = [0, 1, 2].map(|k| ClipVertex {
            pos: c[k].pos,
            bary: IDENTITY[k],
        });
        let n = vp.guard.clip(v, planes, &mut poly);
        for k in 1..n.saturating_sub(1) {
            let v = [poly[0], poly[k], poly[k + 1]];
            emit(
                vp,
                &mut chunk,
                v.map(|v| Screen::of(vp, v.pos)),
                v.map(|v| v.bary),
                &mut pay,
                &mut || payload(i),
            );
        }
    }
    chunk.bins = Bins::of(&chunk.tris, vp.tiles_x, vp.tiles_y);
    chunk
}

/// The barycentric coordinates of a source triangle's own corners.
const IDENTITY: [Vec3; 3] = [Vec3::X, Vec3::Y, Vec3::Z];

/// Culls, sets up and bins one (sub-)triangle with projected corners
/// `screen` at source-triangle barycentrics `bary`.
fn emit(
    vp: &Viewport,
    chunk: &mut Chunk,
    screen: [Screen; 3],
    bary: [Vec3; 3],
    pay: &mut Option<Payload>,
    payload: &mut dyn FnMut() -> Source,
) {
    let (Some(s0), Some(s1), Some(s2)) = (screen[0].snapped, screen[1].snapped, screen[2].snapped)
    else {
        return;
    };
    let snapped = [s0, s1, s2];
    let z = screen.map(|s| s.z);
    let q = screen.map(|s| s.q);
    let area = doubled_area(&snapped);
    // OpenGL front faces are counter-clockwise with y up: negative area here.
    if area == 0 || (vp.cull && area > 0) {
        return;
    }
    let mut order = [0usize, 1, 2];
    if area < 0 {
        order.swap(1, 2);
    }
    let s = order.map(|k| snapped[k]);
    let x0 = s
        .iter()
        .map(|p| p[0])
        .min()
        .unwrap_or(Fixed(0))
        .first_centre_at_or_after();
    let x1 = s
        .iter()
        .map(|p| p[0])
        .max()
        .unwrap_or(Fixed(0))
        .last_centre_at_or_before();
    let y0 = s
        .iter()
        .map(|p| p[1])
        .min()
        .unwrap_or(Fixed(0))
        .first_centre_at_or_after();
    let y1 = s
        .iter()
        .map(|p| p[1])
        .max()
        .unwrap_or(Fixed(0))
        .last_centre_at_or_before();
    let (x0, y0) = (x0.max(0), y0.max(0));
    let (x1, y1) = (
        x1.min(i64::from(vp.width) - 1),
        y1.min(i64::from(vp.height) - 1),
    );
    if x0 > x1 || y0 > y1 {
        return;
    }
    // Within [0, 16383] after the clamps.
    let bbox = [x0, y0, x1, y1].map(|c| i32::try_from(c).unwrap_or(0));
    let edges = [
        Edge::new(s[0], s[1]),
        Edge::new(s[1], s[2]),
        Edge::new(s[2], s[0]),
    ];
    // Tiny triangles (most of a dense mesh) often cover no pixel centre at
    // all: test their few candidate pixels now and skip the planes, the
    // shading payload and the binning when none is covered.
    if (bbox[2] - bbox[0] + 1) * (bbox[3] - bbox[1] + 1) <= SMALL_BBOX_PIXELS {
        let covers = |x: i32, y: i32| edges.iter().all(|e| e.at_pixel(x, y) >= 0);
        let any = (bbox[1]..=bbox[3]).any(|y| (bbox[0]..=bbox[2]).any(|x| covers(x, y)));
        if !any {
            return;
        }
    }

    // Attribute planes in f64, relative to the centre of pixel (x0, y0).
    let px = s.map(|p| [p[0].to_pixels(), p[1].to_pixels()]);
    let (e1x, e1y) = (px[1][0] - px[0][0], px[1][1] - px[0][1]);
    let (e2x, e2y) = (px[2][0] - px[0][0], px[2][1] - px[0][1]);
    // One division per triangle; the eight plane slopes multiply by it.
    let inv_det = 1.0 / (e1x * e2y - e1y * e2x);
    let ox = f64::from(bbox[0]) + 0.5 - px[0][0];
    let oy = f64::from(bbox[1]) + 0.5 - px[0][1];
    let plane = |f: [f64; 3]| {
        let (d1, d2) = (f[1] - f[0], f[2] - f[0]);
        let dx = (d1 * e2y - d2 * e1y) * inv_det;
        let dy = (d2 * e1x - d1 * e2x) * inv_det;
        #[expect(
            clippy::cast_possible_truncation,
            reason = "planes are stored in f32 by design"
        )]
        Plane {
            c: (f[0] + dx * ox + dy * oy) as f32,
            dx: dx as f32,
            dy: dy as f32,
        }
    };
    let payload = match *pay {
        Some(p) => p,
        None => {
            let p = match payload() {
                Source::Ready(p) => p,
                Source::Phong(attrs, material) => {
                    chunk.phong.push(attrs);
                    Payload::Phong {
                        attr: u32::try_from(chunk.phong.len() - 1).unwrap_or(0),
                        material,
                    }
                }
            };
            *pay = Some(p);
            p
        }
    };
    // Flat shading interpolates nothing: only the depth plane is needed.
    let [q, qb1, qb2] = if matches!(payload, Payload::Flat(_)) {
        [Plane::default(); 3]
    } else {
        [
            plane(order.map(|k| f64::from(q[k]))),
            plane(order.map(|k| f64::from(q[k]) * f64::from(bary[k].y))),
            plane(order.map(|k| f64::from(q[k]) * f64::from(bary[k].z))),
        ]
    };
    let tri = SetupTri {
        edges,
        bbox,
        z: plane(order.map(|k| f64::from(z[k]))),
        q,
        qb1,
        qb2,
        payload,
    };
    // A pixel's id keeps the local index in 16 bits (chunks are smaller).
    if u16::try_from(chunk.tris.len()).is_err() {
        return;
    }
    chunk.tris.push(tri);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Chunks of at most 8192 triangles (the local-index limit), at least 512
    /// of a mesh that has that many, and at most about eight chunks below 65,536
    /// triangles, so a small mesh's setup is shared between threads.
    /// The jobs cover every mesh's triangles once, in order, in `chunk_len`
    /// chunks; past 2¹⁶ chunks every mesh falls back to full chunks, and past
    /// 2¹⁶ of those the scene is refused. Both limits are tested at exactly 2¹⁶.
    #[test]
    fn setup_jobs_cover_every_triangle_and_respect_the_chunk_limit() {
        let counts = [0, 1, 1_280, 20_000, 100_000];
        let jobs = setup_jobs(&counts).expect("a few meshes");
        for (mi, &n) in counts.iter().enumerate() {
            let mine: Vec<_> = jobs.iter().filter(|j| j.0 == mi).collect();
            let mut next = 0;
            for &&(_, s, e) in &mine {
                assert_eq!(s, next, "mesh {mi}: contiguous");
                assert!(e > s && e - s <= chunk_len(n), "mesh {mi}: {s}..{e}");
                next = e;
            }
            assert_eq!(next, n, "mesh {mi}: every triangle");
        }
        let per_mesh: Vec<usize> = (0..counts.len())
            .map(|mi| jobs.iter().filter(|j| j.0 == mi).count())
            .collect();
        assert_eq!(per_mesh, [0, 1, 3, 8, 13], "chunks per mesh");
        assert!(jobs.windows(2).all(|w| w[0] < w[1]), "in draw order");

        // 2¹⁵ meshes of 600 triangles: two chunks each, exactly 2¹⁶: kept split.
        let split = setup_jobs(&[600; 1 << 15]).expect("at the limit");
        assert_eq!(split.len(), 1 << 16, "split at exactly the limit");
        // 2¹⁶ such meshes: 2¹⁷ split chunks, so one chunk each, exactly 2¹⁶.
        let whole = setup_jobs(&[600; 1 << 16]).expect("one chunk per mesh");
        assert_eq!(whole.len(), 1 << 16, "one chunk per mesh");
        assert!(
            whole.iter().all(|&(_, s, e)| s == 0 && e == 600),
            "whole meshes"
        );
        // One more mesh is more than a frame can index.
        assert_eq!(setup_jobs(&[1; (1 << 16) + 1]), None, "too many chunks");
    }

    #[test]
    fn chunk_len_splits_small_meshes_and_caps_large_ones() {
        assert_eq!(chunk_len(0), 512, "an empty mesh makes no chunk either way");
        assert_eq!(chunk_len(1), 512, "tiny mesh: one chunk");
        assert_eq!(chunk_len(1_280), 512, "the study's sphere: three chunks");
        assert_eq!(chunk_len(20_000), 2_500, "a CAD part: eight chunks");
        assert_eq!(chunk_len(65_536), 8_192, "eight full chunks");
        assert_eq!(chunk_len(1 << 20), 8_192, "large mesh: capped");
        for n in (1..200_000).step_by(997) {
            let len = chunk_len(n);
            assert!((512..=8_192).contains(&len), "{n}: {len}");
            let chunks = n.div_ceil(len);
            assert!(
                chunks <= 8 || len == 8_192,
                "{n} triangles: {chunks} chunks of {len}"
            );
            assert!(
                chunks >= 8 || len == 512 || n < 4_096,
                "{n} triangles: only {chunks} chunks of {len}"
            );
        }
    }

    /// Clip position of window pixel (x, y) at depth z, w = 1, on a 64×64 target.
    fn at(x: f32, y: f32, z: f32, w: f32) -> Vec4 {
        Vec4::new((x / 32.0 - 1.0) * w, (1.0 - y / 32.0) * w, z * w, w)
    }

    /// Sets up one triangle with a Gouraud payload (a flat one gets no
    /// interpolation planes).
    fn one(vp: &Viewport, p: [Vec4; 3]) -> Chunk {
        setup_chunk(
            vp,
            1,
            |_| p.map(|p| Corner::new(vp, p)),
            |_| Source::Ready(Payload::Gouraud([Vec3::ONE; 3])),
        )
    }

    /// The projected area against the f64 cross product of the window
    /// coordinates: equal within the snapping (each corner moves by at most
    /// half a 1/256 pixel, which moves the area by at most half the
    /// perimeter times that, plus rounding); `None` once a corner leaves
    /// the guard band or is behind the eye.
    #[test]
    fn projected_areas() {
        let vp = Viewport::new(64, 64, false);
        proptest::proptest!(|(c in proptest::array::uniform3((
            -100.0f32..164.0, -100.0f32..164.0, 0.5f32..4.0)))| {
            let corners = c.map(|(x, y, w)| Corner::new(&vp, at(x, y, 0.5, w)));
            let area = projected_area(&corners).expect("inside the guard band");
            let p = c.map(|(x, y, _)| glam::DVec2::new(f64::from(x), f64::from(y)));
            let exact = (p[1] - p[0]).perp_dot(p[2] - p[0]).abs() / 2.0;
            let perimeter = (p[1] - p[0]).length() + (p[2] - p[1]).length() + (p[0] - p[2]).length();
            let tolerance = perimeter * 0.5 / 256.0 + 1e-3;
            proptest::prop_assert!((area - exact).abs() <= tolerance, "{area} vs {exact}");
        });
        let inside = at(10.0, 10.0, 0.5, 1.0);
        let far = at(1e6, 10.0, 0.5, 1.0);
        let behind = Vec4::new(0.0, 0.0, 0.5, -1.0);
        for out in [far, behind] {
            let c = [inside, at(20.0, 10.0, 0.5, 1.0), out].map(|p| Corner::new(&vp, p));
            assert_eq!(projected_area(&c), None);
        }
        let c = [
            at(0.0, 0.0, 0.5, 1.0),
            at(8.0, 0.0, 0.5, 2.0),
            at(0.0, 4.0, 0.5, 1.0),
        ];
        assert_eq!(
            projected_area(&c.map(|p| Corner::new(&vp, p))),
            Some(16.0),
            "8×4/2"
        );
    }

    /// A flat payload gets the depth plane and no interpolation planes.
    #[test]
    fn flat_payloads_get_only_the_depth_plane() {
        let vp = Viewport::new(64, 64, false);
        let p = [
            at(4.0, 4.0, 0.1, 1.0),
            at(60.0, 8.0, 0.5, 2.0),
            at(10.0, 60.0, 0.9, 1.5),
        ];
        let flat = setup_chunk(
            &vp,
            1,
            |_| p.map(|p| Corner::new(&vp, p)),
            |_| Source::Ready(Payload::Flat(Vec3::ONE)),
        );
        let smooth = one(&vp, p);
        let (f, s) = (&flat.tris[0], &smooth.tris[0]);
        assert_eq!((f.edges, f.bbox, f.z), (s.edges, s.bbox, s.z));
        assert_eq!([f.q, f.qb1, f.qb2], [Plane::default(); 3]);
        assert_ne!(s.q, Plane::default());
    }

    /// f32 plane coefficients from f64: a few ULP of values O(1).
    const PLANE_TOL: f32 = 1e-5;

    #[test]
    fn planes_reproduce_vertex_values() {
        let vp = Viewport::new(64, 64, false);
        let c = one(
            &vp,
            [
                at(10.5, 10.5, 0.1, 1.0),
                at(50.5, 12.5, 0.5, 2.0),
                at(20.5, 40.5, -0.3, 4.0),
            ],
        );
        assert_eq!(c.tris.len(), 1, "set up");
        let t = c.tris[0];
        // Vertex 0 is at a pixel centre: depth and barycentrics exact there.
        let b = t.barycentrics(10, 10);
        let (dx, dy) = t.offset(10, 10);
        assert!((t.z.at(dx, dy) - 0.1).abs() < PLANE_TOL, "z at v0");
        assert!((t.q.at(dx, dy) - 1.0).abs() < PLANE_TOL, "1/w at v0");
        // The swap for orientation never changes which source corner is which.
        assert!(
            (b[0] - 1.0).abs() < PLANE_TOL && b[1].abs() < PLANE_TOL,
            "β at v0: {b:?}"
        );
        let b = t.barycentrics(20, 40);
        assert!((b[2] - 1.0).abs() < PLANE_TOL, "β at v2: {b:?}");
    }

    #[test]
    fn perspective_correct_midpoint() {
        // The screen midpoint of an edge with w = 1 and w = 3 is the clip-space
        // point at β = 1/(1+3) = 0.25 from the near end.
        let vp = Viewport::new(64, 64, false);
        let c = one(
            &vp,
            [
                at(0.5, 0.5, 0.0, 1.0),
                at(40.5, 0.5, 0.0, 3.0),
                at(0.5, 40.5, 0.0, 1.0),
            ],
        );
        let b = c.tris[0].barycentrics(20, 0);
        assert!((b[1] - 0.25).abs() < PLANE_TOL, "β₁ = 0.25: {b:?}");
    }

    #[test]
    fn culling_uses_gl_orientation() {
        let front = [
            at(10.0, 50.0, 0.0, 1.0),
            at(50.0, 50.0, 0.0, 1.0),
            at(30.0, 10.0, 0.0, 1.0),
        ];
        let back = [front[0], front[2], front[1]];
        let culled = Viewport::new(64, 64, true);
        let all = Viewport::new(64, 64, false);
        assert_eq!(one(&culled, front).tris.len(), 1, "CCW (y up) is front");
        assert_eq!(one(&culled, back).tris.len(), 0, "CW is culled");
        assert_eq!(one(&all, back).tris.len(), 1, "no culling by default");
    }

    #[test]
    fn behind_the_eye_and_degenerate_triangles_never_divide_by_zero() {
        let vp = Viewport::new(64, 64, false);
        let behind = [
            at(10.0, 10.0, 0.0, -1.0),
            at(50.0, 10.0, 0.0, -1.0),
            at(30.0, 50.0, 0.0, -1.0),
        ];
        assert!(one(&vp, behind).tris.is_empty(), "entirely behind");
        let w0 = [
            Vec4::new(0.0, 0.0, 0.0, 0.0),
            at(50.0, 10.0, 0.0, 1.0),
            at(30.0, 50.0, 0.0, 1.0),
        ];
        for t in one(&vp, w0).tris {
            assert!(t.q.c.is_finite() && t.z.c.is_finite(), "finite planes");
        }
        let nan = [
            Vec4::NAN,
            at(50.0, 10.0, 0.0, 1.0),
            at(30.0, 50.0, 0.0, 1.0),
        ];
        assert!(one(&vp, nan).tris.is_empty(), "NaN vertex skipped");
        let line = [
            at(10.0, 10.0, 0.0, 1.0),
            at(20.0, 20.0, 0.0, 1.0),
            at(30.0, 30.0, 0.0, 1.0),
        ];
        assert!(one(&vp, line).tris.is_empty(), "zero area skipped");
    }

    #[test]
    fn tiny_triangles_that_miss_every_pixel_centre_are_dropped() {
        let vp = Viewport::new(64, 64, false);
        // Inside pixel (10, 10) but away from its centre (10.5, 10.5).
        let miss = [
            at(10.1, 10.1, 0.0, 1.0),
            at(10.3, 10.1, 0.0, 1.0),
            at(10.1, 10.3, 0.0, 1.0),
        ];
        assert!(one(&vp, miss).tris.is_empty(), "covers no centre");
        // Around the centre: kept.
        let hit = [
            at(10.3, 10.3, 0.0, 1.0),
            at(10.8, 10.3, 0.0, 1.0),
            at(10.3, 10.8, 0.0, 1.0),
        ];
        assert_eq!(one(&vp, hit).tris.len(), 1, "covers (10, 10)");
    }

    #[test]
    fn crossing_the_near_plane_is_clipped_and_binned() {
        let vp = Viewport::new(64, 64, false);
        // Two vertices in front, one behind the eye.
        let p = [
            at(10.0, 10.0, 0.0, 1.0),
            at(50.0, 10.0, 0.0, 1.0),
            Vec4::new(0.0, -0.5, 1.5, -1.0),
        ];
        let c = one(&vp, p);
        assert!(!c.tris.is_empty(), "the visible part remains");
        for t in &c.tris {
            assert!(t.q.c > 0.0, "1/w > 0");
            let (dx, dy) = t.offset(t.bbox[0], t.bbox[1]);
            assert!(
                t.z.at(dx, dy) >= -1.0 - PLANE_TOL,
                "z ≥ −1 after the near clip"
            );
        }
        let binned = c.bins.len();
        assert!(binned >= c.tris.len(), "every triangle is in a bin");
    }
}
