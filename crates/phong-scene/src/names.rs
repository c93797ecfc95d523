//! The words of the `shading` and `specular` keys.

use phong_lighting::SpecularModel;
use phong_raster::{Budget, Shading};

/// The `shading` key (the `phong` command's `--shading` takes the same words).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Hash)]
pub enum ShadingName {
    /// Lighting once per face, at its centroid, with the face normal.
    Flat,
    /// Lighting per vertex, colours interpolated (Gouraud 1971).
    Gouraud,
    /// Normals interpolated linearly and renormalised, lighting per pixel (Phong 1973).
    #[default]
    Phong,
    /// As phong, with spherical (SLERP) interpolation of the normals.
    PhongSlerp,
    /// Per triangle the cheapest of flat, Gouraud and Phong within the
    /// budget (the `adaptive_budget` key, in 8-bit steps; absent:
    /// [`Budget::DEFAULT`]). The llvmpipe harness renders it as `phong`.
    Adaptive(Budget),
}

impl ShadingName {
    /// Every value, in the order the format lists them.
    /// `Adaptive` with the default budget.
    pub const ALL: [ShadingName; 5] = [
        Self::Flat,
        Self::Gouraud,
        Self::Phong,
        Self::PhongSlerp,
        Self::Adaptive(Budget::DEFAULT),
    ];

    /// The spelling in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Gouraud => "gouraud",
            Self::Phong => "phong",
            Self::PhongSlerp => "phong-slerp",
            Self::Adaptive(_) => "adaptive",
        }
    }

    /// The value spelled `word` in scene files, exactly (no case folding);
    /// `adaptive` with the default budget.
    pub fn from_word(word: &str) -> Option<ShadingName> {
        Self::ALL.into_iter().find(|s| s.as_str() == word)
    }

    /// The budget of `Adaptive`, `None` for the others.
    pub fn budget(self) -> Option<Budget> {
        match self {
            Self::Adaptive(b) => Some(b),
            _ => None,
        }
    }

    /// The renderer's technique.
    pub fn to_shading(self) -> Shading {
        match self {
            Self::Flat => Shading::Flat,
            Self::Gouraud => Shading::Gouraud,
            Self::Phong => Shading::Phong,
            Self::PhongSlerp => Shading::PhongSlerp,
            Self::Adaptive(b) => Shading::Adaptive(b),
        }
    }
}

/// The `specular` key (the `phong` command's `--specular` takes the same words).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Hash)]
pub enum SpecularName {
    /// The textbook (R·V)^n, R = 2(L·N)N − L.
    #[default]
    Reflection,
    /// Blinn's (N·H)^n, H = normalize(L + V).
    HalfVector,
}

impl SpecularName {
    /// Every value.
    pub const ALL: [SpecularName; 2] = [Self::Reflection, Self::HalfVector];

    /// The spelling in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Reflection => "reflection",
            Self::HalfVector => "half-vector",
        }
    }

    /// The value spelled `word` in scene files, exactly (no case folding).
    pub fn from_word(word: &str) -> Option<SpecularName> {
        Self::ALL.into_iter().find(|s| s.as_str() == word)
    }

    /// The renderer's specular model.
    pub fn to_model(self) -> SpecularModel {
        match self {
            Self::Reflection => SpecularModel::Reflection,
            Self::HalfVector => SpecularModel::HalfVector,
        }
    }
}
