//! Error of a candidate image against the exact reference.
//!
//! Shading error and coverage error are kept apart: a polygonal sphere's
//! silhouette lies inside the true circle, so some pixels are covered by the
//! truth only. Comparing those pixels with the background would add an error
//! that says nothing about the shading technique, and would swamp it at fine
//! tessellations. Shading metrics are computed over the pixels covered by
//! *both* images; the pixels covered by exactly one of them are counted.

use glam::{DVec3, Vec3};
use phong_metrics::DiffAccumulator;

use crate::StudyError;

/// Errors of one candidate image against the reference.
///
/// All colour values are linear RGB clamped to [0, 1]; "LSB" is one 8-bit step of
/// that linear value, 1/255. With `P` the pixels covered by both images, `a` the
/// candidate and `t` the truth, per channel `c`:
///
/// ```text
/// rmse           = √( Σ_{p∈P} Σ_c (a_pc − t_pc)² / (3·|P|) )
/// max_lsb        = 255 · max_{p∈P, c} |a_pc − t_pc|
/// frac_over_lsb  = |{p ∈ P : max_c |a_pc − t_pc| > 1/255 + 1e-9}| / |P|
/// peak_lsb       = 255 · max_c | max_{p∈P} a_pc − max_{p∈P} t_pc |
/// srgb_max_lsb   = 255 · max_{p∈P, c} |srgb(a_pc) − srgb(t_pc)|
/// interior_rmse  = rmse over P∩I                           (I: the interior mask)
/// interior_max_lsb = 255 · max_{p∈P∩I, c} |a_pc − t_pc|
/// mean_delta_e   = Σ_{p∈P} ΔE*ab(a_p, t_p) / |P|       (CIE 1976, D65 white)
/// ```
///
/// `peak_lsb` is how much the brightest value (the highlight) is missed by, wherever
/// it lies; `interior_max_lsb` leaves out a band along the silhouette (the
/// study uses the reference's coverage eroded 3 times, a 3-pixel band), where a
/// pixel sees a different point of the mesh than of the sphere; `srgb_max_lsb` is the largest difference in display (sRGB-encoded) units.
/// A ΔE*ab of about 2.3 is a just-noticeable difference (Sharma, *Digital Color
/// Imaging Handbook*, 2003). With no pixel in `P`, every shading metric is 0.
///
/// The metrics are those of `phong_metrics::Difference` (one implementation for the
/// study, `phong diff` and the rasterizer's reference comparison), whose docs give
/// their error bounds; the 1e-9 margin is `phong_metrics::OVER_TOLERANCE`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorMetrics {
    /// Pixels covered by both images, `|P|`.
    pub pixels_compared: u64,
    /// Root-mean-square error over `P` and the three channels, linear units.
    pub rmse: f64,
    /// Largest channel error over `P`, in 8-bit steps of linear intensity.
    pub max_lsb: f64,
    /// Fraction of `P` whose largest channel error exceeds 1/255.
    pub frac_over_lsb: f64,
    /// Error of the brightest value, per channel, in 8-bit steps (largest channel).
    pub peak_lsb: f64,
    /// Largest channel error over `P` away from the silhouette (inside the interior
    /// mask), in 8-bit steps.
    pub interior_max_lsb: f64,
    /// RMSE over `P` away from the silhouette (inside the interior mask), linear units.
    pub interior_rmse: f64,
    /// Largest channel error over `P` after sRGB encoding, in 8-bit steps.
    pub srgb_max_lsb: f64,
    /// Mean CIE 1976 colour difference ΔE*ab over `P`.
    pub mean_delta_e: f64,
    /// Pixels covered by the reference only (inside the true silhouette, outside the mesh's).
    pub reference_only: u64,
    /// Pixels covered by the candidate only.
    pub candidate_only: u64,
}

impl ErrorMetrics {
    /// Coverage mismatch as a fraction of the reference's covered pixels:
    /// `(reference_only + candidate_only) / (pixels_compared + reference_only)`;
    /// 0 when the reference covers nothing.
    pub fn coverage_mismatch(&self) -> f64 {
        let covered = self.pixels_compared + self.reference_only;
        if covered == 0 {
            0.0
        } else {
            (self.reference_only + self.candidate_only) as f64 / covered as f64
        }
    }
}

