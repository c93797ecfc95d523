//! The named hard cases and the properties of every public function.

use approx::assert_relative_eq;
use phong_metrics::{
    DiffAccumulator, OVER_TOLERANCE, delta_e76, linear_srgb_to_lab, srgb_decode, srgb_encode,
    srgb_encode_f32,
};
use proptest::prelude::*;

/// The bound of `Difference`'s means and RMSEs: 4ε relative (see its docs).
const MEAN_RELATIVE: f64 = 4.0 * f64::EPSILON;
/// `add_rgb8` compares `v/255` in f64: each quotient is rounded (half an ulp, at most
/// ε/2 for values ≤ 1) and so is their difference, so one channel's |d| is within ε
/// of `|a − b|/255` in absolute terms (not relative to a small d). A mean of such
/// terms is within ε too, and so is an RMS (Minkowski).
const INPUT_ROUNDING: f64 = f64::EPSILON;
/// Lab values are quoted to two decimals in the references used below.
const QUOTED_LAB: f64 = 0.01;
/// The sRGB matrix rows sum to the D65 white to 7 digits: 1e-4 in L*, a*, b*.
const WHITE_LAB: f64 = 1e-4;
/// `srgb_encode`'s bound (2⁻⁵⁰) with a little room.
const SRGB: f64 = 1e-15;

fn grey(v: f64) -> [f64; 3] {
    [v; 3]
}

#[test]
fn identical_images() {
    let mut acc = DiffAccumulator::new();
    for v in 0..=255u8 {
        acc.add_rgb8([v, 255 - v, v / 2], [v, 255 - v, v / 2]);
    }
    let d = acc.finish();
    assert_eq!(d.pixels, 256, "pixels");
    assert_eq!(d.mean_abs_all(), 0.0, "mean");
    assert_eq!(d.rmse_all(), 0.0, "rmse");
    assert_eq!(d.max_abs_all(), 0.0, "max");
    assert_eq!(d.pixels_over(0), 0, "no pixel over 0");
    assert_eq!(d.psnr(), None, "PSNR of identical images is infinite: None");
    assert_eq!(d.delta_e.expect("colour").max, 0.0, "ΔE");
    assert_eq!(d.srgb_max_abs, Some(0.0), "sRGB");
    assert_eq!(d.peak_abs(), 0.0, "peak");
}

#[test]
fn one_pixel_off_by_one_step() {
    // 100 black pixels, one of them 1/255 brighter in green.
    let mut acc = DiffAccumulator::new();
    for i in 0..100 {
        acc.add_rgb8([0, 0, 0], [0, u8::from(i == 42), 0]);
    }
    let d = acc.finish();
    let lsb = 1.0 / 255.0;
    assert_relative_eq!(d.mean_abs_all(), lsb / 300.0, max_relative = MEAN_RELATIVE);
    assert_relative_eq!(d.mean_abs[1], lsb / 100.0, max_relative = MEAN_RELATIVE);
    assert_eq!(d.mean_abs[0], 0.0, "red untouched");
    assert_relative_eq!(
        d.rmse_all(),
        lsb / 300f64.sqrt(),
        max_relative = MEAN_RELATIVE
    );
    assert_eq!(d.max_abs, [0.0, lsb, 0.0], "max per channel");
    assert_eq!(d.pixels_over(0), 1, "one pixel over 0");
    assert_eq!(d.pixels_over(1), 0, "not over 1/255: exactly one step");
    assert_relative_eq!(d.fraction_over(0), 0.01, max_relative = MEAN_RELATIVE);
    // 20·log10(255·√300) = 20·(2.406540 + 1.238561) = 72.9020 dB (log10(255) and
    // log10(300)/2 from tables).
    assert_relative_eq!(d.psnr().expect("differs"), 72.9020, epsilon = 1e-3);
    assert_relative_eq!(d.peak_abs(), lsb, max_relative = MEAN_RELATIVE);
    // One linear step above black is 1.055·(1/255)^(1/2.4) − 0.055 = 0.0498401 in sRGB
    // (1/255 is above the linear segment's end, 0.0031308): 12.7 steps on screen.
    assert_relative_eq!(d.srgb_max_abs.expect("colour"), 0.049_840_1, epsilon = 1e-7);
}

