//! Light sources.

/// Defines `Light` for one float type.
macro_rules! light_items {
    ($t:ident, $V:ident) => {
        /// A light source with RGB intensity `Il` (white = 1, 1, 1; linear RGB).
        ///
        /// ```text
        /// Point:        L = normalize(position − P)     (P the surface point)
        /// Directional:  L = normalize(to_light)         (the same for every point)
        /// ```
        ///
        /// No attenuation and no spot cone (the lecture has neither, OpenGL's
        /// defaults have neither). A point light at the surface point itself, or a
        /// zero `to_light`, has no direction and contributes nothing.
        ///
        /// `#[non_exhaustive]`: a light type may be added (a spot light, say),
        /// so a `match` outside this crate needs a wildcard arm.
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        #[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
        #[non_exhaustive]
        pub enum Light {
            /// A light at a position (OpenGL `GL_POSITION` with w = 1).
            Point {
                /// World-space position of the light.
                position: $V,
                /// RGB intensity `Il`.
                intensity: $V,
            },
            /// A light at infinity (OpenGL `GL_POSITION` with w = 0).
            Directional {
                /// Direction from the surface towards the light; need not be unit
                /// length (it is normalised on use, robustly at any finite scale).
                to_light: $V,
                /// RGB intensity `Il`.
                intensity: $V,
            },
        }

        impl Light {
            /// Whether every field of the light is finite (no NaN, no ±∞): what a
            /// renderer checks once per scene before it lights anything with it.
            #[inline]
            #[must_use]
            pub fn is_finite(&self) -> bool {
                match *self {
                    Self::Point {
                        position,
                        intensity,
                    } => position.is_finite() && intensity.is_finite(),
                    Self::Directional {
                        to_light,
                        intensity,
                    } => to_light.is_finite() && intensity.is_finite(),
                }
            }

            /// The RGB intensity `Il` of either kind of light.
            #[inline]
            #[must_use]
            pub const fn intensity(&self) -> $V {
                match *self {
                    Self::Point { intensity, .. } | Self::Directional { intensity, .. } => {
                        intensity
                    }
                }
            }
        }
    };
}

pub(crate) use light_items;
