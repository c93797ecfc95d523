//! Cost of robustness: each `phong-math` function, `f32` and `f64`, against
//! glam's nearest equivalent and against the textbook formula.
//!
//! Every benchmark runs over a batch of [`N`] inputs built from a fixed seed,
//! so the reported time divided by `N` is the cost of one call (criterion
//! prints it as throughput). Run briefly with
//! `cargo bench -p phong-math -- --warm-up-time 1 --measurement-time 2`.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{
    BenchmarkGroup, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main,
};
use phong_math::NormalWeighting;
use phong_math::glam::{DVec3, Vec3};

/// Inputs per batch.
const N: usize = 1024;

/// The same seeded inputs on every run.
use phong_testkit::SplitMix64 as Rng;

struct Inputs {
    vectors: Vec<DVec3>,
    units: Vec<(DVec3, DVec3)>,
    near_units: Vec<(DVec3, DVec3)>,
    triangles: Vec<[DVec3; 3]>,
    ts: Vec<f64>,
    weights: Vec<[f64; 3]>,
}

fn inputs() -> Inputs {
    let mut r = Rng(0x5eed);
    let vectors = (0..N)
        .map(|_| r.point() * 10f64.powf(r.next_f64() * 6.0 - 3.0))
        .collect();
    let units = (0..N).map(|_| (r.unit(), r.unit())).collect();
    // Vertex normals of one triangle: within ~0.3 rad of each other.
    let near_units = (0..N)
        .map(|_| {
            let a = r.unit();
            (
                (a + r.point() * 0.2).normalize(),
                (a + r.point() * 0.2).normalize(),
            )
        })
        .collect();
    let triangles = (0..N).map(|_| [r.point(), r.point(), r.point()]).collect();
    let ts = (0..N).map(|_| r.next_f64()).collect();
    let weights = (0..N)
        .map(|_| {
            let (u, v) = (r.next_f64(), r.next_f64());
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            [1.0 - u - v, u, v]
        })
        .collect();
    Inputs {
        vectors,
        units,
        near_units,
        triangles,
        ts,
        weights,
    }
}

/// Benchmarks `f` over every input of `batch`, as the measurement `name` of `g` (one
/// batch of calls per iteration, the results kept so none is optimised away).
fn over<T: Copy, R>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    batch: &[T],
    f: impl Fn(T) -> R,
) {
    g.bench_function(name, |b| {
        b.iter(|| batch.iter().map(|&x| f(x)).collect::<Vec<_>>())
    });
}

/// The pairs of `v` rounded to f32.
fn pairs32(v: &[(DVec3, DVec3)]) -> Vec<(Vec3, Vec3)> {
    v.iter().map(|(a, b)| (a.as_vec3(), b.as_vec3())).collect()
}

fn f32s(v: &[DVec3]) -> Vec<Vec3> {
    v.iter().map(|v| v.as_vec3()).collect()
}

/// Runs `benches` as the group `name` of `c`, each iteration counted as
/// `elements` calls.
fn group(
    c: &mut Criterion,
    name: &str,
    elements: usize,
    benches: impl FnOnce(&mut BenchmarkGroup<'_, WallTime>),
) {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(elements as u64));
    benches(&mut g);
    g.finish();
}

fn normalize(c: &mut Criterion, i: &Inputs) {
    let (v64, v32) = (&i.vectors, f32s(&i.vectors));
    group(c, "normalize", N, |g| {
        over(g, "phong f32", &v32, |v| {
            phong_math::normalize(black_box(v))
        });
        over(g, "glam f32 normalize", &v32, |v| black_box(v).normalize());
        over(g, "glam f32 try_normalize", &v32, |v| {
            black_box(v).try_normalize()
        });
        over(g, "phong f64", v64, |v| {
            phong_math::f64::normalize(black_box(v))
        });
        over(g, "glam f64 normalize", v64, |v| black_box(v).normalize());
    });
}

