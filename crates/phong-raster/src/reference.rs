//! The exact answer: an analytic sphere, ray-cast in f64 with exact normals.
//!
//! The rasterizer approximates a sphere by triangles, its normals by
//! interpolation and its lighting by evaluation at a few places. This module
//! removes all three approximations: every pixel centre casts a ray, the ray
//! meets the exact sphere, the normal there is `(p − c)/r`, and the lighting
//! equation of `phong-lighting` is evaluated in f64 at that point. The result
//! is what any of the shading techniques converges to as the mesh is refined,
//! so its difference from a rendered [`Frame`](crate::Frame) is the error of
//! the technique.
//!
//! The camera, the pixel-centre convention, the row order, the lights and the
//! clamping are those of the renderer (and of the llvmpipe harness'
//! `analytic_sphere` self-test): pixel `(x, y)` is the ray through the pixel
//! centre `(x + ½, y + ½)`, row 0 at the top.

use glam::{DVec3, Vec3};
use phong_lighting::{Material, SpecularModel, SpecularPower};
use phong_metrics::DiffAccumulator;

use crate::camera::{CameraFrame, camera_frame};
use crate::par::prelude::*;
use crate::scene::{Camera, Scene};

/// Largest image [`raycast_sphere`] makes: the renderer's [`MAX_PIXELS`](crate::MAX_PIXELS), 2²⁶ (1.6 GB of f64 colour).
const MAX_REFERENCE_PIXELS: u64 = crate::MAX_PIXELS;

/// An exact sphere for [`raycast_sphere`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyticSphere {
    /// Centre `c` in world space.
    pub center: DVec3,
    /// Radius `r`; a radius that is not finite and positive covers nothing.
    pub radius: f64,
    /// The sphere's material (widened to f64 exactly).
    pub material: Material,
}

/// Image size and lighting variant of a reference image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReferenceOptions {
    /// Width in pixels (default 640).
    pub width: u32,
    /// Height in pixels (default 480).
    pub height: u32,
    /// Specular term, `(R·V)ⁿ` or `(N·H)ⁿ` (default [`SpecularModel::Reflection`]).
    /// The power is always evaluated with [`SpecularPower::Powf`], the reference.
    pub specular: SpecularModel,
}

impl Default for ReferenceOptions {
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            specular: SpecularModel::Reflection,
        }
    }
}

/// The exact image of an [`AnalyticSphere`]: linear colours clamped to [0, 1]
/// and the set of pixels whose centre ray meets the sphere.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Linear RGB per pixel, row 0 at the top, clamped to [0, 1]; the scene's
    /// background where the sphere is not hit.
    pub color: Vec<DVec3>,
    /// `true` where the pixel-centre ray meets the sphere between the near
    /// and the far plane.
    pub covered: Vec<bool>,
}

/// Differences between a rendered image and a [`ReferenceImage`].
///
/// ```text
/// RMSE(S) = √( Σ_{pixels in S} Σ_{r,g,b} (rendered − reference)² / (3·|S|) )
/// ```
///
/// The *interior* is the set of pixels that are covered in the reference and
/// stay covered after eroding the coverage `margin` times with a 4-neighbour
/// cross (the harness' `_erode`): there, the difference is pure shading
/// error. The other pixels hold the silhouette, where the polygonal outline
/// of a mesh differs from the circle; their error is coverage error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceDifference {
    /// RMSE over all pixels.
    pub rmse: f64,
    /// RMSE over the interior (shading error); 0 if the interior is empty.
    pub rmse_interior: f64,
    /// Largest per-channel absolute difference in the interior.
    pub max_interior: f64,
    /// Number of interior pixels.
    pub interior_pixels: usize,
    /// RMSE over the pixels outside the interior (silhouette and background).
    pub rmse_outside: f64,
}

impl ReferenceImage {
    /// The interior mask: covered pixels that stay covered after `margin`
    /// erosions with a 4-neighbour cross (pixels outside the image count as
    /// not covered).
    #[must_use]
    pub fn interior(&self, margin: u32) -> Vec<bool> {
        let (w, h) = (self.width as usize, self.height as usize);
        let mut m = self.covered.clone();
        for _ in 0..margin {
            let prev = m.clone();
            for y in 0..h {
                for x in 0..w {
                    let i = y * w + x;
                    m[i] = prev[i]
                        && x > 0
                        && prev[i - 1]
                        && x + 1 < w
                        && prev[i + 1]
                        && y > 0
                        && prev[i - w]
                        && y + 1 < h
                        && prev[i + w];
                }
            }
        }
        m
    }

