//! `phong shininess`: one sphere per specular exponent.

use super::*;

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
pub(super) fn shininess(a: &ShininessArgs) -> Result<()> {
    a.output.check_writable()?;
    let (size, opts) = figure_options(&a.frame, 240)?;
    let base = match &a.frame.material {
        Some(name) => builtin_material(name).map_err(|m| anyhow!("--material: {m}"))?,
        None => SHININESS_MATERIAL,
    };
    let lights = vec![p64::Light::Point {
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
