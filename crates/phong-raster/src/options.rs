//! How a frame is rendered: shading technique, specular options, culling,
//! supersampling and threads.

use phong_lighting::{SpecularModel, SpecularPower};

use crate::adaptive::Budget;
use crate::simd::SimdPath;

/// Where the lighting equation is evaluated (the four techniques of the lecture).
///
/// ```text
/// Flat        I = clamp(shade(centroid, N̂_face))                    once per face
/// Gouraud     I = Σ λᵢ·clamp(shade(pᵢ, N̂ᵢ))                         once per vertex
/// Phong       I = clamp(shade(Σ λᵢpᵢ, normalize(Σ λᵢN̂ᵢ)))            once per pixel
/// PhongSlerp  I = clamp(shade(Σ λᵢpᵢ, barycentric_slerp(N̂ᵢ, λᵢ)))    once per pixel
/// Adaptive    per triangle, Flat, Gouraud or Phong: the cheapest whose
///             error bound against Phong is within the budget (Phong
///             for triangles under 32 pixels, without a bound)
/// ```
///
/// `λᵢ` are the perspective-correct barycentric weights of the pixel centre.
/// Sources: H. Gouraud, "Continuous shading of curved surfaces", IEEE Trans.
/// Computers C-20(6), 1971; B. T. Phong, "Illumination for computer generated
/// pictures", CACM 18(6), 1975.
///
/// `#[non_exhaustive]`: techniques will be added, so a `match` outside this
/// crate needs a wildcard arm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum Shading {
    /// One lighting evaluation per face, at the centroid, with the face
    /// normal; no vertex normals are computed.
    Flat,
    /// Lighting at the three vertices (vertex normals), colours clamped per
    /// vertex, then interpolated.
    Gouraud,
    /// Vertex normals interpolated linearly, renormalised, lighting per pixel.
    #[default]
    Phong,
    /// As [`Shading::Phong`] with spherical interpolation of the normals
    /// (`phong_math::barycentric_slerp`).
    PhongSlerp,
    /// Per triangle the cheapest of [`Shading::Flat`], [`Shading::Gouraud`]
    /// and [`Shading::Phong`] whose error against per-pixel Phong is
    /// provably within the [`Budget`] (in 8-bit steps) at every pixel; the
    /// bound is derived in the docs of `adaptive.rs` (`docs/adaptive-shading.md`).
    /// Its Phong pixels are bit for bit those of [`Shading::Phong`], its
    /// Gouraud pixels those of [`Shading::Gouraud`].
    Adaptive(Budget),
}

impl Shading {
    /// Every technique once, in the order the scene format lists them;
    /// `Adaptive` with [`Budget::DEFAULT`]. The scene format's `shading` key
    /// and the command line's `--shading` take exactly these names, so a new
    /// technique added here is known to both.
    pub const ALL: [Shading; 5] = [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::PhongSlerp,
        Shading::Adaptive(Budget::DEFAULT),
    ];

    /// The technique's name in scene files and on the command line:
    /// `flat`, `gouraud`, `phong`, `phong-slerp`, `adaptive` (whatever the budget).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Shading::Flat => "flat",
            Shading::Gouraud => "gouraud",
            Shading::Phong => "phong",
            Shading::PhongSlerp => "phong-slerp",
            Shading::Adaptive(_) => "adaptive",
        }
    }

    /// The technique named `name` (as [`Shading::name`] gives it), exactly:
    /// no case folding; `adaptive` with [`Budget::DEFAULT`].
    ///
    /// ```
    /// use phong_raster::{Budget, Shading};
    /// assert_eq!(Shading::from_name("phong-slerp"), Some(Shading::PhongSlerp));
    /// assert_eq!(Shading::from_name("adaptive"), Some(Shading::Adaptive(Budget::DEFAULT)));
    /// assert_eq!(Shading::from_name("Phong"), None);
    /// ```
    #[must_use]
    pub fn from_name(name: &str) -> Option<Shading> {
        Shading::ALL.into_iter().find(|s| s.name() == name)
    }

    /// One line on what the technique does, for help texts (`phong --help`).
    #[must_use]
    pub const fn summary(self) -> &'static str {
        match self {
            Shading::Flat => "Lighting once per face, at its centroid, with the face normal",
            Shading::Gouraud => "Lighting per vertex, colours interpolated (Gouraud 1971)",
            Shading::Phong => {
                "Normals interpolated linearly and renormalised, lighting per pixel (Phong 1973)"
            }
            Shading::PhongSlerp => "As phong, with spherical (SLERP) interpolation of the normals",
            Shading::Adaptive(_) => {
                "Per triangle the cheapest of flat, Gouraud and Phong whose error against \
                 per-pixel Phong is provably within the budget"
            }
        }
    }

    /// The budget of [`Shading::Adaptive`], `None` for the other techniques.
    #[must_use]
    pub const fn budget(self) -> Option<Budget> {
        match self {
            Shading::Adaptive(b) => Some(b),
            _ => None,
        }
    }

    /// Whether the lighting runs per pixel for some triangles (vertex
    /// normals needed, the per-pixel queue used).
    pub(crate) fn per_pixel(self) -> bool {
        matches!(
            self,
            Shading::Phong | Shading::PhongSlerp | Shading::Adaptive(_)
        )
    }
}