#[test]
fn saturated_colours_delta_e() {
    // CIE L*a*b* of the sRGB primaries (D65), as tabulated by Lindbloom and in
    // Sharma's handbook: red (53.24, 80.09, 67.20), green (87.73, −86.18, 83.18),
    // blue (32.30, 79.19, −107.86).
    let cases = [
        ([1.0, 0.0, 0.0], [53.24, 80.09, 67.20]),
        ([0.0, 1.0, 0.0], [87.73, -86.18, 83.18]),
        ([0.0, 0.0, 1.0], [32.30, 79.19, -107.86]),
    ];
    for (rgb, lab) in cases {
        let got = linear_srgb_to_lab(rgb);
        for i in 0..3 {
            assert_relative_eq!(got[i], lab[i], epsilon = QUOTED_LAB);
        }
    }
    // ΔE76 of red against green from the tabulated values: √(34.49² + 166.27² + 15.98²).
    let expected = (34.49f64.powi(2) + 166.27f64.powi(2) + 15.98f64.powi(2)).sqrt();
    assert_relative_eq!(
        delta_e76([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        expected,
        epsilon = 0.03
    );
    // Out-of-range channels are clamped: "super-red" is red.
    assert_eq!(
        delta_e76([7.0, -1.0, f64::NAN], [1.0, 0.0, 0.0]),
        0.0,
        "clamped and NaN → 0"
    );
}

#[test]
fn white_black_and_grey_card() {
    let w = linear_srgb_to_lab(grey(1.0));
    assert_relative_eq!(w[0], 100.0, epsilon = WHITE_LAB);
    assert_relative_eq!(w[1], 0.0, epsilon = WHITE_LAB);
    assert_relative_eq!(w[2], 0.0, epsilon = WHITE_LAB);
    assert_eq!(linear_srgb_to_lab(grey(0.0)), [0.0, 0.0, 0.0], "black");
    // 18 % grey: L* = 49.496 (the photographic grey card).
    assert_relative_eq!(linear_srgb_to_lab(grey(0.18))[0], 49.496, epsilon = 1e-2);
    assert_relative_eq!(delta_e76(grey(0.0), grey(1.0)), 100.0, epsilon = WHITE_LAB);
}

#[test]
fn srgb_known_values() {
    // IEC 61966-2-1; reference values from the closed forms, by hand to 16 digits:
    // 1.055·0.5^(1/2.4) − 0.055 = 0.7353569830524495.
    assert_relative_eq!(srgb_encode(0.5), 0.735_356_983_052_449_5, epsilon = SRGB);
    assert_relative_eq!(srgb_encode(0.003_130_8), 0.040_449_936, epsilon = 1e-9);
    assert_eq!(srgb_encode(0.0), 0.0, "black");
    assert_relative_eq!(srgb_encode(1.0), 1.0, epsilon = SRGB);
    assert_relative_eq!(srgb_decode(0.5), 0.214_041_140_482_232_5, epsilon = SRGB);
    assert_eq!(srgb_encode(f64::NAN), 0.0, "NaN → 0");
    assert_eq!(srgb_encode(2.0), srgb_encode(1.0), "clamped");
    // f32: 0.5 → 0.735357 rounded once.
    assert_eq!(
        srgb_encode_f32(0.5),
        0.735_356_983_052_449_5_f64 as f32,
        "f32"
    );
}

#[test]
fn empty_accumulator_is_all_zero() {
    let d = DiffAccumulator::new().finish();
    assert_eq!(d.pixels, 0, "no pixels");
    assert_eq!(d.rmse_all(), 0.0, "no NaN");
    assert_eq!(d.fraction_over(0), 0.0, "no NaN");
    assert_eq!(d.psnr(), None, "no PSNR");
    assert_eq!(d.delta_e.expect("colour").mean, 0.0, "no NaN");
}

#[test]
fn linear_only_leaves_out_colour_metrics() {
    let mut acc = DiffAccumulator::linear_only();
    acc.add(grey(0.2), grey(0.3));
    let d = acc.finish();
    assert_eq!(d.delta_e, None, "no ΔE");
    assert_eq!(d.srgb_max_abs, None, "no sRGB");
    assert_relative_eq!(d.max_abs_all(), 0.1, max_relative = 1e-15);
}

fn colour() -> impl Strategy<Value = [f64; 3]> {
    [-0.5f64..1.5, -0.5f64..1.5, -0.5f64..1.5]
}

fn rgb8() -> impl Strategy<Value = [u8; 3]> {
    any::<[u8; 3]>()
}

proptest! {
    #[test]
    fn eight_bit_metrics_match_exact_integer_sums(
        pixels in proptest::collection::vec((rgb8(), rgb8()), 1..200),
        k in 0u32..256,
    ) {
        let mut acc = DiffAccumulator::new();
        let (mut abs, mut sq, mut max, mut over) = ([0u64; 3], [0u64; 3], 0u64, 0u64);
        for (a, b) in &pixels {
            acc.add_rgb8(*a, *b);
            let mut largest = 0;
            for c in 0..3 {
                let d = u64::from(a[c].abs_diff(b[c]));
                abs[c] += d;
                sq[c] += d * d;
                largest = largest.max(d);
            }
            max = max.max(largest);
            over += u64::from(largest > u64::from(k));
        }
        let d = acc.finish();
        let n = pixels.len() as f64;
        for c in 0..3 {
            let mean = abs[c] as f64 / 255.0 / n;
            prop_assert!((d.mean_abs[c] - mean).abs() <= MEAN_RELATIVE * mean + INPUT_ROUNDING, "mean {c}");
            let rmse = (sq[c] as f64 / n).sqrt() / 255.0;
            prop_assert!((d.rmse[c] - rmse).abs() <= MEAN_RELATIVE * rmse + INPUT_ROUNDING, "rmse {c}");
        }
        prop_assert!((d.max_abs_all() * 255.0 - max as f64).abs() < 1e-12, "max");
        prop_assert_eq!(d.pixels_over(k), over, "over k");
    }

    #[test]
    fn metrics_are_finite_ordered_and_symmetric(
        pixels in proptest::collection::vec((colour(), colour()), 0..64),
        nan in any::<bool>(),
    ) {
        let mut acc = DiffAccumulator::new();
        let mut rev = DiffAccumulator::new();
        for (i, (a, b)) in pixels.iter().enumerate() {
            let a = if nan && i == 0 { [f64::NAN, f64::INFINITY, -1.0] } else { *a };
            acc.add(a, *b);
            rev.add(*b, a);
        }
        let d = acc.finish();
        let r = rev.finish();
        let de = d.delta_e.expect("colour");
        for v in [d.mean_abs_all(), d.rmse_all(), d.max_abs_all(), de.mean, de.max, d.peak_abs(), d.fraction_over(0)] {
            prop_assert!(v.is_finite() && v >= 0.0, "{d:?}");
        }
        prop_assert!(d.mean_abs_all() <= d.rmse_all() + 1e-15, "mean ≤ RMSE");
        prop_assert!(d.rmse_all() <= d.max_abs_all() + 1e-15, "RMSE ≤ max");
        prop_assert!(de.mean <= de.max + 1e-12, "ΔE mean ≤ max");
        prop_assert!(d.peak_abs() <= d.max_abs_all() + 1e-15, "peak ≤ max");
        prop_assert!(d.max_abs_all() <= 1.0, "clamped");
        for k in 0..255 {
            prop_assert!(d.pixels_over(k + 1) <= d.pixels_over(k), "over is decreasing");
        }
        prop_assert_eq!(d.pixels_over(256), 0, "nothing over 256");
        if let Some(p) = d.psnr() { prop_assert!(p.is_finite() && p >= 0.0, "PSNR ≥ 0 on [0, 1]"); }
        prop_assert_eq!(d.mean_abs, r.mean_abs, "symmetric");
        prop_assert_eq!(d.pixels_over(0), r.pixels_over(0), "symmetric");
        prop_assert!((de.mean - r.delta_e.expect("colour").mean).abs() < 1e-11, "ΔE symmetric");
    }

    #[test]
    fn srgb_round_trips_and_is_monotonic(x in 0.0f64..=1.0, y in 0.0f64..=1.0) {
        prop_assert!((srgb_decode(srgb_encode(x)) - x).abs() < 1e-14, "round trip");
        let (lo, hi) = if x <= y { (x, y) } else { (y, x) };
        prop_assert!(srgb_encode(lo) <= srgb_encode(hi), "monotonic");
        let f = srgb_encode_f32(x as f32);
        let exact = srgb_encode(f64::from(x as f32));
        // Rounded once to f32: half an ulp of a value ≤ 1, 2⁻²⁵.
        prop_assert!((f64::from(f) - exact).abs() <= 2f64.powi(-25), "f32 rounding");
    }

    #[test]
    fn lab_is_finite_and_in_range(c in colour()) {
        let [l, a, b] = linear_srgb_to_lab(c);
        prop_assert!((0.0..=100.0 + 1e-4).contains(&l), "L* {l}");
        prop_assert!(a.abs() < 130.0 && b.abs() < 130.0, "a*, b* of the sRGB gamut");
        prop_assert!(delta_e76(c, c) == 0.0, "zero on the diagonal");
    }

    #[test]
    fn over_tolerance_separates_steps(k in 0u32..255) {
        let mut acc = DiffAccumulator::linear_only();
        let d = f64::from(k) / 255.0;
        acc.add([d, 0.0, 0.0], [0.0; 3]);
        acc.add([d + 2.0 * OVER_TOLERANCE, 0.0, 0.0], [0.0; 3]);
        let m = acc.finish();
        prop_assert_eq!(m.pixels_over(k), 1, "exactly k steps is not over k");
    }
}

/// The case that showed the input rounding: 118 against 124 in one channel, where
/// `124/255 − 118/255` in f64 is 6/255 only to within an ulp of 0.5, far more than
/// 4ε relative to 6/255.
#[test]
fn a_small_step_between_large_values_is_within_input_rounding() {
    let mut acc = DiffAccumulator::new();
    acc.add_rgb8([0, 118, 0], [0, 124, 0]);
    let d = acc.finish();
    let exact = 6.0 / 255.0;
    assert!(
        (d.mean_abs[1] - exact).abs() <= MEAN_RELATIVE * exact + INPUT_ROUNDING,
        "mean"
    );
    assert!(
        (d.rmse[1] - exact).abs() <= MEAN_RELATIVE * exact + INPUT_ROUNDING,
        "rmse"
    );
    assert_eq!(d.pixels_over(5), 1, "6 steps are over 5");
    assert_eq!(d.pixels_over(6), 0, "and not over 6");
}
