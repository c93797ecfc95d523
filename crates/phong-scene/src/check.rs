//! The strict checks that turn a JSON tree into a [`SceneFile`].
//!
//! The format is `docs/scene-format.md`; the same file renders on the llvmpipe harness, so
//! every choice here matches it: which keys exist, which are required, which values are
//! refused, and the defaults. Every error names the file and the key path, for example
//!
//! ```text
//! s.json: key 'objects[1].transform.scale': expected a finite number, got the string "0.5"
//! ```
//!
//! Checking looks at the file itself only. Whether the OBJ and MTL files it names exist and
//! whether a built-in material name is known is checked when the scene is built (the key is
//! kept in [`ObjectSpec::key`] so those messages name it too).

use std::path::Path;

use glam::DVec3;
use phong_raster::Budget;

use crate::error::{ErrorKind, Location, SceneError};
use crate::json::Json;
use crate::limits::{MAX_GENERATED_TRIANGLES, MAX_UV_RINGS, MAX_UV_SEGMENTS};
use crate::{
    CameraSpec, MaterialSpec, MeshSpec, NormalsName, ObjectSpec, Resolution, SceneFile,
    TransformSpec,
};
use phong_lighting::SpecularModel;
use phong_lighting::f64 as p64;
use phong_math::NormalWeighting;
use phong_raster::Shading;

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
    "adaptive_budget",
];
const CAMERA_KEYS: &[&str] = &["eye", "target", "up", "fovy_deg", "near", "far"];
const OBJECT_KEYS: &[&str] = &[
    "mesh",
    "material",
    "transform",
    "normals",
    "weighting",
    "crease_deg",
];
const TRANSFORM_KEYS: &[&str] = &["scale", "rotate_deg", "translate"];

