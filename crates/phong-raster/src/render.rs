//! The frame: validation, the thread pool, the setup stage, the tiles and the
//! resolve, in that order.
//!
//! ```text
//! validate ─► world→clip (per vertex) ─► normals / vertex colours ─► setup + bin (per chunk)
//!          ─► tiles (per band of 32 rows: visibility, then shading) ─► supersample resolve
//! ```
//!
//! Every parallel step splits its work into pieces whose boundaries do not
//! depend on the number of threads (vertices are independent, triangles are
//! set up in fixed chunks, a band of tiles writes its own rows), and combines
//! results in a fixed order, so the frame is bit-identical for any thread
//! count. `RenderOptions::threads = Some(n)` runs everything inside a local
//! rayon pool of `n` threads.

use std::borrow::Cow;
use std::time::Instant;

use glam::{Mat4, Vec3, Vec4};
use phong_lighting::{Light, Material, ShadeOptions};
use rayon::prelude::*;

use crate::camera::world_to_clip;
use crate::error::{MAX_DIMENSION, MAX_PIXELS, RenderError};
use crate::frame::{Frame, RenderStats};
use crate::options::{RenderOptions, Shading};
use crate::raster::render_band;
use crate::scene::{Mesh, Scene};
use crate::setup::{CHUNK_TRIS, Chunk, Payload, PhongAttrs, Source, TILE, Viewport, setup_chunk};
use crate::shader::{Lighting, PixelShader, clamp01};

/// Most setup chunks per frame (a pixel's triangle id stores the chunk in 16 bits).
const MAX_CHUNKS: usize = 1 << 16;

/// Renders one frame of `scene`.
///
/// The pipeline follows OpenGL's conventions (`gluLookAt`, `gluPerspective`,
/// NDC z in [−1, 1], near and far clipping, pixel centres at `(x + ½, y + ½)`,
/// the top-left fill rule, `GL_LESS`, perspective-correct interpolation, no
/// culling and one-sided lighting by default) so that its images can be
/// compared pixel by pixel with an OpenGL driver's. Row 0 of the frame is the
/// top row. Triangles with a non-finite vertex, and triangles whose snapped
/// screen area is zero, are skipped, as OpenGL does.
///
/// Materials: triangles not covered by any [`MaterialRun`](crate::MaterialRun)
/// use material 0; where runs overlap, the later run wins.
///
/// # Errors
/// Every [`RenderError`]: a zero or too large image (checked before anything
/// is allocated), supersample 0, `threads: Some(0)`, an invalid camera, a
/// non-finite background, ambient, light or material, a material or vertex
/// index out of range, a run past the end of its mesh, a normal count that
/// does not match the positions, or more than 2²⁹ triangles.
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Frame, RenderError> {
    let (width, height, n) = (options.width, options.height, options.supersample);
    if width == 0 || height == 0 {
        return Err(RenderError::ZeroSize { width, height });
    }
    if n == 0 {
        return Err(RenderError::ZeroSupersample);
    }
    let too_large = RenderError::TooLarge {
        width,
        height,
        supersample: n,
    };
    let (iw, ih) = match (width.checked_mul(n), height.checked_mul(n)) {
        (Some(iw), Some(ih)) if iw <= MAX_DIMENSION && ih <= MAX_DIMENSION => (iw, ih),
        _ => return Err(too_large),
    };
    if u64::from(iw) * u64::from(ih) > MAX_PIXELS {
        return Err(too_large);
    }
    match options.threads {
        None => render_sized(scene, options, iw, ih),
        Some(0) => Err(RenderError::Threads {
            reason: "threads must be at least 1".into(),
        }),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|e| RenderError::Threads {
                reason: e.to_string(),
            })?
            .install(|| render_sized(scene, options, iw, ih)),
    }
}

/// Which material each triangle of a mesh uses.
#[derive(Debug)]
struct TriMaterials {
    per_tri: Option<Vec<u32>>,
}

