//! What the tests, benchmarks and examples of several `phong` crates share, in one
//! place: the proptest strategies for directions and materials, a seeded generator
//! for benchmark inputs, UTF-16 test text, scratch folders and named pipes for the
//! output tests, and (feature `rig`)
//! the llvmpipe harness' lights and camera that the rasterizer's tests, benchmarks and
//! examples render with.
//!
//! A dev-dependency only (`publish = false`). The crates below `phong-raster` use it
//! without the `rig` feature, so their tests build no renderer.

mod encoding;
mod files;
mod rng;
pub use encoding::utf16_with_bom;
#[cfg(unix)]
pub use files::is_fifo;
pub use files::{is_symlink, mkfifo, pipe_reader, scratch_dir, sorted_names};
mod strategies;
pub use rng::SplitMix64;
pub use strategies::{hemisphere_dvec3, rgb, shininess, unit_dvec3, unit_vec3};

#[cfg(feature = "rig")]
mod rig;
#[cfg(feature = "rig")]
pub use rig::{harness_camera, harness_lights};