/// The name, as [`Shading::name`] gives it.
impl core::fmt::Display for Shading {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Options of one [`render`](crate::render) call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RenderOptions {
    /// Image width in pixels. Default 640.
    pub width: u32,
    /// Image height in pixels. Default 480.
    pub height: u32,
    /// Shading technique. Default [`Shading::Phong`].
    pub shading: Shading,
    /// Specular term. Default [`SpecularModel::Reflection`], `(R·V)^n`.
    pub specular: SpecularModel,
    /// Evaluation of `x^n`. Default [`SpecularPower::Powf`].
    pub power: SpecularPower,
    /// Discard triangles that are clockwise on screen (back faces of a
    /// counter-clockwise mesh). Default `false`, as OpenGL; back faces are then
    /// lit with the front normal (one-sided lighting).
    pub cull_backfaces: bool,
    /// Supersampling factor N: N×N samples per pixel on a regular grid,
    /// averaged in linear colour. Default 1 (off, as OpenGL without
    /// multisampling). Must be ≥ 1.
    pub supersample: u32,
    /// Worker threads: `None` (default) uses rayon's global pool (all cores),
    /// `Some(n)` a local pool of `n ≥ 1` threads. The image is bit-identical
    /// for every choice.
    pub threads: Option<usize>,
    /// Instruction set of the tile loop. Default [`SimdPath::Auto`], the
    /// widest this CPU has; every path gives the same image except
    /// [`SimdPath::Scalar`] (the per-pixel reference), whose specular
    /// powers use `powf` (see `phong_lighting::shade_lanes` for the bound).
    pub simd: SimdPath,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            shading: Shading::Phong,
            specular: SpecularModel::Reflection,
            power: SpecularPower::Powf,
            cull_backfaces: false,
            supersample: 1,
            threads: None,
            simd: SimdPath::Auto,
        }
    }
}

#[cfg(test)]
mod name_tests {
    use super::Shading;
    use proptest::prelude::*;

    #[test]
    fn names_are_the_scene_words_and_parse_back() {
        let names: Vec<&str> = Shading::ALL.iter().map(|v| v.name()).collect();
        assert_eq!(
            names,
            ["flat", "gouraud", "phong", "phong-slerp", "adaptive"],
            "the scene format's words, in its order"
        );
        for v in Shading::ALL {
            assert_eq!(Shading::from_name(v.name()), Some(v), "{v:?} parses back");
            assert_eq!(v.to_string(), v.name(), "Display is the name");
            assert!(v.summary().len() > 10, "{v:?} has a line of help");
        }
        assert_eq!(Shading::ALL[2], Shading::default(), "phong is the default");
    }

    proptest! {
        #[test]
        fn from_name_knows_exactly_the_names(word in "[a-zA-Z-]{0,12}") {
            let known = Shading::ALL.iter().any(|v| v.name() == word);
            prop_assert_eq!(Shading::from_name(&word).is_some(), known, "{}", word);
        }
    }
}
