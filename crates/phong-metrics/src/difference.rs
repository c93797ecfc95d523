//! Differences of two images, pixel pair by pixel pair.

use crate::lab::delta_e76;
use crate::srgb::{srgb_encode, unit};
use crate::sum::Sum;

/// How much a pixel's largest channel difference must exceed `k/255` to count as
/// "off by more than k/255": 1e-9 (in units of the [0, 1] range), so that two 8-bit
/// images that differ by exactly k steps count as *not* over k whatever the rounding
/// of `k/255` (the llvmpipe harness' comparison script uses the same margin).
pub const OVER_TOLERANCE: f64 = 1e-9;

/// Thresholds `k/255` counted by [`Difference::pixels_over`]: k = 0, 1, …, 255.
const LEVELS: usize = 256;

/// Mean and largest CIE 1976 ΔE\*ab over the pixels (see [`delta_e76`](crate::delta_e76)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DeltaE {
    /// Mean ΔE\*ab.
    pub mean: f64,
    /// Largest ΔE\*ab.
    pub max: f64,
}

/// Collects pixel pairs `(a, b)`; [`finish`](Self::finish) gives their [`Difference`].
///
/// Every value is clamped to [0, 1] (NaN → 0) as it is added, so the results are
/// finite whatever the input. Sums are compensated (Neumaier), so the error of a mean
/// does not grow with the number of pixels.
#[derive(Clone, Debug)]
pub struct DiffAccumulator {
    colour: bool,
    pixels: u64,
    abs: [Sum; 3],
    sq: [Sum; 3],
    max: [f64; 3],
    peak_a: [f64; 3],
    peak_b: [f64; 3],
    /// `levels[j]`: pixels whose largest channel difference exceeds exactly `j` of the
    /// thresholds `k/255 + OVER_TOLERANCE` (k = 0..=255).
    levels: [u64; LEVELS + 1],
    delta_e: Sum,
    delta_e_max: f64,
    srgb_max: f64,
}

impl Default for DiffAccumulator {
    fn default() -> Self {
        Self::new()
    }
}

/// The differences of two images (or of two sets of pixels), from [`DiffAccumulator`].
///
/// With `n` pixels, `a` and `b` their clamped colours and `d_pc = |a_pc − b_pc|` for
/// pixel `p` and channel `c`:
///
/// ```text
/// mean_abs[c] = Σ_p d_pc / n                  mean_abs_all() = Σ_p Σ_c d_pc / (3n)
/// rmse[c]     = √(Σ_p d_pc² / n)              rmse_all()     = √(Σ_p Σ_c d_pc² / (3n))
/// max_abs[c]  = max_p d_pc                    max_abs_all()  = max_c max_abs[c]
/// pixels_over(k) = |{p : max_c d_pc > k/255 + OVER_TOLERANCE}|
/// psnr()      = 20·log10(1 / rmse_all())  dB  (None when rmse_all() = 0)
/// ΔE mean, max = mean and max over p of ΔE*ab(a_p, b_p)
/// srgb_max_abs = max_{p,c} |srgb(a_pc) − srgb(b_pc)|
/// peak_abs()   = max_c |max_p a_pc − max_p b_pc|    (how much the brightest value moved)
/// ```
///
/// With no pixel every metric is 0 (and `psnr()` is `None`). Error bound: the means
/// and RMSEs are within 4ε (ε = 2⁻⁵³) relative of the exact values for the clamped
/// inputs, for up to 2⁴⁰ pixels (compensated sums, then a division and a square
/// root); maxima and counts are exact. A property test checks the bound against exact
/// integer sums on 8-bit images.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// Pixel pairs compared, `n`.
    pub pixels: u64,
    /// Mean absolute difference per channel (r, g, b), linear units.
    pub mean_abs: [f64; 3],
    /// Root-mean-square difference per channel.
    pub rmse: [f64; 3],
    /// Largest absolute difference per channel.
    pub max_abs: [f64; 3],
    /// Mean and largest ΔE\*ab; `None` from [`DiffAccumulator::linear_only`].
    pub delta_e: Option<DeltaE>,
    /// Largest channel difference after sRGB encoding; `None` from
    /// [`DiffAccumulator::linear_only`].
    pub srgb_max_abs: Option<f64>,
    /// Largest value per channel of the first image.
    pub peak_a: [f64; 3],
    /// Largest value per channel of the second image.
    pub peak_b: [f64; 3],
    levels: [u64; LEVELS + 1],
}

impl DiffAccumulator {
    /// An empty accumulator with every metric, ΔE\*ab and the sRGB difference included
    /// (about 0.3 µs a pixel for the cube roots and powers).
    #[must_use]
    pub fn new() -> Self {
        Self {
            colour: true,
            pixels: 0,
            abs: [Sum::default(); 3],
            sq: [Sum::default(); 3],
            max: [0.0; 3],
            peak_a: [0.0; 3],
            peak_b: [0.0; 3],
            levels: [0; LEVELS + 1],
            delta_e: Sum::default(),
            delta_e_max: 0.0,
            srgb_max: 0.0,
        }
    }

    /// An empty accumulator without ΔE\*ab and the sRGB difference (the linear metrics
    /// only, a few ns a pixel).
    #[must_use]
    pub fn linear_only() -> Self {
        Self {
            colour: false,
            ..Self::new()
        }
    }

