//! Frame times of the rasterizer on the llvmpipe harness' benchmark scene
//! (`scenes/sphere.json`: one point and one directional light, a red plastic
//! material, the camera at (0, 0, 3)) for the bunny and icospheres of level
//! 3, 5 and 7, at 640×480 and 1920×1080, in each shading mode.
//!
//! Vertex normals are computed once outside the timed loop (uniform
//! weighting, as the harness' `computed` normals), as the harness uploads
//! them once; a timed frame is one `render` call, including the allocation of
//! the float framebuffer.
//!
//! Run briefly on a shared machine:
//! `cargo bench -p phong-raster --bench raster -- --warm-up-time 1 --measurement-time 2`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::Vec3;
use phong_lighting::Material;
use phong_raster::{Mesh, RenderOptions, Renderer, Scene, Shading, SimdPath, icosphere, render};

include!("support/scene.rs");

fn bench(c: &mut Criterion) {
    let scenes = [
        ("bunny", scene(bunny())),
        ("ico3", scene(icosphere(3))),
        ("ico5", scene(icosphere(5))),
        ("ico7", scene(icosphere(7))),
    ];
    let modes = [
        ("flat", Shading::Flat),
        ("gouraud", Shading::Gouraud),
        ("phong", Shading::Phong),
        ("phong_slerp", Shading::PhongSlerp),
    ];
    for (w, h) in [(640u32, 480u32), (1920, 1080)] {
        let mut group = c.benchmark_group(format!("render_{w}x{h}"));
        group.sample_size(10);
        for (name, scene) in &scenes {
            for (mode, shading) in modes {
                let options = RenderOptions {
                    width: w,
                    height: h,
                    shading,
                    ..RenderOptions::default()
                };
                group.bench_with_input(BenchmarkId::new(*name, mode), &options, |b, o| {
                    b.iter(|| render(black_box(scene), black_box(o)).expect("renders"));
                });
            }
        }
        group.finish();
    }
}

/// The bunny at 1080p in each instruction-set path, through a reused
/// `Renderer` into an RGBA8 buffer (no float frame): the ratio between
/// `scalar` (one `shade` per pixel) and the lane paths is the gain of the
/// wide shading.
fn bench_simd(c: &mut Criterion) {
    let scene = scene(bunny());
    let mut group = c.benchmark_group("simd_bunny_1920x1080");
    group.sample_size(10);
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        for path in SimdPath::ALL.into_iter().filter(|p| p.is_available()) {
            let options = RenderOptions {
                width: 1920,
                height: 1080,
                shading,
                simd: path,
                ..RenderOptions::default()
            };
            let mut renderer = Renderer::new(&options).expect("a renderer");
            let mut rgba = vec![0u8; 1920 * 1080 * 4];
            let id = BenchmarkId::new(format!("{shading:?}").to_lowercase(), path.name());
            group.bench_function(id, |b| {
                b.iter(|| {
                    renderer
                        .render_rgba8(black_box(&scene), black_box(&options), &mut rgba)
                        .expect("renders")
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench, bench_simd);
criterion_main!(benches);
