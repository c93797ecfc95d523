//! Shared helpers of the integration tests: scene builders, a minimal OBJ
//! reader for the test data, image metrics (the llvmpipe thresholds) and the
//! golden-image machinery.
//!
//! Each test binary uses a different subset of these helpers.
#![allow(
    dead_code,
    reason = "each integration test binary uses a subset of the helpers"
)]
#![allow(unreachable_pub, reason = "a module shared by several test binaries")]
#![allow(
    unused_imports,
    reason = "each integration test binary uses a subset of the helpers"
)]

use std::path::{Path, PathBuf};

use glam::Vec3;
use phong_lighting::{Light, Material};
use phong_raster::{Frame, MaterialRun, Mesh, Scene};

/// `crates/phong-raster/tests/`.
pub fn tests_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests")
}

/// The cargo target directory (`CARGO_TARGET_DIR` or the workspace's `target/`).
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target"),
        PathBuf::from,
    )
}

/// The harness' example camera (`phong_testkit::harness_camera`).
pub use phong_testkit::harness_camera as camera;

/// An OBJ file's `v`, `vn` and triangles (`f` polygons fan-triangulated, `v`
/// indices only, 1-based and negative indices resolved). Only what the test
/// data uses; panics on malformed test data.
#[derive(Debug, Default)]
pub struct ObjData {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
}

pub fn read_obj(name: &str) -> ObjData {
    let path = tests_dir().join("data").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut obj = ObjData::default();
    let vec3 = |s: &[&str]| {
        let f = |i: usize| s[i].parse::<f32>().expect("a number in the test data");
        Vec3::new(f(1), f(2), f(3))
    };
    for line in text.lines() {
        let s: Vec<&str> = line.split_whitespace().collect();
        match s.first() {
            Some(&"v") => obj.positions.push(vec3(&s)),
            Some(&"vn") => obj.normals.push(vec3(&s)),
            Some(&"f") => {
                let n = obj.positions.len() as i64;
                let idx: Vec<u32> = s[1..]
                    .iter()
                    .map(|t| {
                        let i: i64 = t
                            .split('/')
                            .next()
                            .and_then(|v| v.parse().ok())
                            .expect("an index");
                        (if i < 0 { n + i } else { i - 1 }) as u32
                    })
                    .collect();
                for k in 1..idx.len() - 1 {
                    obj.triangles.push([idx[0], idx[k], idx[k + 1]]);
                }
            }
            _ => {}
        }
    }
    obj
}

/// A mesh from OBJ data, normals left to the renderer (`computed`).
pub fn obj_mesh(obj: &ObjData) -> Mesh {
    Mesh {
        positions: obj.positions.clone(),
        normals: None,
        triangles: obj.triangles.clone(),
        runs: Vec::new(),
    }
}

/// The sphere view of the accuracy and adaptive tests: the harness camera at
/// (0, 0, 3) looking at the origin, a black background, ambient `ambient`
/// and one white point light at (3, 3, 4).
pub fn point_lit_scene(ambient: f32, material: Material, mesh: Mesh) -> Scene {
    Scene {
        camera: camera(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO),
        background: Vec3::ZERO,
        ambient: Vec3::splat(ambient),
        lights: vec![Light::Point {
            position: Vec3::new(3.0, 3.0, 4.0),
            intensity: Vec3::ONE,
        }],
        materials: vec![material],
        meshes: vec![mesh],
    }
}

/// The run of `count` triangles from `first` on, in material `material`.
pub fn run(first: u32, count: u32, material: u32) -> MaterialRun {
    MaterialRun {
        first,
        count,
        material,
    }
}

/// The largest channel difference between two equally sized frames (linear,
/// f32).
pub fn max_difference(a: &Frame, b: &Frame) -> f32 {
    a.color
        .iter()
        .zip(&b.color)
        .map(|(x, y)| (*x - *y).abs().max_element())
        .fold(0.0, f32::max)
}

/// The largest difference between two frames' RGBA8 bytes
/// ([`Frame::to_rgba8`]).
pub fn max_byte_difference(a: &Frame, b: &Frame) -> u8 {
    a.to_rgba8()
        .iter()
        .zip(b.to_rgba8())
        .map(|(x, y)| x.abs_diff(y))
        .max()
        .unwrap_or(0)
}

/// RGB bytes (no alpha) of a frame, `round(255·clamp(I))`.
pub fn frame_rgb8(frame: &Frame) -> Vec<u8> {
    frame
        .to_rgba8()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// An 8-bit RGB image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rgb8 {
    pub width: u32,
    pub height: u32,
    pub data: Vec<u8>,
}

impl Rgb8 {
    pub fn from_frame(frame: &Frame) -> Self {
        Self {
            width: frame.width,
            height: frame.height,
            data: frame_rgb8(frame),
        }
    }

    pub fn load(path: &Path) -> Result<Self, String> {
        let img = image::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let rgb = img.to_rgb8();
        Ok(Self {
            width: rgb.width(),
            height: rgb.height(),
            data: rgb.into_raw(),
        })
    }

