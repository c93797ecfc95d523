//! The subcommands: one file each, and what they share (loading, render options, PNG
//! encoding, messages) here.

mod check;
mod compare;
mod diff;
mod edges;
mod figure;
mod info;
mod materials;
mod overrides;
mod profile;
mod render;
mod shininess;
mod study;

use check::check;
use compare::compare;
pub use diff::ThresholdsExceeded;
use diff::diff;
pub use edges::PART_OBJ;
use edges::edges;
use figure::{
    check_figure, figure_options, figure_scene, opts_shading_name, panel, sphere_world,
    write_figure,
};
use info::info;
use materials::materials;
use profile::profile;
use render::render;
use shininess::shininess;
use study::study;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use glam::{DVec3, Vec3};
use phong_lighting::f64 as p64;
use phong_lighting::{Material, SpecularModel, builtin_materials};
use phong_output::{Destination, check_one_stdout};
use phong_raster::{Frame, RenderOptions, Renderer, Shading};
use phong_scene::{
    CameraSpec, LoadedScene, MeshSpec, NormalsName, ObjectSpec, Resolution, SceneFile,
    TransformSpec, builtin_material,
};

use crate::cli::EdgeArgs;
use crate::cli::{
    Cli, Command, CompareArgs, FrameArgs, InfoArgs, MaterialsArgs, PngSize, RenderArgs,
    ShininessArgs, StudyArgs,
};
use crate::encode::encode_png;
use crate::label::{Canvas, Panel, compose};
use crate::progress::{Progress, interactive};
use crate::size::{FrameSize, MAX_SIDE, memory_budget};
use crate::stats::{StageTimes, StatsReport, Techniques};

/// The built-in scene of `phong render` with no input.
pub const DEFAULT_SCENE: &str = include_str!("../../scenes/default.json");
/// The bunny the built-in scene uses (Stanford bunny, decimated, public domain).
pub const DEFAULT_BUNNY: &str = include_str!("../../scenes/bunny.obj");
/// The low-polygon sphere of `phong compare` with no input.
pub const COMPARE_SCENE: &str = include_str!("../../scenes/compare.json");

/// How the built-in scenes are named in messages.
const BUILTIN_LABEL: &str = "<built-in scene>";

/// Runs one command line.
///
/// # Errors
/// Any bad input or failed output, as one message naming the file (and key or line).
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Render(a) => render(&a),
        Command::Compare(a) => compare(&a),
        Command::Edges(a) => edges(&a),
        Command::Materials(a) => materials(&a),
        Command::Shininess(a) => shininess(&a),
        Command::Study(a) => study(&a),
        Command::Info(a) => info(&a),
        Command::Diff(a) => diff(&a),
        Command::Check(a) => check(&a),
        Command::Profile(a) => profile(&a),
    }
}

/// What the user asked to render.
#[derive(Clone, Debug)]
enum Input {
    /// No input: an embedded scene.
    Builtin(&'static str),
    /// A model: camera and lights placed automatically.
    Model(PathBuf),
    /// A scene file.
    Scene(PathBuf),
}

impl Input {
    fn from_arg(arg: Option<&Path>, builtin: &'static str) -> Input {
        match arg {
            None => Input::Builtin(builtin),
            Some(p) if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")) => {
                Input::Model(p.to_path_buf())
            }
            Some(p) => Input::Scene(p.to_path_buf()),
        }
    }

    /// What a figure's heading calls the input: `builtin` for the embedded scene, else
    /// the file's name.
    fn name(&self, builtin: &str) -> String {
        match self {
            Input::Builtin(_) => builtin.to_owned(),
            Input::Model(p) | Input::Scene(p) => p
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
        }
    }
}

/// The scene for a model: one object with its own materials, framed by [`frame_model`].
fn model_scene(path: &Path, size: FrameSize) -> SceneFile {
    // Loaded by the path as given (messages show it); saved scenes get the absolute path.
    let abs = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    SceneFile {
        file: path.display().to_string(),
        base_dir: PathBuf::from("."),
        resolution: Resolution {
            width: size.width,
            height: size.height,
        },
        background: DVec3::ZERO,
        camera: CameraSpec {
            eye: DVec3::new(0.0, 0.0, 3.0),
            target: DVec3::ZERO,
            up: DVec3::Y,
            fovy_deg: 40.0,
            near: 0.1,
            far: 100.0,
        },
        ambient: DVec3::splat(0.2),
        lights: Vec::new(),
        shading: Shading::Phong,
        specular: SpecularModel::Reflection,
        objects: vec![ObjectSpec {
            key: "objects[0]".into(),
            mesh: MeshSpec::Obj {
                written: abs.display().to_string(),
                path: path.to_path_buf(),
            },
            material: None,
            transform: TransformSpec::default(),
            normals: NormalsName::Computed,
            weighting: phong_math::NormalWeighting::Uniform,
            crease_deg: None,
        }],
    }
}

