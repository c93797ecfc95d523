//! [`LoadedScene`]: a scene file turned into what the renderer takes.

use glam::DVec3;
use phong_lighting::Material;
use phong_raster::{RenderOptions, Scene};

use crate::{NormalsName, SceneFile};

/// What one object of the scene turned into, for reports (`phong info`) and messages.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectReport {
    /// `objects[2]`.
    pub key: String,
    /// The mesh's short name ([`MeshSpec::label`](crate::MeshSpec::label)).
    pub label: String,
    /// Vertices after splitting for `file` normals or at creases.
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// Normals used (`computed` or `file`).
    pub normals: NormalsName,
    /// Vertices the `crease_deg` split added (included in `vertices`); 0 without it.
    pub split_vertices: usize,
    /// The materials of the object, with the name they go by and where they come from.
    pub materials: Vec<(String, Material)>,
}

/// A scene file loaded: the renderer's [`Scene`], the [`RenderOptions`] the file asks
/// for, and what was said along the way.
///
/// Render it with `phong_raster::render(&loaded.scene, &loaded.options)`; a caller that
/// wants another size or technique changes `options` first.
#[derive(Clone, Debug)]
pub struct LoadedScene {
    /// The checked scene file it was built from (write it back with [`save`](crate::save)).
    pub file: SceneFile,
    /// The renderer's scene: camera, lights, the materials of every object, and one
    /// world-space mesh per object (in file order).
    pub scene: Scene,
    /// The file's `resolution`, `shading` and `specular`; the rest
    /// [`RenderOptions::default`].
    pub options: RenderOptions,
    /// One report per object.
    pub objects: Vec<ObjectReport>,
    /// Warnings, one line each: more lights than the llvmpipe harness draws, then per
    /// object what the OBJ and MTL files said (missing libraries, unknown `usemtl`, ...).
    pub warnings: Vec<String>,
}

impl LoadedScene {
    /// Total triangles.
    pub fn triangles(&self) -> usize {
        self.scene.meshes.iter().map(|m| m.triangles.len()).sum()
    }

    /// Centre and radius of a sphere around every vertex (centre of the bounding box,
    /// radius to the farthest vertex); `None` without finite vertices.
    pub fn bounding_sphere(&self) -> Option<(DVec3, f64)> {
        let points = || {
            self.scene
                .meshes
                .iter()
                .flat_map(|m| m.positions.iter())
                .filter(|p| p.is_finite())
        };
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in points() {
            lo = lo.min(p.as_dvec3());
            hi = hi.max(p.as_dvec3());
        }
        if !lo.is_finite() {
            return None;
        }
        let centre = 0.5 * (lo + hi);
        let radius = points()
            .map(|p| (p.as_dvec3() - centre).length())
            .fold(0.0, f64::max);
        Some((centre, radius))
    }
}