    /// Adds one pixel pair of linear colours.
    pub fn add(&mut self, a: [f64; 3], b: [f64; 3]) {
        let (a, b) = (a.map(unit), b.map(unit));
        self.pixels += 1;
        let mut largest = 0.0f64;
        for c in 0..3 {
            let d = (a[c] - b[c]).abs();
            self.abs[c].add(d);
            self.sq[c].add(d * d);
            self.max[c] = self.max[c].max(d);
            self.peak_a[c] = self.peak_a[c].max(a[c]);
            self.peak_b[c] = self.peak_b[c].max(b[c]);
            largest = largest.max(d);
        }
        self.levels[level(largest)] += 1;
        if self.colour {
            let e = delta_e76(a, b);
            self.delta_e.add(e);
            self.delta_e_max = self.delta_e_max.max(e);
            for c in 0..3 {
                let s = (srgb_encode(a[c]) - srgb_encode(b[c])).abs();
                self.srgb_max = self.srgb_max.max(s);
            }
        }
    }

    /// Adds one pixel pair of 8-bit values, each channel read as `v/255`.
    pub fn add_rgb8(&mut self, a: [u8; 3], b: [u8; 3]) {
        self.add(
            a.map(|v| f64::from(v) / 255.0),
            b.map(|v| f64::from(v) / 255.0),
        );
    }

    /// The metrics of the pixels added so far.
    #[must_use]
    pub fn finish(&self) -> Difference {
        let n = self.pixels;
        let per = |s: &[Sum; 3], f: fn(f64) -> f64| {
            if n == 0 {
                [0.0; 3]
            } else {
                s.map(|s| f(s.value() / n as f64))
            }
        };
        let delta_e = self.colour.then(|| DeltaE {
            mean: if n == 0 {
                0.0
            } else {
                self.delta_e.value() / n as f64
            },
            max: self.delta_e_max,
        });
        Difference {
            pixels: n,
            mean_abs: per(&self.abs, |x| x),
            rmse: per(&self.sq, libm::sqrt),
            max_abs: self.max,
            delta_e,
            srgb_max_abs: self.colour.then_some(self.srgb_max),
            peak_a: self.peak_a,
            peak_b: self.peak_b,
            levels: self.levels,
        }
    }
}

/// How many of the thresholds `k/255 + OVER_TOLERANCE` (k = 0..=255) `d` exceeds.
fn level(d: f64) -> usize {
    let over = |k: usize| d > k as f64 / 255.0 + OVER_TOLERANCE;
    // Start from the estimate 255·d and step to the exact count (at most a step or two).
    let mut j = (libm::floor(255.0 * d).max(0.0) as usize).min(LEVELS);
    while j > 0 && !over(j - 1) {
        j -= 1;
    }
    while j < LEVELS && over(j) {
        j += 1;
    }
    j
}

impl Difference {
    /// Mean absolute difference over every pixel and channel.
    #[must_use]
    pub fn mean_abs_all(&self) -> f64 {
        (self.mean_abs[0] + self.mean_abs[1] + self.mean_abs[2]) / 3.0
    }

    /// Root-mean-square difference over every pixel and channel.
    #[must_use]
    pub fn rmse_all(&self) -> f64 {
        let [r, g, b] = self.rmse;
        libm::sqrt((r * r + g * g + b * b) / 3.0)
    }

    /// Largest absolute difference of any channel.
    #[must_use]
    pub fn max_abs_all(&self) -> f64 {
        self.max_abs[0].max(self.max_abs[1]).max(self.max_abs[2])
    }

    /// Pixels whose largest channel difference exceeds `k/255` (by more than
    /// [`OVER_TOLERANCE`]); `k` above 255 counts nothing.
    #[must_use]
    pub fn pixels_over(&self, k: u32) -> u64 {
        let k = k as usize;
        if k >= LEVELS {
            return 0;
        }
        self.levels[k + 1..].iter().sum()
    }

    /// [`pixels_over`](Self::pixels_over)`(k)` as a share of the pixels, in [0, 1]
    /// (0 when there are none).
    #[must_use]
    pub fn fraction_over(&self, k: u32) -> f64 {
        if self.pixels == 0 {
            0.0
        } else {
            self.pixels_over(k) as f64 / self.pixels as f64
        }
    }

    /// Peak signal-to-noise ratio in dB, `20·log10(1/rmse_all())` (the signal range is
    /// 1); `None` for identical images.
    #[must_use]
    pub fn psnr(&self) -> Option<f64> {
        let rmse = self.rmse_all();
        (rmse > 0.0).then(|| -20.0 * libm::log10(rmse))
    }

    /// How much the brightest value moved: `max_c |max_p a_pc − max_p b_pc|`.
    #[must_use]
    pub fn peak_abs(&self) -> f64 {
        (0..3)
            .map(|c| (self.peak_a[c] - self.peak_b[c]).abs())
            .fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_count_exact_steps_as_not_over() {
        for k in 0..=255u32 {
            let d = f64::from(k) / 255.0;
            assert_eq!(level(d), k as usize, "exactly k steps exceed k thresholds");
            assert_eq!(level(d + 1e-6), (k as usize + 1).min(LEVELS), "just above");
        }
        assert_eq!(level(0.0), 0, "zero");
        assert_eq!(level(1.0), 255, "full range: over 254, not over 255");
    }
}
