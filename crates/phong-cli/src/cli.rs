//! The command line: `phong render | compare | edges | materials | shininess | info`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use phong_output::Destination;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use phong_lighting::SpecularModel;
use phong_math::NormalWeighting;
use phong_raster::Shading;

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
    /// The lecture's hard edges: a machined part smooth everywhere against split at a crease
    /// angle (the vertices duplicated along sharp edges), flat, Gouraud and Phong shaded.
    #[command(after_help = "Examples:\n  \
        phong edges -o edges.png                      # the built-in part, split at 30°\n  \
        phong edges model.obj --crease 45 --weighting angle\n  \
        phong edges scene.json --size 240x240")]
    Edges(EdgesArgs),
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
    /// Compare two images pixel by pixel: mean |d|, RMSE, max |d|, pixels off by more than
    /// k/255, PSNR, ΔE*ab; a heat map; thresholds for scripts (exit 1 when exceeded).
    #[command(after_help = "Examples:\n  \
        phong diff ours.png theirs.png\n  \
        phong diff a.png b.png --heatmap d.png --json d.json\n  \
        phong diff a.png b.png --max-mean 0.5 --max-over 2:0.1   # exit 1 when exceeded\n\n\
        Exit status: 0 within the thresholds, 1 a threshold exceeded, 2 trouble (a file \
        missing or not a PNG, sizes that differ, a bad command line), 3 internal error.")]
    Diff(DiffArgs),
    /// Render a scene and compare it with an image of the same scene from another renderer,
    /// as `phong diff` does.
    #[command(after_help = "Examples:\n  \
        phong check scene.json theirs.png\n  \
        phong check scene.json theirs.png --max-mean 0.5 --max-over 2:0.1 --heatmap d.png\n\n\
        Exit status: as `phong diff`.")]
    Check(CheckArgs),
    /// Mach bands measured: the intensity along one image row for flat, Gouraud and Phong
    /// shading, plotted under the three images with the kinks marked.
    #[command(after_help = "Examples:\n  \
        phong profile -o profile.png                   # the low-polygon sphere\n  \
        phong profile --row 150 --csv profile.csv\n  \
        phong profile scene.json -o profile.png")]
    Profile(ProfileArgs),
}

/// A value parser for the words of one of the library's named enums
/// (`Shading`, `SpecularModel`, `NormalWeighting`): the possible values, each
/// with its help, come from the enum's own `ALL`, `name` and `summary`, so a
/// value added to the enum is a value of the option, with no list here.
fn named<T>(
    all: &'static [T],
    name: fn(T) -> &'static str,
    summary: fn(T) -> &'static str,
    from_name: fn(&str) -> Option<T>,
) -> impl TypedValueParser<Value = T>
where
    T: Copy + Send + Sync + 'static,
{
    let values = all
        .iter()
        .map(|&v| PossibleValue::new(name(v)).help(summary(v)));
    PossibleValuesParser::new(values).try_map(move |word: String| {
        // PossibleValuesParser has refused every other word already.
        from_name(&word).ok_or_else(|| format!("unknown value {word:?}"))
    })
}

/// `--shading`: [`Shading`]'s names.
fn shading_parser() -> impl TypedValueParser<Value = Shading> {
    named(
        &Shading::ALL,
        Shading::name,
        Shading::summary,
        Shading::from_name,
    )
}

/// `--specular`: [`SpecularModel`]'s names.
fn specular_parser() -> impl TypedValueParser<Value = SpecularModel> {
    named(
        &SpecularModel::ALL,
        SpecularModel::name,
        SpecularModel::summary,
        SpecularModel::from_name,
    )
}

/// `--weighting`: [`NormalWeighting`]'s names.
fn weighting_parser() -> impl TypedValueParser<Value = NormalWeighting> {
    named(
        &NormalWeighting::ALL,
        NormalWeighting::name,
        NormalWeighting::summary,
        NormalWeighting::from_name,
    )
}

/// The help of every `-o`: how outputs are written.
const OUTPUT_HELP: &str = "Output PNG, or - for standard output (when it is not a terminal). A \
    symbolic link is followed and the file it points to replaced whole (the link stays a link); \
    a device or named pipe (/dev/null, a FIFO) is written directly";

