//! Renders one study candidate a given number of times, for counting
//! instructions under callgrind, which, unlike wall-clock time, does not drift
//! with the load of a shared machine.
//!
//! ```text
//! cargo build --release -p phong-study --example frame_cost
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/frame_cost phong ico3 500 3
//! ```
//!
//! Arguments: technique (a name of the study's tables: `flat`, `gouraud`,
//! `phong`, `phong-slerp`, `adaptive-0.25` … `adaptive-2`), mesh
//! (`icoL` or `uvR`), exponent, number of frames. Instructions per frame are
//! `(Ir(k frames) − Ir(1 frame)) / (k − 1)`, which removes start-up and mesh
//! construction. The study's scene and options, one render thread.

use std::process::ExitCode;

use phong_raster::{Frame, RenderOptions, Renderer};
use phong_study::{MeshSpec, StudyConfig, shading_name, study_scene};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [shading, mesh, n, frames] = args.as_slice() else {
        eprintln!("usage: frame_cost TECHNIQUE MESH N FRAMES   e.g. frame_cost phong ico3 500 3");
        return ExitCode::from(2);
    };
    let config = StudyConfig::full();
    let Some(shading) = config
        .shadings
        .iter()
        .copied()
        .find(|s| shading_name(*s) == shading)
    else {
        eprintln!("unknown technique {shading:?}");
        return ExitCode::from(2);
    };
    let Some(mesh) = MeshSpec::from_label(mesh).map(MeshSpec::build) else {
        eprintln!("unknown mesh {mesh:?} (icoL or uvR)");
        return ExitCode::from(2);
    };
    let (Ok(n), Ok(frames)) = (n.parse::<f32>(), frames.parse::<u32>()) else {
        eprintln!("N must be a number and FRAMES a count");
        return ExitCode::from(2);
    };
    let mut scene = study_scene(n);
    scene.meshes.push(mesh);
    let options = RenderOptions {
        width: config.width,
        height: config.height,
        shading,
        cull_backfaces: true,
        threads: Some(1),
        ..RenderOptions::default()
    };
    // One renderer and one frame for every repeat, as the study times them:
    // a frame's cost, not the allocator's.
    let mut renderer = match Renderer::new(&options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("no renderer: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut frame = Frame::default();
    for _ in 0..frames {
        if let Err(e) = renderer.render_into(&scene, &options, &mut frame) {
            eprintln!("render failed: {e}");
            return ExitCode::FAILURE;
        }
    }
    let covered = frame.stats.pixels_shaded;
    println!("{frames} frame(s), {covered} pixels shaded per frame");
    ExitCode::SUCCESS
}
