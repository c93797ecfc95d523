//! An entry of the `lights` key.

use glam::DVec3;
use phong_lighting::Light;

/// One entry of `lights`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightSpec {
    /// `{"type": "point", "position", "intensity"}`.
    Point {
        /// World-space position.
        position: DVec3,
        /// RGB intensity `Il`.
        intensity: DVec3,
    },
    /// `{"type": "directional", "direction_to_light", "intensity"}`.
    Directional {
        /// Direction from the surface towards the light, not zero, any length.
        to_light: DVec3,
        /// RGB intensity `Il`.
        intensity: DVec3,
    },
}

impl LightSpec {
    /// The renderer's light (f32).
    pub fn to_light(&self) -> Light {
        match *self {
            LightSpec::Point {
                position,
                intensity,
            } => Light::Point {
                position: position.as_vec3(),
                intensity: intensity.as_vec3(),
            },
            LightSpec::Directional {
                to_light,
                intensity,
            } => Light::Directional {
                to_light: to_light.as_vec3(),
                intensity: intensity.as_vec3(),
            },
        }
    }
}
