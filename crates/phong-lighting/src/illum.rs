//! The MTL illumination models a local model can evaluate.

/// Which terms of the lighting equation a material uses: the MTL `illum`
/// statement, restricted to the models a local model can evaluate.
///
/// ```text
/// illum 0  Color     I = kd                                   (no lighting)
/// illum 1  Diffuse   I = ke + ka·Ia + Σ Il·kd·max(0, L·N)
/// illum 2  Specular  I = ke + ka·Ia + Σ Il·(kd·max(0, L·N) + ks·max(0, R·V)ⁿ)
/// ```
///
/// Source: Wavefront *MTL material format* (Alias|Wavefront, Advanced
/// Visualizer manual, Appendix B1), "Illumination models". Models 3 to 10 add
/// ray-traced reflection, refraction, transparency and shadows, which a local
/// model cannot do; see [`Illum::from_mtl`] for how they fall back.
///
/// `Default` is [`Illum::Specular`], the most complete local model and the
/// model of the scene format's default material.
///
/// `#[non_exhaustive]`: a local part of another MTL model may be added, so a
/// `match` outside this crate needs a wildcard arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum Illum {
    /// `illum 0`: "colour on, ambient off": the colour `kd`, no lighting and no emission.
    Color,
    /// `illum 1`: ambient and Lambertian diffuse (plus emission `ke`).
    Diffuse,
    /// `illum 2`: ambient, diffuse and specular (plus emission `ke`).
    #[default]
    Specular,
}

impl Illum {
    /// Maps an MTL `illum` number to the model used here, and tells whether that
    /// was a fallback.
    ///
    /// ```text
    /// 0 → (Color, false)   1 → (Diffuse, false)   2 → (Specular, false)
    /// 3..=10 → (Specular, true)   ray-traced models: their local part is model 2
    /// 11.. → (Specular, true)      not in the MTL spec; the MTL parser reports the range error
    /// ```
    ///
    /// ```
    /// use phong_lighting::Illum;
    /// assert_eq!(Illum::from_mtl(1), (Illum::Diffuse, false));
    /// assert_eq!(Illum::from_mtl(4), (Illum::Specular, true));
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_mtl(illum: u32) -> (Self, bool) {
        match illum {
            0 => (Self::Color, false),
            1 => (Self::Diffuse, false),
            2 => (Self::Specular, false),
            _ => (Self::Specular, true),
        }
    }

    /// The MTL `illum` number of this model: 0, 1 or 2 (the inverse of
    /// [`Illum::from_mtl`] where that did not fall back).
    #[inline]
    #[must_use]
    pub const fn to_mtl(self) -> u32 {
        match self {
            Self::Color => 0,
            Self::Diffuse => 1,
            Self::Specular => 2,
        }
    }
}
