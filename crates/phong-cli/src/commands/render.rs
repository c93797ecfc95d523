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
    let mut times = Vec::new();
    let mut last = None;
    // One renderer and one RGBA8 buffer for every run: repeats allocate no image memory.
    let mut renderer = None;
    let mut rgba = Vec::new();
    for run in 0..runs {
        let t0 = Instant::now();
        let loaded = load_with(&input, &a.frame, &a.edges, model_size)?;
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
            a.frame.shading.unwrap_or(loaded.file.shading).as_str(),
            stats.triangles,
            report.times_ms.setup + report.times_ms.raster
        ),
    );
    Ok(())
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
