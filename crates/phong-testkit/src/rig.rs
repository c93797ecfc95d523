//! The llvmpipe harness' rig (`../shared/peers/scenes/sphere.json`): its camera and
//! its two lights, one point light above right and a dim bluish directional fill.

use glam::Vec3;
use phong_lighting::Light;
use phong_raster::Camera;

/// The harness' two lights: a point light at (3, 3, 4) of intensity 0.8 and a
/// directional light towards (−1, 0.3, 0.5) of intensity (0.2, 0.25, 0.4).
pub fn harness_lights() -> Vec<Light> {
    vec![
        Light::Point {
            position: Vec3::new(3.0, 3.0, 4.0),
            intensity: Vec3::splat(0.8),
        },
        Light::Directional {
            to_light: Vec3::new(-1.0, 0.3, 0.5),
            intensity: Vec3::new(0.2, 0.25, 0.4),
        },
    ]
}

/// A camera at `eye` looking at `target`, y up, 45° vertical field of view, near 0.1,
/// far 100 (the harness' example cameras).
pub fn harness_camera(eye: Vec3, target: Vec3) -> Camera {
    Camera {
        eye,
        target,
        up: Vec3::Y,
        fovy_deg: 45.0,
        near: 0.1,
        far: 100.0,
    }
}
