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
    // Keep the scene's aspect at a panel height of 320 pixels.
    let size = a
        .frame
        .size
        .unwrap_or_else(|| panel_size(loaded.file.resolution, 320));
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
    let what = input.name("icosphere level 1");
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