/// Options that shape every frame.
#[derive(Debug, Clone, Args)]
pub struct FrameArgs {
    /// Where lighting is evaluated [default: the scene's `shading`, else phong].
    #[arg(long, value_parser = shading_parser())]
    pub shading: Option<Shading>,
    /// Specular term: reflection = (R·V)^n, half-vector = (N·H)^n [default: the scene's, else
    /// reflection].
    #[arg(long, value_parser = specular_parser())]
    pub specular: Option<SpecularModel>,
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
    /// PNG encoding: fast (quick deflate, Sub filter, one part of the rows per thread: a
    /// few milliseconds at 1080p) or small (best deflate, about half the file size, some
    /// 100 times slower).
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
    /// Run every stage N times after one warm-up run and report the medians (the frames
    /// back to back, after the loads and before the encodings).
    #[arg(long, default_value_t = 1, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub repeat: u32,
    /// Also write the scene that was rendered as a scene file, with every option of this
    /// command line that changes the picture written in (for an OBJ: with the automatic
    /// camera and lights), to render it on the llvmpipe harness (`-`: to standard output,
    /// except for the built-in scene, whose bunny is written beside the file).
    #[arg(long, value_name = "FILE")]
    pub save_scene: Option<Destination>,
    /// Vertex-normal options.
    #[command(flatten)]
    pub edges: EdgeArgs,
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
    /// Vertex-normal options.
    #[command(flatten)]
    pub edges: EdgeArgs,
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
    /// Vertex-normal options (the counts are those after the split).
    #[command(flatten)]
    pub edges: EdgeArgs,
}

/// `--crease DEG` or `--crease none`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crease(pub Option<f64>);

/// Options for the computed vertex normals of every object (`render`, `compare`, `info`,
/// `edges`): the scene keys `weighting` and `crease_deg`, for every object at once.
#[derive(Debug, Clone, Default, Args)]
pub struct EdgeArgs {
    /// How computed normals weight the faces around a vertex [default: each object's
    /// `weighting`, else uniform].
    #[arg(long, value_name = "W", value_parser = weighting_parser())]
    pub weighting: Option<NormalWeighting>,
    /// Hard edges: duplicate the vertices along edges whose faces meet at more than DEG
    /// degrees (0 < DEG ≤ 180; 30–60 keeps a machined part's edges), for every object, which
    /// then gets computed normals; `none` splits nothing [default: each object's
    /// `crease_deg`, else none].
    #[arg(long, value_name = "DEG", value_parser = parse_crease)]
    pub crease: Option<Crease>,
}

/// `phong edges`.
#[derive(Debug, Clone, Args)]
pub struct EdgesArgs {
    /// A scene file or a model; none: the built-in machined part (flange, shaft, chamfer;
    /// no vn, no smoothing groups).
    pub input: Option<PathBuf>,
    /// Output PNG; `-` is standard output. Symbolic links are followed, devices and named
    /// pipes written directly.
    #[arg(short, long, default_value = "edges.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// Frame options (`--size` is the size of each panel, default 300x300).
    #[command(flatten)]
    pub frame: FrameArgs,
    /// The crease angle of the second row, in degrees (0 < DEG ≤ 180).
    #[arg(long, value_name = "DEG", default_value_t = 30.0, value_parser = parse_crease_deg)]
    pub crease: f64,
    /// How computed normals weight the faces around a vertex, in both rows.
    #[arg(long, value_name = "W", default_value = "uniform", value_parser = weighting_parser())]
    pub weighting: NormalWeighting,
}

fn parse_size(s: &str) -> Result<FrameSize, String> {
    FrameSize::parse(s).map_err(|e| e.to_string())
}

/// `--crease`: degrees in (0, 180], or `none`.
fn parse_crease(s: &str) -> Result<Crease, String> {
    if s.trim() == "none" {
        return Ok(Crease(None));
    }
    parse_crease_deg(s).map(|d| Crease(Some(d)))
}

