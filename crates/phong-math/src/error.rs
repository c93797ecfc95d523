//! [`IndexError`]: a triangle that names a vertex that does not exist.

use core::fmt;

/// A triangle corner whose vertex index is out of range.
///
/// Returned by [`vertex_normals`](crate::vertex_normals) and
/// [`split_creases`](crate::split_creases) (and their `f64` twins) for the
/// first offending corner, in triangle order. Nothing is computed in that
/// case: a mesh with a bad index is rejected as a whole rather than
/// partially shaded.
///
/// ```
/// use phong_math::{glam::Vec3, vertex_normals, IndexError, NormalWeighting};
///
/// let positions = [Vec3::ZERO, Vec3::X, Vec3::Y];
/// let err = vertex_normals(&positions, &[[0, 1, 7]], NormalWeighting::Uniform).unwrap_err();
/// assert_eq!(err, IndexError { triangle: 0, corner: 2, index: 7, vertex_count: 3 });
/// assert_eq!(
///     err.to_string(),
///     "triangle 0, corner 2: vertex index 7 is out of range (the mesh has 3 vertices, valid indices 0..=2)"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct IndexError {
    /// Position of the triangle in the `triangles` slice.
    pub triangle: usize,
    /// Corner of that triangle (0, 1 or 2).
    pub corner: usize,
    /// The offending vertex index.
    pub index: u32,
    /// Number of vertices (`positions.len()`).
    pub vertex_count: usize,
}

impl fmt::Display for IndexError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "triangle {}, corner {}: vertex index {} is out of range (the mesh has {} vertices",
            self.triangle, self.corner, self.index, self.vertex_count
        )?;
        match self.vertex_count {
            0 => f.write_str(", so no index is valid)"),
            n => write!(f, ", valid indices 0..={})", n - 1),
        }
    }
}

impl core::error::Error for IndexError {}

/// Checks every index of `triangles` against `vertex_count`.
pub(crate) fn check_indices(triangles: &[[u32; 3]], vertex_count: usize) -> Result<(), IndexError> {
    for (triangle, tri) in triangles.iter().enumerate() {
        for (corner, &index) in tri.iter().enumerate() {
            if index as usize >= vertex_count {
                return Err(IndexError {
                    triangle,
                    corner,
                    index,
                    vertex_count,
                });
            }
        }
    }
    Ok(())
}
