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
//!    than `NARROW` (8) pixels (most triangles of a dense mesh) are
//!    tested eight pixels of a row at once instead, the edge functions in
//!    `i32` lanes where their values fit (checked per triangle and tile),
//!    which is cheaper than the divisions. All give exactly the same
//!    pixels. A covered pixel runs the depth test `z < depth` (`GL_LESS`,
//!    depth cleared to 1, the far plane) and on success records the depth
//!    and the triangle's id.
//! 2. **Shading.** Every pixel with an id is shaded once, with that
//!    triangle's perspective-correct barycentrics; the others get the
//!    background. Flat runs are filled with one colour; Gouraud runs are
//!    interpolated sixteen pixels at a time (the last block of a run
//!    masked); Phong pixels are interpolated run by run into a
//!    per-tile queue ([`PhongQueue`], structure of arrays) and lit sixteen at
//!    a time by `phong_lighting::shade_lanes`, so the lanes stay full however
//!    small the triangles are. Every lane performs the scalar path's
//!    operations in its order. The colours go to a [`Sink`]: a float frame
//!    (allocated zeroed, so with the default +0 background uncovered tiles
//!    are never written at all) or 8-bit RGBA words.
//!
//! The whole band loop is `#[inline(always)]` down to the lighting and is
//! compiled once per instruction set (`simd.rs`); `SimdPath::Scalar` runs
//! the round-one code (one `shade` per pixel), the reference of the tests.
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

use std::cell::Cell;

use glam::Vec3;
use phong_lighting::{LANES, LaneMask, Lanes, SurfaceLanes, Vec3Lanes, shade_lanes_with};
use pulp::{Simd, WithSimd};

use crate::frame::quantize;
use crate::options::Shading;
use crate::par::prelude::*;
use crate::setup::{Chunk, Payload, SetupTri, TILE};
use crate::shader::{PixelShader, clamp01_vectors, unit_vectors};
use crate::simd::{SimdPath, any_word_set, dispatch};

/// Where a band's pixels go: linear floats or 8-bit RGBA, indexed by pixel
/// (`y·width + x` within the band).
pub(crate) trait Sink {
    /// Whether every pixel already holds the background (a zeroed frame and
    /// a +0 background): tiles that no triangle touches are then not written.
    fn holds_background(&self) -> bool;
    /// The number of pixels.
    fn pixels(&self) -> usize;
    /// Pixel `i` gets the clamped colour `c`.
    fn set(&mut self, i: usize, c: Vec3);
    /// Pixel `at[k]` gets lane `k` of the clamped colours `c`, for `k < count`.
    #[inline(always)]
    fn set_lanes<S: Simd>(&mut self, _simd: S, at: &[u32; LANES], count: usize, c: &Vec3Lanes) {
        for (k, &i) in at.iter().enumerate().take(count) {
            self.set(i as usize, c.lane(k));
        }
    }
    /// Pixels `i..i + count` (one run) get lanes `0..count` of the clamped
    /// colours `c`. `room ≥ count` pixels from `i` on are the run and the
    /// rest of its frame row, which the caller writes again afterwards (runs
    /// go left to right and tiles in order): a sink may store all
    /// [`LANES`] lanes at once where they fit in `room`.
    #[inline(always)]
    fn set_run<S: Simd>(&mut self, _simd: S, i: usize, count: usize, _room: usize, c: &Vec3Lanes) {
        for k in 0..count {
            self.set(i + k, c.lane(k));
        }
    }
    /// Pixels `i..i + n` get the background.
    fn fill_background(&mut self, i: usize, n: usize);
    /// Pixels `i..i + n` get the clamped colour `c`; `room ≥ n` as for
    /// [`Sink::set_run`].
    fn fill_color(&mut self, i: usize, n: usize, room: usize, c: Vec3);
}

/// A band of a float frame; `fresh` when it was allocated zeroed.
pub(crate) struct Floats<'a> {
    /// The band's pixels.
    pub(crate) pixels: &'a mut [Vec3],
    /// The (clamped) background colour.
    pub(crate) background: Vec3,
    /// Every pixel is +0 on entry.
    pub(crate) fresh: bool,
}

/// A band of an RGBA8 image: `round(255·c)` per channel, alpha 255.
pub(crate) struct Rgba8<'a> {
    /// The band's bytes, four per pixel.
    pub(crate) bytes: &'a mut [u8],
    /// The background's four bytes.
    pub(crate) background: [u8; 4],
}

impl<'a> Rgba8<'a> {
    /// The band `bytes` with the (clamped) background `c`.
    pub(crate) fn new(bytes: &'a mut [u8], c: Vec3) -> Self {
        Rgba8 {
            bytes,
            background: [quantize(c.x), quantize(c.y), quantize(c.z), 255],
        }
    }
}

impl Sink for Floats<'_> {
    #[inline(always)]
    fn pixels(&self) -> usize {
        self.pixels.len()
    }
    #[inline(always)]
    fn holds_background(&self) -> bool {
        self.fresh && self.background.to_array().iter().all(|c| c.to_bits() == 0)
    }
    #[inline(always)]
    fn set(&mut self, i: usize, c: Vec3) {
        self.pixels[i] = c;
    }
    #[inline(always)]
    fn fill_background(&mut self, i: usize, n: usize) {
        self.pixels[i..i + n].fill(self.background);
    }
    #[inline(always)]
    fn fill_color(&mut self, i: usize, n: usize, _room: usize, c: Vec3) {
        self.pixels[i..i + n].fill(c);
    }
}

impl Sink for Rgba8<'_> {
    #[inline(always)]
    fn pixels(&self) -> usize {
        self.bytes.len() / 4
    }
    #[inline(always)]
    fn holds_background(&self) -> bool {
        false
    }
    #[inline(always)]
    fn fill_background(&mut self, i: usize, n: usize) {
        let out = &mut self.bytes[4 * i..4 * (i + n)];
        // Whole pixels as `[u8; 4]`: `fill` compiles to vector stores. A
        // long span is filled for its first 64 pixels and then doubled by
        // block copies (`memmove`): 3-5 % off the raster time of frames
        // with much background (`docs/raster-performance.md`).
        let first = out.len().min(BLOCK_FILL);
        out[..first].as_chunks_mut::<4>().0.fill(self.background);
        let mut done = first;
        while done < out.len() {
            let len = done.min(out.len() - done);
            out.copy_within(..len, done);
            done += len;
        }
    }
    #[inline(always)]
    fn fill_color(&mut self, i: usize, n: usize, room: usize, c: Vec3) {
        let word = [quantize(c.x), quantize(c.y), quantize(c.z), 255];
        // A short run as one block of sixteen words (one vector store),
        // the pixels past it to be written again.
        if n <= LANES
            && room >= LANES
            && let Some(block) = self.bytes.get_mut(4 * i..4 * (i + LANES))
        {
            block.as_chunks_mut::<4>().0.fill(word);
            return;
        }
        self.bytes[4 * i..4 * (i + n)]
            .as_chunks_mut::<4>()
            .0
            .fill(word);
    }
    #[inline(always)]
    fn set(&mut self, i: usize, c: Vec3) {
        let px = &mut self.bytes[4 * i..4 * i + 4];
        px[0] = quantize(c.x);
        px[1] = quantize(c.y);
        px[2] = quantize(c.z);
        px[3] = 255;
    }
    #[inline(always)]
    fn set_lanes<S: Simd>(&mut self, simd: S, at: &[u32; LANES], count: usize, c: &Vec3Lanes) {
        // Quantised in lanes (the same exact rounding as `quantize`), then
        // stored as one little-endian RGBA word per pixel.
        let word = rgba_words(simd, c);
        // Pixels of one tile row come in order: where the block's pixels
        // are consecutive, one copy (a vector store) instead of a store
        // per pixel.
        let first = at[0];
        let contiguous = consecutive(simd, at, count);
        let start = first as usize;
        if contiguous && let Some(block) = self.bytes.get_mut(4 * start..4 * (start + count)) {
            for (px, w) in block.as_chunks_mut::<4>().0.iter_mut().zip(word) {
                *px = w.to_le_bytes();
            }
            return;
        }
        for (k, &i) in at.iter().enumerate().take(count) {
            let i = i as usize;
            self.bytes[4 * i..4 * i + 4].copy_from_slice(&word[k].to_le_bytes());
        }
    }
    #[inline(always)]
    fn set_run<S: Simd>(&mut self, simd: S, i: usize, count: usize, room: usize, c: &Vec3Lanes) {
        let words = rgba_words(simd, c);
        // All sixteen words at once where they fit (one vector store), the
        // pixels past the run to be written again.
        if room >= LANES
            && let Some(block) = self.bytes.get_mut(4 * i..4 * (i + LANES))
        {
            for (px, w) in block.as_chunks_mut::<4>().0.iter_mut().zip(words) {
                *px = w.to_le_bytes();
            }
            return;
        }
        // One bounds check and one contiguous copy for the whole run.
        for (px, w) in self.bytes[4 * i..4 * (i + count)]
            .as_chunks_mut::<4>()
            .0
            .iter_mut()
            .zip(words)
        {
            *px = w.to_le_bytes();
        }
    }
}

