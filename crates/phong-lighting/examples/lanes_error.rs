//! The measured error of `specular_power_lanes` with `SpecularPower::Powf`
//! against the exact power (f64), over x ∈ (0, 1) and the exponents users
//! pick, next to the documented bound `xⁿ·(4 + 2·|n·log₂ x|)·ε`.
//!
//! ```text
//! cargo run --release -p phong-lighting --example lanes_error
//! ```

use phong_lighting::{FLUSH_THRESHOLD, LANES, Lanes, SpecularPower, specular_power_lanes};

fn main() {
    let eps = f64::from(f32::EPSILON);
    // x: a uniform grid, and the 2²⁰ floats just below 1 where high n is not flushed.
    let mut xs: Vec<f32> = (1..=100_000).map(|i| i as f32 / 100_001.0).collect();
    let mut x = 1.0f32;
    for _ in 0..(1 << 16) {
        x = f32::from_bits(x.to_bits() - 1); // the next float down (x > 0)
        xs.push(x);
    }
    println!("| n | max relative error (ε) | max absolute error (ε) | worst share of the bound |");
    println!("|---:|---:|---:|---:|");
    for n in [1.0f32, 2.0, 10.0, 32.0, 76.8, 128.0, 500.0, 1000.0, 1e4] {
        let (mut rel, mut abs, mut share) = (0.0f64, 0.0f64, 0.0f64);
        for chunk in xs.chunks(LANES) {
            let mut l = Lanes::splat(0.5);
            l.0[..chunk.len()].copy_from_slice(chunk);
            let p = specular_power_lanes(l, n, SpecularPower::Powf);
            for (i, &xi) in chunk.iter().enumerate() {
                let exact = f64::from(xi).powf(f64::from(n));
                if exact < f64::from(FLUSH_THRESHOLD) * 1.001 {
                    continue;
                }
                let d = (f64::from(p.0[i]) - exact).abs();
                let y = f64::from(n) * f64::from(xi).log2();
                rel = rel.max(d / exact / eps);
                abs = abs.max(d / eps);
                share = share.max(d / (exact * (4.0 + 2.0 * y.abs()) * eps));
            }
        }
        println!("| {n} | {rel:.2} | {abs:.2} | {share:.2} |");
    }
}