    /// Compares a rendered image (linear RGB, row 0 at the top, the layout of
    /// [`Frame::color`](crate::Frame)) with this reference.
    ///
    /// Returns `None` if `rendered` does not have `width·height` pixels.
    /// The metrics are `phong_metrics::Difference`'s (compensated f64 sums: within
    /// 4ε relative of the exact values); rendered colours are clamped to [0, 1] (NaN
    /// → 0) as they are compared, as the reference's are.
    #[must_use]
    pub fn compare(&self, rendered: &[Vec3], margin: u32) -> Option<ReferenceDifference> {
        if rendered.len() != self.color.len() {
            return None;
        }
        let interior = self.interior(margin);
        let mut all = DiffAccumulator::linear_only();
        let mut inside = DiffAccumulator::linear_only();
        let mut outside = DiffAccumulator::linear_only();
        for ((r, e), &is_inside) in rendered.iter().zip(&self.color).zip(&interior) {
            let (r, e) = (r.as_dvec3().to_array(), e.to_array());
            all.add(r, e);
            if is_inside {
                inside.add(r, e);
            } else {
                outside.add(r, e);
            }
        }
        let inside = inside.finish();
        Some(ReferenceDifference {
            rmse: all.finish().rmse_all(),
            rmse_interior: inside.rmse_all(),
            max_interior: inside.max_abs_all(),
            interior_pixels: inside.pixels as usize,
            rmse_outside: outside.finish().rmse_all(),
        })
    }
}

/// Ray-casts `sphere` under the camera, background, ambient light and lights
/// of `scene` (its meshes are ignored), in f64, with the exact normal.
///
/// ```text
/// f = normalize(target − eye), s = normalize(f × up), u = s × f
/// pixel (x, y):  ξ = (2(x + ½)/W − 1)·tan(fovy/2)·W/H
///                η = (1 − 2(y + ½)/H)·tan(fovy/2)
///                d = normalize(f + ξ·s + η·u)
/// hit:           p = eye + t·d,  t = −b ∓ √(r² − ‖q‖²),  b = d·(eye − c),
///                q = (eye − c) − b·d   (the first root whose eye depth t·(d·f)
///                lies in [near, far]; the back side is shown if the front is
///                clipped, lit with the outward normal as OpenGL does)
/// normal:        N = (p − c)/r
/// colour:        clamp(shade(material, Ia, lights, {p, N, V = normalize(eye − p)}), 0, 1)
/// ```
///
/// `shade` is `phong_lighting::f64::shade` with `options.specular` and
/// [`SpecularPower::Powf`]. Pixels whose ray misses get `scene.background`.
///
/// Error bound: for scenes whose coordinates are below 10³ in magnitude the
/// hit point, normal and colour are within 1e-9 of the exact values (tests
/// check it against closed-form images); silhouette pixels whose centre is
/// within that distance of the tangent ray may be classified either way.
///
/// Returns `None` for a camera the renderer also rejects (non-finite field,
/// `eye = target`, `up` zero or parallel to the view direction, `fovy_deg ∉
/// (0, 180)`, `near ≤ 0`, `far ≤ near`) and for images of more than 2²⁶
/// pixels. Never panics.
///
/// # Example
///
/// ```
/// use phong_raster::{AnalyticSphere, Camera, ReferenceOptions, Scene, raycast_sphere};
/// use glam::{DVec3, Vec3};
/// use phong_lighting::{Light, Material};
///
/// let scene = Scene {
///     camera: Camera { eye: Vec3::new(0.0, 0.0, 3.0), target: Vec3::ZERO, up: Vec3::Y,
///                      fovy_deg: 45.0, near: 0.1, far: 100.0 },
///     background: Vec3::ZERO,
///     ambient: Vec3::splat(0.2),
///     lights: vec![Light::Point { position: Vec3::new(3.0, 3.0, 4.0), intensity: Vec3::ONE }],
///     materials: vec![],
///     meshes: vec![],
/// };
/// let sphere = AnalyticSphere { center: DVec3::ZERO, radius: 1.0, material: Material::default() };
/// let options = ReferenceOptions { width: 64, height: 48, ..Default::default() };
/// let image = raycast_sphere(&scene, &sphere, &options).ok_or("invalid camera")?;
/// assert!(image.covered[24 * 64 + 32], "the centre pixel sees the sphere");
/// assert!(!image.covered[0], "the corner does not");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[must_use]
pub fn raycast_sphere(
    scene: &Scene,
    sphere: &AnalyticSphere,
    options: &ReferenceOptions,
) -> Option<ReferenceImage> {
    let (w, h) = (options.width, options.height);
    if u64::from(w) * u64::from(h) > MAX_REFERENCE_PIXELS {
        return None;
    }
    let rays = RayCamera::new(&scene.camera, w, h)?;
    let material = phong_lighting::f64::Material::from(sphere.material);
    let lights: Vec<phong_lighting::f64::Light> = scene.lights.iter().map(|&l| l.into()).collect();
    let ambient = scene.ambient.as_dvec3();
    let background = scene.background.as_dvec3();
    let shade_options = phong_lighting::f64::ShadeOptions {
        specular: options.specular,
        power: SpecularPower::Powf,
    };
    let (c, r) = (sphere.center, sphere.radius);
    let valid = c.is_finite() && r.is_finite() && r > 0.0;

    let width = w as usize;
    let mut color = vec![background; width * h as usize];
    let mut covered = vec![false; width * h as usize];
    if width == 0 || !valid {
        return Some(ReferenceImage {
            width: w,
            height: h,
            color,
            covered,
        });
    }
    color
        .par_chunks_mut(width)
        .zip(covered.par_chunks_mut(width))
        .enumerate()
        .for_each(|(y, (row, row_cov))| {
            for (x, (px, cov)) in row.iter_mut().zip(row_cov.iter_mut()).enumerate() {
                let d = rays.direction(x as u32, y as u32);
                if let Some(p) = rays.hit_sphere(d, c, r) {
                    let normal = ((p - c) / r).normalize_or_zero();
                    let to_viewer = (rays.eye - p).normalize_or_zero();
                    let point = phong_lighting::f64::SurfacePoint {
                        position: p,
                        normal,
                        to_viewer,
                    };
                    *px = phong_lighting::f64::shade_clamped(
                        &material,
                        ambient,
                        &lights,
                        &point,
                        &shade_options,
                    );
                    *cov = true;
                }
            }
        });
    Some(ReferenceImage {
        width: w,
        height: h,
        color,
        covered,
    })
}

