//! Cost of one shading call: per specular model and light count, per specular
//! power option, f32 against f64, and what skipping unneeded terms saves.
//!
//! Each iteration shades a fixed batch of 1024 surface points (normals and
//! viewers spread over the sphere from a fixed seed, a third of them facing
//! away from the light), so the reported throughput is calls per second and
//! branches see realistic patterns.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::{DVec3, Vec3};
use phong_lighting::{
    Illum, Light, Material, ShadeOptions, SpecularModel, SpecularPower, SurfacePoint, shade,
    specular_power,
};

include!("support/workload.rs");

const AMBIENT: Vec3 = Vec3::splat(0.2);

fn shade_batch(m: &Material, lights: &[Light], points: &[SurfacePoint], o: &ShadeOptions) -> Vec3 {
    let mut sum = Vec3::ZERO;
    for p in points {
        sum += shade(black_box(m), AMBIENT, black_box(lights), p, black_box(o));
    }
    sum
}

fn shade_batch64(
    m: &phong_lighting::f64::Material,
    lights: &[phong_lighting::f64::Light],
    points: &[phong_lighting::f64::SurfacePoint],
    o: &ShadeOptions,
) -> DVec3 {
    let mut sum = DVec3::ZERO;
    for p in points {
        sum += phong_lighting::f64::shade(
            black_box(m),
            AMBIENT.as_dvec3(),
            black_box(lights),
            p,
            black_box(o),
        );
    }
    sum
}

/// Every item of `v` in f64 (points, lights: the exact widening).
fn widened<T: Copy + Into<U>, U>(v: &[T]) -> Vec<U> {
    v.iter().map(|&x| x.into()).collect()
}

fn jade() -> Material {
    Material::named("jade").expect("built-in")
}

/// Question 1: how does the cost grow with the number of lights, per model and precision?
fn models_and_lights(c: &mut Criterion) {
    let mut group = c.benchmark_group("shade_model_lights");
    group.throughput(Throughput::Elements(BATCH as u64));
    let (pts, pts64) = (points(), widened(&points()));
    let m = jade();
    let m64 = phong_lighting::f64::Material::from(m);
    for count in [1, 2, 8] {
        let ls = lights(count);
        let ls64 = widened(&ls);
        for (name, specular) in [
            ("reflection", SpecularModel::Reflection),
            ("half_vector", SpecularModel::HalfVector),
        ] {
            let o = ShadeOptions {
                specular,
                power: SpecularPower::Powf,
            };
            group.bench_with_input(
                BenchmarkId::new(format!("f32_{name}"), count),
                &count,
                |b, _| {
                    b.iter(|| shade_batch(&m, &ls, &pts, &o));
                },
            );
            group.bench_with_input(
                BenchmarkId::new(format!("f64_{name}"), count),
                &count,
                |b, _| {
                    b.iter(|| shade_batch64(&m64, &ls64, &pts64, &o));
                },
            );
        }
    }
    group.finish();
}

const POWERS: [(&str, SpecularPower); 4] = [
    ("powf", SpecularPower::Powf),
    ("integer", SpecularPower::Integer),
    ("fast", SpecularPower::Fast),
    ("schlick", SpecularPower::Schlick),
];

/// Question 2: what does each specular power option cost, inside `shade` and alone?
fn power_options(c: &mut Criterion) {
    let mut group = c.benchmark_group("shade_power");
    group.throughput(Throughput::Elements(BATCH as u64));
    let (pts, pts64) = (points(), widened(&points()));
    let ls = lights(2);
    let ls64 = widened(&ls);
    // n = 32 (plastic, an integer) so that `Integer` takes its squaring path.
    let m = Material::named("red plastic").expect("built-in");
    let m64 = phong_lighting::f64::Material::from(m);
    for (name, power) in POWERS {
        let o = ShadeOptions {
            specular: SpecularModel::Reflection,
            power,
        };
        group.bench_function(BenchmarkId::new("f32", name), |b| {
            b.iter(|| shade_batch(&m, &ls, &pts, &o))
        });
        group.bench_function(BenchmarkId::new("f64", name), |b| {
            b.iter(|| shade_batch64(&m64, &ls64, &pts64, &o))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("specular_power");
    group.throughput(Throughput::Elements(BATCH as u64));
    let mut rng = Rng(7);
    let xs: Vec<f32> = (0..BATCH).map(|_| rng.next_f64() as f32).collect();
    for n in [32.0f32, 76.8] {
        for (name, power) in POWERS {
            group.bench_function(BenchmarkId::new(format!("n{n}"), name), |b| {
                b.iter(|| {
                    xs.iter()
                        .map(|&x| specular_power(x, black_box(n), black_box(power)))
                        .sum::<f32>()
                })
            });
        }
    }
    group.finish();
}

/// Question 3: does skipping the terms a material does not need pay?
///
/// Each pair shades the same picture: `illum 2` with `ks = 0` (specular skipped)
/// against `ks = 1e-7` (specular computed, invisible: below one 8-bit step), and
/// `illum 0` (no lights) against the same colour through the diffuse loop.
fn skip_unneeded_terms(c: &mut Criterion) {
    let mut group = c.benchmark_group("shade_skip");
    group.throughput(Throughput::Elements(BATCH as u64));
    let pts = points();
    let o = ShadeOptions::default();
    let base = Material {
        shininess: 76.8,
        ..jade()
    };
    for count in [1, 8] {
        let ls = lights(count);
        let cases = [
            (
                "specular_computed",
                Material {
                    ks: Vec3::splat(1e-7),
                    ..base
                },
            ),
            (
                "ks0_skipped",
                Material {
                    ks: Vec3::ZERO,
                    ..base
                },
            ),
            (
                "illum1_diffuse",
                Material {
                    illum: Illum::Diffuse,
                    ..base
                },
            ),
            (
                "illum0_color",
                Material {
                    illum: Illum::Color,
                    ..base
                },
            ),
        ];
        for (name, m) in cases {
            group.bench_with_input(BenchmarkId::new(name, count), &count, |b, _| {
                b.iter(|| shade_batch(&m, &ls, &pts, &o));
            });
        }
    }
    group.finish();
}

/// Question 4: does flushing tiny powers to zero pay? `x ∈ [0.902, 0.916)`
/// and n = 1000 give `xⁿ` between 1.4e-45 and 1e-38: subnormal in f32. "unflushed" is the plain `powf` result times `ks`, accumulated as a
/// shader would; "flushed" is `specular_power` (returns exactly 0 below 2⁻³²).
fn flush_subnormals(c: &mut Criterion) {
    let mut group = c.benchmark_group("flush");
    group.throughput(Throughput::Elements(BATCH as u64));
    let mut rng = Rng(11);
    let xs: Vec<f32> = (0..BATCH)
        .map(|_| (0.902 + 0.014 * rng.next_f64()) as f32)
        .collect();
    let n = 1000.0f32;
    let ks = 0.7f32;
    group.bench_function("unflushed_powf", |b| {
        b.iter(|| {
            xs.iter()
                .fold(0.0f32, |acc, &x| acc + black_box(ks) * x.powf(black_box(n)))
        })
    });
    group.bench_function("flushed_specular_power", |b| {
        b.iter(|| {
            xs.iter().fold(0.0f32, |acc, &x| {
                acc + black_box(ks) * specular_power(x, black_box(n), SpecularPower::Powf)
            })
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    models_and_lights,
    power_options,
    skip_unneeded_terms,
    flush_subnormals
);
criterion_main!(benches);
