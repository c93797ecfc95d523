//! Parsing speed: our MTL parser against tobj's `load_mtl_buf`, and our
//! OBJ loader (one validating pass) against tobj.
//!
//! Inputs: the 29 OpenGL materials of `tests/data/opengl_materials.mtl`, the
//! same file repeated 40 times with unique names (1160 materials, 140 KB),
//! and a generated n×n grid OBJ with normals.
use std::fmt::Write as _;
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use phong_mtl::{ObjOptions, Strictness, parse_mtl, parse_obj};

const OPENGL: &[u8] = include_bytes!("../tests/data/opengl_materials.mtl");

fn repeated(times: usize) -> Vec<u8> {
    let text = std::str::from_utf8(OPENGL).unwrap_or_default();
    let mut out = String::new();
    for i in 0..times {
        out.push_str(&text.replace("newmtl ", &format!("newmtl r{i}_")));
    }
    out.into_bytes()
}

fn grid_obj(n: usize) -> Vec<u8> {
    let mut s = String::from("mtllib grid.mtl\nusemtl a\n");
    for y in 0..=n {
        for x in 0..=n {
            let _ = writeln!(s, "v {} {} 0", x as f32 / n as f32, y as f32 / n as f32);
        }
    }
    s.push_str("vn 0 0 1\ns 1\n");
    let w = n + 1;
    for y in 0..n {
        for x in 0..n {
            let a = y * w + x + 1;
            let _ = writeln!(s, "f {a}//1 {}//1 {}//1 {}//1", a + 1, a + w + 1, a + w);
        }
    }
    s.into_bytes()
}

fn mtl(c: &mut Criterion) {
    let mut g = c.benchmark_group("parse_mtl");
    for (name, bytes) in [("opengl-29", OPENGL.to_vec()), ("opengl-x40", repeated(40))] {
        g.throughput(Throughput::Bytes(bytes.len() as u64));
        g.bench_with_input(BenchmarkId::new("phong-mtl", name), &bytes, |b, bytes| {
            b.iter(|| parse_mtl(black_box(bytes), "bench.mtl", Strictness::Lenient));
        });
        g.bench_with_input(BenchmarkId::new("tobj", name), &bytes, |b, bytes| {
            b.iter(|| tobj::load_mtl_buf(&mut black_box(&bytes[..])));
        });
    }
    g.finish();
}

fn obj(c: &mut Criterion) {
    let mut g = c.benchmark_group("parse_obj");
    for n in [16usize, 128] {
        let bytes = grid_obj(n);
        g.throughput(Throughput::Bytes(bytes.len() as u64));
        let opts = ObjOptions::default();
        g.bench_with_input(BenchmarkId::new("phong-mtl", n), &bytes, |b, bytes| {
            b.iter(|| {
                parse_obj(black_box(bytes), "grid.obj", &opts, |_| {
                    Ok(b"newmtl a\nKd 1 0 0\n".to_vec())
                })
            });
        });
        let topts = tobj::LoadOptions {
            single_index: false,
            triangulate: true,
            ..tobj::LoadOptions::default()
        };
        g.bench_with_input(BenchmarkId::new("tobj", n), &bytes, |b, bytes| {
            b.iter(|| {
                tobj::load_obj_buf(&mut black_box(&bytes[..]), &topts, |_| {
                    tobj::load_mtl_buf(&mut &b"newmtl a\nKd 1 0 0\n"[..])
                })
            });
        });
    }
    g.finish();
}

criterion_group!(benches, mtl, obj);
criterion_main!(benches);
