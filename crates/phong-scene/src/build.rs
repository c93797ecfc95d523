//! From a checked [`SceneFile`] to the renderer's [`Scene`]: files read, materials
//! resolved, meshes transformed to world space.
//!
//! The choices below are the llvmpipe harness's, so one file renders the same on both:
//!
//! - Built-in names: `phong_lighting::Material::named` (case-insensitive, `-`, `_` and
//!   space alike).
//! - `{"mtl", "name"}` and the OBJ's own `mtllib`/`usemtl`: `phong-mtl`'s reading of the
//!   file with the policy `phong_mtl::MtlDefaults::SceneFormat` (missing `Ka`/`Kd`/`Ks`
//!   are 0, `Ke` dropped: the format has no emission); `illum` 0 is the unlit colour
//!   `Kd`, 1 drops the specular term, 3 and up are treated as 2.
//! - No `material` key: the OBJ's own materials, run by run; faces before the first
//!   `usemtl`, names no library defines, and generated meshes get the default grey
//!   (`Material::DEFAULT`: ka 0.2, kd 0.8, ks 0, n 1).
//! - `computed` normals: per OBJ `v`, the normalised weighted sum of the unit normals of
//!   the faces around it (`weighting`, default `uniform`: the lecture's sum), computed once
//!   from the world-space mesh.
//! - `crease_deg` (with `computed` normals): the world-space mesh goes through
//!   `phong_math::split_creases` first, so each smooth fan around a vertex (faces joined
//!   by edges whose dihedral angle is at most `crease_deg`) gets its own vertex and normal.
//! - `file` normals: each corner's `vn`; vertices are split on (`v`, `vn`) pairs, and a
//!   corner without a `vn` (or with a zero one) gets the computed normal of its `v` (with
//!   the object's `weighting`).
//!   Generators: the exact sphere normal.
//! - Transform `p' = T + Rz·Ry·Rx·(s·p)`, applied in f64 (`phong_raster::Transform`).
//!
//! Files are read through the caller's resolver (a path → bytes function), never
//! directly, so a scene builds without a file system; each is asked for once.

use std::collections::HashMap;
use std::io;
use std::path::{Path, PathBuf};

use glam::Vec3;
use phong_lighting::{Illum, Material, closest_material_names};
use phong_math::NormalWeighting;
use phong_mtl::{MtlDefaults, ObjModel, ObjOptions, Strictness};
use phong_raster::{MaterialRun, Mesh, Scene, Transform};

use crate::error::{ErrorKind, SceneError};
use crate::json::quoted as quote;
use crate::{
    LoadedScene, MaterialSpec, MeshSpec, NormalsName, ObjectReport, ObjectSpec, SceneFile,
};
use phong_output::describe_io;

fn err(file: &SceneFile, kind: ErrorKind, key: &str, message: impl Into<String>) -> SceneError {
    SceneError::new(kind, &file.file, key, message)
}

/// The built-in material `name` (`phong_lighting::Material::named`: case-insensitive,
/// `-`, `_` and space alike), or a message suggesting the closest names.
///
/// ```
/// assert!(phong_scene::builtin_material("Polished-Bronze").is_ok());
/// let e = phong_scene::builtin_material("rubyy").unwrap_err();
/// assert!(e.contains("did you mean \"ruby\"?"), "{e}");
/// ```
///
/// # Errors
/// An unknown name; the message lists up to three close names.
pub fn builtin_material(name: &str) -> Result<Material, String> {
    Material::named(name).ok_or_else(|| {
        let near = closest_material_names(name, 3);
        let quoted: Vec<String> = near.iter().map(|n| quote(n)).collect();
        let hint = match quoted.split_last() {
            None => String::new(),
            Some((last, [])) => format!("; did you mean {last}?"),
            Some((last, rest)) => format!("; did you mean {} or {last}?", rest.join(", ")),
        };
        format!(
            "unknown built-in material {}{hint} (`phong materials` shows all of them)",
            quote(name)
        )
    })
}

/// Whether a resolver's error means "there is no such file" (a folder is not a file).
fn is_missing(e: &io::Error) -> bool {
    matches!(
        e.kind(),
        io::ErrorKind::NotFound | io::ErrorKind::IsADirectory
    )
}

