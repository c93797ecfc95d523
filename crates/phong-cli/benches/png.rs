//! PNG encoding of a rendered 1080p frame: `phong_cli::encode_png` (the
//! CLI's default: the rows in four parts per thread, filtered and deflated
//! on rayon's pool) against `image`'s PNG encoder with the same
//! settings (fast deflate, the Sub filter) on one thread. Both files decode
//! to the same pixels. Results: `docs/raster-performance.md`.
//!
//! ```text
//! cargo bench -p phong-cli --bench png
//! ```

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec3;
use image::ImageEncoder;
use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use phong_cli::{PngSize, encode_png};
use phong_lighting::Material;
use phong_raster::{RenderOptions, Renderer, Scene, Shading, icosphere};

const WIDTH: u32 = 1920;
const HEIGHT: u32 = 1080;

/// A Phong-shaded icosphere of level 4 filling the middle of a 1080p frame:
/// smooth gradients, a highlight and a flat background, as renders are.
fn frame() -> Vec<u8> {
    let mut sphere = icosphere(4);
    sphere
        .compute_normals(phong_cli::NormalWeighting::Uniform)
        .expect("the generator's indices are valid");
    let scene = Scene {
        camera: phong_testkit::harness_camera(Vec3::new(0.0, 0.0, 2.6), Vec3::ZERO),
        background: Vec3::splat(0.05),
        ambient: Vec3::splat(0.2),
        lights: phong_testkit::harness_lights(),
        materials: vec![Material {
            ka: Vec3::new(0.25, 0.22, 0.2),
            kd: Vec3::new(0.75, 0.68, 0.6),
            ks: Vec3::splat(0.3),
            shininess: 32.0,
            ..Material::default()
        }],
        meshes: vec![sphere],
    };
    let options = RenderOptions {
        width: WIDTH,
        height: HEIGHT,
        shading: Shading::Phong,
        ..RenderOptions::default()
    };
    let mut rgba = vec![0u8; (WIDTH * HEIGHT * 4) as usize];
    Renderer::new(&options)
        .and_then(|mut r| r.render_rgba8(&scene, &options, &mut rgba))
        .expect("the bench scene renders");
    rgba
}

/// `image`'s encoder on the RGB bytes, as the CLI encoded before.
fn image_fast(rgba: &[u8]) -> Vec<u8> {
    let mut rgb = vec![0u8; rgba.len() / 4 * 3];
    for (o, p) in rgb.chunks_exact_mut(3).zip(rgba.chunks_exact(4)) {
        o.copy_from_slice(&p[..3]);
    }
    let mut out = Vec::new();
    PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Sub)
        .write_image(&rgb, WIDTH, HEIGHT, image::ExtendedColorType::Rgb8)
        .expect("encodes");
    out
}

fn bench(c: &mut Criterion) {
    let rgba = frame();
    let decode = |png: &[u8]| {
        image::load_from_memory_with_format(png, image::ImageFormat::Png)
            .expect("a PNG the decoder reads")
            .to_rgb8()
            .into_raw()
    };
    assert_eq!(
        decode(&encode_png(WIDTH, HEIGHT, &rgba, PngSize::Fast).expect("encodes")),
        decode(&image_fast(&rgba)),
        "both files hold the same pixels"
    );
    let mut g = c.benchmark_group("png_1080p");
    g.sample_size(30);
    g.bench_function("image_fast_sub", |b| b.iter(|| image_fast(&rgba)));
    g.bench_function("encode_png_fast", |b| {
        b.iter(|| encode_png(WIDTH, HEIGHT, &rgba, PngSize::Fast).expect("encodes"));
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