/// The pixel-centre rays of a `gluLookAt` + `gluPerspective` camera, in f64.
#[derive(Clone, Copy, Debug)]
struct RayCamera {
    eye: DVec3,
    forward: DVec3,
    side: DVec3,
    up: DVec3,
    near: f64,
    far: f64,
    /// `tan(fovy/2)·W/H`, `tan(fovy/2)`.
    half_extent: (f64, f64),
    size: (f64, f64),
}

impl RayCamera {
    fn new(camera: &Camera, w: u32, h: u32) -> Option<Self> {
        let CameraFrame {
            eye,
            forward,
            side,
            up,
        } = camera_frame(camera).ok()?;
        let t = (f64::from(camera.fovy_deg).to_radians() * 0.5).tan();
        let (wf, hf) = (f64::from(w.max(1)), f64::from(h.max(1)));
        Some(Self {
            eye,
            forward,
            side,
            up,
            near: f64::from(camera.near),
            far: f64::from(camera.far),
            half_extent: (t * wf / hf, t),
            size: (wf, hf),
        })
    }

    /// Unit direction of the ray through the centre of pixel `(x, y)`.
    fn direction(&self, x: u32, y: u32) -> DVec3 {
        let xi = (2.0 * (f64::from(x) + 0.5) / self.size.0 - 1.0) * self.half_extent.0;
        let eta = (1.0 - 2.0 * (f64::from(y) + 0.5) / self.size.1) * self.half_extent.1;
        (self.forward + xi * self.side + eta * self.up).normalize()
    }

    /// The visible intersection of the ray `eye + t·d` (unit `d`) with the
    /// sphere, if any: the nearer root whose eye depth is in [near, far].
    fn hit_sphere(&self, d: DVec3, c: DVec3, r: f64) -> Option<DVec3> {
        let oc = self.eye - c;
        let b = d.dot(oc);
        // r² − ‖q‖² instead of b² − (‖oc‖² − r²): no cancellation when the
        // sphere is small and far away (Hearn & Baker; Haines et al., Ray
        // Tracing Gems, ch. 7).
        let q = oc - b * d;
        let disc = (r - q.length()) * (r + q.length());
        if disc <= 0.0 {
            return None;
        }
        let s = disc.sqrt();
        let depth_per_t = d.dot(self.forward);
        [-b - s, -b + s].into_iter().find_map(|t| {
            let depth = t * depth_per_t;
            (t > 0.0 && depth >= self.near && depth <= self.far).then(|| self.eye + t * d)
        })
    }
}