impl TriMaterials {
    fn get(&self, t: usize) -> u32 {
        self.per_tri.as_ref().map_or(0, |m| m[t])
    }
}

/// Everything set up for one mesh.
#[derive(Debug)]
struct Prepared<'a> {
    clip: Vec<Vec4>,
    normals: Cow<'a, [Vec3]>,
    materials: TriMaterials,
    /// Gouraud: (material, clamped colour per vertex) for each material used.
    vertex_colors: Vec<(u32, Vec<Vec3>)>,
}

fn render_sized(
    scene: &Scene,
    options: &RenderOptions,
    iw: u32,
    ih: u32,
) -> Result<Frame, RenderError> {
    let start = Instant::now();
    let aspect = f64::from(options.width) / f64::from(options.height);
    let to_clip = world_to_clip(&scene.camera, aspect)?;
    validate(scene)?;
    let lighting = Lighting {
        materials: &scene.materials,
        ambient: scene.ambient,
        lights: &scene.lights,
        options: ShadeOptions {
            specular: options.specular,
            power: options.power,
        },
        eye: scene.camera.eye,
    };
    let shading = options.shading;
    let prepared = scene
        .meshes
        .iter()
        .enumerate()
        .map(|(mi, mesh)| prepare(mi, mesh, &to_clip, shading, &lighting))
        .collect::<Result<Vec<_>, _>>()?;

    let vp = Viewport::new(iw, ih, options.cull_backfaces);
    let jobs: Vec<(usize, usize, usize)> = scene
        .meshes
        .iter()
        .enumerate()
        .flat_map(|(mi, m)| {
            (0..m.triangles.len())
                .step_by(CHUNK_TRIS)
                .map(move |s| (mi, s, (s + CHUNK_TRIS).min(m.triangles.len())))
        })
        .collect();
    if jobs.len() > MAX_CHUNKS {
        return Err(RenderError::TooManyTriangles);
    }
    let chunks: Vec<Chunk> = jobs
        .par_iter()
        .map(|&(mi, s, e)| {
            let mesh = &scene.meshes[mi];
            let prep = &prepared[mi];
            let tris = &mesh.triangles[s..e];
            setup_chunk(
                &vp,
                e - s,
                |i| tris[i].map(|k| prep.clip[k as usize]),
                |i| payload(mesh, prep, s + i, shading, &lighting),
            )
        })
        .collect();
    let setup = start.elapsed();

    let raster_start = Instant::now();
    let background = clamp01(scene.background);
    let shader = PixelShader { shading, lighting };
    let w = iw as usize;
    let band_len = w * TILE.unsigned_abs() as usize;
    // Zeroed by the allocator (`[f32; 3]` zeros allocate with calloc, a
    // bulk zeroing, where `Vec3::ZERO` would be written element by element;
    // the map to `Vec3` reuses the allocation in place). Each band then
    // writes its covered pixels and, where the background is not +0, the
    // uncovered ones.
    let mut color: Vec<Vec3> = vec![[0.0f32; 3]; w * ih as usize]
        .into_iter()
        .map(Vec3::from)
        .collect();
    let simd = options.simd.resolve();
    let pixels_shaded = color
        .par_chunks_mut(band_len)
        .enumerate()
        .map(|(ty, band)| {
            render_band(&chunks, &shader, background, iw, vp.tiles_x, ty, band, simd)
        })
        .sum();
    let n = options.supersample;
    let color = if n == 1 {
        color
    } else {
        downsample(&color, options.width, options.height, n)
    };
    let stats = RenderStats {
        triangles: scene.meshes.iter().map(|m| m.triangles.len()).sum(),
        pixels_shaded,
        setup,
        raster: raster_start.elapsed(),
    };
    Ok(Frame {
        width: options.width,
        height: options.height,
        color,
        stats,
    })
}

