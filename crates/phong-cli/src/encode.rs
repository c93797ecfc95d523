//! PNG encoding of a frame's RGBA8 bytes as an 8-bit RGB PNG.
//!
//! The default (`--png fast`) is the `png` crate's fast mode, written out so
//! that its two halves run at once: one thread converts the rows to RGB and
//! applies the Sub filter (each byte minus the same channel of the pixel to
//! its left, PNG specification §9.2), band by band, while the calling thread
//! deflates the bands already filtered with `fdeflate`, the compressor that
//! the `png` crate's fast mode uses, fed row by row as that mode feeds it.
//! The file is the same, byte for byte, as `image`'s PNG encoder writes with
//! `CompressionType::Fast` and `FilterType::Sub` (a test compares them); the
//! deflate pass is then the whole wait, the filtering hidden behind it
//! (`docs/raster-performance.md`). `--png small` goes through `image`'s
//! encoder at its best compression.

use std::sync::mpsc;

use anyhow::{Context, Result};

use crate::cli::PngSize;

/// Rows per band handed from the filtering thread to the deflating one: 16
/// bands at 1080p, so the deflate pass waits only for the first.
const BAND_ROWS: usize = 64;

/// PNG bytes (RGB, 8 bits) of an RGBA8 buffer of `width`×`height` pixels
/// (alpha is dropped).
///
/// # Errors
/// An image of no pixels, a buffer whose length is not `4·width·height`,
/// or a side the PNG format cannot hold (above 2³¹ − 1).
pub fn encode_png(width: u32, height: u32, rgba: &[u8], size: PngSize) -> Result<Vec<u8>> {
    let pixels = usize::try_from(u64::from(width) * u64::from(height))
        .context("encoding the PNG: the image is too large")?;
    anyhow::ensure!(
        pixels > 0,
        "encoding the PNG: a {width}x{height} image has no pixels"
    );
    anyhow::ensure!(
        pixels.checked_mul(4) == Some(rgba.len()),
        "encoding the PNG: {} bytes for a {width}x{height} RGBA image",
        rgba.len()
    );
    match size {
        PngSize::Fast => encode_fast(width, height, rgba),
        PngSize::Small => encode_small(width, height, rgba),
    }
}

