//! The `camera` key.

use glam::DVec3;
use phong_raster::Camera;

/// The `camera` key: `gluLookAt(eye, target, up)` then `gluPerspective(fovy_deg, W/H, near, far)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSpec {
    /// Eye position.
    pub eye: DVec3,
    /// Point looked at; differs from `eye`.
    pub target: DVec3,
    /// Up vector; not zero and not parallel to `target − eye`.
    pub up: DVec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub fovy_deg: f64,
    /// Near clip distance, > 0.
    pub near: f64,
    /// Far clip distance, > `near`.
    pub far: f64,
}

impl CameraSpec {
    /// The renderer's camera (f32; the renderer builds its matrices from it in f64).
    pub fn to_camera(&self) -> Camera {
        Camera {
            eye: self.eye.as_vec3(),
            target: self.target.as_vec3(),
            up: self.up.as_vec3(),
            fovy_deg: self.fovy_deg as f32,
            near: self.near as f32,
            far: self.far as f32,
        }
    }
}
