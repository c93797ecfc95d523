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

use glam::{Mat4, Vec3};
use phong_lighting::{Material, ShadeOptions};

use crate::adaptive::{Budget, SMALL_TRIANGLE_PIXELS, Technique, TriangleInput, bounds};
use crate::camera::world_to_clip;
use crate::error::{MAX_DIMENSION, MAX_PIXELS, RenderError};
use crate::face::face_normal;
use crate::frame::{Frame, RenderStats, Stopwatch, TechniqueStats};
use crate::options::{RenderOptions, Shading};
use crate::par::prelude::*;
use crate::par::{ThreadPool, build_pool};
use crate::raster::{Floats, Rgba8, Tiles};
use crate::scene::{Mesh, Scene};
use crate::setup::{
    Chunk, Corner, Payload, PhongAttrs, Source, TILE, Viewport, projected_area, setup_chunk,
    setup_jobs,
};
use crate::shader::{Lighting, PixelShader, clamp01, light_points, light_points_unclamped};
use crate::simd::SimdPath;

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
    Renderer::new(options)?.render(scene, options)
}

/// A renderer that keeps its thread pool and buffers between frames.
///
/// [`render`] builds one for a single frame. For animation, interactive
/// use or measurement, keep one: [`Renderer::render_rgba8`] writes 8-bit
/// RGBA straight into the caller's buffer without the 12-byte-per-pixel
/// float frame, and [`Renderer::render_into`] reuses a [`Frame`]'s
/// allocation, so a second frame of the same size allocates no image
/// memory. The images are those of [`render`], bit for bit.
///
/// ```
/// use glam::Vec3;
/// use phong_lighting::{Light, Material};
/// use phong_raster::{Camera, RenderOptions, Renderer, Scene, icosphere};
///
/// let mut mesh = icosphere(3);
/// mesh.compute_normals(phong_math::NormalWeighting::Uniform).expect("indices in range"); // once
/// let mut scene = Scene {
///     camera: Camera { eye: Vec3::new(0.0, 0.0, 3.0), target: Vec3::ZERO, up: Vec3::Y,
///                      fovy_deg: 45.0, near: 0.1, far: 100.0 },
///     background: Vec3::ZERO,
///     ambient: Vec3::splat(0.2),
///     lights: vec![Light::Point { position: Vec3::new(3.0, 3.0, 4.0), intensity: Vec3::ONE }],
///     materials: vec![Material::default()],
///     meshes: vec![mesh],
/// };
/// let options = RenderOptions { width: 64, height: 48, ..RenderOptions::default() };
/// let mut renderer = Renderer::new(&options)?;
/// let mut rgba = vec![0u8; 64 * 48 * 4];
/// for frame in 0..3 {
///     scene.lights[0] = Light::Point {
///         position: Vec3::new(3.0 - frame as f32, 3.0, 4.0),
///         intensity: Vec3::ONE,
///     };
///     let stats = renderer.render_rgba8(&scene, &options, &mut rgba)?;
///     assert!(stats.pixels_shaded > 0);
/// }
/// assert_eq!(rgba[..4], [0, 0, 0, 255]); // the corner is background
/// # Ok::<(), phong_raster::RenderError>(())
/// ```
#[derive(Debug, Default)]
pub struct Renderer {
    /// A local pool for `RenderOptions::threads = Some(n)`, and its size.
    pool: Option<(usize, ThreadPool)>,
    /// Supersampled float samples, kept between frames.
    samples: Vec<Vec3>,
    /// `render_rgba8` with supersampling: the resolved float frame.
    resolved: Vec<Vec3>,
}

impl Renderer {
    /// A renderer for frames with these options' `threads` (a local pool
    /// for `Some(n)`; rayon's global pool for `None`). Later calls may use
    /// other options; a different thread count rebuilds the pool.
    ///
    /// # Errors
    /// [`RenderError::Threads`] for `threads: Some(0)` or a pool that
    /// cannot be built.
    pub fn new(options: &RenderOptions) -> Result<Self, RenderError> {
        let mut r = Renderer::default();
        pool_for(&mut r.pool, options.threads)?;
        Ok(r)
    }

