//! The f32 → f64 conversions are exact: narrowing the result gives back every bit,
//! for every finite input, subnormals and extremes included.

use glam::{DVec3, Vec3};
use phong_lighting::{Illum, Light, Material, SurfacePoint, f64 as r};
use proptest::prelude::*;

/// Any f32 components, NaN and ±∞ included (about one in three is not finite).
fn any_v3() -> impl Strategy<Value = Vec3> {
    let f = proptest::num::f32::NORMAL
        | proptest::num::f32::ZERO
        | proptest::num::f32::INFINITE
        | proptest::num::f32::QUIET_NAN
        | proptest::num::f32::NEGATIVE;
    (f, f, f).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn v3() -> impl Strategy<Value = Vec3> {
    // Any finite f32, subnormals and extremes included.
    let f = proptest::num::f32::NORMAL
        | proptest::num::f32::SUBNORMAL
        | proptest::num::f32::ZERO
        | proptest::num::f32::NEGATIVE;
    (f, f, f).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn back(v: DVec3) -> Vec3 {
    v.as_vec3()
}

fn same_bits(a: Vec3, b: Vec3) -> bool {
    a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits)
}

proptest! {
    #[test]
    fn material_widens_exactly(ka in v3(), kd in v3(), ks in v3(), ke in v3(),
                               n in proptest::num::f32::ANY, illum in 0u8..3) {
        let illum = [Illum::Color, Illum::Diffuse, Illum::Specular][illum as usize];
        let m = Material { ka, kd, ks, ke, shininess: n, illum };
        let w = r::Material::from(m);
        prop_assert!(same_bits(back(w.ka), ka) && same_bits(back(w.kd), kd), "ka/kd changed");
        prop_assert!(same_bits(back(w.ks), ks) && same_bits(back(w.ke), ke), "ks/ke changed");
        prop_assert_eq!((w.shininess as f32).to_bits(), n.to_bits(), "shininess changed");
        prop_assert_eq!(w.illum, illum, "illum changed");
    }

    #[test]
    fn lights_and_points_widen_exactly(a in v3(), b in v3(), c in v3(), point in any::<bool>()) {
        let l = if point {
            Light::Point { position: a, intensity: b }
        } else {
            Light::Directional { to_light: a, intensity: b }
        };
        match (l, r::Light::from(l)) {
            (Light::Point { .. }, r::Light::Point { position, intensity })
            | (Light::Directional { .. }, r::Light::Directional { to_light: position, intensity }) => {
                prop_assert!(same_bits(back(position), a) && same_bits(back(intensity), b),
                    "a light changed");
            }
            _ => prop_assert!(false, "the light changed its kind"),
        }
        let p = r::SurfacePoint::from(SurfacePoint { position: a, normal: b, to_viewer: c });
        prop_assert!(same_bits(back(p.position), a) && same_bits(back(p.normal), b)
            && same_bits(back(p.to_viewer), c), "a surface point changed");
    }

    /// `is_finite` is "every component of every field is finite", for both kinds
    /// and both precisions (the widening keeps NaN and ±∞, so the f64 light agrees).
    #[test]
    fn a_light_is_finite_when_every_field_is(
        a in any_v3(), b in any_v3(), point in any::<bool>()
    ) {
        let l = if point {
            Light::Point { position: a, intensity: b }
        } else {
            Light::Directional { to_light: a, intensity: b }
        };
        let expected = a.to_array().iter().chain(&b.to_array()).all(|x| x.is_finite());
        prop_assert_eq!(l.is_finite(), expected, "{:?}", l);
        prop_assert_eq!(r::Light::from(l).is_finite(), expected, "f64 {:?}", l);
    }
}
