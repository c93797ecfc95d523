//! The Phong illumination model at one surface point: materials, lights and the
//! options for evaluating the specular power.
//!
//! ```text
//! I = ke + ka·Ia + Σᵢ Ilᵢ · ( kd·max(0, Lᵢ·N) + ks·max(0, Rᵢ·V)ⁿ )
//! Rᵢ = 2(Lᵢ·N)N − Lᵢ          (specular term only where Lᵢ·N > 0)
//! ```
//!
//! All directions point away from the surface: `N` the unit normal, `L` towards
//! the light, `V` towards the viewer. Colours are linear RGB, products are per
//! channel. Sources: B. T. Phong, "Illumination for Computer Generated
//! Pictures", *Communications of the ACM* 18(6), 1975, 311–317 (the model);
//! J. F. Blinn, "Models of Light Reflection for Computer Synthesized Pictures",
//! SIGGRAPH 1977 (the half vector, [`SpecularModel::HalfVector`]); the Wavefront
//! MTL specification (the `illum` models, [`Illum`]).
//!
//! ```
//! use glam::Vec3;
//! use phong_lighting::{Light, Material, ShadeOptions, SurfacePoint, shade_clamped};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let jade = Material::named("Jade").ok_or("jade is a built-in material")?;
//! let lights = [Light::Directional { to_light: Vec3::Z, intensity: Vec3::ONE }];
//! let point = SurfacePoint { position: Vec3::ZERO, normal: Vec3::Z, to_viewer: Vec3::Z };
//! let colour = shade_clamped(&jade, Vec3::splat(0.2), &lights, &point, &ShadeOptions::default());
//! // Light, normal and viewer coincide: ka·Ia + kd + ks, clamped to [0, 1].
//! let expected = (jade.ka * 0.2 + jade.kd + jade.ks).min(Vec3::ONE);
//! assert!((colour - expected).abs().max_element() < 1e-6);
//! # Ok(())
//! # }
//! ```
//!
//! # What is computed
//!
//! Only the terms a material needs ("model only what a scene needs"):
//! `illum 0` ([`Illum::Color`]) returns `kd` without looking at the lights,
//! `illum 1` ([`Illum::Diffuse`]) and materials with `ks = 0` skip all specular
//! work. `docs/lighting.md` in the repository has the measurements.
//!
//! # Precision
//!
//! f32 (`glam::Vec3`) at the crate root; the same names for f64
//! (`glam::DVec3`) in [`f64`](mod@f64), generated from one body so the two cannot drift
//! apart. The f64 path is the reference the tests compare the f32 path with.
//!
//! # Feature flags
//!
//! - `std` (default): use the standard library's `sqrt` and `powf`.
//! - `libm`: for `no_std` builds, use the `libm` crate instead. One of the two
//!   must be enabled.
//! - `serde` (off): `Serialize`/`Deserialize` on [`Material`], [`Light`],
//!   [`SpecularModel`] (as its [`SpecularModel::name`]), [`SpecularPower`],
//!   [`Illum`] and [`ShadeOptions`], f32 and f64; `no_std`-compatible.
//! - `mint` (off): glam's conversions from and to `mint` 0.5 types.
//!
//! On `wasm32-unknown-unknown` the default (`std`) builds and runs as it is
//! (CI builds it for that target; the web page runs it).
#![no_std]

#[cfg(feature = "std")]
extern crate std;

extern crate alloc;

/// The glam this crate takes and returns (0.34): pass its `Vec3` with no conversion.
pub use glam;

mod float;
mod illum;
mod lanes;
mod light;
mod material;
mod names;
mod options;
mod power;
mod shade;
mod surface_point;
mod table;
mod vector;
mod widen;

#[cfg(all(test, feature = "serde"))]
mod serde_tests;

pub use illum::Illum;
pub use lanes::{
    LANES, LaneMask, Lanes, SurfaceLanes, Vec3Lanes, shade_lanes, specular_power_lanes,
};
pub use names::closest_material_names;
pub use options::{ShadeOptions, SpecularModel, SpecularPower};
pub use vector::shade_lanes_with;

material::material_items!(f32, Vec3, "phong_lighting");
light::light_items!(f32, Vec3);
surface_point::surface_point_items!(f32, Vec3);
power::power_items!(f32, "phong_lighting");
shade::shade_items!(f32, Vec3, "phong_lighting");

/// The same names as the crate root, in f64 (`glam::DVec3`): the reference
/// precision the tests and the study's ground truth use.
///
/// ```
/// use glam::DVec3;
/// use phong_lighting::f64::{Light, Material, ShadeOptions, SurfacePoint, shade};
///
/// let m = Material::default();
/// let lights = [Light::Point { position: DVec3::new(0.0, 0.0, 5.0), intensity: DVec3::ONE }];
/// let p = SurfacePoint { position: DVec3::ZERO, normal: DVec3::Z, to_viewer: DVec3::Z };
/// let i = shade(&m, DVec3::splat(0.5), &lights, &p, &ShadeOptions::default());
/// // ka·Ia + kd·1 (ks = 0 in the default material).
/// assert_eq!(i, DVec3::splat(0.2 * 0.5 + 0.8));
/// ```
pub mod f64 {
    use glam::DVec3;

    pub use crate::illum::Illum;
    pub use crate::names::closest_material_names;
    pub use crate::options::{ShadeOptions, SpecularModel, SpecularPower};

    crate::material::material_items!(f64, DVec3, "phong_lighting::f64");
    crate::light::light_items!(f64, DVec3);
    crate::surface_point::surface_point_items!(f64, DVec3);
    crate::power::power_items!(f64, "phong_lighting::f64");
    crate::shade::shade_items!(f64, DVec3, "phong_lighting::f64");
}

use glam::Vec3;
/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
