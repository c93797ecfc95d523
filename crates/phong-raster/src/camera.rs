//! Camera stage: world space → clip space, exactly as `gluLookAt` followed by
//! `gluPerspective`.
//!
//! ```text
//! f = normalize(target − eye)     s = normalize(f × up)     u = s × f
//!
//!        ⎡  sₓ   s_y   s_z  −s·eye ⎤          ⎡ c/a  0      0            0      ⎤
//! View = ⎢  uₓ   u_y   u_z  −u·eye ⎥   Proj = ⎢  0   c      0            0      ⎥
//!        ⎢ −fₓ  −f_y  −f_z   f·eye ⎥          ⎢  0   0  (F+N)/(N−F)  2FN/(N−F)  ⎥
//!        ⎣  0    0     0      1    ⎦          ⎣  0   0     −1            0      ⎦
//!
//! c = cot(fovy/2), a = width/height, N = near, F = far
//! ```
//!
//! Clip coordinates are `Proj·View·p`; NDC `z/w` runs over [−1, 1] between the
//! near and the far plane, as in OpenGL. The product is formed in f64 and
//! rounded once to f32, so the only f32 rounding on a vertex is the one
//! matrix–vector product that OpenGL's vertex stage also performs.
//!
//! Design: the camera is validated here, once, and every later stage may
//! assume a finite, invertible projection. The alternative of accepting any
//! camera and letting NaN propagate into the rasterizer was turned down: a NaN
//! vertex position cast to fixed point is undefined behaviour in C and a
//! silent saturation in Rust, and either hides the user's mistake.

use glam::{DMat4, DVec3, DVec4, Mat4};

use crate::error::RenderError;
use crate::scene::Camera;

/// Smallest accepted `|up × (target − eye)|` relative to `|up|·|target − eye|`:
/// below this the camera's roll is undefined (up parallel to the view direction).
/// sin(1e-6 rad) is far below any useful camera and far above f64 rounding.
const MIN_UP_SINE: f64 = 1e-6;

/// The orthonormal frame of a checked camera (`gluLookAt`'s), in f64: unit
/// `forward = (target − eye)/|target − eye|`, `side = forward × up` normalised,
/// and the true `up = side × forward`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CameraFrame {
    pub(crate) eye: DVec3,
    pub(crate) forward: DVec3,
    pub(crate) side: DVec3,
    pub(crate) up: DVec3,
}

/// Checks every field of `camera` (the one place that does) and returns its frame.
///
/// # Errors
/// [`RenderError::InvalidCamera`] when a field is non-finite, `eye == target`,
/// `up` is zero or parallel to the view direction, `fovy_deg ∉ (0, 180)`,
/// `near ≤ 0` or `far ≤ near`.
pub(crate) fn camera_frame(camera: &Camera) -> Result<CameraFrame, RenderError> {
    let bad = |reason: &'static str| Err(RenderError::InvalidCamera { reason });
    let finite = camera.eye.is_finite()
        && camera.target.is_finite()
        && camera.up.is_finite()
        && camera.fovy_deg.is_finite()
        && camera.near.is_finite()
        && camera.far.is_finite();
    if !finite {
        return bad("a camera field is NaN or infinite");
    }
    if !(camera.fovy_deg > 0.0 && camera.fovy_deg < 180.0) {
        return bad("fovy_deg must lie in (0, 180)");
    }
    if camera.near <= 0.0 {
        return bad("near must be > 0");
    }
    if camera.far <= camera.near {
        return bad("far must be > near");
    }
    let eye = camera.eye.as_dvec3();
    let forward = camera.target.as_dvec3() - eye;
    let up = camera.up.as_dvec3();
    let (fl, ul) = (forward.length(), up.length());
    if fl == 0.0 || !fl.is_finite() {
        return bad("eye and target coincide");
    }
    if ul == 0.0 || !ul.is_finite() {
        return bad("up is the zero vector");
    }
    let f = forward / fl;
    let side = f.cross(up / ul);
    if side.length() < MIN_UP_SINE {
        return bad("up is parallel to the view direction");
    }
    let s = side.normalize();
    Ok(CameraFrame {
        eye,
        forward: f,
        side: s,
        up: s.cross(f),
    })
}