/// Whether the first `count` of `at` are `at[0], at[0] + 1, …`, a vector
/// at a time: a vector compare with `at[0] + lane` per vector and one test
/// of the words that differ.
#[inline(always)]
fn consecutive<S: Simd>(simd: S, at: &[u32; LANES], count: usize) -> bool {
    let first = simd.splat_u32s(at[0]);
    #[expect(clippy::cast_possible_truncation, reason = "count ≤ LANES")]
    let count = simd.splat_u32s(count as u32);
    let (none, all) = (simd.splat_u32s(0), simd.splat_u32s(u32::MAX));
    let lanes = S::as_simd_u32s(&LANE_NUMBERS).0;
    let mut off = none;
    for (&v, &lane) in S::as_simd_u32s(at).0.iter().zip(lanes) {
        let fits = simd.or_m32s(
            simd.equal_u32s(v, simd.add_u32s(first, lane)),
            simd.greater_than_or_equal_u32s(lane, count),
        );
        off = simd.or_u32s(off, simd.select_u32s(fits, none, all));
    }
    !any_word_set(simd, off)
}

/// The little-endian RGBA words (alpha 255) of lanes of clamped colours
/// (each lane in [0, 1], no NaN), quantised as [`quantize`] does, with
/// `simd`'s vector operations: `quantize`'s steps per lane (its clamp
/// leaves these lanes unchanged), so the same bytes. Written as plain loops,
/// the optimiser took the three channels apart lane by lane to pack them,
/// about 40 scalar instructions per block of sixteen pixels more.
#[inline(always)]
fn rgba_words<S: Simd>(simd: S, c: &Vec3Lanes) -> [u32; LANES] {
    let alpha = simd.splat_u32s(255 << 24);
    let (eight, sixteen) = (simd.splat_u32s(8), simd.splat_u32s(16));
    let mut word = [0u32; LANES];
    let (r, g, b) = (vectors::<S>(&c.x), vectors::<S>(&c.y), vectors::<S>(&c.z));
    let (out, _) = S::as_mut_simd_u32s(&mut word);
    for (k, w) in out.iter_mut().enumerate() {
        let g = simd.wrapping_dyn_shl_u32s(quantize_vector(simd, g[k]), eight);
        let b = simd.wrapping_dyn_shl_u32s(quantize_vector(simd, b[k]), sixteen);
        *w = simd.or_u32s(
            simd.or_u32s(quantize_vector(simd, r[k]), g),
            simd.or_u32s(b, alpha),
        );
    }
    word
}

/// [`quantize`] of one of `simd`'s vectors of values in [0, 1] (no NaN; its
/// clamp leaves them unchanged), as integers: `round(255·v)` as the nearest
/// integer (ties to even), moved up where a tie went down (ties away from
/// zero). (An `#[inline(always)]` function, not a closure: a closure that
/// the optimiser leaves out of line is compiled without the caller's
/// instruction set, and this one was, its vector operations becoming
/// calls.)
#[inline(always)]
fn quantize_vector<S: Simd>(simd: S, v: S::f32s) -> S::u32s {
    // 2²³: adding it rounds [0, 255] to an integer.
    const MAGIC: f32 = 8_388_608.0;
    let x = simd.mul_f32s(v, simd.splat_f32s(255.0));
    let y = simd.add_f32s(x, simd.splat_f32s(MAGIC));
    let nearest = simd.sub_u32s(
        simd.transmute_u32s_f32s(y),
        simd.splat_u32s(MAGIC.to_bits()),
    );
    let rest = simd.sub_f32s(x, simd.sub_f32s(y, simd.splat_f32s(MAGIC)));
    let tie_down = simd.greater_than_or_equal_f32s(rest, simd.splat_f32s(0.5));
    simd.select_u32s(
        tie_down,
        simd.add_u32s(nearest, simd.splat_u32s(1)),
        nearest,
    )
}

/// Bytes of a background span written pixel by pixel before the block
/// copies (64 pixels).
const BLOCK_FILL: usize = 256;

/// Id of "no triangle".
const NONE: u32 = u32::MAX;

/// The visibility pass' buffers of one tile, which stay in L1: each pixel's
/// depth and the id of the triangle that won it.
struct TileBuffers {
    /// NDC depth of the nearest triangle so far, row by row.
    depth: [f32; TILE_PIXELS],
    /// Its id (chunk index · 2¹⁶ + local index), [`NONE`] where none.
    ids: [u32; TILE_PIXELS],
    /// `u32::MAX`, read through `black_box` once per buffer so that the
    /// optimiser cannot fold it into [`depth_lanes`]' blends.
    ones: u32,
}

impl TileBuffers {
    /// Cleared buffers.
    fn new() -> Self {
        TileBuffers {
            depth: [1.0; TILE_PIXELS],
            ids: [NONE; TILE_PIXELS],
            ones: std::hint::black_box(u32::MAX),
        }
    }

    /// Depth 1 (the far plane) and no triangle at every pixel.
    #[inline(always)]
    fn clear(&mut self) {
        self.depth.fill(1.0);
        self.ids.fill(NONE);
    }
}

/// Below this many pixels per row (of the bounding box in a tile) the
/// visibility pass steps the edge functions pixel by pixel instead of
/// solving each row's span.
const NARROW: i32 = 8;

/// Pixels per tile.
const TILE_PIXELS: usize = (TILE * TILE) as usize;

/// The raster stage's context, shared by every band of a frame.
#[derive(Debug)]
pub(crate) struct Tiles<'a, 'b> {
    /// The set-up triangles, in chunks.
    pub(crate) chunks: &'a [Chunk],
    /// Technique and lighting.
    pub(crate) shader: &'a PixelShader<'b>,
    /// Internal framebuffer width.
    pub(crate) width: u32,
    /// Tiles per row.
    pub(crate) tiles_x: usize,
    /// The instruction-set path (resolved).
    pub(crate) simd: SimdPath,
}

impl Tiles<'_, '_> {
    /// Renders every band (one per tile row, in order) in parallel; returns
    /// the pixels shaded flat, Gouraud and per pixel.
    pub(crate) fn run<T: Sink + Send>(
        &self,
        bands: impl IndexedParallelIterator<Item = T>,
    ) -> Shaded {
        // Collected, then summed in band order: the same code with rayon and with
        // the sequential stand-ins (whose `reduce` would be `Iterator::reduce`).
        let per_band: Vec<Shaded> = bands
            .enumerate()
            .map(|(ty, band)| self.band(ty, band))
            .collect();
        per_band
            .iter()
            .fold([0; 3], |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2]])
    }

    /// Renders tile row `ty` into `band` (rows `ty·TILE ..`, full width),
    /// returning the number of pixels shaded with each technique.
    ///
    /// Every pixel of the band is written once: with its triangle's colour,
    /// or with the sink's background where no triangle covers it. Tiles that
    /// no triangle touches are left alone when the sink already holds the
    /// background (a zeroed frame, a +0 background), so a sparse frame costs
    /// little more than its allocation. `simd` picks the compiled body:
    /// `Scalar` the per-pixel reference, the others the lanes.
    fn band(&self, ty: usize, band: impl Sink) -> Shaded {
        match self.simd {
            SimdPath::Scalar => band_tiles::<false, _>(pulp::Scalar::new(), self, ty, band),
            path => dispatch(
                path,
                BandOp {
                    tiles: self,
                    ty,
                    band,
                },
            ),
        }
    }
}

