//! PNG encoding of a frame's RGBA8 bytes as an 8-bit RGB PNG.
//!
//! The default (`--png fast`) is the `png` crate's fast mode (the Sub filter,
//! `fdeflate`'s compressor fed row by row), split across the machine's
//! threads: the rows are cut into four parts per thread (none under 64
//! rows), the parts are filtered and deflated on rayon's pool, and their
//! deflate streams are joined into one zlib stream, as `pigz` joins its
//! blocks (Adler, *pigz*; RFC 1951 §3.2.3–3.2.4), each part's piece of it in
//! IDAT chunks of its own (so the pieces are never copied into one buffer):
//!
//! - every part but the last has its one block marked not final (`BFINAL`,
//!   the first bit after the zlib header, cleared);
//! - after a part's end-of-block code, an empty stored block (`BTYPE` 00,
//!   `LEN` 0, `NLEN` 0xFFFF, what zlib's `Z_SYNC_FLUSH` writes) brings the
//!   stream to a byte boundary, where the next part's block begins; its
//!   three header bits are the zero bits that pad the part's last byte, or
//!   a zero byte when fewer than three pad it;
//! - the stream's Adler-32 is combined from the parts' (RFC 1950 §8.2:
//!   `A = A₁ + A₂ − 1`, `B = B₁ + B₂ + n₂·(A₁ − 1)`, modulo 65521, for a
//!   second part of `n₂` bytes).
//!
//! Finding where a part's last code ends takes one fact of `fdeflate`'s
//! format: its end-of-block code's last bit is a one, so the highest set bit
//! of the part's last byte is the code's end. [`streams_join`] checks that
//! once per process, by joining small streams and inflating them; if it ever
//! fails (a later `fdeflate` with other codes), the image is deflated in one
//! part. An image of one part is the same file, byte for byte, as `image`'s
//! PNG encoder writes with `CompressionType::Fast` and `FilterType::Sub` (a
//! test compares them); one of several parts decodes to the same pixels.
//! `--png small` goes through `image`'s encoder at its best compression.

use std::sync::OnceLock;

use anyhow::{Context, Result};
use rayon::prelude::*;

use crate::cli::PngSize;

/// The fewest rows a part gets: below that, its dispatch and its stream
/// cost more than its share of the work.
const PART_ROWS: usize = 64;

/// Parts per thread: a render's rows do not cost the same (flat background
/// deflates as runs of zeros, eight bytes a step; shaded surfaces byte by
/// byte), so with one part per thread one thread waited for the other. On
/// the 1080p default render, one-shot, the encoding's median was 5.17 ms
/// with one part per thread, 4.36 ms with two and 4.15 ms with four, for
/// 432 bytes more in 460 KB (460,095 → 460,527).
const PARTS_PER_THREAD: usize = 4;

/// At most this many parts: each after the first costs about 70 bytes (its
/// block's code table, 4 or 5 bytes to join it, its IDAT chunk's length,
/// type and CRC).
const MAX_PARTS: usize = 32;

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
        PngSize::Fast => {
            let threads = rayon::current_num_threads();
            encode_fast(width, height, rgba, part_count(height, threads))
        }
        PngSize::Small => encode_small(width, height, rgba),
    }
}

/// Parts for an image of `height` rows on `threads` threads: one on one
/// thread, else [`PARTS_PER_THREAD`] per thread, none shorter than
/// [`PART_ROWS`], at most [`MAX_PARTS`]; one when joining streams does not
/// work with this `fdeflate` (checked once per process).
fn part_count(height: u32, threads: usize) -> usize {
    static JOINS: OnceLock<bool> = OnceLock::new();
    if threads <= 1 {
        return 1;
    }
    let rows = usize::try_from(height).unwrap_or(usize::MAX);
    let parts = threads
        .saturating_mul(PARTS_PER_THREAD)
        .min(rows / PART_ROWS)
        .clamp(1, MAX_PARTS);
    if *JOINS.get_or_init(|| streams_join(fdeflate_stream)) {
        parts
    } else {
        1
    }
}

