//! The `phong` command line: scene files, OBJ models, the lecture's comparison figures and
//! timings, on top of the `phong-*` crates.
//!
//! This crate is the only one of the workspace that touches arguments, input files, PNG
//! output and the terminal; every file it writes goes through `phong-output` (regular
//! files replaced whole, symbolic links followed, devices and pipes written directly, `-`
//! for standard output), whose [`Destination`] and [`OutputError`] it re-exports. Scene
//! files (the JSON format of `docs/scene-format.md`, which the llvmpipe reference harness
//! reads too) are read and written by `phong-scene`, whose types it re-exports. Its
//! library half holds the image labelling, image sizes and the stage timings, so tests
//! and other tools can use them.
//!
//! ```
//! use std::path::Path;
//! use phong_cli::{SceneFile, Shading};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = r#"{"resolution": [64, 48],
//!   "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0],
//!              "fovy_deg": 45, "near": 0.1, "far": 100},
//!   "objects": [{"mesh": {"generator": "icosphere", "level": 2}, "material": "jade"}]}"#;
//! let scene = SceneFile::parse(text, "s.json", Path::new("."))?;
//! assert_eq!(scene.shading, Shading::Phong); // the default
//!
//! // Strict: a wrong type names the file and the key.
//! let bad = text.replace("\"level\": 2", "\"level\": \"2\"");
//! let err = SceneFile::parse(&bad, "s.json", Path::new(".")).unwrap_err();
//! assert_eq!(err.to_string(),
//!     "s.json: key 'objects[0].mesh.level': expected an integer, got the string \"2\"");
//! # Ok(())
//! # }
//! ```
//!
//! # Feature flags
//!
//! None.

mod cli;
mod commands;
mod encode;
mod label;
mod progress;
mod size;
mod stats;

pub use cli::PngSize;
pub use cli::{CheckArgs, DiffArgs, DiffOptions, OverLimit, ProfileArgs};
pub use cli::{
    Cli, Command, CompareArgs, FrameArgs, InfoArgs, MaterialsArgs, RenderArgs, ShininessArgs,
    StudyArgs,
};
pub use cli::{Crease, EdgeArgs, EdgesArgs};
pub use commands::PART_OBJ;
pub use commands::ThresholdsExceeded;
pub use commands::{COMPARE_SCENE, DEFAULT_BUNNY, DEFAULT_SCENE, run};
pub use encode::encode_png;
pub use label::{
    Canvas, DETAIL_COLOR, FIGURE_BACKGROUND, GAP, Panel, TITLE_COLOR, TextSize, compose, fit_text,
    text_width,
};
pub use phong_lighting::SpecularModel;
pub use phong_math::NormalWeighting;
pub use phong_output::{Destination, OutputError};
pub use phong_raster::Shading;
pub use phong_scene::{
    CameraSpec, HARNESS_MAX_LIGHTS, LoadedScene, MAX_GENERATED_TRIANGLES, MAX_UV_RINGS,
    MAX_UV_SEGMENTS, MaterialSpec, MeshSpec, NormalsName, ObjectReport, ObjectSpec, SceneError,
    SceneFile, TransformSpec, save as scene_to_json,
};
pub use size::{
    BYTES_PER_PIXEL, BYTES_PER_SAMPLE, FALLBACK_BUDGET, FrameSize, MAX_SIDE, SizeError,
    memory_budget,
};
pub use stats::{StageTimes, StatsReport, TechniqueCount, Techniques, TimesMs, median};

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