fn triangle_normal(c: &mut Criterion, i: &Inputs) {
    let t64 = &i.triangles;
    let t32: Vec<[Vec3; 3]> = t64.iter().map(|t| t.map(|v| v.as_vec3())).collect();
    group(c, "triangle_normal", N, |g| {
        over(g, "phong f32", &t32, |t| {
            phong_math::triangle_normal(t[0], t[1], black_box(t[2]))
        });
        over(g, "naive f32", &t32, |t| {
            (t[1] - t[0]).cross(black_box(t[2]) - t[0]).normalize()
        });
        over(g, "phong f64", t64, |t| {
            phong_math::f64::triangle_normal(t[0], t[1], black_box(t[2]))
        });
        over(g, "naive f64", t64, |t| {
            (t[1] - t[0]).cross(black_box(t[2]) - t[0]).normalize()
        });
    });
}

/// The functions of two unit vectors: `reflect` and `angle_between`.
fn unit_pairs(c: &mut Criterion, i: &Inputs) {
    let (u64s, u32s) = (&i.units, pairs32(&i.units));
    group(c, "reflect", N, |g| {
        over(g, "phong f32", &u32s, |(l, n)| {
            phong_math::reflect(black_box(l), n)
        });
        over(g, "glam f32 (-L).reflect(N)", &u32s, |(l, n)| {
            (-black_box(l)).reflect(n)
        });
        over(g, "phong f64", u64s, |(l, n)| {
            phong_math::f64::reflect(black_box(l), n)
        });
        over(g, "glam f64 (-L).reflect(N)", u64s, |(l, n)| {
            (-black_box(l)).reflect(n)
        });
    });
    group(c, "angle_between", N, |g| {
        over(g, "phong f32", &u32s, |(x, y)| {
            phong_math::angle_between(black_box(x), y)
        });
        over(g, "glam f32 (acos)", &u32s, |(x, y)| {
            black_box(x).angle_between(y)
        });
        over(g, "naive f32 atan2", &u32s, |(x, y)| {
            black_box(x).cross(y).length().atan2(x.dot(y))
        });
        over(g, "phong f64", u64s, |(x, y)| {
            phong_math::f64::angle_between(black_box(x), y)
        });
        over(g, "glam f64 (acos)", u64s, |(x, y)| {
            black_box(x).angle_between(y)
        });
    });
}

/// The lecture's formula, straight: θ = acos(n0·n1), divide by sin θ.
fn lecture_slerp(a: Vec3, b: Vec3, t: f32) -> Vec3 {
    let theta = a.dot(b).clamp(-1.0, 1.0).acos();
    (a * (theta * (1.0 - t)).sin() + b * (theta * t).sin()) / theta.sin()
}

fn interpolate(c: &mut Criterion, i: &Inputs) {
    let p64: Vec<(DVec3, DVec3, f64)> = i
        .near_units
        .iter()
        .zip(&i.ts)
        .map(|(&(a, b), &t)| (a, b, t))
        .collect();
    let p32: Vec<(Vec3, Vec3, f32)> = p64
        .iter()
        .map(|&(a, b, t)| (a.as_vec3(), b.as_vec3(), t as f32))
        .collect();
    group(c, "slerp", N, |g| {
        over(g, "phong f32", &p32, |(x, y, t)| {
            phong_math::slerp(black_box(x), y, t)
        });
        over(g, "glam f32", &p32, |(x, y, t)| black_box(x).slerp(y, t));
        over(g, "lecture f32", &p32, |(x, y, t)| {
            lecture_slerp(black_box(x), y, t)
        });
        over(g, "phong f64", &p64, |(x, y, t)| {
            phong_math::f64::slerp(black_box(x), y, t)
        });
        over(g, "glam f64", &p64, |(x, y, t)| black_box(x).slerp(y, t));
    });

    group(c, "nlerp", N, |g| {
        over(g, "phong f32", &p32, |(x, y, t)| {
            phong_math::nlerp(black_box(x), y, t)
        });
        over(g, "naive f32 lerp+normalize", &p32, |(x, y, t)| {
            black_box(x).lerp(y, t).normalize()
        });
        over(g, "phong f64", &p64, |(x, y, t)| {
            phong_math::f64::nlerp(black_box(x), y, t)
        });
    });

    let tri64: Vec<([DVec3; 3], [f64; 3])> = i
        .near_units
        .iter()
        .zip(i.near_units.iter().rev())
        .zip(&i.weights)
        .map(|((&(a, b), &(c, _)), &w)| ([a, b, c], w))
        .collect();
    let tri32: Vec<([Vec3; 3], [f32; 3])> = tri64
        .iter()
        .map(|(n, w)| (n.map(|v| v.as_vec3()), w.map(|x| x as f32)))
        .collect();
    group(c, "barycentric", N, |g| {
        over(g, "phong f32 nlerp", &tri32, |(n, w)| {
            phong_math::barycentric_nlerp(black_box(n), w)
        });
        over(g, "naive f32 nlerp", &tri32, |(n, w)| {
            (black_box(n)[0] * w[0] + n[1] * w[1] + n[2] * w[2]).normalize()
        });
        over(g, "phong f32 slerp", &tri32, |(n, w)| {
            phong_math::barycentric_slerp(black_box(n), w)
        });
        over(g, "glam f32 two chained slerps", &tri32, |(n, w)| {
            let n = black_box(n);
            n[0].slerp(n[1], w[1] / (w[0] + w[1])).slerp(n[2], w[2])
        });
        over(g, "phong f64 nlerp", &tri64, |(n, w)| {
            phong_math::f64::barycentric_nlerp(black_box(n), w)
        });
        over(g, "phong f64 slerp", &tri64, |(n, w)| {
            phong_math::f64::barycentric_slerp(black_box(n), w)
        });
    });
}

