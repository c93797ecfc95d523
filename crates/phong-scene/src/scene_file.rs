//! [`SceneFile`]: a scene file checked, with its defaults filled in, before any file it
//! names is read.

use std::io;
use std::path::{Path, PathBuf};

use glam::DVec3;
use phong_lighting::Material;
use phong_raster::RenderOptions;

use crate::check::Check;
use crate::error::{ErrorKind, SceneError};
use crate::json::Json;
use crate::limits::HARNESS_MAX_LIGHTS;
use crate::{CameraSpec, LoadedScene, ObjectSpec, Resolution};
use phong_lighting::SpecularModel;
use phong_lighting::f64 as p64;
use phong_output::describe_io;
use phong_raster::Shading;

/// A scene file, checked and with defaults filled in.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFile {
    /// How messages name the file (the path as given).
    pub file: String,
    /// Folder that relative paths inside the file are relative to.
    pub base_dir: PathBuf,
    /// `resolution`: width and height in pixels.
    pub resolution: Resolution,
    /// `background`, linear RGB; default black.
    pub background: DVec3,
    /// `camera`.
    pub camera: CameraSpec,
    /// `ambient`, the ambient intensity `Ia`; default black.
    pub ambient: DVec3,
    /// `lights`; default none.
    pub lights: Vec<p64::Light>,
    /// `shading`; default [`Shading::Phong`].
    pub shading: Shading,
    /// `specular`; default [`SpecularModel::Reflection`].
    pub specular: SpecularModel,
    /// `objects`.
    pub objects: Vec<ObjectSpec>,
}

impl SceneFile {
    /// Reads and parses a scene file; relative paths inside it are relative to its folder.
    ///
    /// # Errors
    /// A missing or unreadable file, or any error of [`SceneFile::parse`].
    pub fn load(path: impl AsRef<Path>) -> Result<SceneFile, SceneError> {
        let source = Source::read(path.as_ref())?;
        SceneFile::parse(&source.text, &source.file, &source.base_dir)
    }

    /// Parses the text of a scene file. `file` names it in messages; `base_dir` resolves
    /// relative paths.
    ///
    /// # Errors
    /// Invalid JSON (line and column), duplicate keys, unknown keys, missing required keys,
    /// wrong types, non-integers where an integer is needed, and out-of-range values, each
    /// naming the key.
    pub fn parse(text: &str, file: &str, base_dir: &Path) -> Result<SceneFile, SceneError> {
        let chk = Check { file };
        let root = Json::parse(text).map_err(|e| chk.json_error(text, &e))?;
        chk.scene(&root, base_dir).map_err(|e| e.located(text))
    }

    /// The render options the file asks for: its resolution, shading and specular model;
    /// everything else [`RenderOptions::default`].
    pub fn render_options(&self) -> RenderOptions {
        RenderOptions {
            width: self.resolution.width,
            height: self.resolution.height,
            shading: self.shading,
            specular: self.specular,
            ..RenderOptions::default()
        }
    }

    /// Builds the renderer's scene: reads the OBJ and MTL files the scene names through
    /// `read`, resolves the materials, transforms the meshes to world space (see
    /// [`LoadedScene`] for the choices).
    ///
    /// `read` gets the path of each file as the scene resolves it, relative paths joined to
    /// [`SceneFile::base_dir`] (and a `mtllib` to its OBJ's folder); it returns the bytes,
    /// or an [`io::ErrorKind::NotFound`] error for a file that does not exist. [`read_file`](crate::read_file)
    /// reads the file system; a closure can serve files from memory. Each file is asked
    /// for once.
    ///
    /// `material_override` replaces every object's material (the `phong` command's
    /// `--material`).
    ///
    /// # Errors
    /// A missing, unreadable or malformed OBJ or MTL file, an MTL library without the
    /// material named, an unknown built-in material; each names the scene file and the key.
    pub fn build<R>(
        self,
        material_override: Option<Material>,
        read: R,
    ) -> Result<LoadedScene, SceneError>
    where
        R: FnMut(&Path) -> io::Result<Vec<u8>>,
    {
        crate::build::build(self, material_override, read)
    }

    /// Notes about the file that do not stop it from rendering: more lights than the
    /// llvmpipe harness draws, `phong-slerp` on the harness.
    pub fn notes(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.lights.len() > HARNESS_MAX_LIGHTS {
            out.push(format!(
                "{}: {} lights; the llvmpipe harness draws at most {HARNESS_MAX_LIGHTS}",
                self.file,
                self.lights.len()
            ));
        }
        out
    }
}

/// The text of a scene file read from disk, with how messages name it.
pub(crate) struct Source {
    /// The path as given, for messages.
    pub(crate) file: String,
    /// The folder relative paths are relative to.
    pub(crate) base_dir: PathBuf,
    /// The text.
    pub(crate) text: String,
}

impl Source {
    /// Reads `path` as UTF-8 text.
    pub(crate) fn read(path: &Path) -> Result<Source, SceneError> {
        let file = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| {
            SceneError::new(
                ErrorKind::Read,
                &file,
                "",
                format!("cannot read the scene file: {}", describe_io(&e)),
            )
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            SceneError::new(
                ErrorKind::Syntax,
                &file,
                "",
                format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
            )
        })?;
        // A bare file name has the empty folder, which joins to plain relative paths.
        let base_dir = path.parent().map_or_else(PathBuf::new, Path::to_path_buf);
        Ok(Source {
            file,
            base_dir,
            text,
        })
    }
}
