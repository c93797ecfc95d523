//! Writing a [`SceneFile`] back as a scene file (`phong render --save-scene`).

use glam::DVec3;
use serde_json::{Value, json};

use phong_lighting::f64 as p64;

use crate::{MaterialSpec, MeshSpec, SceneFile};

fn v3(v: DVec3) -> Value {
    json!([v.x, v.y, v.z])
}

/// The scene as JSON text in the scene format, every key written out, ending in a newline.
///
/// Paths are written as they were given ([`MeshSpec::Obj::written`](MeshSpec::Obj), so
/// the text is to be saved beside the original scene for them to resolve). Numbers are
/// written in the shortest form that reads back to the same `f64`, so
/// [`SceneFile::parse`] of the text gives back `file` (its `file` and `base_dir` aside)
/// and the same image.
///
/// ```
/// # fn main() -> Result<(), phong_scene::SceneError> {
/// let text = r#"{"resolution": [32, 24],
///   "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0],
///              "fovy_deg": 45, "near": 0.1, "far": 100},
///   "objects": [{"mesh": {"generator": "icosphere", "level": 1}, "material": "jade"}]}"#;
/// let file = phong_scene::SceneFile::parse(text, "s.json", "".as_ref())?;
/// let saved = phong_scene::save(&file);
/// assert!(saved.contains("\"shading\": \"phong\""), "defaults are written out");
/// assert_eq!(phong_scene::SceneFile::parse(&saved, "s.json", "".as_ref())?, file);
/// # Ok(())
/// # }
/// ```
pub fn save(file: &SceneFile) -> String {
    let c = &file.camera;
    let lights: Vec<Value> = file
        .lights
        .iter()
        .map(|l| match *l {
            p64::Light::Point { position, intensity } => {
                json!({"type": "point", "position": v3(position), "intensity": v3(intensity)})
            }
            p64::Light::Directional { to_light, intensity } => {
                json!({"type": "directional", "direction_to_light": v3(to_light), "intensity": v3(intensity)})
            }
            // A light type newer than the format: written so that loading
            // the saved file fails with a message naming it.
            _ => json!({"type": format!("unsupported: {l:?}")}),
        })
        .collect();
    let objects: Vec<Value> = file
        .objects
        .iter()
        .map(|o| {
            let mesh = match &o.mesh {
                MeshSpec::Obj { written, .. } => json!({"path": written}),
                MeshSpec::Icosphere { level } => json!({"generator": "icosphere", "level": level}),
                MeshSpec::UvSphere { rings, segments } => {
                    json!({"generator": "uv-sphere", "rings": rings, "segments": segments})
                }
            };
            let mut obj = serde_json::Map::new();
            obj.insert("mesh".into(), mesh);
            if let Some(m) = &o.material {
                let m = match m {
                    MaterialSpec::Builtin(name) => json!(name),
                    MaterialSpec::Mtl { written, name, .. } => json!({"mtl": written, "name": name}),
                    MaterialSpec::Inline { ka, kd, ks, shininess } => {
                        json!({"ka": v3(*ka), "kd": v3(*kd), "ks": v3(*ks), "shininess": shininess})
                    }
                };
                obj.insert("material".into(), m);
            }
            let t = &o.transform;
            obj.insert(
                "transform".into(),
                json!({"scale": t.scale, "rotate_deg": v3(t.rotate_deg), "translate": v3(t.translate)}),
            );
            obj.insert("normals".into(), json!(o.normals.as_str()));
            obj.insert("weighting".into(), json!(o.weighting.name()));
            if let Some(deg) = o.crease_deg {
                obj.insert("crease_deg".into(), json!(deg));
            }
            Value::Object(obj)
        })
        .collect();
    let doc = json!({
        "resolution": [file.resolution.width, file.resolution.height],
        "background": v3(file.background),
        "camera": {"eye": v3(c.eye), "target": v3(c.target), "up": v3(c.up),
                   "fovy_deg": c.fovy_deg, "near": c.near, "far": c.far},
        "ambient": v3(file.ambient),
        "lights": lights,
        "shading": file.shading.name(),
        "specular": file.specular.name(),
        "objects": objects,
    });
    let mut doc = doc;
    if let (Some(b), Value::Object(top)) = (file.shading.budget(), &mut doc) {
        top.insert("adaptive_budget".into(), json!(b.lsb()));
    }
    let mut s = serde_json::to_string_pretty(&doc).unwrap_or_default();
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn written_scene_parses_back_to_the_same() {
        let text = include_str!("../../../scenes/multi_objects.json");
        let a = SceneFile::parse(text, "a.json", Path::new("d")).expect("example scene parses");
        let b =
            SceneFile::parse(&save(&a), "a.json", Path::new("d")).expect("written scene parses");
        assert_eq!(a, b, "round trip keeps every value");
    }
}
