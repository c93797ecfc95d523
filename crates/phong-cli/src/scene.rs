//! The scene file (JSON) and its strict parser.
//!
//! The format is `docs/scene-format.md`; the same file renders on the llvmpipe harness, so
//! every choice here matches it: which keys exist, which are required, which values are
//! refused, and the defaults. Every error names the file and the key path, for example
//!
//! ```text
//! s.json: key 'objects[1].transform.scale': expected a finite number, got the string "0.5"
//! ```
//!
//! Parsing only checks the file itself. Whether the OBJ and MTL files it names exist and
//! whether a built-in material name is known is checked when the scene is built (the key is
//! kept in [`ObjectSpec::key`] so those messages name it too).

use std::fmt;
use std::path::{Path, PathBuf};

use glam::DVec3;

use crate::json::{Json, quoted};
use crate::size::{FrameSize, SizeError};

/// At most this many triangles from one icosphere (level 10 has 20 971 520).
///
/// Bigger spheres would take gigabytes before the first pixel; the llvmpipe harness has no
/// limit, but nobody can render such a scene there either.
pub const MAX_GENERATED_TRIANGLES: u64 = 1 << 25;

/// Most latitude bands of a `uv-sphere` (the generator's limit).
pub const MAX_UV_RINGS: u32 = 2048;
/// Most vertices per ring of a `uv-sphere` (the generator's limit).
pub const MAX_UV_SEGMENTS: u32 = 4096;

/// The llvmpipe harness draws at most this many lights (`GL_MAX_LIGHTS`); this renderer
/// takes any number and only warns above it.
pub const HARNESS_MAX_LIGHTS: usize = 8;

/// A scene file, checked and with defaults filled in.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFile {
    /// How messages name the file (the path as given).
    pub file: String,
    /// Folder that relative paths inside the file are relative to.
    pub base_dir: PathBuf,
    /// `resolution`: width and height in pixels.
    pub resolution: FrameSize,
    /// `background`, linear RGB; default black.
    pub background: DVec3,
    /// `camera`.
    pub camera: CameraSpec,
    /// `ambient`, the ambient intensity `Ia`; default black.
    pub ambient: DVec3,
    /// `lights`; default none.
    pub lights: Vec<LightSpec>,
    /// `shading`; default [`ShadingName::Phong`].
    pub shading: ShadingName,
    /// `specular`; default [`SpecularName::Reflection`].
    pub specular: SpecularName,
    /// `objects`.
    pub objects: Vec<ObjectSpec>,
}

/// The `camera` key: `gluLookAt(eye, target, up)` then `gluPerspective(fovy_deg, W/H, near, far)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSpec {
    /// Eye position.
    pub eye: DVec3,
    /// Point looked at; differs from `eye`.
    pub target: DVec3,
    /// Up vector; not zero and not parallel to `target − eye`.
    pub up: DVec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub fovy_deg: f64,
    /// Near clip distance, > 0.
    pub near: f64,
    /// Far clip distance, > `near`.
    pub far: f64,
}

/// One entry of `lights`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightSpec {
    /// `{"type": "point", "position", "intensity"}`.
    Point {
        /// World-space position.
        position: DVec3,
        /// RGB intensity `Il`.
        intensity: DVec3,
    },
    /// `{"type": "directional", "direction_to_light", "intensity"}`.
    Directional {
        /// Direction from the surface towards the light, not zero, any length.
        to_light: DVec3,
        /// RGB intensity `Il`.
        intensity: DVec3,
    },
}

/// The `shading` key, and the CLI's `--shading`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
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
}

impl ShadingName {
    /// Every value, in the order the format lists them.
    pub const ALL: [ShadingName; 4] = [Self::Flat, Self::Gouraud, Self::Phong, Self::PhongSlerp];

    /// The spelling in scene files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Gouraud => "gouraud",
            Self::Phong => "phong",
            Self::PhongSlerp => "phong-slerp",
        }
    }
}

/// The `specular` key, and the CLI's `--specular`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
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
}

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
}

