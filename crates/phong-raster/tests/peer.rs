//! Our renders of the llvmpipe harness' three project scenes against
//! llvmpipe's own images (`tests/data/peer/`, see `tests/data/README.md`).
//!
//! The scene files are parsed by the CLI crate, which this crate cannot
//! depend on, so each scene is built here by hand from its JSON file
//! (`tests/data/peer/<name>.json`); OBJ and MTL files are read with
//! `phong-mtl`. The thresholds are the issue's: mean |d| ≤ 0.5/255 and at
//! most 0.1 % of pixels with a channel off by more than 2/255 (silhouette
//! pixels included), and the README's: no channel of any pixel off by more
//! than 1/255 (measured: at most 1/255, on at most 0.16 % of the pixels). On
//! failure our image and an expected | diff | ours strip
//! are written to `target/peer/`.

mod common;

use glam::{DVec3, Vec3};
use phong_lighting::{Light, Material, SpecularModel};
use phong_mtl::{ObjOptions, Strictness, load_mtl, load_obj};
use phong_raster::{
    Camera, MaterialRun, Mesh, RenderOptions, Scene, Shading, Transform, icosphere, render,
    uv_sphere,
};

/// The thresholds.
const MAX_MEAN_ABS: f64 = 0.5 / 255.0;
const MAX_OFF_FRACTION: f64 = 0.001;
const OFF_LIMIT: u8 = 2;
/// The README's claim, "to within 1/255": the largest channel difference of
/// any pixel, in 1/255 units.
const MAX_ABS: u8 = 1;

fn data(name: &str) -> std::path::PathBuf {
    common::tests_dir().join("data").join(name)
}

fn check_against_llvmpipe(name: &str, scene: &Scene, shading: Shading, specular: SpecularModel) {
    let options = RenderOptions {
        width: 640,
        height: 480,
        shading,
        specular,
        ..RenderOptions::default()
    };
    let frame = render(scene, &options).expect("the peer scenes are valid");
    let ours = common::Rgb8::from_frame(&frame);
    let theirs =
        common::Rgb8::load(&data(&format!("peer/{name}.png"))).expect("the llvmpipe image");
    let d = common::diff(&theirs, &ours, OFF_LIMIT);
    let d1 = common::diff(&theirs, &ours, 0);
    eprintln!(
        "{name}: mean |d| {:.4}/255, max {}/255, pixels > 2/255: {} ({:.3} %), pixels differing at all: {} ({:.3} %)",
        d.mean_abs * 255.0,
        d.max_abs,
        d.over,
        100.0 * d.over_fraction(),
        d1.over,
        100.0 * d1.over_fraction()
    );
    if d.mean_abs > MAX_MEAN_ABS || d.over_fraction() > MAX_OFF_FRACTION || d.max_abs > MAX_ABS {
        let dir = common::target_dir().join("peer");
        ours.save(&dir.join(format!("{name}.ours.png")));
        common::write_strip(&dir.join(format!("{name}.strip.png")), &theirs, &ours);
        panic!(
            "{name}: differs from llvmpipe beyond the thresholds (mean ≤ 0.5/255, ≤ 0.1 % over 2/255, max ≤ 1/255): {d:?}; \
             see {}",
            dir.display()
        );
    }
}

fn camera(eye: [f32; 3]) -> Camera {
    Camera {
        eye: Vec3::from_array(eye),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fovy_deg: 45.0,
        near: 0.1,
        far: 100.0,
    }
}

/// `icosphere_gouraud.json`: icosphere level 2, "ruby", computed normals,
/// Gouraud, textbook specular.
#[test]
fn icosphere_gouraud_matches_llvmpipe() {
    let mut mesh = icosphere(2);
    mesh.normals = None; // "normals": "computed" (the default)
    let scene = Scene {
        camera: camera([0.0, 0.0, 3.0]),
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        lights: vec![
            Light::Point {
                position: Vec3::new(3.0, 3.0, 4.0),
                intensity: Vec3::splat(0.8),
            },
            Light::Directional {
                to_light: Vec3::new(-1.0, 0.3, 0.5),
                intensity: Vec3::new(0.2, 0.25, 0.4),
            },
        ],
        materials: vec![Material::named("ruby").expect("built-in")],
        meshes: vec![mesh],
    };
    check_against_llvmpipe(
        "icosphere_gouraud",
        &scene,
        Shading::Gouraud,
        SpecularModel::Reflection,
    );
}

