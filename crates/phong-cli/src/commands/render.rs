//! `phong render`: one frame (or `--repeat` of them) of a scene or a model to a PNG.

use super::*;

/// `phong render`.
pub(super) fn render(a: &RenderArgs) -> Result<()> {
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
    // Each stage runs `runs` times before the next starts (the first run of
    // each is the untimed warm-up), so the frames are rendered back to back,
    // as an animation renders them and as the llvmpipe harness times its
    // frames: between two frames nothing else runs, the render threads stay
    // awake. (A frame of about a millisecond costs 1.4–3.4× as much after a
    // pause of a few milliseconds here: `docs/raster-performance.md`.)
    let (loaded, load_times) = repeated(runs, || {
        let t0 = Instant::now();
        let loaded = load_with(&input, &a.frame, &a.edges, model_size)?;
        Ok((loaded, t0.elapsed()))
    })?;
    let size = a.frame.size.unwrap_or(frame_size(loaded.file.resolution));
    let shading_name = frame_shading(&a.frame, loaded.file.shading)?;
    if a.show_choice && !matches!(shading_name, Shading::Adaptive(_)) {
        bail!(
            "--show-choice: only with --shading adaptive (the shading is {})",
            shading_name.name()
        );
    }
    let opts = options(
        size,
        shading_name,
        a.frame.specular.unwrap_or(loaded.file.specular),
        &a.frame,
    )?;
    let choice_view;
    let (world, render_opts) = if a.show_choice {
        choice_view = choice_scene(&loaded, &opts)?;
        (&choice_view.0, &choice_view.1)
    } else {
        (&loaded, &opts)
    };
    // One renderer and one RGBA8 buffer for every run: repeats allocate no image memory.
    let mut renderer = None;
    let mut rgba = Vec::new();
    let (mut stats, frame_times) = repeated(runs, || {
        let stats = render_rgba(
            &mut renderer,
            world,
            render_opts,
            a.frame.srgb,
            &mut rgba,
            &loaded.file.file,
        )?;
        bar.inc();
        let times = (stats.setup, stats.raster);
        Ok((stats, times))
    })?;
    bar.finish();
    if a.show_choice {
        // The counts of the adaptive frame, not of its debug view.
        let mut frame = Renderer::new(&opts)
            .and_then(|mut r| r.render(&loaded.scene, &opts))
            .map_err(|e| anyhow!("{}: {e}", loaded.file.file))?;
        std::mem::swap(&mut frame.stats, &mut stats);
        stats.setup = frame.stats.setup;
        stats.raster = frame.stats.raster;
    }
    let (png, encode_times) = repeated(runs, || {
        let t1 = Instant::now();
        let png = encode_png(opts.width, opts.height, &rgba, a.frame.png)?;
        Ok((png, t1.elapsed()))
    })?;
    let times: Vec<StageTimes> = load_times
        .iter()
        .zip(&frame_times)
        .zip(&encode_times)
        .map(|((&load, &(setup, raster)), &encode)| StageTimes {
            load,
            setup,
            raster,
            encode,
        })
        .collect();
    warn_all(&loaded.warnings);
    a.output.write(&png)?;
    let report = StatsReport::from_runs(stats.triangles as u64, stats.pixels_shaded as u64, &times)
        .with_techniques(Techniques::of(&stats));
    if let Some(p) = &a.save_scene {
        let unsaved = overrides::unsaved_options(&a.frame);
        if !unsaved.is_empty() {
            warn_all(&[format!(
                "--save-scene: the scene format has no key for {}; render the saved scene with the same option(s) for this image",
                unsaved.join(", ")
            )]);
        }
        let rendered = overrides::rendered_scene(&loaded.file, &a.frame, &opts);
        save_scene(&rendered, &input, p)?;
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
            frame_shading(&a.frame, loaded.file.shading)?.name(),
            stats.triangles,
            report.times_ms.setup + report.times_ms.raster
        ),
    );
    Ok(())
}

/// Runs `step` `runs` times (at least once); returns the last value and the
/// times of every run but the first, the untimed warm-up (of the only run
/// when `runs` is 1).
fn repeated<T, D>(runs: u32, mut step: impl FnMut() -> Result<(T, D)>) -> Result<(T, Vec<D>)> {
    let (mut value, first) = step()?;
    let mut times = Vec::new();
    if runs <= 1 {
        times.push(first);
    }
    for _ in 1..runs {
        let (v, t) = step()?;
        value = v;
        times.push(t);
    }
    Ok((value, times))
}

/// The colours of `--show-choice`: flat, Gouraud, Phong (linear RGB).
pub(super) const CHOICE_COLORS: [Vec3; 3] = [
    Vec3::new(0.15, 0.35, 1.0),
    Vec3::new(0.15, 0.85, 0.2),
    Vec3::new(1.0, 0.15, 0.1),
];

/// The debug view of `--show-choice`: the scene with every triangle's material replaced
/// by the colour of the technique adaptive shading gives it (lit by the scene's lights,
/// ambient 1 so that unlit faces show their colour dimmed), rendered flat.
fn choice_scene(
    loaded: &LoadedScene,
    opts: &RenderOptions,
) -> Result<(LoadedScene, RenderOptions)> {
    let choices = phong_raster::adaptive_choices(&loaded.scene, opts)
        .map_err(|e| anyhow!("{}: {e}", loaded.file.file))?;
    let mut world = loaded.clone();
    world.scene.ambient = Vec3::ONE;
    world.scene.materials = CHOICE_COLORS
        .iter()
        .map(|&c| Material {
            ka: c * 0.35,
            kd: c * 0.65,
            ks: Vec3::ZERO,
            ke: Vec3::ZERO,
            shininess: 1.0,
            illum: phong_lighting::Illum::Diffuse,
        })
        .collect();
    for (mesh, choices) in world.scene.meshes.iter_mut().zip(choices) {
        mesh.runs.clear();
        let mut first = 0;
        while first < choices.len() {
            let t = choices[first];
            let mut end = first + 1;
            while end < choices.len() && choices[end] == t {
                end += 1;
            }
            let index = phong_raster::Technique::ALL
                .iter()
                .position(|x| *x == t)
                .unwrap_or(2);
            mesh.runs.push(phong_raster::MaterialRun {
                first: u32::try_from(first)?,
                count: u32::try_from(end - first)?,
                material: u32::try_from(index)?,
            });
            first = end;
        }
    }
    let opts = RenderOptions {
        shading: Shading::Flat,
        ..*opts
    };
    Ok((world, opts))
}

/// Writes the scene that was rendered (see [`overrides::rendered_scene`]), as a scene file.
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
