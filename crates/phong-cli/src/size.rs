//! Image sizes: parsing `WxH` and refusing frames that cannot be allocated.
//!
//! A frame is refused *before* anything is allocated when its buffers would not fit in
//! memory. The estimate is deliberately generous:
//!
//! ```text
//! bytes = W · H · s² · BYTES_PER_SAMPLE + W · H · BYTES_PER_PIXEL
//! ```
//!
//! per sample a linear colour (12 B), a depth value (4 B) and room for the renderer's
//! tiles and a second copy (16 B); per output pixel the RGBA8 image and the PNG (8 B).
//! The budget is the memory the system reports as available (`MemAvailable` in
//! `/proc/meminfo` on Linux) or 8 GiB where that cannot be read.

use std::fmt;

/// Bytes per sample that a frame needs, all buffers together (see the module docs).
pub const BYTES_PER_SAMPLE: u64 = 32;
/// Bytes per output pixel for the 8-bit image and its PNG encoding.
pub const BYTES_PER_PIXEL: u64 = 8;
/// Longest side accepted, in pixels: the renderer's limit (`phong_raster::MAX_DIMENSION`,
/// set by its fixed-point range).
pub const MAX_SIDE: u32 = phong_raster::MAX_DIMENSION;
/// Budget used where the available memory cannot be read: 8 GiB.
pub const FALLBACK_BUDGET: u64 = 8 << 30;

/// A checked image size: both sides ≥ 1 and ≤ [`MAX_SIDE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameSize {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// Why a size was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SizeError {
    /// Not of the form `WxH` with two decimal integers.
    Syntax(String),
    /// A side is zero.
    Zero,
    /// A side exceeds [`MAX_SIDE`].
    TooLong(u32),
    /// The buffers would need more memory than is available.
    TooBig {
        /// Estimated bytes.
        needed: u64,
        /// Bytes available.
        budget: u64,
    },
}

impl fmt::Display for SizeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SizeError::Syntax(s) => write!(f, "expected WIDTHxHEIGHT such as 640x480, got {s:?}"),
            SizeError::Zero => write!(f, "width and height must be at least 1 pixel"),
            SizeError::TooLong(s) => write!(
                f,
                "a side of {s} pixels is more than the {MAX_SIDE} allowed"
            ),
            SizeError::TooBig { needed, budget } => write!(
                f,
                "the frame would need about {} of memory, but only {} is available",
                human_bytes(*needed),
                human_bytes(*budget)
            ),
        }
    }
}

impl std::error::Error for SizeError {}

/// `1536` → `1.5 KiB`.
fn human_bytes(b: u64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    #[expect(clippy::cast_precision_loss, reason = "a rounded figure for a message")]
    let mut x = b as f64;
    let mut unit = 0;
    while x >= 1024.0 && unit + 1 < UNITS.len() {
        x /= 1024.0;
        unit += 1;
    }
    if unit == 0 {
        format!("{b} B")
    } else {
        format!("{x:.1} {}", UNITS[unit])
    }
}

impl FrameSize {
    /// Checks both sides (not the memory: see [`FrameSize::check_memory`]).
    ///
    /// # Errors
    /// [`SizeError::Zero`] or [`SizeError::TooLong`].
    pub fn new(width: u32, height: u32) -> Result<FrameSize, SizeError> {
        if width == 0 || height == 0 {
            return Err(SizeError::Zero);
        }
        if width.max(height) > MAX_SIDE {
            return Err(SizeError::TooLong(width.max(height)));
        }
        Ok(FrameSize { width, height })
    }

    /// Parses `640x480` (also `640X480` and `640×480`).
    ///
    /// # Errors
    /// [`SizeError::Syntax`], then the errors of [`FrameSize::new`].
    pub fn parse(s: &str) -> Result<FrameSize, SizeError> {
        let syntax = || SizeError::Syntax(s.to_owned());
        let (w, h) = s.split_once(['x', 'X', '×']).ok_or_else(syntax)?;
        let side = |t: &str| {
            if t.is_empty() || !t.bytes().all(|b| b.is_ascii_digit()) {
                return Err(syntax());
            }
            // More digits than a u32 holds: certainly too long.
            t.parse::<u32>().or(Ok(u32::MAX))
        };
        FrameSize::new(side(w.trim())?, side(h.trim())?)
    }

