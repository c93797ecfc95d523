//! Wavefront `.mtl` materials and `.obj` scenes for the Phong model, with
//! errors that name file, line and column.
//!
//! ```
//! use phong_lighting::Illum;
//! use phong_mtl::{parse_mtl, parse_obj, ObjOptions, Strictness};
//!
//! let mtl = b"newmtl red\nKa 0.4 0.4 0.4\nKd 0.3 0 0\nKs 0.3 0.3 0.3\nillum 2\nNs 60\n";
//! let lib = parse_mtl(mtl, "pippo.mtl", Strictness::default())?;
//! let (red, warnings) = lib.materials[0].to_material();
//! assert_eq!((red.shininess, red.illum), (60.0, Illum::Specular));
//! assert!(warnings.is_empty());
//!
//! let obj = b"mtllib pippo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
//! let model = parse_obj(obj, "pippo.obj", &ObjOptions::default(), |_| Ok(mtl.to_vec()))?;
//! assert_eq!(model.triangles, [[0, 1, 2]]);
//! assert_eq!(model.materials[0].0, "red");
//!
//! let err = parse_mtl(b"newmtl a\nKd 0,3 0 0\n", "bad.mtl", Strictness::Lenient).unwrap_err();
//! assert_eq!(err.to_string(), "bad.mtl:2:4: Kd: expected a number, found \"0,3\"");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # MTL
//!
//! [`parse_mtl`] reads every statement of the Wavefront MTL spec into an
//! [`MtlMaterial`]: colours in all three forms (`r g b`, `spectral`, `xyz`),
//! `Ns`, `Ni`, `d` (with `-halo`), `Tr`, `illum`, `sharpness`, and the texture
//! statements with their options parsed ([`TextureMap`]). What the local
//! Phong model cannot draw stays in the data and is reported as a warning by
//! [`MtlMaterial::to_material`]; unknown statements are kept and warned
//! about. It does not use tobj: tobj 4.0.5 panics on `Kd 0.5`, rejects the
//! spec's `spectral`/`xyz` forms, `d -halo` and `illum 2.0`, and its errors
//! name no file or line (the project's `docs/mtl-files.md` compares both on
//! every test file).
//!
//! A file yields all its errors at once ([`MtlErrors`]). [`Strictness`]
//! decides whether values outside the spec's ranges are errors
//! (`Strict`) or clamped with a warning (`Lenient`, the default).
//! Parsing never panics, for any bytes (fuzzed with cargo-fuzz and
//! property-tested).
//!
//! # OBJ
//!
//! [`load_obj`] / [`parse_obj`] return an [`ObjModel`]: positions per OBJ `v`,
//! fan-triangulated faces, file normals per corner (or computed ones,
//! smooth or following the smoothing groups: [`Normals`]), smoothing groups
//! per triangle, and runs of materials
//! resolved through `mtllib`/`usemtl`. The geometry is read by one pass of
//! this crate that validates the file (so bad input is an error naming file,
//! line and column, never a panic) and keeps what tobj drops (`s`, `usemtl`
//! order, per-corner normal indices); tobj is not a dependency, but the
//! tests check every OBJ file of the project against it.
//!
//! # Feature flags
//!
//! None. On `wasm32-unknown-unknown` (checked in CI) the parsers run as
//! anywhere; `load_mtl` and `load_obj` read files with `std::fs`, which
//! returns an error on that target, so there pass the bytes to
//! [`parse_mtl`] and [`parse_obj`] (with an MTL reader of your own).

/// The glam this crate takes and returns (0.34): pass its `Vec3` with no conversion.
pub use glam;

mod diagnostic;
mod encoding;
mod error;
mod lexer;
mod mtl_defaults;
mod mtl_material;
mod obj;
mod parse_mtl;
mod to_material;

pub use diagnostic::{Diagnostic, Severity, Strictness};
pub use error::{MtlError, MtlErrors, ObjError};
pub use mtl_defaults::MtlDefaults;
pub use mtl_material::{
    Channel, ColorSpec, Dissolve, MapKind, MtlMaterial, ReflectionType, TextureMap, TextureOptions,
    UnknownStatement,
};
pub use obj::{MaterialRun, Normals, ObjModel, ObjOptions, load_obj, parse_obj};
pub use parse_mtl::{MtlLibrary, load_mtl, parse_mtl};
pub use to_material::xyz_to_linear_srgb;

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
