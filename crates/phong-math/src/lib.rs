//! Robust vector and normal math for Phong shading: triangle and vertex
//! normals, crease splitting, reflection, angles and normal interpolation
//! (SLERP), for `f32` (the fast path, [`glam::Vec3`], at the crate root)
//! and `f64` (the reference precision, [`glam::DVec3`], in [`f64`](mod@f64)
//! with the same names).
//!
//! ```
//! use phong_math::{glam::Vec3, reflect, slerp, triangle_normal, vertex_normals, NormalWeighting};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // A counter-clockwise triangle in the z = 0 plane faces +z.
//! let n = triangle_normal(Vec3::ZERO, Vec3::X, Vec3::Y).ok_or("degenerate triangle")?;
//! assert_eq!(n, Vec3::Z);
//!
//! // The lecture's R = 2(L·N)N − L: both directions point away from the surface.
//! let to_light = Vec3::new(1.0, 0.0, 1.0).normalize();
//! let r = reflect(to_light, n);
//! assert!((r - Vec3::new(-1.0, 0.0, 1.0).normalize()).length() < 1e-6);
//!
//! // Vertex normals of a square made of two triangles.
//! let positions = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
//! let normals = vertex_normals(&positions, &[[0, 1, 2], [0, 2, 3]], NormalWeighting::Angle)?;
//! assert!(normals.iter().all(|&v| v == Vec3::Z));
//!
//! // Spherical interpolation keeps unit length and constant angular speed.
//! let halfway = slerp(Vec3::X, Vec3::Y, 0.5);
//! assert!((halfway - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
//! # Ok(())
//! # }
//! ```
//!
//! # Conventions
//!
//! Right-handed coordinates; triangles are counter-clockwise seen from the
//! side their normal points to (OpenGL, Wavefront OBJ); every direction
//! (`to_light`, `to_viewer`, `normal`) points *away* from the surface.
//! `docs/math.md` in the repository derives each formula and its error
//! bound; `docs/math-accuracy-and-speed.md` measures them against glam and
//! against the textbook formulas.
//!
//! # Guarantees
//!
//! No function panics, and none returns NaN for finite input. Every function
//! documents its formula and an error bound that a test checks; degenerate
//! input gives `None`, the zero vector or a documented fallback.
//!
//! # Feature flags
//!
//! - `std` (default): use the standard library's `sqrt`, `sin`, `atan2`,
//!   `mul_add`.
//! - `libm`: without `std`, take them from the `libm` crate (and enable
//!   glam's `libm` feature). One of the two is required; the crate is
//!   `no_std` + `alloc` otherwise.
//! - `serde` (off): `Serialize`/`Deserialize` on [`NormalWeighting`] (as its
//!   [`NormalWeighting::name`]) and glam's types; `no_std`-compatible.
//! - `mint` (off): glam's conversions from and to `mint` 0.5 types.
//!
//! Results can differ in the last bit between `std` and `libm` (their `sin`
//! and `atan2` round differently); the error bounds hold for both.
//!
//! On `wasm32-unknown-unknown` the default (`std`) builds and runs as it is:
//! nothing here reads a clock, a file or a thread (CI builds it for that
//! target).

#![no_std]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

/// The glam this crate takes and returns (0.34): pass its `Vec3` with no conversion.
pub use glam;

mod angle;
mod creases;
mod error;
mod interpolate;
mod normalize;
mod real;
mod reflect;
mod triangle_normal;
mod vertex_normals;
mod wide;

pub use error::IndexError;
pub use vertex_normals::NormalWeighting;

/// Instantiates every precision-generic item for one scalar type: the public
/// functions with their docs, each forwarding to one generic body (over the
/// private `real::Vector` and `real::Real` traits) in its module.
macro_rules! precision {
    ($F:ident, $V:ident, $shared:vis) => {
        use alloc::vec::Vec;
        use glam::$V;
        #[allow(unused_imports, reason = "re-exported from `f64` only")]
        $shared use $crate::{IndexError, NormalWeighting};

        $crate::normalize::impl_normalize!($F, $V);
        $crate::triangle_normal::impl_triangle_normal!($F, $V);
        $crate::vertex_normals::impl_vertex_normals!($F, $V);
        $crate::creases::impl_creases!($F, $V);
        $crate::reflect::impl_reflect!($F, $V);
        $crate::angle::impl_angle!($F, $V);
        $crate::interpolate::impl_interpolate!($F, $V);
    };
}

mod single {
    precision!(f32, Vec3, pub(crate));
}

pub use single::{
    CreaseSplit, angle_between, barycentric_nlerp, barycentric_slerp, nlerp, normalize, reflect,
    slerp, split_creases, triangle_normal, vertex_normals,
};

/// The same functions for `f64` ([`glam::DVec3`]): the reference precision.
///
/// Every item has the name, the behaviour and (in units of `f64::EPSILON`)
/// the error bound of its `f32` twin at the crate root.
///
/// ```
/// use phong_math::f64::{triangle_normal, angle_between};
/// use phong_math::glam::DVec3;
///
/// let n = triangle_normal(DVec3::ZERO, DVec3::X * 1e300, DVec3::Y * 1e-300);
/// assert_eq!(n, Some(DVec3::Z));
/// assert_eq!(angle_between(DVec3::X, DVec3::new(1.0, 1e-200, 0.0)), 1e-200);
/// ```
pub mod f64 {
    precision!(f64, DVec3, pub);
}

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
