//! A turntable: ten frames of a scene loaded from a string, the camera circling the
//! model, drawn by one reusable `Renderer` into an RGBA8 buffer this program owns and
//! written as `frame_00.png` … `frame_09.png` into the folder given on the command line.
//!
//! ```text
//! cargo run --release --bin turntable -- OUT_DIR
//! ```

use std::error::Error;
use std::path::Path;

use phong_raster::glam::Vec3;
use phong_raster::{Renderer, Shading};

/// The scene: three spheres of built-in materials, a key and a fill light. The
/// turntable replaces the camera's eye every frame.
const SCENE: &str = r#"{
  "resolution": [320, 240],
  "camera": {"eye": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0],
             "fovy_deg": 40, "near": 0.1, "far": 50},
  "background": [0.05, 0.05, 0.08],
  "ambient": [0.2, 0.2, 0.2],
  "lights": [
    {"type": "point", "position": [4, 5, 6], "intensity": [0.8, 0.8, 0.8]},
    {"type": "directional", "direction_to_light": [-1, 0.3, 0.6], "intensity": [0.25, 0.25, 0.3]}
  ],
  "objects": [
    {"mesh": {"generator": "icosphere", "level": 4}, "material": "jade",
     "transform": {"translate": [-1.3, 0, 0], "scale": 0.6}},
    {"mesh": {"generator": "icosphere", "level": 2}, "material": "gold",
     "transform": {"scale": 0.6}},
    {"mesh": {"generator": "uv-sphere", "rings": 12, "segments": 24}, "material": "ruby",
     "transform": {"translate": [1.3, 0, 0], "scale": 0.6}}
  ],
  "shading": "phong"
}"#;

/// Frames in one turn.
const FRAMES: usize = 10;

fn main() -> Result<(), Box<dyn Error>> {
    let out = std::env::args_os()
        .nth(1)
        .ok_or("usage: turntable OUT_DIR")?;
    let out = Path::new(&out);
    std::fs::create_dir_all(out)?;

    // The scene names no files, so the reader refuses everything.
    let mut loaded = phong_scene::parse(SCENE, "turntable.json", Path::new("."), |p| {
        Err(std::io::Error::other(format!(
            "{} is not served",
            p.display()
        )))
    })?;
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    let mut options = loaded.options;
    options.shading = Shading::Phong;

    // One renderer and one buffer for every frame: no allocation after the first.
    let mut renderer = Renderer::new(&options)?;
    let mut rgba = vec![0u8; 4 * options.width as usize * options.height as usize];
    let radius = Vec3::new(0.0, 1.0, 5.0).length();
    for k in 0..FRAMES {
        let angle = std::f32::consts::TAU * k as f32 / FRAMES as f32;
        loaded.scene.camera.eye = Vec3::new(radius * angle.sin(), 1.0, radius * angle.cos());
        let stats = renderer.render_rgba8(&loaded.scene, &options, &mut rgba)?;
        let path = out.join(format!("frame_{k:02}.png"));
        image::save_buffer(
            &path,
            &rgba,
            options.width,
            options.height,
            image::ColorType::Rgba8,
        )?;
        println!(
            "{}: {} pixels shaded, {:.2} ms",
            path.display(),
            stats.pixels_shaded,
            (stats.setup + stats.raster).as_secs_f64() * 1e3
        );
    }
    Ok(())
}