/// [`band_tiles`] with lanes, as one operation for [`dispatch`].
struct BandOp<'a, 'b, 'c, T> {
    tiles: &'a Tiles<'b, 'c>,
    ty: usize,
    band: T,
}

impl<T: Sink> WithSimd for BandOp<'_, '_, '_, T> {
    type Output = Shaded;
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> Shaded {
        band_tiles::<true, S>(simd, self.tiles, self.ty, self.band)
    }
}

/// Pixels shaded flat, Gouraud and per pixel (counted per run of one
/// triangle, never per pixel).
pub(crate) type Shaded = [usize; 3];

/// The index in [`Shaded`] of a payload's technique.
#[inline(always)]
fn kind(p: &Payload) -> usize {
    match p {
        Payload::Flat(_) => 0,
        Payload::Gouraud(_) => 1,
        Payload::Phong { .. } => 2,
    }
}

/// The tiles of one band; `LANES_PATH` shades Phong pixels through
/// [`PhongQueue`] and `shade_lanes`, otherwise one `shade` per pixel.
#[inline(always)]
fn band_tiles<const LANES_PATH: bool, S: Simd>(
    simd: S,
    tiles: &Tiles<'_, '_>,
    ty: usize,
    mut band: impl Sink,
) -> Shaded {
    let &Tiles {
        chunks,
        shader,
        width,
        tiles_x,
        ..
    } = tiles;
    let tile = usize::try_from(TILE).unwrap_or(1);
    let w = usize::try_from(width).unwrap_or(0).max(1);
    let rows = band.pixels() / w;
    let skip_empty = band.holds_background();
    let mut buf = TileBuffers::new();
    let mut shaded = [0; 3];
    let per_pixel = shader.shading.per_pixel();
    let mut queue = (LANES_PATH && per_pixel).then(PhongQueue::take);
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_possible_wrap,
        reason = "≤ 16384"
    )]
    let y0 = (ty * tile) as i32;
    // The first of the empty tiles just before `tx` (their background is
    // written row by row once the run of empty tiles ends: long rows go
    // through block copies).
    let mut empty_from = None;
    for tx in 0..=tiles_x {
        let bin = ty * tiles_x + tx;
        let empty = tx < tiles_x && chunks.iter().all(|c| c.bins.get(bin).is_empty());
        if empty {
            empty_from.get_or_insert(tx);
            continue;
        }
        if let Some(from) = empty_from.take()
            && !skip_empty
        {
            let n = (tx * tile).min(w) - from * tile;
            for y in 0..rows {
                band.fill_background(y * w + from * tile, n);
            }
        }
        if tx == tiles_x {
            break;
        }
        let cols = tile.min(w - tx * tile);
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_possible_wrap,
            reason = "≤ 16384"
        )]
        let (x0, nx, ny) = ((tx * tile) as i32, cols as i32, rows as i32);
        buf.clear();
        for (ci, chunk) in chunks.iter().enumerate() {
            let base = u32::try_from(ci).unwrap_or(0) << 16;
            for &l in chunk.bins.get(bin) {
                let t = &chunk.tris[usize::from(l)];
                visibility(t, base | u32::from(l), x0, y0, nx, ny, &mut buf);
            }
        }
        if let Some(q) = queue.as_deref_mut() {
            let s = q.shade_tile(
                simd,
                chunks,
                shader,
                &buf.ids,
                (x0, y0, cols, rows),
                &mut band,
                tx * tile,
                w,
            );
            for (a, b) in shaded.iter_mut().zip(s) {
                *a += b;
            }
            continue;
        }
        for r in TileRuns::new(chunks, &buf.ids, (x0, y0, cols, rows), (tx * tile, w)) {
            let Some((chunk, t)) = r.hit else {
                band.fill_background(r.at, r.len());
                continue;
            };
            shaded[kind(&t.payload)] += r.len();
            match t.payload {
                Payload::Flat(c) => band.fill_color(r.at, r.len(), r.room, c),
                // Sixteen at a time, however short the run: measured
                // cheaper than four at a time even on a dense mesh.
                Payload::Gouraud(c) if LANES_PATH => {
                    gouraud_run(simd, &mut band, t, c, &r);
                }
                _ => shade_pixels(&mut band, shader, chunk, t, &r),
            }
        }
    }
    if let Some(q) = queue {
        q.put_back();
    }
    shaded
}

/// Row `y` of a tile's ids.
#[inline(always)]
fn row_of(ids: &[u32; TILE_PIXELS], y: usize) -> &[u32; TILE as usize] {
    let (rows, _) = ids.as_chunks::<{ TILE as usize }>();
    &rows[y]
}

/// The columns where a run of equal ids starts in a row of the visibility
/// pass, as bits: bit 0 and every bit `k` with `row[k] ≠ row[k − 1]`. One
/// pass of vector compares per row; a run's end is then a bit scan, where a
/// loop of one compare and branch per pixel mispredicts at every end.
#[inline(always)]
fn run_starts(row: &[u32; TILE as usize]) -> u64 {
    row.iter()
        .zip(&row[1..])
        .enumerate()
        .fold(1, |m, (k, (a, b))| m | (u64::from(a != b) << (k + 1)))
}

/// A run of pixels of one triangle (or of background) in one row of a tile,
/// as the visibility pass left it.
struct Run<'a> {
    /// The row in the tile (the tests check the other fields against it).
    #[cfg(test)]
    y: usize,
    /// The run's first column in the tile.
    x: usize,
    /// One past its last column.
    end: usize,
    /// The frame coordinates of its first pixel.
    px: i32,
    /// The frame row.
    py: i32,
    /// The index of its first pixel in the sink.
    at: usize,
    /// The pixels from `at` to the end of the frame row (≥ the run's
    /// length): the rest of the row is written after this run.
    room: usize,
    /// The triangle and its chunk; `None` for background.
    hit: Option<(&'a Chunk, &'a SetupTri)>,
}

impl Run<'_> {
    /// Its number of pixels.
    #[inline(always)]
    fn len(&self) -> usize {
        self.end - self.x
    }
}

/// The runs of equal ids in the rows of a tile at (`x0`, `y0`) of
/// `cols`×`rows` pixels, row by row, left to right; row `y` of the tile is
/// at `origin + y·stride` of the sink.
struct TileRuns<'a, 'i> {
    chunks: &'a [Chunk],
    ids: &'i [u32; TILE_PIXELS],
    x0: i32,
    y0: i32,
    cols: usize,
    rows: usize,
    origin: usize,
    stride: usize,
    /// The next run's row and column.
    y: usize,
    x: usize,
    /// [`run_starts`] of row `y`.
    starts: u64,
}

impl<'a, 'i> TileRuns<'a, 'i> {
    #[inline(always)]
    fn new(
        chunks: &'a [Chunk],
        ids: &'i [u32; TILE_PIXELS],
        (x0, y0, cols, rows): (i32, i32, usize, usize),
        (origin, stride): (usize, usize),
    ) -> Self {
        Self {
            chunks,
            ids,
            x0,
            y0,
            cols,
            rows,
            origin,
            stride,
            y: 0,
            x: 0,
            starts: run_starts(row_of(ids, 0)),
        }
    }
}

impl<'a> Iterator for TileRuns<'a, '_> {
    type Item = Run<'a>;

    #[inline(always)]
    fn next(&mut self) -> Option<Run<'a>> {
        if self.x == self.cols {
            self.x = 0;
            self.y += 1;
            if self.y < self.rows {
                self.starts = run_starts(row_of(self.ids, self.y));
            }
        }
        if self.y >= self.rows {
            return None;
        }
        let (y, x) = (self.y, self.x);
        // The next start after x, or the tile's last column: the ids past
        // `cols` are never written (they stay NONE), so a run of triangle
        // ids ends at `cols` at the latest, and a background run reaching
        // `cols` has no later start.
        let later = self.starts >> (x + 1) << (x + 1);
        let end = if later == 0 {
            self.cols
        } else {
            later.trailing_zeros() as usize
        };
        let id = self.ids[self.y * TILE as usize + x];
        let id = (id != NONE).then_some(id);
        self.x = end;
        let hit = id.map(|id| {
            let chunk = &self.chunks[(id >> 16) as usize];
            (chunk, &chunk.tris[(id & 0xffff) as usize])
        });
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_possible_wrap,
            reason = "< TILE"
        )]
        let (px, py) = (self.x0 + x as i32, self.y0 + y as i32);
        Some(Run {
            #[cfg(test)]
            y,
            x,
            end,
            px,
            py,
            at: self.origin + y * self.stride + x,
            room: self.stride - self.origin - x,
            hit,
        })
    }
}

