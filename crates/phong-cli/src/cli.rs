//! The command line: `phong render | compare | materials | shininess | info`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use phong_output::Destination;

use clap::builder::{EnumValueParser, TypedValueParser};
use phong_scene::{ShadingName, SpecularName};

use crate::size::FrameSize;

/// The `phong` command line.
#[derive(Debug, Parser)]
#[command(
    name = "phong",
    version,
    about = "Phong illumination and flat, Gouraud and Phong shading: a reference software renderer",
    long_about = "Renders scene files (JSON, the format the llvmpipe reference harness also reads) and \
                  Wavefront OBJ models with the Phong illumination model, and draws the lecture's \
                  comparison figures. Every image is 8-bit linear RGB, round(255·I), as OpenGL writes it.",
    after_help = "Examples:\n  phong render                       # the built-in scene -> render.png\n  \
                  phong render scene.json -o out.png --stats\n  phong compare -o compare.png\n  \
                  phong info model.obj\n\nRun `phong help COMMAND` for a command's options and examples."
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene file, an OBJ model (camera and lights placed automatically) or, with no
    /// input, the built-in scene.
    #[command(after_help = "Examples:\n  \
        phong render                                  # built-in scene -> render.png\n  \
        phong render scene.json -o scene.png          # a scene file, its own resolution\n  \
        phong render model.obj --material jade --size 800x600\n  \
        phong render scene.json --shading gouraud --repeat 20 --stats-json t.json\n  \
        phong render model.obj --save-scene model.json  # the scene used, for the llvmpipe harness\n  \
        phong render scene.json -o - | display -      # the PNG on standard output")]
    Render(RenderArgs),
    /// The lecture's figure: the same model flat, Gouraud and Phong shaded side by side, each
    /// panel labelled with its render time.
    #[command(after_help = "Examples:\n  \
        phong compare -o compare.png                  # a low-polygon sphere\n  \
        phong compare model.obj -o compare.png --size 400x400\n  \
        phong compare scene.json --slerp              # adds Phong with spherical interpolation")]
    Compare(CompareArgs),
    /// The lecture's materials table as a picture: one lit sphere per built-in material.
    #[command(after_help = "Examples:\n  \
        phong materials -o materials.png\n  \
        phong materials --size 200x200 --columns 5 --specular half-vector")]
    Materials(MaterialsArgs),
    /// The lecture's exponent figure: one sphere at several Phong exponents n.
    #[command(after_help = "Examples:\n  \
        phong shininess -o shininess.png               # n = 1, 5, 10, 50, 100, 500\n  \
        phong shininess --exponents 5,10,500 --material chrome")]
    Shininess(ShininessArgs),
    /// The speed-against-error study: every shading technique and tessellation against an
    /// exact ray-cast sphere; writes CSV, Markdown tables and SVG plots.
    #[command(after_help = "Examples:\n  \
        phong study --out study --quick               # seconds in a release build\n  \
        phong study --out study                       # the published configuration, minutes")]
    Study(StudyArgs),
    /// Show what a scene or OBJ file contains: vertices, triangles, materials, warnings.
    #[command(after_help = "Examples:\n  \
        phong info model.obj\n  \
        phong info scene.json\n  \
        phong info                                    # the built-in scene")]
    Info(InfoArgs),
}

/// The words of `--shading`: those of the scene format's `shading` key
/// ([`ShadingName`], which has no clap dependency), with their help.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum ShadingArg {
    /// Lighting once per face, at its centroid, with the face normal.
    Flat,
    /// Lighting per vertex, colours interpolated (Gouraud 1971).
    Gouraud,
    /// Normals interpolated linearly and renormalised, lighting per pixel (Phong 1973).
    Phong,
    /// As phong, with spherical (SLERP) interpolation of the normals.
    PhongSlerp,
    /// Per triangle the cheapest of flat, Gouraud and Phong whose error against per-pixel
    /// Phong is provably within --budget.
    Adaptive,
}