fn obj_mesh(file: &str, transform: &Transform) -> (Mesh, phong_mtl::ObjModel) {
    let obj = load_obj(data(file), &ObjOptions::default()).expect("test OBJ loads");
    let mut mesh = Mesh {
        positions: obj.positions.clone(),
        normals: None, // "computed": per OBJ `v`, uniform weighting, in world space
        triangles: obj.triangles.clone(),
        runs: Vec::new(),
    };
    transform.apply(&mut mesh);
    (mesh, obj)
}

/// `bunny_phong_blinn.json`: the bunny rotated 30° about y, `example.mtl`
/// "clay", Phong shading with Blinn's half vector, three lights.
#[test]
fn bunny_phong_blinn_matches_llvmpipe() {
    let (mesh, _) = obj_mesh(
        "bunny.obj",
        &Transform {
            rotate_deg: DVec3::new(0.0, 30.0, 0.0),
            ..Default::default()
        },
    );
    let lib = load_mtl(data("example.mtl"), Strictness::Strict).expect("example.mtl parses");
    let (clay, _) = lib
        .get("clay")
        .expect("clay is in example.mtl")
        .to_material();
    let scene = Scene {
        camera: camera([0.0, 0.25, 2.3]),
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        lights: vec![
            Light::Point {
                position: Vec3::new(2.0, 3.0, 3.0),
                intensity: Vec3::splat(0.8),
            },
            Light::Point {
                position: Vec3::new(-3.0, 1.0, 1.0),
                intensity: Vec3::new(0.3, 0.3, 0.45),
            },
            Light::Directional {
                to_light: Vec3::new(0.0, 1.0, 0.5),
                intensity: Vec3::splat(0.1),
            },
        ],
        materials: vec![clay],
        meshes: vec![mesh],
    };
    check_against_llvmpipe(
        "bunny_phong_blinn",
        &scene,
        Shading::Phong,
        SpecularModel::HalfVector,
    );
}

/// `cornell_mixed.json`: the Cornell box OBJ with its own five materials
/// (scaled, rotated 180° about y, translated), an icosphere 4 in "Polished
/// Bronze" (computed normals) and a 16×32 UV sphere with an inline material
/// and `file` (exact) normals; Phong, textbook specular.
#[test]
fn cornell_mixed_matches_llvmpipe() {
    let (mut box_mesh, obj) = obj_mesh(
        "cornell_box.obj",
        &Transform {
            scale: 0.0035,
            rotate_deg: DVec3::new(0.0, 180.0, 0.0),
            translate: DVec3::new(0.973, -0.9604, 0.9786),
        },
    );
    // Scene materials: 0 = the default grey, 1.. = the OBJ's, then the spheres'.
    let mut materials = vec![Material::default()];
    materials.extend(obj.materials.iter().map(|(_, m)| *m));
    box_mesh.runs = obj
        .runs
        .iter()
        .map(|r| MaterialRun {
            first: r.first,
            count: r.count,
            material: r.material.map_or(0, |m| m + 1),
        })
        .collect();
    let bronze_index = materials.len() as u32;
    materials.push(Material::named("Polished-Bronze").expect("built-in"));
    let mut bronze = icosphere(4);
    bronze.normals = None;
    Transform {
        scale: 0.2,
        translate: DVec3::new(0.324, -0.183, 0.387),
        ..Default::default()
    }
    .apply(&mut bronze);
    bronze.runs = vec![MaterialRun {
        first: 0,
        count: bronze.triangles.len() as u32,
        material: bronze_index,
    }];
    let blue_index = materials.len() as u32;
    materials.push(Material {
        ka: Vec3::new(0.02, 0.04, 0.1),
        kd: Vec3::new(0.1, 0.25, 0.7),
        ks: Vec3::splat(0.6),
        shininess: 48.0,
        ..Material::default()
    });
    let mut blue = uv_sphere(16, 32); // "normals": "file": the exact sphere normals
    Transform {
        scale: 0.18,
        translate: DVec3::new(-0.317, 0.375, -0.251),
        ..Default::default()
    }
    .apply(&mut blue);
    blue.runs = vec![MaterialRun {
        first: 0,
        count: blue.triangles.len() as u32,
        material: blue_index,
    }];
    let scene = Scene {
        camera: camera([0.0, 0.0, 3.5]),
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.15),
        lights: vec![
            Light::Point {
                position: Vec3::new(0.0, 0.85, 0.0),
                intensity: Vec3::new(0.9, 0.88, 0.8),
            },
            Light::Directional {
                to_light: Vec3::new(0.2, 0.4, 1.0),
                intensity: Vec3::splat(0.15),
            },
        ],
        materials,
        meshes: vec![box_mesh, bronze, blue],
    };
    check_against_llvmpipe(
        "cornell_mixed",
        &scene,
        Shading::Phong,
        SpecularModel::Reflection,
    );
}