/// How the scene format reads OBJ files: `phong-mtl`'s defaults, except for the materials,
/// which follow the format (see [`mtl_material`]).
fn obj_options() -> ObjOptions {
    ObjOptions {
        mtl_defaults: MtlDefaults::SceneFormat,
        ..ObjOptions::default()
    }
}

/// An MTL material as the scene format reads it: [`MtlDefaults::SceneFormat`], the
/// llvmpipe harness's choices where the format doc is silent:
///
/// ```text
/// ka, kd, ks ← Ka, Kd, Ks (RGB); a missing statement, or an `xyz`/`spectral` colour, → 0
/// n ← Ns, missing → 1;  ke ← 0 (Ke is ignored: the format has no emission)
/// illum 0 → unlit Kd, 1 → no specular, 2 or missing → full Phong, 3 and up → 2
/// ```
///
/// `MtlMaterial::to_material` (`MtlDefaults::Grey`) fills missing statements with the
/// default grey and keeps `Ke` instead. The notes are `phong-mtl`'s warnings.
pub(crate) fn mtl_material(raw: &phong_mtl::MtlMaterial) -> (Material, Vec<String>) {
    let (m, warnings) = raw.to_material_with(MtlDefaults::SceneFormat);
    (m, warnings.iter().map(ToString::to_string).collect())
}

/// The files of one build: the resolver, and the OBJ models already read (an OBJ used by
/// several objects is read once).
struct Files<R> {
    read: R,
    models: HashMap<PathBuf, ObjModel>,
}

impl<R: FnMut(&Path) -> io::Result<Vec<u8>>> Files<R> {
    /// The OBJ model at `path` (written as `written` in the scene), read with its material
    /// libraries (a `mtllib` is resolved against the OBJ's folder); the message names the
    /// file (and the line, from `phong-mtl`).
    fn obj(&mut self, path: &Path, written: &str) -> Result<&ObjModel, (ErrorKind, String)> {
        if !self.models.contains_key(path) {
            let name = path.display().to_string();
            let bytes = (self.read)(path).map_err(|e| {
                if is_missing(&e) {
                    (
                        ErrorKind::Asset,
                        format!(
                            "OBJ file {} not found (paths are relative to the scene file)",
                            quote(written)
                        ),
                    )
                } else {
                    (
                        ErrorKind::Asset,
                        format!("{name}: cannot read: {}", describe_io(&e)),
                    )
                }
            })?;
            let dir = path.parent().unwrap_or(Path::new(""));
            let read = &mut self.read;
            let model =
                phong_mtl::parse_obj(&bytes, &name, &obj_options(), |lib| read(&dir.join(lib)))
                    .map_err(|e| (ErrorKind::Asset, e.to_string()))?;
            self.models.insert(path.to_path_buf(), model);
        }
        self.models
            .get(path)
            .ok_or((ErrorKind::Asset, "internal: OBJ cache".to_owned()))
    }

    /// The MTL library at `path` (written as `written`).
    fn mtl(&mut self, path: &Path, written: &str) -> Result<phong_mtl::MtlLibrary, String> {
        let name = path.display().to_string();
        let bytes = (self.read)(path).map_err(|e| {
            if is_missing(&e) {
                format!(
                    "MTL file {} not found (paths are relative to the scene file)",
                    quote(written)
                )
            } else {
                // The wording of `phong_mtl::load_mtl`.
                format!("{name}: cannot read: {e}")
            }
        })?;
        phong_mtl::parse_mtl(&bytes, &name, Strictness::default()).map_err(|e| e.to_string())
    }
}

