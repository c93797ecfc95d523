//! The page's state: one scene in the scene-file format, the renderer's scene
//! built from it, and the RGBA8 buffers the canvas shows.
//!
//! Everything the controls change is written into a [`SceneFile`] first
//! (camera, light, material as inline `ka`/`kd`/`ks`/`shininess`, mesh,
//! shading, specular model) and the renderer's [`Scene`] is derived from it
//! with the same conversions `phong-scene` uses when it builds a file, so
//! [`App::scene_json`] is always a scene that `phong render` draws to the same
//! pixels (the browser test checks exactly that). The one control the format
//! cannot express is the crease angle ([`App::set_crease`]), applied to the
//! built mesh afterwards.

use std::f64::consts::PI;
use std::io;
use std::path::{Path, PathBuf};

use glam::{DVec3, Vec3};
use phong_lighting::f64 as p64;
use phong_lighting::{Illum, Material, SpecularModel, builtin_materials};
use phong_raster::{Mesh, RenderOptions, Renderer, Scene, Shading};
use phong_scene::{
    MAX_UV_RINGS, MAX_UV_SEGMENTS, MaterialSpec, MeshSpec, SceneFile, TransformSpec,
};

/// The scene the page starts with: a low-polygon sphere, one white point light.
const START: &str = r#"{
  "resolution": [640, 480],
  "background": [0.05, 0.06, 0.08],
  "camera": {"eye": [0.0, 0.0, 3.2], "target": [0.0, 0.0, 0.0], "up": [0.0, 1.0, 0.0],
             "fovy_deg": 40.0, "near": 0.1, "far": 50.0},
  "ambient": [0.3, 0.3, 0.3],
  "lights": [{"type": "point", "position": [2.5, 2.5, 3.5], "intensity": [1.0, 1.0, 1.0]}],
  "shading": "phong",
  "specular": "reflection",
  "objects": [{"mesh": {"generator": "icosphere", "level": 2}, "material": "gold"}]
}"#;

/// Most panels drawn at once (the side-by-side figure: flat, Gouraud, Phong).
pub const PANELS: usize = 3;

/// Largest icosphere level offered (20·4⁶ = 81,920 triangles).
pub const MAX_ICOSPHERE_LEVEL: u32 = 6;

/// Largest canvas side the page asks for.
pub const MAX_CANVAS_SIDE: u32 = 2048;

/// A model embedded in the page (no file system in a browser): the OBJ and
/// the MTL files it names.
#[derive(Clone, Copy, Debug)]
pub struct Model {
    /// The name shown in the mesh menu.
    pub name: &'static str,
    /// The OBJ's file name, as the scene file writes it.
    pub file: &'static str,
    /// Its bytes.
    pub obj: &'static [u8],
    /// The MTL libraries it names: (file name, bytes).
    pub mtl: &'static [(&'static str, &'static [u8])],
}

/// The models of the mesh menu: the repository's Stanford bunny (public
/// domain) and two meshes from trimesh's test models (MIT licence; the
/// notice is in `models/LICENSE-trimesh.md`).
pub const MODELS: [Model; 3] = [
    Model {
        name: "Stanford bunny (3,674 triangles)",
        file: "bunny.obj",
        obj: include_bytes!("../../phong-cli/scenes/bunny.obj"),
        mtl: &[],
    },
    Model {
        name: "rabbit, Wings 3D (1,252 triangles)",
        file: "rabbit.obj",
        obj: include_bytes!("../models/rabbit.obj"),
        mtl: &[("rabbit.mtl", include_bytes!("../models/rabbit.mtl"))],
    },
    Model {
        name: "fuze bottle, MeshLab (1,000 triangles)",
        file: "fuze.obj",
        obj: include_bytes!("../models/fuze.obj"),
        mtl: &[("fuze.obj.mtl", include_bytes!("../models/fuze.obj.mtl"))],
    },
];

