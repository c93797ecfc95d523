//! Flat, Gouraud and Phong shading in a watertight, parallel, fixed-point
//! software rasterizer.
//!
//! ```
//! use phong_lighting::{Light, Material};
//! use phong_raster::{Camera, RenderOptions, Scene, Shading, icosphere, render};
//! use glam::Vec3;
//!
//! let scene = Scene {
//!     camera: Camera {
//!         eye: Vec3::new(0.0, 0.0, 3.0),
//!         target: Vec3::ZERO,
//!         up: Vec3::Y,
//!         fovy_deg: 45.0,
//!         near: 0.1,
//!         far: 100.0,
//!     },
//!     background: Vec3::ZERO,
//!     ambient: Vec3::splat(0.2),
//!     lights: vec![Light::Point { position: Vec3::new(3.0, 3.0, 4.0), intensity: Vec3::splat(0.8) }],
//!     materials: vec![Material::default()],
//!     meshes: vec![icosphere(3)],
//! };
//! let options = RenderOptions { width: 64, height: 48, shading: Shading::Phong, ..RenderOptions::default() };
//! let frame = render(&scene, &options)?;
//! assert_eq!(frame.color.len(), 64 * 48);
//! // The sphere covers the centre, the background the corner.
//! assert!(frame.color[24 * 64 + 32].x > 0.1);
//! assert_eq!(frame.to_rgba8()[..4], [0, 0, 0, 255]);
//! # Ok::<(), phong_raster::RenderError>(())
//! ```
//!
//! # Pipeline
//!
//! ```text
//! Scene ─► camera (gluLookAt · gluPerspective, f64 → f32)
//!       ─► clip (near, far and a ±32768-pixel guard band, in homogeneous space)
//!       ─► setup (snap to 1/256 pixel, edge functions, attribute planes, bins)
//!       ─► raster (32×32 tiles in parallel: visibility, then one shade per pixel)
//!       ─► Frame (linear RGB, row 0 at the top) ─► to_rgba8 / to_srgb8
//! ```
//!
//! Each stage's module documents its design and the alternative that was
//! turned down. The conventions are OpenGL's, so an image can be compared
//! pixel by pixel with Mesa's llvmpipe: pixel centres at `(x + ½, y + ½)`,
//! the top-left fill rule, `GL_LESS`, perspective-correct interpolation, no
//! culling and one-sided lighting by default, `round(255·clamp(I))` output.
//!
//! # Feature flags
//!
//! The crate always uses `std`. Both features are on by default; neither
//! changes a pixel.
//!
//! - `parallel` (default): the frame's steps run on rayon's thread pool
//!   (`RenderOptions::threads`). Without it there is no rayon dependency and
//!   every step runs in the same order on the calling thread (the frame's
//!   pieces do not depend on the thread count, so the image is bit-identical);
//!   `threads: Some(n)` is then accepted for any `n ≥ 1` and means one thread.
//! - `timing` (default): [`RenderStats::setup`] and [`RenderStats::raster`]
//!   are measured with `std::time::Instant`. Without it, and always on
//!   `wasm32-unknown-unknown` (which has no clock: `Instant::now` panics
//!   there), they are zero; time the call from outside instead (in a web
//!   page, `performance.now()` around it).
//! - `serde` (off): `Serialize`/`Deserialize` on [`Shading`] (the scene
//!   words, `{"adaptive": 0.5}` with its budget), [`Budget`] (a number,
//!   refused outside [0, 255] on the way in), [`Camera`], [`RenderOptions`],
//!   [`SimdPath`], [`Mesh`], [`MaterialRun`] and [`Scene`]; enables
//!   `phong-lighting`'s and `phong-math`'s `serde` and glam's. A deserialized
//!   scene or options are checked by [`render`] as any other.
//! - `mint` (off): glam's conversions from and to `mint` 0.5 types, so a
//!   caller on another math library passes its vectors with `.into()`.
//!
//! On `wasm32-unknown-unknown` build with `default-features = false`: rayon
//! would compile, but only fall back to the calling thread at run time. The
//! lane paths ([`SimdPath`]) run the target's baseline there: scalar code,
//! or 128-bit vectors when built with `-C target-feature=+simd128` (same
//! bits either way).

/// The glam this crate takes and returns (0.34): pass its `Vec3` with no conversion.
pub use glam;

mod adaptive;
mod bins;
mod camera;
mod clip;
mod edge;
mod error;
mod face;
mod fixed;
mod frame;
mod generators;
mod options;
mod par;
mod raster;
mod reference;
mod render;
mod scene;
#[cfg(feature = "serde")]
mod serde_budget;
mod setup;
mod shader;
mod simd;
mod transform;

pub use adaptive::{Budget, Technique};
pub use error::{MAX_DIMENSION, MAX_PIXELS, RenderError};
pub use frame::{Frame, RenderStats, TechniqueStats};
pub use generators::{icosphere, uv_sphere};
pub use options::{RenderOptions, Shading};
pub use reference::{
    AnalyticSphere, ReferenceDifference, ReferenceImage, ReferenceOptions, raycast_sphere,
};
pub use render::{Renderer, adaptive_choices, render};
pub use scene::{Camera, MaterialRun, Mesh, Scene};
pub use simd::SimdPath;
pub use transform::Transform;

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
