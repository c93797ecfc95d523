//! The measured error of `specular_power_lanes` with `SpecularPower::Powf`
//! against the exact power (f64), over x ∈ (0, 1) and the exponents users
//! pick, next to the documented bound `xⁿ·(4 + 2·|n·log₂ x|)·ε`.
//!
//! ```text
//! cargo run --release -p phong-lighting --example lanes_error
//! ```

#[path = "../tests/common/powf_lanes.rs"]
mod powf_lanes;

use powf_lanes::{powf_lanes_bound, unflushed_powf_lanes};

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
        for (xi, got, exact) in unflushed_powf_lanes(&xs, n) {
            let d = (got - exact).abs();
            rel = rel.max(d / exact / eps);
            abs = abs.max(d / eps);
            share = share.max(d / powf_lanes_bound(xi, n));
        }
        println!("| {n} | {rel:.2} | {abs:.2} | {share:.2} |");
    }
}