/// [`SceneFile::build`].
pub(crate) fn build<R>(
    file: SceneFile,
    override_material: Option<Material>,
    read: R,
) -> Result<LoadedScene, SceneError>
where
    R: FnMut(&Path) -> io::Result<Vec<u8>>,
{
    let mut files = Files {
        read,
        models: HashMap::new(),
    };
    let mut scene = Scene {
        camera: file.camera.to_camera(),
        background: file.background.as_vec3(),
        ambient: file.ambient.as_vec3(),
        lights: file.lights.iter().map(|l| l.to_f32()).collect(),
        materials: Vec::new(),
        meshes: Vec::new(),
    };
    let mut objects = Vec::new();
    let mut warnings = file.notes();
    for object in &file.objects {
        let (mut mesh, materials, mut notes, split_vertices) =
            object_mesh(&file, object, override_material, &mut files)?;
        let first = u32::try_from(scene.materials.len()).unwrap_or(u32::MAX);
        if mesh.runs.is_empty() && !mesh.triangles.is_empty() {
            // An empty list means material 0 *of the scene*: make this object's own explicit.
            let count = u32::try_from(mesh.triangles.len()).unwrap_or(u32::MAX);
            mesh.runs.push(MaterialRun {
                first: 0,
                count,
                material: 0,
            });
        }
        for run in &mut mesh.runs {
            run.material += first;
        }
        if mesh.triangles.is_empty() {
            notes.push(format!(
                "{}: {}: the mesh has no faces; nothing drawn",
                file.file, object.key
            ));
        }
        objects.push(ObjectReport {
            key: object.key.clone(),
            label: object.mesh.label(),
            vertices: mesh.positions.len(),
            triangles: mesh.triangles.len(),
            normals: object.normals,
            split_vertices,
            materials: materials.clone(),
        });
        scene
            .materials
            .extend(materials.into_iter().map(|(_, m)| m));
        scene.meshes.push(mesh);
        warnings.append(&mut notes);
    }
    let options = file.render_options();
    Ok(LoadedScene {
        file,
        scene,
        options,
        objects,
        warnings,
    })
}

/// An object's mesh, its materials, the notes about it, and the vertices the crease split
/// added.
type ObjectParts = (Mesh, Vec<(String, Material)>, Vec<String>, usize);

fn object_mesh<R: FnMut(&Path) -> io::Result<Vec<u8>>>(
    file: &SceneFile,
    object: &ObjectSpec,
    override_material: Option<Material>,
    files: &mut Files<R>,
) -> Result<ObjectParts, SceneError> {
    let key = &object.key;
    let mut notes = Vec::new();
    // The object's material: `None` means "the OBJ's own".
    let material: Option<(String, Material)> = match (override_material, &object.material) {
        (Some(m), _) => Some(("--material".to_owned(), m)),
        (None, None) => None,
        (None, Some(MaterialSpec::Builtin(name))) => {
            let m = builtin_material(name).map_err(|msg| {
                err(
                    file,
                    ErrorKind::UnknownMaterial,
                    &format!("{key}.material"),
                    msg,
                )
            })?;
            Some((format!("built-in {}", quote(&name.to_lowercase())), m))
        }
        (
            None,
            Some(MaterialSpec::Inline {
                ka,
                kd,
                ks,
                shininess,
            }),
        ) => Some((
            "inline".to_owned(),
            Material {
                ka: ka.as_vec3(),
                kd: kd.as_vec3(),
                ks: ks.as_vec3(),
                ke: Vec3::ZERO,
                shininess: *shininess as f32,
                illum: Illum::Specular,
            },
        )),
        (
            None,
            Some(MaterialSpec::Mtl {
                path,
                written,
                name,
            }),
        ) => {
            let mkey = format!("{key}.material.mtl");
            let lib = files
                .mtl(path, written)
                .map_err(|m| err(file, ErrorKind::Asset, &mkey, m))?;
            notes.extend(lib.warnings.iter().map(ToString::to_string));
            let Some(mtl) = lib.get(name) else {
                let names: Vec<String> = lib.materials.iter().map(|m| quote(&m.name)).collect();
                return Err(err(
                    file,
                    ErrorKind::Asset,
                    &format!("{key}.material.name"),
                    format!(
                        "no material {} in {} (it has: {})",
                        quote(name),
                        quote(written),
                        names.join(", ")
                    ),
                ));
            };
            let (m, more) = mtl_material(mtl);
            notes.extend(more);
            Some((format!("{} from {}", quote(name), quote(written)), m))
        }
    };

    let grey = || ("default grey".to_owned(), Material::DEFAULT);
    let (mut mesh, materials) = match &object.mesh {
        MeshSpec::Icosphere { level } => {
            let mut m = phong_raster::icosphere(*level);
            if object.normals == NormalsName::Computed {
                m.normals = None;
            }
            m.runs.clear();
            (m, vec![material.unwrap_or_else(grey)])
        }
        MeshSpec::UvSphere { rings, segments } => {
            let mut m = phong_raster::uv_sphere(*rings, *segments);
            if object.normals == NormalsName::Computed {
                m.normals = None;
            }
            m.runs.clear();
            (m, vec![material.unwrap_or_else(grey)])
        }
        MeshSpec::Obj { path, written } => {
            let pkey = format!("{key}.mesh.path");
            let model = files
                .obj(path, written)
                .map_err(|(kind, m)| err(file, kind, &pkey, m))?;
            notes.extend(model.warnings.iter().map(ToString::to_string));
            let missing = corners_without_normals(model);
            if object.normals == NormalsName::File && missing > 0 {
                notes.push(format!(
                    "{}: {key}: normals \"file\": {missing} of {} corners have no usable vn; computed normals there",
                    file.file,
                    3 * model.triangles.len()
                ));
            }
            obj_mesh(model, object, material)
        }
    };
    let t = object.transform;
    Transform {
        scale: t.scale,
        rotate_deg: t.rotate_deg,
        translate: t.translate,
    }
    .apply(&mut mesh);
    // Computed normals once, at load, rather than in every frame that needs
    // them: the renderer's own `vertex_normals` call, on the same (already
    // transformed) positions, so the images are unchanged. With an index out
    // of range the mesh is left as it is, and rendering reports the index.
    let mut split_vertices = 0;
    if mesh.normals.is_none() {
        if let Some(deg) = object.crease_deg {
            split_vertices = split_hard_edges(&mut mesh, deg);
        }
        let _unchanged_on_error = mesh.compute_normals(object.weighting);
    }
    Ok((mesh, materials, notes, split_vertices))
}