/// The `mesh` key of an object.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshSpec {
    /// `{"path": "x.obj"}`.
    Obj {
        /// The path resolved against [`SceneFile::base_dir`].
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
        /// The MTL path resolved against [`SceneFile::base_dir`].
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

/// A scene file that cannot be used: the file, the key (if one is to blame) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file, as given.
    pub file: String,
    /// The key path, `objects[1].transform.scale`, if the error is about one key.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "{}: key '{}': {}", self.file, k, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for SceneError {}

impl SceneFile {
    /// Reads and parses a scene file; relative paths inside it are relative to its folder.
    ///
    /// # Errors
    /// A missing or unreadable file, or any error of [`SceneFile::parse`].
    pub fn load(path: &Path) -> Result<SceneFile, SceneError> {
        let file = path.display().to_string();
        let text = std::fs::read(path).map_err(|e| SceneError {
            file: file.clone(),
            key: None,
            message: format!(
                "cannot read the scene file: {}",
                phong_output::describe_io(&e)
            ),
        })?;
        let text = String::from_utf8(text).map_err(|e| SceneError {
            file: file.clone(),
            key: None,
            message: format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        })?;
        // A bare file name has the empty folder, which joins to plain relative paths.
        let base_dir = path.parent().map_or_else(PathBuf::new, Path::to_path_buf);
        SceneFile::parse(&text, &file, &base_dir)
    }

    /// Parses the text of a scene file. `file` names it in messages; `base_dir` resolves
    /// relative paths.
    ///
    /// # Errors
    /// Invalid JSON (line and column), duplicate keys, unknown keys, missing required keys,
    /// wrong types, non-integers where an integer is needed, and out-of-range values, each
    /// naming the key.
    pub fn parse(text: &str, file: &str, base_dir: &Path) -> Result<SceneFile, SceneError> {
        let chk = Check { file };
        let root = Json::parse(text).map_err(|e| chk.json_error(text, &e))?;
        chk.scene(&root, base_dir)
    }

    /// Notes about the file that do not stop it from rendering: more lights than the
    /// llvmpipe harness draws, `phong-slerp` on the harness.
    pub fn notes(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.lights.len() > HARNESS_MAX_LIGHTS {
            out.push(format!(
                "{}: {} lights; the llvmpipe harness draws at most {HARNESS_MAX_LIGHTS}",
                self.file,
                self.lights.len()
            ));
        }
        out
    }
}

/// The keys of each object, in the order the format lists them.
const TOP_KEYS: &[&str] = &[
    "resolution",
    "background",
    "camera",
    "ambient",
    "lights",
    "shading",
    "specular",
    "objects",
];
const CAMERA_KEYS: &[&str] = &["eye", "target", "up", "fovy_deg", "near", "far"];
const OBJECT_KEYS: &[&str] = &["mesh", "material", "transform", "normals"];
const TRANSFORM_KEYS: &[&str] = &["scale", "rotate_deg", "translate"];

/// The checks, each naming `file` and the key.
struct Check<'a> {
    file: &'a str,
}

/// The entries of a checked JSON object.
struct Fields<'j>(&'j [(String, Json)]);

impl<'j> Fields<'j> {
    fn get(&self, name: &str) -> Option<&'j Json> {
        self.0.iter().find(|(k, _)| k == name).map(|(_, v)| v)
    }
}

fn sub(key: &str, name: &str) -> String {
    if key.is_empty() {
        name.to_owned()
    } else {
        format!("{key}.{name}")
    }
}

