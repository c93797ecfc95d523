//! Image-difference metrics and the colour conversions they need.
//!
//! One implementation for every comparison of two images in the `phong` workspace:
//! the `phong diff` command, the speed-against-error study (`phong-study`) and the
//! rasterizer's comparison with its exact ray-cast reference (`phong-raster`).
//!
//! Colours are linear RGB triples `[r, g, b]` in [0, 1] (values outside are clamped,
//! NaN is taken as 0, so every result is finite). One "LSB" is 1/255, one step of an
//! 8-bit channel.
//!
//! | item | meaning |
//! |---|---|
//! | [`srgb_encode`], [`srgb_decode`], [`srgb_encode_f32`] | the sRGB transfer function (IEC 61966-2-1) and its inverse |
//! | [`linear_srgb_to_lab`], [`delta_e76`] | CIE 1976 L\*a\*b\* (D65 white) and ΔE\*ab |
//! | [`DiffAccumulator`] → [`Difference`] | mean \|d\|, RMSE, max \|d\| (per channel and overall), pixels off by more than k/255, PSNR, ΔE\*ab mean and max, largest sRGB difference, peak values |
//!
//! ```
//! use phong_metrics::{DiffAccumulator, delta_e76};
//!
//! let mut acc = DiffAccumulator::new();
//! for (a, b) in [([0.5, 0.5, 0.5], [0.5, 0.5, 0.5]), ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])] {
//!     acc.add(a, b);
//! }
//! let d = acc.finish();
//! assert_eq!(d.pixels, 2);
//! assert_eq!(d.pixels_over(254), 1); // red against green: 255/255 off
//! let de = d.delta_e.expect("colour metrics on");
//! assert!((de.max - delta_e76([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])).abs() < 1e-12);
//! ```
//!
//! # Feature flags
//!
//! None. The crate is `no_std` and allocates nothing; the elementary functions come
//! from `libm`, so results are the same on every platform.

#![no_std]

mod difference;
mod lab;
mod srgb;
mod sum;

pub use difference::{DeltaE, DiffAccumulator, Difference, OVER_TOLERANCE};
pub use lab::{delta_e76, linear_srgb_to_lab};
pub use srgb::{srgb_decode, srgb_encode, srgb_encode_f32};

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