    /// Renders one frame into a new [`Frame`], as [`render`].
    ///
    /// # Errors
    /// As [`render`].
    pub fn render(&mut self, scene: &Scene, options: &RenderOptions) -> Result<Frame, RenderError> {
        let mut frame = Frame::default();
        self.render_into(scene, options, &mut frame)?;
        Ok(frame)
    }

    /// Renders one frame into `frame`, reusing its colour allocation when it
    /// is large enough. On error `frame` is left as it was (every check runs
    /// before the buffer is touched).
    ///
    /// # Errors
    /// As [`render`].
    pub fn render_into(
        &mut self,
        scene: &Scene,
        options: &RenderOptions,
        frame: &mut Frame,
    ) -> Result<(), RenderError> {
        let (iw, ih) = check_size(options)?;
        let checked = check(scene, options)?;
        let mut color = std::mem::take(&mut frame.color);
        let samples = &mut self.samples;
        let run = |color: &mut Vec<Vec3>, samples: &mut Vec<Vec3>| {
            if options.supersample == 1 {
                let fresh = reuse_or_zero(color, iw as usize * ih as usize);
                render_sized(
                    scene,
                    options,
                    (iw, ih),
                    &checked,
                    Target::Float { color, fresh },
                )
            } else {
                render_supersampled(scene, options, (iw, ih), &checked, samples, color)
            }
        };
        let pool = pool_for(&mut self.pool, options.threads)?;
        let result = install(pool, || run(&mut color, samples));
        match result {
            Ok(stats) => {
                *frame = Frame {
                    width: options.width,
                    height: options.height,
                    color,
                    stats,
                };
                Ok(())
            }
            Err(e) => {
                frame.color = color;
                Err(e)
            }
        }
    }

    /// Renders one frame as 8-bit RGBA (`round(255·c)`, alpha 255, row 0 at
    /// the top, the bytes of [`Frame::to_rgba8`]) straight into `rgba`,
    /// which must hold exactly `4·width·height` bytes. Without
    /// supersampling no float frame is made at all.
    ///
    /// # Errors
    /// As [`render`], and [`RenderError::BufferSize`] when `rgba` has the
    /// wrong length. Every check runs before `rgba` is touched: on error it
    /// is unchanged.
    pub fn render_rgba8(
        &mut self,
        scene: &Scene,
        options: &RenderOptions,
        rgba: &mut [u8],
    ) -> Result<RenderStats, RenderError> {
        let (iw, ih) = check_size(options)?;
        let expected = 4 * options.width as usize * options.height as usize;
        if rgba.len() != expected {
            return Err(RenderError::BufferSize {
                expected,
                actual: rgba.len(),
            });
        }
        let checked = check(scene, options)?;
        let (samples, resolved) = (&mut self.samples, &mut self.resolved);
        let run = || {
            if options.supersample == 1 {
                render_sized(scene, options, (iw, ih), &checked, Target::Rgba8(rgba))
            } else {
                let stats =
                    render_supersampled(scene, options, (iw, ih), &checked, samples, resolved)?;
                crate::frame::encode_into::<false>(resolved, rgba);
                Ok(stats)
            }
        };
        install(pool_for(&mut self.pool, options.threads)?, run)
    }
}