/// Places the camera so the model's bounding sphere fills the frame, seen from the front
/// (+z) and a little above, with a key light above right and a dim fill light from the
/// left.
///
/// ```text
/// d = 1.08 · r / sin(min(fovy/2, atan(tan(fovy/2)·W/H)))
/// eye = c + d · normalize(0, 0.3, 1)     near = max(d − 1.5r, d/1000)     far = d + 1.5r
/// key light at c + 4r · normalize(1, 1.2, 1.4), intensity 0.8; fill: direction (−1, 0.3, 0.6), 0.25
/// ```
fn frame_model(loaded: &mut LoadedScene) {
    let (centre, radius) = loaded.bounding_sphere().unwrap_or((DVec3::ZERO, 1.0));
    let file = &mut loaded.file;
    let radius = if radius > 0.0 && radius.is_finite() {
        radius
    } else {
        1.0
    };
    let fovy = 40.0_f64;
    let half = (fovy / 2.0).to_radians();
    let aspect = f64::from(file.resolution.width) / f64::from(file.resolution.height);
    let half_min = half.min((half.tan() * aspect).atan());
    let dist = 1.08 * radius / half_min.sin();
    let eye = centre + dist * DVec3::new(0.0, 0.3, 1.0).normalize();
    file.camera = CameraSpec {
        eye,
        target: centre,
        up: DVec3::Y,
        fovy_deg: fovy,
        near: (dist - 1.5 * radius).max(dist / 1000.0),
        far: dist + 1.5 * radius,
    };
    file.lights = vec![
        p64::Light::Point {
            position: centre + 4.0 * radius * DVec3::new(1.0, 1.2, 1.4).normalize(),
            intensity: DVec3::splat(0.8),
        },
        p64::Light::Directional {
            to_light: DVec3::new(-1.0, 0.3, 0.6),
            intensity: DVec3::splat(0.25),
        },
    ];
    loaded.scene.camera = file.camera.to_camera();
    loaded.scene.lights = file.lights.iter().map(p64::Light::to_f32).collect();
}

/// The `--material` override, checked.
fn material_override(frame: &FrameArgs) -> Result<Option<Material>> {
    frame
        .material
        .as_deref()
        .map(|name| builtin_material(name).map_err(|m| anyhow!("--material: {m}")))
        .transpose()
}

/// Reads the files a scene names: the built-in scene's bunny from the binary, the rest
/// from the file system.
fn read_scene_file(path: &Path) -> std::io::Result<Vec<u8>> {
    if path == Path::new(BUILTIN_LABEL).join("bunny.obj") {
        return Ok(DEFAULT_BUNNY.as_bytes().to_vec());
    }
    if path == Path::new(BUILTIN_LABEL).join("part.obj") {
        return Ok(PART_OBJ.as_bytes().to_vec());
    }
    phong_scene::read_file(path)
}

/// The scene's resolution as a frame size (checked the same way).
fn frame_size(r: Resolution) -> FrameSize {
    FrameSize {
        width: r.width,
        height: r.height,
    }
}

/// A panel `height` pixels high with the aspect of `resolution` (its width rounded,
/// within 1 to [`MAX_SIDE`]).
fn panel_size(resolution: Resolution, height: u32) -> FrameSize {
    let w = (f64::from(height) * f64::from(resolution.width) / f64::from(resolution.height))
        .round()
        .clamp(1.0, f64::from(MAX_SIDE)) as u32;
    FrameSize { width: w, height }
}

/// Loads the input (built-in scene, model or scene file) with `--weighting` and
/// `--crease` applied to every object before the build.
fn load_with(
    input: &Input,
    frame: &FrameArgs,
    edges: &EdgeArgs,
    model_size: FrameSize,
) -> Result<LoadedScene> {
    let with_notes = |mut loaded: LoadedScene, notes: Vec<String>| {
        loaded.warnings.extend(notes);
        loaded
    };
    match input {
        Input::Builtin(text) => {
            let base = PathBuf::from(BUILTIN_LABEL);
            let mut file = SceneFile::parse(text, BUILTIN_LABEL, &base)?;
            let notes = edges.apply(&mut file);
            let loaded = file.build(material_override(frame)?, read_scene_file)?;
            Ok(with_notes(loaded, notes))
        }
        Input::Scene(path) => {
            let mut file = SceneFile::load(path)?;
            let notes = edges.apply(&mut file);
            let loaded = file.build(material_override(frame)?, read_scene_file)?;
            Ok(with_notes(loaded, notes))
        }
        Input::Model(path) => {
            if !path.is_file() {
                bail!("{}: OBJ file not found", path.display());
            }
            let mut file = model_scene(path, model_size);
            // A model's one object has computed normals: no notes.
            let _none = edges.apply(&mut file);
            // The scene is made up here: messages name the model, or nothing.
            let material = match frame.material.as_deref() {
                Some(name) => Some(builtin_material(name).map_err(|m| anyhow!("{m}"))?),
                None => None,
            };
            let mut loaded = file.build(material, read_scene_file).map_err(|e| {
                // The scene is made up here: name the model, not a key.
                anyhow!("{}", e.message)
            })?;
            if loaded.triangles() == 0 {
                bail!(
                    "{}: the model has no faces; nothing to render",
                    path.display()
                );
            }
            frame_model(&mut loaded);
            Ok(loaded)
        }
    }
}