/// The checks, each naming `file` and the key.
pub(crate) struct Check<'a> {
    /// How messages name the file.
    pub(crate) file: &'a str,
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
        Err(SceneError::new(ErrorKind::Invalid, self.file, key, message))
    }

    pub(crate) fn json_error(&self, text: &str, e: &serde_json::Error) -> SceneError {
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
            // serde_json says column 0 for an error before the first character of a
            // line (the end of the text after a newline); a location is 1-based.
            location: Some(Location {
                line: e.line().max(1),
                column: e.column().max(1),
            }),
            ..SceneError::new(
                ErrorKind::Syntax,
                self.file,
                "",
                format!(
                    "invalid JSON at line {} column {}: {msg}{hint}",
                    e.line(),
                    e.column()
                ),
            )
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

    /// The value of the optional key `key` (`v`), one of `all` by its
    /// `name`; the type's default when the key is absent.
    fn choice<T: Copy + Default>(
        &self,
        v: Option<&Json>,
        key: &str,
        all: &[T],
        name: impl Fn(T) -> &'static str,
    ) -> Result<T, SceneError> {
        let Some(v) = v else {
            return Ok(T::default());
        };
        let words: Vec<&str> = all.iter().map(|&t| name(t)).collect();
        let w = self.word(v, key, &words)?;
        Ok(all
            .iter()
            .copied()
            .find(|&t| name(t) == w)
            .unwrap_or_default())
    }

    fn word<'c>(&self, v: &Json, key: &str, list: &[&'c str]) -> Result<&'c str, SceneError> {
        if let Json::Str(s) = v
            && let Some(c) = list.iter().find(|c| **c == s)
        {
            return Ok(c);
        }
        self.fail(
            key,
            format!("expected one of {}, got {}", choices(list), v.describe()),
        )
    }

    pub(crate) fn scene(&self, root: &Json, base_dir: &Path) -> Result<SceneFile, SceneError> {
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
        let shading = self.choice(top.get("shading"), "shading", &Shading::ALL, |s| s.name())?;
        let shading = match (top.get("adaptive_budget"), shading) {
            (None, s) => s,
            (Some(v), Shading::Adaptive(_)) => {
                let b = self.num(v, "adaptive_budget")?;
                match Budget::new(b) {
                    Some(b) => Shading::Adaptive(b),
                    None => {
                        return self.fail(
                            "adaptive_budget",
                            format!("must be in [0, {}] (8-bit steps), got {b}", Budget::MAX),
                        );
                    }
                }
            }
            (Some(_), s) => {
                return self.fail(
                    "adaptive_budget",
                    format!(
                        "only with \"shading\": \"adaptive\" (the file has \"{}\")",
                        s.name()
                    ),
                );
            }
        };
        let specular = self.choice(top.get("specular"), "specular", &SpecularModel::ALL, |s| {
            s.name()
        })?;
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

    fn resolution(&self, v: &Json) -> Result<Resolution, SceneError> {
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
        Resolution::new(w, h).or_else(|e| self.fail("resolution", e))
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

    fn light(&self, v: &Json, key: &str) -> Result<p64::Light, SceneError> {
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
                Ok(p64::Light::Point {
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
                Ok(p64::Light::Directional {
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
        let (weighting, crease_deg) = self.edges(&o, key, normals)?;
        Ok(ObjectSpec {
            key: key.to_owned(),
            mesh,
            material,
            transform,
            normals,
            weighting,
            crease_deg,
        })
    }

    /// `weighting` and `crease_deg` of an object whose `normals` are `normals`.
    fn edges(
        &self,
        o: &Fields<'_>,
        key: &str,
        normals: NormalsName,
    ) -> Result<(NormalWeighting, Option<f64>), SceneError> {
        let weighting = self.choice(
            o.get("weighting"),
            &sub(key, "weighting"),
            &NormalWeighting::ALL,
            |w| w.name(),
        )?;
        let Some(v) = o.get("crease_deg") else {
            return Ok((weighting, None));
        };
        let ckey = sub(key, "crease_deg");
        let deg = self.num(v, &ckey)?;
        let deg = crate::check_crease_deg(deg).or_else(|m| self.fail(&ckey, m))?;
        if normals != NormalsName::Computed {
            return self.fail(
                &ckey,
                "needs normals \"computed\" (with \"file\" the OBJ's vn say where the edges are)",
            );
        }
        Ok((weighting, Some(deg)))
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

    /// Each case `(from, to, message, case)`: `base` with its first `from`
    /// replaced by `to` is refused with an error that contains `message`.
    /// A `from` that is not in `base` fails the test (it would test `base`
    /// itself).
    #[track_caller]
    fn assert_refused(base: &str, cases: &[(&str, &str, &str, &str)]) {
        for &(from, to, message, case) in cases {
            let text = base.replacen(from, to, 1);
            assert_ne!(text, base, "{case}: '{from}' is not in the scene");
            let e = err(&text);
            assert!(e.contains(message), "{case}: expected '{message}' in: {e}");
        }
    }

    #[test]
    fn defaults_are_the_documented_ones() {
        let s = parse(MINIMAL).expect("minimal scene parses");
        assert_eq!(s.background, DVec3::ZERO, "background default");
        assert_eq!(s.ambient, DVec3::ZERO, "ambient default");
        assert!(s.lights.is_empty(), "lights default");
        assert_eq!(s.shading, Shading::Phong, "shading default");
        assert_eq!(s.specular, SpecularModel::Reflection, "specular default");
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
        assert_refused(
            MINIMAL,
            &[(
                "\"near\"",
                "\"nearr\"",
                "key 'camera.nearr': unknown key",
                "camera keys are strict too",
            )],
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
        assert_refused(
            MINIMAL,
            &[
                (
                    "[64, 48]",
                    "[0, 48]",
                    "key 'resolution[0]': must be ≥ 1, got 0",
                    "zero width",
                ),
                (
                    "\"level\": 2",
                    "\"level\": 11",
                    "key 'objects[0].mesh.level': 11 is too fine",
                    "level limit",
                ),
            ],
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
        assert_refused(
            MINIMAL,
            &[(
                ", \"far\": 100",
                "",
                "key 'camera.far': required key is missing",
                "all six keys required",
            )],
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
            p64::Light::Directional {
                to_light: DVec3::Y,
                intensity: DVec3::splat(0.5)
            },
            "directional light"
        );
        assert_refused(
            &ok,
            &[
                (
                    "\"direction_to_light\": [0, 1, 0]",
                    "\"direction_to_light\": [0, 0, 0]",
                    "key 'lights[1].direction_to_light': must not be the zero vector",
                    "zero",
                ),
                (
                    "\"type\": \"point\"",
                    "\"type\": \"spot\"",
                    "key 'lights[0].type': expected one of \"point\", \"directional\"",
                    "enum",
                ),
                (
                    "\"position\": [1, 2, 3]",
                    "\"position\": [1, 2, 3], \"diffuse\": [1, 1, 1]",
                    "key 'lights[0].diffuse': unknown key",
                    "harness-only light keys",
                ),
                (
                    ", \"intensity\": [1, 1, 1]",
                    "",
                    "key 'lights[0].intensity': required key is missing",
                    "intensity",
                ),
            ],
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
        assert_refused(
            &t,
            &[
                (
                    ", \"shininess\": 32",
                    "",
                    "key 'objects[2].material.shininess': required key is missing",
                    "all four",
                ),
                (
                    "\"shininess\": 32",
                    "\"shininess\": -1",
                    "must be ≥ 0",
                    "negative exponent",
                ),
                (
                    "\"mtl\": \"m/x.mtl\", ",
                    "",
                    "key 'objects[0].material.mtl': required key is missing",
                    "mtl form needs both",
                ),
            ],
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
            (Shading::PhongSlerp, SpecularModel::HalfVector),
            "enums"
        );
        assert_refused(
            MINIMAL,
            &[(
                "\"objects\"",
                "\"shading\": \"Phong\", \"objects\"",
                "key 'shading': expected one of \"flat\"",
                "enum values are exact",
            )],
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
                // And located: at the key blamed, or the object lacking it.
                let text = doc.to_string();
                let l = e.location().ok_or_else(|| TestCaseError::fail(format!("{e}: not located")))?;
                let line = text.lines().nth(l.line - 1).unwrap_or_default();
                let here: String = line.chars().skip(l.column - 1).collect();
                let last = key.rsplit('.').next().unwrap_or_default();
                let name = last.split('[').next().unwrap_or_default();
                prop_assert!(
                    here.starts_with('{') || here.starts_with(&format!("\"{name}\"")) || last.ends_with(']'),
                    "{e}: at {l}: {here}"
                );
            }
        }
    }
}
