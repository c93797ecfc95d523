//! What the tests, benchmarks and examples of several `phong` crates share, in one
//! place: the proptest strategies for directions and materials, a seeded generator
//! for benchmark inputs, UTF-16 test text, scratch folders, named pipes and read-only
//! files for the output tests, an assertion on text, and (feature `rig`)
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
pub use files::{in_read_only_folder, is_fifo, mode_of, old_file, set_mode};
pub use files::{is_symlink, mkfifo, pipe_reader, scratch_dir, shared_dir, sorted_names};
mod strategies;
mod text;
pub use rng::SplitMix64;
pub use strategies::{hemisphere_dvec3, rgb, shininess, unit_dvec3, unit_vec3};
pub use text::assert_contains;

#[cfg(feature = "rig")]
mod rig;
#[cfg(feature = "rig")]
pub use rig::{harness_camera, harness_lights};