    pub fn save(&self, path: &Path) {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).expect("create the output folder");
        }
        image::save_buffer(
            path,
            &self.data,
            self.width,
            self.height,
            image::ExtendedColorType::Rgb8,
        )
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}

/// Per-pixel comparison of two 8-bit images, in the units of the harness'
/// `tools/compare.py` (channel values / 255).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diff {
    /// Number of pixels.
    pub pixels: usize,
    /// Mean over all pixels and channels of |a − b| / 255.
    pub mean_abs: f64,
    /// Largest channel difference, in 1/255 units.
    pub max_abs: u8,
    /// Pixels whose largest channel difference exceeds `limit` (1/255 units).
    pub over: usize,
}

impl Diff {
    /// Share of pixels counted in `over`.
    pub fn over_fraction(&self) -> f64 {
        self.over as f64 / self.pixels.max(1) as f64
    }
}

/// Compares two equally sized images; `limit` is in 1/255 units.
pub fn diff(a: &Rgb8, b: &Rgb8, limit: u8) -> Diff {
    assert_eq!(
        (a.width, a.height),
        (b.width, b.height),
        "image sizes differ"
    );
    let mut sum = 0u64;
    let (mut max_abs, mut over) = (0u8, 0usize);
    for (pa, pb) in a.data.chunks_exact(3).zip(b.data.chunks_exact(3)) {
        let d = (0..3).map(|k| pa[k].abs_diff(pb[k])).max().unwrap_or(0);
        sum += (0..3)
            .map(|k| u64::from(pa[k].abs_diff(pb[k])))
            .sum::<u64>();
        max_abs = max_abs.max(d);
        over += usize::from(d > limit);
    }
    let pixels = a.data.len() / 3;
    Diff {
        pixels,
        mean_abs: sum as f64 / (3.0 * pixels.max(1) as f64) / 255.0,
        max_abs,
        over,
    }
}

/// Writes `expected | diff ×8 | actual` side by side.
pub fn write_strip(path: &Path, expected: &Rgb8, actual: &Rgb8) {
    let (w, h) = (expected.width as usize, expected.height as usize);
    let mut out = vec![0u8; 3 * w * 3 * h];
    for y in 0..h {
        for x in 0..w {
            for k in 0..3 {
                let e = expected.data[3 * (y * w + x) + k];
                let a = actual.data[3 * (y * w + x) + k];
                let row = 3 * (y * 3 * w);
                out[row + 3 * x + k] = e;
                out[row + 3 * (w + x) + k] = e.abs_diff(a).saturating_mul(8);
                out[row + 3 * (2 * w + x) + k] = a;
            }
        }
    }
    Rgb8 {
        width: 3 * expected.width,
        height: expected.height,
        data: out,
    }
    .save(path);
}

/// Golden-image check (see `tests/golden/README.md`).
///
/// Passes when at most `max_pixels` pixels have a channel that differs from
/// `tests/golden/<name>.png` by more than `tolerance` (1/255 units). On
/// failure writes `target/golden/<name>.new.png` and the strip
/// `target/golden/<name>.strip.png` (expected | diff ×8 | actual) and panics.
/// With `UPDATE_GOLDEN=1` in the environment, (re)writes the golden file
/// instead and passes.
pub fn check_golden(name: &str, frame: &Frame, tolerance: u8, max_pixels: usize) {
    let actual = Rgb8::from_frame(frame);
    let golden = tests_dir().join("golden").join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        actual.save(&golden);
        eprintln!("blessed {}", golden.display());
        return;
    }
    let out_dir = target_dir().join("golden");
    let expected = match Rgb8::load(&golden) {
        Ok(img) => img,
        Err(e) => {
            actual.save(&out_dir.join(format!("{name}.new.png")));
            panic!("golden image missing ({e}); run with UPDATE_GOLDEN=1 to create it");
        }
    };
    let same_size = (expected.width, expected.height) == (actual.width, actual.height);
    let d = same_size.then(|| diff(&expected, &actual, tolerance));
    if let Some(d) = d.filter(|d| d.over <= max_pixels) {
        let _ = d;
        return;
    }
    actual.save(&out_dir.join(format!("{name}.new.png")));
    if same_size {
        write_strip(
            &out_dir.join(format!("{name}.strip.png")),
            &expected,
            &actual,
        );
    }
    panic!(
        "{name}: {d:?} exceeds tolerance {tolerance}/255 on more than {max_pixels} pixels; \
         see {} (bless with UPDATE_GOLDEN=1 if the change is intended)",
        out_dir.display()
    );
}

/// Proptest configuration: `PROPTEST_CASES` when set (CI raises it), else
/// `default` (kept small where one case renders many frames).
pub fn cases(default: u32) -> proptest::test_runner::Config {
    let n = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default);
    proptest::test_runner::Config::with_cases(n)
}
