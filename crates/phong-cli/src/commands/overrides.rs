//! The command line's changes to a scene file: `--weighting` and `--crease` before it is
//! built, and, for `--save-scene`, every option of `render` that changes the picture.

use super::*;

use crate::cli::{Crease, EdgeArgs};
use phong_scene::MaterialSpec;

impl EdgeArgs {
    /// Writes `--weighting` and `--crease` into every object of `file`; returns the notes
    /// to show (an object whose `file` normals `--crease` replaced by computed ones).
    pub(super) fn apply(&self, file: &mut SceneFile) -> Vec<String> {
        let mut notes = Vec::new();
        for o in &mut file.objects {
            if let Some(w) = self.weighting {
                o.weighting = w;
            }
            match self.crease {
                None => {}
                Some(Crease(None)) => o.crease_deg = None,
                Some(Crease(Some(deg))) => {
                    if o.normals == NormalsName::File {
                        notes.push(format!(
                            "{}: {}: --crease {deg}: computed normals instead of the file's (normals \"file\")",
                            file.file, o.key
                        ));
                        o.normals = NormalsName::Computed;
                    }
                    o.crease_deg = Some(deg);
                }
            }
        }
        notes
    }
}

/// The scene `render` drew: `file` (with `--weighting` and `--crease` already in it) with
/// the frame's size, `--shading` (with `--budget`), `--specular` and `--material` written in, so that the
/// saved scene renders the same image here and on the llvmpipe harness.
pub(super) fn rendered_scene(
    file: &SceneFile,
    frame: &FrameArgs,
    opts: &RenderOptions,
) -> SceneFile {
    let mut out = file.clone();
    out.resolution = Resolution {
        width: opts.width,
        height: opts.height,
    };
    // `--shading` and `--budget` as the frame used them (render has already refused a
    // combination that does not go together).
    if let Ok(s) = super::frame_shading(frame, file.shading) {
        out.shading = s;
    }
    if let Some(s) = frame.specular {
        out.specular = s;
    }
    if let Some(name) = &frame.material {
        for o in &mut out.objects {
            o.material = Some(MaterialSpec::Builtin(name.clone()));
        }
    }
    out
}

/// The options of `frame` that change the picture but have no key in the scene format.
pub(super) fn unsaved_options(frame: &FrameArgs) -> Vec<String> {
    let mut out = Vec::new();
    if frame.supersample > 1 {
        out.push(format!("--supersample {}", frame.supersample));
    }
    if frame.cull_backfaces {
        out.push("--cull-backfaces".to_owned());
    }
    if frame.srgb {
        out.push("--srgb".to_owned());
    }
    out
}
