//! Proptest strategies. Unit vectors come from a uniform height `z` and an azimuth
//! `φ` (Archimedes: a uniform `z` on [−1, 1] is uniform on the sphere), never by
//! rejection, so that shrinking stays on the sphere.

use glam::{DVec3, Vec3};
use proptest::prelude::*;

/// A unit vector in f64, uniform on the sphere (`|v|` within a few ulp of 1).
pub fn unit_dvec3() -> impl Strategy<Value = DVec3> {
    (-1.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A unit vector in f32, uniform on the sphere (`|v|` within 2⁻²² of 1).
pub fn unit_vec3() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..std::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A unit vector in f64 in the hemisphere around +z (`z ≥ 0`), uniform on it.
pub fn hemisphere_dvec3() -> impl Strategy<Value = DVec3> {
    (0.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// An RGB value with channels in [0, 1].
pub fn rgb() -> impl Strategy<Value = DVec3> {
    (0.0f64..=1.0, 0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(r, g, b)| DVec3::new(r, g, b))
}

/// A Phong exponent in [0, 10⁴]: log-uniform above 1, exact integers up to 512 a
/// third of the time, and [0, 1] the rest.
pub fn shininess() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0.0f64..=4.0).prop_map(|e| 10f64.powf(e)),
        (0u32..=512).prop_map(f64::from),
        0.0f64..=1.0,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest! {
        #[test]
        fn unit_vectors_are_unit(d in unit_dvec3(), f in unit_vec3(), h in hemisphere_dvec3()) {
            prop_assert!((d.length() - 1.0).abs() < 4.0 * f64::EPSILON, "|d| = {}", d.length());
            prop_assert!((f.length() - 1.0).abs() < 2f32.powi(-22), "|f| = {}", f.length());
            prop_assert!((h.length() - 1.0).abs() < 4.0 * f64::EPSILON && h.z >= 0.0, "h = {h}");
        }

        #[test]
        fn colours_and_exponents_stay_in_range(c in rgb(), n in shininess()) {
            prop_assert!(c.min_element() >= 0.0 && c.max_element() <= 1.0, "rgb {c}");
            prop_assert!((0.0..=1e4).contains(&n), "n = {n}");
        }
    }

    /// The sphere's octants are all reached: a strategy stuck on a half or a pole
    /// would pass the unit-length test.
    #[test]
    fn unit_vectors_cover_every_octant() {
        use proptest::strategy::ValueTree;
        use proptest::test_runner::TestRunner;
        let mut runner = TestRunner::deterministic();
        let mut seen = [false; 8];
        for _ in 0..2000 {
            let v = unit_dvec3()
                .new_tree(&mut runner)
                .expect("a value")
                .current();
            let octant =
                usize::from(v.x > 0.0) | usize::from(v.y > 0.0) << 1 | usize::from(v.z > 0.0) << 2;
            seen[octant] = true;
        }
        assert!(seen.iter().all(|&s| s), "octants reached: {seen:?}");
    }
}
