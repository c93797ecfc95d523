//! `phong materials`: a sphere of every built-in material.

use super::*;

/// `phong materials`.
pub(super) fn materials(a: &MaterialsArgs) -> Result<()> {
    if a.frame.material.is_some() {
        bail!("--material does not apply to `phong materials`: it shows every built-in material");
    }
    a.output.check_writable()?;
    let (size, opts) = figure_options(&a.frame, 160)?;
    // The lighting of the table's source, teapots.c: global ambient 0.2 and one white
    // directional light from (0, 3, 3).
    let lights = vec![p64::Light::Directional {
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
