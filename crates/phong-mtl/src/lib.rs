//! Wavefront `.mtl` materials and `.obj` scenes for the Phong model, with
//! errors that name file, line and column.
//!
//! ```
//! use phong_mtl::{parse_mtl, Strictness};
//!
//! let text = b"newmtl red\nKa 0.4 0.4 0.4\nKd 0.3 0 0\nKs 0.3 0.3 0.3\nillum 2\nNs 60\n";
//! let lib = parse_mtl(text, "pippo.mtl", Strictness::default())?;
//! assert_eq!(lib.materials[0].name, "red");
//! assert_eq!(lib.materials[0].ns, Some(60.0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Feature flags
//!
//! None.

mod diagnostic;
mod error;
mod lexer;
mod mtl_material;
mod obj;
mod parse_mtl;
mod to_material;

pub use diagnostic::{Diagnostic, Severity, Strictness};
pub use error::{MtlError, MtlErrors, ObjError};
pub use mtl_material::{
    Channel, ColorSpec, Dissolve, MapKind, MtlMaterial, ReflectionType, TextureMap, TextureOptions,
    UnknownStatement,
};
pub use obj::{MaterialRun, Normals, ObjModel, ObjOptions, load_obj, parse_obj};
pub use parse_mtl::{MtlLibrary, load_mtl, parse_mtl};
pub use to_material::xyz_to_linear_srgb;
