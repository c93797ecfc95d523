//! Tile rasterization: visibility first, then one shading evaluation per
//! covered pixel.
//!
//! A tile (32×32 pixels) is processed in two passes over local buffers that
//! stay in L1:
//!
//! 1. **Visibility.** For every triangle binned to the tile, in submission
//!    order, the three edge functions are stepped incrementally from row to
//!    row of the triangle's bounding box clipped to the tile; in each row the
//!    covered pixels form one interval, solved exactly in integers from the
//!    three edge values (`E + k·∂E/∂x ≥ 0`, a ceiling or floor division per
//!    edge), so the pixel loop does no edge tests; bounding boxes narrower
//!    than `NARROW` pixels (most triangles of a dense mesh) step the edge
//!    functions pixel by pixel instead, which is cheaper than the divisions.
//!    Both give exactly the same pixels. A covered pixel runs the
//!    depth test `z < depth` (`GL_LESS`, depth cleared to 1, the far plane) and
//!    on success records the depth and the triangle's id.
//! 2. **Shading.** Every pixel with an id is shaded once, with that
//!    triangle's perspective-correct barycentrics (runs of four pixels of one
//!    triangle in a row are interpolated together, four lanes of f32, with
//!    the scalar path's operations in the same order: bit-identical); the
//!    others get the background. The frame is allocated zeroed, so with the default +0
//!    background, uncovered tiles are never written at all.
//!
//! For opaque triangles under `GL_LESS` the colour that survives in a forward
//! renderer is the colour of the triangle that wins the depth test, so
//! deferring the shading changes no pixel, but it shades each pixel once
//! instead of once per covering fragment. A forward pass with an early depth
//! test was turned down: drawn front to back it is as fast, but no
//! submission order is guaranteed, and on a closed mesh without culling half
//! of the fragments (the back faces) would be shaded only to be overwritten.
//!
//! **Depth precision.** Depth is the NDC `z/w` in f32, evaluated per pixel
//! from its plane (relative error ≈ 2⁻²⁴ of the plane's terms) and compared
//! with strict `<`; OpenGL's 24-bit window depth has a step of 2⁻²³ in the
//! same [−1, 1] range, so both resolve the same surfaces except where two
//! surfaces lie within about one 24-bit step of each other.
//!
//! Every value a pixel gets depends only on the pixel and on the triangle
//! list, never on the tile or thread that computed it: the output is
//! bit-identical for any number of threads.

use glam::Vec3;

use crate::setup::{Chunk, SetupTri, TILE};
use crate::shader::PixelShader;

/// Id of "no triangle".
const NONE: u32 = u32::MAX;

/// Below this many pixels per row (of the bounding box in a tile) the
/// visibility pass steps the edge functions pixel by pixel instead of
/// solving each row's span.
const NARROW: i32 = 8;

/// Pixels per tile.
const TILE_PIXELS: usize = (TILE * TILE) as usize;

/// Renders tile row `ty` into `band` (rows `ty·TILE ..`, full width
/// `width`, all +0 on entry), returning the number of pixels shaded.
///
/// Every pixel of the band is written once: with its triangle's colour, or
/// with `background` where no triangle covers it. Tiles that no triangle
/// touches are left alone when the background is +0 (the band is already
/// zero), so a sparse frame costs little more than its allocation.
pub(crate) fn render_band(
    chunks: &[Chunk],
    shader: &PixelShader<'_>,
    background: Vec3,
    width: u32,
    tiles_x: usize,
    ty: usize,
    band: &mut [Vec3],
) -> usize {
    let tile = usize::try_from(TILE).unwrap_or(1);
    let w = usize::try_from(width).unwrap_or(0).max(1);
    let rows = band.len() / w;
    let zero_background = background.to_array().iter().all(|c| c.to_bits() == 0);
    let mut depth = [1.0f32; TILE_PIXELS];
    let mut ids = [NONE; TILE_PIXELS];
    let mut shaded = 0;
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_possible_wrap,
        reason = "≤ 16384"
    )]
    let y0 = (ty * tile) as i32;
    for tx in 0..tiles_x {
        let bin = ty * tiles_x + tx;
        let cols = tile.min(w - tx * tile);
        if chunks.iter().all(|c| c.bins[bin].is_empty()) {
            if !zero_background {
                for y in 0..rows {
                    band[y * w + tx * tile..y * w + tx * tile + cols].fill(background);
                }
            }
            continue;
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_possible_wrap,
            reason = "≤ 16384"
        )]
        let (x0, nx, ny) = ((tx * tile) as i32, cols as i32, rows as i32);
        depth.fill(1.0);
        ids.fill(NONE);
        for (ci, chunk) in chunks.iter().enumerate() {
            let base = u32::try_from(ci).unwrap_or(0) << 16;
            for &l in &chunk.bins[bin] {
                let t = &chunk.tris[usize::from(l)];
                visibility(t, base | u32::from(l), x0, y0, nx, ny, &mut depth, &mut ids);
            }
        }
        for y in 0..rows {
            let row = &mut band[y * w + tx * tile..y * w + tx * tile + cols];
            let row_ids = &ids[y * tile..y * tile + cols];
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_possible_wrap,
                reason = "< TILE"
            )]
            let py = y0 + y as i32;
            let mut x = 0;
            while x < cols {
                let id = row_ids[x];
                if id == NONE {
                    row[x] = background;
                    x += 1;
                    continue;
                }
                // A run of pixels of one triangle: four at a time, then one by one.
                let mut end = x + 1;
                while end < cols && row_ids[end] == id {
                    end += 1;
                }
                shaded += end - x;
                let chunk = &chunks[(id >> 16) as usize];
                let t = &chunk.tris[(id & 0xffff) as usize];
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_possible_wrap,
                    reason = "< TILE"
                )]
                let px = |x: usize| x0 + x as i32;
                while x + 4 <= end {
                    row[x..x + 4].copy_from_slice(&shader.shade4(chunk, t, px(x), py));
                    x += 4;
                }
                while x < end {
                    row[x] = shader.shade(chunk, t, px(x), py);
                    x += 1;
                }
            }
        }
    }
    shaded
}

