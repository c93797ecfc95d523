//! The subcommands.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use glam::DVec3;
use phong_lighting::{Material, SpecularModel, builtin_materials};
use phong_output::{Destination, check_one_stdout};
use phong_raster::{Frame, RenderOptions, Renderer, Shading};
use phong_scene::{
    CameraSpec, LightSpec, LoadedScene, MeshSpec, NormalsName, ObjectSpec, Resolution, SceneFile,
    ShadingName, SpecularName, TransformSpec, builtin_material,
};

use crate::cli::{
    Cli, Command, CompareArgs, FrameArgs, InfoArgs, MaterialsArgs, PngSize, RenderArgs,
    ShininessArgs, StudyArgs,
};
use crate::label::{Canvas, Panel, compose};
use crate::progress::{Progress, interactive};
use crate::size::{FrameSize, memory_budget};
use crate::stats::{StageTimes, StatsReport};

/// The built-in scene of `phong render` with no input.
pub const DEFAULT_SCENE: &str = include_str!("../scenes/default.json");
/// The bunny the built-in scene uses (Stanford bunny, decimated, public domain).
pub const DEFAULT_BUNNY: &str = include_str!("../scenes/bunny.obj");
/// The low-polygon sphere of `phong compare` with no input.
pub const COMPARE_SCENE: &str = include_str!("../scenes/compare.json");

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
        Command::Materials(a) => materials(&a),
        Command::Shininess(a) => shininess(&a),
        Command::Study(a) => study(&a),
        Command::Info(a) => info(&a),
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
        shading: ShadingName::Phong,
        specular: SpecularName::Reflection,
        objects: vec![ObjectSpec {
            key: "objects[0]".into(),
            mesh: MeshSpec::Obj {
                written: abs.display().to_string(),
                path: path.to_path_buf(),
            },
            material: None,
            transform: TransformSpec::default(),
            normals: NormalsName::Computed,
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
        LightSpec::Point {
            position: centre + 4.0 * radius * DVec3::new(1.0, 1.2, 1.4).normalize(),
            intensity: DVec3::splat(0.8),
        },
        LightSpec::Directional {
            to_light: DVec3::new(-1.0, 0.3, 0.6),
            intensity: DVec3::splat(0.25),
        },
    ];
    loaded.scene.camera = file.camera.to_camera();
    loaded.scene.lights = file.lights.iter().map(LightSpec::to_light).collect();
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
    phong_scene::read_file(path)
}

/// The scene's resolution as a frame size (checked the same way).
fn frame_size(r: Resolution) -> FrameSize {
    FrameSize {
        width: r.width,
        height: r.height,
    }
}

