//! The `serde` feature: every value type, f32 and f64, reads back what it wrote.

use alloc::format;
use alloc::string::ToString;
use alloc::vec;

use glam::{DVec3, Vec3};
use proptest::prelude::*;

use crate::{Illum, Light, Material, ShadeOptions, SpecularModel, SpecularPower, f64 as p64};

fn round_trip<T>(v: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    let text = serde_json::to_string(v).expect("serializes");
    serde_json::from_str(&text).expect("reads back what it wrote")
}

fn options() -> impl Strategy<Value = ShadeOptions> {
    (
        proptest::sample::select(SpecularModel::ALL.to_vec()),
        proptest::sample::select(vec![
            SpecularPower::Powf,
            SpecularPower::Integer,
            SpecularPower::Fast,
            SpecularPower::Schlick,
        ]),
    )
        .prop_map(|(specular, power)| ShadeOptions { specular, power })
}

fn illum() -> impl Strategy<Value = Illum> {
    proptest::sample::select(vec![Illum::Color, Illum::Diffuse, Illum::Specular])
}

#[test]
fn the_words_are_the_scene_formats() {
    for m in SpecularModel::ALL {
        let text = serde_json::to_string(&m).expect("serializes");
        assert_eq!(text, format!("\"{}\"", m.name()), "{m:?}");
    }
    assert_eq!(
        serde_json::to_string(&Illum::Diffuse).expect("serializes"),
        "\"diffuse\"",
        "kebab-case"
    );
    let err = serde_json::from_str::<SpecularModel>("\"blinn\"").expect_err("unknown");
    assert!(err.to_string().contains("blinn"), "names the value: {err}");
}

proptest! {
    #[test]
    fn f32_types_round_trip(
        ka in proptest::array::uniform3(0.0f32..1.0),
        kd in proptest::array::uniform3(0.0f32..1.0),
        shininess in 0.0f32..1e4,
        illum in illum(),
        p in proptest::array::uniform3(-1e30f32..1e30),
        point: bool,
        o in options(),
    ) {
        let m = Material { ka: Vec3::from(ka), kd: Vec3::from(kd), shininess, illum, ..Material::DEFAULT };
        prop_assert_eq!(round_trip(&m), m);
        let l = if point {
            Light::Point { position: Vec3::from(p), intensity: Vec3::from(kd) }
        } else {
            Light::Directional { to_light: Vec3::from(p), intensity: Vec3::from(ka) }
        };
        prop_assert_eq!(round_trip(&l), l);
        prop_assert_eq!(round_trip(&o), o);
    }

    #[test]
    fn f64_types_round_trip(
        ks in proptest::array::uniform3(0.0f64..1.0),
        shininess in 0.0f64..1e4,
        illum in illum(),
        p in proptest::array::uniform3(-1e300f64..1e300),
        point: bool,
    ) {
        let m = p64::Material { ks: DVec3::from(ks), shininess, illum, ..p64::Material::DEFAULT };
        prop_assert_eq!(round_trip(&m), m);
        let l = if point {
            p64::Light::Point { position: DVec3::from(p), intensity: DVec3::from(ks) }
        } else {
            p64::Light::Directional { to_light: DVec3::from(p), intensity: DVec3::from(ks) }
        };
        prop_assert_eq!(round_trip(&l), l);
    }
}