/// The mesh menu's choices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshChoice {
    /// `icosphere(level)`, level 0 ..= [`MAX_ICOSPHERE_LEVEL`].
    Icosphere(u32),
    /// `uv_sphere(rings, segments)`, within the scene format's limits.
    UvSphere(u32, u32),
    /// `MODELS[i]`, scaled and centred to the unit sphere.
    Model(usize),
}

/// The page's whole state. Every setter checks its input and leaves the
/// state unchanged on error; nothing panics on what a page passes in.
#[derive(Debug)]
pub struct App {
    /// What the controls say, in the scene-file format.
    spec: SceneFile,
    /// The renderer's scene, derived from `spec` (and the crease angle).
    scene: Scene,
    /// The object's mesh as built from `spec`, before crease splitting.
    built: Mesh,
    renderer: Renderer,
    /// Index into `builtin_materials()`.
    material: usize,
    /// Multipliers of the built-in material's `ka`, `kd`, `ks`, and the exponent `n`.
    coefficients: [f64; 4],
    /// Crease angle in degrees; 180 or more = no splitting.
    crease_deg: f64,
    /// One RGBA8 buffer per panel.
    panels: [Vec<u8>; PANELS],
}

/// The built-in material of that name's index (`gold` starts the page).
fn material_index(name: &str) -> usize {
    builtin_materials()
        .iter()
        .position(|b| b.name == name)
        .unwrap_or(0)
}

/// Serves the embedded models' files (`MODELS`: OBJ and MTL) by file name, as the
/// page reads them; anything else does not exist.
///
/// # Errors
/// `NotFound` for a name no model has.
pub fn read_embedded(path: &Path) -> io::Result<Vec<u8>> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    MODELS
        .iter()
        .flat_map(|m| std::iter::once((m.file, m.obj)).chain(m.mtl.iter().copied()))
        .find(|(file, _)| *file == name)
        .map(|(_, bytes)| bytes.to_vec())
        .ok_or_else(|| io::Error::new(io::ErrorKind::NotFound, format!("no file {name}")))
}

/// The material an inline `material` key gives, as `phong-scene` builds it
/// (f64 values rounded to f32 once, no emission, `illum 2`).
fn inline_material(spec: &MaterialSpec) -> Option<Material> {
    match *spec {
        MaterialSpec::Inline {
            ka,
            kd,
            ks,
            shininess,
        } => Some(Material {
            ka: ka.as_vec3(),
            kd: kd.as_vec3(),
            ks: ks.as_vec3(),
            ke: Vec3::ZERO,
            #[expect(clippy::cast_possible_truncation, reason = "the format's f64 → f32")]
            shininess: shininess as f32,
            illum: Illum::Specular,
        }),
        _ => None,
    }
}

/// A point at `distance` in direction (azimuth, elevation) in degrees:
/// azimuth 0 is +z (towards the starting camera), 90 is +x; elevation 90 is +y.
fn direction(azimuth_deg: f64, elevation_deg: f64) -> DVec3 {
    let (az, el) = (azimuth_deg * PI / 180.0, elevation_deg * PI / 180.0);
    DVec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos())
}

/// `Err` unless every value is finite.
fn finite(values: &[f64]) -> Result<(), String> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err("a control sent a value that is not a finite number".into())
    }
}

impl App {
    /// The starting page: a level-2 icosphere in gold, Phong shading, 640×480.
    ///
    /// # Errors
    /// Only if the built-in starting scene failed to build (a bug).
    pub fn new() -> Result<App, String> {
        let spec =
            SceneFile::parse(START, "page.json", Path::new("")).map_err(|e| e.to_string())?;
        let loaded = spec
            .clone()
            .build(None, read_embedded)
            .map_err(|e| e.to_string())?;
        let renderer = Renderer::new(&spec.render_options()).map_err(|e| e.to_string())?;
        let built = loaded.scene.meshes.first().cloned().unwrap_or_default();
        let mut app = App {
            spec,
            scene: loaded.scene,
            built,
            renderer,
            material: material_index("gold"),
            coefficients: [1.0, 1.0, 1.0, 0.0],
            crease_deg: 180.0,
            panels: Default::default(),
        };
        app.coefficients[3] = f64::from(app.builtin().material.shininess);
        app.apply_material();
        Ok(app)
    }

