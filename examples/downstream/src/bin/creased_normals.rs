//! Vertex normals for a mesh of this program's own (a closed cylinder of 16 sides)
//! with the lecture's "duplicate the vertices" at real edges: `phong_math`'s crease
//! split keeps the rims sharp and the side smooth. Then one point of the side is shaded
//! with `phong_lighting` alone, with no rasterizer.
//!
//! ```text
//! cargo run --release --bin creased_normals
//! ```

use std::error::Error;
use std::f32::consts::TAU;

use phong_lighting::{Light, Material, ShadeOptions, SurfacePoint, shade_clamped};
use phong_math::glam::Vec3;
use phong_math::{NormalWeighting, split_creases, vertex_normals};

/// Sides of the cylinder.
const SIDES: u32 = 16;

/// A closed cylinder of radius 1 from y = −1 to y = 1: `SIDES` quads around, a fan
/// on each cap, counter-clockwise seen from outside. Vertices 0..SIDES are the bottom
/// rim, SIDES..2·SIDES the top rim, then the two cap centres; rims are shared by the
/// side and the caps.
fn cylinder() -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let mut positions = Vec::new();
    for y in [-1.0, 1.0] {
        for i in 0..SIDES {
            let a = TAU * i as f32 / SIDES as f32;
            positions.push(Vec3::new(a.cos(), y, -a.sin()));
        }
    }
    let (bottom, top) = (2 * SIDES, 2 * SIDES + 1);
    positions.push(Vec3::new(0.0, -1.0, 0.0));
    positions.push(Vec3::new(0.0, 1.0, 0.0));
    let mut triangles = Vec::new();
    for i in 0..SIDES {
        let j = (i + 1) % SIDES;
        let (b0, b1, t0, t1) = (i, j, SIDES + i, SIDES + j);
        triangles.push([b0, b1, t1]);
        triangles.push([b0, t1, t0]);
        triangles.push([top, t0, t1]);
        triangles.push([bottom, b1, b0]);
    }
    (positions, triangles)
}

fn main() -> Result<(), Box<dyn Error>> {
    let (positions, triangles) = cylinder();

    // Smooth everywhere: a rim vertex averages the side and the cap, and its normal
    // leans tens of degrees away from the side (the rounded look of a CAD part
    // without `vn`).
    let smooth = vertex_normals(&positions, &triangles, NormalWeighting::Angle)?;
    let rim_lean = smooth[0]
        .angle_between(Vec3::new(1.0, 0.0, 0.0))
        .to_degrees();

    // Split at 60°: the side meets the caps at 90° and gets its own rim vertices;
    // the side's own edges meet at 22.5° and stay smooth.
    let split = split_creases(&positions, &triangles, 60f32.to_radians())?;
    let normals = vertex_normals(&split.positions, &split.triangles, NormalWeighting::Angle)?;
    let added = split.positions.len() - positions.len();
    let side_vertex = split.triangles[0][0] as usize;
    let side_normal = normals[side_vertex];

    println!(
        "cylinder: {} vertices, {} triangles",
        positions.len(),
        triangles.len()
    );
    println!("smooth: the first rim vertex's normal leans {rim_lean:.1}° from the side's");
    println!("split at 60°: {added} vertices added, the side's first normal {side_normal:.4}");

    // Shade that side vertex with a light and a viewer in front of it.
    let material = Material::named("polished silver").ok_or("a built-in material")?;
    let point = SurfacePoint {
        position: split.positions[side_vertex],
        normal: side_normal,
        to_viewer: Vec3::new(1.0, 0.2, 0.3).normalize(),
    };
    let lights = [Light::Directional {
        to_light: Vec3::new(1.0, 0.5, 0.0),
        intensity: Vec3::ONE,
    }];
    let colour = shade_clamped(
        &material,
        Vec3::splat(0.2),
        &lights,
        &point,
        &ShadeOptions::default(),
    );
    println!("shaded with {}: {colour:.4}", "polished silver");

    if added != 2 * SIDES as usize || (side_normal - Vec3::X).length() > 1e-5 {
        return Err("the crease split did not keep the rims sharp".into());
    }
    Ok(())
}
