//! Accuracy against the exact answer: a tessellated UV sphere rendered with
//! each shading technique, compared with the ray-cast analytic sphere.
//!
//! The error is measured in the interior of the silhouette (coverage eroded
//! by [`MARGIN`] pixels), so it is the shading error alone; the polygonal
//! outline is a separate, first-order effect that all techniques share.
//! `cargo test -p phong-raster --test accuracy -- --nocapture` prints the
//! numbers quoted in `docs/raster-accuracy.md`.

mod common;

use glam::{DVec3, Vec3};
use phong_lighting::{Material, SpecularModel};
use phong_raster::{
    AnalyticSphere, ReferenceDifference, ReferenceOptions, RenderOptions, Scene, Shading,
    raycast_sphere, render, uv_sphere,
};

/// Silhouette margin in pixels: the tessellated outline lies inside the
/// circle by at most r(1 − cos(π/R)) (R rings; the segments are finer), 2.1
/// pixels for R = 16 at this image size (r ≈ 109 pixels); 3 erosions keep
/// only pixels that both images cover when R ≥ 16.
const MARGIN: u32 = 3;

const SIZE: u32 = 256;

fn scene(rings: u32) -> Scene {
    common::point_lit_scene(0.1, material(), uv_sphere(rings, 2 * rings))
}

fn material() -> Material {
    Material {
        ka: Vec3::new(0.2, 0.2, 0.2),
        kd: Vec3::new(0.6, 0.45, 0.3),
        ks: Vec3::splat(0.4),
        shininess: 32.0,
        ..Material::default()
    }
}

fn error(rings: u32, shading: Shading) -> ReferenceDifference {
    let sc = scene(rings);
    let options = RenderOptions {
        width: SIZE,
        height: SIZE,
        shading,
        ..RenderOptions::default()
    };
    let frame = render(&sc, &options).expect("renders");
    let sphere = AnalyticSphere {
        center: DVec3::ZERO,
        radius: 1.0,
        material: material(),
    };
    let reference = raycast_sphere(
        &sc,
        &sphere,
        &ReferenceOptions {
            width: SIZE,
            height: SIZE,
            specular: SpecularModel::Reflection,
        },
    )
    .expect("a valid camera");
    reference.compare(&frame.color, MARGIN).expect("same size")
}

#[test]
fn error_ordering_flat_gouraud_phong() {
    for rings in [16, 32, 64] {
        let flat = error(rings, Shading::Flat);
        let gouraud = error(rings, Shading::Gouraud);
        let phong = error(rings, Shading::Phong);
        let slerp = error(rings, Shading::PhongSlerp);
        eprintln!(
            "uv {rings}x{}: interior RMSE flat {:.3e}  gouraud {:.3e}  phong {:.3e}  phong-slerp {:.3e}  \
             (max {:.3e} / {:.3e} / {:.3e} / {:.3e}; {} px; all-pixel RMSE {:.3e} / {:.3e} / {:.3e})",
            2 * rings,
            flat.rmse_interior,
            gouraud.rmse_interior,
            phong.rmse_interior,
            slerp.rmse_interior,
            flat.max_interior,
            gouraud.max_interior,
            phong.max_interior,
            slerp.max_interior,
            phong.interior_pixels,
            flat.rmse,
            gouraud.rmse,
            phong.rmse,
        );
        assert!(phong.interior_pixels > 10_000, "the sphere fills the image");
        assert!(
            flat.rmse_interior > gouraud.rmse_interior
                && gouraud.rmse_interior > phong.rmse_interior,
            "uv {rings}: RMSE flat {} > Gouraud {} > Phong {} does not hold",
            flat.rmse_interior,
            gouraud.rmse_interior,
            phong.rmse_interior
        );
    }
}

#[test]
fn phong_error_is_second_order() {
    let levels = [16, 32, 64, 128];
    let errors: Vec<f64> = levels
        .iter()
        .map(|&r| error(r, Shading::Phong).rmse_interior)
        .collect();
    for (k, pair) in errors.windows(2).enumerate() {
        let ratio = pair[0] / pair[1];
        eprintln!(
            "phong: uv {}→{}: RMSE {:.3e} → {:.3e}, ratio {ratio:.2} (order {:.2})",
            levels[k],
            levels[k + 1],
            pair[0],
            pair[1],
            ratio.log2()
        );
        assert!(
            ratio >= 3.0,
            "halving the edge length must divide Phong's error by ≥ 3, got {ratio}"
        );
    }
}

#[test]
fn convergence_orders_of_every_technique() {
    // Measured and printed for the docs; only Phong has a hard requirement
    // (above). Each must at least converge.
    for shading in [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::PhongSlerp,
    ] {
        let e: Vec<f64> = [16, 32, 64]
            .iter()
            .map(|&r| error(r, shading).rmse_interior)
            .collect();
        let orders: Vec<String> = e
            .windows(2)
            .map(|p| format!("{:.2}", (p[0] / p[1]).log2()))
            .collect();
        eprintln!(
            "{shading:?}: RMSE at uv 16/32/64: {:.3e} {:.3e} {:.3e}; orders {}",
            e[0],
            e[1],
            e[2],
            orders.join(", ")
        );
        assert!(
            e[0] > e[1] && e[1] > e[2],
            "{shading:?} does not converge: {e:?}"
        );
    }
}
