//! The phong scene-file format: one JSON file per picture (image, camera, lights, objects
//! and how to shade them), the format the llvmpipe reference harness reads too.
//!
//! [`load`] reads a file and everything it names and gives a [`LoadedScene`]: the
//! renderer's [`phong_raster::Scene`], the [`phong_raster::RenderOptions`] the file asks
//! for, and the warnings. [`parse`] does the same from text, reading the OBJ and MTL files
//! the scene names through a callback, so it runs without a file system (wasm, fuzzing).
//! [`save`] writes a scene back.
//!
//! ```
//! use std::path::Path;
//! use phong_raster::Shading;
//! use phong_scene::ErrorKind;
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let text = r#"{"resolution": [64, 48],
//!   "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0],
//!              "fovy_deg": 45, "near": 0.1, "far": 100},
//!   "lights": [{"type": "directional", "direction_to_light": [0, 0, 1], "intensity": [1, 1, 1]}],
//!   "objects": [{"mesh": {"generator": "icosphere", "level": 2}, "material": "jade"}]}"#;
//! // This scene names no file: the resolver is never called.
//! let no_files = |p: &Path| Err(std::io::Error::new(std::io::ErrorKind::NotFound, p.display().to_string()));
//! let loaded = phong_scene::parse(text, "s.json", Path::new(""), no_files)?;
//! assert_eq!(loaded.file.shading, Shading::Phong); // the default
//! assert_eq!((loaded.options.width, loaded.options.height), (64, 48));
//! let frame = phong_raster::render(&loaded.scene, &loaded.options)?;
//! assert!(frame.color[24 * 64 + 32].y > 0.5, "the jade sphere covers the centre");
//!
//! // Strict: a wrong type names the file and the key, and says where the key is.
//! let bad = text.replace("\"level\": 2", "\"level\": \"2\"");
//! let err = phong_scene::parse(&bad, "s.json", Path::new(""), no_files).unwrap_err();
//! assert_eq!(err.to_string(),
//!     "s.json: key 'objects[0].mesh.level': expected an integer, got the string \"2\"");
//! assert_eq!(err.kind, ErrorKind::Invalid);
//! assert_eq!(err.location().map(|l| (l.line, l.column)), Some((5, 51)));
//! # Ok(())
//! # }
//! ```
//!
//! # The format
//!
//! `docs/scene-format.md` of the shared folder (`../shared/docs/scene-format.md` beside
//! the repository) defines it; each public type here documents the key it holds, its
//! default and its range. Checking is strict, as the format asks: an unknown key (with a
//! "did you mean" suggestion), a duplicate key, a missing required key, a wrong type, a
//! fraction where a count is needed, a value out of range, and `NaN` or `Infinity` (not
//! JSON) are refused, each error naming the file and the key path
//! (`objects[1].transform.scale`) and, through [`SceneError::location`], its line and
//! column.
//!
//! # Why a hand-written checker and not serde structs
//!
//! The checker walks a JSON tree of its own ([`serde_json`] still does the tokenising and
//! refuses `NaN`) instead of deserialising into `#[serde(deny_unknown_fields)]` structs
//! through a path-aware deserializer such as `serde_path_to_error`. The checker was moved
//! here unchanged from the `phong` command, where it was written for these messages, and
//! serde would lose three kinds of them (it does refuse duplicate struct fields):
//!
//! - Wrong types: serde says `invalid type: string "0.5", expected f64`; the format's
//!   users read `expected a finite number, got the string "0.5"`, and for a count
//!   `expected an integer, got the number 64` (the tree keeps `64` and `64.0` apart).
//! - The keys of several shapes (`material` is a name, `{"mtl", "name"}` or the four
//!   coefficients; `mesh` is a path or a generator): an untagged enum reports "data did
//!   not match any variant" instead of the key that is wrong and why.
//! - Suggestions: `deny_unknown_fields` lists the expected fields but suggests none; here
//!   `trasform` gets "did you mean 'transform'?".
//!
//! serde's line:column would be the one thing gained; the checker gets it by scanning the
//! text again along the key path when it reports an error (errors are rare, so no
//! position is kept per value). The cost is the checker's size, about 550 lines, tested
//! key by key: every key of a full scene is given a value of every JSON type and must be
//! accepted or blamed on a key of the same entry.
//!
//! # Feature flags
//!
//! None of its own. It depends on `phong-raster` without that crate's
//! default features (`parallel`, `timing`), so the program that renders
//! chooses them with its own `phong-raster` dependency. On
//! `wasm32-unknown-unknown` (checked in CI; the web page builds its scenes
//! this way) use [`parse`] or [`SceneFile::build`] with a resolver that
//! serves the files: [`load`] and [`read_file`] read the file system, which
//! that target does not have (they return an error, never panic).

