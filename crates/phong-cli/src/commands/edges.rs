//! `phong edges`: the lecture's hard edges. The same part smooth everywhere (one normal
//! per vertex) and split at a crease angle (`phong_math::split_creases`: the vertices
//! duplicated along the edges whose faces meet at more than the angle), each flat, Gouraud
//! and Phong shaded. Flat shading uses face normals only, so its two panels are the same
//! picture: the split changes what the smooth techniques interpolate, nothing else.

use super::*;

use crate::cli::{Crease, EdgeArgs, EdgesArgs};

/// The built-in part of `phong edges`: a turned part (flange, shaft, 45° chamfer), 480
/// triangles, no `vn` and no smoothing groups (`scripts/make-part.py`).
pub const PART_OBJ: &str = include_str!("../../scenes/part.obj");
/// The scene of `phong edges` with no input: the part, lit from above right.
pub(super) const EDGES_SCENE: &str = include_str!("../../scenes/edges.json");

/// `phong edges`.
pub(super) fn edges(a: &EdgesArgs) -> Result<()> {
    if a.frame.shading.is_some() {
        bail!(
            "--shading does not apply to `phong edges`: it shows flat, Gouraud and Phong shading side by side"
        );
    }
    a.output.check_writable()?;
    let input = Input::from_arg(a.input.as_deref(), EDGES_SCENE);
    let default_panel = FrameSize {
        width: 300,
        height: 300,
    };
    let model_size = a.frame.size.unwrap_or(default_panel);
    // Top row: one normal per vertex; bottom row: split at the crease angle.
    let rows = [None, Some(a.crease)].map(|crease| EdgeArgs {
        weighting: Some(a.weighting),
        crease: Some(Crease(crease)),
    });
    let modes = [
        (Shading::Flat, "Flat"),
        (Shading::Gouraud, "Gouraud"),
        (Shading::Phong, "Phong"),
    ];
    let mut worlds = Vec::new();
    for edge_args in &rows {
        worlds.push(load_with(&input, &a.frame, edge_args, model_size)?);
    }
    let size = a
        .frame
        .size
        .unwrap_or_else(|| panel_size(worlds[0].file.resolution, 300));
    check_figure(rows.len() * modes.len(), modes.len(), size)?;
    warn_all(&worlds[1].warnings);
    let bar = Progress::bar(
        (rows.len() * modes.len()) as u64,
        "drawing",
        interactive(a.frame.quiet),
    );
    let mut panels = Vec::new();
    for world in &worlds {
        let vertices: usize = world.objects.iter().map(|o| o.vertices).sum();
        let added: usize = world.objects.iter().map(|o| o.split_vertices).sum();
        for (mode, title) in modes {
            let spec = a.frame.specular.unwrap_or(world.file.specular);
            let opts = options(size, mode, spec, &a.frame)?;
            let (image, _) = panel(world, &opts, 0, a.frame.srgb, &world.file.file)?;
            let detail = if mode == Shading::Flat {
                "face normals only".to_owned()
            } else if added > 0 {
                format!("{vertices} vertices (+{added}), {}", a.weighting.name())
            } else {
                format!("{vertices} vertices, {}", a.weighting.name())
            };
            panels.push(Panel {
                image,
                title: title.to_owned(),
                detail,
            });
            bar.inc();
        }
    }
    bar.finish();
    let what = input.name("machined part");
    let heading = format!(
        "{what}, {} triangles: smooth (top), split at {}° (bottom)",
        worlds[0].triangles(),
        a.crease,
    );
    let figure = compose(&panels, modes.len(), Some(&heading));
    write_figure(&figure, &a.output, a.frame.quiet)
}