impl From<ShadingArg> for ShadingName {
    fn from(a: ShadingArg) -> ShadingName {
        match a {
            ShadingArg::Flat => ShadingName::Flat,
            ShadingArg::Gouraud => ShadingName::Gouraud,
            ShadingArg::Phong => ShadingName::Phong,
            ShadingArg::PhongSlerp => ShadingName::PhongSlerp,
            ShadingArg::Adaptive => ShadingName::Adaptive(phong_raster::Budget::DEFAULT),
        }
    }
}

/// The words of `--specular`: those of the scene format's `specular` key
/// ([`SpecularName`]), with their help.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum SpecularArg {
    /// The textbook (R·V)^n, R = 2(L·N)N − L.
    Reflection,
    /// Blinn's (N·H)^n, H = normalize(L + V).
    HalfVector,
}

impl From<SpecularArg> for SpecularName {
    fn from(a: SpecularArg) -> SpecularName {
        match a {
            SpecularArg::Reflection => SpecularName::Reflection,
            SpecularArg::HalfVector => SpecularName::HalfVector,
        }
    }
}

/// The help of every `-o`: how outputs are written.
const OUTPUT_HELP: &str = "Output PNG, or - for standard output (when it is not a terminal). A \
    symbolic link is followed and the file it points to replaced whole (the link stays a link); \
    a device or named pipe (/dev/null, a FIFO) is written directly";

/// Options that shape every frame.
#[derive(Debug, Clone, Args)]
pub struct FrameArgs {
    /// Where lighting is evaluated [default: the scene's `shading`, else phong].
    #[arg(long, value_parser = EnumValueParser::<ShadingArg>::new().map(ShadingName::from))]
    pub shading: Option<ShadingName>,
    /// Specular term: reflection = (R·V)^n, half-vector = (N·H)^n [default: the scene's, else
    /// reflection].
    #[arg(long, value_parser = EnumValueParser::<SpecularArg>::new().map(SpecularName::from))]
    pub specular: Option<SpecularName>,
    /// With --shading adaptive: the largest error, in 8-bit steps (1/255), that it may add
    /// against per-pixel Phong at any pixel, in [0, 255] [default: the scene's
    /// `adaptive_budget`, else 0.5].
    #[arg(long, value_name = "STEPS", value_parser = parse_budget)]
    pub budget: Option<phong_raster::Budget>,
    /// Image size `WxH` [default: the scene's resolution, else 640x480].
    #[arg(
        long,
        value_parser = parse_size,
        value_name = "WxH",
        help = "Image size WIDTHxHEIGHT [default: the scene's resolution, else 640x480]"
    )]
    pub size: Option<FrameSize>,
    /// Use this built-in material for every object (e.g. jade, "polished bronze").
    #[arg(long, value_name = "NAME")]
    pub material: Option<String>,
    /// Samples per pixel along each axis (2 = 4 samples, averaged).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub supersample: u32,
    /// Skip triangles facing away from the camera (the format's default is no culling).
    #[arg(long)]
    pub cull_backfaces: bool,
    /// Worker threads [default: all cores].
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
    /// Instruction set of the tile loop: auto (the widest this CPU has), avx512, avx2,
    /// baseline (SSE2/NEON) or scalar (one scalar shade per pixel: the reference). A path
    /// the CPU lacks falls back to the widest below it.
    #[arg(long, value_name = "PATH", env = "PHONG_SIMD", value_parser = parse_simd)]
    pub simd: Option<phong_raster::SimdPath>,
    /// PNG encoding: fast (quick deflate, Sub filter: about 4 ms at 1080p) or small (best
    /// deflate, about half the file size, some 100 times slower).
    #[arg(long, value_enum, default_value_t = PngSize::Fast)]
    pub png: PngSize,
    /// Store sRGB-encoded 8-bit values instead of round(255·I) of the linear value (the
    /// format's rule, which the llvmpipe harness follows; sRGB looks right on screen).
    #[arg(long)]
    pub srgb: bool,
    /// No progress bar and no "wrote FILE" line.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `phong render`.
