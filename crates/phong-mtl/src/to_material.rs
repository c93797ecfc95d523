//! `MtlMaterial` → `phong_lighting::Material`.

use glam::{Mat3, Vec3};
use phong_lighting::{Illum, Material};

use crate::{ColorSpec, Diagnostic, MtlDefaults, MtlMaterial, Severity};

/// CIE 1931 XYZ → linear sRGB (D65 white), IEC 61966-2-1 as given by
/// B. Lindbloom, "RGB/XYZ Matrices" (columns of the matrix).
const XYZ_TO_LINEAR_SRGB: Mat3 = Mat3::from_cols(
    Vec3::new(3.240_454_2, -0.969_266, 0.055_643_4),
    Vec3::new(-1.537_138_5, 1.876_010_8, -0.204_025_9),
    Vec3::new(-0.498_531_4, 0.041_556, 1.057_225_2),
);

/// Converts CIE XYZ to linear sRGB (D65), clamping negative (out of gamut)
/// channels to 0.
///
/// ```text
/// ⎡R⎤   ⎡ 3.2404542 −1.5371385 −0.4985314⎤ ⎡X⎤
/// ⎢G⎥ = ⎢−0.9692660  1.8760108  0.0415560⎥ ⎢Y⎥ ,  then max(0, ·) per channel
/// ⎣B⎦   ⎣ 0.0556434 −0.2040259  1.0572252⎦ ⎣Z⎦
/// ```
///
/// Error bound (tested against the f64 product for inputs in [0, 1]): per
/// channel `|rgb_f32 − rgb_f64| ≤ 4·ε·Σⱼ|mᵢⱼ·xⱼ|` with ε = `f32::EPSILON`
/// (rounding of three products and two sums, and of the f32 matrix). The
/// matrix itself is given to 7 significant digits, as published.
pub fn xyz_to_linear_srgb(xyz: Vec3) -> Vec3 {
    (XYZ_TO_LINEAR_SRGB * xyz).max(Vec3::ZERO)
}

impl MtlMaterial {
    /// The material for the local Phong model with this crate's defaults
    /// ([`MtlDefaults::Grey`]), and warnings about what it leaves out: the same as
    /// [`to_material_with`](Self::to_material_with)`(MtlDefaults::Grey)`.
    ///
    /// ```
    /// use phong_lighting::Illum;
    /// use phong_mtl::{parse_mtl, Strictness};
    ///
    /// let lib = parse_mtl(b"newmtl m\nKd 1 0 0\nillum 3\n", "m.mtl", Strictness::Strict)?;
    /// let (material, warnings) = lib.materials[0].to_material();
    /// assert_eq!(material.kd, glam::Vec3::X);
    /// assert_eq!(material.illum, Illum::Specular);
    /// assert_eq!(warnings.len(), 1);
    /// # Ok::<(), phong_mtl::MtlErrors>(())
    /// ```
    pub fn to_material(&self) -> (Material, Vec<Diagnostic>) {
        self.to_material_with(MtlDefaults::Grey)
    }