/// `scenes/directional_flat.json`: icosphere 3 in "emerald", rotated,
/// flat shading under one directional light.
#[test]
fn our_directional_flat_matches_llvmpipe() {
    let mut mesh = icosphere(3);
    mesh.normals = None;
    Transform {
        rotate_deg: DVec3::new(10.0, 20.0, 0.0),
        ..Default::default()
    }
    .apply(&mut mesh);
    let scene = Scene {
        camera: camera([0.4, 0.6, 3.0]),
        background: Vec3::new(0.05, 0.05, 0.08),
        ambient: Vec3::splat(0.15),
        lights: vec![Light::Directional {
            to_light: Vec3::new(0.4, 0.7, 0.6),
            intensity: Vec3::new(0.9, 0.85, 0.8),
        }],
        materials: vec![Material::named("emerald").expect("built-in")],
        meshes: vec![mesh],
    };
    check_against_llvmpipe(
        "ours_directional_flat",
        &scene,
        Shading::Flat,
        SpecularModel::Reflection,
    );
}

/// `scenes/uvsphere_shiny.json`: a 32×64 UV sphere with exact normals and
/// shininess 500 under two point lights, Phong shading.
#[test]
fn our_uvsphere_shiny_matches_llvmpipe() {
    let scene = Scene {
        camera: Camera {
            fovy_deg: 40.0,
            ..camera([0.0, 0.3, 3.0])
        },
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.1),
        lights: vec![
            Light::Point {
                position: Vec3::new(2.0, 2.5, 3.0),
                intensity: Vec3::ONE,
            },
            Light::Point {
                position: Vec3::new(-3.0, -1.0, 2.0),
                intensity: Vec3::new(0.2, 0.2, 0.3),
            },
        ],
        materials: vec![Material {
            ka: Vec3::new(0.1, 0.1, 0.2),
            kd: Vec3::new(0.2, 0.3, 0.7),
            ks: Vec3::splat(0.9),
            shininess: 500.0,
            ..Material::default()
        }],
        meshes: vec![uv_sphere(32, 64)],
    };
    check_against_llvmpipe(
        "ours_uvsphere_shiny",
        &scene,
        Shading::Phong,
        SpecularModel::Reflection,
    );
}

/// `scenes/multi_objects.json`: the bunny in "clay", an icosphere 3 in
/// "jade" (computed normals) and a 12×24 UV sphere in "polished bronze"
/// (exact normals, rotated), Gouraud with the half vector.
#[test]
fn our_multi_objects_matches_llvmpipe() {
    let (bunny, _) = obj_mesh(
        "bunny.obj",
        &Transform {
            scale: 0.8,
            rotate_deg: DVec3::new(0.0, -20.0, 0.0),
            translate: DVec3::new(-0.3, 0.0, 0.0),
        },
    );
    let lib = load_mtl(data("example.mtl"), Strictness::Strict).expect("example.mtl parses");
    let (clay, _) = lib
        .get("clay")
        .expect("clay is in example.mtl")
        .to_material();
    let mut jade = icosphere(3);
    jade.normals = None;
    Transform {
        scale: 0.45,
        translate: DVec3::new(1.1, -0.2, 0.3),
        ..Default::default()
    }
    .apply(&mut jade);
    jade.runs = vec![MaterialRun {
        first: 0,
        count: jade.triangles.len() as u32,
        material: 1,
    }];
    let mut bronze = uv_sphere(12, 24);
    Transform {
        scale: 0.35,
        rotate_deg: DVec3::new(30.0, 0.0, 45.0),
        translate: DVec3::new(-1.2, 0.5, -0.5),
    }
    .apply(&mut bronze);
    bronze.runs = vec![MaterialRun {
        first: 0,
        count: bronze.triangles.len() as u32,
        material: 2,
    }];
    let scene = Scene {
        camera: camera([0.0, 0.6, 3.6]),
        background: Vec3::new(0.02, 0.02, 0.05),
        ambient: Vec3::splat(0.2),
        lights: vec![
            Light::Point {
                position: Vec3::new(3.0, 3.0, 4.0),
                intensity: Vec3::splat(0.8),
            },
            Light::Directional {
                to_light: Vec3::new(-1.0, 0.3, 0.5),
                intensity: Vec3::new(0.2, 0.25, 0.4),
            },
        ],
        materials: vec![
            clay,
            Material::named("jade").expect("built-in"),
            Material::named("polished bronze").expect("built-in"),
        ],
        meshes: vec![bunny, jade, bronze],
    };
    check_against_llvmpipe(
        "ours_multi_objects",
        &scene,
        Shading::Gouraud,
        SpecularModel::HalfVector,
    );
}
