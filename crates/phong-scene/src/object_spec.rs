//! An entry of the `objects` key: its mesh, material, transform, normals, their weighting
//! and the crease angle of its hard edges.

use std::path::PathBuf;

use glam::DVec3;
use phong_math::NormalWeighting;

/// One entry of `objects`.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    /// The key of this object in the file, `objects[2]`, for later messages.
    pub key: String,
    /// `mesh`.
    pub mesh: MeshSpec,
    /// `material`; `None`: the materials the OBJ names (default grey for the rest).
    pub material: Option<MaterialSpec>,
    /// `transform`; default identity.
    pub transform: TransformSpec,
    /// `normals`; default [`NormalsName::Computed`].
    pub normals: NormalsName,
    /// `weighting`: how computed normals (and the fallback of `file`) weight each face at
    /// a vertex, by [`NormalWeighting::name`]; default [`NormalWeighting::Uniform`].
    pub weighting: NormalWeighting,
    /// `crease_deg`: edges whose faces meet at more than this angle (degrees, in (0, 180])
    /// are hard, with `computed` normals only; `None` (the default): no splitting.
    pub crease_deg: Option<f64>,
}

/// The `mesh` key of an object.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshSpec {
    /// `{"path": "x.obj"}`.
    Obj {
        /// The path resolved against [`SceneFile::base_dir`](crate::SceneFile::base_dir).
        path: PathBuf,
        /// The path as written in the file.
        written: String,
    },
    /// `{"generator": "icosphere", "level": L}`: `20·4^L` triangles.
    Icosphere {
        /// Subdivision level, 0 = icosahedron.
        level: u32,
    },
    /// `{"generator": "uv-sphere", "rings": R, "segments": S}`: `2·S·(R−1)` triangles.
    UvSphere {
        /// Latitude bands between the poles, ≥ 2.
        rings: u32,
        /// Vertices per ring, ≥ 3.
        segments: u32,
    },
}

impl MeshSpec {
    /// A short name for messages and labels: the file stem, `icosphere 3`, `uv-sphere 16×32`.
    pub fn label(&self) -> String {
        match self {
            MeshSpec::Obj { path, .. } => path
                .file_stem()
                .map_or_else(|| "mesh".to_owned(), |s| s.to_string_lossy().into_owned()),
            MeshSpec::Icosphere { level } => format!("icosphere {level}"),
            MeshSpec::UvSphere { rings, segments } => format!("uv-sphere {rings}×{segments}"),
        }
    }
}

/// The `material` key of an object.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialSpec {
    /// A name from the built-in table, as written (matched case-insensitively, `-`, `_` and
    /// space alike, when the scene is built).
    Builtin(String),
    /// `{"mtl": file, "name": material}`.
    Mtl {
        /// The MTL path resolved against [`SceneFile::base_dir`](crate::SceneFile::base_dir).
        path: PathBuf,
        /// The path as written.
        written: String,
        /// The `newmtl` name.
        name: String,
    },
    /// `{"ka", "kd", "ks", "shininess"}`, all four required.
    Inline {
        /// Ambient reflectance.
        ka: DVec3,
        /// Diffuse reflectance.
        kd: DVec3,
        /// Specular reflectance.
        ks: DVec3,
        /// Phong exponent `n` ≥ 0.
        shininess: f64,
    },
}

/// The `transform` key: `p' = T + Rz·Ry·Rx·(s·p)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransformSpec {
    /// Uniform scale `s` > 0; default 1.
    pub scale: f64,
    /// Rotations in degrees about the fixed world x, then y, then z axis; default zero.
    pub rotate_deg: DVec3,
    /// Translation `T`; default zero.
    pub translate: DVec3,
}

impl Default for TransformSpec {
    fn default() -> Self {
        TransformSpec {
            scale: 1.0,
            rotate_deg: DVec3::ZERO,
            translate: DVec3::ZERO,
        }
    }
}

/// The `normals` key of an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum NormalsName {
    /// `computed`: normalised sum of the unit normals of the faces around each OBJ `v`.
    #[default]
    Computed,
    /// `file`: the OBJ's `vn` (computed where a corner has none); generators: exact.
    File,
}

impl NormalsName {
    /// The spelling in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Computed => "computed",
            Self::File => "file",
        }
    }
}

/// The range of `crease_deg`: (0, 180].
///
/// # Errors
/// A message for a value outside it (or not finite).
pub fn check_crease_deg(deg: f64) -> Result<f64, String> {
    if !deg.is_finite() || deg <= 0.0 {
        Err(format!("must be > 0, got {deg}"))
    } else if deg > 180.0 {
        Err(format!("must be at most 180, got {deg}"))
    } else {
        Ok(deg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crease_range_is_open_at_zero_closed_at_180() {
        assert_eq!(check_crease_deg(180.0), Ok(180.0), "180 included");
        assert_eq!(check_crease_deg(1e-9), Ok(1e-9), "tiny positive");
        assert_eq!(
            check_crease_deg(0.0),
            Err("must be > 0, got 0".into()),
            "zero"
        );
        assert_eq!(
            check_crease_deg(-5.0),
            Err("must be > 0, got -5".into()),
            "negative"
        );
        assert_eq!(
            check_crease_deg(180.5),
            Err("must be at most 180, got 180.5".into()),
            "above 180"
        );
        assert!(check_crease_deg(f64::NAN).is_err(), "NaN");
        assert!(check_crease_deg(f64::INFINITY).is_err(), "infinity");
    }
}
