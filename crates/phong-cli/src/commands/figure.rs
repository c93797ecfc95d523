//! What the figure commands (`compare`, `materials`, `shininess`) share: timed panels,
//! the memory check of a whole figure, its writing, and the sphere panels.

use super::*;

/// Renders one panel `repeat` times after a warm-up; returns the image and the median
/// frame time (setup + raster).
pub(super) fn panel(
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
pub(super) fn check_figure(panels: usize, columns: usize, size: FrameSize) -> Result<()> {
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

/// The scene of the three-technique figures (`compare`, `profile`): a model is framed
/// for a 320×320 panel unless `--size` says otherwise. Its warnings are printed.
pub(super) fn figure_scene(
    input: &Input,
    frame: &FrameArgs,
    edges: &EdgeArgs,
) -> Result<LoadedScene> {
    let default_panel = FrameSize {
        width: 320,
        height: 320,
    };
    let loaded = load_with(input, frame, edges, frame.size.unwrap_or(default_panel))?;
    warn_all(&loaded.warnings);
    Ok(loaded)
}

pub(super) fn write_figure(canvas: &Canvas, output: &Destination, quiet: bool) -> Result<()> {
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

/// The scene of one sphere panel of `materials` and `shininess`.
pub(super) fn sphere_world(
    material: Material,
    lights: Vec<p64::Light>,
    ambient: f64,
) -> LoadedScene {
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
        shading: Shading::Phong,
        specular: SpecularModel::Reflection,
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

/// Panel size and render options of the sphere figures (`materials`, `shininess`):
/// the frame arguments, defaulting to a `side`×`side` panel, Phong shading and the
/// textbook specular term.
pub(super) fn figure_options(f: &FrameArgs, side: u32) -> Result<(FrameSize, RenderOptions)> {
    let size = f.size.unwrap_or(FrameSize {
        width: side,
        height: side,
    });
    let opts = options(
        size,
        frame_shading(f, Shading::Phong)?,
        f.specular.unwrap_or(SpecularModel::Reflection),
        f,
    )?;
    Ok((size, opts))
}

pub(super) fn opts_shading_name(f: &FrameArgs) -> &'static str {
    f.shading.unwrap_or(Shading::Phong).name()
}