    fn builtin(&self) -> &'static phong_lighting::BuiltinMaterial {
        &builtin_materials()[self.material]
    }

    /// The current shading technique.
    pub fn shading(&self) -> Shading {
        self.spec.shading
    }

    /// Sets the shading technique of the single view.
    pub fn set_shading(&mut self, shading: Shading) {
        self.spec.shading = shading;
    }

    /// Sets the specular model (Phong's reflection vector or Blinn's half vector).
    pub fn set_specular(&mut self, specular: SpecularModel) {
        self.spec.specular = specular;
    }

    /// Resizes the canvas (each panel), 1 ..= [`MAX_CANVAS_SIDE`] per side.
    ///
    /// # Errors
    /// A side of 0 or over the limit.
    pub fn set_size(&mut self, width: u32, height: u32) -> Result<(), String> {
        if !(1..=MAX_CANVAS_SIDE).contains(&width) || !(1..=MAX_CANVAS_SIDE).contains(&height) {
            return Err(format!(
                "canvas size {width}×{height}: each side must be 1 to {MAX_CANVAS_SIDE}"
            ));
        }
        self.spec.resolution = phong_scene::Resolution::new(width, height)?;
        Ok(())
    }

    /// The canvas size of one panel.
    pub fn size(&self) -> (u32, u32) {
        (self.spec.resolution.width, self.spec.resolution.height)
    }

    /// Picks built-in material `index` (of `phong_lighting::builtin_materials()`)
    /// and resets the multipliers to 1 and `n` to the table's exponent.
    ///
    /// # Errors
    /// An index past the table.
    pub fn set_material(&mut self, index: usize) -> Result<(), String> {
        let count = builtin_materials().len();
        if index >= count {
            return Err(format!(
                "material {index}: there are {count} built-in materials"
            ));
        }
        self.material = index;
        self.coefficients = [1.0, 1.0, 1.0, f64::from(self.builtin().material.shininess)];
        self.apply_material();
        Ok(())
    }

    /// The multipliers of the built-in `ka`, `kd`, `ks` (0 ..= 4 each) and the
    /// exponent `n` (0 ..= 10,000): the sliders.
    ///
    /// # Errors
    /// A value that is not finite or out of its range.
    pub fn set_coefficients(&mut self, ka: f64, kd: f64, ks: f64, n: f64) -> Result<(), String> {
        finite(&[ka, kd, ks, n])?;
        if [ka, kd, ks].iter().any(|s| !(0.0..=4.0).contains(s)) || !(0.0..=10_000.0).contains(&n) {
            return Err(format!(
                "coefficients ka×{ka} kd×{kd} ks×{ks} n {n}: multipliers must be 0 to 4, n 0 to 10000"
            ));
        }
        self.coefficients = [ka, kd, ks, n];
        self.apply_material();
        Ok(())
    }

    /// The current material as the renderer sees it.
    pub fn material(&self) -> Material {
        self.scene.materials.first().copied().unwrap_or_default()
    }

    /// Writes the material into the spec (inline) and the scene.
    fn apply_material(&mut self) {
        let m = self.builtin().material;
        let [ka, kd, ks, n] = self.coefficients;
        let spec = MaterialSpec::Inline {
            ka: m.ka.as_dvec3() * ka,
            kd: m.kd.as_dvec3() * kd,
            ks: m.ks.as_dvec3() * ks,
            shininess: n,
        };
        if let Some(material) = inline_material(&spec) {
            for slot in &mut self.scene.materials {
                *slot = material;
            }
        }
        self.spec.objects[0].material = Some(spec);
    }

    /// Replaces the object's mesh.
    ///
    /// # Errors
    /// A level, ring or segment count outside the offered range, an unknown
    /// model, or a model that fails to load (its message).
    pub fn set_mesh(&mut self, choice: MeshChoice) -> Result<(), String> {
        let (mesh, transform) = match choice {
            MeshChoice::Icosphere(level) if level <= MAX_ICOSPHERE_LEVEL => {
                (MeshSpec::Icosphere { level }, TransformSpec::default())
            }
            MeshChoice::Icosphere(level) => {
                return Err(format!(
                    "icosphere level {level}: the page offers 0 to {MAX_ICOSPHERE_LEVEL}"
                ));
            }
            MeshChoice::UvSphere(rings, segments)
                if (2..=MAX_UV_RINGS).contains(&rings)
                    && (3..=MAX_UV_SEGMENTS).contains(&segments) =>
            {
                (
                    MeshSpec::UvSphere { rings, segments },
                    TransformSpec::default(),
                )
            }
            MeshChoice::UvSphere(rings, segments) => {
                return Err(format!(
                    "uv-sphere rings {rings}, segments {segments}: rings must be 2 to \
                     {MAX_UV_RINGS}, segments 3 to {MAX_UV_SEGMENTS}"
                ));
            }
            MeshChoice::Model(i) => {
                let model = MODELS
                    .get(i)
                    .ok_or_else(|| format!("model {i}: there are {} models", MODELS.len()))?;
                let obj = MeshSpec::Obj {
                    path: PathBuf::from(model.file),
                    written: model.file.to_owned(),
                };
                (obj, TransformSpec::default())
            }
        };
        let mut spec = self.spec.clone();
        spec.objects[0].mesh = mesh;
        spec.objects[0].transform = transform;
        let mut loaded = spec
            .clone()
            .build(None, read_embedded)
            .map_err(|e| e.to_string())?;
        if matches!(choice, MeshChoice::Model(_)) {
            // Centre the model and scale it to the unit sphere, in the file's transform.
            let (centre, radius) = loaded
                .bounding_sphere()
                .filter(|(_, r)| *r > 0.0)
                .ok_or("the model has no extent")?;
            spec.objects[0].transform = TransformSpec {
                scale: 1.0 / radius,
                rotate_deg: DVec3::ZERO,
                translate: -centre / radius,
            };
            loaded = spec
                .clone()
                .build(None, read_embedded)
                .map_err(|e| e.to_string())?;
        }
        self.spec = spec;
        self.built = loaded.scene.meshes.first().cloned().unwrap_or_default();
        self.scene = loaded.scene;
        self.apply_material();
        self.apply_crease()
    }

    /// Splits the mesh along edges whose faces meet at more than `degrees`
    /// (`phong_math::split_creases`) and recomputes its normals (uniform
    /// weighting); 180 or more restores the mesh's own normals (exact for
    /// the spheres). Not part of the scene format: [`App::scene_json`] does
    /// not carry it ([`App::crease_active`] says whether it applies).
    ///
    /// # Errors
    /// An angle that is not finite or is not positive.
    pub fn set_crease(&mut self, degrees: f64) -> Result<(), String> {
        finite(&[degrees])?;
        if degrees <= 0.0 {
            return Err(format!("crease angle {degrees}°: it must be positive"));
        }
        self.crease_deg = degrees;
        self.apply_crease()
    }

    /// Whether a crease angle below 180° changes the mesh.
    pub fn crease_active(&self) -> bool {
        self.crease_deg < 180.0
    }

    fn apply_crease(&mut self) -> Result<(), String> {
        let mesh = if self.crease_active() {
            #[expect(clippy::cast_possible_truncation, reason = "an angle in (0, π)")]
            let max_angle = (self.crease_deg * PI / 180.0) as f32;
            let split =
                phong_math::split_creases(&self.built.positions, &self.built.triangles, max_angle)
                    .map_err(|e| e.to_string())?;
            let mut mesh = Mesh {
                positions: split.positions,
                normals: None,
                triangles: split.triangles,
                runs: self.built.runs.clone(),
            };
            mesh.compute_normals(phong_math::NormalWeighting::Uniform)
                .map_err(|e| e.to_string())?;
            mesh
        } else {
            self.built.clone()
        };
        if let Some(slot) = self.scene.meshes.first_mut() {
            *slot = mesh;
        }
        Ok(())
    }

    /// Puts the camera at `distance` (1.2 ..= 20) from the origin, looking at
    /// it, in direction (`yaw`, `pitch`) in degrees (pitch −85 ..= 85).
    ///
    /// # Errors
    /// A value that is not finite or out of range.
    pub fn set_camera(
        &mut self,
        yaw_deg: f64,
        pitch_deg: f64,
        distance: f64,
    ) -> Result<(), String> {
        finite(&[yaw_deg, pitch_deg, distance])?;
        if !(-85.0..=85.0).contains(&pitch_deg) || !(1.2..=20.0).contains(&distance) {
            return Err(format!(
                "camera pitch {pitch_deg}°, distance {distance}: pitch must be −85 to 85, distance 1.2 to 20"
            ));
        }
        let camera = &mut self.spec.camera;
        camera.eye = camera.target + distance * direction(yaw_deg, pitch_deg);
        self.scene.camera = camera.to_camera();
        Ok(())
    }

    /// Puts the point light 5 units from the origin in direction
    /// (`azimuth`, `elevation`) in degrees (elevation −89 ..= 89).
    ///
    /// # Errors
    /// A value that is not finite or out of range.
    pub fn set_light(&mut self, azimuth_deg: f64, elevation_deg: f64) -> Result<(), String> {
        finite(&[azimuth_deg, elevation_deg])?;
        if !(-89.0..=89.0).contains(&elevation_deg) {
            return Err(format!(
                "light elevation {elevation_deg}°: it must be −89 to 89"
            ));
        }
        let position = 5.0 * direction(azimuth_deg, elevation_deg);
        let intensity = DVec3::ONE;
        self.spec.lights = vec![p64::Light::Point {
            position,
            intensity,
        }];
        self.scene.lights = self.spec.lights.iter().map(p64::Light::to_f32).collect();
        Ok(())
    }

    /// Renders panel `panel` (0 .. [`PANELS`]) with `shading` (the current
    /// technique for `None`) into its RGBA8 buffer and returns the buffer
    /// (`4·width·height` bytes, row 0 at the top): `Renderer::render_rgba8`
    /// with the scene file's render options, as `phong render` uses them.
    ///
    /// # Errors
    /// A panel past [`PANELS`], or the renderer's error.
    pub fn render(&mut self, panel: usize, shading: Option<Shading>) -> Result<&[u8], String> {
        let buffer = self
            .panels
            .get_mut(panel)
            .ok_or_else(|| format!("panel {panel}: there are {PANELS}"))?;
        let mut options: RenderOptions = self.spec.render_options();
        if let Some(s) = shading {
            options.shading = s;
        }
        buffer.resize(4 * options.width as usize * options.height as usize, 0);
        self.renderer
            .render_rgba8(&self.scene, &options, buffer)
            .map_err(|e| e.to_string())?;
        Ok(buffer)
    }

    /// Panel `panel`'s last image (empty before its first render).
    pub fn panel(&self, panel: usize) -> &[u8] {
        self.panels.get(panel).map_or(&[], Vec::as_slice)
    }

    /// Triangles in the scene.
    pub fn triangles(&self) -> usize {
        self.scene.meshes.iter().map(|m| m.triangles.len()).sum()
    }

    /// The state as a scene file (`phong_scene::save`): `phong render` of it
    /// gives this page's single view, pixel for pixel, unless
    /// [`App::crease_active`]. A model is named by its file name, so the
    /// scene renders beside a copy of that file.
    pub fn scene_json(&self) -> String {
        phong_scene::save(&self.spec)
    }
}
