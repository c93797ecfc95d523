//! Why a frame could not be rendered.

/// Largest accepted width or height of the internal framebuffer (after
/// supersampling), in pixels. It keeps every on-screen coordinate, and the
/// guard band around it, inside the fixed-point range of the rasterizer.
pub const MAX_DIMENSION: u32 = 16_384;

/// Largest accepted number of internal framebuffer pixels (after
/// supersampling): 2²⁶ ≈ 67 M, about 1.6 GB of colour, depth and
/// visibility buffers. Larger requests are refused before anything is allocated.
pub const MAX_PIXELS: u64 = 1 << 26;

/// Everything [`render`](crate::render) can refuse. Nothing is allocated for
/// the framebuffer before these checks pass.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// `width` or `height` is zero.
    #[error("the image size {width}×{height} has a zero dimension")]
    ZeroSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The internal framebuffer (size × supersample²) exceeds
    /// [`MAX_DIMENSION`] or [`MAX_PIXELS`].
    #[error(
        "the framebuffer {width}×{height} with supersample {supersample} is too large \
         (at most {MAX_DIMENSION} pixels a side and {MAX_PIXELS} pixels in all)"
    )]
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Requested supersampling factor.
        supersample: u32,
    },
    /// The caller's RGBA8 buffer does not hold exactly `4·width·height` bytes.
    #[error("the RGBA8 buffer holds {actual} bytes; the image needs {expected}")]
    BufferSize {
        /// `4·width·height`.
        expected: usize,
        /// The buffer's length.
        actual: usize,
    },
    /// `supersample` is 0.
    #[error("supersample must be at least 1")]
    ZeroSupersample,
    /// `threads` is `Some(0)`, or the thread pool could not be built.
    #[error("cannot run on the requested threads: {reason}")]
    Threads {
        /// What went wrong.
        reason: String,
    },
    /// The camera cannot form a projection.
    #[error("invalid camera: {reason}")]
    InvalidCamera {
        /// Which condition failed.
        reason: &'static str,
    },
    /// A scene-wide value (background, ambient, a light or a material) is NaN
    /// or infinite.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which value, e.g. `"lights[1]"`.
        what: String,
    },
    /// A material run names a material that [`Scene::materials`](crate::Scene::materials)
    /// does not have (an empty `runs` names material 0).
    #[error("meshes[{mesh}]: material {material} does not exist ({count} materials)")]
    BadMaterial {
        /// Index of the mesh.
        mesh: usize,
        /// The missing material index.
        material: u32,
        /// Number of materials in the scene.
        count: usize,
    },
    /// A material run covers triangles the mesh does not have.
    #[error("meshes[{mesh}]: run {first}..{first}+{count} exceeds the {triangles} triangles")]
    BadRun {
        /// Index of the mesh.
        mesh: usize,
        /// First triangle of the run.
        first: u32,
        /// Length of the run.
        count: u32,
        /// Number of triangles in the mesh.
        triangles: usize,
    },
    /// A triangle refers to a vertex the mesh does not have.
    #[error(
        "meshes[{mesh}]: triangle {triangle} corner {corner} is vertex {index}, \
         but there are {vertex_count} vertices"
    )]
    IndexOutOfRange {
        /// Index of the mesh.
        mesh: usize,
        /// Index of the triangle.
        triangle: usize,
        /// Corner 0, 1 or 2.
        corner: usize,
        /// The offending vertex index.
        index: u32,
        /// Number of vertices in the mesh.
        vertex_count: usize,
    },
    /// `Mesh::normals` is `Some` with a length other than `positions.len()`.
    #[error("meshes[{mesh}]: {normals} normals for {positions} positions")]
    NormalCount {
        /// Index of the mesh.
        mesh: usize,
        /// Number of normals given.
        normals: usize,
        /// Number of positions.
        positions: usize,
    },
    /// The scene has more triangles than one frame can index (about 2²⁹).
    #[error("too many triangles for one frame (at most 65,536 × 8,192)")]
    TooManyTriangles,
}