/// The shading payload of triangle `t` of mesh `mi` (called once per
/// triangle that reaches the rasterizer).
fn payload(
    mesh: &Mesh,
    prep: &Prepared<'_>,
    t: usize,
    shading: Shading,
    lighting: &Lighting<'_>,
) -> Source {
    let idx = mesh.triangles[t].map(|i| i as usize);
    let material = prep.materials.get(t);
    match shading {
        Shading::Flat => {
            let [p0, p1, p2] = idx.map(|i| mesh.positions[i]);
            let centroid = (p0 + p1 + p2) / 3.0;
            let normal = phong_math::triangle_normal(p0, p1, p2).unwrap_or(Vec3::ZERO);
            Source::Ready(Payload::Flat(lighting.lit(material, centroid, normal)))
        }
        Shading::Gouraud => {
            let colors = prep
                .vertex_colors
                .iter()
                .find(|(m, _)| *m == material)
                .map_or(&[][..], |(_, c)| &c[..]);
            Source::Ready(Payload::Gouraud(
                idx.map(|i| colors.get(i).copied().unwrap_or(Vec3::ZERO)),
            ))
        }
        Shading::Phong | Shading::PhongSlerp => {
            let [p0, p1, p2] = idx.map(|i| mesh.positions[i]);
            let n = idx.map(|i| prep.normals[i]);
            Source::Phong(
                PhongAttrs {
                    p0,
                    e1: p1 - p0,
                    e2: p2 - p0,
                    n,
                },
                material,
            )
        }
    }
}

/// Transforms a mesh, resolves its materials and computes what the
/// shading mode needs (nothing more: no normals for flat shading).
fn prepare<'a>(
    mi: usize,
    mesh: &'a Mesh,
    to_clip: &Mat4,
    shading: Shading,
    lighting: &Lighting<'_>,
) -> Result<Prepared<'a>, RenderError> {
    let clip: Vec<Vec4> = mesh
        .positions
        .par_iter()
        .with_min_len(4096)
        .map(|p| *to_clip * p.extend(1.0))
        .collect();
    let normals: Cow<'a, [Vec3]> = match (shading, &mesh.normals) {
        (Shading::Flat, _) => Cow::Borrowed(&[]),
        (_, Some(n)) => Cow::Borrowed(n),
        (_, None) => Cow::Owned(
            phong_math::vertex_normals(
                &mesh.positions,
                &mesh.triangles,
                phong_math::NormalWeighting::Uniform,
            )
            .map_err(|e| RenderError::IndexOutOfRange {
                mesh: mi,
                triangle: e.triangle,
                corner: e.corner,
                index: e.index,
                vertex_count: e.vertex_count,
            })?,
        ),
    };
    let materials = resolve_runs(mesh);
    let mut vertex_colors = Vec::new();
    if shading == Shading::Gouraud {
        let used: Vec<u32> = match &materials.per_tri {
            None => vec![0],
            Some(per) => {
                let mut u = per.clone();
                u.sort_unstable();
                u.dedup();
                u
            }
        };
        for &m in &used {
            // Only the vertices this material's triangles use are lit.
            let mask: Option<Vec<bool>> = (used.len() > 1).then(|| {
                let mut mask = vec![false; mesh.positions.len()];
                for (t, tri) in mesh.triangles.iter().enumerate() {
                    if materials.get(t) == m {
                        for &i in tri {
                            mask[i as usize] = true;
                        }
                    }
                }
                mask
            });
            let colors = mesh
                .positions
                .par_iter()
                .zip(normals.par_iter())
                .enumerate()
                .with_min_len(1024)
                .map(|(i, (&p, &n))| {
                    if mask.as_ref().is_none_or(|k| k[i]) {
                        let n = phong_math::normalize(n).unwrap_or(Vec3::ZERO);
                        lighting.lit(m, p, n)
                    } else {
                        Vec3::ZERO
                    }
                })
                .collect();
            vertex_colors.push((m, colors));
        }
    }
    Ok(Prepared {
        clip,
        normals,
        materials,
        vertex_colors,
    })
}