/// The glam this crate takes and returns (0.34): pass its `Vec3` with no conversion.
pub use glam;

mod build;
mod camera_spec;
mod check;
mod error;
mod json;
mod limits;
mod loaded_scene;
mod locate;
mod object_spec;
mod resolution;
mod save;
mod scene_file;

use std::io;
use std::path::Path;

pub use build::builtin_material;
pub use camera_spec::CameraSpec;
pub use error::{ErrorKind, Location, SceneError};
pub use limits::{HARNESS_MAX_LIGHTS, MAX_GENERATED_TRIANGLES, MAX_UV_RINGS, MAX_UV_SEGMENTS};
pub use loaded_scene::{LoadedScene, ObjectReport};
pub use object_spec::{
    MaterialSpec, MeshSpec, NormalsName, ObjectSpec, TransformSpec, check_crease_deg,
};
pub use resolution::{MAX_SIDE, Resolution};
pub use save::save;
pub use scene_file::SceneFile;

/// Reads the scene file at `path` and everything it names, relative paths resolved
/// against the scene file's folder, and builds the renderer's scene.
///
/// ```no_run
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let loaded = phong_scene::load("scenes/multi_objects.json")?;
/// for w in &loaded.warnings {
///     eprintln!("warning: {w}");
/// }
/// let frame = phong_raster::render(&loaded.scene, &loaded.options)?;
/// # Ok(())
/// # }
/// ```
///
/// # Errors
/// An unreadable or malformed scene file, or a missing or malformed file it names; see
/// [`SceneFile::parse`] and [`SceneFile::build`].
pub fn load(path: impl AsRef<Path>) -> Result<LoadedScene, SceneError> {
    let source = scene_file::Source::read(path.as_ref())?;
    parse(&source.text, &source.file, &source.base_dir, read_file)
}

/// Parses the text of a scene file and builds the renderer's scene, reading the files the
/// scene names through `read`.
///
/// `file` names the scene in messages; `base_dir` is joined to the relative paths the
/// scene names (the empty path leaves them as written). `read` gets each joined path (a
/// `mtllib` joined to its OBJ's folder) and returns the file's bytes or an error, an
/// [`io::ErrorKind::NotFound`] one for a file that does not exist; see
/// [`SceneFile::build`].
///
/// # Errors
/// Those of [`SceneFile::parse`] and [`SceneFile::build`], located in `text`.
pub fn parse<R>(text: &str, file: &str, base_dir: &Path, read: R) -> Result<LoadedScene, SceneError>
where
    R: FnMut(&Path) -> io::Result<Vec<u8>>,
{
    SceneFile::parse(text, file, base_dir)?
        .build(None, read)
        .map_err(|e| e.located(text))
}

/// The resolver of [`load`]: the file at `path` in the file system ([`std::fs::read`]).
///
/// # Errors
/// Those of [`std::fs::read`].
pub fn read_file(path: &Path) -> io::Result<Vec<u8>> {
    std::fs::read(path)
}

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
