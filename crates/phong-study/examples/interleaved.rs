//! Times the study's techniques on one mesh with their frames interleaved:
//! Phong, Gouraud, adaptive at budget 1 and adaptive at budget 2, one frame
//! each in turn, then again, so that every technique sees the same speeds
//! of a machine whose speed changes within seconds. Prints the median frame
//! of each and its ratio to Phong's.
//!
//! ```text
//! cargo build --release -p phong-study --example interleaved
//! target/release/examples/interleaved 500 ico3 300
//! ```
//!
//! Arguments: exponent, mesh (`icoL` or `uvR`), rounds. The study's scene
//! at 512×512, one render thread, one reused frame per technique
//! (`Renderer::render_into`), as the study times them. Rounds of a few
//! seconds give ratios that repeat to about ±0.02 on the project machine,
//! where rounds of one technique at a time (the study's) vary by ±0.05.

use std::process::ExitCode;
use std::time::Instant;

use phong_raster::{Budget, Frame, RenderOptions, Renderer, Shading};
use phong_study::{MeshSpec, study_scene};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [n, mesh, rounds] = args.as_slice() else {
        eprintln!("usage: interleaved N MESH ROUNDS   e.g. interleaved 500 ico3 300");
        return ExitCode::from(2);
    };
    let (Ok(n), Ok(rounds)) = (n.parse::<f32>(), rounds.parse::<usize>()) else {
        eprintln!("N must be a number and ROUNDS a count");
        return ExitCode::from(2);
    };
    let Some(mesh) = MeshSpec::from_label(mesh).map(MeshSpec::build) else {
        eprintln!("unknown mesh {mesh:?} (icoL or uvR)");
        return ExitCode::from(2);
    };
    if rounds == 0 {
        eprintln!("ROUNDS must be at least 1");
        return ExitCode::from(2);
    }
    let mut scene = study_scene(n);
    scene.meshes.push(mesh);
    let budget = |b: f64| Budget::new(b).map_or(Shading::Phong, Shading::Adaptive);
    let techniques = [
        ("phong", Shading::Phong),
        ("gouraud", Shading::Gouraud),
        ("adaptive-1", budget(1.0)),
        ("adaptive-2", budget(2.0)),
    ];
    let options: Vec<RenderOptions> = techniques
        .iter()
        .map(|&(_, shading)| RenderOptions {
            width: 512,
            height: 512,
            shading,
            cull_backfaces: true,
            threads: Some(1),
            ..RenderOptions::default()
        })
        .collect();
    let mut renderer = match Renderer::new(&options[0]) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("no renderer: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut frames: Vec<Frame> = techniques.iter().map(|_| Frame::default()).collect();
    let mut times: Vec<Vec<f64>> = vec![Vec::with_capacity(rounds); techniques.len()];
    for _ in 0..rounds {
        for ((o, frame), t) in options.iter().zip(&mut frames).zip(&mut times) {
            let start = Instant::now();
            if let Err(e) = renderer.render_into(&scene, o, frame) {
                eprintln!("render failed: {e}");
                return ExitCode::FAILURE;
            }
            t.push(start.elapsed().as_secs_f64() * 1e3);
        }
    }
    let medians: Vec<f64> = times
        .iter_mut()
        .map(|t| {
            t.sort_by(f64::total_cmp);
            t[t.len() / 2]
        })
        .collect();
    for ((name, _), m) in techniques.iter().zip(&medians) {
        println!("{name:12} {m:.3} ms  {:.3}× Phong", m / medians[0]);
    }
    ExitCode::SUCCESS
}
