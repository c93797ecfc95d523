//! Runs one shading case a given number of times over a fixed batch of 1024
//! surface points, for counting instructions on a shared machine where timings
//! drift (the numbers in `docs/lighting.md`):
//!
//! ```text
//! cargo build --release -p phong-lighting --example shade_cost
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/shade_cost <case> <repetitions>
//! ```
//!
//! The instructions of one call are `(Ir(r = 11) − Ir(r = 1)) / (10 · 1024)`,
//! which removes start-up and set-up. `shade_cost list` prints the cases.

use std::hint::black_box;

use glam::{DVec3, Vec3};
use phong_lighting::{
    Illum, Light, Material, ShadeOptions, SpecularModel, SpecularPower, SurfacePoint, shade,
};

include!("../benches/support/workload.rs");

/// (name, material, light count, options)
fn cases() -> Vec<(String, Material, usize, ShadeOptions)> {
    let jade = Material {
        shininess: 76.8,
        ..Material::named("jade").expect("built-in")
    };
    let plastic = Material::named("red plastic").expect("built-in");
    let mut out = Vec::new();
    for count in [1, 2, 8] {
        for (model, specular) in [
            ("reflection", SpecularModel::Reflection),
            ("half_vector", SpecularModel::HalfVector),
        ] {
            for (power_name, power) in [
                ("powf", SpecularPower::Powf),
                ("integer", SpecularPower::Integer),
                ("fast", SpecularPower::Fast),
                ("schlick", SpecularPower::Schlick),
            ] {
                out.push((
                    format!("{model}_{power_name}_n32_{count}"),
                    plastic,
                    count,
                    ShadeOptions { specular, power },
                ));
            }
        }
        let o = ShadeOptions::default();
        out.push((
            format!("specular_computed_{count}"),
            Material {
                ks: Vec3::splat(1e-7),
                ..jade
            },
            count,
            o,
        ));
        out.push((
            format!("ks0_skipped_{count}"),
            Material {
                ks: Vec3::ZERO,
                ..jade
            },
            count,
            o,
        ));
        out.push((
            format!("illum1_diffuse_{count}"),
            Material {
                illum: Illum::Diffuse,
                ..jade
            },
            count,
            o,
        ));
        out.push((
            format!("illum0_color_{count}"),
            Material {
                illum: Illum::Color,
                ..jade
            },
            count,
            o,
        ));
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let cases = cases();
    let Some(name) = args.get(1) else {
        eprintln!("usage: shade_cost <case|list> [repetitions]");
        std::process::exit(2);
    };
    if name == "list" {
        for (name, ..) in &cases {
            println!("{name}");
        }
        return;
    }
    let repetitions: usize = args.get(2).and_then(|r| r.parse().ok()).unwrap_or(1);
    let Some((_, m, count, o)) = cases.iter().find(|(n, ..)| n == name) else {
        eprintln!("unknown case {name}; `shade_cost list` prints the cases");
        std::process::exit(2);
    };
    let pts = points();
    let ls = lights(*count);
    let mut sum = Vec3::ZERO;
    for _ in 0..repetitions {
        for p in &pts {
            sum += shade(
                black_box(m),
                Vec3::splat(0.2),
                black_box(&ls),
                p,
                black_box(o),
            );
        }
    }
    println!("{sum}");
}