/// The local pool for `threads` (built, or rebuilt for another size, in
/// `slot`), or `None` for rayon's global pool. Without the `parallel`
/// feature every pool is the calling thread, and `Some(0)` is still refused.
fn pool_for(
    slot: &mut Option<(usize, ThreadPool)>,
    threads: Option<usize>,
) -> Result<Option<&ThreadPool>, RenderError> {
    match threads {
        None => Ok(None),
        Some(0) => Err(RenderError::Threads {
            reason: "threads must be at least 1".into(),
        }),
        Some(t) => {
            if slot.as_ref().is_none_or(|(n, _)| *n != t) {
                let pool = build_pool(t).map_err(|reason| RenderError::Threads { reason })?;
                *slot = Some((t, pool));
            }
            Ok(slot.as_ref().map(|(_, p)| p))
        }
    }
}

/// The supersampled frame (`iw`×`ih` samples) into `samples`, then its box-filtered
/// `width`×`height` pixels into `out` (both buffers reused between frames).
fn render_supersampled(
    scene: &Scene,
    options: &RenderOptions,
    (iw, ih): (u32, u32),
    checked: &Checked,
    samples: &mut Vec<Vec3>,
    out: &mut Vec<Vec3>,
) -> Result<RenderStats, RenderError> {
    let fresh = reuse_or_zero(samples, iw as usize * ih as usize);
    let stats = render_sized(
        scene,
        options,
        (iw, ih),
        checked,
        Target::Float {
            color: samples,
            fresh,
        },
    )?;
    downsample_into(
        samples,
        options.width,
        options.height,
        options.supersample,
        out,
    );
    Ok(stats)
}

/// Makes `buf` hold `n` pixels: its own allocation when it is large enough
/// (the old pixels stay: every one will be written), else a new one zeroed
/// by the allocator (`[f32; 3]` zeros allocate with calloc, a bulk zeroing,
/// where `Vec3::ZERO` would be written element by element; the map to
/// `Vec3` reuses the allocation in place). Returns whether it is fresh
/// (all +0).
fn reuse_or_zero(buf: &mut Vec<Vec3>, n: usize) -> bool {
    if buf.capacity() < n {
        *buf = vec![[0.0f32; 3]; n].into_iter().map(Vec3::from).collect();
        true
    } else {
        buf.resize(n, Vec3::ZERO);
        false
    }
}

/// Runs `f` in `pool`, or on rayon's global pool for `None`.
fn install<R: Send>(pool: Option<&ThreadPool>, f: impl FnOnce() -> R + Send) -> R {
    match pool {
        None => crate::par::in_global_pool(f),
        Some(pool) => pool.install(f),
    }
}

/// The internal (supersampled) size, validated before anything is allocated.
fn check_size(options: &RenderOptions) -> Result<(u32, u32), RenderError> {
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
    Ok((iw, ih))
}

/// Where the tiles write.
enum Target<'a> {
    /// The float frame; `fresh` when it was just allocated zeroed.
    Float {
        color: &'a mut Vec<Vec3>,
        fresh: bool,
    },
    /// 8-bit RGBA.
    Rgba8(&'a mut [u8]),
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
    /// Every vertex's clip position and projection.
    corners: Vec<Corner>,
    normals: Cow<'a, [Vec3]>,
    materials: TriMaterials,
    /// Gouraud: (material, clamped colour per vertex) for each material used.
    vertex_colors: Vec<(u32, Vec<Vec3>)>,
    /// Flat: the clamped colour of every face.
    face_colors: Vec<Vec3>,
    /// Adaptive: (material, unclamped colour per vertex) for each material used.
    vertex_raw: Vec<(u32, Vec<Vec3>)>,
}

/// A scene and options that passed every check, with the camera matrix and
/// the time the frame started (validation counts as setup).
struct Checked {
    to_clip: Mat4,
    start: Stopwatch,
}

/// Every check that can refuse a frame, done before any buffer is touched.
fn check(scene: &Scene, options: &RenderOptions) -> Result<Checked, RenderError> {
    let start = Stopwatch::start();
    let aspect = f64::from(options.width) / f64::from(options.height);
    let to_clip = world_to_clip(&scene.camera, aspect)?;
    validate(scene)?;
    Ok(Checked { to_clip, start })
}