/// A crease angle in degrees, (0, 180].
fn parse_crease_deg(s: &str) -> Result<f64, String> {
    let deg: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("expected an angle in degrees or none, got {s:?}"))?;
    phong_scene::check_crease_deg(deg).map_err(|m| format!("the crease angle {m}"))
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

    /// The possible values of an option, as `--help` lists them, with their help.
    fn possible(sub: &str, long: &str) -> Vec<(String, String)> {
        let mut cmd = Cli::command();
        cmd.build();
        let sub = cmd.find_subcommand(sub).expect("the subcommand");
        let arg = sub
            .get_arguments()
            .find(|a| a.get_long() == Some(long))
            .expect("the option");
        arg.get_possible_values()
            .iter()
            .map(|v| {
                (
                    v.get_name().to_owned(),
                    v.get_help().map(|h| h.to_string()).unwrap_or_default(),
                )
            })
            .collect()
    }

    #[test]
    fn option_words_are_the_scene_formats() {
        // The words scene files take, written out: the options must list these, in this
        // order, each with a line of help.
        let expected: [(&str, &[&str]); 3] = [
            (
                "shading",
                &["flat", "gouraud", "phong", "phong-slerp", "adaptive"],
            ),
            ("specular", &["reflection", "half-vector"]),
            ("weighting", &["uniform", "area", "angle", "max"]),
        ];
        let uses = [
            ("render", &["shading", "specular", "weighting"][..]),
            ("check", &["shading", "specular"]),
            ("compare", &["shading", "weighting"]),
            ("info", &["weighting"]),
            ("edges", &["weighting"]),
        ];
        for (sub, longs) in uses {
            for (long, words) in expected {
                if !longs.contains(&long) {
                    continue;
                }
                let got = possible(sub, long);
                let names: Vec<&str> = got.iter().map(|(n, _)| n.as_str()).collect();
                assert_eq!(names, words, "{sub} --{long}");
                assert!(
                    got.iter().all(|(_, h)| h.len() > 10),
                    "{sub} --{long}: every value has its help: {got:?}"
                );
            }
        }
        for (word, shading) in [
            ("flat", Shading::Flat),
            ("phong-slerp", Shading::PhongSlerp),
            ("adaptive", Shading::Adaptive(phong_raster::Budget::DEFAULT)),
        ] {
            let cli =
                Cli::try_parse_from(["phong", "render", "--shading", word]).expect("a scene word");
            let Command::Render(r) = cli.command else {
                panic!("render expected")
            };
            assert_eq!(r.frame.shading, Some(shading), "--shading {word}");
        }
        let cli = Cli::try_parse_from(["phong", "info", "--weighting", "max"]).expect("max");
        let Command::Info(i) = cli.command else {
            panic!("info expected")
        };
        assert_eq!(
            i.edges.weighting,
            Some(NormalWeighting::Max),
            "--weighting max"
        );
    }

    #[test]
    fn an_unknown_word_lists_the_possible_values() {
        let err = Cli::try_parse_from(["phong", "render", "--specular", "blinn"])
            .expect_err("not a word of the format");
        let text = err.to_string();
        assert!(
            text.contains("invalid value 'blinn' for '--specular <SPECULAR>'")
                && text.contains("[possible values: reflection, half-vector]"),
            "{text}"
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
        assert_eq!(r.frame.shading, Some(Shading::PhongSlerp), "shading");
        assert_eq!(
            r.frame.specular,
            Some(SpecularModel::HalfVector),
            "specular"
        );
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

/// A `--max-over K:P` threshold: at most `P` percent of the pixels may have a channel off
/// by more than `K`/255.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OverLimit {
    /// `K`, in 1/255.
    pub k: u32,
    /// `P`, in percent of the pixels.
    pub percent: f64,
}

fn parse_over(s: &str) -> Result<OverLimit, String> {
    let (k, p) = s
        .split_once(':')
        .ok_or_else(|| format!("expected K:PERCENT (e.g. 2:0.1), got {s:?}"))?;
    let k: u32 = k
        .trim()
        .parse()
        .ok()
        .filter(|k| *k <= 255)
        .ok_or_else(|| format!("K must be an integer from 0 to 255, got {k:?}"))?;
    let percent = parse_limit(p)?;
    if percent > 100.0 {
        return Err(format!("PERCENT must be at most 100, got {p}"));
    }
    Ok(OverLimit { k, percent })
}

fn parse_limit(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!("expected a finite number ≥ 0, got {s:?}")),
    }
}