/// The `png` crate's fast mode in `parts` parts of rows, deflated on
/// rayon's global pool (whose threads the frame has just run on: a thread
/// spawned here started up to 3 ms late on a 2-vCPU virtual machine, queued
/// behind its parent), each into the IDAT chunks of its own piece.
fn encode_fast(width: u32, height: u32, rgba: &[u8], parts: usize) -> Result<Vec<u8>> {
    let w = usize::try_from(width).unwrap_or(0);
    let h = usize::try_from(height).unwrap_or(0);
    let row_in = 4 * w;
    // A filtered row: its filter type, then three bytes per pixel.
    let row_out = 1 + 3 * w;
    // Part k: rows k·h/parts up to (k + 1)·h/parts.
    let rows_of = |k: usize| &rgba[k * h / parts * row_in..(k + 1) * h / parts * row_in];
    let mut streams = (0..parts)
        .into_par_iter()
        .map(|k| {
            let rows = rows_of(k);
            Ok(Part {
                stream: deflate_part(rows, row_in, row_out)?,
                len: rows.len() / row_in * row_out,
            })
        })
        .collect::<Result<Vec<Part>>>()?;
    let pieces = seam(&mut streams).context("encoding the PNG: joining the deflate streams")?;
    // As the `png` crate does: stored blocks when deflate would be larger.
    let deflated: usize = pieces.iter().map(|p| p.len()).sum();
    if deflated > fdeflate::StoredOnlyCompressor::<()>::compressed_size(row_out * h) {
        png_file(width, height, &[&stored(rgba, row_in)?])
    } else {
        png_file(width, height, &pieces)
    }
}

/// The PNG file of a `width`×`height` RGB image whose zlib stream is
/// `pieces` in turn: the signature, the IHDR chunk, each piece in IDAT
/// chunks of its own (a PNG's zlib stream may be cut between IDAT chunks
/// anywhere, PNG §10.7), and the IEND chunk, in one allocation.
fn png_file(width: u32, height: u32, pieces: &[&[u8]]) -> Result<Vec<u8>> {
    let data: usize = pieces.iter().map(|p| p.len()).sum();
    let chunks: usize = pieces.iter().map(|p| p.len().div_ceil(MAX_CHUNK)).sum();
    // The signature (8 bytes), the IHDR (25) and IEND (12) chunks, and the
    // length, type and CRC (12) around each IDAT chunk's data.
    let mut out = Vec::with_capacity(8 + 25 + data + 12 * chunks + 12);
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().context("encoding the PNG")?;
    for piece in pieces {
        // One IDAT chunk holds up to 2³¹ − 1 bytes.
        for chunk in piece.chunks(MAX_CHUNK) {
            writer
                .write_chunk(png::chunk::IDAT, chunk)
                .context("encoding the PNG")?;
        }
    }
    writer.finish().context("encoding the PNG")?;
    Ok(out)
}

/// The largest PNG chunk, `2³¹ − 1` bytes.
const MAX_CHUNK: usize = 0x7fff_ffff;

/// The zlib stream of `rows` (RGBA, `row_in` bytes a row) filtered (each
/// `row_out` bytes) a band at a time and fed to `fdeflate` one row per call,
/// as the `png` crate feeds it (its output depends on where the calls split
/// the data).
fn deflate_part(rows: &[u8], row_in: usize, row_out: usize) -> Result<Vec<u8>> {
    // Room for the part's filtered bytes: a stream larger than that is
    // replaced by stored blocks anyway, and the pages not written to cost
    // nothing, where growing the vector copies it and faults its pages in
    // anew at every doubling.
    let room = part_room(rows.len() / row_in.max(1), row_out);
    let mut compressor =
        fdeflate::Compressor::new(Vec::with_capacity(room)).context("encoding the PNG: deflate")?;
    // One row's buffer, which stays in the first-level cache.
    let mut filtered = vec![0u8; row_out];
    for row in rows.chunks_exact(row_in) {
        sub_filter(row, &mut filtered);
        compressor
            .write_data(&filtered)
            .context("encoding the PNG: deflate")?;
    }
    compressor.finish().context("encoding the PNG: deflate")
}