/// Shades the pixels of run `r` of triangle `t` one `shade` call each, four
/// at a time (`shade4`) and the rest one by one.
#[inline(always)]
fn shade_pixels(
    out: &mut impl Sink,
    shader: &PixelShader<'_>,
    chunk: &Chunk,
    t: &SetupTri,
    r: &Run<'_>,
) {
    let n = r.len();
    let mut k = 0;
    while k + 4 <= n {
        for (i, c) in shader
            .shade4(chunk, t, r.px + column_offset(k), r.py)
            .into_iter()
            .enumerate()
        {
            out.set(r.at + k + i, c);
        }
        k += 4;
    }
    while k < n {
        out.set(
            r.at + k,
            shader.shade(chunk, t, r.px + column_offset(k), r.py),
        );
        k += 1;
    }
}

/// A column offset inside a tile as a pixel coordinate offset.
#[inline(always)]
fn column_offset(k: usize) -> i32 {
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_possible_wrap,
        reason = "< TILE"
    )]
    let k = k as i32;
    k
}

/// Pass 1 for one triangle over the tile at (`x0`, `y0`) of `nx`×`ny` pixels.
#[inline(always)]
fn visibility(t: &SetupTri, id: u32, x0: i32, y0: i32, nx: i32, ny: i32, buf: &mut TileBuffers) {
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
        narrow_rows(t, id, (xa, xb, ya, yb), (x0, y0), [r0, r1, r2], buf);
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
        wide_row(t, id, (start, end), (zrow, d0), buf);
    }
}

/// The depth test of the covered pixels `start..end` of one row of the tile
/// buffers (the row's depths at `zrow + ∂z/∂x·(d0 + k)`, `k` from 0), a
/// [`BLOCK`] of pixels at a time with [`depth_lanes`]: lanes past `end`
/// (past the end of the tile row, they hold the next row's values) are
/// masked off and written back unchanged. The same depths and ids as one
/// pixel at a time, which is what the last pixels of the buffer take.
#[inline(always)]
fn wide_row(
    t: &SetupTri,
    id: u32,
    (start, end): (usize, usize),
    (zrow, d0): (f32, i32),
    buf: &mut TileBuffers,
) {
    let TileBuffers { depth, ids, ones } = buf;
    // end − start ≤ TILE: every count below is exact in i32.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_possible_wrap,
        reason = "≤ TILE"
    )]
    let n = (end - start) as i32;
    // Carried from block to block, one vector step each: `w` is
    // `n − 1 − k − lane` (negative for the lanes past the span) and `offs`
    // the lanes' column offsets `d0 + k + lane` (exact in f32: ≤ 16384).
    // Computed afresh from `k` in every block, the optimiser builds them
    // lane by lane (about twenty instructions a block).
    let mut w = LANE.map(|l| n - 1 - l);
    let mut offs = lane_offsets(d0);
    let mut k = 0;
    while k < n {
        let at = start + k.unsigned_abs() as usize;
        let (Some(d), Some(i)) = (block(depth, at), block(ids, at)) else {
            for j in k..n {
                let at = start + j.unsigned_abs() as usize;
                #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
                let z = zrow + t.z.dx * (d0 + j) as f32;
                if z < depth[at] {
                    depth[at] = z;
                    ids[at] = id;
                }
            }
            return;
        };
        depth_lanes(d, i, &w, &offs.map(|o| zrow + t.z.dx * o), id, *ones);
        w = w.map(|w| w - NARROW);
        #[expect(clippy::cast_precision_loss, reason = "8 is exact")]
        let step = NARROW as f32;
        offs = offs.map(|o| o + step);
        k += NARROW;
    }
}

/// Pixels per block of the visibility pass' depth test.
const BLOCK: usize = NARROW as usize;

/// `0, 1, …, BLOCK − 1`.
const LANE: [i32; BLOCK] = {
    let mut k = [0; BLOCK];
    let mut i = 0;
    while i < BLOCK {
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_possible_wrap,
            reason = "< 8"
        )]
        let v = i as i32;
        k[i] = v;
        i += 1;
    }
    k
};

/// The [`BLOCK`] pixels of `buf` from `at`, if they are all inside it.
#[inline(always)]
fn block<T>(buf: &mut [T; TILE_PIXELS], at: usize) -> Option<&mut [T; BLOCK]> {
    buf.get_mut(at..at + BLOCK)?.try_into().ok()
}

/// The column offsets `off + k` of a block's lanes from the bounding box,
/// as the depth plane takes them (exact: ≤ 16384).
#[inline(always)]
fn lane_offsets(off: i32) -> [f32; BLOCK] {
    #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
    LANE.map(|k| (off + k) as f32)
}

/// The depth test `z < depth` of a block of pixels at once, in the lanes
/// whose `w` is ≥ 0: where it passes, the depth becomes `z` and the id
/// `id`. Copied in, blended as bits and copied out, a form the compiler
/// turns into a few vector instructions; the lanes left out keep their
/// values (they are written back unchanged).
///
/// `ones` is [`TileBuffers::ones`], all ones: the values read go through
/// `& ones` (no change to them) so that the optimiser does not see each
/// store as "the loaded value where the test fails", a blend that LLVM 22
/// turns into a masked store (`vpmaskmovd`). On AMD Zen 1–3 that
/// instruction is microcoded; it cost this pass about a third of the dense
/// icosphere's raster time (`docs/raster-performance.md`), and
/// `scripts/check-masked-stores.sh` (run by CI) keeps it out of the binary.
#[inline(always)]
fn depth_lanes(
    d: &mut [f32; BLOCK],
    i: &mut [u32; BLOCK],
    w: &[i32; BLOCK],
    z: &[f32; BLOCK],
    id: u32,
    ones: u32,
) {
    let dv = d.map(|v| f32::from_bits(v.to_bits() & ones));
    let iv = i.map(|v| v & ones);
    let mut take = [0u32; BLOCK];
    for k in 0..BLOCK {
        take[k] = u32::from((w[k] >= 0) & (z[k] < dv[k])).wrapping_neg();
        d[k] = f32::from_bits((z[k].to_bits() & take[k]) | (dv[k].to_bits() & !take[k]));
    }
    for k in 0..BLOCK {
        i[k] = (id & take[k]) | (iv[k] & !take[k]);
    }
}