/// The `png` crate's fast mode, its filtering beside its deflate pass.
fn encode_fast(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>> {
    let w = usize::try_from(width).unwrap_or(0);
    let row_in = 4 * w;
    // A filtered row: its filter type, then three bytes per pixel.
    let row_out = 1 + 3 * w;
    let zlib = std::thread::scope(|s| -> Result<Vec<u8>> {
        // Two bands in flight at most: the filter stays ahead of deflate.
        let (tx, rx) = mpsc::sync_channel::<Vec<u8>>(2);
        s.spawn(move || {
            for band in rgba.chunks(row_in * BAND_ROWS) {
                let mut out = vec![0u8; band.len() / row_in * row_out];
                for (o, row) in out.chunks_exact_mut(row_out).zip(band.chunks_exact(row_in)) {
                    sub_filter_row(row, o);
                }
                if tx.send(out).is_err() {
                    return; // the deflating side stopped on an error
                }
            }
        });
        deflate_rows(rx.into_iter(), row_out)
    })?;
    // As the `png` crate does: stored blocks when deflate would be larger.
    let raw_len = row_out * usize::try_from(height).unwrap_or(0);
    let zlib = if zlib.len() > fdeflate::StoredOnlyCompressor::<()>::compressed_size(raw_len) {
        stored(rgba, row_in)?
    } else {
        zlib
    };
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().context("encoding the PNG")?;
    // One IDAT chunk holds up to 2³¹ − 1 bytes.
    for chunk in zlib.chunks(MAX_CHUNK) {
        writer
            .write_chunk(png::chunk::IDAT, chunk)
            .context("encoding the PNG")?;
    }
    writer.finish().context("encoding the PNG")?;
    Ok(out)
}

/// The largest PNG chunk, `2³¹ − 1` bytes.
const MAX_CHUNK: usize = 0x7fff_ffff;

/// The zlib stream of filtered rows (each `row_out` bytes) that arrive in
/// bands, fed to `fdeflate` one row per call as the `png` crate feeds it
/// (its output depends on where the calls split the data).
fn deflate_rows(bands: impl Iterator<Item = Vec<u8>>, row_out: usize) -> Result<Vec<u8>> {
    let mut compressor =
        fdeflate::Compressor::new(Vec::new()).context("encoding the PNG: deflate")?;
    for band in bands {
        for row in band.chunks_exact(row_out) {
            compressor
                .write_data(row)
                .context("encoding the PNG: deflate")?;
        }
    }
    compressor.finish().context("encoding the PNG: deflate")
}

/// Row `rgba` (four bytes per pixel) as RGB with the Sub filter into `out`
/// (`1 + 3·width` bytes): the filter type 1, then each byte minus the same
/// channel of the pixel to its left (0 left of the first), modulo 256.
///
/// Four pixels at a time in 32-bit words: [`sub_bytes`] subtracts a pixel's
/// word from the next one's, byte by byte, and three shifts pack the four
/// differences' RGB bytes into 12 bytes. Twice as fast as a loop of byte
/// subtractions, which the compiler does not vectorise across the 4-to-3
/// packing; the pixels past a multiple of four go one by one.
fn sub_filter_row(rgba: &[u8], out: &mut [u8]) {
    out[0] = 1;
    let (quads, tail_in) = rgba.as_chunks::<16>();
    let (outs, tail_out) = out[1..].as_chunks_mut::<12>();
    let mut left = 0u32;
    for (q, o) in quads.iter().zip(outs.iter_mut()) {
        // Spelled out: `[0, 4, 8, 12].map(…)` was left a call per pixel.
        let word = |k: usize| u32::from_le_bytes([q[k], q[k + 1], q[k + 2], q[k + 3]]);
        let p = [word(0), word(4), word(8), word(12)];
        let d = [
            sub_bytes(p[0], left),
            sub_bytes(p[1], p[0]),
            sub_bytes(p[2], p[1]),
            sub_bytes(p[3], p[2]),
        ];
        left = p[3];
        // Little-endian words: byte 0 is red; each difference's alpha byte
        // (the top one) is dropped.
        o[0..4].copy_from_slice(&((d[0] & 0x00ff_ffff) | (d[1] << 24)).to_le_bytes());
        o[4..8].copy_from_slice(&(((d[1] >> 8) & 0xffff) | (d[2] << 16)).to_le_bytes());
        o[8..12].copy_from_slice(&(((d[2] >> 16) & 0xff) | (d[3] << 8)).to_le_bytes());
    }
    let mut left = left.to_le_bytes();
    for (o, p) in tail_out.chunks_exact_mut(3).zip(tail_in.chunks_exact(4)) {
        for c in 0..3 {
            o[c] = p[c].wrapping_sub(left[c]);
        }
        left = [p[0], p[1], p[2], p[3]];
    }
}

/// `a − b` in each of the four bytes of the words, modulo 256 (no borrow
/// between bytes): the low seven bits of each byte are subtracted with the
/// top bit of `a`'s byte set, so no borrow leaves it, and the top bits are
/// then put right by `a ⊕ ¬b` (Warren, *Hacker's Delight*, 2nd ed., §2-18).
fn sub_bytes(a: u32, b: u32) -> u32 {
    const HIGH: u32 = 0x8080_8080;
    ((a | HIGH).wrapping_sub(b & !HIGH)) ^ ((a ^ !b) & HIGH)
}

/// The zlib stream of the unfiltered RGB rows in stored blocks, each row
/// after filter type 0 (the `png` crate's fallback).
fn stored(rgba: &[u8], row_in: usize) -> Result<Vec<u8>> {
    let mut compressor = fdeflate::StoredOnlyCompressor::new(std::io::Cursor::new(Vec::new()))
        .context("encoding the PNG: deflate")?;
    let mut rgb = Vec::with_capacity(row_in / 4 * 3);
    for row in rgba.chunks_exact(row_in) {
        rgb.clear();
        rgb.extend(row.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]));
        compressor
            .write_data(&[0])
            .and_then(|()| compressor.write_data(&rgb))
            .context("encoding the PNG: deflate")?;
    }
    Ok(compressor
        .finish()
        .context("encoding the PNG: deflate")?
        .into_inner())
}

