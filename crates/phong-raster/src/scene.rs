//! What a frame is made of: camera, lights, materials and world-space meshes.

use glam::Vec3;
use phong_lighting::{Light, Material};

/// A look-at camera with a symmetric perspective projection, as
/// `gluLookAt(eye, target, up)` followed by `gluPerspective(fovy, W/H, near, far)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Camera {
    /// Position of the eye in world space.
    pub eye: Vec3,
    /// Point the camera looks at.
    pub target: Vec3,
    /// Up direction (need not be unit length or orthogonal to the view direction).
    pub up: Vec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub fovy_deg: f32,
    /// Distance of the near clipping plane, > 0.
    pub near: f32,
    /// Distance of the far clipping plane, > `near`.
    pub far: f32,
}

/// A contiguous range of triangles drawn with one material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MaterialRun {
    /// Index of the first triangle of the run.
    pub first: u32,
    /// Number of triangles in the run.
    pub count: u32,
    /// Index into [`Scene::materials`].
    pub material: u32,
}

/// An indexed triangle mesh in world space.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Mesh {
    /// Vertex positions in world space.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals, one per position, or `None`: computed on demand
    /// (uniform weighting, as in the lecture) when the shading needs them.
    pub normals: Option<Vec<Vec3>>,
    /// Counter-clockwise triangles (front faces), as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Material of each triangle range; empty means material 0 for all.
    pub runs: Vec<MaterialRun>,
}

impl Mesh {
    /// Fills `normals` with `phong_math::vertex_normals` of the mesh (unit
    /// length, or exactly zero for a vertex with no usable face), so that
    /// frames do not compute them again: a mesh with `normals: None` has
    /// them computed in every frame that needs them.
    /// [`Transform::apply`](crate::Transform::apply) turns them with the mesh.
    ///
    /// # Errors
    /// [`phong_math::IndexError`] for a triangle index out of range (the
    /// mesh is then unchanged).
    pub fn compute_normals(
        &mut self,
        weighting: phong_math::NormalWeighting,
    ) -> Result<(), phong_math::IndexError> {
        self.normals = Some(phong_math::vertex_normals(
            &self.positions,
            &self.triangles,
            weighting,
        )?);
        Ok(())
    }
}

/// Everything one frame needs.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Colour of pixels that no triangle covers (linear RGB).
    pub background: Vec3,
    /// Ambient intensity `Ia` (linear RGB).
    pub ambient: Vec3,
    /// Point and directional lights.
    pub lights: Vec<Light>,
    /// Materials referenced by [`MaterialRun::material`].
    pub materials: Vec<Material>,
    /// The meshes, already transformed to world space.
    pub meshes: Vec<Mesh>,
}