/// The rows `ya..=yb` of a bounding box narrower than [`NARROW`] pixels
/// (`xb − xa < NARROW`) in the tile at (`x0`, `y0`), with the edge values
/// `r` at (`xa`, `ya`).
///
/// When every edge value of the box fits in 32 bits (checked at its four
/// corners: an edge function is linear, so its extremes over a rectangle
/// are at the corners), each row's [`NARROW`] columns from `xa` are tested
/// at once in `i32` lanes, lane `k` at `r + k·∂E/∂x`, exact since neither
/// term nor their sum leaves the `i32` range; otherwise, and for a row whose
/// lanes would pass the end of the tile buffer, pixel by pixel in `i64`.
/// Both give the same pixels, depths and ids as the span loop would: the
/// same integer tests and the same depth formula. Lanes past `xb` (and past
/// the end of the tile row, where they read and write back the next row's
/// values unchanged) are masked off.
#[inline(always)]
fn narrow_rows(
    t: &SetupTri,
    id: u32,
    (xa, xb, ya, yb): (i32, i32, i32, i32),
    (x0, y0): (i32, i32),
    mut r: [i64; 3],
    buf: &mut TileBuffers,
) {
    let TileBuffers { depth, ids, ones } = buf;
    let sx = t.edges.map(|e| e.step_x());
    let sy = t.edges.map(|e| e.step_y());
    let last = xb - xa;
    let fits = |v: i64| i32::try_from(v).is_ok();
    let lanes_fit = (0..3).all(|e| {
        let right = sx[e] * i64::from(NARROW - 1);
        let down = sy[e] * i64::from(yb - ya);
        fits(right)
            && [0, right, down, right + down]
                .iter()
                .all(|&d| fits(r[e] + d))
    });
    // Lane k's step from column xa, per edge (exact when `lanes_fit`), and
    // `last − k`, negative for the lanes past `xb`: OR-ed into the edge
    // values, one sign test masks both.
    let kx = sx.map(|s| {
        #[expect(clippy::cast_possible_truncation, reason = "checked by lanes_fit")]
        let s = s as i32;
        LANE.map(|k| s.wrapping_mul(k))
    });
    let past = LANE.map(|k| last - k);
    let col = usize::try_from(xa - x0).unwrap_or(0);
    let offs = lane_offsets(xa - t.bbox[0]);
    for y in ya..=yb {
        let base = usize::try_from(y - y0).unwrap_or(0) * TILE as usize + col;
        #[expect(clippy::cast_precision_loss, reason = "offsets ≤ 16384 are exact")]
        let zrow = t.z.c + t.z.dy * (y - t.bbox[1]) as f32;
        if let (true, Some(d), Some(i)) = (lanes_fit, block(depth, base), block(ids, base)) {
            #[expect(clippy::cast_possible_truncation, reason = "checked by lanes_fit")]
            let r32 = r.map(|v| v as i32);
            let mut w = past;
            for (e, kx) in kx.iter().enumerate() {
                for k in 0..BLOCK {
                    w[k] |= r32[e].wrapping_add(kx[k]);
                }
            }
            depth_lanes(d, i, &w, &offs.map(|o| zrow + t.z.dx * o), id, *ones);
        } else {
            let mut w = r;
            for k in 0..=usize::try_from(last).unwrap_or(0) {
                let z = zrow + t.z.dx * offs[k];
                if (w[0] | w[1] | w[2]) >= 0 && z < depth[base + k] {
                    depth[base + k] = z;
                    ids[base + k] = id;
                }
                for e in 0..3 {
                    w[e] += sx[e];
                }
            }
        }
        for e in 0..3 {
            r[e] += sy[e];
        }
    }
}

/// The pixels `k ∈ [0, last]` of a row where the edge value `r + s·k` is
/// ≥ 0, as an inclusive interval (empty when `lo > hi`). Exact integer
/// arithmetic: the same pixels as stepping the edge function one by one.
#[inline(always)]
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

/// `0, 1, …, LANES − 1`: the lane numbers, to add to a vector of indices.
const LANE_NUMBERS: [u32; LANES] = {
    let mut k = [0; LANES];
    let mut i = 0;
    while i < LANES {
        #[expect(clippy::cast_possible_truncation, reason = "< 16")]
        let v = i as u32;
        k[i] = v;
        i += 1;
    }
    k
};

/// Queue capacity: every pixel of a tile, plus the tail of one lane block
/// (a run's last block is stored whole and only its valid part counted).
const QUEUE: usize = TILE_PIXELS + LANES;

/// The visible Phong pixels of one tile, gathered as a structure of arrays
/// so the lighting runs over full lanes whatever the triangles' sizes:
/// interpolation runs per triangle run (lanes of one triangle), lighting
/// per block of sixteen queued pixels of one material (any triangles).
struct PhongQueue {
    /// Interpolated world positions.
    p: [[f32; QUEUE]; 3],
    /// Interpolated normals (not yet normalised for Phong, unit for Phong-SLERP).
    n: [[f32; QUEUE]; 3],
    /// The pixel's index in the band (`y·width + x`), where its colour goes.
    at: [u32; QUEUE],
    /// Material of each pixel.
    material: [u32; QUEUE],
    /// Whether the queued pixels have more than one material (else every
    /// block of sixteen is lit whole, with no scan for where one ends).
    mixed: bool,
    /// Queued pixels.
    len: usize,
}

thread_local! {
    /// The queue of this thread's last band, kept for its next band: a
    /// queue is 33 KiB (1,040 pixels of eight `f32`/`u32` fields), which a
    /// band would otherwise allocate and zero.
    static SPARE_QUEUE: Cell<Option<Box<PhongQueue>>> = const { Cell::new(None) };
}

impl PhongQueue {
    /// This thread's spare queue, or a new one. Its contents are stale and
    /// need not be cleared: `len` says which pixels are queued, and the
    /// lanes past it are masked off (as within a band, between tiles).
    fn take() -> Box<Self> {
        SPARE_QUEUE.take().unwrap_or_else(PhongQueue::new)
    }

    /// Keeps the queue for this thread's next band.
    fn put_back(self: Box<Self>) {
        SPARE_QUEUE.set(Some(self));
    }

    fn new() -> Box<Self> {
        Box::new(PhongQueue {
            p: [[0.0; QUEUE]; 3],
            n: [[0.0; QUEUE]; 3],
            at: [0; QUEUE],
            material: [0; QUEUE],
            mixed: false,
            len: 0,
        })
    }

    /// Shades every pixel of a tile (`ids` from the visibility pass) into
    /// `out` (row `y` of the tile at `out[y·stride..]`); returns the number
    /// of pixels shaded.
    #[expect(clippy::too_many_arguments, reason = "hot inner function, kept flat")]
    #[inline(always)]
    fn shade_tile<S: Simd>(
        &mut self,
        simd: S,
        chunks: &[Chunk],
        shader: &PixelShader<'_>,
        ids: &[u32; TILE_PIXELS],
        (x0, y0, cols, rows): (i32, i32, usize, usize),
        out: &mut impl Sink,
        origin: usize,
        stride: usize,
    ) -> Shaded {
        let slerp = shader.shading == Shading::PhongSlerp;
        self.len = 0;
        self.mixed = false;
        let mut shaded = [0; 3];
        for r in TileRuns::new(chunks, ids, (x0, y0, cols, rows), (origin, stride)) {
            let Some((chunk, t)) = r.hit else {
                out.fill_background(r.at, r.len());
                continue;
            };
            shaded[kind(&t.payload)] += r.len();
            match t.payload {
                Payload::Phong { attr, material } => self.push_run(
                    simd,
                    chunk,
                    t,
                    attr,
                    material,
                    (x0, r.py),
                    (r.at, r.x, r.end),
                    slerp,
                ),
                // Adaptive frames only: the runs of the cheaper
                // techniques, as their own frames shade them. Gouraud
                // sixteen at a time from two pixels on, single pixels
                // one by one: of the thresholds measured (1, 2, 4, 8)
                // the one whose code makes this loop cheapest for Phong
                // and adaptive frames alike (docs/raster-performance.md).
                // The queue's pixels are written after these runs, so a
                // block stored past a run's end is overwritten.
                Payload::Flat(c) => out.fill_color(r.at, r.len(), r.room, c),
                Payload::Gouraud(c) if r.len() >= 2 => {
                    gouraud_run(simd, out, t, c, &r);
                }
                Payload::Gouraud(_) => shade_pixels(out, shader, chunk, t, &r),
            }
        }
        self.light(simd, shader, slerp, out);
        shaded
    }

