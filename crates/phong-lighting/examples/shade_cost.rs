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

const BATCH: usize = 1024;

/// The same xorshift64* points as `benches/shade.rs`.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn unit(&mut self) -> DVec3 {
        let z = 2.0 * self.next_f64() - 1.0;
        let phi = std::f64::consts::TAU * self.next_f64();
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

fn points() -> Vec<SurfacePoint> {
    let mut rng = Rng(0x5eed_1975);
    (0..BATCH)
        .map(|_| {
            let normal = (rng.unit() + DVec3::new(0.0, 0.0, 0.6)).normalize();
            let to_viewer = (rng.unit() + DVec3::new(0.0, 0.0, 1.5)).normalize();
            let position = rng.unit() * 0.5;
            SurfacePoint {
                position: position.as_vec3(),
                normal: normal.as_vec3(),
                to_viewer: to_viewer.as_vec3(),
            }
        })
        .collect()
}

fn lights(count: usize) -> Vec<Light> {
    let mut rng = Rng(0x0b11_2677);
    (0..count)
        .map(|i| {
            let dir = (rng.unit() + DVec3::new(0.0, 0.0, 1.2))
                .normalize()
                .as_vec3();
            let intensity = Vec3::splat(0.8 / count as f32);
            if i % 2 == 0 {
                Light::Point {
                    position: dir * 5.0,
                    intensity,
                }
            } else {
                Light::Directional {
                    to_light: dir,
                    intensity,
                }
            }
        })
        .collect()
}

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