fn choices(list: &[&str]) -> String {
    list.iter()
        .map(|c| format!("\"{c}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

impl Check<'_> {
    fn fail<T>(&self, key: &str, message: impl Into<String>) -> Result<T, SceneError> {
        Err(SceneError {
            file: self.file.to_owned(),
            key: (!key.is_empty()).then(|| key.to_owned()),
            message: message.into(),
        })
    }

    fn json_error(&self, text: &str, e: &serde_json::Error) -> SceneError {
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        let msg = full.strip_suffix(&suffix).unwrap_or(&full);
        // serde_json stops at the first character of a token it cannot read; NaN and
        // Infinity are the usual ones, written by Python's json or a printf of a float.
        let rest = text
            .lines()
            .nth(e.line().saturating_sub(1))
            .map(|l| {
                l.chars()
                    .skip(e.column().saturating_sub(1))
                    .collect::<String>()
            })
            .unwrap_or_default();
        let rest = rest.trim_start_matches(|c: char| c.is_whitespace() || c == '-' || c == '+');
        let hint = if ["NaN", "nan", "Infinity", "inf"]
            .iter()
            .any(|t| rest.starts_with(t))
        {
            " (NaN and Infinity are not JSON numbers; scene values must be finite)"
        } else {
            ""
        };
        SceneError {
            file: self.file.to_owned(),
            key: None,
            message: format!(
                "invalid JSON at line {} column {}: {msg}{hint}",
                e.line(),
                e.column()
            ),
        }
    }

    /// `v` must be an object with no duplicate keys, only `allowed` keys and every
    /// `required` key.
    fn object<'j>(
        &self,
        v: &'j Json,
        key: &str,
        allowed: &[&str],
        required: &[&str],
    ) -> Result<Fields<'j>, SceneError> {
        let Json::Object(entries) = v else {
            return self.fail(key, format!("expected an object, got {}", v.describe()));
        };
        for (i, (k, _)) in entries.iter().enumerate() {
            if entries[..i].iter().any(|(earlier, _)| earlier == k) {
                return self.fail(&sub(key, k), "appears twice in one object");
            }
        }
        for (k, _) in entries {
            if !allowed.contains(&k.as_str()) {
                let near = allowed
                    .iter()
                    .map(|a| (strsim::damerau_levenshtein(&k.to_lowercase(), a), *a))
                    .filter(|(d, _)| *d <= 2)
                    .min();
                let hint = near
                    .map(|(_, a)| format!("did you mean '{a}'? "))
                    .unwrap_or_default();
                return self.fail(
                    &sub(key, k),
                    format!("unknown key ({hint}allowed here: {})", allowed.join(", ")),
                );
            }
        }
        for r in required {
            if !entries.iter().any(|(k, _)| k == r) {
                return self.fail(&sub(key, r), "required key is missing");
            }
        }
        Ok(Fields(entries))
    }

    fn num(&self, v: &Json, key: &str) -> Result<f64, SceneError> {
        match v {
            #[expect(
                clippy::cast_precision_loss,
                reason = "JSON numbers are f64 by definition"
            )]
            Json::Int(i) => Ok(*i as f64),
            Json::Float(x) if x.is_finite() => Ok(*x),
            _ => self.fail(
                key,
                format!("expected a finite number, got {}", v.describe()),
            ),
        }
    }

    fn num_above(&self, v: &Json, key: &str, lo: f64) -> Result<f64, SceneError> {
        let x = self.num(v, key)?;
        if x > lo {
            Ok(x)
        } else {
            self.fail(key, format!("must be > {lo}, got {x}"))
        }
    }

    fn uint(&self, v: &Json, key: &str, lo: u32) -> Result<u32, SceneError> {
        let Json::Int(i) = v else {
            return self.fail(key, format!("expected an integer, got {}", v.describe()));
        };
        if *i < i128::from(lo) {
            return self.fail(key, format!("must be ≥ {lo}, got {i}"));
        }
        u32::try_from(*i).or_else(|_| self.fail(key, format!("too large, got {i}")))
    }

    fn vec3(&self, v: &Json, key: &str) -> Result<DVec3, SceneError> {
        match v {
            Json::Array(a) if a.len() == 3 => Ok(DVec3::new(
                self.num(&a[0], &format!("{key}[0]"))?,
                self.num(&a[1], &format!("{key}[1]"))?,
                self.num(&a[2], &format!("{key}[2]"))?,
            )),
            _ => self.fail(
                key,
                format!("expected an array of 3 numbers, got {}", v.describe()),
            ),
        }
    }

    fn string<'j>(&self, v: &'j Json, key: &str) -> Result<&'j str, SceneError> {
        match v {
            Json::Str(s) if !s.is_empty() => Ok(s),
            _ => self.fail(
                key,
                format!("expected a non-empty string, got {}", v.describe()),
            ),
        }
    }

    fn word<'c>(&self, v: &Json, key: &str, list: &[&'c str]) -> Result<&'c str, SceneError> {
        if let Json::Str(s) = v {
            if let Some(c) = list.iter().find(|c| **c == s) {
                return Ok(c);
            }
        }
        self.fail(
            key,
            format!("expected one of {}, got {}", choices(list), v.describe()),
        )
    }

    fn scene(&self, root: &Json, base_dir: &Path) -> Result<SceneFile, SceneError> {
        let top = self.object(root, "", TOP_KEYS, &["resolution", "camera", "objects"])?;
        let resolution = self.resolution(top.get("resolution").unwrap_or(&Json::Null))?;
        let background = top
            .get("background")
            .map_or(Ok(DVec3::ZERO), |v| self.vec3(v, "background"))?;
        let camera = self.camera(top.get("camera").unwrap_or(&Json::Null))?;
        let ambient = top
            .get("ambient")
            .map_or(Ok(DVec3::ZERO), |v| self.vec3(v, "ambient"))?;
        let lights = match top.get("lights") {
            None => Vec::new(),
            Some(Json::Array(a)) => a
                .iter()
                .enumerate()
                .map(|(i, l)| self.light(l, &format!("lights[{i}]")))
                .collect::<Result<_, _>>()?,
            Some(v) => {
                return self.fail("lights", format!("expected an array, got {}", v.describe()));
            }
        };
        let shading_words: Vec<&str> = ShadingName::ALL.iter().map(|s| s.as_str()).collect();
        let shading = match top.get("shading") {
            None => ShadingName::default(),
            Some(v) => {
                let w = self.word(v, "shading", &shading_words)?;
                ShadingName::ALL
                    .into_iter()
                    .find(|s| s.as_str() == w)
                    .unwrap_or_default()
            }
        };
        let specular_words: Vec<&str> = SpecularName::ALL.iter().map(|s| s.as_str()).collect();
        let specular = match top.get("specular") {
            None => SpecularName::default(),
            Some(v) => {
                let w = self.word(v, "specular", &specular_words)?;
                SpecularName::ALL
                    .into_iter()
                    .find(|s| s.as_str() == w)
                    .unwrap_or_default()
            }
        };
        let objects = match top.get("objects") {
            Some(Json::Array(a)) => a
                .iter()
                .enumerate()
                .map(|(i, o)| self.object_spec(o, &format!("objects[{i}]"), base_dir))
                .collect::<Result<_, _>>()?,
            Some(v) => {
                return self.fail(
                    "objects",
                    format!("expected an array, got {}", v.describe()),
                );
            }
            None => return self.fail("objects", "required key is missing"),
        };
        Ok(SceneFile {
            file: self.file.to_owned(),
            base_dir: base_dir.to_path_buf(),
            resolution,
            background,
            camera,
            ambient,
            lights,
            shading,
            specular,
            objects,
        })
    }

    fn resolution(&self, v: &Json) -> Result<FrameSize, SceneError> {
        let Json::Array(a) = v else {
            return self.fail(
                "resolution",
                format!("expected [width, height], got {}", v.describe()),
            );
        };
        if a.len() != 2 {
            return self.fail(
                "resolution",
                format!("expected [width, height], got {}", v.describe()),
            );
        }
        let w = self.uint(&a[0], "resolution[0]", 1)?;
        let h = self.uint(&a[1], "resolution[1]", 1)?;
        FrameSize::new(w, h).or_else(|e: SizeError| self.fail("resolution", e.to_string()))
    }

    fn camera(&self, v: &Json) -> Result<CameraSpec, SceneError> {
        let c = self.object(v, "camera", CAMERA_KEYS, CAMERA_KEYS)?;
        let field = |k: &str| c.get(k).unwrap_or(&Json::Null);
        let eye = self.vec3(field("eye"), "camera.eye")?;
        let target = self.vec3(field("target"), "camera.target")?;
        let up = self.vec3(field("up"), "camera.up")?;
        let fovy_deg = self.num_above(field("fovy_deg"), "camera.fovy_deg", 0.0)?;
        if fovy_deg >= 180.0 {
            return self.fail("camera.fovy_deg", format!("must be < 180, got {fovy_deg}"));
        }
        let near = self.num_above(field("near"), "camera.near", 0.0)?;
        let far = self.num_above(field("far"), "camera.far", near)?;
        let view = target - eye;
        if view == DVec3::ZERO {
            return self.fail("camera.target", "must differ from camera.eye");
        }
        // The same threshold as the harness: sin of the angle between them ≤ 1e-12.
        if view.cross(up).length() <= 1e-12 * view.length() * up.length() {
            return self.fail(
                "camera.up",
                "must not be zero or parallel to the viewing direction",
            );
        }
        Ok(CameraSpec {
            eye,
            target,
            up,
            fovy_deg,
            near,
            far,
        })
    }

    fn light(&self, v: &Json, key: &str) -> Result<LightSpec, SceneError> {
        let Json::Object(entries) = v else {
            return self.fail(key, format!("expected an object, got {}", v.describe()));
        };
        let ty = entries.iter().find(|(k, _)| k == "type").map(|(_, v)| v);
        let Some(ty) = ty else {
            return self.fail(
                &sub(key, "type"),
                "required key is missing (\"point\" or \"directional\")",
            );
        };
        match self.word(ty, &sub(key, "type"), &["point", "directional"])? {
            "point" => {
                let all = ["type", "position", "intensity"];
                let l = self.object(v, key, &all, &all)?;
                Ok(LightSpec::Point {
                    position: self.vec3(
                        l.get("position").unwrap_or(&Json::Null),
                        &sub(key, "position"),
                    )?,
                    intensity: self.vec3(
                        l.get("intensity").unwrap_or(&Json::Null),
                        &sub(key, "intensity"),
                    )?,
                })
            }
            _ => {
                let all = ["type", "direction_to_light", "intensity"];
                let l = self.object(v, key, &all, &all)?;
                let dkey = sub(key, "direction_to_light");
                let to_light =
                    self.vec3(l.get("direction_to_light").unwrap_or(&Json::Null), &dkey)?;
                if to_light == DVec3::ZERO {
                    return self.fail(&dkey, "must not be the zero vector");
                }
                Ok(LightSpec::Directional {
                    to_light,
                    intensity: self.vec3(
                        l.get("intensity").unwrap_or(&Json::Null),
                        &sub(key, "intensity"),
                    )?,
                })
            }
        }
    }

    fn object_spec(&self, v: &Json, key: &str, base_dir: &Path) -> Result<ObjectSpec, SceneError> {
        let o = self.object(v, key, OBJECT_KEYS, &["mesh"])?;
        let mesh = self.mesh(
            o.get("mesh").unwrap_or(&Json::Null),
            &sub(key, "mesh"),
            base_dir,
        )?;
        let material = o
            .get("material")
            .map(|m| self.material(m, &sub(key, "material"), base_dir))
            .transpose()?;
        let transform = match o.get("transform") {
            None => TransformSpec::default(),
            Some(t) => {
                let tkey = sub(key, "transform");
                let t = self.object(t, &tkey, TRANSFORM_KEYS, &[])?;
                let d = TransformSpec::default();
                TransformSpec {
                    scale: t.get("scale").map_or(Ok(d.scale), |s| {
                        self.num_above(s, &sub(&tkey, "scale"), 0.0)
                    })?,
                    rotate_deg: t.get("rotate_deg").map_or(Ok(d.rotate_deg), |r| {
                        self.vec3(r, &sub(&tkey, "rotate_deg"))
                    })?,
                    translate: t
                        .get("translate")
                        .map_or(Ok(d.translate), |r| self.vec3(r, &sub(&tkey, "translate")))?,
                }
            }
        };
        let normals = match o.get("normals") {
            None => NormalsName::default(),
            Some(n) => match self.word(n, &sub(key, "normals"), &["computed", "file"])? {
                "file" => NormalsName::File,
                _ => NormalsName::Computed,
            },
        };
        Ok(ObjectSpec {
            key: key.to_owned(),
            mesh,
            material,
            transform,
            normals,
        })
    }

    fn mesh(&self, v: &Json, key: &str, base_dir: &Path) -> Result<MeshSpec, SceneError> {
        let Json::Object(entries) = v else {
            return self.fail(key, format!("expected an object, got {}", v.describe()));
        };
        let has = |name: &str| entries.iter().any(|(k, _)| k == name);
        if has("path") {
            let m = self.object(v, key, &["path"], &["path"])?;
            let written = self.string(m.get("path").unwrap_or(&Json::Null), &sub(key, "path"))?;
            return Ok(MeshSpec::Obj {
                path: base_dir.join(written),
                written: written.to_owned(),
            });
        }
        if !has("generator") {
            return self.fail(
                key,
                "needs 'path' or 'generator' (\"icosphere\" with 'level', \"uv-sphere\" with 'rings' and 'segments')",
            );
        }
        let gkey = sub(key, "generator");
        let generator = entries
            .iter()
            .find(|(k, _)| k == "generator")
            .map_or(&Json::Null, |(_, v)| v);
        match self.word(generator, &gkey, &["icosphere", "uv-sphere"])? {
            "icosphere" => {
                let m = self.object(v, key, &["generator", "level"], &["level"])?;
                let lkey = sub(key, "level");
                let level = self.uint(m.get("level").unwrap_or(&Json::Null), &lkey, 0)?;
                if level >= 16 || 20u64 << (2 * level) > MAX_GENERATED_TRIANGLES {
                    return self.fail(
                        &lkey,
                        format!("{level} is too fine: at most {MAX_GENERATED_TRIANGLES} triangles (level 10)"),
                    );
                }
                Ok(MeshSpec::Icosphere { level })
            }
            _ => {
                let m = self.object(
                    v,
                    key,
                    &["generator", "rings", "segments"],
                    &["rings", "segments"],
                )?;
                let rings =
                    self.uint(m.get("rings").unwrap_or(&Json::Null), &sub(key, "rings"), 2)?;
                let segments = self.uint(
                    m.get("segments").unwrap_or(&Json::Null),
                    &sub(key, "segments"),
                    3,
                )?;
                if rings > MAX_UV_RINGS {
                    return self.fail(
                        &sub(key, "rings"),
                        format!("at most {MAX_UV_RINGS}, got {rings}"),
                    );
                }
                if segments > MAX_UV_SEGMENTS {
                    return self.fail(
                        &sub(key, "segments"),
                        format!("at most {MAX_UV_SEGMENTS}, got {segments}"),
                    );
                }
                Ok(MeshSpec::UvSphere { rings, segments })
            }
        }
    }

    fn material(&self, v: &Json, key: &str, base_dir: &Path) -> Result<MaterialSpec, SceneError> {
        match v {
            Json::Str(name) if !name.trim().is_empty() => Ok(MaterialSpec::Builtin(name.clone())),
            Json::Object(entries) => {
                if entries.iter().any(|(k, _)| k == "mtl" || k == "name") {
                    let m = self.object(v, key, &["mtl", "name"], &["mtl", "name"])?;
                    let written = self.string(m.get("mtl").unwrap_or(&Json::Null), &sub(key, "mtl"))?;
                    let name = self.string(m.get("name").unwrap_or(&Json::Null), &sub(key, "name"))?;
                    return Ok(MaterialSpec::Mtl {
                        path: base_dir.join(written),
                        written: written.to_owned(),
                        name: name.to_owned(),
                    });
                }
                let all = ["ka", "kd", "ks", "shininess"];
                let m = self.object(v, key, &all, &all)?;
                let field = |k: &str| m.get(k).unwrap_or(&Json::Null);
                let skey = sub(key, "shininess");
                let shininess = self.num(field("shininess"), &skey)?;
                if shininess < 0.0 {
                    return self.fail(&skey, format!("must be ≥ 0, got {shininess}"));
                }
                Ok(MaterialSpec::Inline {
                    ka: self.vec3(field("ka"), &sub(key, "ka"))?,
                    kd: self.vec3(field("kd"), &sub(key, "kd"))?,
                    ks: self.vec3(field("ks"), &sub(key, "ks"))?,
                    shininess,
                })
            }
            _ => self.fail(
                key,
                format!(
                    "expected a material name, {{\"mtl\", \"name\"}} or {{\"ka\", \"kd\", \"ks\", \"shininess\"}}, got {}",
                    v.describe()
                ),
            ),
        }
    }
}