    /// Interpolates the pixels `x..end` of a tile row of triangle `t` into
    /// the queue, sixteen at a time, with the scalar path's operations in
    /// its order (`PixelShader::shade`); pixel `x` is pixel `at` of the band.
    #[expect(clippy::too_many_arguments, reason = "hot inner function, kept flat")]
    #[inline(always)]
    fn push_run<S: Simd>(
        &mut self,
        simd: S,
        chunk: &Chunk,
        t: &SetupTri,
        attr: u32,
        material: u32,
        (x0, py): (i32, i32),
        (band_at, x, end): (usize, usize, usize),
        slerp: bool,
    ) {
        let a = &chunk.phong[attr as usize];
        self.mixed |= self.len > 0 && self.material[0] != material;
        let mut s = x;
        while s < end {
            let count = (end - s).min(LANES);
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_possible_wrap,
                reason = "< TILE"
            )]
            let px = x0 + s as i32;
            let at = self.len;
            if slerp {
                // The normals again, by SLERP (rare and slow).
                let out = self.slots(at);
                let [b0, b1, b2] = phong_lanes::<S, true>(simd, t, a, (px, py), count, out);
                for i in 0..count {
                    let b = [b0.0[i], b1.0[i], b2.0[i]];
                    let v = phong_math::barycentric_slerp(a.n, b);
                    for (n, v) in self.n.iter_mut().zip(v.to_array()) {
                        n[at + i] = v;
                    }
                }
            } else {
                phong_lanes::<S, false>(simd, t, a, (px, py), count, self.slots(at));
            }
            // The pixels' indices in the band, `first + lane`, and their
            // material, a vector at a time (as a loop over the lanes the
            // optimiser stored some lanes one by one).
            // A band has at most 16384 · TILE pixels.
            #[expect(clippy::cast_possible_truncation, reason = "< 2³²")]
            let first = simd.splat_u32s((band_at + (s - x)) as u32);
            let lane = S::as_simd_u32s(&LANE_NUMBERS).0;
            let at_vectors = S::as_mut_simd_u32s(&mut self.at[at..at + LANES]).0;
            let material_vectors = S::as_mut_simd_u32s(&mut self.material[at..at + LANES]).0;
            for ((p, m), &lane) in at_vectors.iter_mut().zip(material_vectors).zip(lane) {
                *p = simd.add_u32s(first, lane);
                *m = simd.splat_u32s(material);
            }
            self.len += count;
            s += count;
        }
    }

    /// The queue's position and normal channels (`p.x, p.y, p.z, n.x, n.y,
    /// n.z`) at pixels `at..at + LANES`, where a run's block is written.
    #[inline(always)]
    fn slots(&mut self, at: usize) -> [&mut [f32; LANES]; 6] {
        let [px, py, pz] = &mut self.p;
        let [nx, ny, nz] = &mut self.n;
        [px, py, pz, nx, ny, nz].map(|c| {
            let block: &mut [f32] = &mut c[at..at + LANES];
            block
                .try_into()
                .unwrap_or_else(|_| unreachable!("LANES lanes"))
        })
    }

    /// Lights the queue in blocks of up to sixteen pixels of one material
    /// and writes the clamped colours.
    #[inline(always)]
    fn light<S: Simd>(&self, simd: S, shader: &PixelShader<'_>, slerp: bool, out: &mut impl Sink) {
        let l = &shader.lighting;
        let eye = Vec3Lanes::splat(l.eye);
        let load = |c: &[f32; QUEUE], k: usize| {
            let mut v = Lanes::ZERO;
            v.0.copy_from_slice(&c[k..k + LANES]);
            v
        };
        let mut k = 0;
        while k < self.len {
            let m = self.material[k];
            let mut end = (k + LANES).min(self.len);
            if self.mixed
                && let Some(j) = self.material[k + 1..end].iter().position(|&x| x != m)
            {
                end = k + 1 + j;
            }
            let count = end - k;
            let active = LaneMask::first(count);
            let position = Vec3Lanes {
                x: load(&self.p[0], k),
                y: load(&self.p[1], k),
                z: load(&self.p[2], k),
            };
            let n = Vec3Lanes {
                x: load(&self.n[0], k),
                y: load(&self.n[1], k),
                z: load(&self.n[2], k),
            };
            let normal = if slerp {
                n
            } else {
                unit_vectors(simd, &n, active)
            };
            let to_viewer = unit_vectors(simd, &(eye - position), active);
            let points = SurfaceLanes {
                position,
                normal,
                to_viewer,
            };
            let c = shade_lanes_with(
                simd,
                &l.materials[m as usize],
                l.ambient,
                l.lights,
                &points,
                active,
                &l.options,
            );
            let c = clamp01_vectors(simd, c);
            let mut at = [0u32; LANES];
            at.copy_from_slice(&self.at[k..k + LANES]);
            out.set_lanes(simd, &at, count, &c);
            k = end;
        }
    }
}

/// Gouraud shading of run `r` of triangle `t` with corner colours `c`,
/// sixteen pixels at a time: `clamp(Σ βᵢcᵢ)` with the scalar path's
/// operations in its order.
#[inline(always)]
fn gouraud_run<S: Simd>(simd: S, band: &mut impl Sink, t: &SetupTri, c: [Vec3; 3], r: &Run<'_>) {
    let n = r.len();
    let mut s = 0;
    while s < n {
        let count = (n - s).min(LANES);
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_possible_wrap,
            reason = "< TILE"
        )]
        let color = gouraud_lanes(simd, t, c, r.px + s as i32, r.py);
        band.set_run(
            simd,
            r.at + s,
            count,
            r.room - s,
            &clamp01_vectors(simd, color),
        );
        s += count;
    }
}

/// `Σ βᵢcᵢ` per channel at the sixteen pixels (`x`..`x + 15`, `y`) of
/// triangle `t` with corner colours `c`: [`barycentric_vector`] and the
/// weighted sum, in the scalar path's order (so bit-identical to it),
/// written with `simd`'s vector operations. Written as plain loops over
/// the lanes (`Lanes` arithmetic), the optimiser packed pieces of the three
/// planes into the same vectors and took them apart again with shuffles,
/// about 300 instructions for a block of sixteen pixels: Gouraud's raster
/// stage is 16-22 % faster this way (`docs/raster-performance.md`).
#[inline(always)]
fn gouraud_lanes<S: Simd>(simd: S, t: &SetupTri, c: [Vec3; 3], x: i32, y: i32) -> Vec3Lanes {
    let (d, dy) = lane_columns(t, x, y);
    // (b₀·c₀ + b₁·c₁) + b₂·c₂ of one channel.
    let weigh = |b: [S::f32s; 3], k: fn(Vec3) -> f32| {
        simd.add_f32s(
            simd.add_f32s(
                simd.mul_f32s(b[0], simd.splat_f32s(k(c[0]))),
                simd.mul_f32s(b[1], simd.splat_f32s(k(c[1]))),
            ),
            simd.mul_f32s(b[2], simd.splat_f32s(k(c[2]))),
        )
    };
    let mut out = Vec3Lanes::splat(Vec3::ZERO);
    let ox = vectors_mut::<S>(&mut out.x);
    let oy = vectors_mut::<S>(&mut out.y);
    let oz = vectors_mut::<S>(&mut out.z);
    for (k, &d) in vectors::<S>(&d).iter().enumerate() {
        let b = barycentric_vector(simd, t, d, dy);
        ox[k] = weigh(b, |v| v.x);
        oy[k] = weigh(b, |v| v.y);
        oz[k] = weigh(b, |v| v.z);
    }
    out
}

/// The lanes of `l` as whole vectors of `S`. Sixteen lanes are a whole
/// number of vectors of every width `pulp` has (1, 4, 8 or 16 `f32`s),
/// checked when the function is compiled for `S`, so no lane is left over.
#[inline(always)]
fn vectors<S: Simd>(l: &Lanes) -> &[S::f32s] {
    const {
        assert!(
            LANES.is_multiple_of(size_of::<S::f32s>() / size_of::<f32>()),
            "sixteen lanes make whole vectors"
        );
    };
    S::as_simd_f32s(&l.0).0
}

/// [`vectors`], mutable.
#[inline(always)]
fn vectors_mut<S: Simd>(l: &mut Lanes) -> &mut [S::f32s] {
    const {
        assert!(
            LANES.is_multiple_of(size_of::<S::f32s>() / size_of::<f32>()),
            "sixteen lanes make whole vectors"
        );
    };
    S::as_mut_simd_f32s(&mut l.0).0
}

/// The column offsets `dx + i` of the sixteen pixels (`x`..`x + 15`, `y`)
/// from triangle `t`'s origin pixel (small integers, exact), and the row
/// offset `dy`.
#[inline(always)]
fn lane_columns(t: &SetupTri, x: i32, y: i32) -> (Lanes, f32) {
    let (dx, dy) = t.offset(x, y);
    let mut d = Lanes::ZERO;
    for (i, d) in d.0.iter_mut().enumerate() {
        #[expect(clippy::cast_precision_loss, reason = "i < 16")]
        let i = i as f32;
        *d = dx + i;
    }
    (d, dy)
}