/// What `phong diff` and `phong check` share: outputs and thresholds.
#[derive(Debug, Clone, Args)]
pub struct DiffOptions {
    /// Write a false-colour heat map of the largest channel difference, with a legend.
    #[arg(long, value_name = "FILE")]
    pub heatmap: Option<Destination>,
    /// In the heat map, colour only the pixels that differ; the others show the first
    /// image in dim grey.
    #[arg(long)]
    pub differing_only: bool,
    /// Top of the heat map's scale, in 1/255 [default: the largest difference, at least 1].
    #[arg(long, value_name = "K", value_parser = parse_scale)]
    pub scale: Option<f64>,
    /// Write the metrics (and the thresholds' verdicts) as JSON (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    pub json: Option<Destination>,
    /// Fail (exit 1) if the mean |d| over all pixels and channels exceeds X/255.
    #[arg(long, value_name = "X", value_parser = parse_limit)]
    pub max_mean: Option<f64>,
    /// Fail if the RMSE over all pixels and channels exceeds X/255.
    #[arg(long, value_name = "X", value_parser = parse_limit)]
    pub max_rmse: Option<f64>,
    /// Fail if any channel of any pixel is off by more than X/255.
    #[arg(long, value_name = "X", value_parser = parse_limit)]
    pub max_abs: Option<f64>,
    /// Fail if more than P percent of the pixels have a channel off by more than K/255
    /// (K:P, e.g. 2:0.1; repeatable).
    #[arg(long, value_name = "K:P", value_parser = parse_over)]
    pub max_over: Vec<OverLimit>,
    /// Fail if the mean CIE 1976 ΔE*ab exceeds X (2.3 is about a just-noticeable difference).
    #[arg(long, value_name = "X", value_parser = parse_limit)]
    pub max_delta_e: Option<f64>,
    /// Fail if the PSNR is below DB decibels (identical images have an infinite PSNR).
    #[arg(long, value_name = "DB", value_parser = parse_limit)]
    pub min_psnr: Option<f64>,
}

fn parse_scale(s: &str) -> Result<f64, String> {
    match parse_limit(s)? {
        v if v > 0.0 => Ok(v),
        _ => Err(format!("the scale must be above 0, got {s:?}")),
    }
}

/// `phong diff`.
#[derive(Debug, Clone, Args)]
pub struct DiffArgs {
    /// The first image (PNG; 8 or 16 bits, grey or colour; alpha is ignored).
    pub a: PathBuf,
    /// The second image, of the same size.
    pub b: PathBuf,
    /// The images hold sRGB-encoded values (decoded before ΔE*ab; |d| stays in stored
    /// units). Default: linear values, round(255·I), as `phong render` writes them.
    #[arg(long)]
    pub srgb: bool,
    /// No heat-map or JSON "wrote" lines.
    #[arg(long, short)]
    pub quiet: bool,
    /// Outputs and thresholds.
    #[command(flatten)]
    pub diff: DiffOptions,
}

/// `phong check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// The scene file (.json) or model (.obj) to render.
    pub input: PathBuf,
    /// The other renderer's image of it (PNG).
    pub theirs: PathBuf,
    /// Also write our render here.
    #[arg(long, value_name = "FILE")]
    pub ours: Option<Destination>,
    /// Frame options (as `phong render`; `--srgb` means both images are sRGB-encoded).
    #[command(flatten)]
    pub frame: FrameArgs,
    /// Outputs and thresholds.
    #[command(flatten)]
    pub diff: DiffOptions,
}

/// `phong profile`.
#[derive(Debug, Clone, Args)]
pub struct ProfileArgs {
    /// A scene file or a model; none: the low-polygon sphere of `phong compare`.
    pub input: Option<PathBuf>,
    /// Output PNG: the three images with the row marked, the plot below.
    #[arg(short, long, default_value = "profile.png", value_name = "FILE", help = OUTPUT_HELP)]
    pub output: Destination,
    /// The image row to follow (0 = top) [default: the middle row].
    #[arg(long, value_name = "Y")]
    pub row: Option<u32>,
    /// Also write the profiles as CSV: x, then the intensity and the kink flag of each
    /// shading.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<Destination>,
    /// Frame options (`--size` is the size of each panel, default 320x320).
    #[command(flatten)]
    pub frame: FrameArgs,
}
