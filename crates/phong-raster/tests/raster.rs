//! The rasterizer through the public API: watertightness, the top-left rule,
//! clipping, huge triangles, perspective-correct interpolation, agreement of
//! the shading modes on planes, and bit-identity across thread counts.
//!
//! Coverage is observed through colour: a material with `ka = 1` and nothing
//! else, under ambient light 1 and a black background, paints exactly the
//! covered pixels white. Hits are counted by rendering each triangle of a
//! mesh on its own and adding up the white pixels.

mod common;

use glam::{DVec3, Vec3};
use phong_lighting::{Illum, Light, Material, SpecularModel};
use phong_raster::{Camera, Frame, Mesh, RenderOptions, Scene, Shading, render};
use proptest::prelude::*;

/// Image size of the coverage tests: 32 × 32, so that with the camera of
/// [`screen_camera`] one world unit is exactly 16 pixels.
const N: u32 = 32;

/// Only ambient light: colour 1 where covered.
fn coverage_material() -> Material {
    Material {
        ka: Vec3::ONE,
        kd: Vec3::ZERO,
        ks: Vec3::ZERO,
        ke: Vec3::ZERO,
        shininess: 1.0,
        illum: Illum::Diffuse,
    }
}

/// Eye at z = 1 looking down −z with a 90° field of view: the plane z = 0
/// maps to the screen exactly, world (x, y) ↦ pixel ((x + 1)·16, (1 − y)·16)
/// (row 0 at the top), with no rounding for x, y multiples of 2⁻¹⁰.
fn screen_camera() -> Camera {
    Camera {
        eye: Vec3::new(0.0, 0.0, 1.0),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fovy_deg: 90.0,
        near: 0.1,
        far: 10.0,
    }
}

/// World point on z = 0 of pixel-space position (sx, sy).
fn at_pixel(sx: f32, sy: f32) -> Vec3 {
    Vec3::new(sx / 16.0 - 1.0, 1.0 - sy / 16.0, 0.0)
}

fn mesh(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
    Mesh {
        positions,
        normals: None,
        triangles,
        runs: Vec::new(),
    }
}

fn coverage_scene(camera: Camera, meshes: Vec<Mesh>) -> Scene {
    Scene {
        camera,
        background: Vec3::ZERO,
        ambient: Vec3::ONE,
        lights: Vec::new(),
        materials: vec![coverage_material()],
        meshes,
    }
}

fn options(w: u32, h: u32, shading: Shading) -> RenderOptions {
    RenderOptions {
        width: w,
        height: h,
        shading,
        threads: Some(1),
        ..RenderOptions::default()
    }
}

/// The colour of pixel (`x`, `y`), row 0 at the top.
fn pixel(frame: &Frame, x: u32, y: u32) -> Vec3 {
    frame.color[(y * frame.width + x) as usize]
}

fn covered(frame: &Frame) -> Vec<bool> {
    frame.color.iter().map(|c| c.x > 0.5).collect()
}

/// Per-pixel hit counts: each triangle rendered on its own.
fn hit_counts(camera: Camera, m: &Mesh, w: u32, h: u32) -> Vec<u32> {
    let mut counts = vec![0u32; (w * h) as usize];
    for t in &m.triangles {
        let single = mesh(
            t.iter().map(|&i| m.positions[i as usize]).collect(),
            vec![[0, 1, 2]],
        );
        let frame = render(
            &coverage_scene(camera, vec![single]),
            &options(w, h, Shading::Flat),
        )
        .expect("a valid scene renders");
        for (c, hit) in counts.iter_mut().zip(covered(&frame)) {
            *c += u32::from(hit);
        }
    }
    counts
}

