//! Model transforms: uniform scale, rotation about the fixed world axes, translation.

use glam::{DMat3, DVec3};

use crate::scene::Mesh;

/// The object transform of the scene format, evaluated in f64.
///
/// ```text
/// p′ = T + Rz(γ)·Ry(β)·Rx(α)·(s·p)        rotate_deg = [α, β, γ]
///
///        ⎡1   0     0  ⎤        ⎡ cos β  0  sin β⎤        ⎡cos γ  −sin γ  0⎤
/// Rx(α) = ⎢0  cos α −sin α⎥  Ry(β) = ⎢   0    1    0  ⎥  Rz(γ) = ⎢sin γ   cos γ  0⎥
///        ⎣0  sin α  cos α⎦        ⎣−sin β  0  cos β⎦        ⎣  0       0    1⎦
/// ```
///
/// The mesh is scaled first, then rotated about the fixed world x axis, then
/// y, then z (right-hand rule: a positive angle turns counter-clockwise seen
/// from the positive axis; `Ry(90°)` maps +x to −z), then translated. This is
/// `rotation_xyz` of the llvmpipe harness. Angles that are multiples of 90°
/// give exact zeros and ones (the angle is reduced by quadrant before `sin`
/// and `cos`).
///
/// `Default` is the identity: scale 1, no rotation, no translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Uniform scale factor `s` (default 1). The scene format requires
    /// `s > 0`; a negative `s` mirrors the mesh (see [`Transform::apply`]).
    pub scale: f64,
    /// Rotation angles `[α, β, γ]` in degrees about the world x, y and z axes,
    /// applied in that order (default zero).
    pub rotate_deg: DVec3,
    /// Translation `T`, applied last (default zero).
    pub translate: DVec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self {
            scale: 1.0,
            rotate_deg: DVec3::ZERO,
            translate: DVec3::ZERO,
        }
    }
}

impl Transform {
    /// The rotation matrix `R = Rz·Ry·Rx` of [`Transform::rotate_deg`].
    ///
    /// The angles are reduced exactly to [−45°, 45°] plus a quadrant before
    /// `sin` and `cos`, so 90° multiples give exact 0 and ±1, and every entry
    /// is within a few ULP (f64) of the exact rotation: `R·p` agrees with
    /// three Rodrigues rotations to 1e-12·(1 + ‖p‖) and `RᵀR = I`,
    /// `det R = 1` to 1e-12 (checked by the tests for angles in ±720°).
    #[must_use]
    pub fn rotation(&self) -> DMat3 {
        let (sx, cx) = sin_cos_deg(self.rotate_deg.x);
        let (sy, cy) = sin_cos_deg(self.rotate_deg.y);
        let (sz, cz) = sin_cos_deg(self.rotate_deg.z);
        // Columns (glam matrices are column-major).
        let rx = DMat3::from_cols(
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, cx, sx),
            DVec3::new(0.0, -sx, cx),
        );
        let ry = DMat3::from_cols(
            DVec3::new(cy, 0.0, -sy),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(sy, 0.0, cy),
        );
        let rz = DMat3::from_cols(
            DVec3::new(cz, sz, 0.0),
            DVec3::new(-sz, cz, 0.0),
            DVec3::new(0.0, 0.0, 1.0),
        );
        rz * ry * rx
    }

    /// Transforms one point in f64: `p′ = T + R·(s·p)`.
    #[must_use]
    pub fn transform_point(&self, p: DVec3) -> DVec3 {
        self.translate + self.rotation() * (self.scale * p)
    }

    /// Transforms `mesh` in place: positions by `p′ = T + R·(s·p)`, normals by
    /// `n′ = sign(s)·R·n / ‖R·n‖`.
    ///
    /// Every position and normal is widened to f64, transformed, and rounded
    /// once to f32, so the result is within ½ ULP (f32) plus a few ULP (f64)
    /// of the exact transform of the f32 input. The scale is uniform, so
    /// normals only need the rotation; they are renormalised (zero normals,
    /// which mark vertices without a usable face, stay zero).
    ///
    /// A negative scale is a point reflection: it would turn the mesh inside
    /// out, so the normals are negated and every triangle's winding is swapped
    /// to keep front faces counter-clockwise. A zero scale collapses the mesh
    /// onto `T` (all triangles become degenerate and draw nothing).
    /// Non-finite transform values give non-finite positions, which the
    /// renderer skips; nothing panics.
    pub fn apply(&self, mesh: &mut Mesh) {
        let r = self.rotation();
        for p in &mut mesh.positions {
            *p = (self.translate + r * (self.scale * p.as_dvec3())).as_vec3();
        }
        let flip = self.scale < 0.0;
        if let Some(normals) = &mut mesh.normals {
            let sign = if flip { -1.0 } else { 1.0 };
            for n in normals {
                *n = (sign * (r * n.as_dvec3())).normalize_or_zero().as_vec3();
            }
        }
        if flip {
            for t in &mut mesh.triangles {
                t.swap(1, 2);
            }
        }
    }
}

/// `(sin, cos)` of an angle in degrees, with the angle reduced exactly to a
/// quadrant and a remainder in [−45°, 45°], so 90° multiples are exact.
fn sin_cos_deg(deg: f64) -> (f64, f64) {
    if !deg.is_finite() {
        return (f64::NAN, f64::NAN);
    }
    // `%` is exact in IEEE arithmetic; |r| < 360 and 90·q is exact, so the
    // remainder below is exact as well (Sterbenz).
    let r = deg % 360.0;
    let q = (r / 90.0).round();
    let rem = r - 90.0 * q;
    let (s, c) = rem.to_radians().sin_cos();
    // q is an integer in −4 ..= 4.
    match (q as i32).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadrants_are_exact() {
        assert_eq!(sin_cos_deg(0.0), (0.0, 1.0), "0°");
        assert_eq!(sin_cos_deg(90.0), (1.0, 0.0), "90°");
        assert_eq!(sin_cos_deg(180.0), (0.0, -1.0), "180°");
        assert_eq!(sin_cos_deg(-90.0), (-1.0, 0.0), "−90°");
        assert_eq!(sin_cos_deg(450.0), (1.0, 0.0), "450°");
        assert_eq!(sin_cos_deg(-270.0), (1.0, 0.0), "−270°");
    }

    #[test]
    fn reduced_angles_match_the_direct_formula() {
        // Tolerance: both sides are within a few ULP of the exact value; the
        // direct formula loses up to |deg|·2⁻⁵² relative in `to_radians`.
        const TOL: f64 = 1e-13;
        let mut deg = -1000.0;
        while deg < 1000.0 {
            let (s, c) = sin_cos_deg(deg);
            let (s2, c2) = f64::to_radians(deg).sin_cos();
            assert!((s - s2).abs() < TOL && (c - c2).abs() < TOL, "{deg}°");
            deg += 7.3;
        }
    }
}