/// The shading of a frame: `--shading`, else the scene's; `--budget` sets the budget of
/// `adaptive` (and is refused for the others); `--shading adaptive` keeps an adaptive
/// scene's `adaptive_budget`.
fn frame_shading(f: &FrameArgs, scene: Shading) -> Result<Shading> {
    let s = match (f.shading, scene) {
        (Some(Shading::Adaptive(_)), Shading::Adaptive(b)) => Shading::Adaptive(b),
        (Some(s), _) => s,
        (None, s) => s,
    };
    match (s, f.budget) {
        (s, None) => Ok(s),
        (Shading::Adaptive(_), Some(b)) => Ok(Shading::Adaptive(b)),
        (s, Some(_)) => bail!(
            "--budget: only with --shading adaptive (the shading is {})",
            s.name()
        ),
    }
}

/// Render options for a frame of `size`, refused before anything is allocated if the
/// frame would not fit in memory.
fn options(
    size: FrameSize,
    shading_name: Shading,
    specular_name: SpecularModel,
    f: &FrameArgs,
) -> Result<RenderOptions> {
    let ss = f.supersample;
    let internal = (
        u64::from(size.width) * u64::from(ss),
        u64::from(size.height) * u64::from(ss),
    );
    if internal.0.max(internal.1) > u64::from(phong_raster::MAX_DIMENSION)
        || internal.0 * internal.1 > phong_raster::MAX_PIXELS
    {
        bail!(
            "size {size} with --supersample {ss} is too large: the renderer takes at most {} pixels a side and {} pixels in all (after supersampling)",
            phong_raster::MAX_DIMENSION,
            phong_raster::MAX_PIXELS
        );
    }
    size.check_memory(ss, memory_budget())
        .with_context(|| format!("size {size}"))?;
    Ok(RenderOptions {
        width: size.width,
        height: size.height,
        shading: shading_name,
        specular: specular_name,
        supersample: ss,
        cull_backfaces: f.cull_backfaces,
        threads: f.threads.map(usize::from),
        simd: f.simd.unwrap_or_default(),
        ..RenderOptions::default()
    })
}

/// Renders into `rgba` (linear `round(255·I)` straight from the tiles, or the
/// sRGB encoding of a float frame), with the renderer kept between calls.
fn render_rgba(
    renderer: &mut Option<Renderer>,
    world: &LoadedScene,
    opts: &RenderOptions,
    srgb: bool,
    rgba: &mut Vec<u8>,
    what: &str,
) -> Result<phong_raster::RenderStats> {
    let fail = |e: phong_raster::RenderError| anyhow!("{what}: {e}");
    let r = match renderer {
        Some(r) => r,
        None => renderer.insert(Renderer::new(opts).map_err(fail)?),
    };
    if srgb {
        let frame = r.render(&world.scene, opts).map_err(fail)?;
        *rgba = frame.to_srgb8();
        Ok(frame.stats)
    } else {
        rgba.resize(4 * opts.width as usize * opts.height as usize, 0);
        r.render_rgba8(&world.scene, opts, rgba).map_err(fail)
    }
}

fn render_frame(world: &LoadedScene, opts: &RenderOptions, what: &str) -> Result<Frame> {
    phong_raster::render(&world.scene, opts).map_err(|e| anyhow!("{what}: {e}"))
}

/// 8-bit bytes of a frame: linear `round(255·I)` or sRGB.
fn frame_rgba(frame: &Frame, srgb: bool) -> Vec<u8> {
    if srgb {
        frame.to_srgb8()
    } else {
        frame.to_rgba8()
    }
}

fn warn_all(warnings: &[String]) {
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(err, "warning: {w}");
    }
}

fn say(quiet: bool, msg: &str) {
    if !quiet {
        let _ = writeln!(std::io::stderr().lock(), "{msg}");
    }
}

fn print_out(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        // `phong info x | head`: the reader left, nothing more to say.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(e).context("writing to standard output"),
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