fn count_map(counts: &[u32], w: u32) -> String {
    counts
        .chunks(w as usize)
        .map(|r| {
            r.iter()
                .map(|c| char::from_digit(*c, 10).unwrap_or('#'))
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

// ---------------------------------------------------------------------------
// The top-left rule
// ---------------------------------------------------------------------------

/// Two triangles splitting the square of pixel centres (4.5 … 12.5)² along
/// its anti-diagonal. Every edge runs through pixel centres. Image space
/// (y down): the upper-left triangle owns its left and top edges, the
/// lower-right one owns the shared diagonal (its left edge), nobody owns the
/// square's right and bottom edges. So exactly the 8 × 8 pixels 4 ..= 11 are
/// covered, each once.
#[test]
fn top_left_rule_on_edges_through_pixel_centres() {
    let p = |x: f32, y: f32| at_pixel(x, y);
    // Counter-clockwise in world space (y up).
    let upper_left = mesh(
        vec![p(4.5, 4.5), p(4.5, 12.5), p(12.5, 4.5)],
        vec![[0, 1, 2]],
    );
    let lower_right = mesh(
        vec![p(12.5, 4.5), p(4.5, 12.5), p(12.5, 12.5)],
        vec![[0, 1, 2]],
    );
    let a = covered(
        &render(
            &coverage_scene(screen_camera(), vec![upper_left]),
            &options(N, N, Shading::Flat),
        )
        .expect("renders"),
    );
    let b = covered(
        &render(
            &coverage_scene(screen_camera(), vec![lower_right]),
            &options(N, N, Shading::Flat),
        )
        .expect("renders"),
    );
    for y in 0..N {
        for x in 0..N {
            let i = (y * N + x) as usize;
            let in_square = (4..=11).contains(&x) && (4..=11).contains(&y);
            let want_a = in_square && x + y < 16;
            let want_b = in_square && x + y >= 16;
            assert_eq!(a[i], want_a, "upper-left triangle, pixel ({x}, {y})");
            assert_eq!(b[i], want_b, "lower-right triangle, pixel ({x}, {y})");
        }
    }
}

/// The same rule for the other orientation of the diagonal and for clockwise
/// triangles (culling is off, so winding must not change coverage).
#[test]
fn top_left_rule_does_not_depend_on_winding_or_diagonal() {
    let p = |x: f32, y: f32| at_pixel(x, y);
    let quad = [p(3.5, 5.5), p(13.5, 5.5), p(13.5, 10.5), p(3.5, 10.5)];
    for tris in [
        [[0u32, 1, 2], [0, 2, 3]],
        [[0, 2, 1], [0, 3, 2]],
        [[0, 1, 3], [1, 2, 3]],
        [[1, 0, 3], [2, 1, 3]],
    ] {
        let m = mesh(quad.to_vec(), tris.to_vec());
        let counts = hit_counts(screen_camera(), &m, N, N);
        for y in 0..N {
            for x in 0..N {
                let want = u32::from((3..=12).contains(&x) && (5..=9).contains(&y));
                assert_eq!(
                    counts[(y * N + x) as usize],
                    want,
                    "{tris:?}: pixel ({x}, {y})\n{}",
                    count_map(&counts, N)
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Watertightness
// ---------------------------------------------------------------------------

/// A jittered grid of `cells × cells` quads over [−1.3, 1.3]² (beyond the
/// screen), each split along a chosen diagonal. Interior vertices move by
/// multiples of 1/64 world unit (a quarter pixel) up to a quarter cell, which
/// keeps every triangle counter-clockwise, so the triangles tile the plane.
fn jittered_grid(cells: usize, jitter: &[(i32, i32)], diagonals: &[bool]) -> Mesh {
    let step = 2.6 / cells as f32;
    let max = (step / 4.0 * 64.0).floor() as i32;
    let mut positions = Vec::new();
    for j in 0..=cells {
        for i in 0..=cells {
            let mut p = Vec3::new(-1.3 + step * i as f32, -1.3 + step * j as f32, 0.0);
            if i > 0 && i < cells && j > 0 && j < cells {
                let (dx, dy) = jitter[(j * (cells + 1) + i) % jitter.len()];
                p.x += (dx % (max + 1)) as f32 / 64.0;
                p.y += (dy % (max + 1)) as f32 / 64.0;
            }
            // Snap to the 1/64 grid so edges often run through pixel centres.
            positions.push((p * 64.0).round() / 64.0);
        }
    }
    let v = |i: usize, j: usize| (j * (cells + 1) + i) as u32;
    let mut triangles = Vec::new();
    for j in 0..cells {
        for i in 0..cells {
            let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
            if diagonals[(j * cells + i) % diagonals.len()] {
                triangles.extend([[a, b, c], [a, c, d]]);
            } else {
                triangles.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    mesh(positions, triangles)
}

proptest! {
    #![proptest_config(common::cases(32))]

    /// A mesh that covers the screen hits every pixel exactly once.
    #[test]
    fn a_screen_covering_mesh_hits_every_pixel_exactly_once(
        cells in 2usize..7,
        jitter in prop::collection::vec((-16i32..=16, -16i32..=16), 64),
        diagonals in prop::collection::vec(any::<bool>(), 49),
    ) {
        let m = jittered_grid(cells, &jitter, &diagonals);
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            prop_assert!((b - a).cross(c - a).z > 0.0, "grid triangle {:?} folded", t);
        }
        let counts = hit_counts(screen_camera(), &m, N, N);
        prop_assert!(counts.iter().all(|&c| c == 1), "hit counts:\n{}", count_map(&counts, N));
        // The whole mesh at once: no cracks.
        let frame = render(&coverage_scene(screen_camera(), vec![m]), &options(N, N, Shading::Flat))
            .expect("renders");
        prop_assert!(covered(&frame).iter().all(|&c| c), "a crack in the full mesh");
    }

    /// The same under an oblique perspective view of a tilted, far-reaching
    /// grid: shared edges are now at arbitrary sub-pixel positions and the
    /// mesh crosses the near plane. Pixels must be hit at most once, and all
    /// pixels whose ray meets the (unclipped part of the) grid exactly once.
    #[test]
    fn an_oblique_mesh_has_no_cracks_and_no_double_hits(
        cells in 2usize..6,
        jitter in prop::collection::vec((-16i32..=16, -16i32..=16), 64),
        diagonals in prop::collection::vec(any::<bool>(), 36),
        tilt in -0.5f32..0.5,
    ) {
        let mut m = jittered_grid(cells, &jitter, &diagonals);
        // Stretch into a floor y = −0.5 + tilt·x running from behind the eye to far away.
        for p in &mut m.positions {
            *p = Vec3::new(p.x * 4.0, -0.5 + tilt * p.x, -p.y * 20.0);
        }
        let cam = Camera { eye: Vec3::new(0.1, 0.0, 0.0), target: Vec3::new(0.0, -0.3, -5.0), up: Vec3::Y,
                           fovy_deg: 60.0, near: 0.1, far: 100.0 };
        let counts = hit_counts(cam, &m, N, N);
        prop_assert!(counts.iter().all(|&c| c <= 1), "double hits:\n{}", count_map(&counts, N));
        let frame = render(&coverage_scene(cam, vec![m.clone()]), &options(N, N, Shading::Flat)).expect("renders");
        let full = covered(&frame);
        for (i, (&c, &f)) in counts.iter().zip(&full).enumerate() {
            prop_assert_eq!(c == 1, f, "pixel {}: alone {} vs together {}", i, c, f);
        }
    }
}

// ---------------------------------------------------------------------------
// Clipping and huge triangles, against an exact ray test
// ---------------------------------------------------------------------------

/// Whether the ray through pixel-space point (sx, sy) meets triangle `t`
/// between the near and the far plane, in f64.
fn ray_hits(cam: &Camera, w: u32, h: u32, sx: f64, sy: f64, t: &[Vec3; 3]) -> bool {
    let eye = cam.eye.as_dvec3();
    let f = (cam.target.as_dvec3() - eye).normalize();
    let s = f.cross(cam.up.as_dvec3()).normalize();
    let u = s.cross(f);
    let th = (f64::from(cam.fovy_deg).to_radians() / 2.0).tan();
    let nx = 2.0 * sx / f64::from(w) - 1.0;
    let ny = 1.0 - 2.0 * sy / f64::from(h);
    let d = f + s * nx * th * f64::from(w) / f64::from(h) + u * ny * th; // d·f = 1
    let [a, b, c] = t.map(|v| v.as_dvec3());
    // Möller–Trumbore.
    let (e1, e2) = (b - a, c - a);
    let pv = d.cross(e2);
    let det = e1.dot(pv);
    if det == 0.0 {
        return false;
    }
    let tv = eye - a;
    let bu = tv.dot(pv) / det;
    let qv = tv.cross(e1);
    let bv = d.dot(qv) / det;
    let depth = e2.dot(qv) / det; // along d, with d·f = 1: the eye depth
    bu >= 0.0
        && bv >= 0.0
        && bu + bv <= 1.0
        && depth >= f64::from(cam.near)
        && depth <= f64::from(cam.far)
}

/// The triangle clipped to `near ≤ depth ≤ far` in eye space and projected
/// to pixel space, all in f64: the outline whose edges the rasterizer must
/// reproduce to within its snapping error.
fn projected_outline(cam: &Camera, w: u32, h: u32, t: &[Vec3; 3]) -> Vec<(f64, f64)> {
    let eye = cam.eye.as_dvec3();
    let f = (cam.target.as_dvec3() - eye).normalize();
    let s = f.cross(cam.up.as_dvec3()).normalize();
    let u = s.cross(f);
    let th = (f64::from(cam.fovy_deg).to_radians() / 2.0).tan();
    let aspect = f64::from(w) / f64::from(h);
    // Eye coordinates (right, up, depth).
    let mut poly: Vec<DVec3> = t
        .iter()
        .map(|v| {
            let d = v.as_dvec3() - eye;
            DVec3::new(d.dot(s), d.dot(u), d.dot(f))
        })
        .collect();
    // Sutherland–Hodgman against depth ≥ near, then −depth ≥ −far.
    for (sign, bound) in [(1.0, f64::from(cam.near)), (-1.0, -f64::from(cam.far))] {
        let inside = |p: &DVec3| sign * p.z - bound;
        let mut out = Vec::with_capacity(poly.len() + 1);
        for (k, p) in poly.iter().enumerate() {
            let q = &poly[(k + 1) % poly.len()];
            let (dp, dq) = (inside(p), inside(q));
            if dp >= 0.0 {
                out.push(*p);
            }
            if (dp >= 0.0) != (dq >= 0.0) {
                out.push(*p + (*q - *p) * (dp / (dp - dq)));
            }
        }
        poly = out;
        if poly.is_empty() {
            break;
        }
    }
    poly.iter()
        .map(|p| {
            let (nx, ny) = (p.x / (p.z * th * aspect), p.y / (p.z * th));
            (
                (nx + 1.0) / 2.0 * f64::from(w),
                (1.0 - ny) / 2.0 * f64::from(h),
            )
        })
        .collect()
}

/// Distance in pixels from (px, py) to the segment from `a` to `b`.
fn segment_distance((px, py): (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let k = if len2 > 0.0 {
        (((px - a.0) * dx + (py - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (px - a.0 - k * dx).hypot(py - a.1 - k * dy)
}

/// Whether `p` is inside the convex polygon `poly` (either orientation).
fn inside_convex(poly: &[(f64, f64)], p: (f64, f64)) -> bool {
    let sides: Vec<f64> = (0..poly.len())
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)
        })
        .collect();
    poly.len() >= 3 && (sides.iter().all(|&c| c >= 0.0) || sides.iter().all(|&c| c <= 0.0))
}

/// Expected coverage of one triangle: `Some(hit)` from the ray test at the
/// pixel centre, `None` (not checked) where the centre lies within `margin`
/// pixels of an edge of the clipped, projected outline, or where the ray
/// test itself changes within ±`margin` (a ray grazing the triangle's plane).
///
/// The outline test matters for slivers thinner than the margin, which the
/// eight probes can straddle without touching: a triangle whose plane passes
/// 0.015 from the eye projects to a band 0.04 px wide, and a centre 0.0017 px
/// outside it (inside the snapping error) was once wrongly demanded empty.
fn expected_coverage(
    cam: &Camera,
    w: u32,
    h: u32,
    t: &[Vec3; 3],
    margin: f64,
) -> Vec<Option<bool>> {
    let outline = projected_outline(cam, w, h, t);
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let (cx, cy) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            let near_edge = (0..outline.len()).any(|k| {
                segment_distance((cx, cy), outline[k], outline[(k + 1) % outline.len()]) < margin
            });
            let centre = ray_hits(cam, w, h, cx, cy, t);
            // The two oracles agree away from the outline's edges.
            if !near_edge {
                assert_eq!(
                    centre,
                    inside_convex(&outline, (cx, cy)),
                    "ray test and outline disagree at ({cx}, {cy}) for {t:?}"
                );
            }
            let stable = !near_edge
                && [
                    (-1.0, 0.0),
                    (1.0, 0.0),
                    (0.0, -1.0),
                    (0.0, 1.0),
                    (-1.0, -1.0),
                    (1.0, 1.0),
                    (-1.0, 1.0),
                    (1.0, -1.0),
                ]
                .iter()
                .all(|(dx, dy)| {
                    ray_hits(cam, w, h, cx + dx * margin, cy + dy * margin, t) == centre
                });
            out.push(stable.then_some(centre));
        }
    }
    out
}

/// Sub-pixel snapping moves a vertex by at most 1/512 pixel (8 fractional
/// bits, round to nearest) and f32 clip coordinates add ~1e-6 relative:
/// pixels farther than 0.01 pixel from every edge must be classified exactly.
const EDGE_MARGIN: f64 = 0.01;

fn assert_coverage_matches(cam: Camera, t: [Vec3; 3], w: u32, h: u32, what: &str) {
    let frame = render(
        &coverage_scene(cam, vec![mesh(t.to_vec(), vec![[0, 1, 2]])]),
        &options(w, h, Shading::Flat),
    )
    .unwrap_or_else(|e| panic!("{what}: {e}"));
    let got = covered(&frame);
    let want = expected_coverage(&cam, w, h, &t, EDGE_MARGIN);
    let mut wrong = Vec::new();
    for (i, (g, e)) in got.iter().zip(&want).enumerate() {
        if let Some(e) = e
            && g != e
        {
            wrong.push((i as u32 % w, i as u32 / w, *e));
        }
    }
    assert!(
        wrong.is_empty(),
        "{what}: {} pixels wrong (x, y, expected): {:?}",
        wrong.len(),
        &wrong[..wrong.len().min(12)]
    );
}

/// A camera at the origin looking down −z, 60° field of view, near 0.1.
fn origin_camera() -> Camera {
    Camera {
        eye: Vec3::ZERO,
        target: Vec3::NEG_Z,
        up: Vec3::Y,
        fovy_deg: 60.0,
        near: 0.1,
        far: 100.0,
    }
}

#[test]
fn a_triangle_through_the_eye_plane_renders_its_visible_part() {
    let cam = origin_camera();
    // A floor triangle reaching from far in front of the eye to behind it
    // (one vertex at w < 0), and one with two vertices behind the eye.
    let cases = [
        [
            Vec3::new(-2.0, -0.5, -6.0),
            Vec3::new(2.0, -0.5, -6.0),
            Vec3::new(0.0, -0.5, 5.0),
        ],
        [
            Vec3::new(0.0, -0.4, -3.0),
            Vec3::new(3.0, -0.4, 4.0),
            Vec3::new(-3.0, -0.4, 4.0),
        ],
        // Exactly in the eye plane (w = 0 at one vertex).
        [
            Vec3::new(-1.0, -0.3, -2.0),
            Vec3::new(1.0, -0.3, -2.0),
            Vec3::new(0.0, -0.3, 0.0),
        ],
        // Crossing the near plane sideways, partly off-screen.
        [
            Vec3::new(-5.0, 0.2, 0.05),
            Vec3::new(1.0, -1.0, -1.0),
            Vec3::new(0.5, 1.0, -0.5),
        ],
    ];
    for (k, t) in cases.into_iter().enumerate() {
        assert_coverage_matches(cam, t, 48, 36, &format!("case {k}"));
        // And every winding.
        assert_coverage_matches(
            cam,
            [t[0], t[2], t[1]],
            48,
            36,
            &format!("case {k} reversed"),
        );
    }
}

#[test]
fn a_triangle_entirely_behind_the_eye_draws_nothing() {
    let cam = origin_camera();
    let t = [
        Vec3::new(-1.0, -1.0, 1.0),
        Vec3::new(1.0, -1.0, 1.0),
        Vec3::new(0.0, 1.0, 1.0),
    ];
    let frame = render(
        &coverage_scene(cam, vec![mesh(t.to_vec(), vec![[0, 1, 2]])]),
        &options(16, 16, Shading::Flat),
    )
    .expect("renders");
    assert!(
        covered(&frame).iter().all(|&c| !c),
        "nothing behind the eye is visible"
    );
}

#[test]
fn huge_triangles_do_not_overflow_the_rasterizer() {
    let cam = screen_camera();
    for scale in [1e3f32, 1e5, 1e7, 1e9] {
        // Covers the whole screen.
        let t = [
            Vec3::new(-scale, -scale, 0.0),
            Vec3::new(scale, -scale, 0.0),
            Vec3::new(0.0, scale, 0.0),
        ];
        assert_coverage_matches(cam, t, N, N, &format!("covering, scale {scale}"));
        // Off screen to the right: nothing.
        let t = [
            Vec3::new(2.0, -scale, 0.0),
            Vec3::new(scale, 0.0, 0.0),
            Vec3::new(2.0, scale, 0.0),
        ];
        assert_coverage_matches(cam, t, N, N, &format!("off screen, scale {scale}"));
        // A huge sliver whose edge crosses the screen diagonally.
        let t = [
            Vec3::new(-scale, -scale, 0.0),
            Vec3::new(scale, scale, 0.0),
            Vec3::new(-scale, scale, 0.0),
        ];
        assert_coverage_matches(cam, t, N, N, &format!("diagonal, scale {scale}"));
    }
}

#[test]
fn extreme_coordinates_never_panic() {
    let cam = screen_camera();
    for v in [1e30f32, f32::MAX / 4.0, 1e-30] {
        let t = [
            Vec3::new(-v, -v, 0.0),
            Vec3::new(v, -v, -v),
            Vec3::new(0.0, v, 0.0),
        ];
        // Ok or a clear error, never a panic; and no NaN in the picture.
        if let Ok(frame) = render(
            &coverage_scene(cam, vec![mesh(t.to_vec(), vec![[0, 1, 2]])]),
            &options(N, N, Shading::Phong),
        ) {
            assert!(
                frame.color.iter().all(|c| c.is_finite()),
                "finite colours at {v}"
            );
        }
    }
}

proptest! {
    #![proptest_config(common::cases(64))]

    /// Random triangles, including ones crossing the near plane, partly
    /// behind the eye and far off-screen: coverage is exactly the set of
    /// pixel centres whose ray meets the triangle between near and far.
    #[test]
    fn coverage_matches_the_exact_ray_test(
        pts in prop::collection::vec((-4.0f32..4.0, -4.0f32..4.0, -8.0f32..2.0), 3),
    ) {
        let cam = Camera { eye: Vec3::ZERO, target: Vec3::NEG_Z, up: Vec3::Y, fovy_deg: 70.0, near: 0.1, far: 100.0 };
        let t = [0, 1, 2].map(|k| Vec3::new(pts[k].0, pts[k].1, pts[k].2));
        assert_coverage_matches(cam, t, 24, 20, &format!("{t:?}"));
    }
}

/// A triangle whose plane passes 0.015 from the eye, found by the property
/// test above: clipped at the near plane it projects to a band about 0.04 px
/// wide, and the centre of pixel (19, 9) lies 0.0017 px outside it, within
/// the 1/512 px snapping error. The expectation must leave that pixel
/// unchecked (it once demanded it empty); the rest must still match.
#[test]
fn a_triangle_seen_almost_edge_on_matches_away_from_its_outline() {
    let cam = Camera {
        eye: Vec3::ZERO,
        target: Vec3::NEG_Z,
        up: Vec3::Y,
        fovy_deg: 70.0,
        near: 0.1,
        far: 100.0,
    };
    let t = [
        Vec3::new(3.126_216_7, 3.466_083_8, 1.959_916),
        Vec3::new(3.702_016_8, 2.712_750_7, -1.069_411),
        Vec3::new(2.510_218_1, -1.129_861_4, -7.922_394_8),
    ];
    let want = expected_coverage(&cam, 24, 20, &t, EDGE_MARGIN);
    assert_eq!(
        want[9 * 24 + 19],
        None,
        "pixel (19, 9) is within the margin of the outline"
    );
    assert_coverage_matches(cam, t, 24, 20, "almost edge-on");
}

// ---------------------------------------------------------------------------
// Perspective-correct interpolation
// ---------------------------------------------------------------------------

/// A floor triangle seen at a grazing angle (depth ratio ≈ 10 across it),
/// with three different vertex normals under a directional light along +y.
/// The ray through each pixel centre meets the triangle at world-space
/// barycentrics (b0, b1, b2): those are the perspective-correct weights.
struct Floor {
    cam: Camera,
    tri: [Vec3; 3],
    normals: [Vec3; 3],
    w: u32,
    h: u32,
}

impl Floor {
    fn new() -> Self {
        let n = |x: f32, z: f32| Vec3::new(x, 1.0, z).normalize();
        Self {
            cam: Camera {
                eye: Vec3::new(0.0, 1.0, 0.0),
                target: Vec3::new(0.0, 0.0, -4.0),
                up: Vec3::Y,
                fovy_deg: 60.0,
                near: 0.1,
                far: 100.0,
            },
            tri: [
                Vec3::new(-3.0, 0.0, -1.5),
                Vec3::new(3.0, 0.0, -1.5),
                Vec3::new(0.0, 0.0, -20.0),
            ],
            normals: [n(0.2, 0.1), n(-1.2, 0.4), n(0.5, -2.0)],
            w: 64,
            h: 48,
        }
    }

    fn scene(&self) -> Scene {
        Scene {
            camera: self.cam,
            background: Vec3::ZERO,
            ambient: Vec3::ZERO,
            lights: vec![Light::Directional {
                to_light: Vec3::Y,
                intensity: Vec3::ONE,
            }],
            materials: vec![Material {
                ka: Vec3::ZERO,
                kd: Vec3::ONE,
                ks: Vec3::ZERO,
                ..Material::default()
            }],
            meshes: vec![Mesh {
                positions: self.tri.to_vec(),
                normals: Some(self.normals.to_vec()),
                triangles: vec![[0, 1, 2]],
                runs: Vec::new(),
            }],
        }
    }

    /// World-space barycentrics of the pixel-centre ray's hit on the floor
    /// plane y = 0, and its screen-space (affine) counterpart.
    fn weights(&self, x: u32, y: u32) -> (DVec3, DVec3) {
        let cam = &self.cam;
        let eye = cam.eye.as_dvec3();
        let f = (cam.target.as_dvec3() - eye).normalize();
        let s = f.cross(cam.up.as_dvec3()).normalize();
        let u = s.cross(f);
        let th = (f64::from(cam.fovy_deg).to_radians() / 2.0).tan();
        let (w, h) = (f64::from(self.w), f64::from(self.h));
        let nx = 2.0 * (f64::from(x) + 0.5) / w - 1.0;
        let ny = 1.0 - 2.0 * (f64::from(y) + 0.5) / h;
        let d = f + s * nx * th * w / h + u * ny * th;
        let p = eye + d * (-eye.y / d.y);
        let bary = |p: glam::DVec2, a: glam::DVec2, b: glam::DVec2, c: glam::DVec2| {
            let area = (b - a).perp_dot(c - a);
            DVec3::new(
                (b - p).perp_dot(c - p) / area,
                (c - p).perp_dot(a - p) / area,
                (a - p).perp_dot(b - p) / area,
            )
        };
        let [a, b, c] = self
            .tri
            .map(|v| glam::DVec2::new(f64::from(v.x), f64::from(v.z)));
        let world = bary(glam::DVec2::new(p.x, p.z), a, b, c);
        // Screen-space weights: the same construction on projected vertices.
        let proj = |v: Vec3| {
            let q = v.as_dvec3() - eye;
            let z = q.dot(f);
            glam::DVec2::new(q.dot(s) / z, q.dot(u) / z)
        };
        let [a2, b2, c2] = self.tri.map(proj);
        let screen = bary(glam::DVec2::new(nx * th * w / h, ny * th), a2, b2, c2);
        (world, screen)
    }
}

/// Sub-pixel snapping shifts the triangle by ≤ 1/512 pixel; the colours here
/// change by at most ~0.02 per pixel, so ≤ 4e-5 from snapping, plus f32
/// interpolation error (~1e-6). Affine interpolation is off by up to ~0.1.
const INTERP_TOL: f32 = 2e-4;

fn check_interpolation(shading: Shading, expected: impl Fn(DVec3) -> f64) {
    let floor = Floor::new();
    let frame = render(&floor.scene(), &options(floor.w, floor.h, shading)).expect("renders");
    let (mut checked, mut worst_affine) = (0, 0.0f64);
    for y in 0..floor.h {
        for x in 0..floor.w {
            let (world, screen) = floor.weights(x, y);
            // Only pixels well inside the triangle (away from snapping effects at edges).
            if world.min_element() < 0.02 {
                continue;
            }
            let want = expected(world) as f32;
            let got = frame.color[(y * floor.w + x) as usize].x;
            assert!(
                (got - want).abs() <= INTERP_TOL,
                "{shading:?}: pixel ({x}, {y}): {got} vs {want}"
            );
            worst_affine = worst_affine.max((expected(screen) - f64::from(want)).abs());
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked} pixels checked");
    // The test can tell perspective-correct from affine interpolation.
    assert!(
        worst_affine > 50.0 * f64::from(INTERP_TOL),
        "affine would differ by only {worst_affine}"
    );
}

#[test]
fn gouraud_colours_are_interpolated_perspective_correctly() {
    let n = Floor::new().normals;
    // Vertex colour = kd·max(0, N·L) with L = +y; all positive.
    check_interpolation(Shading::Gouraud, |b| {
        b.x * f64::from(n[0].y) + b.y * f64::from(n[1].y) + b.z * f64::from(n[2].y)
    });
}

#[test]
fn phong_normals_are_interpolated_perspective_correctly() {
    let n = Floor::new().normals.map(|v| v.as_dvec3());
    check_interpolation(Shading::Phong, |b| {
        (n[0] * b.x + n[1] * b.y + n[2] * b.z)
            .normalize()
            .y
            .max(0.0)
    });
}

// ---------------------------------------------------------------------------
// Flat = Gouraud = Phong on a plane under a directional light, distant viewer
// ---------------------------------------------------------------------------

fn unit_upper(z_min: f32) -> impl Strategy<Value = Vec3> {
    (z_min..=1.0f32, 0.0f32..std::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

fn material_strategy() -> impl Strategy<Value = Material> {
    let c = || (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b)| Vec3::new(r, g, b));
    (c(), c(), c(), 1.0f32..=128.0).prop_map(|(ka, kd, ks, shininess)| Material {
        ka,
        kd,
        ks,
        ke: Vec3::ZERO,
        shininess,
        illum: Illum::Specular,
    })
}

/// A planar grid of triangles in z = 0 (normals computed: all +z), seen from
/// 20 000 units away through a narrow field of view, so V varies by less
/// than 1e-4 rad across the image. The steepest specular slope for n ≤ 128 is
/// 0.61·√n ≈ 7 per radian, so the modes differ by < 1e-3 (a quarter of
/// 1/255) before rounding to 8 bits.
fn plane_scene(light: Vec3, material: Material) -> Scene {
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    let cells = 5u32;
    for j in 0..=cells {
        for i in 0..=cells {
            positions.push(Vec3::new(
                -1.5 + 3.0 * i as f32 / cells as f32,
                -1.5 + 3.0 * j as f32 / cells as f32,
                0.0,
            ));
        }
    }
    for j in 0..cells {
        for i in 0..cells {
            let v = |i: u32, j: u32| j * (cells + 1) + i;
            triangles.extend([
                [v(i, j), v(i + 1, j), v(i + 1, j + 1)],
                [v(i, j), v(i + 1, j + 1), v(i, j + 1)],
            ]);
        }
    }
    Scene {
        camera: Camera {
            eye: Vec3::new(0.3, -0.2, 20_000.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fovy_deg: 0.006,
            near: 10_000.0,
            far: 30_000.0,
        },
        background: Vec3::new(0.0, 0.0, 1.0),
        ambient: Vec3::splat(0.2),
        lights: vec![Light::Directional {
            to_light: light,
            intensity: Vec3::ONE,
        }],
        materials: vec![material],
        meshes: vec![mesh(positions, triangles)],
    }
}

fn assert_modes_agree(scene: &Scene, specular: SpecularModel) {
    let render_mode = |shading| {
        let opts = RenderOptions {
            specular,
            ..options(48, 40, shading)
        };
        common::Rgb8::from_frame(&render(scene, &opts).expect("renders"))
    };
    let flat = render_mode(Shading::Flat);
    for shading in [Shading::Gouraud, Shading::Phong, Shading::PhongSlerp] {
        let other = render_mode(shading);
        let d = common::diff(&flat, &other, 1);
        assert_eq!(d.over, 0, "flat vs {shading:?}: {d:?}");
    }
}

#[test]
fn flat_gouraud_and_phong_agree_on_a_plane() {
    let m = Material {
        ka: Vec3::new(0.2, 0.2, 0.2),
        kd: Vec3::new(0.6, 0.4, 0.2),
        ks: Vec3::splat(0.5),
        shininess: 20.0,
        ..Material::default()
    };
    for light in [
        Vec3::new(0.3, 0.5, 0.8),
        Vec3::Z,
        Vec3::new(-1.0, 0.0, 0.05),
    ] {
        assert_modes_agree(&plane_scene(light, m), SpecularModel::Reflection);
        assert_modes_agree(&plane_scene(light, m), SpecularModel::HalfVector);
    }
}

proptest! {
    #![proptest_config(common::cases(24))]

    #[test]
    fn flat_gouraud_and_phong_agree_on_planes_for_any_light_and_material(
        light in unit_upper(-0.5), material in material_strategy(), blinn in any::<bool>(),
    ) {
        let specular = if blinn { SpecularModel::HalfVector } else { SpecularModel::Reflection };
        assert_modes_agree(&plane_scene(light, material), specular);
    }
}

// ---------------------------------------------------------------------------
// Parallel output is bit-identical
// ---------------------------------------------------------------------------

#[test]
fn output_is_bit_identical_for_any_thread_count() {
    let mut sphere = phong_raster::icosphere(3);
    phong_raster::Transform {
        scale: 0.8,
        ..Default::default()
    }
    .apply(&mut sphere);
    let mut small = phong_raster::uv_sphere(8, 16);
    phong_raster::Transform {
        scale: 0.4,
        translate: DVec3::new(0.7, 0.3, 0.6),
        ..Default::default()
    }
    .apply(&mut small);
    small.normals = None;
    let scene = Scene {
        camera: common::camera(Vec3::new(0.2, 0.5, 3.0), Vec3::ZERO),
        background: Vec3::new(0.05, 0.05, 0.1),
        ambient: Vec3::splat(0.2),
        lights: phong_testkit::harness_lights(),
        materials: vec![
            Material::named("jade").expect("built-in"),
            Material::named("polished bronze").expect("built-in"),
        ],
        meshes: vec![
            sphere,
            Mesh {
                runs: vec![common::run(0, 100, 1), common::run(100, 124, 0)],
                ..small
            },
        ],
    };
    for shading in [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::PhongSlerp,
    ] {
        let bits = |threads: Option<usize>| {
            let opts = RenderOptions {
                width: 197,
                height: 131,
                shading,
                threads,
                ..RenderOptions::default()
            };
            let f = render(&scene, &opts).expect("renders");
            f.color
                .iter()
                .flat_map(|c| c.to_array().map(f32::to_bits))
                .collect::<Vec<u32>>()
        };
        let one = bits(Some(1));
        for threads in [Some(2), Some(3), Some(7), None] {
            assert!(
                one == bits(threads),
                "{shading:?}: {threads:?} threads differ from 1 thread"
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Depth test, culling, material runs, degenerate and non-finite input
// ---------------------------------------------------------------------------

/// Unlit materials of pure colours (`ka` only, ambient 1).
fn colour_material(c: Vec3) -> Material {
    Material {
        ka: c,
        ..coverage_material()
    }
}

fn two_layer_scene(near_first: bool) -> Scene {
    // Two overlapping squares facing the eye, one nearer (z = 0.2, red) and
    // one farther (z = −0.2, green, and larger).
    let square = |z: f32, half: f32, material: u32| Mesh {
        positions: vec![
            Vec3::new(-half, -half, z),
            Vec3::new(half, -half, z),
            Vec3::new(half, half, z),
            Vec3::new(-half, half, z),
        ],
        normals: None,
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        runs: vec![common::run(0, 2, material)],
    };
    let near = square(0.2, 0.4, 0);
    let far = square(-0.2, 0.7, 1);
    Scene {
        materials: vec![colour_material(Vec3::X), colour_material(Vec3::Y)],
        meshes: if near_first {
            vec![near, far]
        } else {
            vec![far, near]
        },
        ..coverage_scene(screen_camera(), Vec::new())
    }
}

#[test]
fn the_nearer_surface_wins_in_any_draw_order() {
    let a = render(&two_layer_scene(true), &options(N, N, Shading::Flat)).expect("renders");
    let b = render(&two_layer_scene(false), &options(N, N, Shading::Flat)).expect("renders");
    assert_eq!(a.color, b.color, "draw order must not matter");
    // The centre pixel sees the near red square; a pixel between the two
    // outlines sees the far green one.
    assert_eq!(pixel(&a, 16, 16), Vec3::X, "centre: near square");
    // Pixel 7 of row 16: NDC x = 7.5/16 − 1 ≈ −0.53, inside the far square (±0.58) only.
    assert_eq!(
        pixel(&a, 7, 16),
        Vec3::Y,
        "between the outlines: far square"
    );
    assert_eq!(a.color[0], Vec3::ZERO, "corner: background");
}

#[test]
fn back_face_culling_removes_clockwise_triangles_only() {
    let ccw = mesh(
        vec![
            at_pixel(4.0, 28.0),
            at_pixel(28.0, 28.0),
            at_pixel(16.0, 4.0),
        ],
        vec![[0, 1, 2]],
    );
    let cw = mesh(ccw.positions.clone(), vec![[0, 2, 1]]);
    for (m, front) in [(ccw, true), (cw, false)] {
        let scene = coverage_scene(screen_camera(), vec![m]);
        let on = RenderOptions {
            cull_backfaces: true,
            ..options(N, N, Shading::Flat)
        };
        let off = options(N, N, Shading::Flat);
        let with = covered(&render(&scene, &on).expect("renders"));
        let without = covered(&render(&scene, &off).expect("renders"));
        assert!(without.iter().any(|&c| c), "visible without culling");
        assert_eq!(
            with.iter().any(|&c| c),
            front,
            "front (counter-clockwise) faces survive culling"
        );
    }
}

#[test]
fn material_runs_colour_their_triangles() {
    let p = |x: f32, y: f32| at_pixel(x, y);
    let m = Mesh {
        positions: vec![p(0.0, 0.0), p(32.0, 0.0), p(32.0, 32.0), p(0.0, 32.0)],
        normals: None,
        // Upper-right triangle, then lower-left (image space).
        triangles: vec![[0, 2, 1], [0, 3, 2]],
        runs: vec![common::run(0, 1, 1), common::run(1, 1, 0)],
    };
    let scene = Scene {
        materials: vec![colour_material(Vec3::X), colour_material(Vec3::Z)],
        ..coverage_scene(screen_camera(), vec![m])
    };
    let f = render(&scene, &options(N, N, Shading::Phong)).expect("renders");
    assert_eq!(pixel(&f, 28, 2), Vec3::Z, "upper right: run 0 → material 1");
    assert_eq!(pixel(&f, 2, 28), Vec3::X, "lower left: run 1 → material 0");
}

#[test]
fn degenerate_triangles_draw_nothing_and_never_panic() {
    let a = at_pixel(3.0, 3.0);
    let b = at_pixel(29.0, 20.0);
    let cases = [
        vec![a, a, a],                                         // a point
        vec![a, b, a],                                         // repeated vertex
        vec![a, b, (a + b) * 0.5],                             // collinear
        vec![a, b, (a + b) * 0.5 + Vec3::new(1e-7, 0.0, 0.0)], // a sliver thinner than a fixed-point step
    ];
    for (k, positions) in cases.into_iter().enumerate() {
        for shading in [
            Shading::Flat,
            Shading::Gouraud,
            Shading::Phong,
            Shading::PhongSlerp,
        ] {
            let scene = coverage_scene(
                screen_camera(),
                vec![mesh(positions.clone(), vec![[0, 1, 2]])],
            );
            let f = render(&scene, &options(N, N, shading))
                .expect("a degenerate triangle is not an error");
            assert!(
                f.color.iter().all(|c| *c == Vec3::ZERO),
                "case {k}, {shading:?}: drew something"
            );
        }
    }
}

#[test]
fn non_finite_input_is_an_error_or_skipped_never_a_panic_or_nan() {
    let good = [
        at_pixel(4.0, 28.0),
        at_pixel(28.0, 28.0),
        at_pixel(16.0, 4.0),
    ];
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let mut positions = good.to_vec();
        positions[1].x = bad;
        for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
            let scene = coverage_scene(
                screen_camera(),
                vec![mesh(positions.clone(), vec![[0, 1, 2]])],
            );
            if let Ok(f) = render(&scene, &options(N, N, shading)) {
                assert!(
                    f.color.iter().all(|c| c.is_finite()),
                    "{bad}, {shading:?}: NaN in the image"
                );
            }
        }
    }
    // An index out of range is reported, not a panic.
    let scene = coverage_scene(screen_camera(), vec![mesh(good.to_vec(), vec![[0, 1, 7]])]);
    assert!(
        render(&scene, &options(N, N, Shading::Flat)).is_err(),
        "index 7 of 3 vertices"
    );
}

// ---------------------------------------------------------------------------
// Options: supersampling and hostile settings
// ---------------------------------------------------------------------------

#[test]
fn supersampling_averages_coverage() {
    // Left half of the screen, edge on the pixel boundary x = 16: every
    // sample of a pixel is on the same side, so no pixel is partial.
    let p = |x: f32, y: f32| at_pixel(x, y);
    let half = mesh(
        vec![p(-8.0, -8.0), p(16.0, -8.0), p(16.0, 40.0), p(-8.0, 40.0)],
        vec![[0, 2, 1], [0, 3, 2]],
    );
    // Lower-left triangle below the diagonal: area 32²/2 pixels.
    let diag = mesh(
        vec![p(0.0, 0.0), p(32.0, 32.0), p(0.0, 32.0)],
        vec![[0, 2, 1]],
    );
    for ss in [1u32, 2, 3, 4] {
        let opts = RenderOptions {
            supersample: ss,
            ..options(N, N, Shading::Flat)
        };
        let f =
            render(&coverage_scene(screen_camera(), vec![half.clone()]), &opts).expect("renders");
        for (i, c) in f.color.iter().enumerate() {
            let want = if (i as u32 % N) < 16 {
                Vec3::ONE
            } else {
                Vec3::ZERO
            };
            // Averaging s² equal samples may round the last bit (e.g. 9·(1/9)).
            assert!(
                (*c - want).abs().max_element() <= 1e-6,
                "supersample {ss}: pixel {i}: {c}"
            );
        }
        let f =
            render(&coverage_scene(screen_camera(), vec![diag.clone()]), &opts).expect("renders");
        let total: f32 = f.color.iter().map(|c| c.x).sum();
        // Each of the 32 diagonal pixels is half covered. On an s × s grid of
        // samples, (s − 1)s/2 lie strictly inside and the s on the diagonal go
        // to the other side (the diagonal is a right edge): 1/(2s) short per
        // pixel. For s = 1 that is the top-left rule dropping the diagonal.
        let area = (N * N / 2) as f32;
        assert!(
            (total - area).abs() <= 32.0 / (2.0 * ss as f32) + 1e-3,
            "supersample {ss}: coverage {total} vs {area}"
        );
        if ss > 1 {
            assert!(
                f.color.iter().any(|c| c.x > 0.1 && c.x < 0.9),
                "supersample {ss}: partial pixels on the diagonal"
            );
        }
    }
}

proptest! {
    #![proptest_config(common::cases(48))]

    /// Any options: a frame of the requested size or an error, never a panic.
    #[test]
    fn hostile_options_give_an_error_not_a_panic(
        w in prop_oneof![Just(0u32), 1u32..40, Just(u32::MAX)],
        h in prop_oneof![Just(0u32), 1u32..40, Just(100_000u32)],
        ss in prop_oneof![Just(0u32), 1u32..5, Just(1000u32)],
        threads in prop_oneof![Just(None), Just(Some(0usize)), (1usize..5).prop_map(Some)],
        cull in any::<bool>(),
    ) {
        let scene = Scene {
            materials: vec![Material::default()],
            lights: vec![Light::Point { position: Vec3::new(1.0, 2.0, 3.0), intensity: Vec3::ONE }],
            ..coverage_scene(screen_camera(), vec![phong_raster::icosphere(1)])
        };
        let opts = RenderOptions { width: w, height: h, supersample: ss, threads, cull_backfaces: cull,
                                   ..RenderOptions::default() };
        if let Ok(f) = render(&scene, &opts) {
            prop_assert_eq!((f.width, f.height), (w, h));
            prop_assert_eq!(f.color.len(), (w as usize) * (h as usize));
            prop_assert!(f.color.iter().all(|c| c.is_finite() && c.min_element() >= 0.0 && c.max_element() <= 1.0));
        }
    }
}