/// The world → clip matrix of `camera` for an image of aspect `width/height`.
///
/// # Errors
/// As [`camera_frame`], and when the matrix overflows f32.
pub(crate) fn world_to_clip(camera: &Camera, aspect: f64) -> Result<Mat4, RenderError> {
    let CameraFrame {
        eye,
        forward: f,
        side: s,
        up: u,
    } = camera_frame(camera)?;
    let view = DMat4::from_cols(
        DVec4::new(s.x, u.x, -f.x, 0.0),
        DVec4::new(s.y, u.y, -f.y, 0.0),
        DVec4::new(s.z, u.z, -f.z, 0.0),
        DVec4::new(-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0),
    );
    let (n, far) = (f64::from(camera.near), f64::from(camera.far));
    let c = 1.0 / (f64::from(camera.fovy_deg).to_radians() * 0.5).tan();
    let proj = DMat4::from_cols(
        DVec4::new(c / aspect, 0.0, 0.0, 0.0),
        DVec4::new(0.0, c, 0.0, 0.0),
        DVec4::new(0.0, 0.0, (far + n) / (n - far), -1.0),
        DVec4::new(0.0, 0.0, 2.0 * far * n / (n - far), 0.0),
    );
    let m = (proj * view).as_mat4();
    if !m.is_finite() {
        return Err(RenderError::InvalidCamera {
            reason: "the projection overflows f32",
        });
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Vec3, Vec4};

    fn cam() -> Camera {
        Camera {
            eye: Vec3::new(0.0, 0.0, 3.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fovy_deg: 90.0,
            near: 1.0,
            far: 5.0,
        }
    }

    /// f32 rounding of a product of O(1) matrices: a few ULP of 1.
    const CLIP_TOL: f32 = 1e-5;

    #[test]
    fn near_and_far_planes_map_to_minus_one_and_one() {
        let m = world_to_clip(&cam(), 1.0).unwrap();
        let near = m * Vec4::new(0.0, 0.0, 2.0, 1.0);
        let far = m * Vec4::new(0.0, 0.0, -2.0, 1.0);
        assert!(
            (near.z / near.w + 1.0).abs() < CLIP_TOL,
            "near → −1: {near}"
        );
        assert!((far.z / far.w - 1.0).abs() < CLIP_TOL, "far → +1: {far}");
        assert!((near.w - 1.0).abs() < CLIP_TOL, "w = distance: {near}");
    }

    #[test]
    fn fov_edge_maps_to_ndc_one() {
        // fovy 90°: at distance 3 the top of the view is y = 3.
        let m = world_to_clip(&cam(), 2.0).unwrap();
        let top = m * Vec4::new(0.0, 3.0, 0.0, 1.0);
        let right = m * Vec4::new(6.0, 0.0, 0.0, 1.0);
        assert!((top.y / top.w - 1.0).abs() < CLIP_TOL, "{top}");
        assert!((right.x / right.w - 1.0).abs() < CLIP_TOL, "{right}");
    }

    #[test]
    fn rejects_bad_cameras() {
        let mut c = cam();
        c.target = c.eye;
        assert!(world_to_clip(&c, 1.0).is_err(), "eye == target");
        let mut c = cam();
        c.up = Vec3::Z;
        assert!(world_to_clip(&c, 1.0).is_err(), "up parallel");
        let mut c = cam();
        c.near = 0.0;
        assert!(world_to_clip(&c, 1.0).is_err(), "near 0");
        let mut c = cam();
        c.far = 0.5;
        assert!(world_to_clip(&c, 1.0).is_err(), "far < near");
        let mut c = cam();
        c.fovy_deg = 180.0;
        assert!(world_to_clip(&c, 1.0).is_err(), "fov 180");
        let mut c = cam();
        c.eye.x = f32::NAN;
        assert!(world_to_clip(&c, 1.0).is_err(), "NaN");
    }
}
