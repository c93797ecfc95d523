//! The rendered image: a linear float RGB framebuffer and its 8-bit encodings.

use std::time::Duration;

use glam::Vec3;

use crate::par::prelude::*;
use crate::simd::SimdPath;

/// Timings and counts of one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct RenderStats {
    /// Triangles submitted (all meshes, before clipping and culling).
    pub triangles: usize,
    /// Pixel (or sample, with supersampling) colours written by a triangle,
    /// each computed once: the rasterizer resolves visibility before shading,
    /// so hidden fragments are never shaded.
    pub pixels_shaded: usize,
    /// Validation, vertex transform, normals, per-vertex or per-face
    /// lighting, clipping, triangle setup and binning. Zero without the
    /// `timing` feature and on `wasm32-unknown-unknown` (no clock).
    pub setup: Duration,
    /// Rasterization, depth test, per-pixel shading and the resolve into
    /// [`Frame::color`] (or the caller's RGBA8 buffer). Zero without the
    /// `timing` feature and on `wasm32-unknown-unknown` (no clock).
    pub raster: Duration,
    /// The instruction-set path the tiles ran with (never `Auto`).
    pub simd: SimdPath,
    /// Triangles and pixels shaded flat (all of a `Shading::Flat` frame;
    /// with `Shading::Adaptive`, those whose bound allowed it).
    pub flat: TechniqueStats,
    /// Triangles and pixels shaded Gouraud.
    pub gouraud: TechniqueStats,
    /// Triangles and pixels lit per pixel (Phong and Phong-SLERP).
    pub phong: TechniqueStats,
}

/// What one shading technique did in a frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TechniqueStats {
    /// Source triangles that reached the rasterizer (covered a pixel centre
    /// or were too large to test) with this technique.
    pub triangles: usize,
    /// Pixels (samples, with supersampling) shaded with it; the three sum to
    /// [`RenderStats::pixels_shaded`].
    pub pixels: usize,
}

/// When a stage of the frame started, for the timings of [`RenderStats`].
///
/// With the `timing` feature (a default) on a target with a clock it holds
/// a [`std::time::Instant`]; otherwise it holds nothing and every duration
/// is zero. `wasm32-unknown-unknown` has no clock (`Instant::now` panics
/// there), so timing is off on that target whatever the features say: a
/// page times its frames with the browser's `performance.now()`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stopwatch(Option<std::time::Instant>);

/// Whether [`Stopwatch`] reads the clock: the `timing` feature, on a target
/// that has one.
pub(crate) const HAS_CLOCK: bool = cfg!(all(
    feature = "timing",
    not(all(target_arch = "wasm32", target_os = "unknown"))
));

impl Stopwatch {
    /// Starts timing now (reads the clock only when [`HAS_CLOCK`]).
    pub(crate) fn start() -> Stopwatch {
        Stopwatch(HAS_CLOCK.then(std::time::Instant::now))
    }

    /// The time since [`Stopwatch::start`], or zero without a clock.
    pub(crate) fn elapsed(self) -> Duration {
        self.0.map_or(Duration::ZERO, |start| start.elapsed())
    }
}

/// One rendered image.
///
/// Equality compares the image (size and colours) and the counts of
/// [`RenderStats`], never its timings. [`Frame::default`] is the empty
/// 0×0 frame, for [`Renderer::render_into`](crate::Renderer::render_into)
/// to fill.
#[derive(Clone, Debug, Default)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Linear RGB, clamped to [0, 1], row-major, row 0 at the top,
    /// `width·height` entries.
    pub color: Vec<Vec3>,
    /// How long it took.
    pub stats: RenderStats,
}

impl PartialEq for Frame {
    fn eq(&self, o: &Self) -> bool {
        self.width == o.width
            && self.height == o.height
            && self.color == o.color
            && self.stats.triangles == o.stats.triangles
            && self.stats.pixels_shaded == o.stats.pixels_shaded
            && self.stats.flat == o.stats.flat
            && self.stats.gouraud == o.stats.gouraud
            && self.stats.phong == o.stats.phong
    }
}

impl Frame {
    /// 8-bit RGBA as OpenGL writes it into an RGBA8 framebuffer: no gamma.
    ///
    /// ```text
    /// c₈ = round(255 · clamp(c, 0, 1)),   alpha = 255
    /// ```
    ///
    /// Exact: each channel is the nearest 8-bit value (ties away from zero;
    /// NaN gives 0). Converted in blocks on rayon's current pool; the bytes
    /// do not depend on the number of threads.
    #[must_use]
    pub fn to_rgba8(&self) -> Vec<u8> {
        self.encode::<false>()
    }

    /// 8-bit RGBA with the sRGB transfer function (IEC 61966-2-1), for
    /// gamma-correct viewing.
    ///
    /// ```text
    /// c' = 12.92·c                 for c ≤ 0.0031308
    /// c' = 1.055·c^(1/2.4) − 0.055 otherwise
    /// c₈ = round(255 · c'),  alpha = 255
    /// ```
    ///
    /// Error: within 1 of the exactly rounded value (f32 `powf`).
    #[must_use]
    pub fn to_srgb8(&self) -> Vec<u8> {
        self.encode::<true>()
    }

    fn encode<const SRGB: bool>(&self) -> Vec<u8> {
        let mut out = vec![255u8; self.color.len() * 4];
        encode_into::<SRGB>(&self.color, &mut out);
        out
    }
}

/// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1]:
/// `phong_metrics::srgb_encode_f32` (computed in f64, rounded once).
#[inline(always)]
fn srgb(c: f32) -> f32 {
    phong_metrics::srgb_encode_f32(c)
}

/// `color` as 8-bit RGBA into `out` (`4·color.len()` bytes), each channel
/// `quantize(clamp(c))` (with `SRGB`, of its sRGB encoding), alpha 255.
///
/// One pass, split into blocks across rayon's pool (each byte depends only
/// on its own pixel): four bytes per pixel written through a fixed-size
/// chunk (no per-byte capacity checks), branch-free.
pub(crate) fn encode_into<const SRGB: bool>(color: &[Vec3], out: &mut [u8]) {
    let f = |c: f32| if SRGB { srgb(c) } else { c };
    const BLOCK: usize = 1 << 14;
    out.par_chunks_mut(4 * BLOCK)
        .zip(color.par_chunks(BLOCK))
        .for_each(|(out, color)| {
            for (o, c) in out.chunks_exact_mut(4).zip(color) {
                o[0] = quantize(f(unit_clamp(c.x)));
                o[1] = quantize(f(unit_clamp(c.y)));
                o[2] = quantize(f(unit_clamp(c.z)));
                o[3] = 255;
            }
        });
}

/// `clamp(v, 0, 1)` with NaN mapped to 0 (`f32::max` returns the non-NaN operand).
#[inline]
#[expect(clippy::manual_clamp, reason = "clamp keeps NaN; NaN must map to 0")]
fn unit_clamp(v: f32) -> f32 {
    v.max(0.0).min(1.0)
}

/// `round(255·clamp(v))` as a byte, ties away from zero; NaN maps to 0.
#[inline(always)]
pub(crate) fn quantize(v: f32) -> u8 {
    let x = unit_clamp(v) * 255.0;
    // y = x + 2²³ rounds x to the nearest integer, ties to even (the spacing
    // of f32 at 2²³ is 1), and y − 2²³ is exact; a tie that went down to the
    // even neighbour leaves x − ⌊x⌉ = ½ exactly and is moved up (ties away
    // from zero, as f32::round). No float→int conversion, no branch: the
    // loop vectorises. Without SSE4.1, f32::round is a library call.
    const MAGIC: f32 = 8_388_608.0;
    let y = x + MAGIC;
    let nearest = y.to_bits() - MAGIC.to_bits();
    let r = nearest + u32::from(x - (y - MAGIC) >= 0.5);
    #[expect(clippy::cast_possible_truncation, reason = "r ∈ [0, 255]")]
    let q = r as u8;
    q
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stopwatch_reads_the_clock_exactly_when_timing_is_on() {
        let watch = Stopwatch::start();
        std::thread::sleep(Duration::from_millis(3));
        let elapsed = watch.elapsed();
        assert_eq!(
            HAS_CLOCK,
            cfg!(feature = "timing"),
            "natively, the clock is on exactly with the `timing` feature"
        );
        if HAS_CLOCK {
            assert!(
                elapsed >= Duration::from_millis(3),
                "slept 3 ms, measured {elapsed:?}"
            );
        } else {
            assert_eq!(elapsed, Duration::ZERO, "no clock: every duration is zero");
        }
    }

    fn frame(c: Vec3) -> Frame {
        Frame {
            width: 1,
            height: 1,
            color: vec![c],
            stats: RenderStats::default(),
        }
    }

    #[test]
    fn rgba8_rounds_to_nearest_without_gamma() {
        assert_eq!(
            frame(Vec3::new(0.0, 1.0, 0.5)).to_rgba8(),
            [0, 255, 128, 255]
        );
        // 0.5/255 rounds up, just below stays down.
        let half = 0.5 / 255.0;
        assert_eq!(
            frame(Vec3::new(half + 1e-6, half - 1e-6, 2.0)).to_rgba8(),
            [1, 0, 255, 255]
        );
        assert_eq!(
            frame(Vec3::new(-1.0, f32::NAN, 0.2)).to_rgba8(),
            [0, 0, 51, 255]
        );
    }

    #[test]
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "test sweep in [0, 255]"
    )]
    fn rgba8_equals_f32_round_everywhere() {
        // A sweep of [0, 1], and every value next to a tie k + ½.
        let mut values: Vec<f32> = (0..=50_000u16).map(|i| f32::from(i) / 50_000.0).collect();
        for k in 0..255u8 {
            let tie = (f32::from(k) + 0.5) / 255.0;
            values.extend([tie, tie.next_up(), tie.next_down()]);
        }
        for v in values {
            assert_eq!(quantize(v), (v * 255.0).round() as u8, "{v}");
        }
    }

    #[test]
    fn srgb8_matches_the_standard_at_known_points() {
        // sRGB(0.5) = 0.7354 → 188; sRGB(0.0031308) = 0.04045 → 10; sRGB(0.2) = 0.4844 → 124.
        assert_eq!(
            frame(Vec3::new(0.5, 0.003_130_8, 0.2)).to_srgb8(),
            [188, 10, 124, 255]
        );
        assert_eq!(
            frame(Vec3::new(0.0, 1.0, 1.0)).to_srgb8(),
            [0, 255, 255, 255]
        );
    }
}