/// A UV sphere: `rings × segments` quads, two triangles each.
fn sphere(rings: u32, segments: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for r in 0..=rings {
        let theta = std::f64::consts::PI * f64::from(r) / f64::from(rings);
        for s in 0..segments {
            let phi = std::f64::consts::TAU * f64::from(s) / f64::from(segments);
            p.push(DVec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ));
        }
    }
    let mut t = Vec::new();
    for r in 0..rings {
        for s in 0..segments {
            let a = r * segments + s;
            let b = r * segments + (s + 1) % segments;
            t.push([a, a + segments, b]);
            t.push([b, a + segments, b + segments]);
        }
    }
    (p, t)
}

fn mesh(c: &mut Criterion) {
    let (p64, t) = sphere(64, 128);
    let p32 = f32s(&p64);
    group(c, "vertex_normals", t.len(), |g| {
        for w in [
            NormalWeighting::Uniform,
            NormalWeighting::Area,
            NormalWeighting::Angle,
            NormalWeighting::Max,
        ] {
            g.bench_with_input(
                BenchmarkId::new("phong f32", format!("{w:?}")),
                &w,
                |b, &w| b.iter(|| phong_math::vertex_normals(black_box(&p32), &t, w)),
            );
            g.bench_with_input(
                BenchmarkId::new("phong f64", format!("{w:?}")),
                &w,
                |b, &w| b.iter(|| phong_math::f64::vertex_normals(black_box(&p64), &t, w)),
            );
        }
        g.bench_function(BenchmarkId::new("naive f32", "Uniform"), |b| {
            b.iter(|| {
                let mut acc = vec![Vec3::ZERO; p32.len()];
                for tri in &t {
                    let [a, b, c] = tri.map(|i| black_box(&p32)[i as usize]);
                    let n = (b - a).cross(c - a).normalize_or_zero();
                    for &i in tri {
                        acc[i as usize] += n;
                    }
                }
                acc.into_iter()
                    .map(Vec3::normalize_or_zero)
                    .collect::<Vec<_>>()
            })
        });
    });

    group(c, "split_creases", t.len(), |g| {
        g.bench_function("phong f32", |b| {
            b.iter(|| phong_math::split_creases(black_box(&p32), &t, 0.5))
        });
    });
}

fn all(c: &mut Criterion) {
    let i = inputs();
    normalize(c, &i);
    triangle_normal(c, &i);
    unit_pairs(c, &i);
    interpolate(c, &i);
    mesh(c);
}

criterion_group!(benches, all);
criterion_main!(benches);
