//! Golden images: small renders compared with committed PNGs.
//!
//! See `tests/golden/README.md` for the tolerances and how to bless new
//! references (`UPDATE_GOLDEN=1 cargo test -p phong-raster --test golden`).

mod common;

use glam::{DVec3, Vec3};
use phong_lighting::{Light, Material, SpecularModel};
use phong_raster::{
    Camera, Mesh, RenderOptions, Scene, Shading, Transform, icosphere, render, uv_sphere,
};

/// Per-channel tolerance in 1/255 units: one step of 8-bit rounding, which a
/// last-bit difference in `powf` or an FMA contraction can flip.
const TOLERANCE: u8 = 1;
/// Pixels allowed beyond the tolerance: none (the renderer is deterministic
/// on one platform; see the README for when to loosen this).
const MAX_PIXELS: usize = 0;

const W: u32 = 96;
const H: u32 = 72;

fn lights() -> Vec<Light> {
    phong_testkit::harness_lights()
}

fn sphere_scene(mesh: Mesh, material: Material) -> Scene {
    Scene {
        camera: common::camera(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO),
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        lights: lights(),
        materials: vec![material],
        meshes: vec![mesh],
    }
}

fn opts(shading: Shading, specular: SpecularModel) -> RenderOptions {
    RenderOptions {
        width: W,
        height: H,
        shading,
        specular,
        ..RenderOptions::default()
    }
}

fn plastic() -> Material {
    Material {
        ka: Vec3::new(0.2, 0.05, 0.05),
        kd: Vec3::new(0.7, 0.15, 0.15),
        ks: Vec3::splat(0.5),
        shininess: 32.0,
        ..Material::default()
    }
}

fn golden(name: &str, scene: &Scene, options: &RenderOptions) {
    let frame = render(scene, options).expect("the golden scenes are valid");
    common::check_golden(name, &frame, TOLERANCE, MAX_PIXELS);
}

/// `mesh` in the plastic material, shaded with `shading` and the reflection
/// model, against `tests/golden/<name>.png`.
fn golden_plastic(name: &str, mesh: Mesh, shading: Shading) {
    golden(
        name,
        &sphere_scene(mesh, plastic()),
        &opts(shading, SpecularModel::Reflection),
    );
}

#[test]
fn golden_icosphere_flat() {
    golden_plastic("icosphere2_flat", icosphere(2), Shading::Flat);
}

#[test]
fn golden_icosphere_gouraud() {
    let mut m = icosphere(2);
    m.normals = None; // computed, as the scene format's default
    golden_plastic("icosphere2_gouraud", m, Shading::Gouraud);
}

#[test]
fn golden_icosphere_phong() {
    golden_plastic("icosphere2_phong", icosphere(2), Shading::Phong);
}

#[test]
fn golden_icosphere_phong_slerp() {
    golden_plastic("icosphere2_phong_slerp", icosphere(2), Shading::PhongSlerp);
}

#[test]
fn golden_uv_sphere_blinn_jade() {
    let m = Material::named("jade").expect("built-in");
    golden(
        "uvsphere8x16_blinn_jade",
        &sphere_scene(uv_sphere(8, 16), m),
        &opts(Shading::Phong, SpecularModel::HalfVector),
    );
}

/// Two objects, three materials (one mesh with two runs), rotations, and a
/// floor that crosses the near plane.
#[test]
fn golden_multi_object_with_clipped_floor() {
    let mut ball = icosphere(3);
    Transform {
        scale: 0.6,
        translate: DVec3::new(-0.5, 0.0, 0.0),
        ..Default::default()
    }
    .apply(&mut ball);
    let mut cube_like = uv_sphere(2, 4); // an octahedron
    Transform {
        scale: 0.5,
        rotate_deg: DVec3::new(20.0, 30.0, 0.0),
        translate: DVec3::new(0.7, 0.1, 0.3),
    }
    .apply(&mut cube_like);
    cube_like.normals = None;
    cube_like.runs = vec![common::run(0, 4, 1), common::run(4, 4, 2)];
    let floor = Mesh {
        positions: vec![
            Vec3::new(-4.0, -0.6, 4.0),
            Vec3::new(4.0, -0.6, 4.0),
            Vec3::new(4.0, -0.6, -6.0),
            Vec3::new(-4.0, -0.6, -6.0),
        ],
        normals: None,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        runs: vec![common::run(0, 2, 3)],
    };
    let scene = Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 0.3, 2.5),
            target: Vec3::new(0.0, -0.1, 0.0),
            up: Vec3::Y,
            fovy_deg: 50.0,
            near: 0.1,
            far: 50.0,
        },
        background: Vec3::new(0.05, 0.05, 0.1),
        ambient: Vec3::splat(0.15),
        lights: lights(),
        materials: vec![
            Material::named("polished bronze").expect("built-in"),
            Material::named("ruby").expect("built-in"),
            Material::named("turquoise").expect("built-in"),
            Material {
                ks: Vec3::splat(0.2),
                shininess: 8.0,
                ..Material::default()
            },
        ],
        meshes: vec![ball, cube_like, floor],
    };
    golden(
        "multi_object_phong",
        &scene,
        &opts(Shading::Phong, SpecularModel::Reflection),
    );
    golden(
        "multi_object_gouraud",
        &scene,
        &opts(Shading::Gouraud, SpecularModel::HalfVector),
    );
}