fn render_sized(
    scene: &Scene,
    options: &RenderOptions,
    (iw, ih): (u32, u32),
    checked: &Checked,
    target: Target<'_>,
) -> Result<RenderStats, RenderError> {
    let (to_clip, start) = (checked.to_clip, checked.start);
    let lighting = lighting_of(scene, options);
    let shading = options.shading;
    let simd = options.simd.resolve();
    let vp = Viewport::new(iw, ih, options.cull_backfaces);
    // The meshes in parallel (a scene of several small meshes gains most), then
    // the first error in mesh order, whatever the thread count.
    let prepared = scene
        .meshes
        .par_iter()
        .enumerate()
        .map(|(mi, mesh)| prepare(mi, mesh, (&to_clip, &vp), shading, &lighting, simd))
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;

    let counts: Vec<usize> = scene.meshes.iter().map(|m| m.triangles.len()).collect();
    let jobs = setup_jobs(&counts).ok_or(RenderError::TooManyTriangles)?;
    let (chunks, triangle_counts): (Vec<Chunk>, Vec<[usize; 3]>) = jobs
        .par_iter()
        .map(|&(mi, s, e)| {
            let mesh = &scene.meshes[mi];
            let prep = &prepared[mi];
            let tris = &mesh.triangles[s..e];
            let mut counts = [0usize; 3];
            let chunk = setup_chunk(
                &vp,
                e - s,
                |i| tris[i].map(|k| prep.corners[k as usize]),
                |i| {
                    let source = payload(mesh, prep, s + i, shading, &lighting);
                    counts[match source {
                        Source::Ready(Payload::Flat(_)) => 0,
                        Source::Ready(Payload::Gouraud(_)) => 1,
                        Source::Ready(Payload::Phong { .. }) | Source::Phong(..) => 2,
                    }] += 1;
                    source
                },
            );
            (chunk, counts)
        })
        .unzip();
    let triangles_by = |k: usize| triangle_counts.iter().map(|c| c[k]).sum::<usize>();
    let setup = start.elapsed();

    let raster_start = Stopwatch::start();
    let background = clamp01(scene.background);
    let shader = PixelShader { shading, lighting };
    let w = iw as usize;
    let band_len = w * TILE.unsigned_abs() as usize;
    let tiles = Tiles {
        chunks: &chunks,
        shader: &shader,
        width: iw,
        tiles_x: vp.tiles_x,
        simd,
    };
    let pixels = match target {
        Target::Float { color, fresh } => {
            tiles.run(color.par_chunks_mut(band_len).map(|pixels| Floats {
                pixels,
                background,
                fresh,
            }))
        }
        Target::Rgba8(rgba) => tiles.run(
            rgba.par_chunks_mut(4 * band_len)
                .map(|bytes| Rgba8::new(bytes, background)),
        ),
    };
    let by = |k: usize| TechniqueStats {
        triangles: triangles_by(k),
        pixels: pixels[k],
    };
    Ok(RenderStats {
        triangles: scene.meshes.iter().map(|m| m.triangles.len()).sum(),
        pixels_shaded: pixels.iter().sum(),
        setup,
        raster: raster_start.elapsed(),
        simd,
        flat: by(0),
        gouraud: by(1),
        phong: by(2),
    })
}