#[derive(Debug, Clone, Args)]
pub struct RenderArgs {
    /// A scene file (.json) or a model (.obj); none: the built-in scene.
    pub input: Option<PathBuf>,
    /// Output PNG; `-` is standard output. Symbolic links are followed, devices and named
    /// pipes written directly.
    #[arg(short, long, default_value = "render.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// Frame options.
    #[command(flatten)]
    pub frame: FrameArgs,
    /// Print triangles, pixels shaded (in all and per technique) and the time of each stage.
    #[arg(long)]
    pub stats: bool,
    /// With --shading adaptive: colour each triangle by the technique it got (blue flat,
    /// green Gouraud, red Phong), shaded flat so the triangles show.
    #[arg(long)]
    pub show_choice: bool,
    /// Write `{"triangles", "pixels_shaded", "techniques", "times_ms": {"load", "setup", "raster", "encode"}}`
    /// (`-`: to standard output).
    #[arg(
        long,
        value_name = "FILE",
        help = "Write {\"triangles\", \"pixels_shaded\", \"techniques\": {\"flat\", \"gouraud\", \"phong\": {\"triangles\", \"pixels\"}}, \"times_ms\": {\"load\", \"setup\", \"raster\", \"encode\"}} as JSON (- for standard output)"
    )]
    pub stats_json: Option<Destination>,
    /// Run every stage N times after one warm-up run and report the medians.
    #[arg(long, default_value_t = 1, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub repeat: u32,
    /// Also write the scene that was rendered as a scene file (for an OBJ: with the
    /// automatic camera and lights), to render it on the llvmpipe harness (`-`: to standard
    /// output, except for the built-in scene, whose bunny is written beside the file).
    #[arg(long, value_name = "FILE")]
    pub save_scene: Option<Destination>,
}

/// `phong compare`.
#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// A scene file or a model; none: a low-polygon sphere (icosphere level 1, 80 triangles).
    pub input: Option<PathBuf>,
    /// Output PNG; `-` is standard output. Symbolic links are followed, devices and named
    /// pipes written directly.
    #[arg(short, long, default_value = "compare.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// Frame options (`--size` is the size of each panel, default 320x320).
    #[command(flatten)]
    pub frame: FrameArgs,
    /// Add a fourth panel: Phong shading with spherical (SLERP) normal interpolation.
    #[arg(long)]
    pub slerp: bool,
    /// Timed renders per panel after one warm-up; the label shows the median.
    #[arg(long, default_value_t = 5, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub repeat: u32,
}

/// `phong materials`.
#[derive(Debug, Clone, Args)]
pub struct MaterialsArgs {
    /// Output PNG; `-` is standard output. Symbolic links are followed, devices and named
    /// pipes written directly.
    #[arg(short, long, default_value = "materials.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// Frame options (`--size` is the size of each sphere, default 160x160).
    #[command(flatten)]
    pub frame: FrameArgs,
    /// Panels per row.
    #[arg(long, default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..=64))]
    pub columns: u32,
}

/// `phong shininess`.
#[derive(Debug, Clone, Args)]
pub struct ShininessArgs {
    /// Output PNG; `-` is standard output. Symbolic links are followed, devices and named
    /// pipes written directly.
    #[arg(short, long, default_value = "shininess.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// Frame options (`--size` is the size of each sphere, default 240x240; `--material`
    /// replaces the white-highlight red plastic).
    #[command(flatten)]
    pub frame: FrameArgs,
    /// The exponents n, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [1.0, 5.0, 10.0, 50.0, 100.0, 500.0], value_parser = parse_exponent)]
    pub exponents: Vec<f32>,
}