/// The material of every triangle from the runs (validated already).
fn resolve_runs(mesh: &Mesh) -> TriMaterials {
    if mesh.runs.iter().all(|r| r.material == 0) {
        return TriMaterials { per_tri: None };
    }
    let mut per = vec![0u32; mesh.triangles.len()];
    for r in &mesh.runs {
        let (a, b) = (r.first as usize, r.first as usize + r.count as usize);
        per[a..b].fill(r.material);
    }
    TriMaterials { per_tri: Some(per) }
}

/// Checks every scene-wide value and index once, so the pipeline can index freely.
fn validate(scene: &Scene) -> Result<(), RenderError> {
    let nonfinite = |what: String| Err(RenderError::NonFinite { what });
    if !scene.background.is_finite() {
        return nonfinite("background".into());
    }
    if !scene.ambient.is_finite() {
        return nonfinite("ambient".into());
    }
    for (i, l) in scene.lights.iter().enumerate() {
        let ok = match *l {
            Light::Point {
                position,
                intensity,
            } => position.is_finite() && intensity.is_finite(),
            Light::Directional {
                to_light,
                intensity,
            } => to_light.is_finite() && intensity.is_finite(),
        };
        if !ok {
            return nonfinite(format!("lights[{i}]"));
        }
    }
    for (i, m) in scene.materials.iter().enumerate() {
        if !material_is_finite(m) {
            return nonfinite(format!("materials[{i}]"));
        }
    }
    let count = scene.materials.len();
    for (mi, mesh) in scene.meshes.iter().enumerate() {
        let nv = mesh.positions.len();
        if let Some(n) = &mesh.normals {
            if n.len() != nv {
                return Err(RenderError::NormalCount {
                    mesh: mi,
                    normals: n.len(),
                    positions: nv,
                });
            }
        }
        for (t, tri) in mesh.triangles.iter().enumerate() {
            for (corner, &index) in tri.iter().enumerate() {
                if index as usize >= nv {
                    return Err(RenderError::IndexOutOfRange {
                        mesh: mi,
                        triangle: t,
                        corner,
                        index,
                        vertex_count: nv,
                    });
                }
            }
        }
        if mesh.triangles.is_empty() {
            continue;
        }
        let uncovered = mesh.runs.is_empty()
            || mesh.runs.iter().map(|r| u64::from(r.count)).sum::<u64>()
                < mesh.triangles.len() as u64;
        if uncovered && count == 0 {
            return Err(RenderError::BadMaterial {
                mesh: mi,
                material: 0,
                count,
            });
        }
        for r in &mesh.runs {
            if r.material as usize >= count {
                return Err(RenderError::BadMaterial {
                    mesh: mi,
                    material: r.material,
                    count,
                });
            }
            if u64::from(r.first) + u64::from(r.count) > mesh.triangles.len() as u64 {
                return Err(RenderError::BadRun {
                    mesh: mi,
                    first: r.first,
                    count: r.count,
                    triangles: mesh.triangles.len(),
                });
            }
        }
    }
    Ok(())
}

fn material_is_finite(m: &Material) -> bool {
    m.ka.is_finite()
        && m.kd.is_finite()
        && m.ks.is_finite()
        && m.ke.is_finite()
        && m.shininess.is_finite()
}

/// Box filter: the mean of each N×N block of samples, summed in a fixed order.
fn downsample(samples: &[Vec3], width: u32, height: u32, n: u32) -> Vec<Vec3> {
    let (w, n) = (width as usize, n as usize);
    let sw = w * n;
    #[expect(clippy::cast_precision_loss, reason = "n² ≤ 2²⁸")]
    let inv = 1.0 / (n * n) as f32;
    let mut out = vec![Vec3::ZERO; w * height as usize];
    out.par_chunks_mut(w).enumerate().for_each(|(y, row)| {
        for (x, o) in row.iter_mut().enumerate() {
            let mut sum = Vec3::ZERO;
            for sy in 0..n {
                let base = (y * n + sy) * sw + x * n;
                for s in &samples[base..base + n] {
                    sum += *s;
                }
            }
            *o = sum * inv;
        }
    });
    out
}
