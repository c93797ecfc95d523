//! `Illum`, `Material` defaults and the MTL mapping.

use glam::Vec3;
use phong_lighting::{Illum, Material, ShadeOptions, SpecularModel, SpecularPower};

#[test]
fn from_mtl_maps_the_local_models_and_falls_back_for_the_rest() {
    assert_eq!(Illum::from_mtl(0), (Illum::Color, false), "0");
    assert_eq!(Illum::from_mtl(1), (Illum::Diffuse, false), "1");
    assert_eq!(Illum::from_mtl(2), (Illum::Specular, false), "2");
    for illum in 3..=10 {
        assert_eq!(Illum::from_mtl(illum), (Illum::Specular, true), "{illum}");
    }
    for illum in [11, 12, 100, u32::MAX] {
        assert_eq!(Illum::from_mtl(illum), (Illum::Specular, true), "{illum}");
    }
    for illum in [Illum::Color, Illum::Diffuse, Illum::Specular] {
        assert_eq!(
            Illum::from_mtl(illum.to_mtl()),
            (illum, false),
            "{illum:?} round trip"
        );
    }
}

#[test]
fn defaults_are_the_scene_format_grey() {
    let m = Material::default();
    assert_eq!(m.ka, Vec3::splat(0.2), "ka");
    assert_eq!(m.kd, Vec3::splat(0.8), "kd");
    assert_eq!(m.ks, Vec3::ZERO, "ks");
    assert_eq!(m.ke, Vec3::ZERO, "ke");
    assert_eq!(m.shininess, 1.0, "n");
    assert_eq!(m.illum, Illum::Specular, "illum");
    assert_eq!(m, Material::DEFAULT, "const and Default agree");
    let d = phong_lighting::f64::Material::default();
    assert_eq!(d.ka, glam::DVec3::splat(0.2), "f64 ka");
    assert_eq!(d.kd, glam::DVec3::splat(0.8), "f64 kd");
    assert_eq!(Illum::default(), Illum::Specular, "illum default");
    let o = ShadeOptions::default();
    assert_eq!(o.specular, SpecularModel::Reflection, "textbook R·V");
    assert_eq!(o.power, SpecularPower::Powf, "reference power");
}

#[test]
fn light_intensity_of_either_kind() {
    use phong_lighting::Light;
    let il = Vec3::new(0.1, 0.2, 0.3);
    let point = Light::Point {
        position: Vec3::ONE,
        intensity: il,
    };
    let sun = Light::Directional {
        to_light: Vec3::Y,
        intensity: il * 2.0,
    };
    assert_eq!(point.intensity(), il, "point");
    assert_eq!(sun.intensity(), il * 2.0, "directional");
}