/// `s` quoted for messages (re-exported helper for the build step).
pub(crate) fn quote(s: &str) -> String {
    quoted(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const MINIMAL: &str = r#"{"resolution": [64, 48],
        "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 100},
        "objects": [{"mesh": {"generator": "icosphere", "level": 2}}]}"#;

    fn parse(text: &str) -> Result<SceneFile, SceneError> {
        SceneFile::parse(text, "s.json", Path::new("dir"))
    }

    /// `MINIMAL` with `"objects": [...]` replaced by `objects`.
    fn with_objects(objects: &str) -> String {
        let start = MINIMAL.find("\"objects\"").expect("MINIMAL has objects");
        format!("{}\"objects\": {objects}}}", &MINIMAL[..start])
    }

    fn err(text: &str) -> String {
        match parse(text) {
            Ok(s) => panic!("expected an error, parsed {s:?}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn defaults_are_the_documented_ones() {
        let s = parse(MINIMAL).expect("minimal scene parses");
        assert_eq!(s.background, DVec3::ZERO, "background default");
        assert_eq!(s.ambient, DVec3::ZERO, "ambient default");
        assert!(s.lights.is_empty(), "lights default");
        assert_eq!(s.shading, ShadingName::Phong, "shading default");
        assert_eq!(s.specular, SpecularName::Reflection, "specular default");
        let o = &s.objects[0];
        assert_eq!(o.material, None, "material default: the OBJ's own");
        assert_eq!(o.normals, NormalsName::Computed, "normals default");
        assert_eq!(o.transform, TransformSpec::default(), "identity transform");
        assert_eq!(o.mesh, MeshSpec::Icosphere { level: 2 }, "mesh");
        assert_eq!(
            (s.resolution.width, s.resolution.height),
            (64, 48),
            "resolution"
        );
    }

    #[test]
    fn wrong_type_names_key_and_value() {
        let t = with_objects(
            r#"[{"mesh": {"generator": "icosphere", "level": 1}}, {"mesh": {"generator": "icosphere", "level": 1}, "transform": {"scale": "0.5"}}]"#,
        );
        assert_eq!(
            err(&t),
            "s.json: key 'objects[1].transform.scale': expected a finite number, got the string \"0.5\"",
            "the brief's example message"
        );
    }

    #[test]
    fn unknown_keys_are_rejected_with_a_suggestion() {
        let t =
            with_objects(r#"[{"mesh": {"generator": "icosphere", "level": 1}, "trasform": {}}]"#);
        let e = err(&t);
        assert!(
            e.starts_with("s.json: key 'objects[0].trasform': unknown key"),
            "{e}"
        );
        assert!(e.contains("did you mean 'transform'?"), "{e}");
        let t = MINIMAL.replacen("\"near\"", "\"nearr\"", 1);
        assert!(
            err(&t).contains("key 'camera.nearr': unknown key"),
            "camera keys are strict too"
        );
    }

    #[test]
    fn duplicate_keys_are_rejected() {
        let t = MINIMAL.replacen("\"fovy_deg\": 45", "\"fovy_deg\": 45, \"fovy_deg\": 50", 1);
        assert_eq!(
            err(&t),
            "s.json: key 'camera.fovy_deg': appears twice in one object",
            "duplicate"
        );
    }

    #[test]
    fn nan_gets_a_hint() {
        let t = MINIMAL.replacen("\"fovy_deg\": 45", "\"fovy_deg\": NaN", 1);
        let e = err(&t);
        assert!(
            e.starts_with("s.json: invalid JSON at line 2 column"),
            "{e}"
        );
        assert!(e.contains("NaN and Infinity are not JSON numbers"), "{e}");
    }

    #[test]
    fn integers_are_required_where_the_format_counts() {
        let t = MINIMAL.replacen("[64, 48]", "[64.0, 48]", 1);
        assert_eq!(
            err(&t),
            "s.json: key 'resolution[0]': expected an integer, got the number 64",
            "64.0 is not an integer in JSON terms"
        );
        let t = MINIMAL.replacen("[64, 48]", "[0, 48]", 1);
        assert!(
            err(&t).contains("key 'resolution[0]': must be ≥ 1, got 0"),
            "zero width"
        );
        let t = MINIMAL.replacen("\"level\": 2", "\"level\": 11", 1);
        assert!(
            err(&t).contains("key 'objects[0].mesh.level': 11 is too fine"),
            "level limit"
        );
        let t = MINIMAL.replacen("\"level\": 2", "\"level\": 10", 1);
        assert!(parse(&t).is_ok(), "level 10 is the largest accepted");
    }

    #[test]
    fn absurd_resolutions_are_refused_before_allocating() {
        let t = MINIMAL.replacen("[64, 48]", "[4000000, 4000000]", 1);
        let e = err(&t);
        assert!(e.starts_with("s.json: key 'resolution': "), "{e}");
    }

    #[test]
    fn camera_degeneracies() {
        let cases = [
            ("\"up\": [0, 1, 0]", "\"up\": [0, 0, 1]", "camera.up"),
            (
                "\"target\": [0, 0, 0]",
                "\"target\": [0, 0, 3]",
                "camera.target",
            ),
            ("\"far\": 100", "\"far\": 0.1", "camera.far"),
            ("\"near\": 0.1", "\"near\": 0", "camera.near"),
            ("\"fovy_deg\": 45", "\"fovy_deg\": 180", "camera.fovy_deg"),
        ];
        for (from, to, key) in cases {
            let t = MINIMAL.replacen(from, to, 1);
            assert!(
                err(&t).contains(&format!("key '{key}'")),
                "{to} must be refused naming {key}"
            );
        }
        let t = MINIMAL.replacen(", \"far\": 100", "", 1);
        assert!(
            err(&t).contains("key 'camera.far': required key is missing"),
            "all six keys required"
        );
    }

    #[test]
    fn lights_are_strict() {
        let ok = MINIMAL.replacen(
            "\"objects\"",
            r#""lights": [{"type": "point", "position": [1, 2, 3], "intensity": [1, 1, 1]},
                          {"type": "directional", "direction_to_light": [0, 1, 0], "intensity": [0.5, 0.5, 0.5]}],
               "objects""#,
            1,
        );
        let s = parse(&ok).expect("two lights parse");
        assert_eq!(
            s.lights[1],
            LightSpec::Directional {
                to_light: DVec3::Y,
                intensity: DVec3::splat(0.5)
            },
            "directional light"
        );
        let bad = ok.replacen(
            "\"direction_to_light\": [0, 1, 0]",
            "\"direction_to_light\": [0, 0, 0]",
            1,
        );
        assert!(
            err(&bad).contains("key 'lights[1].direction_to_light': must not be the zero vector"),
            "zero"
        );
        let bad = ok.replacen("\"type\": \"point\"", "\"type\": \"spot\"", 1);
        assert!(
            err(&bad).contains("key 'lights[0].type': expected one of \"point\", \"directional\""),
            "enum"
        );
        let bad = ok.replacen(
            "\"position\": [1, 2, 3]",
            "\"position\": [1, 2, 3], \"diffuse\": [1, 1, 1]",
            1,
        );
        assert!(
            err(&bad).contains("key 'lights[0].diffuse': unknown key"),
            "harness-only light keys"
        );
        let bad = ok.replacen(", \"intensity\": [1, 1, 1]", "", 1);
        assert!(
            err(&bad).contains("key 'lights[0].intensity': required key is missing"),
            "intensity"
        );
    }

    #[test]
    fn materials_take_three_shapes() {
        let t = with_objects(
            r#"[{"mesh": {"path": "m/bunny.obj"}, "material": {"mtl": "m/x.mtl", "name": "clay"}},
                {"mesh": {"generator": "uv-sphere", "rings": 16, "segments": 32}, "material": "Polished-Bronze"},
                {"mesh": {"generator": "icosphere", "level": 0}, "material": {"ka": [0, 0, 0], "kd": [1, 0, 0], "ks": [1, 1, 1], "shininess": 32}}]"#,
        );
        let s = parse(&t).expect("three material shapes");
        assert_eq!(
            s.objects[0].material,
            Some(MaterialSpec::Mtl {
                path: Path::new("dir").join("m/x.mtl"),
                written: "m/x.mtl".into(),
                name: "clay".into()
            }),
            "mtl form, relative to the scene folder"
        );
        assert_eq!(
            s.objects[1].material,
            Some(MaterialSpec::Builtin("Polished-Bronze".into())),
            "name"
        );
        assert!(
            matches!(s.objects[2].material, Some(MaterialSpec::Inline { shininess, .. }) if shininess == 32.0),
            "inline"
        );
        let bad = t.replacen(", \"shininess\": 32", "", 1);
        assert!(
            err(&bad).contains("key 'objects[2].material.shininess': required key is missing"),
            "all four"
        );
        let bad = t.replacen("\"shininess\": 32", "\"shininess\": -1", 1);
        assert!(err(&bad).contains("must be ≥ 0"), "negative exponent");
        let bad = t.replacen("\"mtl\": \"m/x.mtl\", ", "", 1);
        assert!(
            err(&bad).contains("key 'objects[0].material.mtl': required key is missing"),
            "mtl form needs both"
        );
        let bad = t.replacen("\"Polished-Bronze\"", "42", 1);
        assert!(
            err(&bad).contains("key 'objects[1].material': expected a material name"),
            "{}",
            err(&bad)
        );
    }

    #[test]
    fn meshes_need_their_parameters() {
        let t = with_objects(r#"[{"mesh": {"generator": "uv-sphere", "rings": 16}}]"#);
        assert!(
            err(&t).contains("key 'objects[0].mesh.segments': required key is missing"),
            "segments"
        );
        let t =
            with_objects(r#"[{"mesh": {"generator": "uv-sphere", "rings": 1, "segments": 8}}]"#);
        assert!(
            err(&t).contains("key 'objects[0].mesh.rings': must be ≥ 2"),
            "rings"
        );
        let t = with_objects(r#"[{"mesh": {"generator": "cube"}}]"#);
        assert!(
            err(&t).contains("key 'objects[0].mesh.generator': expected one of"),
            "generator"
        );
        let t = with_objects(r#"[{"mesh": {}}]"#);
        assert!(
            err(&t).contains("key 'objects[0].mesh': needs 'path' or 'generator'"),
            "empty mesh"
        );
        let t = with_objects(r#"[{"mesh": {"path": "a.obj", "level": 2}}]"#);
        assert!(
            err(&t).contains("key 'objects[0].mesh.level': unknown key"),
            "path form is strict"
        );
        let t = with_objects(
            r#"[{"mesh": {"generator": "icosphere", "level": 1}, "transform": {"scale": 0}}]"#,
        );
        assert!(
            err(&t).contains("key 'objects[0].transform.scale': must be > 0"),
            "scale > 0"
        );
    }

    #[test]
    fn top_level_shape() {
        assert!(
            err("[1, 2]").contains("s.json: expected an object, got an array"),
            "array"
        );
        assert!(
            err("{}").contains("key 'resolution': required key is missing"),
            "empty"
        );
        let t = MINIMAL.replacen(
            "\"objects\"",
            "\"shading\": \"phong-slerp\", \"specular\": \"half-vector\", \"objects\"",
            1,
        );
        let s = parse(&t).expect("enums parse");
        assert_eq!(
            (s.shading, s.specular),
            (ShadingName::PhongSlerp, SpecularName::HalfVector),
            "enums"
        );
        let t = MINIMAL.replacen("\"objects\"", "\"shading\": \"Phong\", \"objects\"", 1);
        assert!(
            err(&t).contains("key 'shading': expected one of \"flat\""),
            "enum values are exact"
        );
    }

    /// JSON values of every type, finite numbers only (JSON has no others).
    fn any_json() -> impl Strategy<Value = serde_json::Value> {
        use serde_json::{Value, json};
        let leaf = prop_oneof![
            Just(Value::Null),
            any::<bool>().prop_map(Value::Bool),
            (-5i64..100_000).prop_map(|i| json!(i)),
            (-1e6f64..1e6).prop_map(|x| json!(x)),
            "[a-z -]{0,12}".prop_map(Value::String),
        ];
        leaf.prop_recursive(2, 8, 4, |inner| {
            prop_oneof![
                proptest::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
                proptest::collection::vec(("[a-z_]{1,8}", inner), 0..3)
                    .prop_map(|kv| Value::Object(kv.into_iter().collect())),
            ]
        })
    }

    /// Every value of a scene with all the keys, as JSON pointers.
    const POINTERS: &[&str] = &[
        "/resolution",
        "/resolution/0",
        "/background",
        "/background/2",
        "/camera",
        "/camera/eye",
        "/camera/eye/1",
        "/camera/up",
        "/camera/fovy_deg",
        "/camera/near",
        "/camera/far",
        "/ambient",
        "/lights",
        "/lights/0",
        "/lights/0/type",
        "/lights/0/position",
        "/lights/1/direction_to_light",
        "/lights/1/intensity/0",
        "/shading",
        "/specular",
        "/objects",
        "/objects/0",
        "/objects/0/mesh",
        "/objects/0/mesh/level",
        "/objects/0/mesh/generator",
        "/objects/0/material",
        "/objects/0/transform",
        "/objects/0/transform/scale",
        "/objects/0/transform/rotate_deg/2",
        "/objects/0/normals",
        "/objects/1/mesh/rings",
        "/objects/1/material/ks",
        "/objects/1/material/shininess",
    ];

    fn full_scene() -> serde_json::Value {
        serde_json::from_str(
            r#"{"resolution": [64, 48], "background": [0, 0, 0],
                "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 100},
                "ambient": [0.2, 0.2, 0.2],
                "lights": [{"type": "point", "position": [1, 2, 3], "intensity": [1, 1, 1]},
                           {"type": "directional", "direction_to_light": [0, 1, 0], "intensity": [0.5, 0.5, 0.5]}],
                "shading": "gouraud", "specular": "half-vector",
                "objects": [{"mesh": {"generator": "icosphere", "level": 2}, "material": "jade",
                             "transform": {"scale": 1, "rotate_deg": [0, 30, 0], "translate": [0, 0, 0]}, "normals": "file"},
                            {"mesh": {"generator": "uv-sphere", "rings": 8, "segments": 16},
                             "material": {"ka": [0, 0, 0], "kd": [1, 0, 0], "ks": [1, 1, 1], "shininess": 8}}]}"#,
        )
        .expect("valid JSON")
    }

    #[test]
    fn more_lights_than_the_harness_draws_is_a_note_not_an_error() {
        let light = r#"{"type": "point", "position": [1, 2, 3], "intensity": [0.1, 0.1, 0.1]}"#;
        let nine = [light; 9].join(", ");
        let t = MINIMAL.replacen(
            "\"objects\"",
            &format!("\"lights\": [{nine}], \"objects\""),
            1,
        );
        let s = parse(&t).expect("nine lights are accepted");
        assert_eq!(s.lights.len(), 9, "all kept");
        assert_eq!(
            s.notes(),
            ["s.json: 9 lights; the llvmpipe harness draws at most 8"],
            "one note"
        );
        assert!(
            parse(MINIMAL).expect("parses").notes().is_empty(),
            "no note otherwise"
        );
    }

    #[test]
    fn the_full_scene_parses() {
        let s = parse(&full_scene().to_string()).expect("every key, valid values");
        assert_eq!(s.objects.len(), 2, "objects");
        assert_eq!(s.lights.len(), 2, "lights");
    }

    proptest! {
        #[test]
        fn parse_never_panics_on_text(text in "\\PC{0,300}") {
            let _ = parse(&text);
        }

        /// Whatever value any key gets, the parser accepts it or names a key of the same
        /// top-level entry (a bad eye may be reported at `camera.target`).
        #[test]
        fn any_value_at_any_key_is_accepted_or_blamed_nearby(
            at in 0..POINTERS.len(),
            value in any_json(),
        ) {
            let mut doc = full_scene();
            let pointer = POINTERS[at];
            if let Some(slot) = doc.pointer_mut(pointer) {
                *slot = value;
            }
            if let Err(e) = parse(&doc.to_string()) {
                let top = pointer.split('/').nth(1).unwrap_or_default();
                let key = e.key.clone().unwrap_or_default();
                prop_assert!(key.starts_with(top), "{pointer}: blamed {e}");
                prop_assert_eq!(e.file.as_str(), "s.json");
            }
        }
    }
}