    /// Number of pixels.
    pub fn pixels(self) -> u64 {
        u64::from(self.width) * u64::from(self.height)
    }

    /// Estimated bytes for a frame of this size with `supersample`² samples per pixel.
    pub fn bytes_needed(self, supersample: u32) -> u64 {
        let s = u64::from(supersample.max(1));
        self.pixels()
            .saturating_mul(s * s)
            .saturating_mul(BYTES_PER_SAMPLE)
            .saturating_add(self.pixels().saturating_mul(BYTES_PER_PIXEL))
    }

    /// Refuses the size if its buffers exceed `budget` bytes.
    ///
    /// # Errors
    /// [`SizeError::TooBig`].
    pub fn check_memory(self, supersample: u32, budget: u64) -> Result<(), SizeError> {
        let needed = self.bytes_needed(supersample);
        if needed > budget {
            Err(SizeError::TooBig { needed, budget })
        } else {
            Ok(())
        }
    }
}

impl fmt::Display for FrameSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}

/// Memory the system reports as available, or [`FALLBACK_BUDGET`].
pub fn memory_budget() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| {
            let line = t.lines().find(|l| l.starts_with("MemAvailable:"))?;
            let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
            Some(kib.saturating_mul(1024))
        })
        .unwrap_or(FALLBACK_BUDGET)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn parses_the_usual_spellings() {
        for s in ["640x480", "640X480", "640×480", " 640 x 480 "] {
            let f = FrameSize::parse(s.trim()).expect("valid size");
            assert_eq!((f.width, f.height), (640, 480), "{s}");
        }
    }

    #[test]
    fn refuses_bad_sizes() {
        assert_eq!(
            FrameSize::parse("0x480"),
            Err(SizeError::Zero),
            "zero width"
        );
        assert_eq!(
            FrameSize::parse("640x0"),
            Err(SizeError::Zero),
            "zero height"
        );
        assert!(
            matches!(FrameSize::parse("640"), Err(SizeError::Syntax(_))),
            "no x"
        );
        assert!(
            matches!(FrameSize::parse("-1x5"), Err(SizeError::Syntax(_))),
            "sign"
        );
        assert!(
            matches!(FrameSize::parse("1.5x5"), Err(SizeError::Syntax(_))),
            "fraction"
        );
        assert_eq!(
            FrameSize::parse("99999999999x2"),
            Err(SizeError::TooLong(u32::MAX)),
            "overflow"
        );
        assert_eq!(
            FrameSize::parse("16385x1"),
            Err(SizeError::TooLong(16_385)),
            "side limit"
        );
    }

    #[test]
    fn memory_estimate_is_the_documented_formula() {
        let f = FrameSize::new(640, 480).expect("valid");
        assert_eq!(f.bytes_needed(1), 640 * 480 * (32 + 8), "1 sample");
        assert_eq!(f.bytes_needed(2), 640 * 480 * (4 * 32 + 8), "4 samples");
        let big = FrameSize::new(MAX_SIDE, MAX_SIDE).expect("valid");
        assert!(big.check_memory(1, 8 << 30).is_err(), "16384² needs 10 GiB");
        assert!(f.check_memory(1, 24 << 30).is_ok(), "640×480 fits");
        assert!(
            f.check_memory(u32::MAX, u64::MAX - 1).is_err(),
            "saturates instead of wrapping"
        );
    }

    #[test]
    fn human_bytes_rounds() {
        assert_eq!(human_bytes(512), "512 B", "bytes");
        assert_eq!(human_bytes(1536), "1.5 KiB", "KiB");
        assert_eq!(human_bytes(160 << 30), "160.0 GiB", "GiB");
    }

    proptest! {
        #[test]
        fn parse_roundtrips_display(w in 1u32..=MAX_SIDE, h in 1u32..=MAX_SIDE) {
            let f = FrameSize::new(w, h).expect("in range");
            prop_assert_eq!(FrameSize::parse(&f.to_string()), Ok(f));
        }

        #[test]
        fn parse_never_panics(s in ".{0,20}") {
            let _ = FrameSize::parse(&s);
        }
    }
}