/// Compares a candidate image with the reference; see [`ErrorMetrics`] for the formulas.
///
/// Colours are clamped to [0, 1] before comparison, and a non-finite channel is
/// taken as 0, so the result is always finite. Images are row-major and of equal
/// size; `interior` marks the pixels that count for `interior_max_lsb` (for
/// example `ReferenceImage::interior(3)` of `phong-raster`).
///
/// # Errors
/// [`StudyError::SizeMismatch`] if the five slices do not have the same length.
pub fn compare(
    reference: &[DVec3],
    reference_covered: &[bool],
    interior: &[bool],
    candidate: &[Vec3],
    candidate_covered: &[bool],
) -> Result<ErrorMetrics, StudyError> {
    let n = reference.len();
    for len in [
        reference_covered.len(),
        interior.len(),
        candidate.len(),
        candidate_covered.len(),
    ] {
        if len != n {
            return Err(StudyError::SizeMismatch {
                reference: n,
                candidate: len,
            });
        }
    }
    let mut all = DiffAccumulator::new();
    let mut inside = DiffAccumulator::linear_only();
    let mut m = ErrorMetrics::default();
    for i in 0..n {
        match (reference_covered[i], candidate_covered[i]) {
            (true, true) => {}
            (true, false) => {
                m.reference_only += 1;
                continue;
            }
            (false, true) => {
                m.candidate_only += 1;
                continue;
            }
            (false, false) => continue,
        }
        let t = reference[i].to_array();
        let a = candidate[i].as_dvec3().to_array();
        all.add(a, t);
        if interior[i] {
            inside.add(a, t);
        }
    }
    let d = all.finish();
    let d_in = inside.finish();
    m.pixels_compared = d.pixels;
    m.rmse = d.rmse_all();
    m.max_lsb = 255.0 * d.max_abs_all();
    m.interior_max_lsb = 255.0 * d_in.max_abs_all();
    m.interior_rmse = d_in.rmse_all();
    m.frac_over_lsb = d.fraction_over(1);
    m.peak_lsb = 255.0 * d.peak_abs();
    m.srgb_max_lsb = 255.0 * d.srgb_max_abs.unwrap_or(0.0);
    m.mean_delta_e = d.delta_e.map_or(0.0, |e| e.mean);
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    // The conversions live in phong-metrics; these tests keep checking them here.
    fn linear_srgb_to_lab(c: DVec3) -> DVec3 {
        DVec3::from_array(phong_metrics::linear_srgb_to_lab(c.to_array()))
    }
    fn srgb_encode(c: DVec3) -> DVec3 {
        DVec3::from_array(c.to_array().map(phong_metrics::srgb_encode))
    }
    fn delta_e76(a: DVec3, b: DVec3) -> f64 {
        phong_metrics::delta_e76(a.to_array(), b.to_array())
    }

    /// Sums of a few hundred squares in f64: relative error far below 1e-12.
    const EXACT: f64 = 1e-12;
    /// Test colours are f32 (the candidate's precision): rounding them moves an
    /// RMSE of values near 0.5 by up to 2⁻²⁴ relative ≈ 6e-8; 1e-6 leaves margin.
    const F32_RELATIVE: f64 = 1e-6;
    /// f64 rounding of sums and cube roots of at most 64 values in [0, 1]: ~1e-14,
    /// with a wide margin.
    const ROUNDING: f64 = 1e-9;
    /// L* of 18 % grey is quoted to three decimals (49.496).
    const QUOTED_LSTAR: f64 = 1e-2;

    fn grey(v: f64) -> DVec3 {
        DVec3::splat(v)
    }

    #[test]
    fn identical_images_have_zero_error() {
        let r = vec![grey(0.25), DVec3::new(0.1, 0.5, 0.9)];
        let a: Vec<Vec3> = r.iter().map(|c| c.as_vec3()).collect();
        let cov = [true, true];
        let m = compare(&r, &cov, &cov, &a, &cov).unwrap();
        assert_eq!(m.pixels_compared, 2, "both pixels compared");
        // f64 → f32 rounding of 0.1 etc.: below 1e-8.
        assert!(m.rmse < 1e-8, "rmse {}", m.rmse);
        assert_eq!(m.frac_over_lsb, 0.0, "no pixel off");
    }

    #[test]
    fn constant_offset_gives_known_metrics() {
        // 100 grey pixels, candidate brighter by exactly 2/255 in the red channel only.
        let r = vec![grey(0.5); 100];
        let delta = 2.0 / 255.0;
        let a: Vec<Vec3> = vec![Vec3::new((0.5 + delta) as f32, 0.5, 0.5); 100];
        let cov = vec![true; 100];
        let m = compare(&r, &cov, &cov, &a, &cov).unwrap();
        // f32 rounding of 0.5 + 2/255 moves it by at most 2^-25; in LSB: 255·2^-25 < 1e-5.
        const F32_LSB: f64 = 1e-5;
        assert_relative_eq!(m.rmse, delta / 3f64.sqrt(), max_relative = F32_RELATIVE);
        assert_relative_eq!(m.max_lsb, 2.0, epsilon = F32_LSB);
        assert_relative_eq!(m.peak_lsb, 2.0, epsilon = F32_LSB);
        assert_eq!(m.frac_over_lsb, 1.0, "every pixel is off by 2 LSB");
        assert!(
            m.mean_delta_e > 0.3 && m.mean_delta_e < 2.0,
            "ΔE {}",
            m.mean_delta_e
        );
    }

    #[test]
    fn coverage_differences_are_counted_apart() {
        let r = vec![grey(0.5), grey(0.5), grey(0.0), grey(0.0)];
        let rc = [true, true, false, false];
        // Pixel 1 is background (0) in the candidate, pixel 2 is covered by the candidate only.
        let a = vec![Vec3::splat(0.5), Vec3::ZERO, Vec3::splat(0.9), Vec3::ZERO];
        let ac = [true, false, true, false];
        let m = compare(&r, &rc, &rc, &a, &ac).unwrap();
        assert_eq!(m.pixels_compared, 1, "one pixel covered by both");
        assert_eq!(m.reference_only, 1, "one pixel in the truth only");
        assert_eq!(m.candidate_only, 1, "one pixel in the candidate only");
        assert_eq!(m.rmse, 0.0, "the shared pixel is exact");
        assert_relative_eq!(m.coverage_mismatch(), 1.0, epsilon = EXACT);
    }

    #[test]
    fn highlight_missed_shows_in_peak_and_max() {
        // Truth has a highlight of 0.9 on one pixel; candidate spreads 0.6 over two.
        let r = vec![grey(0.3), grey(0.9), grey(0.3)];
        let a = vec![Vec3::splat(0.6), Vec3::splat(0.6), Vec3::splat(0.3)];
        let cov = [true; 3];
        let m = compare(&r, &cov, &cov, &a, &cov).unwrap();
        // 0.3 and 0.6 are not exact in f32: a few 1e-6 LSB.
        const F32_LSB: f64 = 1e-4;
        assert_relative_eq!(m.peak_lsb, 0.3 * 255.0, epsilon = F32_LSB);
        assert_relative_eq!(m.max_lsb, 0.3 * 255.0, epsilon = F32_LSB);
        assert_relative_eq!(m.interior_max_lsb, 0.3 * 255.0, epsilon = F32_LSB);
        // Leaving the two bad pixels out of the interior leaves only the exact one.
        let m = compare(&r, &cov, &[false, false, true], &a, &cov).unwrap();
        assert!(m.interior_max_lsb < F32_LSB, "{m:?}");
        assert!(m.interior_rmse < 1e-7, "{m:?}");
        assert_relative_eq!(m.max_lsb, 0.3 * 255.0, epsilon = F32_LSB);
        assert_relative_eq!(m.frac_over_lsb, 2.0 / 3.0, epsilon = EXACT);
        let expected_rmse = ((2.0 * 0.09 * 3.0) / 9.0f64).sqrt();
        assert_relative_eq!(m.rmse, expected_rmse, max_relative = F32_RELATIVE);
    }

    #[test]
    fn size_mismatch_is_an_error() {
        let r = vec![grey(0.5); 4];
        let a = vec![Vec3::ZERO; 3];
        let e = compare(&r, &[true; 4], &[true; 4], &a, &[true; 3]);
        assert!(matches!(e, Err(StudyError::SizeMismatch { .. })), "{e:?}");
    }

    #[test]
    fn empty_overlap_gives_zero_metrics() {
        let r = vec![grey(0.5); 2];
        let a = vec![Vec3::ZERO; 2];
        let m = compare(&r, &[true; 2], &[true; 2], &a, &[false; 2]).unwrap();
        assert_eq!(m.pixels_compared, 0, "nothing compared");
        assert_eq!(m.rmse, 0.0, "no NaN on empty overlap");
        assert_eq!(m.reference_only, 2, "both pixels lost");
    }

    #[test]
    fn lab_of_white_and_black() {
        // Reference values of CIE L*a*b*: white is (100, 0, 0), black (0, 0, 0).
        // The sRGB matrix rows sum to the D65 white to 7 digits: 1e-4 in L*, a*, b*.
        const LAB: f64 = 1e-4;
        let w = linear_srgb_to_lab(DVec3::ONE);
        assert_relative_eq!(w.x, 100.0, epsilon = LAB);
        assert_relative_eq!(w.y, 0.0, epsilon = LAB);
        assert_relative_eq!(w.z, 0.0, epsilon = LAB);
        let b = linear_srgb_to_lab(DVec3::ZERO);
        assert_relative_eq!(b.length(), 0.0, epsilon = LAB);
        // Mid grey 18 % is L* ≈ 49.5 (the photographic grey card).
        assert_relative_eq!(
            linear_srgb_to_lab(grey(0.18)).x,
            49.496,
            epsilon = QUOTED_LSTAR
        );
    }

    #[test]
    fn srgb_encode_known_values() {
        // IEC 61966-2-1: 0.5 linear encodes to 0.735357 (188 of 255), 0.2140 to 0.5.
        const SRGB: f64 = 1e-5;
        assert_relative_eq!(srgb_encode(grey(0.5)).x, 0.735_357, epsilon = SRGB);
        assert_relative_eq!(srgb_encode(grey(0.214_041)).x, 0.5, epsilon = SRGB);
        assert_relative_eq!(srgb_encode(grey(1.0)).x, 1.0, epsilon = SRGB);
    }

    fn colour() -> impl Strategy<Value = DVec3> {
        (0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(r, g, b)| DVec3::new(r, g, b))
    }

    proptest! {
        #[test]
        fn metrics_are_finite_and_ordered(
            pixels in proptest::collection::vec((colour(), colour(), any::<bool>(), any::<bool>()), 1..64),
            nan in any::<bool>(),
        ) {
            let r: Vec<DVec3> = pixels.iter().map(|p| p.0).collect();
            let mut a: Vec<Vec3> = pixels.iter().map(|p| p.1.as_vec3()).collect();
            if nan {
                a[0] = Vec3::new(f32::NAN, f32::INFINITY, -1.0);
            }
            let rc: Vec<bool> = pixels.iter().map(|p| p.2).collect();
            let ac: Vec<bool> = pixels.iter().map(|p| p.3).collect();
            let interior: Vec<bool> = pixels.iter().map(|p| p.0.x < 0.5).collect();
            let m = compare(&r, &rc, &interior, &a, &ac).unwrap();
            prop_assert!(m.interior_max_lsb <= m.max_lsb, "{m:?}");
            prop_assert!(m.interior_rmse * 255.0 <= m.interior_max_lsb + ROUNDING, "{m:?}");
            for v in [m.rmse, m.interior_rmse, m.max_lsb, m.interior_max_lsb, m.frac_over_lsb, m.peak_lsb, m.srgb_max_lsb, m.mean_delta_e] {
                prop_assert!(v.is_finite() && v >= 0.0, "{m:?}");
            }
            // RMSE never exceeds the largest error; the peak error never exceeds it either.
            prop_assert!(m.rmse * 255.0 <= m.max_lsb + ROUNDING, "{m:?}");
            prop_assert!(m.peak_lsb <= m.max_lsb + ROUNDING, "{m:?}");
            prop_assert!(m.frac_over_lsb <= 1.0, "{m:?}");
            prop_assert_eq!(
                m.pixels_compared + m.reference_only + m.candidate_only,
                rc.iter().zip(&ac).filter(|(x, y)| **x || **y).count() as u64
            );
        }

        #[test]
        fn delta_e_is_a_metric(a in colour(), b in colour()) {
            // Symmetric, zero on the diagonal (up to f64 rounding of the cube root).
            prop_assert!((delta_e76(a, b) - delta_e76(b, a)).abs() < ROUNDING);
            prop_assert!(delta_e76(a, a) < ROUNDING);
        }
    }
}
