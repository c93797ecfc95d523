//! Measures the error of each `SpecularPower` option against the exact `xⁿ`
//! and prints a Markdown table (the numbers in `docs/lighting.md`).
//!
//! ```text
//! cargo run --release -p phong-lighting --example power_error
//! ```
//!
//! x runs over 2²⁰ evenly spaced values in (0, 1) plus the 2¹⁶ f32 values just
//! below 1 (where high exponents are sensitive); the exact value is f64 `powf`
//! of the same x. Relative errors count only where the exact value is at least
//! twice `FLUSH_THRESHOLD` (below it every option returns 0 or a value that small).

use phong_lighting::{FLUSH_THRESHOLD, SpecularPower, specular_power};

const OPTIONS: [(&str, SpecularPower); 4] = [
    ("Powf", SpecularPower::Powf),
    ("Integer", SpecularPower::Integer),
    ("Fast", SpecularPower::Fast),
    ("Schlick", SpecularPower::Schlick),
];

fn xs() -> Vec<f32> {
    let mut xs: Vec<f32> = (1..(1u32 << 20))
        .map(|i| (f64::from(i) / f64::from(1u32 << 20)) as f32)
        .collect();
    let mut x = 1.0f32;
    for _ in 0..(1 << 16) {
        x = f32::from_bits(x.to_bits() - 1);
        xs.push(x);
    }
    xs
}

fn main() {
    let xs = xs();
    let exponents = [1.0f32, 5.0, 10.0, 32.0, 76.8, 128.0, 500.0, 1e4];
    println!("f32 `specular_power` against f64 `powf` of the same x (max over x):\n");
    println!("| option | n | max relative error | max absolute error |");
    println!("|---|---|---|---|");
    for (name, power) in OPTIONS {
        for n in exponents {
            let (mut rel, mut abs) = (0.0f64, 0.0f64);
            for &x in &xs {
                let exact = f64::from(x).powf(f64::from(n));
                let got = f64::from(specular_power(x, n, power));
                abs = abs.max((got - exact).abs());
                if exact >= 2.0 * f64::from(FLUSH_THRESHOLD) {
                    rel = rel.max((got - exact).abs() / exact);
                }
            }
            println!("| {name} | {n} | {rel:.2e} | {abs:.2e} |");
        }
    }
    println!("\nf64 `specular_power` against f64 `powf` (max over the same x):\n");
    println!("| option | n | max relative error | max absolute error |");
    println!("|---|---|---|---|");
    for (name, power) in OPTIONS {
        for n in [1.0f64, 5.0, 10.0, 32.0, 76.8, 128.0, 500.0, 1e4] {
            let (mut rel, mut abs) = (0.0f64, 0.0f64);
            for &x in &xs {
                let x = f64::from(x);
                let exact = x.powf(n);
                let got = phong_lighting::f64::specular_power(x, n, power);
                abs = abs.max((got - exact).abs());
                if exact >= 2.0 * phong_lighting::f64::FLUSH_THRESHOLD {
                    rel = rel.max((got - exact).abs() / exact);
                }
            }
            println!("| {name} | {n} | {rel:.2e} | {abs:.2e} |");
        }
    }
}