/// `image`'s PNG encoder at its best compression, the Sub filter.
fn encode_small(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>> {
    image_png(
        width,
        height,
        rgba,
        image::codecs::png::CompressionType::Best,
    )
}

/// `image`'s PNG encoder with the Sub filter at `compression`, on the RGB
/// bytes of `rgba`.
fn image_png(
    width: u32,
    height: u32,
    rgba: &[u8],
    compression: image::codecs::png::CompressionType,
) -> Result<Vec<u8>> {
    use image::ImageEncoder;
    use image::codecs::png::{FilterType, PngEncoder};
    // Preallocated and written through fixed-size chunks (a `flat_map` collect
    // pushes byte by byte).
    let mut rgb = vec![0u8; rgba.len() / 4 * 3];
    for (o, p) in rgb.chunks_exact_mut(3).zip(rgba.chunks_exact(4)) {
        o.copy_from_slice(&p[..3]);
    }
    let mut out = Vec::new();
    PngEncoder::new_with_quality(&mut out, compression, FilterType::Sub)
        .write_image(&rgb, width, height, image::ExtendedColorType::Rgb8)
        .context("encoding the PNG")?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// What the CLI wrote before: `image`'s encoder, fast deflate, Sub filter.
    fn reference(width: u32, height: u32, rgba: &[u8]) -> Vec<u8> {
        image_png(
            width,
            height,
            rgba,
            image::codecs::png::CompressionType::Fast,
        )
        .expect("the reference encoder takes any non-empty image")
    }

    /// An image of smooth gradients and flat areas, as renders are.
    fn render_like(width: u32, height: u32) -> Vec<u8> {
        let mut rgba = Vec::new();
        for y in 0..height {
            for x in 0..width {
                let inside = (x / 7 + y / 5) % 3 != 0;
                let (r, g, b) = if inside {
                    ((x * 255 / width.max(1)) as u8, (y % 256) as u8, 40)
                } else {
                    (12, 12, 12)
                };
                rgba.extend([r, g, b, 255]);
            }
        }
        rgba
    }

    fn decode(png: &[u8]) -> (u32, u32, Vec<u8>) {
        let img = image::load_from_memory_with_format(png, image::ImageFormat::Png)
            .expect("a PNG the decoder reads");
        let rgb = img.to_rgb8();
        (rgb.width(), rgb.height(), rgb.into_raw())
    }

    /// The same bytes as the encoder it replaces, on an image of several
    /// bands (a partial last band included).
    #[test]
    fn fast_png_is_the_image_crates_fast_png_byte_for_byte() {
        let (w, h) = (301, 2 * BAND_ROWS as u32 + 17);
        let rgba = render_like(w, h);
        let got = encode_png(w, h, &rgba, PngSize::Fast).expect("encodes");
        assert_eq!(got, reference(w, h, &rgba), "fast PNG differs from image's");
    }

    /// Noise does not deflate: both fall back to stored blocks, alike.
    #[test]
    fn incompressible_images_are_stored_as_the_png_crate_stores_them() {
        let (w, h) = (97u32, 70u32);
        let mut state = 0x2545_f491u32;
        let rgba: Vec<u8> = (0..w * h * 4)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 17;
                state ^= state << 5;
                (state >> 24) as u8
            })
            .collect();
        let got = encode_png(w, h, &rgba, PngSize::Fast).expect("encodes");
        assert_eq!(
            got,
            reference(w, h, &rgba),
            "stored PNG differs from image's"
        );
    }

    #[test]
    fn a_buffer_of_the_wrong_length_is_an_error() {
        let err = encode_png(4, 4, &[0; 63], PngSize::Fast).expect_err("63 bytes for 4x4");
        assert!(
            err.to_string().contains("63 bytes for a 4x4 RGBA image"),
            "{err}"
        );
    }

    #[test]
    fn an_image_of_no_pixels_is_an_error() {
        for (w, h) in [(0, 5), (5, 0), (0, 0)] {
            for size in [PngSize::Fast, PngSize::Small] {
                let err = encode_png(w, h, &[], size).expect_err("no pixels");
                assert!(
                    err.to_string()
                        .contains(&format!("a {w}x{h} image has no pixels")),
                    "{err}"
                );
            }
        }
    }

    #[test]
    fn the_small_png_decodes_to_the_same_pixels() {
        let (w, h) = (64, 40);
        let rgba = render_like(w, h);
        let small = encode_png(w, h, &rgba, PngSize::Small).expect("encodes");
        let fast = encode_png(w, h, &rgba, PngSize::Fast).expect("encodes");
        assert!(small.len() < fast.len(), "best compression is smaller");
        assert_eq!(decode(&small), decode(&fast), "same pixels");
    }

    proptest! {
        /// Each byte of `sub_bytes(a, b)` is that byte of `a` minus that
        /// of `b`, modulo 256.
        #[test]
        fn sub_bytes_subtracts_each_byte(a in any::<u32>(), b in any::<u32>()) {
            let want: Vec<u8> = a.to_le_bytes().iter().zip(b.to_le_bytes())
                .map(|(x, y)| x.wrapping_sub(y)).collect();
            prop_assert_eq!(sub_bytes(a, b).to_le_bytes().to_vec(), want);
        }

        /// Any image: the same bytes as `image`'s fast PNG, and it decodes
        /// to the RGB of the input.
        #[test]
        fn fast_png_round_trips(
            (w, h, rgba) in (1u32..90, 1u32..150).prop_flat_map(|(w, h)| {
                (Just(w), Just(h), prop::collection::vec(
                    prop_oneof![Just(0u8), Just(255u8), any::<u8>()],
                    (w * h * 4) as usize,
                ))
            }),
        ) {
            let png = encode_png(w, h, &rgba, PngSize::Fast).expect("encodes");
            prop_assert_eq!(&png, &reference(w, h, &rgba));
            let rgb: Vec<u8> = rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            prop_assert_eq!(decode(&png), (w, h, rgb));
        }
    }
}
