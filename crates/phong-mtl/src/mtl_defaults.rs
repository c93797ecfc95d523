//! [`MtlDefaults`]: what a material takes where its `.mtl` block says nothing.

use glam::Vec3;
use phong_lighting::{Illum, Material};

/// How an [`MtlMaterial`](crate::MtlMaterial) becomes a [`Material`] where the MTL
/// block is silent or says what the local Phong model cannot read: the one policy
/// used by [`MtlMaterial::to_material_with`](crate::MtlMaterial::to_material_with),
/// [`parse_obj`](crate::parse_obj) and [`load_obj`](crate::load_obj) (through
/// [`ObjOptions::mtl_defaults`](crate::ObjOptions::mtl_defaults)).
///
/// | | [`Grey`](MtlDefaults::Grey) (default) | [`SceneFormat`](MtlDefaults::SceneFormat) |
/// |---|---|---|
/// | missing `Ka` / `Kd` / `Ks` | 0.2 / 0.8 / 0 ([`Material::DEFAULT`]) | 0 / 0 / 0 |
/// | missing `Ns` / `illum` | 1 / 2 | 1 / 2 |
/// | `Ke` | kept (missing: 0) | ignored (the format has no emission) |
/// | `xyz` colour | converted to linear sRGB ([`xyz_to_linear_srgb`](crate::xyz_to_linear_srgb)), warning | 0, warning |
/// | `spectral` colour | the missing value, warning | 0, warning |
/// | `Ns` < 0 (only built by hand: the parser refuses or clamps it) | kept | 0 |
///
/// Both give the same warnings for what the Phong model does not draw (`illum` 3–10,
/// texture maps, `d` < 1, `Tr`, `Tf`).
///
/// ```
/// use phong_mtl::{MtlDefaults, Strictness, parse_mtl};
///
/// let lib = parse_mtl(b"newmtl m\nKs 1 1 1\nKe 0.1 0 0\n", "m.mtl", Strictness::Lenient)?;
/// let (grey, _) = lib.materials[0].to_material_with(MtlDefaults::Grey);
/// let (scene, _) = lib.materials[0].to_material_with(MtlDefaults::SceneFormat);
/// assert_eq!((grey.kd, grey.ke), (glam::Vec3::splat(0.8), glam::Vec3::new(0.1, 0.0, 0.0)));
/// assert_eq!((scene.kd, scene.ke), (glam::Vec3::ZERO, glam::Vec3::ZERO));
/// assert_eq!(grey.ks, scene.ks);
/// # Ok::<(), phong_mtl::MtlErrors>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum MtlDefaults {
    /// This crate's reading, for any program: a missing statement takes the value of
    /// [`Material::DEFAULT`] (the grey ka 0.2, kd 0.8, ks 0, ke 0, Ns 1, illum 2), `Ke`
    /// is emission, an `xyz` colour is converted to linear sRGB.
    #[default]
    Grey,
    /// The reading of the project's JSON scene format (`docs/scene-format.md`), which the
    /// llvmpipe reference harness implements, so that both renderers see the same
    /// materials: a missing `Ka`, `Kd` or `Ks` is 0, a missing `Ns` 1, a missing `illum`
    /// 2; `Ke` is ignored; an `xyz` or `spectral` colour is not read (0, with a warning).
    SceneFormat,
}

impl MtlDefaults {
    /// The material of a `newmtl` block with no other statement.
    ///
    /// ```
    /// use phong_mtl::MtlDefaults;
    ///
    /// assert_eq!(MtlDefaults::Grey.material(), phong_lighting::Material::DEFAULT);
    /// assert_eq!(MtlDefaults::SceneFormat.material().kd, glam::Vec3::ZERO);
    /// ```
    pub fn material(self) -> Material {
        match self {
            MtlDefaults::Grey => Material::DEFAULT,
            MtlDefaults::SceneFormat => Material {
                ka: Vec3::ZERO,
                kd: Vec3::ZERO,
                ks: Vec3::ZERO,
                ke: Vec3::ZERO,
                shininess: 1.0,
                illum: Illum::Specular,
            },
        }
    }
}