/// `phong study`.
#[derive(Debug, Clone, Args)]
pub struct StudyArgs {
    /// Folder for `study.csv`, `study.md` and the plots (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// The small configuration CI runs (256×256, fewer meshes and exponents, 3 repeats)
    /// instead of the full one (512×512, 15 repeats).
    #[arg(long)]
    pub quick: bool,
    /// No progress display.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `phong info`.
#[derive(Debug, Clone, Args)]
pub struct InfoArgs {
    /// A scene file (.json) or a model (.obj); none: the built-in scene.
    pub input: Option<PathBuf>,
}

fn parse_size(s: &str) -> Result<FrameSize, String> {
    FrameSize::parse(s).map_err(|e| e.to_string())
}

fn parse_exponent(s: &str) -> Result<f32, String> {
    let n: f32 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected a number, got {s:?}"))?;
    if n.is_finite() && n >= 0.0 {
        Ok(n)
    } else {
        Err(format!("exponents must be finite and ≥ 0, got {s}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn option_words_are_the_scene_formats() {
        use clap::ValueEnum;
        let words = |v: &[_]| -> Vec<String> {
            v.iter()
                .map(|a: &ShadingArg| {
                    a.to_possible_value()
                        .expect("visible")
                        .get_name()
                        .to_owned()
                })
                .collect()
        };
        let shading: Vec<&str> = ShadingName::ALL.iter().map(|s| s.as_str()).collect();
        assert_eq!(words(ShadingArg::value_variants()), shading, "--shading");
        for a in ShadingArg::value_variants() {
            let name = a.to_possible_value().expect("visible");
            assert_eq!(
                ShadingName::from(*a).as_str(),
                name.get_name(),
                "maps to its own word"
            );
        }
        for a in SpecularArg::value_variants() {
            let name = a.to_possible_value().expect("visible");
            assert_eq!(
                SpecularName::from(*a).as_str(),
                name.get_name(),
                "--specular"
            );
        }
        assert_eq!(
            SpecularArg::value_variants().len(),
            SpecularName::ALL.len(),
            "every specular word"
        );
    }

    #[test]
    fn every_command_has_an_example() {
        let cmd = Cli::command();
        for sub in cmd.get_subcommands() {
            let help = sub
                .get_after_help()
                .map(|h| h.to_string())
                .unwrap_or_default();
            assert!(
                help.contains("Examples:\n  phong "),
                "{} has no example",
                sub.get_name()
            );
        }
    }

    #[test]
    fn parses_render_options() {
        let cli = Cli::try_parse_from([
            "phong",
            "render",
            "s.json",
            "-o",
            "x.png",
            "--shading",
            "phong-slerp",
            "--specular",
            "half-vector",
            "--size",
            "320x200",
            "--repeat",
            "7",
            "--stats",
        ])
        .expect("valid command line");
        let Command::Render(r) = cli.command else {
            panic!("render expected")
        };
        assert_eq!(r.frame.shading, Some(ShadingName::PhongSlerp), "shading");
        assert_eq!(r.frame.specular, Some(SpecularName::HalfVector), "specular");
        assert_eq!(r.frame.size, FrameSize::new(320, 200).ok(), "size");
        assert_eq!(r.repeat, 7, "repeat");
        assert!(r.stats, "stats");
    }

    #[test]
    fn refuses_bad_values() {
        for bad in [
            &["phong", "render", "--size", "0x10"][..],
            &["phong", "render", "--repeat", "0"],
            &["phong", "render", "--shading", "smooth"],
            &["phong", "shininess", "--exponents", "5,NaN"],
            &["phong", "shininess", "--exponents", "-1"],
        ] {
            assert!(Cli::try_parse_from(bad).is_err(), "{bad:?} must be refused");
        }
    }
}

/// `--simd`: one of `SimdPath`'s names.
fn parse_simd(s: &str) -> Result<phong_raster::SimdPath, String> {
    phong_raster::SimdPath::from_name(s).ok_or_else(|| {
        format!(
            "unknown instruction-set path {s:?}: expected auto, avx512, avx2, baseline or scalar"
        )
    })
}

/// `--budget`: a number of 8-bit steps in [0, 255].
fn parse_budget(s: &str) -> Result<phong_raster::Budget, String> {
    s.trim()
        .parse::<f64>()
        .ok()
        .and_then(phong_raster::Budget::new)
        .ok_or_else(|| format!("expected a number of 8-bit steps in [0, 255], got {s:?}"))
}

/// How hard the PNG encoder works.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum PngSize {
    /// Fast deflate and the Sub filter: the default.
    #[default]
    Fast,
    /// The best deflate and the Sub filter: the smallest file.
    Small,
}