/// The technique [`Shading::Adaptive`] gives every triangle of every mesh
/// (`[mesh][triangle]`), whether or not it is visible: what the frame of
/// `scene` with `options` uses, for debug views and tests. A triangle whose
/// projection covers fewer than 32 pixels of the `options`' frame gets
/// [`Technique::Phong`] without its bound being evaluated (it would cost
/// more than it saves; `docs/adaptive-shading.md`). Other shadings give
/// their own technique for every triangle (Phong-SLERP as
/// [`Technique::Phong`]).
///
/// # Errors
/// As [`render`] (the same checks; nothing is rasterized).
pub fn adaptive_choices(
    scene: &Scene,
    options: &RenderOptions,
) -> Result<Vec<Vec<Technique>>, RenderError> {
    check_size(options)?;
    let checked = check(scene, options)?;
    let run = || {
        let lighting = lighting_of(scene, options);
        let simd = options.simd.resolve();
        let vp = Viewport::new(options.width, options.height, options.cull_backfaces);
        scene
            .meshes
            .iter()
            .enumerate()
            .map(|(mi, mesh)| {
                let prep = prepare(
                    mi,
                    mesh,
                    (&checked.to_clip, &vp),
                    options.shading,
                    &lighting,
                    simd,
                )?;
                Ok((0..mesh.triangles.len())
                    .into_par_iter()
                    .map(|t| match options.shading {
                        Shading::Flat => Technique::Flat,
                        Shading::Gouraud => Technique::Gouraud,
                        Shading::Phong | Shading::PhongSlerp => Technique::Phong,
                        Shading::Adaptive(budget) => choose(mesh, &prep, t, &lighting, budget),
                    })
                    .collect())
            })
            .collect()
    };
    let mut pool = None;
    install(pool_for(&mut pool, options.threads)?, run)
}

/// The lighting context of a frame.
fn lighting_of<'a>(scene: &'a Scene, options: &RenderOptions) -> Lighting<'a> {
    Lighting {
        materials: &scene.materials,
        ambient: scene.ambient,
        lights: &scene.lights,
        options: ShadeOptions {
            specular: options.specular,
            power: options.power,
        },
        eye: scene.camera.eye,
    }
}

/// The technique of triangle `t` of a mesh under [`Shading::Adaptive`].
fn choose(
    mesh: &Mesh,
    prep: &Prepared<'_>,
    t: usize,
    lighting: &Lighting<'_>,
    budget: Budget,
) -> Technique {
    let idx = mesh.triangles[t].map(|i| i as usize);
    // Too small to repay its bound (see `SMALL_TRIANGLE_PIXELS`).
    if projected_area(&idx.map(|i| prep.corners[i])).is_some_and(|a| a < SMALL_TRIANGLE_PIXELS) {
        return Technique::Phong;
    }
    let material = prep.materials.get(t);
    let raw = prep
        .vertex_raw
        .iter()
        .find(|(m, _)| *m == material)
        .map_or(&[][..], |(_, c)| &c[..]);
    let positions = idx.map(|i| mesh.positions[i]);
    let input = TriangleInput {
        positions,
        normals: idx.map(|i| prep.normals[i]),
        corner_colors: idx.map(|i| raw.get(i).copied().unwrap_or(Vec3::INFINITY)),
    };
    bounds(
        lighting,
        &lighting.materials[material as usize],
        &input,
        budget,
    )
    .choose(budget)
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
        Shading::Flat => Source::Ready(Payload::Flat(prep.face_colors[t])),
        Shading::Adaptive(budget) => match choose(mesh, prep, t, lighting, budget) {
            Technique::Flat => {
                // As `face_colors`: the centroid and the face normal.
                let p = idx.map(|i| mesh.positions[i]);
                let centroid = (p[0] + p[1] + p[2]) / 3.0;
                Source::Ready(Payload::Flat(lighting.lit(
                    material,
                    centroid,
                    face_normal(p),
                )))
            }
            Technique::Gouraud => payload(mesh, prep, t, Shading::Gouraud, lighting),
            Technique::Phong => payload(mesh, prep, t, Shading::Phong, lighting),
        },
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
    (to_clip, vp): (&Mat4, &Viewport),
    shading: Shading,
    lighting: &Lighting<'_>,
    simd: SimdPath,
) -> Result<Prepared<'a>, RenderError> {
    let corners: Vec<Corner> = mesh
        .positions
        .par_iter()
        .with_min_len(4096)
        .map(|p| Corner::new(vp, *to_clip * p.extend(1.0)))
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
    let mut vertex_raw = Vec::new();
    let adaptive = matches!(shading, Shading::Adaptive(_));
    if shading == Shading::Gouraud || adaptive {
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
            // Adaptive shading keeps the unclamped colours for its bound,
            // from the same lanes: their clamps are Gouraud's colours, bit
            // for bit.
            let mut lit = vec![Vec3::ZERO; mesh.positions.len()];
            lit.par_chunks_mut(LIGHT_CHUNK)
                .zip(mesh.positions.par_chunks(LIGHT_CHUNK))
                .zip(normals.par_chunks(LIGHT_CHUNK))
                .for_each(|((out, p), n)| {
                    if adaptive {
                        light_points_unclamped(lighting, m, p, n, out, simd);
                    } else {
                        light_points(lighting, m, p, n, true, out, simd);
                    }
                });
            if let Some(mask) = &mask {
                for (c, &used) in lit.iter_mut().zip(mask) {
                    if !used {
                        *c = Vec3::ZERO;
                    }
                }
            }
            let colors = if adaptive {
                let colors = lit.iter().map(|c| clamp01(*c)).collect();
                vertex_raw.push((m, lit));
                colors
            } else {
                lit
            };
            vertex_colors.push((m, colors));
        }
    }
    let face_colors = if shading == Shading::Flat {
        face_colors(mesh, &materials, lighting, simd)
    } else {
        Vec::new()
    };
    Ok(Prepared {
        corners,
        normals,
        materials,
        vertex_colors,
        face_colors,
        vertex_raw,
    })
}