/// Duplicates the vertices of `mesh` along its edges sharper than `crease_deg` degrees
/// (`phong_math::split_creases`, the threshold kept in `f64`); returns how many vertices
/// were added. Triangles keep their count and order, so the material runs still apply.
/// With an index out of range the mesh is left as it is (rendering reports the index).
fn split_hard_edges(mesh: &mut Mesh, crease_deg: f64) -> usize {
    let wide: Vec<glam::DVec3> = mesh.positions.iter().map(|p| p.as_dvec3()).collect();
    let Ok(split) = phong_math::f64::split_creases(&wide, &mesh.triangles, crease_deg.to_radians())
    else {
        return 0;
    };
    let added = split.source.len() - mesh.positions.len();
    // The copies get the f32 positions they copy, bit for bit.
    mesh.positions = split
        .source
        .iter()
        .map(|&i| mesh.positions[i as usize])
        .collect();
    mesh.triangles = split.triangles;
    added
}

/// The mesh and materials of an OBJ model for one object.
fn obj_mesh(
    model: &ObjModel,
    object: &ObjectSpec,
    material: Option<(String, Material)>,
) -> (Mesh, Vec<(String, Material)>) {
    let count = u32::try_from(model.triangles.len()).unwrap_or(u32::MAX);
    let (runs, materials) = match material {
        Some(m) => (
            vec![MaterialRun {
                first: 0,
                count,
                material: 0,
            }],
            vec![m],
        ),
        None => {
            // Material 0 is the default grey; the OBJ's materials follow it.
            let mut materials = vec![("default grey".to_owned(), Material::DEFAULT)];
            materials.extend(model.materials.iter().map(|(n, m)| (quote(n), *m)));
            let runs = model
                .runs
                .iter()
                .map(|r| MaterialRun {
                    first: r.first,
                    count: r.count,
                    material: r.material.map_or(0, |i| i + 1),
                })
                .collect();
            (runs, materials)
        }
    };
    let mesh = match object.normals {
        NormalsName::Computed => Mesh {
            positions: model.positions.clone(),
            normals: None,
            triangles: model.triangles.clone(),
            runs,
        },
        NormalsName::File => split_file_normals(model, runs, object.weighting),
    };
    (mesh, materials)
}

