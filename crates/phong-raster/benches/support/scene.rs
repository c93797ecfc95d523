// Scene helpers shared by the bench (included with `include!`).

/// The bunny, read with a minimal OBJ reader (`v` and triangular `f` lines).
fn bunny() -> Mesh {
    let text = include_str!("../data/bunny.obj");
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f32> = it.map(|s| s.parse().expect("number")).collect();
                positions.push(Vec3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let c: Vec<u32> = it
                    .map(|s| {
                        s.split('/')
                            .next()
                            .and_then(|i| i.parse::<u32>().ok())
                            .expect("index")
                            - 1
                    })
                    .collect();
                for k in 1..c.len() - 1 {
                    triangles.push([c[0], c[k], c[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Mesh {
        positions,
        normals: None,
        triangles,
        runs: Vec::new(),
    }
}

/// `mesh` with its vertex normals computed (uniform weighting).
fn with_normals(mut mesh: Mesh) -> Mesh {
    let n = phong_math::vertex_normals(
        &mesh.positions,
        &mesh.triangles,
        phong_math::NormalWeighting::Uniform,
    )
    .expect("valid indices");
    mesh.normals = Some(n);
    mesh
}

/// The harness' `scenes/sphere.json` around `mesh`.
fn scene(mesh: Mesh) -> Scene {
    Scene {
        camera: phong_testkit::harness_camera(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO),
        background: Vec3::ZERO,
        ambient: Vec3::splat(0.2),
        lights: phong_testkit::harness_lights(),
        materials: vec![Material {
            ka: Vec3::new(0.2, 0.05, 0.05),
            kd: Vec3::new(0.7, 0.15, 0.15),
            ks: Vec3::splat(0.5),
            shininess: 32.0,
            ..Material::default()
        }],
        meshes: vec![with_normals(mesh)],
    }
}
