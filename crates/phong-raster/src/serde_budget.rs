//! `Budget` through serde: a plain number of 8-bit steps, checked on the way in.
//!
//! Written as its `lsb()`; read with `Budget::new`, so a value outside
//! [0, 255] or not finite is refused with a message naming it, never stored
//! (the invariant that makes `Eq` and `Hash` sound holds for deserialized
//! budgets too).

use serde::de::{Deserialize, Deserializer, Error};
use serde::ser::{Serialize, Serializer};

use crate::Budget;

impl Serialize for Budget {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_f64(self.lsb())
    }
}

impl<'de> Deserialize<'de> for Budget {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let lsb = f64::deserialize(deserializer)?;
        Budget::new(lsb).ok_or_else(|| {
            D::Error::custom(format_args!(
                "a budget is a number of 8-bit steps in [0, 255], got {lsb}"
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec3;
    use phong_lighting::{Illum, Light, Material, SpecularModel, SpecularPower};
    use proptest::prelude::*;

    use crate::{Budget, Camera, MaterialRun, Mesh, RenderOptions, Scene, Shading, SimdPath};

    fn round_trip<T>(v: &T) -> T
    where
        T: serde::Serialize + serde::de::DeserializeOwned,
    {
        let text = serde_json::to_string(v).expect("serializes");
        serde_json::from_str(&text).expect("reads back what it wrote")
    }

    #[test]
    fn budgets_outside_the_range_are_refused_with_the_value() {
        for bad in ["-0.5", "255.5", "1e300"] {
            let err = serde_json::from_str::<Budget>(bad).expect_err(bad);
            assert!(
                err.to_string()
                    .starts_with("a budget is a number of 8-bit steps in [0, 255], got"),
                "{bad}: {err}"
            );
        }
        assert!(
            serde_json::from_str::<Budget>("null").is_err(),
            "not a number"
        );
        assert_eq!(
            serde_json::from_str::<Budget>("255").ok(),
            Budget::new(255.0),
            "the top of the range"
        );
        let err = serde_json::from_str::<Shading>(r#"{"adaptive": 300}"#).expect_err("300");
        assert!(err.to_string().contains("got 300"), "inside Shading: {err}");
    }

    #[test]
    fn the_words_are_the_scene_formats() {
        for s in Shading::ALL {
            let text = serde_json::to_string(&s).expect("serializes");
            match s {
                Shading::Adaptive(_) => assert_eq!(text, r#"{"adaptive":0.5}"#, "with its budget"),
                _ => assert_eq!(text, format!("\"{}\"", s.name()), "{s:?}"),
            }
        }
        assert_eq!(
            serde_json::to_string(&SimdPath::Avx512).expect("serializes"),
            "\"avx512\"",
            "SimdPath::name"
        );
    }

    fn v3() -> impl Strategy<Value = Vec3> {
        proptest::array::uniform3(-1e6f32..1e6).prop_map(Vec3::from)
    }

    fn shading() -> impl Strategy<Value = Shading> {
        prop_oneof![
            proptest::sample::select(Shading::ALL.to_vec()),
            (0.0f64..=255.0).prop_map(|b| Shading::Adaptive(Budget::new(b).expect("in range"))),
        ]
    }

    fn options() -> impl Strategy<Value = RenderOptions> {
        (
            1u32..4096,
            1u32..4096,
            shading(),
            any::<bool>(),
            proptest::sample::select(vec![SpecularPower::Powf, SpecularPower::Schlick]),
            1u32..8,
            proptest::option::of(1usize..64),
            proptest::sample::select(vec![SimdPath::Auto, SimdPath::Scalar, SimdPath::Avx2]),
        )
            .prop_map(
                |(width, height, shading, blinn, power, supersample, threads, simd)| {
                    RenderOptions {
                        width,
                        height,
                        shading,
                        specular: if blinn {
                            SpecularModel::HalfVector
                        } else {
                            SpecularModel::Reflection
                        },
                        power,
                        cull_backfaces: blinn,
                        supersample,
                        threads,
                        simd,
                    }
                },
            )
    }

    fn scene() -> impl Strategy<Value = Scene> {
        (
            (v3(), v3(), v3(), 1.0f32..170.0, 0.01f32..1.0, 2.0f32..1e4),
            v3(),
            proptest::collection::vec((v3(), v3(), any::<bool>()), 0..3),
            proptest::collection::vec(v3(), 3..9),
            any::<bool>(),
            0.0f32..500.0,
        )
            .prop_map(
                |(cam, ambient, lights, positions, with_normals, shininess)| {
                    let (eye, target, up, fovy_deg, near, far) = cam;
                    let n = positions.len() as u32;
                    Scene {
                        camera: Camera {
                            eye,
                            target,
                            up,
                            fovy_deg,
                            near,
                            far,
                        },
                        background: ambient * 0.5,
                        ambient,
                        lights: lights
                            .into_iter()
                            .map(|(a, b, point)| {
                                if point {
                                    Light::Point {
                                        position: a,
                                        intensity: b,
                                    }
                                } else {
                                    Light::Directional {
                                        to_light: a,
                                        intensity: b,
                                    }
                                }
                            })
                            .collect(),
                        materials: vec![Material {
                            shininess,
                            illum: Illum::Diffuse,
                            ..Material::DEFAULT
                        }],
                        meshes: vec![Mesh {
                            normals: with_normals.then(|| positions.clone()),
                            triangles: vec![[0, 1, n - 1]],
                            runs: vec![MaterialRun {
                                first: 0,
                                count: 1,
                                material: 0,
                            }],
                            positions,
                        }],
                    }
                },
            )
    }

    proptest! {
        #[test]
        fn options_round_trip(o in options()) {
            prop_assert_eq!(round_trip(&o), o);
        }

        #[test]
        fn scenes_round_trip_bit_for_bit(s in scene()) {
            // f32 is written in its shortest form and read back exactly.
            prop_assert_eq!(round_trip(&s), s);
        }
    }
}
