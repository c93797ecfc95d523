//! `phong compare`: flat, Gouraud and Phong side by side, with their frame times.

use super::*;

/// `phong compare`.
pub(super) fn compare(a: &CompareArgs) -> Result<()> {
    if a.frame.shading.is_some() || a.frame.budget.is_some() {
        bail!(
            "--shading and --budget do not apply to `phong compare`: it shows flat, Gouraud and Phong shading side by side"
        );
    }
    a.output.check_writable()?;
    let input = Input::from_arg(a.input.as_deref(), COMPARE_SCENE);
    let loaded = figure_scene(&input, &a.frame, &a.edges)?;
    let size = a.frame.size.unwrap_or_else(|| {
        // Keep the scene's aspect at a panel height of 320 pixels.
        let r = loaded.file.resolution;
        let w = (320.0 * f64::from(r.width) / f64::from(r.height))
            .round()
            .clamp(1.0, f64::from(MAX_SIDE)) as u32;
        FrameSize {
            width: w,
            height: 320,
        }
    });
    let spec = a.frame.specular.unwrap_or(loaded.file.specular);
    let mut modes = vec![
        (Shading::Flat, "Flat", "lit once per face"),
        (Shading::Gouraud, "Gouraud", "lit per vertex"),
        (Shading::Phong, "Phong", "lit per pixel"),
    ];
    if a.slerp {
        modes.push((Shading::PhongSlerp, "Phong (SLERP)", "lit per pixel"));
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
        spec.name()
    );
    let figure = compose(&panels, panels.len(), Some(&heading));
    write_figure(&figure, &a.output, a.frame.quiet)
}