/// The room reserved for the deflate stream of `rows` filtered rows of
/// `row_out` bytes: their size and 64 bytes (the zlib header, the code
/// table and the trailer).
fn part_room(rows: usize, row_out: usize) -> usize {
    rows * row_out + 64
}

/// One part's zlib stream, of `len` bytes before deflating.
#[derive(Clone)]
struct Part {
    stream: Vec<u8>,
    len: usize,
}

/// The zlib header and the Adler-32 trailer around a stream's deflate data.
const ZLIB_HEADER: usize = 2;
const ADLER: usize = 4;

/// The Adler-32 modulus (RFC 1950 §8.2).
const ADLER_BASE: u128 = 65_521;

/// Makes the parts' zlib streams consecutive pieces of one zlib stream
/// (the module docs say how), in place: each stream's Adler-32 trailer is
/// cut, the combined one is put at the end of the last, and every stream
/// but the last has its block marked not final and is padded to a byte
/// boundary by an empty stored block. The pieces are the streams, less the
/// zlib header of all but the first. `None` when a stream is not as
/// `fdeflate` writes it.
fn seam(parts: &mut [Part]) -> Option<Vec<&[u8]>> {
    let count = parts.len();
    // The Adler-32 of no bytes.
    let mut adler = 1u32;
    for (k, part) in parts.iter_mut().enumerate() {
        let stream = &mut part.stream;
        // The header, one byte of deflate data at least, and the trailer.
        if stream.len() < ZLIB_HEADER + 1 + ADLER {
            return None;
        }
        let (body, trailer) = stream.split_last_chunk::<ADLER>()?;
        adler = adler32_combine(adler, u32::from_be_bytes(*trailer), part.len);
        let last = *body.last()?;
        stream.truncate(stream.len() - ADLER);
        if k + 1 == count {
            stream.extend_from_slice(&adler.to_be_bytes());
            break;
        }
        // The block is not the last: BFINAL, bit 0 of its first byte, cleared.
        stream[ZLIB_HEADER] &= !1;
        // The end-of-block code ends at the last byte's highest set bit.
        if last == 0 {
            return None;
        }
        if last.leading_zeros() < 3 {
            stream.push(0);
        }
        stream.extend_from_slice(&[0x00, 0x00, 0xff, 0xff]);
    }
    Some(
        parts
            .iter()
            .enumerate()
            .map(|(k, p)| &p.stream[if k == 0 { 0 } else { ZLIB_HEADER }..])
            .collect(),
    )
}

/// One zlib stream of the parts' data in turn: their [`seam`]ed pieces
/// joined.
fn join_streams(parts: &mut [Part]) -> Option<Vec<u8>> {
    seam(parts).map(|pieces| pieces.concat())
}

/// The Adler-32 of `x ‖ y` from that of `x` (`a`) and that of `y` (`b`,
/// `len` bytes): with `A` the sums' low halves and `B` their high halves,
/// `A = A_x + A_y − 1` and `B = B_x + B_y + len·(A_x − 1)`, modulo 65521
/// (each of `y`'s running sums `A` is `A_x − 1` larger after `x`).
fn adler32_combine(a: u32, b: u32, len: usize) -> u32 {
    // In 128 bits, `len·(A_x − 1)` cannot overflow.
    let (a_lo, a_hi) = (u128::from(a & 0xffff), u128::from(a >> 16));
    let (b_lo, b_hi) = (u128::from(b & 0xffff), u128::from(b >> 16));
    let n = u128::try_from(len).unwrap_or(u128::MAX);
    let lo = (a_lo + b_lo + ADLER_BASE - 1) % ADLER_BASE;
    let hi = (a_hi + b_hi + n * (a_lo + ADLER_BASE - 1)) % ADLER_BASE;
    // Both below 65521 < 2¹⁶.
    u32::try_from((hi << 16) + lo).unwrap_or(0)
}