/// Pass 1 for one triangle over the tile at (`x0`, `y0`) of `nx`×`ny` pixels.
#[expect(clippy::too_many_arguments, reason = "hot inner function, kept flat")]
#[inline]
fn visibility(
    t: &SetupTri,
    id: u32,
    x0: i32,
    y0: i32,
    nx: i32,
    ny: i32,
    depth: &mut [f32; TILE_PIXELS],
    ids: &mut [u32; TILE_PIXELS],
) {
    let xa = t.bbox[0].max(x0);
    let xb = t.bbox[2].min(x0 + nx - 1);
    let ya = t.bbox[1].max(y0);
    let yb = t.bbox[3].min(y0 + ny - 1);
    if xa > xb || ya > yb {
        return;
    }
    let [e0, e1, e2] = t.edges;
    let (sx0, sx1, sx2) = (e0.step_x(), e1.step_x(), e2.step_x());
    let (sy0, sy1, sy2) = (e0.step_y(), e1.step_y(), e2.step_y());
    let mut r0 = e0.at_pixel(xa, ya);
    let mut r1 = e1.at_pixel(xa, ya);
    let mut r2 = e2.at_pixel(xa, ya);
    if xb - xa < NARROW {
        // Few pixels per row (most triangles of a dense mesh): stepping the
        // edge functions is cheaper than the divisions of `span`.
        for y in ya..=yb {
            let (mut w0, mut w1, mut w2) = (r0, r1, r2);
            let base = usize::try_from(y - y0).unwrap_or(0) * TILE as usize;
            #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
            let zrow = t.z.c + t.z.dy * (y - t.bbox[1]) as f32;
            for x in xa..=xb {
                if (w0 | w1 | w2) >= 0 {
                    #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
                    let z = zrow + t.z.dx * (x - t.bbox[0]) as f32;
                    let i = base + usize::try_from(x - x0).unwrap_or(0);
                    if z < depth[i] {
                        depth[i] = z;
                        ids[i] = id;
                    }
                }
                w0 += sx0;
                w1 += sx1;
                w2 += sx2;
            }
            r0 += sy0;
            r1 += sy1;
            r2 += sy2;
        }
        return;
    }
    let last = i64::from(xb - xa);
    for y in ya..=yb {
        // The covered pixels of a row are an interval (the triangle is
        // convex), found exactly from the three edge values at `xa`.
        let (a0, b0) = span(r0, sx0, last);
        let (a1, b1) = span(r1, sx1, last);
        let (a2, b2) = span(r2, sx2, last);
        let (lo, hi) = (a0.max(a1).max(a2), b0.min(b1).min(b2));
        r0 += sy0;
        r1 += sy1;
        r2 += sy2;
        if lo > hi {
            continue;
        }
        // lo, hi ∈ [0, last] ⊂ [0, TILE).
        #[expect(
            clippy::cast_possible_truncation,
            reason = "0 ≤ lo ≤ hi < TILE after the intersection"
        )]
        let (lo, hi) = (lo as i32 + xa, hi as i32 + xa);
        let base = usize::try_from(y - y0).unwrap_or(0) * TILE as usize;
        #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
        let fy = (y - t.bbox[1]) as f32;
        let zrow = t.z.c + t.z.dy * fy;
        let start = base + usize::try_from(lo - x0).unwrap_or(0);
        let end = base + usize::try_from(hi - x0).unwrap_or(0) + 1;
        let d0 = lo - t.bbox[0];
        for (k, (d, i)) in depth[start..end]
            .iter_mut()
            .zip(&mut ids[start..end])
            .enumerate()
        {
            #[expect(
                clippy::cast_precision_loss,
                clippy::cast_possible_truncation,
                clippy::cast_possible_wrap,
                reason = "offsets ≤ 16384 are exact"
            )]
            let z = zrow + t.z.dx * (d0 + k as i32) as f32;
            if z < *d {
                *d = z;
                *i = id;
            }
        }
    }
}

/// The pixels `k ∈ [0, last]` of a row where the edge value `r + s·k` is
/// ≥ 0, as an inclusive interval (empty when `lo > hi`). Exact integer
/// arithmetic: the same pixels as stepping the edge function one by one.
#[inline]
fn span(r: i64, s: i64, last: i64) -> (i64, i64) {
    if s > 0 {
        // r + s·k ≥ 0  ⇔  k ≥ ⌈−r/s⌉.
        let lo = if r >= 0 { 0 } else { (-r + s - 1) / s };
        (lo, last)
    } else if s < 0 {
        // r + s·k ≥ 0  ⇔  k ≤ ⌊r/(−s)⌋ (none when r < 0).
        if r < 0 {
            (1, 0)
        } else {
            (0, (r / -s).min(last))
        }
    } else if r >= 0 {
        (0, last)
    } else {
        (1, 0)
    }
}