/// [`SetupTri::barycentrics`] `[β₀, β₁, β₂]` of one of `simd`'s vectors of
/// pixels in a row, at column offsets `d` and row offset `dy`: the same
/// operations per lane, so bit-identical.
#[inline(always)]
fn barycentric_vector<S: Simd>(simd: S, t: &SetupTri, d: S::f32s, dy: f32) -> [S::f32s; 3] {
    // Plane::at: (c + ∂x·dx) + ∂y·dy.
    let at = |p: &crate::setup::Plane| {
        simd.add_f32s(
            simd.add_f32s(
                simd.splat_f32s(p.c),
                simd.mul_f32s(d, simd.splat_f32s(p.dx)),
            ),
            simd.splat_f32s(p.dy * dy),
        )
    };
    let one = simd.splat_f32s(1.0);
    let w = simd.div_f32s(one, at(&t.q));
    let b1 = simd.mul_f32s(at(&t.qb1), w);
    let b2 = simd.mul_f32s(at(&t.qb2), w);
    [simd.sub_f32s(simd.sub_f32s(one, b1), b2), b1, b2]
}

/// The interpolated positions `p₀ + β₁e₁ + β₂e₂` and normals `Σ βᵢnᵢ` of
/// Phong attributes `a` at the sixteen pixels (`x`..`x + 15`, `y`) of
/// triangle `t`, per channel, in the scalar path's order (so bit-identical
/// to it), with `simd`'s vector operations, as [`gouraud_lanes`] does.
/// They are written straight into `out` (the queue's `p.x, p.y, p.z, n.x,
/// n.y, n.z` at the run's block), and only the vectors that hold one of
/// the `count` pixels. (Computed whole into a local block and then copied
/// into the queue, they went through the stack: about 2.3 instructions per
/// pixel.) The lanes past `count` keep stale values, which the lighting
/// masks off. With `KEEP_BARYCENTRICS` (Phong-SLERP) it returns the
/// barycentrics `[β₀, β₁, β₂]` of the same lanes, else zeros (a run-time
/// flag cost Phong half a million instructions a frame).
#[inline(always)]
fn phong_lanes<S: Simd, const KEEP_BARYCENTRICS: bool>(
    simd: S,
    t: &SetupTri,
    a: &crate::setup::PhongAttrs,
    (x, y): (i32, i32),
    count: usize,
    out: [&mut [f32; LANES]; 6],
) -> [Lanes; 3] {
    let (d, dy) = lane_columns(t, x, y);
    let (p0, e1, e2) = (a.p0.to_array(), a.e1.to_array(), a.e2.to_array());
    let n = a.n.map(|v| v.to_array());
    let [ox, oy, oz, nx, ny, nz] = out.map(|o| S::as_mut_simd_f32s(o).0);
    let (pos, nrm) = ([ox, oy, oz], [nx, ny, nz]);
    let needed = count.div_ceil(size_of::<S::f32s>() / size_of::<f32>());
    let mut bary = [Lanes::ZERO; 3];
    for (k, &d) in vectors::<S>(&d).iter().enumerate().take(needed) {
        let [b0, b1, b2] = barycentric_vector(simd, t, d, dy);
        for c in 0..3 {
            pos[c][k] = simd.add_f32s(
                simd.add_f32s(
                    simd.splat_f32s(p0[c]),
                    simd.mul_f32s(b1, simd.splat_f32s(e1[c])),
                ),
                simd.mul_f32s(b2, simd.splat_f32s(e2[c])),
            );
            nrm[c][k] = simd.add_f32s(
                simd.add_f32s(
                    simd.mul_f32s(b0, simd.splat_f32s(n[0][c])),
                    simd.mul_f32s(b1, simd.splat_f32s(n[1][c])),
                ),
                simd.mul_f32s(b2, simd.splat_f32s(n[2][c])),
            );
        }
        if KEEP_BARYCENTRICS {
            for (b, v) in bary.iter_mut().zip([b0, b1, b2]) {
                vectors_mut::<S>(b)[k] = v;
            }
        }
    }
    bary
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge::{Edge, doubled_area};
    use crate::fixed::Fixed;
    use crate::setup::Plane;
    use proptest::prelude::*;

    /// `consecutive` on every path, against its definition: a run of
    /// `count` offsets counts as contiguous exactly when no offset among the
    /// first `count` breaks the sequence (a break beyond `count` does not
    /// matter). A wrong `false` only loses the one-copy store, and a wrong
    /// `true` is caught by the image tests; this test sees both.
    #[test]
    fn consecutive_is_true_exactly_for_runs_without_a_break() {
        struct Op([u32; LANES], usize);
        impl WithSimd for Op {
            type Output = bool;
            #[inline(always)]
            fn with_simd<S: Simd>(self, simd: S) -> bool {
                consecutive(simd, &self.0, self.1)
            }
        }
        let run: [u32; LANES] = core::array::from_fn(|i| 1000 + i as u32);
        for path in SimdPath::ALL.into_iter().filter(|p| p.is_available()) {
            for count in 1..=LANES {
                assert!(dispatch(path, Op(run, count)), "{path:?}: count {count}");
                for broken in 1..LANES {
                    let mut at = run;
                    at[broken] += 7;
                    assert_eq!(
                        dispatch(path, Op(at, count)),
                        broken >= count,
                        "{path:?}: count {count}, lane {broken} off by 7"
                    );
                }
            }
        }
    }

    /// A triangle with pixel corners `v` (any orientation) and depth plane
    /// `z`, set up as the rasterizer needs it, or `None` if it is degenerate
    /// or covers no pixel centre of a 16384² frame.
    fn tri(v: [[f32; 2]; 3], z: Plane) -> Option<SetupTri> {
        let mut f = v.map(|[x, y]| [Fixed::from_pixels(x), Fixed::from_pixels(y)]);
        match doubled_area(&f) {
            0 => return None,
            a if a < 0 => f.swap(1, 2),
            _ => {}
        }
        let lo = |k: usize| {
            f.iter()
                .map(|p| p[k])
                .min_by_key(|p| p.0)
                .unwrap_or(Fixed(0))
        };
        let hi = |k: usize| {
            f.iter()
                .map(|p| p[k])
                .max_by_key(|p| p.0)
                .unwrap_or(Fixed(0))
        };
        let clamp = |c: i64| i32::try_from(c.clamp(0, 16_383)).unwrap_or(0);
        let bbox = [
            clamp(lo(0).first_centre_at_or_after()),
            clamp(lo(1).first_centre_at_or_after()),
            clamp(hi(0).last_centre_at_or_before()),
            clamp(hi(1).last_centre_at_or_before()),
        ];
        (bbox[0] <= bbox[2] && bbox[1] <= bbox[3]).then(|| SetupTri {
            edges: [
                Edge::new(f[0], f[1]),
                Edge::new(f[1], f[2]),
                Edge::new(f[2], f[0]),
            ],
            bbox,
            z,
            q: Plane::default(),
            qb1: Plane::default(),
            qb2: Plane::default(),
            payload: Payload::Flat(Vec3::ZERO),
        })
    }

    /// The visibility pass of one tile, pixel by pixel from the definition:
    /// covered where the three edge functions are ≥ 0 inside the bounding
    /// box, at depth `(c + ∂y·dy) + ∂x·dx` (the pass' order of operations),
    /// kept where it is closer.
    fn reference(tris: &[SetupTri], x0: i32, y0: i32) -> (Vec<f32>, Vec<u32>) {
        let mut depth = vec![1.0f32; TILE_PIXELS];
        let mut ids = vec![NONE; TILE_PIXELS];
        for (id, t) in (0u32..).zip(tris) {
            for ty in 0..TILE {
                for tx in 0..TILE {
                    let (x, y) = (x0 + tx, y0 + ty);
                    let inside = (t.bbox[0]..=t.bbox[2]).contains(&x)
                        && (t.bbox[1]..=t.bbox[3]).contains(&y)
                        && t.edges.iter().all(|e| e.at_pixel(x, y) >= 0);
                    #[expect(clippy::cast_precision_loss, reason = "≤ 16384")]
                    let z =
                        (t.z.c + t.z.dy * (y - t.bbox[1]) as f32) + t.z.dx * (x - t.bbox[0]) as f32;
                    let i = usize::try_from(ty * TILE + tx).unwrap_or(0);
                    if inside && z < depth[i] {
                        depth[i] = z;
                        ids[i] = id;
                    }
                }
            }
        }
        (depth, ids)
    }

    /// A triangle's pixel corners and its depth plane `[c, ∂x, ∂y]`.
    type Drawn = ([[f32; 2]; 3], [f32; 3]);

    /// Tile coordinates and triangles near that tile: general ones, and thin ones
    /// (at most 12 pixels wide, so their boxes are narrow) up to the guard
    /// band's extent tall, whose edge values leave the 32-bit range.
    fn triangles() -> impl Strategy<Value = (i32, i32, Vec<Drawn>)> {
        let corner = || (-40.0f32..80.0, -40.0f32..80.0);
        let general = [corner(), corner(), corner()].prop_map(|c| c.map(|(x, y)| [x, y]));
        let thin = (
            -4.0f32..36.0,
            0.0f32..12.0,
            0.0f32..12.0,
            prop_oneof![-30_000.0f32..-10.0, -60.0f32..-10.0],
            prop_oneof![40.0f32..30_000.0, 40.0f32..90.0],
        )
            .prop_map(|(x, w0, w1, top, bottom)| [[x, top], [x + w0, 16.0], [x + w1, bottom]]);
        // Long and thin across, with a tip a few pixels into the tile (from
        // the left or the right), so the box clipped to the tile is narrow
        // while the edge values change by more than 2³¹ from row to row.
        let across = (
            -4.0f32..36.0,
            0.0f32..12.0,
            prop_oneof![-30_000.0f32..-40.0, -80.0f32..-40.0],
            -2.0f32..7.0,
            any::<bool>(),
        )
            .prop_map(|(y, h, far, tip, from_left)| {
                let (far, tip) = if from_left {
                    (far, tip)
                } else {
                    (32.0 - far, 32.0 - tip)
                };
                [[far, y], [tip, y + h * 0.5], [far, y + h]]
            });
        let plane = (0.0f32..1.0, -0.01f32..0.01, -0.01f32..0.01);
        (
            0i32..8,
            0i32..8,
            prop::collection::vec(
                (prop_oneof![general, thin, across], plane)
                    .prop_map(|(v, (c, dx, dy))| (v, [c, dx, dy])),
                1..6,
            ),
        )
    }

    proptest! {
        /// The visibility pass (narrow boxes in 32-bit lanes or, when their
        /// edge values do not fit, pixel by pixel in 64 bits; wide boxes by
        /// exact row spans) leaves the same depths and ids as the definition,
        /// on tiles inside the frame and at its edge (the last tile row and
        /// column, where a lane block would pass the end of the buffer).
        #[test]
        fn visibility_matches_the_definition((tx, ty, raw) in triangles()) {
            let (x0, y0) = (tx * TILE, ty * TILE);
            let shift = |v: [[f32; 2]; 3]| v.map(|[x, y]| {
                #[expect(clippy::cast_precision_loss, reason = "small")]
                let (fx, fy) = (x0 as f32, y0 as f32);
                [x + fx, y + fy]
            });
            let tris: Vec<SetupTri> = raw
                .iter()
                .filter_map(|&(v, [c, dx, dy])| tri(shift(v), Plane { c, dx, dy }))
                .collect();
            let mut buf = TileBuffers::new();
            for (id, t) in (0u32..).zip(&tris) {
                visibility(t, id, x0, y0, TILE, TILE, &mut buf);
            }
            let (want_depth, want_ids) = reference(&tris, x0, y0);
            prop_assert_eq!(&buf.ids[..], &want_ids[..]);
            for (got, want) in buf.depth.iter().zip(&want_depth) {
                prop_assert_eq!(got.to_bits(), want.to_bits());
            }
        }

        /// The runs of a tile of `cols`×`rows` pixels (ids past `cols` and
        /// `rows` left NONE, as the visibility pass leaves them) are its rows
        /// split where the id changes, in order, each with its triangle (or
        /// none for background) and its place in the sink.
        #[test]
        fn tile_runs_split_the_rows_where_the_id_changes(
            cols in 1usize..=32,
            rows in 1usize..=32,
            picks in prop::collection::vec(prop_oneof![Just(None), (0u32..4).prop_map(Some)], TILE_PIXELS),
            runs_of in 1usize..12,
        ) {
            let one = tri([[0.0, 0.0], [8.0, 0.0], [0.0, 8.0]], Plane::default()).expect("a triangle");
            let chunks = [Chunk { tris: vec![one; 4], bins: crate::bins::Bins::default(), phong: vec![] }];
            const T: usize = TILE as usize;
            let mut ids = [NONE; TILE_PIXELS];
            for y in 0..rows {
                for x in 0..cols {
                    // Runs of `runs_of` equal picks, so that runs are long and short.
                    ids[y * T + x] = picks[y * T + x / runs_of * runs_of].unwrap_or(NONE);
                }
            }
            let (origin, stride) = (96, 200);
            let mut want = Vec::new();
            for y in 0..rows {
                let mut x = 0;
                while x < cols {
                    let mut end = x + 1;
                    while end < cols && ids[y * T + end] == ids[y * T + x] {
                        end += 1;
                    }
                    want.push((y, x, end, ids[y * T + x]));
                    x = end;
                }
            }
            let mut got = Vec::new();
            for r in TileRuns::new(&chunks, &ids, (64, 32, cols, rows), (origin, stride)) {
                prop_assert_eq!(r.at, origin + r.y * stride + r.x);
                prop_assert_eq!(r.room, stride - origin - r.x);
                prop_assert_eq!((r.px, r.py), (64 + column_offset(r.x), 32 + column_offset(r.y)));
                let id = r.hit.map_or(NONE, |(_, t)| {
                    let k = chunks[0].tris.iter().position(|c| std::ptr::eq(c, t)).expect("a triangle of the chunk");
                    u32::try_from(k).unwrap_or(NONE)
                });
                got.push((r.y, r.x, r.end, id));
            }
            prop_assert_eq!(got, want);
        }

        /// `rgba_words` on every lane path the machine has packs each lane
        /// as `quantize` does, for any clamped colours.
        #[test]
        fn rgba_words_quantize_every_lane_as_quantize(c in proptest::array::uniform3(proptest::array::uniform16(0.0f32..=1.0))) {
            let lanes = Vec3Lanes { x: Lanes(c[0]), y: Lanes(c[1]), z: Lanes(c[2]) };
            check_rgba_words(&lanes)?;
        }
    }

    /// [`rgba_words`] compiled for one path.
    struct Words<'a>(&'a Vec3Lanes);

    impl WithSimd for Words<'_> {
        type Output = [u32; LANES];
        #[inline(always)]
        fn with_simd<S: Simd>(self, simd: S) -> [u32; LANES] {
            rgba_words(simd, self.0)
        }
    }

    /// Every available path's words against `quantize` lane by lane.
    fn check_rgba_words(c: &Vec3Lanes) -> Result<(), TestCaseError> {
        for path in SimdPath::ALL.into_iter().filter(|p| p.is_available()) {
            let words = dispatch(path, Words(c));
            for (k, &w) in words.iter().enumerate() {
                let v = c.lane(k);
                let want = u32::from_le_bytes([quantize(v.x), quantize(v.y), quantize(v.z), 255]);
                prop_assert_eq!(w, want, "{:?} lane {} of {:?}", path, k, v);
            }
        }
        Ok(())
    }

    /// The hard cases of the rounding: 0, 1, every tie `(k + ½)/255` and
    /// the floats on either side of it, in every lane position.
    #[test]
    fn rgba_words_round_ties_and_ends_as_quantize() {
        let mut values = vec![0.0f32, 1.0, f32::MIN_POSITIVE, 1e-30, 0.5 / 255.0];
        for k in 0..255u16 {
            let tie = (f32::from(k) + 0.5) / 255.0;
            values.extend([
                tie,
                f32::from_bits(tie.to_bits() - 1),
                f32::from_bits(tie.to_bits() + 1),
            ]);
        }
        values.push(f32::from_bits(1.0f32.to_bits() - 1));
        for (i, block) in values.chunks(LANES).enumerate() {
            let mut l = [Lanes::ZERO; 3];
            for (k, &v) in block.iter().enumerate() {
                // A different lane for each channel, so every position sees every value.
                l[0].0[k] = v;
                l[1].0[(k + 5) % LANES] = v;
                l[2].0[(k + 11 + i) % LANES] = v;
            }
            let c = Vec3Lanes {
                x: l[0],
                y: l[1],
                z: l[2],
            };
            if let Err(e) = check_rgba_words(&c) {
                panic!("{e}");
            }
        }
    }
}