/// Whether [`join_streams`] makes a valid zlib stream of the streams that
/// `compress` writes: the samples, whose last codes end at each of the
/// eight bit positions of a byte, each compressed once, are joined into one
/// stream and inflated back. Each part but the first begins after one of
/// those ends and each but the last ends at one.
fn streams_join(compress: impl Fn(&[u8]) -> Option<Vec<u8>>) -> bool {
    let samples = join_samples();
    let parts: Option<Vec<Part>> = samples
        .iter()
        .map(|d| {
            Some(Part {
                stream: compress(d)?,
                len: d.len(),
            })
        })
        .collect();
    parts
        .and_then(|mut p| join_streams(&mut p))
        .and_then(|z| fdeflate::decompress_to_vec(&z).ok())
        .is_some_and(|got| got == samples.concat())
}

/// The samples of [`streams_join`]: runs of 0 to 8 bytes of a value that
/// `fdeflate` codes in an odd number of bits, so that eight consecutive
/// lengths end their streams' last codes at the eight bits of a byte. (Each
/// sample is a block with its own code table, which inflating builds anew;
/// the check had 24 samples, 0.11–0.15 ms once per process, and takes
/// 0.07–0.13 ms with these nine.)
fn join_samples() -> Vec<Vec<u8>> {
    const BYTE: u8 = 7;
    (0..9).map(|k| vec![BYTE; k]).collect()
}

/// `data` as one `fdeflate` zlib stream.
fn fdeflate_stream(data: &[u8]) -> Option<Vec<u8>> {
    let mut c = fdeflate::Compressor::new(Vec::new()).ok()?;
    c.write_data(data).ok()?;
    c.finish().ok()
}

/// [`sub_filter_row`]'s bytes, in the form that is fastest on this CPU:
/// with AVX2 (x86-64-v3), [`sub_filter_pixels`] compiled for it, whose
/// pixel-by-pixel differences the compiler packs with byte shuffles (about
/// half the time of the word form); else the word form, which the x86-64
/// baseline (no byte shuffle) runs best.
fn sub_filter(rgba: &[u8], out: &mut [u8]) {
    #[cfg(target_arch = "x86_64")]
    if let Some(v3) = pulp::x86::V3::try_new() {
        return v3.vectorize(
            #[inline(always)]
            || sub_filter_pixels(rgba, out),
        );
    }
    sub_filter_row(rgba, out);
}

