//! `Material` and the built-in OpenGL materials table.

/// Defines `Material`, `BuiltinMaterial`, `builtin_materials` for one float type.
macro_rules! material_items {
    ($t:ident, $V:ident, $path:literal) => {
        /// The reflectances of a surface: what the lighting equation needs.
        ///
        /// ```text
        /// I = ke + ka·Ia + Σᵢ Ilᵢ · ( kd·max(0, Lᵢ·N) + ks·max(0, Rᵢ·V)ⁿ )     n = shininess
        /// ```
        ///
        /// Reflectances are linear RGB, each channel in [0, 1] for a physical
        /// material (other finite values are accepted and never give NaN). The
        /// fields and their MTL statements: `ka` `Ka`, `kd` `Kd`, `ks` `Ks`,
        /// `ke` `Ke`, `shininess` `Ns`, `illum` `illum`.
        ///
        /// `Default` is the scene format's default grey: `ka` 0.2, `kd` 0.8,
        /// `ks` 0, `ke` 0, `shininess` 1, `illum` [`Illum::Specular`](crate::Illum)
        /// (with `ks` = 0 no specular work is done).
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        pub struct Material {
            /// Ambient reflectance (MTL `Ka`); default 0.2 in each channel.
            pub ka: $V,
            /// Diffuse reflectance, "the colour of the object" (MTL `Kd`); default 0.8.
            pub kd: $V,
            /// Specular reflectance (MTL `Ks`); default 0.
            pub ks: $V,
            /// Emission, added unlit (MTL `Ke`, OpenGL `GL_EMISSION`); default 0.
            /// Not added for [`Illum::Color`](crate::Illum).
            pub ke: $V,
            /// The Phong exponent n ≥ 0 (MTL `Ns`, OpenGL `GL_SHININESS`); default 1.
            /// Negative values are treated as 0.
            pub shininess: $t,
            /// Which terms are evaluated (MTL `illum`); default [`Illum::Specular`](crate::Illum).
            pub illum: crate::Illum,
        }

        impl Material {
            /// The scene format's default grey (the value of `Default`), usable in `const`.
            pub const DEFAULT: Self = Self {
                ka: $V::splat(0.2),
                kd: $V::splat(0.8),
                ks: $V::ZERO,
                ke: $V::ZERO,
                shininess: 1.0,
                illum: crate::Illum::Specular,
            };

            /// The built-in material called `name`: one of [`builtin_materials`],
            /// compared case-insensitively with `-`, `_` and space alike
            /// (`"polished bronze"`, `"Polished-Bronze"`, `"POLISHED_BRONZE"`).
            /// Leading, trailing or doubled separators do not match; use
            /// [`closest_material_names`](crate::closest_material_names) for
            /// suggestions.
            ///
            /// The material has `ka`, `kd`, `ks` from the table, `ke` 0,
            /// `shininess` = the table's `shininess_gl` (`GL_SHININESS`, the Phong
            /// exponent) and `illum` [`Illum::Specular`](crate::Illum).
            ///
            #[doc = concat!("```\nuse ", $path, "::Material;\n")]
            #[doc = "let brass = Material::named(\"Brass\").unwrap_or_default();"]
            #[doc = "assert_eq!(brass.shininess, 27.89743616);"]
            #[doc = "assert!(Material::named(\"unobtainium\").is_none());\n```"]
            #[inline]
            #[must_use]
            pub fn named(name: &str) -> Option<Self> {
                crate::names::find(name).map(|index| BUILTIN[index].material)
            }
        }

        impl Default for Material {
            #[inline]
            fn default() -> Self {
                Self::DEFAULT
            }
        }

        /// One row of the OpenGL materials table.
        ///
        /// Sources: the OpenGL Programming Guide example `teapots.c` (Silicon
        /// Graphics, 1994; 24 materials, `GL_SHININESS` = fraction × 128) and
        /// "Table 7: Parameters for Common Materials" of the SIGGRAPH course
        /// notes *Advanced Graphics Programming Techniques Using OpenGL*
        /// (SIGGRAPH 1997–2000; 5 more). The lecture's table shows 12 of them.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct BuiltinMaterial {
            /// Lower-case name with spaces, as in the table (`"polished bronze"`).
            pub name: &'static str,
            /// `ka`, `kd`, `ks` = the `GL_AMBIENT`, `GL_DIFFUSE`, `GL_SPECULAR` RGB rows;
            /// `shininess` = `GL_SHININESS`; `ke` 0; `illum` 2.
            pub material: Material,
            /// The fourth (alpha) row of the `GL_AMBIENT`, `GL_DIFFUSE` and `GL_SPECULAR`
            /// columns; the table has one value per material, repeated here. Kept as
            /// data: it is not transparency for a local model and is never blended with.
            pub alpha: [$t; 3],
        }

        const BUILTIN: [BuiltinMaterial; crate::table::ROWS] = {
            let mut out = [BuiltinMaterial {
                name: "",
                material: Material::DEFAULT,
                alpha: [1.0; 3],
            }; crate::table::ROWS];
            let mut i = 0;
            while i < crate::table::ROWS {
                let row = &crate::table::RAW[i];
                out[i] = BuiltinMaterial {
                    name: row.name,
                    material: Material {
                        ka: $V::new(
                            row.ambient[0] as $t,
                            row.ambient[1] as $t,
                            row.ambient[2] as $t,
                        ),
                        kd: $V::new(
                            row.diffuse[0] as $t,
                            row.diffuse[1] as $t,
                            row.diffuse[2] as $t,
                        ),
                        ks: $V::new(
                            row.specular[0] as $t,
                            row.specular[1] as $t,
                            row.specular[2] as $t,
                        ),
                        ke: $V::ZERO,
                        shininess: row.shininess_gl as $t,
                        illum: crate::Illum::Specular,
                    },
                    alpha: [row.alpha as $t; 3],
                };
                i += 1;
            }
            out
        };

        static BUILTIN_TABLE: [BuiltinMaterial; crate::table::ROWS] = BUILTIN;

        /// All built-in materials, in table order (the 24 of `teapots.c` grouped
        /// as gems, metals, plastics and rubbers, with the five SIGGRAPH-only
        /// metals next to their plain versions).
        ///
        #[doc = concat!("```\nuse ", $path, "::builtin_materials;\n")]
        #[doc = "let table = builtin_materials();"]
        #[doc = "assert_eq!(table.len(), 29);"]
        #[doc = "assert_eq!(table[0].name, \"emerald\");\n```"]
        #[inline]
        #[must_use]
        pub fn builtin_materials() -> &'static [BuiltinMaterial] {
            &BUILTIN_TABLE
        }
    };
}

pub(crate) use material_items;
