//! The data of one `newmtl` block, as written in the file.

use glam::Vec3;

/// A colour statement (`Ka`, `Kd`, `Ks`, `Ke`, `Tf`) in one of the three
/// forms of the MTL spec.
///
/// ```text
/// Kd r [g b]                 g = b = r when only r is given
/// Kd spectral file.rfl [f]   f (factor) defaults to 1.0
/// Kd xyz x [y z]             y = z = x when only x is given (CIE XYZ)
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum ColorSpec {
    /// Linear RGB reflectance.
    Rgb(Vec3),
    /// A spectral curve in an `.rfl` file, scaled by `factor`.
    Spectral {
        /// The `.rfl` file name as written.
        file: String,
        /// Multiplier of the curve (default 1.0).
        factor: f32,
    },
    /// CIE 1931 XYZ tristimulus values.
    Xyz(Vec3),
}

/// The `d` statement: dissolve (opacity), 1 = opaque.
///
/// ```text
/// d [-halo] factor
/// ```
///
/// With `-halo` the dissolve depends on the viewing angle
/// (`d = 1 − (1 − factor)·|N·V|`, MTL spec).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dissolve {
    /// The factor in [0, 1].
    pub factor: f32,
    /// Whether `-halo` was given.
    pub halo: bool,
}

/// Which texture statement a [`TextureMap`] came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapKind {
    /// `map_Ka`.
    Ambient,
    /// `map_Kd`.
    Diffuse,
    /// `map_Ks`.
    Specular,
    /// `map_Ke` (not in the original spec, written by many exporters).
    Emissive,
    /// `map_Ns`.
    Shininess,
    /// `map_d`.
    Dissolve,
    /// `bump` (also `map_bump`, `map_Bump`).
    Bump,
    /// `disp`.
    Displacement,
    /// `decal`.
    Decal,
    /// `refl` (reflection map; several for a cube map).
    Reflection,
}

/// `-type` of a reflection map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReflectionType {
    /// `sphere`.
    Sphere,
    /// `cube_top`.
    CubeTop,
    /// `cube_bottom`.
    CubeBottom,
    /// `cube_front`.
    CubeFront,
    /// `cube_back`.
    CubeBack,
    /// `cube_left`.
    CubeLeft,
    /// `cube_right`.
    CubeRight,
}

/// `-imfchan` of a scalar texture: which channel of the image is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Channel {
    /// `r`.
    Red,
    /// `g`.
    Green,
    /// `b`.
    Blue,
    /// `m` (matte).
    Matte,
    /// `l` (luminance).
    Luminance,
    /// `z` (z-depth).
    Depth,
}

/// The options of a texture statement, each `None` when not given (the MTL
/// spec's default then applies; it is noted on each field).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TextureOptions {
    /// `-blendu on|off` (default on).
    pub blend_u: Option<bool>,
    /// `-blendv on|off` (default on).
    pub blend_v: Option<bool>,
    /// `-bm mult`, bump multiplier (default 1).
    pub bump_multiplier: Option<f32>,
    /// `-boost value` (default 0).
    pub boost: Option<f32>,
    /// `-cc on|off`, colour correction (default off).
    pub color_correction: Option<bool>,
    /// `-clamp on|off` (default off).
    pub clamp: Option<bool>,
    /// `-imfchan r|g|b|m|l|z`.
    pub channel: Option<Channel>,
    /// `-mm base gain` (default 0 1).
    pub range: Option<[f32; 2]>,
    /// `-o u [v [w]]` (default 0 0 0; missing v, w are 0).
    pub offset: Option<Vec3>,
    /// `-s u [v [w]]` (default 1 1 1; missing v, w are 1).
    pub scale: Option<Vec3>,
    /// `-t u [v [w]]`, turbulence (default 0 0 0; missing v, w are 0).
    pub turbulence: Option<Vec3>,
    /// `-texres value`.
    pub resolution: Option<u32>,
    /// `-type` (reflection maps only).
    pub reflection_type: Option<ReflectionType>,
    /// Options this parser does not know (for example `-colorspace sRGB`),
    /// each with the values that followed it, as written. They were
    /// reported as warnings.
    pub unknown: Vec<String>,
}

/// A texture statement: its kind, options and file name.
#[derive(Debug, Clone, PartialEq)]
pub struct TextureMap {
    /// The statement it came from.
    pub kind: MapKind,
    /// The file name as written (it may contain blanks).
    pub file: String,
    /// The options, parsed.
    pub options: TextureOptions,
    /// 1-based line of the statement.
    pub line: u32,
}

/// A statement this parser does not know, kept as written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownStatement {
    /// The keyword.
    pub keyword: String,
    /// The rest of the line, trimmed.
    pub value: String,
    /// 1-based line.
    pub line: u32,
}

/// One material of an `.mtl` file (a `newmtl` block), with every statement
/// the MTL spec defines kept as data.
///
/// Fields are named after the MTL keywords. `None` means the statement was
/// absent (or could not be read). When a statement appears twice in one
/// block the later value is kept, with a warning.
///
/// Source: Wavefront, *MTL material format* (Lightwave/Alias Wavefront
/// "Advanced Visualizer" manual, appendix B1), as reproduced by P. Bourke.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MtlMaterial {
    /// The `newmtl` name (trimmed; lossily converted if not UTF-8).
    pub name: String,
    /// The file name given to the parser (used in diagnostics).
    pub file: String,
    /// 1-based line of the `newmtl` statement.
    pub line: u32,
    /// `Ka`: ambient reflectance.
    pub ka: Option<ColorSpec>,
    /// `Kd`: diffuse reflectance.
    pub kd: Option<ColorSpec>,
    /// `Ks`: specular reflectance.
    pub ks: Option<ColorSpec>,
    /// `Ke`: emission (not in the original spec; written by Blender and others).
    pub ke: Option<ColorSpec>,
    /// `Tf`: transmission filter (also read from the non-standard `Kt`).
    pub tf: Option<ColorSpec>,
    /// `Ns`: specular exponent, ≥ 0.
    pub ns: Option<f32>,
    /// `Ni`: optical density (index of refraction), 0.001–10.
    pub ni: Option<f32>,
    /// `d`: dissolve.
    pub d: Option<Dissolve>,
    /// `Tr`: transparency as written. Exporters disagree on its meaning
    /// (`1 − d` for most, `d` for `MeshLab`), so it is kept and not interpreted.
    pub tr: Option<f32>,
    /// `illum`: illumination model, 0–10.
    pub illum: Option<u32>,
    /// `sharpness`: reflection sharpness, 0–1000.
    pub sharpness: Option<f32>,
    /// `map_aat on|off`: texture anti-aliasing.
    pub map_aat: Option<bool>,
    /// Texture statements in file order (`map_*`, `bump`, `disp`, `decal`, `refl`).
    pub maps: Vec<TextureMap>,
    /// Statements this parser does not know, in file order (each was a warning).
    pub unknown: Vec<UnknownStatement>,
}

impl MtlMaterial {
    /// The last texture of the given kind, if any (the later statement
    /// wins, as for every other statement).
    pub fn map(&self, kind: MapKind) -> Option<&TextureMap> {
        self.maps.iter().rev().find(|m| m.kind == kind)
    }
}