/// [`sub_filter_row`] written pixel by pixel: each output pixel the
/// difference of two neighbouring input pixels' RGB bytes. Slow on the
/// x86-64 baseline, fast where the compiler may shuffle bytes (AVX2).
#[inline(always)]
fn sub_filter_pixels(rgba: &[u8], out: &mut [u8]) {
    let Some((kind, out)) = out.split_first_mut() else {
        return;
    };
    *kind = 1;
    let (outs, _) = out.as_chunks_mut::<3>();
    let (pixels, _) = rgba.as_chunks::<4>();
    let (Some((first, rest)), Some(p)) = (outs.split_first_mut(), pixels.first()) else {
        return;
    };
    *first = [p[0], p[1], p[2]];
    for (o, w) in rest.iter_mut().zip(pixels.windows(2)) {
        *o = [
            w[1][0].wrapping_sub(w[0][0]),
            w[1][1].wrapping_sub(w[0][1]),
            w[1][2].wrapping_sub(w[0][2]),
        ];
    }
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

    /// A form of the Sub filter: an RGBA row into its filtered RGB row.
    type SubFilter = fn(&[u8], &mut [u8]);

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

    /// A part's stream is written into the room reserved for it, its
    /// filtered size and 64 bytes: the vector is never regrown (it would
    /// then hold more than that), and the room is what it says.
    #[test]
    fn a_part_is_deflated_into_its_reserved_room() {
        let (w, h) = (97u32, 130u32);
        let rgba = render_like(w, h);
        let (row_in, row_out) = (4 * w as usize, 1 + 3 * w as usize);
        let stream = deflate_part(&rgba, row_in, row_out).expect("deflates");
        let room = h as usize * (1 + 3 * w as usize) + 64;
        assert!(stream.len() < room, "{} bytes", stream.len());
        assert_eq!(stream.capacity(), room);
        assert_eq!(part_room(h as usize, row_out), room);
    }

    /// The file is written into the room reserved for it, which is its
    /// size: in one part and in several, each its own IDAT chunk.
    #[test]
    fn the_file_is_written_into_room_of_its_size() {
        let (w, h) = (97u32, 4 * PART_ROWS as u32);
        let rgba = render_like(w, h);
        for parts in [1, 2, 4] {
            let png = encode_fast(w, h, &rgba, parts).expect("encodes");
            assert_eq!(png.capacity(), png.len(), "{parts} parts");
        }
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

    /// In one part, the same bytes as the encoder it replaces, on an image
    /// of several bands (a partial last band included).
    #[test]
    fn fast_png_of_one_part_is_the_image_crates_fast_png_byte_for_byte() {
        let (w, h) = (301, 2 * PART_ROWS as u32 + 17);
        let rgba = render_like(w, h);
        let got = encode_fast(w, h, &rgba, 1).expect("encodes");
        assert_eq!(got, reference(w, h, &rgba), "fast PNG differs from image's");
    }

    /// The zlib stream of a PNG file: its IDAT chunks' data in turn.
    fn idat(png: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        let mut at = 8; // the signature
        while at + 8 <= png.len() {
            let len = u32::from_be_bytes(png[at..at + 4].try_into().expect("4 bytes")) as usize;
            if &png[at + 4..at + 8] == b"IDAT" {
                out.extend_from_slice(&png[at + 8..at + 8 + len]);
            }
            at += 12 + len;
        }
        out
    }

    /// In 2 to [`MAX_PARTS`] parts (parts of unequal rows included), the file decodes
    /// to the input's pixels, and its zlib stream inflates, Adler-32 checked
    /// (PNG decoders skip that check), to the same filtered rows as one
    /// part's.
    #[test]
    fn fast_png_in_parts_decodes_to_the_pixels() {
        let (w, h) = (301, 8 * PART_ROWS as u32 + 17);
        let rgba = render_like(w, h);
        let rgb: Vec<u8> = rgba
            .chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect();
        let one = encode_fast(w, h, &rgba, 1).expect("encodes");
        let rows = fdeflate::decompress_to_vec(&idat(&one)).expect("one part inflates");
        for parts in 2..=MAX_PARTS {
            let png = encode_fast(w, h, &rgba, parts).expect("encodes");
            assert_eq!(decode(&png), (w, h, rgb.clone()), "{parts} parts");
            let got = fdeflate::decompress_to_vec(&idat(&png)).expect("a valid zlib stream");
            assert!(got == rows, "{parts} parts: other filtered rows");
            // Each part after the first adds its block's code table (51
            // bytes and 5 bits), 4 or 5 bytes to join it, the 12 bytes of
            // its IDAT chunk's length, type and CRC, and a few bits where a
            // run of zeros is cut in two at its first row.
            assert!(
                png.len() <= one.len() + (parts - 1) * 72,
                "{parts} parts: {} bytes",
                png.len()
            );
        }
    }

    /// The CLI's choice of parts: four per thread on more than one, none
    /// under a band of rows.
    #[test]
    fn parts_follow_the_threads_and_the_rows() {
        assert_eq!(part_count(1080, 2), 8);
        assert_eq!(part_count(1080, 3), 12);
        assert_eq!(part_count(1080, 1), 1);
        assert_eq!(part_count(1080, 64), 1080 / PART_ROWS);
        assert_eq!(part_count(u32::MAX, 64), MAX_PARTS);
        assert_eq!(part_count(u32::MAX, usize::MAX), MAX_PARTS);
        assert_eq!(part_count(2 * PART_ROWS as u32 - 1, 2), 1);
        assert_eq!(part_count(2 * PART_ROWS as u32, 2), 2);
        assert_eq!(part_count(5 * PART_ROWS as u32, 2), 5);
        assert_eq!(part_count(1, 8), 1);
    }

    /// This `fdeflate`'s streams join: the check the encoder relies on holds
    /// (if a later version breaks it, images are still encoded, in one part,
    /// and this test says why they got slower).
    #[test]
    fn fdeflate_streams_join() {
        assert!(
            streams_join(fdeflate_stream),
            "joined fdeflate streams do not inflate"
        );
    }

    /// The check refuses streams whose last byte does not end in a code:
    /// stored blocks, whose last byte is data.
    #[test]
    fn streams_of_stored_blocks_do_not_join() {
        let stored = |d: &[u8]| {
            let mut c =
                fdeflate::StoredOnlyCompressor::new(std::io::Cursor::new(Vec::new())).ok()?;
            c.write_data(d).ok()?;
            Some(c.finish().ok()?.into_inner())
        };
        assert!(
            !streams_join(stored),
            "stored blocks joined by the end-of-code rule"
        );
    }

    /// The check's samples end their last code at every bit of a byte, so
    /// it tries both ways of writing the stored block's header (in the pad
    /// bits, or in a byte of its own).
    #[test]
    fn the_join_check_covers_every_end_bit() {
        let mut seen = [false; 8];
        for d in join_samples() {
            let z = fdeflate_stream(&d).expect("compresses");
            let last = z[z.len() - ADLER - 1];
            seen[last.leading_zeros() as usize % 8] = true;
        }
        assert_eq!(seen, [true; 8], "pad bits seen");
    }

    /// A stream that is not `fdeflate`'s (too short, or ending in a zero
    /// byte) is refused, not joined into a broken file.
    #[test]
    fn streams_of_another_shape_are_refused() {
        let short = Part {
            stream: vec![0x78, 0x01, 0, 0, 0],
            len: 0,
        };
        assert!(join_streams(&mut [short]).is_none());
        let zero_end = Part {
            stream: vec![0x78, 0x01, 0xed, 0, 0, 0, 0, 1],
            len: 3,
        };
        let ok = Part {
            stream: vec![0x78, 0x01, 0xed, 1, 0, 0, 0, 1],
            len: 3,
        };
        assert!(join_streams(&mut [zero_end, ok.clone()]).is_none());
        // A header and a trailer with no deflate data between them is not a
        // stream, first or last; one byte of data is the shortest that is.
        let empty = || Part {
            stream: vec![0x78, 0x01, 0, 0, 0, 1],
            len: 0,
        };
        assert!(join_streams(&mut [empty(), ok.clone()]).is_none());
        assert!(join_streams(&mut [ok.clone(), empty()]).is_none());
        let shortest = Part {
            stream: vec![0x78, 0x01, 0x83, 0, 0, 0, 1],
            len: 0,
        };
        let joined = join_streams(&mut [shortest, ok]).expect("the shortest shape joins");
        // Its byte with BFINAL cleared; a zero byte, as its last code ends
        // at bit 7 and leaves no pad bits for the stored block's header;
        // the empty stored block's LEN and NLEN; then the second part's
        // data and the combined trailer (both parts' Adler-32 is 1, and so
        // is theirs combined).
        assert_eq!(
            joined,
            [
                0x78, 0x01, 0x82, 0x00, 0x00, 0x00, 0xff, 0xff, 0xed, 1, 0, 0, 0, 1
            ]
        );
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

    /// Adler-32 by its definition (RFC 1950 §8.2), the test's reference.
    fn adler32(data: &[u8]) -> u32 {
        const BASE: u32 = 65_521;
        let (mut a, mut b) = (1u32, 0u32);
        for &x in data {
            a = (a + u32::from(x)) % BASE;
            b = (b + a) % BASE;
        }
        (b << 16) | a
    }

    /// Lengths near and past the modulus, where the `len·(A_x − 1)` term wraps.
    #[test]
    fn adler_combines_across_the_modulus() {
        for n in [65_520usize, 65_521, 65_522, 3 * 65_521 + 7] {
            let x: Vec<u8> = (0..1000u32).map(|i| (i * 7 + 3) as u8).collect();
            let y = vec![255u8; n];
            let whole = [x.as_slice(), y.as_slice()].concat();
            assert_eq!(
                adler32_combine(adler32(&x), adler32(&y), n),
                adler32(&whole),
                "n = {n}"
            );
        }
    }

    proptest! {
        /// The combined Adler-32 of two byte strings is that of the two in
        /// turn.
        #[test]
        fn adler_combines_as_the_concatenation(
            x in prop::collection::vec(any::<u8>(), 0..300),
            y in prop::collection::vec(prop_oneof![Just(255u8), any::<u8>()], 0..300),
        ) {
            let whole = [x.as_slice(), y.as_slice()].concat();
            prop_assert_eq!(adler32_combine(adler32(&x), adler32(&y), y.len()), adler32(&whole));
        }

        /// Any byte strings in 2 to 5 parts: the joined stream inflates to
        /// their concatenation.
        #[test]
        fn joined_streams_inflate_to_the_parts_in_turn(
            data in prop::collection::vec(prop::collection::vec(
                prop_oneof![Just(0u8), any::<u8>()], 0..200), 2..6),
        ) {
            let mut parts: Vec<Part> = data.iter().map(|d| {
                Part { stream: fdeflate_stream(d).expect("compresses"), len: d.len() }
            }).collect();
            let z = join_streams(&mut parts).expect("fdeflate's streams join");
            prop_assert_eq!(fdeflate::decompress_to_vec(&z).expect("inflates"), data.concat());
        }

        /// Each byte of `sub_bytes(a, b)` is that byte of `a` minus that
        /// of `b`, modulo 256.
        #[test]
        fn sub_bytes_subtracts_each_byte(a in any::<u32>(), b in any::<u32>()) {
            let want: Vec<u8> = a.to_le_bytes().iter().zip(b.to_le_bytes())
                .map(|(x, y)| x.wrapping_sub(y)).collect();
            prop_assert_eq!(sub_bytes(a, b).to_le_bytes().to_vec(), want);
        }

        /// Each form of the Sub filter against its definition on the RGB
        /// bytes: the word form, the pixel form (here compiled for the
        /// baseline) and the one `sub_filter` picks for this CPU.
        #[test]
        fn every_sub_filter_is_the_definition(
            (w, rgba) in (0usize..70).prop_flat_map(|w| {
                (Just(w), prop::collection::vec(any::<u8>(), 4 * w))
            }),
        ) {
            let mut want = vec![1u8];
            for x in 0..w {
                for c in 0..3 {
                    let left = if x == 0 { 0 } else { rgba[4 * (x - 1) + c] };
                    want.push(rgba[4 * x + c].wrapping_sub(left));
                }
            }
            let forms: [(&str, SubFilter); 3] = [
                ("words", sub_filter_row),
                ("pixels", sub_filter_pixels),
                ("this CPU's", sub_filter),
            ];
            for (name, filter) in forms {
                let mut out = vec![0xAA; 1 + 3 * w];
                filter(&rgba, &mut out);
                prop_assert_eq!(&out, &want, "{} form, width {}", name, w);
            }
        }

        /// Any image: in one part the same bytes as `image`'s fast PNG, in
        /// any number of parts a file that decodes to the RGB of the input.
        #[test]
        fn fast_png_round_trips(
            (w, h, rgba) in (1u32..90, 1u32..150).prop_flat_map(|(w, h)| {
                (Just(w), Just(h), prop::collection::vec(
                    prop_oneof![Just(0u8), Just(255u8), any::<u8>()],
                    (w * h * 4) as usize,
                ))
            }),
            parts in 1usize..=4,
        ) {
            let parts = parts.min(h as usize);
            prop_assert_eq!(encode_fast(w, h, &rgba, 1).expect("encodes"), reference(w, h, &rgba));
            let png = encode_fast(w, h, &rgba, parts).expect("encodes");
            let rgb: Vec<u8> = rgba.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            prop_assert_eq!(decode(&png), (w, h, rgb));
        }
    }
}