    /// The material for the local Phong model, read with the policy `defaults`, and
    /// warnings about what it leaves out.
    ///
    /// ```text
    /// ka ← Ka   kd ← Kd   ks ← Ks   ke ← Ke   shininess ← Ns
    /// illum 0 → Illum::Color     I = kd (no lighting)
    /// illum 1 → Illum::Diffuse   I = ke + ka·Ia + Σ Il·kd·max(0, L·N)
    /// illum 2 → Illum::Specular  I = ke + ka·Ia + Σ Il·(kd·max(0,L·N) + ks·max(0,R·V)ⁿ)
    /// illum 3–10 → Illum::Specular, with a warning (ray tracing, which a
    ///              local model cannot do; their local part is model 2)
    /// ```
    ///
    /// A statement that is absent takes the value of `defaults`
    /// ([`MtlDefaults::material`]: for [`MtlDefaults::Grey`] that of
    /// [`Material::default`], ka 0.2, kd 0.8, ks 0, ke 0, Ns 1, illum 2; for
    /// [`MtlDefaults::SceneFormat`] 0 colours, Ns 1, illum 2, and `Ke` is
    /// ignored). A colour in the `xyz` form is converted with
    /// [`xyz_to_linear_srgb`] (`Grey`) or not read (`SceneFormat`: 0), with a
    /// warning; a `spectral` colour cannot be read here and takes the missing
    /// value (warning). Warnings are also given for
    /// what the Phong model does not draw: texture maps, dissolve `d` < 1,
    /// `Tr` strictly between 0 and 1, and a `Tf` other than 1 1 1. RGB values
    /// are copied exactly; the parser has already rejected NaN and infinity
    /// and (in lenient mode) clamped negatives, so the result is finite.
    ///
    /// Source: Wavefront *MTL material format*, "Illumination models".
    ///
    /// ```
    /// use phong_mtl::{MtlDefaults, parse_mtl, Strictness};
    ///
    /// let lib = parse_mtl(b"newmtl m\nKd xyz 0.5\n", "m.mtl", Strictness::Strict)?;
    /// let (grey, warnings) = lib.materials[0].to_material_with(MtlDefaults::Grey);
    /// assert!(grey.kd.x > 0.5 && warnings[0].message.contains("converted"));
    /// let (scene, warnings) = lib.materials[0].to_material_with(MtlDefaults::SceneFormat);
    /// assert_eq!(scene.kd, glam::Vec3::ZERO);
    /// assert!(warnings[0].message.contains("not read"));
    /// # Ok::<(), phong_mtl::MtlErrors>(())
    /// ```
    pub fn to_material_with(&self, defaults: MtlDefaults) -> (Material, Vec<Diagnostic>) {
        let d = defaults.material();
        let mut warnings = Vec::new();
        let mut warn = |stmt: &str, msg: String| {
            warnings.push(Diagnostic::new(
                &self.file,
                self.line,
                0,
                stmt,
                format!("material \"{}\": {msg}", self.name),
                Severity::Warning,
            ));
        };
        let mut color = |spec: &Option<ColorSpec>, default: Vec3, stmt: &str| match spec {
            None => default,
            Some(ColorSpec::Rgb(v)) => *v,
            Some(ColorSpec::Xyz(v)) if defaults == MtlDefaults::SceneFormat => {
                warn(
                    stmt,
                    format!(
                        "CIE XYZ {} {} {} is not read by the scene format (nor by the llvmpipe \
                         harness); using {} {} {}",
                        v.x, v.y, v.z, default.x, default.y, default.z
                    ),
                );
                default
            }
            Some(ColorSpec::Xyz(v)) => {
                let rgb = xyz_to_linear_srgb(*v);
                warn(
                    stmt,
                    format!(
                        "CIE XYZ {} {} {} converted to linear sRGB (D65) {} {} {}",
                        v.x, v.y, v.z, rgb.x, rgb.y, rgb.z
                    ),
                );
                rgb
            }
            Some(ColorSpec::Spectral { file, .. }) => {
                warn(
                    stmt,
                    format!(
                        "spectral curve \"{file}\" is not read by a local RGB model; \
                         using the default {} {} {}",
                        default.x, default.y, default.z
                    ),
                );
                default
            }
        };
        let ka = color(&self.ka, d.ka, "Ka");
        let kd = color(&self.kd, d.kd, "Kd");
        let ks = color(&self.ks, d.ks, "Ks");
        let ke = match defaults {
            // The scene format has no emission.
            MtlDefaults::SceneFormat => d.ke,
            _ => color(&self.ke, d.ke, "Ke"),
        };
        let tf_is_one = match &self.tf {
            None => true,
            Some(ColorSpec::Rgb(v) | ColorSpec::Xyz(v)) => *v == Vec3::ONE,
            Some(ColorSpec::Spectral { .. }) => false,
        };
        let illum = match self.illum {
            None => d.illum,
            Some(n) => {
                let (illum, fallback) = Illum::from_mtl(n);
                if fallback {
                    warn(
                        "illum",
                        format!(
                            "illum {n} needs ray tracing ({}), which a local model cannot do; \
                             using illum 2",
                            illum_meaning(n)
                        ),
                    );
                }
                illum
            }
        };
        if !tf_is_one {
            warn(
                "Tf",
                "transmission filter is not modelled (surfaces are opaque)".to_owned(),
            );
        }
        if let Some(dis) = self.d
            && dis.factor < 1.0
        {
            warn(
                "d",
                format!("dissolve {} is not modelled; drawn opaque", dis.factor),
            );
        }
        if let Some(tr) = self.tr
            && tr > 0.0
            && tr < 1.0
        {
            warn(
                "Tr",
                format!("transparency {tr} is not modelled; drawn opaque"),
            );
        }
        if !self.maps.is_empty() {
            let names: Vec<&str> = self.maps.iter().map(|m| m.file.as_str()).collect();
            warn(
                "map",
                format!("texture maps are not applied: {}", names.join(", ")),
            );
        }
        let material = Material {
            ka,
            kd,
            ks,
            ke,
            shininess: match defaults {
                MtlDefaults::SceneFormat => self.ns.unwrap_or(d.shininess).max(0.0),
                _ => self.ns.unwrap_or(d.shininess),
            },
            illum,
        };
        (material, warnings)
    }
}

/// What the MTL spec's illumination models 3–10 add.
fn illum_meaning(n: u32) -> &'static str {
    match n {
        3 => "reflection",
        4 => "glass: transparency and reflection",
        5 => "Fresnel reflection",
        6 => "refraction",
        7 => "Fresnel refraction",
        8 => "reflection without ray tracing",
        9 => "glass without ray tracing",
        10 => "shadows cast onto invisible surfaces",
        _ => "not an MTL model",
    }
}
