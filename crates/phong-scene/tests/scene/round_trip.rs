//! `save` then `parse` gives back the scene: the same `SceneFile` and, rendered, the same
//! image bit for bit, for scenes of every shape (generators and OBJ files, the three
//! material forms, every shading and specular word, both normals, every weighting, with
//! and without a crease angle) with arbitrary `f64`
//! values, not round ones, so the shortest-form printing of every number is tested too.

use std::io;
use std::path::{Path, PathBuf};

use glam::DVec3;
use phong_lighting::SpecularModel;
use phong_lighting::f64 as p64;
use phong_math::NormalWeighting;
use phong_raster::Shading;
use phong_raster::render;
use phong_scene::{
    CameraSpec, MaterialSpec, MeshSpec, NormalsName, ObjectSpec, Resolution, SceneFile,
    TransformSpec,
};
use proptest::prelude::*;

/// The OBJ and MTL files the generated scenes may name, served from memory.
const OBJ: &str = "mtllib t.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0.5\nvn 0 0 1\n\
                   usemtl a\nf 1//1 2//1 3//1\nusemtl b\nf 1 3 4\n";
const MTL: &str = "newmtl a\nKa 0.1 0 0\nKd 0.7 0.2 0.1\nKs 0.5 0.5 0.5\nNs 20\n\
                   newmtl b\nKd 0.1 0.6 0.3\nillum 1\n";

fn serve(path: &Path) -> io::Result<Vec<u8>> {
    match path.to_str() {
        Some("m/t.obj") => Ok(OBJ.as_bytes().to_vec()),
        Some("m/t.mtl") => Ok(MTL.as_bytes().to_vec()),
        _ => Err(io::Error::new(
            io::ErrorKind::NotFound,
            path.display().to_string(),
        )),
    }
}

fn cases() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(256);
    ProptestConfig::with_cases(cases)
}

