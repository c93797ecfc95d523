//! `phong info`: what a scene or model holds, as the renderer sees it.

use super::*;

fn fmt_v(v: glam::Vec3) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

/// `, hard edges above 30°: 16 vertices added` for an object split at a crease angle.
fn crease_note(crease_deg: Option<f64>, added: usize) -> String {
    crease_deg.map_or_else(String::new, |deg| {
        format!(", hard edges above {deg}°: {added} vertices added")
    })
}

/// `phong info`.
pub(super) fn info(a: &InfoArgs) -> Result<()> {
    let input = Input::from_arg(a.input.as_deref(), DEFAULT_SCENE);
    let frame = FrameArgs {
        shading: None,
        specular: None,
        budget: None,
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
    let loaded = load_with(
        &input,
        &frame,
        &a.edges,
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
        f.shading.name(),
        f.specular.name(),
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
            p64::Light::Point {
                position,
                intensity,
            } => {
                format!(
                    "    lights[{i}] point at {} intensity {}\n",
                    fmt_v(position.as_vec3()),
                    fmt_v(intensity.as_vec3())
                )
            }
            p64::Light::Directional {
                to_light,
                intensity,
            } => format!(
                "    lights[{i}] directional towards {} intensity {}\n",
                fmt_v(to_light.as_vec3()),
                fmt_v(intensity.as_vec3())
            ),
            other => format!("    lights[{i}] {other:?}\n"),
        };
    }
    let mut verts = 0;
    let mut added = 0;
    for (o, spec) in loaded.objects.iter().zip(&f.objects) {
        verts += o.vertices;
        added += o.split_vertices;
        let normals = match o.normals {
            NormalsName::Computed => "computed",
            NormalsName::File => "file",
        };
        s += &format!(
            "  {} {}: {} vertices, {} triangles, normals {normals}, weighting {}{}\n",
            o.key,
            o.label,
            o.vertices,
            o.triangles,
            spec.weighting.name(),
            crease_note(spec.crease_deg, o.split_vertices)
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
    if f.objects.iter().any(|o| o.crease_deg.is_some()) {
        s += &format!("  hard edges: the crease split added {added} vertices\n");
    }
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