/// Points lit per parallel task of [`light_points`].
const LIGHT_CHUNK: usize = 1024;

/// Flat shading: the clamped colour of every face, lit once at its centroid
/// with its face normal (zero for a degenerate face), in lanes.
fn face_colors(
    mesh: &Mesh,
    materials: &TriMaterials,
    lighting: &Lighting<'_>,
    simd: SimdPath,
) -> Vec<Vec3> {
    let mut colors = vec![Vec3::ZERO; mesh.triangles.len()];
    colors
        .par_chunks_mut(LIGHT_CHUNK)
        .enumerate()
        .for_each(|(ci, out)| {
            let first = ci * LIGHT_CHUNK;
            let tris = &mesh.triangles[first..first + out.len()];
            let mut centroids = Vec::with_capacity(tris.len());
            let mut normals = Vec::with_capacity(tris.len());
            for t in tris {
                let [p0, p1, p2] = t.map(|i| mesh.positions[i as usize]);
                centroids.push((p0 + p1 + p2) / 3.0);
                normals.push(face_normal([p0, p1, p2]));
            }
            // Runs of one material, each lit in lanes.
            let mut a = 0;
            while a < out.len() {
                let m = materials.get(first + a);
                let mut b = a + 1;
                while b < out.len() && materials.get(first + b) == m {
                    b += 1;
                }
                light_points(
                    lighting,
                    m,
                    &centroids[a..b],
                    &normals[a..b],
                    false,
                    &mut out[a..b],
                    simd,
                );
                a = b;
            }
        });
    colors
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
        if !l.is_finite() {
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
        if let Some(n) = &mesh.normals
            && n.len() != nv
        {
            return Err(RenderError::NormalCount {
                mesh: mi,
                normals: n.len(),
                positions: nv,
            });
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

/// Box filter: the mean of each N×N block of samples, summed in a fixed
/// order, into `out` (resized; its allocation reused).
fn downsample_into(samples: &[Vec3], width: u32, height: u32, n: u32, out: &mut Vec<Vec3>) {
    let (w, n) = (width as usize, n as usize);
    let sw = w * n;
    #[expect(clippy::cast_precision_loss, reason = "n² ≤ 2²⁸")]
    let inv = 1.0 / (n * n) as f32;
    out.clear();
    out.resize(w * height as usize, Vec3::ZERO);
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
}
