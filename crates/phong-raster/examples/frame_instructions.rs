//! Renders an OBJ model (or an icosphere) a given number of times, for
//! counting instructions per frame under callgrind, which, unlike wall-clock
//! time, does not drift with the load of a shared machine.
//!
//! ```text
//! cargo build --release -p phong-raster --example frame_instructions
//! valgrind --tool=callgrind --callgrind-out-file=cg.out \
//!     target/release/examples/frame_instructions MODEL SIZE SHADING SIMD FRAMES [LIGHTS]
//! ```
//!
//! `MODEL` is an `.obj` path or `icoL`; `SIZE` `WxH`; `SHADING` a `Shading`
//! name (`flat`, `gouraud`, `phong`, `phong-slerp`, `adaptive` at the default
//! budget); `SIMD` a `SimdPath` name (callgrind
//! emulates no AVX-512: `auto` runs the AVX2 path there); one render thread.
//! Instructions per frame are `(Ir(k frames) − Ir(1 frame)) / (k − 1)`,
//! which removes start-up and loading. The scene is the llvmpipe peer's
//! `bunny_phong_blinn.json` (`tests/data/peer/`, built into the example): its
//! camera at (0, 0.25, 2.3), background, ambient light, two point lights and
//! a directional one and half-vector specular, with the `clay` material
//! (`Ns 16`); the model is scaled into the unit sphere. `LIGHTS`, if given,
//! keeps only the first that many of the scene's lights: `2` leaves its two
//! point lights, the lights of `scripts/time-vs-llvmpipe.sh`'s model scenes.

use std::path::Path;
use std::process::ExitCode;

use glam::Vec3;
use phong_lighting::Material;
use phong_mtl::{ObjOptions, load_obj};
use phong_raster::{Mesh, RenderOptions, Renderer, Scene, Shading, SimdPath, icosphere};
use phong_scene::SceneFile;

/// The llvmpipe peer's scene file that this example renders.
const PEER_SCENE: &str = include_str!("../tests/data/peer/bunny_phong_blinn.json");

fn mesh(model: &str) -> Result<Mesh, String> {
    if let Some(level) = model.strip_prefix("ico").and_then(|l| l.parse().ok()) {
        return Ok(icosphere(level));
    }
    let obj = load_obj(model, &ObjOptions::default()).map_err(|e| e.to_string())?;
    // Into the unit sphere about the bounding-box centre, as the CLI does.
    let (lo, hi) = obj.positions.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let centre = (lo + hi) * 0.5;
    let radius = obj
        .positions
        .iter()
        .map(|p| (*p - centre).length())
        .fold(0.0f32, f32::max)
        .max(f32::MIN_POSITIVE);
    Ok(Mesh {
        positions: obj
            .positions
            .iter()
            .map(|p| (*p - centre) / radius)
            .collect(),
        normals: None,
        triangles: obj.triangles,
        runs: Vec::new(),
    })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (model, size, shading, simd, frames, lights) = match args.as_slice() {
        [m, s, sh, si, f] => (m, s, sh, si, f, None),
        [m, s, sh, si, f, l] => (m, s, sh, si, f, Some(l)),
        _ => {
            eprintln!(
                "usage: frame_instructions MODEL WxH SHADING SIMD FRAMES [LIGHTS]   e.g. frame_instructions bunny.obj 1920x1080 phong auto 3"
            );
            return ExitCode::from(2);
        }
    };
    let parsed = (|| {
        let (w, h) = size.split_once('x')?;
        let shading = Shading::from_name(shading)?;
        Some((
            w.parse::<u32>().ok()?,
            h.parse::<u32>().ok()?,
            shading,
            SimdPath::from_name(simd)?,
            frames.parse::<u32>().ok()?,
            match lights {
                Some(l) => l.parse::<usize>().ok()?,
                None => usize::MAX,
            },
        ))
    })();
    let Some((width, height, shading, simd, frames, keep_lights)) = parsed else {
        eprintln!("bad arguments: {args:?}");
        return ExitCode::from(2);
    };
    let mut mesh = match mesh(model) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{model}: {e}");
            return ExitCode::from(1);
        }
    };
    if let Err(e) = mesh.compute_normals(phong_math::NormalWeighting::Uniform) {
        eprintln!("{model}: {e}");
        return ExitCode::from(1);
    }
    let peer = match SceneFile::parse(PEER_SCENE, "bunny_phong_blinn.json", Path::new("")) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(1);
        }
    };
    let scene = Scene {
        camera: peer.camera.to_camera(),
        background: peer.background.as_vec3(),
        ambient: peer.ambient.as_vec3(),
        lights: peer
            .lights
            .iter()
            .take(keep_lights)
            .map(|l| l.to_f32())
            .collect(),
        materials: vec![Material {
            ka: Vec3::new(0.25, 0.22, 0.20),
            kd: Vec3::new(0.75, 0.68, 0.60),
            ks: Vec3::splat(0.3),
            shininess: 16.0,
            ..Material::default()
        }],
        meshes: vec![mesh],
    };
    let options = RenderOptions {
        width,
        height,
        shading,
        specular: peer.specular,
        threads: Some(1),
        simd,
        ..RenderOptions::default()
    };
    let mut renderer = match Renderer::new(&options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(1);
        }
    };
    let mut rgba = vec![0u8; width as usize * height as usize * 4];
    let mut shaded = 0;
    for _ in 0..frames {
        match renderer.render_rgba8(&scene, &options, &mut rgba) {
            Ok(stats) => shaded = stats.pixels_shaded,
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::from(1);
            }
        }
    }
    println!(
        "{frames} frames, {shaded} pixels shaded per frame, {} lights, path {}",
        scene.lights.len(),
        simd.resolve().name()
    );
    ExitCode::SUCCESS
}