fn load(input: &Input, frame: &FrameArgs, model_size: FrameSize) -> Result<LoadedScene> {
    match input {
        Input::Builtin(text) => {
            let base = PathBuf::from(BUILTIN_LABEL);
            let file = SceneFile::parse(text, BUILTIN_LABEL, &base)?;
            Ok(file.build(material_override(frame)?, read_scene_file)?)
        }
        Input::Scene(path) => {
            let file = SceneFile::load(path)?;
            Ok(file.build(material_override(frame)?, read_scene_file)?)
        }
        Input::Model(path) => {
            if !path.is_file() {
                bail!("{}: OBJ file not found", path.display());
            }
            let file = model_scene(path, model_size);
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

fn shading(s: ShadingName) -> Shading {
    s.to_shading()
}

fn specular(s: SpecularName) -> SpecularModel {
    s.to_model()
}

/// Render options for a frame of `size`, refused before anything is allocated if the
/// frame would not fit in memory.
fn options(
    size: FrameSize,
    shading_name: ShadingName,
    specular_name: SpecularName,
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
        shading: shading(shading_name),
        specular: specular(specular_name),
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

/// PNG bytes (RGB, 8 bits) of an RGBA8 buffer.
fn encode_png(width: u32, height: u32, rgba: &[u8], size: PngSize) -> Result<Vec<u8>> {
    use image::ImageEncoder;
    use image::codecs::png::CompressionType;
    // Preallocated and written through fixed-size chunks (a `flat_map` collect
    // pushes byte by byte: 15 ms of the 18 ms this step took at 1080p).
    let mut rgb = vec![0u8; rgba.len() / 4 * 3];
    for (o, p) in rgb.chunks_exact_mut(3).zip(rgba.chunks_exact(4)) {
        o.copy_from_slice(&p[..3]);
    }
    let mut out = Vec::new();
    // Measured on a 1080p render (docs/raster-performance.md): fast deflate with the Sub
    // filter is 1.6× quicker than with the adaptive filter and 30 times quicker than the
    // default level; the best level gives the smallest file (about half the size).
    let compression = match size {
        PngSize::Fast => CompressionType::Fast,
        PngSize::Small => CompressionType::Best,
    };
    image::codecs::png::PngEncoder::new_with_quality(
        &mut out,
        compression,
        image::codecs::png::FilterType::Sub,
    )
    .write_image(&rgb, width, height, image::ExtendedColorType::Rgb8)
    .context("encoding the PNG")?;
    Ok(out)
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

/// `phong render`.
fn render(a: &RenderArgs) -> Result<()> {
    let outputs: Vec<(&str, &Destination)> = [
        ("-o", Some(&a.output)),
        ("--stats-json", a.stats_json.as_ref()),
        ("--save-scene", a.save_scene.as_ref()),
    ]
    .into_iter()
    .filter_map(|(name, d)| Some((name, d?)))
    .collect();
    check_one_stdout(&outputs)?;
    let input = Input::from_arg(a.input.as_deref(), DEFAULT_SCENE);
    if matches!(input, Input::Builtin(_)) && a.save_scene.as_ref().is_some_and(|d| d.is_stdout()) {
        bail!(
            "--save-scene -: the built-in scene names bunny.obj beside the scene file, which standard output does not have; give a file name"
        );
    }
    for (_, d) in &outputs {
        d.check_writable()?;
    }
    // With an output on standard output, every message goes to standard error.
    let stdout_taken = outputs.iter().any(|(_, d)| d.is_stdout());
    let model_size = a.frame.size.unwrap_or(FrameSize {
        width: 640,
        height: 480,
    });
    let show = interactive(a.frame.quiet);
    let runs = if a.repeat > 1 { a.repeat + 1 } else { 1 };
    let bar = if runs > 1 {
        Progress::bar(u64::from(runs), "rendering", show)
    } else {
        Progress::spinner("rendering", show)
    };
    let mut times = Vec::new();
    let mut last = None;
    // One renderer and one RGBA8 buffer for every run: repeats allocate no image memory.
    let mut renderer = None;
    let mut rgba = Vec::new();
    for run in 0..runs {
        let t0 = Instant::now();
        let loaded = load(&input, &a.frame, model_size)?;
        let load_time = t0.elapsed();
        let size = a.frame.size.unwrap_or(frame_size(loaded.file.resolution));
        let opts = options(
            size,
            a.frame.shading.unwrap_or(loaded.file.shading),
            a.frame.specular.unwrap_or(loaded.file.specular),
            &a.frame,
        )?;
        let stats = render_rgba(
            &mut renderer,
            &loaded,
            &opts,
            a.frame.srgb,
            &mut rgba,
            &loaded.file.file,
        )?;
        let t1 = Instant::now();
        let png = encode_png(opts.width, opts.height, &rgba, a.frame.png)?;
        let encode = t1.elapsed();
        if run > 0 || runs == 1 {
            times.push(StageTimes {
                load: load_time,
                setup: stats.setup,
                raster: stats.raster,
                encode,
            });
        }
        bar.inc();
        last = Some((loaded, stats, png, opts));
    }
    bar.finish();
    let (loaded, stats, png, opts) = last.ok_or_else(|| anyhow!("nothing rendered"))?;
    warn_all(&loaded.warnings);
    a.output.write(&png)?;
    let report = StatsReport::from_runs(stats.triangles as u64, stats.pixels_shaded as u64, &times);
    if let Some(p) = &a.save_scene {
        save_scene(&loaded.file, &input, p)?;
    }
    if let Some(p) = &a.stats_json {
        p.write(report.to_json().as_bytes())?;
    }
    if a.stats && stdout_taken {
        let _ = write!(std::io::stderr().lock(), "{}", report.to_text(times.len()));
    } else if a.stats {
        print_out(&report.to_text(times.len()))?;
    }
    say(
        a.frame.quiet,
        &format!(
            "wrote {} ({}x{}, {}, {} triangles, {:.2} ms)",
            a.output,
            opts.width,
            opts.height,
            a.frame.shading.unwrap_or(loaded.file.shading).as_str(),
            stats.triangles,
            report.times_ms.setup + report.times_ms.raster
        ),
    );
    Ok(())
}

/// Writes the scene that was rendered, as a scene file.
fn save_scene(file: &SceneFile, input: &Input, out: &Destination) -> Result<()> {
    let text = phong_scene::save(file);
    if let (Input::Builtin(_), Some(path)) = (input, out.as_path()) {
        // The built-in scene names `bunny.obj` next to itself.
        let bunny = path
            .parent()
            .map_or_else(|| PathBuf::from("bunny.obj"), |d| d.join("bunny.obj"));
        if !bunny.exists() {
            Destination::file(bunny).write(DEFAULT_BUNNY.as_bytes())?;
        }
    }
    out.write(text.as_bytes())?;
    Ok(())
}

/// Renders one panel `repeat` times after a warm-up; returns the image and the median
/// frame time (setup + raster).
fn panel(
    world: &LoadedScene,
    opts: &RenderOptions,
    repeat: u32,
    srgb: bool,
    what: &str,
) -> Result<(Canvas, Duration)> {
    let mut samples = Vec::new();
    let mut frame = render_frame(world, opts, what)?;
    for _ in 0..repeat {
        frame = render_frame(world, opts, what)?;
        samples.push(frame.stats.setup + frame.stats.raster);
    }
    let rgba = frame_rgba(&frame, srgb);
    let canvas = Canvas::from_rgba8(frame.width, frame.height, &rgba)
        .ok_or_else(|| anyhow!("{what}: frame size"))?;
    Ok((canvas, crate::stats::median(&samples)))
}

/// Refuses a figure of `panels` panels of `size` in rows of `columns` whose canvas (and the
/// panels kept for it) would not fit in memory, before rendering any of them.
fn check_figure(panels: usize, columns: usize, size: FrameSize) -> Result<()> {
    // Label lines and gaps add about 60 pixels to each panel's height and 12 to its width.
    const LABEL_ALLOWANCE: u64 = 60;
    let columns = columns.clamp(1, panels.max(1)) as u64;
    let rows = (panels as u64).div_ceil(columns);
    let w = columns * (u64::from(size.width) + u64::from(crate::label::GAP));
    let h = rows * (u64::from(size.height) + LABEL_ALLOWANCE);
    let pixels = w.saturating_mul(h);
    // The canvas and the panels, 4 bytes a pixel each, plus one frame being rendered.
    let bytes = pixels
        .saturating_mul(8)
        .saturating_add(size.bytes_needed(1));
    if pixels > phong_raster::MAX_PIXELS || bytes > memory_budget() {
        bail!(
            "a figure of {panels} panels of {size} would be {w}x{h} pixels; at most {} pixels fit (use a smaller --size)",
            phong_raster::MAX_PIXELS
        );
    }
    Ok(())
}

fn write_figure(canvas: &Canvas, output: &Destination, quiet: bool) -> Result<()> {
    let png = encode_png(
        canvas.width,
        canvas.height,
        &canvas.to_rgba8(),
        PngSize::Fast,
    )?;
    output.write(&png)?;
    say(
        quiet,
        &format!("wrote {} ({}x{})", output, canvas.width, canvas.height),
    );
    Ok(())
}

/// `phong compare`.
fn compare(a: &CompareArgs) -> Result<()> {
    if a.frame.shading.is_some() {
        bail!(
            "--shading does not apply to `phong compare`: it shows flat, Gouraud and Phong shading side by side"
        );
    }
    a.output.check_writable()?;
    let input = Input::from_arg(a.input.as_deref(), COMPARE_SCENE);
    let default_panel = FrameSize {
        width: 320,
        height: 320,
    };
    let loaded = load(&input, &a.frame, a.frame.size.unwrap_or(default_panel))?;
    warn_all(&loaded.warnings);
    let size = a.frame.size.unwrap_or_else(|| {
        // Keep the scene's aspect at a panel height of 320 pixels.
        let r = loaded.file.resolution;
        let w = (320.0 * f64::from(r.width) / f64::from(r.height))
            .round()
            .clamp(1.0, 16_384.0) as u32;
        FrameSize {
            width: w,
            height: 320,
        }
    });
    let spec = a.frame.specular.unwrap_or(loaded.file.specular);
    let mut modes = vec![
        (ShadingName::Flat, "Flat", "lit once per face"),
        (ShadingName::Gouraud, "Gouraud", "lit per vertex"),
        (ShadingName::Phong, "Phong", "lit per pixel"),
    ];
    if a.slerp {
        modes.push((ShadingName::PhongSlerp, "Phong (SLERP)", "lit per pixel"));
    }
    check_figure(modes.len(), modes.len(), size)?;
    let bar = Progress::bar(modes.len() as u64, "comparing", interactive(a.frame.quiet));
    let mut panels = Vec::new();
    for (mode, title, how) in &modes {
        let opts = options(size, *mode, spec, &a.frame)?;
        let (image, t) = panel(&loaded, &opts, a.repeat, a.frame.srgb, &loaded.file.file)?;
        panels.push(Panel {
            image,
            title: (*title).to_owned(),
            detail: format!("{how}, {:.2} ms", ms(t)),
        });
        bar.inc();
    }
    bar.finish();
    let what = match &input {
        Input::Builtin(_) => "icosphere level 1".to_owned(),
        Input::Model(p) | Input::Scene(p) => p
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
    };
    let heading = format!(
        "{what}: {} triangles, {}x{}, {} specular",
        loaded.triangles(),
        size.width,
        size.height,
        spec.as_str()
    );
    let figure = compose(&panels, panels.len(), Some(&heading));
    write_figure(&figure, &a.output, a.frame.quiet)
}

/// The scene of one sphere panel of `materials` and `shininess`.
fn sphere_world(material: Material, lights: Vec<LightSpec>, ambient: f64) -> LoadedScene {
    let file = SceneFile {
        file: "<sphere>".into(),
        base_dir: PathBuf::from("."),
        resolution: Resolution {
            width: 160,
            height: 160,
        },
        background: DVec3::ZERO,
        camera: CameraSpec {
            eye: DVec3::new(0.0, 0.0, 3.2),
            target: DVec3::ZERO,
            up: DVec3::Y,
            fovy_deg: 40.0,
            near: 0.1,
            far: 100.0,
        },
        ambient: DVec3::splat(ambient),
        lights,
        shading: ShadingName::Phong,
        specular: SpecularName::Reflection,
        objects: Vec::new(),
    };
    // A scene without objects names no file: building it cannot fail.
    let mut world = file
        .build(None, |p: &Path| {
            Err(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                p.display().to_string(),
            ))
        })
        .expect("a scene without objects builds");
    let mut mesh = phong_raster::icosphere(4);
    mesh.runs.clear();
    world.scene.materials = vec![material];
    world.scene.meshes = vec![mesh];
    world
}

/// `phong materials`.
fn materials(a: &MaterialsArgs) -> Result<()> {
    if a.frame.material.is_some() {
        bail!("--material does not apply to `phong materials`: it shows every built-in material");
    }
    a.output.check_writable()?;
    let (size, opts) = figure_options(&a.frame, 160)?;
    // The lighting of the table's source, teapots.c: global ambient 0.2 and one white
    // directional light from (0, 3, 3).
    let lights = vec![LightSpec::Directional {
        to_light: DVec3::new(0.0, 3.0, 3.0),
        intensity: DVec3::ONE,
    }];
    let table = builtin_materials();
    check_figure(table.len(), a.columns as usize, size)?;
    let bar = Progress::bar(table.len() as u64, "materials", interactive(a.frame.quiet));
    let mut panels = Vec::new();
    for b in table {
        let world = sphere_world(b.material, lights.clone(), 0.2);
        let (image, _) = panel(&world, &opts, 0, a.frame.srgb, b.name)?;
        panels.push(Panel {
            image,
            title: b.name.to_owned(),
            detail: format!("n = {}", b.material.shininess),
        });
        bar.inc();
    }
    bar.finish();
    let heading = format!(
        "Built-in materials (OpenGL table), {} shading",
        opts_shading_name(&a.frame)
    );
    write_figure(
        &compose(&panels, a.columns as usize, Some(&heading)),
        &a.output,
        a.frame.quiet,
    )
}

/// Panel size and render options of the sphere figures (`materials`, `shininess`):
/// the frame arguments, defaulting to a `side`×`side` panel, Phong shading and the
/// textbook specular term.
fn figure_options(f: &FrameArgs, side: u32) -> Result<(FrameSize, RenderOptions)> {
    let size = f.size.unwrap_or(FrameSize {
        width: side,
        height: side,
    });
    let opts = options(
        size,
        f.shading.unwrap_or(ShadingName::Phong),
        f.specular.unwrap_or(SpecularName::Reflection),
        f,
    )?;
    Ok((size, opts))
}

fn opts_shading_name(f: &FrameArgs) -> &'static str {
    f.shading.unwrap_or(ShadingName::Phong).as_str()
}

/// The material of `phong shininess`: red plastic with a white highlight.
const SHININESS_MATERIAL: Material = Material {
    ka: glam::Vec3::new(0.1, 0.02, 0.02),
    kd: glam::Vec3::new(0.6, 0.08, 0.06),
    ks: glam::Vec3::new(0.7, 0.7, 0.7),
    ke: glam::Vec3::ZERO,
    shininess: 1.0,
    illum: phong_lighting::Illum::Specular,
};

/// `phong shininess`.
fn shininess(a: &ShininessArgs) -> Result<()> {
    a.output.check_writable()?;
    let (size, opts) = figure_options(&a.frame, 240)?;
    let base = match &a.frame.material {
        Some(name) => builtin_material(name).map_err(|m| anyhow!("--material: {m}"))?,
        None => SHININESS_MATERIAL,
    };
    let lights = vec![LightSpec::Point {
        position: DVec3::new(-2.0, 2.5, 3.0),
        intensity: DVec3::splat(0.9),
    }];
    check_figure(a.exponents.len(), a.exponents.len().min(6), size)?;
    let bar = Progress::bar(
        a.exponents.len() as u64,
        "exponents",
        interactive(a.frame.quiet),
    );
    let mut panels = Vec::new();
    for &n in &a.exponents {
        let world = sphere_world(
            Material {
                shininess: n,
                ..base
            },
            lights.clone(),
            0.2,
        );
        let (image, _) = panel(&world, &opts, 0, a.frame.srgb, "shininess")?;
        panels.push(Panel {
            image,
            title: format!("n = {n}"),
            detail: String::new(),
        });
        bar.inc();
    }
    bar.finish();
    let heading = "Phong exponent n: the larger n, the smaller the highlight";
    let columns = a.exponents.len().min(6);
    write_figure(
        &compose(&panels, columns, Some(heading)),
        &a.output,
        a.frame.quiet,
    )
}

/// `phong study`: `phong_study::run` with the full or quick configuration, then its writers.
fn study(a: &StudyArgs) -> Result<()> {
    if a.out.exists() && !a.out.is_dir() {
        bail!("{}: not a folder", a.out.display());
    }
    let config = if a.quick {
        phong_study::StudyConfig::quick()
    } else {
        phong_study::StudyConfig::full()
    };
    let spinner = Progress::spinner("study", interactive(a.quiet));
    let report = phong_study::run(&config, &mut |line| spinner.set_message(line))
        .map_err(|e| anyhow!("study: {e}"))?;
    spinner.finish();
    phong_study::write_outputs(&report, &a.out).map_err(|e| match e {
        // Names the file and the reason already.
        phong_study::StudyError::Output(e) => anyhow::Error::new(e),
        e => anyhow!("{}: {e}", a.out.display()),
    })?;
    let names = phong_study::output_names(&report);
    say(
        a.quiet,
        &format!(
            "wrote {} files to {}: {}",
            names.len(),
            a.out.display(),
            names.join(", ")
        ),
    );
    Ok(())
}

fn fmt_v(v: glam::Vec3) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

/// `phong info`.
fn info(a: &InfoArgs) -> Result<()> {
    let input = Input::from_arg(a.input.as_deref(), DEFAULT_SCENE);
    let frame = FrameArgs {
        shading: None,
        specular: None,
        size: None,
        material: None,
        supersample: 1,
        cull_backfaces: false,
        threads: None,
        simd: None,
        png: PngSize::Fast,
        srgb: false,
        quiet: true,
    };
    let loaded = load(
        &input,
        &frame,
        FrameSize {
            width: 640,
            height: 480,
        },
    )?;
    let f = &loaded.file;
    let mut s = String::new();
    let kind = match &input {
        Input::Builtin(_) => "built-in scene",
        Input::Model(_) => "model (automatic camera and lights)",
        Input::Scene(_) => "scene file",
    };
    s += &format!("{}: {kind}\n", f.file);
    s += &format!(
        "  resolution {}x{}, shading {}, specular {}, ambient {}, background {}\n",
        f.resolution.width,
        f.resolution.height,
        f.shading.as_str(),
        f.specular.as_str(),
        fmt_v(f.ambient.as_vec3()),
        fmt_v(f.background.as_vec3())
    );
    let c = &f.camera;
    s += &format!(
        "  camera eye {} target {} up {} fovy {}° near {} far {}\n",
        fmt_v(c.eye.as_vec3()),
        fmt_v(c.target.as_vec3()),
        fmt_v(c.up.as_vec3()),
        c.fovy_deg as f32,
        c.near as f32,
        c.far as f32
    );
    s += &format!("  {} light(s)\n", f.lights.len());
    for (i, l) in f.lights.iter().enumerate() {
        s += &match l {
            LightSpec::Point {
                position,
                intensity,
            } => {
                format!(
                    "    lights[{i}] point at {} intensity {}\n",
                    fmt_v(position.as_vec3()),
                    fmt_v(intensity.as_vec3())
                )
            }
            LightSpec::Directional {
                to_light,
                intensity,
            } => format!(
                "    lights[{i}] directional towards {} intensity {}\n",
                fmt_v(to_light.as_vec3()),
                fmt_v(intensity.as_vec3())
            ),
        };
    }
    let mut verts = 0;
    for o in &loaded.objects {
        verts += o.vertices;
        let normals = match o.normals {
            NormalsName::Computed => "computed",
            NormalsName::File => "file",
        };
        s += &format!(
            "  {} {}: {} vertices, {} triangles, normals {normals}\n",
            o.key, o.label, o.vertices, o.triangles
        );
        for (name, m) in &o.materials {
            s += &format!(
                "    material {name}: ka {} kd {} ks {} n {} illum {}\n",
                fmt_v(m.ka),
                fmt_v(m.kd),
                fmt_v(m.ks),
                m.shininess,
                m.illum.to_mtl()
            );
        }
    }
    s += &format!(
        "  total: {verts} vertices, {} triangles\n",
        loaded.triangles()
    );
    if let Some((centre, r)) = loaded.bounding_sphere() {
        s += &format!(
            "  bounding sphere: centre {} radius {}\n",
            fmt_v(centre.as_vec3()),
            r as f32
        );
    }
    if loaded.warnings.is_empty() {
        s += "  no warnings\n";
    } else {
        s += &format!("  {} warning(s):\n", loaded.warnings.len());
        for w in &loaded.warnings {
            s += &format!("    {w}\n");
        }
    }
    print_out(&s)
}
