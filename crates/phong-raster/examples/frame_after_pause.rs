//! The cost of a frame that follows a pause, against frames rendered back to
//! back: renders a scene file 61 times with one [`Renderer`] and prints the
//! median frame time (setup + raster) of the last 60.
//!
//! ```text
//! cargo build --release -p phong-raster --example frame_after_pause
//! target/release/examples/frame_after_pause SCENE.json [THREADS [PAUSE_US [sleep]]]
//! ```
//!
//! `THREADS`: the render threads (default: rayon's global pool). `PAUSE_US`:
//! before each frame the calling thread first works (spins) for this many
//! microseconds, as a load or a PNG encoding between two frames would; with
//! `sleep` it sleeps instead. 0 (the default) renders the frames back to
//! back, as `phong render --repeat` and the llvmpipe harness time them.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use phong_raster::Renderer;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: frame_after_pause SCENE.json [THREADS [PAUSE_US [sleep]]]");
        return ExitCode::from(2);
    };
    let loaded = match phong_scene::load(path) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(1);
        }
    };
    let (Ok(threads), Ok(pause)) = (
        args.get(1).map(|t| t.parse::<usize>()).transpose(),
        args.get(2).map_or(Ok(0), |p| p.parse::<u64>()),
    ) else {
        eprintln!("THREADS and PAUSE_US must be whole numbers");
        return ExitCode::from(2);
    };
    let sleep = args.get(3).is_some_and(|s| s == "sleep");
    let mut options = loaded.options;
    options.threads = threads;
    let mut rgba = vec![0u8; 4 * options.width as usize * options.height as usize];
    let mut times = Vec::new();
    let mut renderer = match Renderer::new(&options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(1);
        }
    };
    for frame in 0..61 {
        let pause = Duration::from_micros(pause);
        if sleep {
            std::thread::sleep(pause);
        } else {
            let t = Instant::now();
            while t.elapsed() < pause {
                std::hint::spin_loop();
            }
        }
        match renderer.render_rgba8(&loaded.scene, &options, &mut rgba) {
            Ok(s) if frame > 0 => times.push((s.setup + s.raster).as_secs_f64() * 1e3),
            Ok(_) => {}
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::from(1);
            }
        }
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{:.3} ms (median of {} frames)",
        times[times.len() / 2],
        times.len()
    );
    ExitCode::SUCCESS
}
