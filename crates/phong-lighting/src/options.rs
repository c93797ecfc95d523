//! How the specular term is evaluated.

/// Which cosine the specular term raises to the power n.
///
/// ```text
/// Reflection:  ks·Il·max(0, R·V)ⁿ,  R = 2(L·N)N − L        (Phong 1975)
/// HalfVector:  ks·Il·max(0, N·H)ⁿ,  H = (L + V)/‖L + V‖    (Blinn 1977)
/// ```
///
/// Both only where `L·N > 0`. `HalfVector` is what OpenGL's fixed-function
/// pipeline and the MTL spec use; for the same n its highlight is wider (near
/// the mirror direction the angle between N and H is about half the angle
/// between R and V, so `(N·H)^(4n) ≈ (R·V)^n`). Where L, V and N coincide
/// both give exactly `ks·Il`. `L = −V` has no half vector: that term is 0.
///
/// Sources: B. T. Phong, *CACM* 18(6), 1975; J. F. Blinn, "Models of Light
/// Reflection for Computer Synthesized Pictures", SIGGRAPH 1977.
/// `Default` is `Reflection`, the lecture's textbook form.
///
/// `#[non_exhaustive]`: another specular model may be added, so a `match`
/// outside this crate needs a wildcard arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum SpecularModel {
    /// Phong's `(R·V)ⁿ`.
    #[default]
    Reflection,
    /// Blinn's `(N·H)ⁿ`.
    HalfVector,
}

impl SpecularModel {
    /// Both models, the default first. The scene format's `specular` key and
    /// the command line's `--specular` take exactly these names.
    pub const ALL: [SpecularModel; 2] = [SpecularModel::Reflection, SpecularModel::HalfVector];

    /// The model's name in scene files and on the command line: `reflection`
    /// or `half-vector`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            SpecularModel::Reflection => "reflection",
            SpecularModel::HalfVector => "half-vector",
        }
    }

    /// The model named `name` (as [`SpecularModel::name`] gives it), exactly:
    /// no case folding.
    ///
    /// ```
    /// use phong_lighting::SpecularModel;
    /// assert_eq!(SpecularModel::from_name("half-vector"), Some(SpecularModel::HalfVector));
    /// assert_eq!(SpecularModel::from_name("Reflection"), None);
    /// ```
    #[must_use]
    pub fn from_name(name: &str) -> Option<SpecularModel> {
        SpecularModel::ALL.into_iter().find(|m| m.name() == name)
    }

    /// One line on the model, for help texts (`phong --help`).
    #[must_use]
    pub const fn summary(self) -> &'static str {
        match self {
            SpecularModel::Reflection => "The textbook (R·V)^n, R = 2(L·N)N − L",
            SpecularModel::HalfVector => "Blinn's (N·H)^n, H = normalize(L + V)",
        }
    }
}

/// The name, as [`SpecularModel::name`] gives it.
impl core::fmt::Display for SpecularModel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// How `xⁿ` (x the specular cosine in [0, 1]) is evaluated; see
/// `specular_power` for the exact definition and the measured error of each.
///
/// `Default` is `Powf`, the reference.
///
/// `#[non_exhaustive]`: another evaluation may be added, so a `match`
/// outside this crate needs a wildcard arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[non_exhaustive]
pub enum SpecularPower {
    /// The platform's `powf` (f64: `powf` on f64): within 1 ULP, the reference.
    #[default]
    Powf,
    /// Exponentiation by squaring where n is an integer in [0, 2³²), computed in
    /// f64 (both paths); `powf` otherwise.
    Integer,
    /// `exp2(n·log2 x)` with a short polynomial `log2` and `exp2`: no library call.
    Fast,
    /// Schlick's rational replacement `x / (n − n·x + x)` (1994): a different,
    /// lobe, absolute difference from `xⁿ` up to 0.2036 for n ≥ 1.
    Schlick,
}

/// Options of one shading call.
///
/// `Default`: `specular` [`SpecularModel::Reflection`], `power` [`SpecularPower::Powf`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ShadeOptions {
    /// `(R·V)ⁿ` or `(N·H)ⁿ`; default [`SpecularModel::Reflection`].
    pub specular: SpecularModel,
    /// How `xⁿ` is evaluated; default [`SpecularPower::Powf`].
    pub power: SpecularPower,
}

#[cfg(test)]
mod name_tests {
    use super::SpecularModel;
    use alloc::string::ToString;
    use alloc::vec::Vec;
    use proptest::prelude::*;

    #[test]
    fn names_are_the_scene_words_and_parse_back() {
        let names: Vec<&str> = SpecularModel::ALL.iter().map(|v| v.name()).collect();
        assert_eq!(
            names,
            ["reflection", "half-vector"],
            "the scene format's words, in its order"
        );
        for v in SpecularModel::ALL {
            assert_eq!(
                SpecularModel::from_name(v.name()),
                Some(v),
                "{v:?} parses back"
            );
            assert_eq!(v.to_string(), v.name(), "Display is the name");
            assert!(v.summary().len() > 10, "{v:?} has a line of help");
        }
        assert_eq!(
            SpecularModel::ALL[0],
            SpecularModel::default(),
            "the default first"
        );
    }

    proptest! {
        #[test]
        fn from_name_knows_exactly_the_names(word in "[a-zA-Z-]{0,12}") {
            let known = SpecularModel::ALL.iter().any(|v| v.name() == word);
            prop_assert_eq!(SpecularModel::from_name(&word).is_some(), known, "{}", word);
        }
    }
}
