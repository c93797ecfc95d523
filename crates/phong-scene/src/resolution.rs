//! The `resolution` key.

use std::fmt;

/// Longest side a scene may ask for, in pixels: the renderer's limit
/// ([`phong_raster::MAX_DIMENSION`], set by its fixed-point range).
pub const MAX_SIDE: u32 = phong_raster::MAX_DIMENSION;

/// The `resolution` key, checked: both sides ≥ 1 and ≤ [`MAX_SIDE`].
///
/// Whether a frame this size fits in memory is the caller's question: the `phong`
/// command checks it against the memory available before it renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Resolution {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Resolution {
    /// Checks both sides.
    ///
    /// # Errors
    /// A side that is zero or longer than [`MAX_SIDE`]; the message says which.
    pub fn new(width: u32, height: u32) -> Result<Resolution, String> {
        if width == 0 || height == 0 {
            return Err("width and height must be at least 1 pixel".to_owned());
        }
        let longest = width.max(height);
        if longest > MAX_SIDE {
            return Err(format!(
                "a side of {longest} pixels is more than the {MAX_SIDE} allowed"
            ));
        }
        Ok(Resolution { width, height })
    }
}

impl fmt::Display for Resolution {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}