/// Whether `n` indexes a usable normal of `model` (finite and not zero).
fn usable_normal(model: &ObjModel, n: Option<u32>) -> Option<u32> {
    n.filter(|&i| {
        model
            .normals
            .get(i as usize)
            .is_some_and(|v| v.is_finite() && *v != Vec3::ZERO)
    })
}

/// Corners of `model` without a usable `vn`.
fn corners_without_normals(model: &ObjModel) -> usize {
    let corners = 3 * model.triangles.len();
    let with: usize = model
        .normal_indices
        .iter()
        .map(|c| {
            c.iter()
                .filter(|n| usable_normal(model, **n).is_some())
                .count()
        })
        .sum();
    corners - with.min(corners)
}

/// Vertices split on (`v`, `vn`) pairs; corners without a usable `vn` keep the computed
/// normal of their `v` (weighted by `weighting`).
fn split_file_normals(
    model: &ObjModel,
    runs: Vec<MaterialRun>,
    weighting: NormalWeighting,
) -> Mesh {
    let computed = phong_math::vertex_normals(&model.positions, &model.triangles, weighting)
        .unwrap_or_else(|_| vec![Vec3::ZERO; model.positions.len()]);
    let mut index: HashMap<(u32, Option<u32>), u32> = HashMap::new();
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut triangles = Vec::with_capacity(model.triangles.len());
    for (t, tri) in model.triangles.iter().enumerate() {
        let corners = model.normal_indices.get(t).copied().unwrap_or([None; 3]);
        let mut out = [0u32; 3];
        for k in 0..3 {
            let v = tri[k];
            let vn = usable_normal(model, corners[k]);
            out[k] = *index.entry((v, vn)).or_insert_with(|| {
                positions.push(
                    model
                        .positions
                        .get(v as usize)
                        .copied()
                        .unwrap_or(Vec3::ZERO),
                );
                let n = match vn {
                    Some(n) => model.normals[n as usize].normalize_or_zero(),
                    None => computed.get(v as usize).copied().unwrap_or(Vec3::ZERO),
                };
                normals.push(n);
                u32::try_from(positions.len() - 1).unwrap_or(u32::MAX)
            });
        }
        triangles.push(out);
    }
    Mesh {
        positions,
        normals: Some(normals),
        triangles,
        runs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use phong_lighting::Material;
    use phong_mtl::parse_mtl;

    /// A resolver with no files.
    fn none(path: &Path) -> io::Result<Vec<u8>> {
        Err(io::Error::new(
            io::ErrorKind::NotFound,
            path.display().to_string(),
        ))
    }

    fn scene(objects: &str) -> SceneFile {
        let text = format!(
            r#"{{"resolution": [32, 32],
               "camera": {{"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 10}},
               "objects": {objects}}}"#
        );
        SceneFile::parse(&text, "t.json", Path::new("")).expect("test scene parses")
    }

    fn raw(text: &str) -> phong_mtl::MtlMaterial {
        parse_mtl(text.as_bytes(), "t.mtl", Strictness::Lenient)
            .expect("valid MTL")
            .materials
            .remove(0)
    }

    #[test]
    fn mtl_defaults_are_the_harness_ones_not_the_grey() {
        let (m, notes) = mtl_material(&raw("newmtl m\nKe 1 1 1\n"));
        assert_eq!(
            (m.ka, m.kd, m.ks),
            (Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
            "missing Ka Kd Ks are 0"
        );
        assert_eq!(m.ke, Vec3::ZERO, "Ke is ignored");
        assert_eq!(m.shininess, 1.0, "missing Ns is 1");
        assert_eq!(m.illum, Illum::Specular, "missing illum is full Phong");
        assert!(notes.is_empty(), "nothing to say");
        let (m, _) = mtl_material(&raw("newmtl m\nKa 0.5\nKd 0.1 0.2 0.3\nNs 40\nillum 1\n"));
        assert_eq!(m.ka, Vec3::splat(0.5), "Ka r means r r r");
        assert_eq!(m.kd, Vec3::new(0.1, 0.2, 0.3), "Kd");
        assert_eq!(
            (m.shininess, m.illum),
            (40.0, Illum::Diffuse),
            "Ns and illum 1"
        );
        assert_eq!(
            mtl_material(&raw("newmtl m\nillum 0\n")).0.illum,
            Illum::Color,
            "illum 0"
        );
        assert_eq!(
            mtl_material(&raw("newmtl m\nillum 5\n")).0.illum,
            Illum::Specular,
            "illum 5 → 2"
        );
        let (m, notes) = mtl_material(&raw("newmtl m\nKd xyz 0.5 0.5 0.5\n"));
        assert_eq!(
            m.kd,
            Vec3::ZERO,
            "an XYZ colour is not read, as in the harness"
        );
        assert_eq!(notes.len(), 1, "and that is said");
    }

    #[test]
    fn an_objs_own_materials_follow_the_scene_format_and_say_so() {
        let dir = std::env::temp_dir().join(format!("phong-cli-world-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("scratch folder");
        std::fs::write(
            dir.join("m.obj"),
            "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl x\nf 1 2 3\n",
        )
        .expect("OBJ");
        std::fs::write(
            dir.join("m.mtl"),
            "newmtl x\nKd xyz 0.5 0.5 0.5\nKe 1 1 1\n",
        )
        .expect("MTL");
        let mut files = Files {
            read: crate::read_file,
            models: HashMap::new(),
        };
        let model = files.obj(&dir.join("m.obj"), "m.obj").expect("loads");
        let (name, m) = &model.materials[0];
        assert_eq!(name, "x", "name");
        assert_eq!(
            (m.ka, m.kd, m.ks, m.ke),
            (Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
            "missing and XYZ colours are 0, Ke ignored"
        );
        let said: Vec<String> = model.warnings.iter().map(ToString::to_string).collect();
        assert!(
            said.iter()
                .any(|w| w.contains("not read by the scene format")),
            "the warning says what was done: {said:?}"
        );
        assert!(
            !said.iter().any(|w| w.contains("converted")),
            "and not what was not: {said:?}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn each_object_keeps_its_own_material() {
        let f = scene(
            r#"[{"mesh": {"generator": "icosphere", "level": 0}, "material": "ruby"},
                {"mesh": {"generator": "uv-sphere", "rings": 3, "segments": 4}, "material": "jade"},
                {"mesh": {"generator": "icosphere", "level": 0}}]"#,
        );
        let w = f.clone().build(None, none).expect("builds");
        let material_of = |mesh: usize| {
            let run = w.scene.meshes[mesh].runs[0];
            w.scene.materials[run.material as usize]
        };
        assert_eq!(
            Some(material_of(0)),
            Material::named("ruby"),
            "first object"
        );
        assert_eq!(
            Some(material_of(1)),
            Material::named("jade"),
            "second object, not material 0"
        );
        assert_eq!(
            material_of(2),
            Material::DEFAULT,
            "generated mesh without material: default grey"
        );
        assert_eq!(
            w.scene.meshes[1].triangles.len(),
            2 * 4 * 2,
            "uv-sphere 3×4: 2·S·(R−1) triangles"
        );
        let m = &w.scene.meshes[0];
        let expected = phong_math::vertex_normals(
            &m.positions,
            &m.triangles,
            phong_math::NormalWeighting::Uniform,
        )
        .expect("indices in range");
        assert_eq!(
            m.normals.as_deref(),
            Some(&expected[..]),
            "computed normals are computed once, at load, exactly as the renderer would"
        );
    }

    #[test]
    fn file_normals_of_generators_are_exact_and_rotated() {
        let f = scene(
            r#"[{"mesh": {"generator": "icosphere", "level": 1}, "normals": "file",
                 "transform": {"scale": 2, "rotate_deg": [0, 90, 0], "translate": [1, 0, 0]}}]"#,
        );
        let w = f.clone().build(None, none).expect("builds");
        let m = &w.scene.meshes[0];
        let normals = m.normals.as_ref().expect("file normals");
        // Exact sphere normals: (p − T)/s after the transform, to f32 rounding.
        const TOL: f32 = 1e-6;
        for (p, n) in m.positions.iter().zip(normals) {
            let expected = (*p - Vec3::X) / 2.0;
            assert!((expected - *n).abs().max_element() < TOL, "{p} {n}");
        }
    }

    #[test]
    fn material_override_and_unknown_names() {
        let f = scene(r#"[{"mesh": {"generator": "icosphere", "level": 0}, "material": "ruby"}]"#);
        let w = f
            .clone()
            .build(builtin_material("Polished_Gold").ok(), none)
            .expect("builds");
        assert_eq!(
            Some(w.scene.materials[0]),
            Material::named("polished gold"),
            "--material wins"
        );
        let e = builtin_material("gld").expect_err("unknown name");
        assert!(e.contains("did you mean \"gold\""), "{e}");
        let f = scene(r#"[{"mesh": {"generator": "icosphere", "level": 0}, "material": "rubyy"}]"#);
        let e = f.clone().build(None, none).expect_err("unknown name");
        assert_eq!(
            e.to_string(),
            "t.json: key 'objects[0].material': unknown built-in material \"rubyy\"; did you mean \"ruby\"? \
             (`phong materials` shows all of them)",
            "names the key"
        );
    }

    /// Two triangles sharing an edge; the shared corner 0 has a different `vn` in each.
    const SPLIT_OBJ: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 1 1\n\
                             f 1//1 2//1 3//1\nf 2 4 3\n";

    #[test]
    fn file_normals_split_on_v_vn_pairs_and_fall_back_to_computed() {
        let mut asked = Vec::new();
        let mut serve = |p: &Path| {
            asked.push(p.to_path_buf());
            if p == Path::new("q.obj") {
                Ok(SPLIT_OBJ.as_bytes().to_vec())
            } else {
                none(p)
            }
        };
        let f = scene(r#"[{"mesh": {"path": "q.obj"}, "normals": "file"}]"#);
        let w = f.build(None, &mut serve).expect("builds");
        let m = &w.scene.meshes[0];
        // Corners: (1,vn1) (2,vn1) (3,vn1) | (2,-) (4,-) (3,-): 6 distinct (v, vn) pairs.
        assert_eq!(m.positions.len(), 6, "split on (v, vn)");
        let n = m.normals.as_ref().expect("normals");
        assert!(n[..3].iter().all(|n| *n == Vec3::Z), "the file's vn");
        assert!(
            n[3..].iter().all(|n| *n == Vec3::Z),
            "computed normals of a flat quad"
        );
        assert!(
            w.warnings
                .iter()
                .any(|w| w.contains("3 of 6 corners have no usable vn")),
            "{:?}",
            w.warnings
        );
        let f = scene(r#"[{"mesh": {"path": "q.obj"}}]"#);
        let w = f.build(None, &mut serve).expect("builds");
        assert_eq!(
            w.scene.meshes[0].positions.len(),
            4,
            "computed: one vertex per v"
        );
        assert!(
            w.warnings.is_empty(),
            "no note without file normals: {:?}",
            w.warnings
        );
        let f = scene(r#"[{"mesh": {"path": "q.obj"}}, {"mesh": {"path": "q.obj"}}]"#);
        f.build(None, &mut serve).expect("builds");
        assert_eq!(
            asked,
            [Path::new("q.obj"); 3],
            "one read per build (three builds), however many objects use the OBJ"
        );
    }

    #[test]
    fn bounding_sphere_of_the_built_world() {
        let f = scene(
            r#"[{"mesh": {"generator": "icosphere", "level": 2}, "transform": {"scale": 3, "translate": [1, 2, 3]}}]"#,
        );
        let w = f.clone().build(None, none).expect("builds");
        let (c, r) = w.bounding_sphere().expect("vertices");
        // The bounding box of an icosphere is symmetric: centre T, radius 3 (f32 positions).
        const TOL: f64 = 1e-5;
        assert!((c - DVec3::new(1.0, 2.0, 3.0)).length() < TOL, "{c}");
        assert!((r - 3.0).abs() < TOL, "{r}");
    }
}