fn vec3(lo: f64, hi: f64) -> impl Strategy<Value = DVec3> {
    (lo..hi, lo..hi, lo..hi).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn camera() -> impl Strategy<Value = CameraSpec> {
    // Eyes around the origin, never straight above or below it (up is +y).
    (
        0.0..std::f64::consts::TAU,
        -0.8f64..0.8,
        2.5f64..5.0,
        vec3(-0.2, 0.2),
        20.0f64..90.0,
        0.01f64..0.5,
        6.0f64..100.0,
    )
        .prop_map(|(phi, y, r, target, fovy_deg, near, far)| CameraSpec {
            eye: r * DVec3::new(
                phi.cos() * (1.0 - y * y).sqrt(),
                y,
                phi.sin() * (1.0 - y * y).sqrt(),
            ),
            target,
            up: DVec3::Y,
            fovy_deg,
            near,
            far,
        })
}

fn light() -> impl Strategy<Value = p64::Light> {
    prop_oneof![
        (vec3(-5.0, 5.0), vec3(0.0, 1.0)).prop_map(|(position, intensity)| p64::Light::Point {
            position,
            intensity
        }),
        (vec3(-1.0, 1.0), vec3(0.0, 1.0))
            .prop_filter("a direction", |(d, _)| d.length() > 1e-3)
            .prop_map(|(to_light, intensity)| p64::Light::Directional {
                to_light,
                intensity
            }),
    ]
}

fn material() -> impl Strategy<Value = Option<MaterialSpec>> {
    let names: Vec<&'static str> = phong_lighting::builtin_materials()
        .iter()
        .map(|b| b.name)
        .collect();
    prop_oneof![
        Just(None),
        proptest::sample::select(names).prop_map(|n| Some(MaterialSpec::Builtin(n.to_owned()))),
        (
            vec3(0.0, 0.3),
            vec3(0.0, 1.0),
            vec3(0.0, 1.0),
            0.0f64..200.0
        )
            .prop_map(|(ka, kd, ks, shininess)| Some(MaterialSpec::Inline {
                ka,
                kd,
                ks,
                shininess
            })),
        prop_oneof![Just("a"), Just("b")].prop_map(|name| Some(MaterialSpec::Mtl {
            path: PathBuf::from("m/t.mtl"),
            written: "m/t.mtl".to_owned(),
            name: name.to_owned(),
        })),
    ]
}

fn mesh() -> impl Strategy<Value = MeshSpec> {
    prop_oneof![
        (0u32..=2).prop_map(|level| MeshSpec::Icosphere { level }),
        (2u32..8, 3u32..12).prop_map(|(rings, segments)| MeshSpec::UvSphere { rings, segments }),
        Just(MeshSpec::Obj {
            path: PathBuf::from("m/t.obj"),
            written: "m/t.obj".to_owned(),
        }),
    ]
}

fn object() -> impl Strategy<Value = ObjectSpec> {
    (
        mesh(),
        material(),
        (0.1f64..1.5, vec3(-180.0, 180.0), vec3(-1.0, 1.0)),
        any::<bool>(),
        proptest::sample::select(NormalWeighting::ALL.to_vec()),
        // Crease angles anywhere in (0, 180], 180 itself included; only with computed
        // normals (the format refuses them with `file`).
        proptest::option::of(prop_oneof![1e-3f64..180.0, Just(180.0)]),
    )
        .prop_map(
            |(mesh, material, (scale, rotate_deg, translate), file_normals, weighting, crease)| {
                ObjectSpec {
                    key: String::new(), // numbered by `scene`
                    mesh,
                    material,
                    transform: TransformSpec {
                        scale,
                        rotate_deg,
                        translate,
                    },
                    normals: if file_normals {
                        NormalsName::File
                    } else {
                        NormalsName::Computed
                    },
                    weighting,
                    crease_deg: if file_normals { None } else { crease },
                }
            },
        )
}

prop_compose! {
    fn scene()(
        (width, height) in (1u32..=32, 1u32..=24),
        background in vec3(0.0, 0.3),
        camera in camera(),
        ambient in vec3(0.0, 0.5),
        lights in proptest::collection::vec(light(), 0..4),
        shading in proptest::sample::select(Shading::ALL.to_vec()),
        specular in proptest::sample::select(SpecularModel::ALL.to_vec()),
        mut objects in proptest::collection::vec(object(), 0..4),
    ) -> SceneFile {
        for (i, o) in objects.iter_mut().enumerate() {
            o.key = format!("objects[{i}]");
        }
        SceneFile {
            file: "s.json".to_owned(),
            base_dir: PathBuf::new(),
            resolution: Resolution::new(width, height).expect("small and not zero"),
            background,
            camera,
            ambient,
            lights,
            shading,
            specular,
            objects,
        }
    }
}

proptest! {
    #![proptest_config(cases())]

    #[test]
    fn load_of_save_renders_bit_identically(original in scene()) {
        let text = phong_scene::save(&original);
        let reread = SceneFile::parse(&text, "s.json", Path::new(""))
            .map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert_eq!(&reread, &original, "the same scene file");

        let a = original.build(None, serve).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let b = phong_scene::parse(&text, "s.json", Path::new(""), serve)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(a.options, b.options, "the same render options");
        prop_assert_eq!(&a.warnings, &b.warnings, "the same warnings");
        let fa = render(&a.scene, &a.options).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let fb = render(&b.scene, &b.options).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(fa.color.len(), (a.options.width * a.options.height) as usize);
        let same = fa
            .color
            .iter()
            .zip(&fb.color)
            .all(|(x, y)| x.to_array().map(f32::to_bits) == y.to_array().map(f32::to_bits));
        prop_assert!(same, "bit-identical images\n{}", text);
    }
}

/// A round trip is also the identity on the text: saving what was read back writes the
/// same text.
#[test]
fn save_is_a_fixed_point_on_the_example_scenes() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    for entry in std::fs::read_dir(&dir).expect("scenes/") {
        let path = entry.expect("entry").path();
        let file = SceneFile::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let once = phong_scene::save(&file);
        let again = phong_scene::save(
            &SceneFile::parse(&once, "x.json", &file.base_dir).unwrap_or_else(|e| panic!("{e}")),
        );
        assert_eq!(once, again, "{}", path.display());
    }
}
