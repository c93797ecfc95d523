//! Sub-pixel fixed point: window coordinates snapped to 1/256 pixel.
//!
//! ```text
//! X = round(256 · x)        x in pixels, X an integer in units of 1/256 pixel
//! pixel centre of column i:  X = 256·i + 128
//! ```
//!
//! Eight sub-pixel bits are what llvmpipe uses (`FIXED_ORDER = 8`), so both
//! renderers snap a vertex to the same grid and agree on which pixel centres
//! an edge passes on which side of. Snapping is what makes coverage exact:
//! once every vertex is an integer, an edge function is an exact integer and
//! two triangles that share an edge evaluate it to exactly opposite values
//! (watertightness), with no epsilon anywhere.
//!
//! Range: the guard band (see `clip`) keeps every snapped coordinate within
//! ±[`GUARD_PIXELS`] pixels, i.e. |X| ≤ 2²³, so an edge coefficient fits in
//! 2²⁴ and an edge value in 2⁵⁰: i64 holds every product exactly. The
//! alternative, 32-bit edge functions with tiles relative to a local origin
//! (as llvmpipe does), would be faster on SIMD but needs a second clipping
//! step for large triangles; plain i64 on a 64-bit CPU costs the same per
//! scalar add and was chosen for simplicity.

/// Number of fractional bits.
pub(crate) const SUBPIXEL_BITS: u32 = 8;

/// One pixel in fixed-point units.
pub(crate) const ONE: i64 = 1 << SUBPIXEL_BITS;

/// Largest |coordinate| in pixels a snapped vertex may have (guard band).
pub(crate) const GUARD_PIXELS: f32 = 32_768.0;

/// A window coordinate in units of 1/256 pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Fixed(pub(crate) i64);

impl Fixed {
    /// Snaps `pixels` to the nearest 1/256, ties towards +∞:
    /// `X = ⌊256·x + ½⌋`.
    ///
    /// Exact: `256·x` and `+ ½` are exact in f64 for any f32 `x` in range, and
    /// the floor is formed from a truncating cast (no `round`/`floor` library
    /// call, which x86-64 without SSE4.1 would need). The caller guarantees
    /// |pixels| ≤ [`GUARD_PIXELS`]; values outside, and NaN, are saturated
    /// rather than wrapped.
    #[inline]
    pub(crate) fn from_pixels(pixels: f32) -> Self {
        let lim = f64::from(GUARD_PIXELS) * ONE as f64;
        let t = (f64::from(pixels) * ONE as f64 + 0.5).clamp(-lim, lim);
        #[expect(clippy::cast_possible_truncation, reason = "|t| ≤ 2²³ after the clamp")]
        let i = t as i64;
        Fixed(i - i64::from((i as f64) > t))
    }

    /// The centre of pixel `i` (column or row): `256·i + 128`.
    pub(crate) fn pixel_centre(i: i32) -> Self {
        Fixed(i64::from(i) * ONE + ONE / 2)
    }

    /// Back to pixels (exact: |X| ≤ 2²³ < 2²⁴).
    #[expect(
        clippy::cast_precision_loss,
        reason = "|X| ≤ 2²³ is exact in f32 and f64"
    )]
    pub(crate) fn to_pixels(self) -> f64 {
        self.0 as f64 / ONE as f64
    }

    /// First pixel index whose centre is ≥ `self` (for a bounding box).
    pub(crate) fn first_centre_at_or_after(self) -> i64 {
        (self.0 - ONE / 2).div_euclid(ONE) + i64::from((self.0 - ONE / 2).rem_euclid(ONE) != 0)
    }

    /// Last pixel index whose centre is ≤ `self`.
    pub(crate) fn last_centre_at_or_before(self) -> i64 {
        (self.0 - ONE / 2).div_euclid(ONE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_rounds_to_the_nearest_256th() {
        assert_eq!(Fixed::from_pixels(1.0), Fixed(256));
        assert_eq!(
            Fixed::from_pixels(0.5 / 256.0),
            Fixed(1),
            "tie away from zero"
        );
        assert_eq!(Fixed::from_pixels(0.49 / 256.0), Fixed(0));
        assert_eq!(Fixed::from_pixels(-1.25), Fixed(-320));
        assert_eq!(Fixed::from_pixels(1e30), Fixed(1 << 23), "saturates");
        assert_eq!(Fixed::from_pixels(-1e30), Fixed(-(1 << 23)), "saturates");
        assert_eq!(Fixed::from_pixels(f32::NAN), Fixed(0), "NaN does not wrap");
        for i in -3000..3000 {
            #[expect(clippy::cast_precision_loss, reason = "small integers")]
            let x = i as f32 * 0.37;
            #[expect(clippy::cast_possible_truncation, reason = "small values")]
            let want = (f64::from(x) * 256.0 + 0.5).floor() as i64;
            assert_eq!(Fixed::from_pixels(x), Fixed(want), "{x}");
        }
    }

    #[test]
    fn pixel_centres_and_their_bounds() {
        assert_eq!(Fixed::pixel_centre(0), Fixed(128));
        assert_eq!(Fixed::pixel_centre(-1), Fixed(-128));
        // A coordinate exactly on a centre includes that pixel on both sides.
        assert_eq!(Fixed(128).first_centre_at_or_after(), 0);
        assert_eq!(Fixed(128).last_centre_at_or_before(), 0);
        assert_eq!(Fixed(129).first_centre_at_or_after(), 1);
        assert_eq!(Fixed(127).last_centre_at_or_before(), -1);
        assert_eq!(Fixed(-300).first_centre_at_or_after(), -1);
        assert_eq!(Fixed(-300).last_centre_at_or_before(), -2);
        for x in -1000..1000 {
            let f = Fixed(x).first_centre_at_or_after();
            let l = Fixed(x).last_centre_at_or_before();
            assert!(
                Fixed::pixel_centre(i32::try_from(f).unwrap()).0 >= x,
                "first {x}"
            );
            assert!(
                Fixed::pixel_centre(i32::try_from(f - 1).unwrap()).0 < x,
                "first-1 {x}"
            );
            assert!(
                Fixed::pixel_centre(i32::try_from(l).unwrap()).0 <= x,
                "last {x}"
            );
            assert!(
                Fixed::pixel_centre(i32::try_from(l + 1).unwrap()).0 > x,
                "last+1 {x}"
            );
        }
    }
}
