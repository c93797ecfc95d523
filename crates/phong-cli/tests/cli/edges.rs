//! Hard edges from the command line (`--weighting`, `--crease`, `phong edges`) and
//! `--save-scene` writing every override of `render`: good and bad input, through the
//! real binary.
//!
//! The vertex counts of the built-in part are its geometry's, counted by hand: 242
//! vertices (two cap centres and five rings of 48), its profile corners at 90° (both
//! flange rims, the step) and 45° (both ends of the chamfer). Split above 30° every ring
//! vertex lies on two surfaces and is doubled (+240); above 50° only the three 90° rings
//! are (+144); at 90° or more nothing is.

use std::path::Path;

use phong_cli::{GAP, TextSize};
use phong_testkit::assert_contains;

use crate::common;
use common::{crate_file, fails_with, ok, png, s, scratch, text};

fn part() -> String {
    crate_file("scenes/part.obj")
}

/// A scene of the repository's `scenes/` folder.
fn repo_scene(name: &str) -> String {
    crate_file(&format!("../../scenes/{name}"))
}

/// What `phong info` with `args` prints.
fn info(args: &[&str]) -> String {
    let mut all = vec!["info"];
    all.extend_from_slice(args);
    text(&ok(&all).stdout)
}

/// Exit code 2 (a usage error) with every needle in the message, and no panic.
#[track_caller]
fn usage_error(args: &[&str], needles: &[&str]) {
    fails_with(args, 2, needles);
}

// --- --weighting and --crease ---------------------------------------------------------

#[test]
fn bad_weighting_and_crease_values_are_usage_errors() {
    for cmd in ["render", "compare", "info", "edges"] {
        usage_error(
            &[cmd, "--weighting", "cotan"],
            &["--weighting", "cotan", "uniform", "area", "angle", "max"],
        );
        usage_error(&[cmd, "--crease", "0"], &["--crease", "must be > 0, got 0"]);
        usage_error(
            &[cmd, "--crease", "181"],
            &["--crease", "must be at most 180, got 181"],
        );
        usage_error(
            &[cmd, "--crease", "sharp"],
            &["--crease", "expected an angle in degrees or none"],
        );
        usage_error(&[cmd, "--crease", "NaN"], &["--crease", "must be > 0"]);
    }
    usage_error(&["edges", "--crease", "none"], &["--crease"]);
}

#[test]
fn info_reports_the_vertices_the_split_added() {
    let p = part();
    let shown = info(&[&p]);
    assert_contains(
        &shown,
        "part: 242 vertices, 480 triangles, normals computed, weighting uniform\n",
        "no options",
    );
    assert!(
        !shown.contains("hard edges"),
        "no split without --crease: {shown}"
    );
    let shown = info(&[&p, "--crease", "30"]);
    assert_contains(
        &shown,
        "482 vertices, 480 triangles, normals computed, weighting uniform, hard edges above 30°: 240 vertices added",
        "--crease 30",
    );
    assert_contains(
        &shown,
        "hard edges: the crease split added 240 vertices",
        "--crease 30",
    );
    assert_contains(
        &info(&[&p, "--crease", "50", "--weighting", "angle"]),
        "386 vertices, 480 triangles, normals computed, weighting angle, hard edges above 50°: 144 vertices added",
        "--crease 50 --weighting angle",
    );
    assert_contains(
        &info(&[&p, "--crease", "90"]),
        "above 90°: 0 vertices added",
        "--crease 90",
    );
    assert_contains(
        &info(&[&p, "--crease", "none"]),
        "242 vertices",
        "--crease none",
    );
    for w in ["uniform", "area", "angle", "max"] {
        assert_contains(
            &info(&[&p, "--weighting", w]),
            &format!("normals computed, weighting {w}\n"),
            &format!("--weighting {w}"),
        );
    }
}

#[test]
fn scene_keys_are_reported_and_overridden() {
    let scene = repo_scene("part_hard_edges.json");
    assert_contains(
        &info(&[&scene]),
        "weighting angle, hard edges above 30°: 240 vertices added",
        "the scene's own keys",
    );
    assert_contains(
        &info(&[&scene, "--crease", "none", "--weighting", "max"]),
        "part: 242 vertices, 480 triangles, normals computed, weighting max\n",
        "--crease none and --weighting win",
    );
}

#[test]
fn crease_on_file_normals_switches_them_to_computed_with_a_note() {
    let dir = scratch("file-normals");
    let scene = dir.join("s.json");
    std::fs::write(
        &scene,
        format!(
            r#"{{"resolution": [32, 32],
  "camera": {{"eye": [0, 1, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 10}},
  "objects": [{{"mesh": {{"path": {:?}}}, "normals": "file"}}]}}"#,
            part()
        ),
    )
    .expect("scene");
    let shown = info(&[s(&scene), "--crease", "30"]);
    assert_contains(
        &shown,
        "482 vertices, 480 triangles, normals computed",
        "split",
    );
    assert_contains(
        &shown,
        "objects[0]: --crease 30: computed normals instead of the file's",
        "the note",
    );
}

#[test]
fn render_and_compare_apply_the_crease() {
    let dir = scratch("render");
    let (smooth, hard) = (dir.join("smooth.png"), dir.join("hard.png"));
    let p = part();
    for (out, crease) in [(&smooth, "none"), (&hard, "30")] {
        ok(&[
            "render",
            &p,
            "--size",
            "96x72",
            "--crease",
            crease,
            "-o",
            s(out),
        ]);
    }
    let (a, b) = (png(&smooth), png(&hard));
    let differ = a
        .pixels()
        .zip(b.pixels())
        .filter(|(x, y)| x.0.iter().zip(y.0).any(|(p, q)| p.abs_diff(q) > 8))
        .count();
    assert!(
        differ > 200,
        "hard edges change the shading of the rims: {differ} pixels"
    );
    let c = dir.join("c.png");
    ok(&[
        "compare",
        &p,
        "--size",
        "64x64",
        "--repeat",
        "1",
        "--crease",
        "30",
        "--weighting",
        "angle",
        "-o",
        s(&c),
    ]);
    assert!(png(&c).width() > 3 * 64, "three panels");
}

// --- phong edges ----------------------------------------------------------------------

/// The panel at `(col, row)` of a figure of `side`² panels with a heading (the layout of
/// `phong_cli::compose`).
fn panel(fig: &image::RgbImage, col: u32, row: u32, side: u32) -> Vec<[u8; 3]> {
    let label = 4 + TextSize::Title.height() + TextSize::Small.height() + 4;
    let head = TextSize::Heading.height() + GAP / 2;
    let x0 = GAP + col * (side + GAP);
    let y0 = GAP + head + row * (side + label + GAP);
    let mut out = Vec::new();
    for y in y0..y0 + side {
        for x in x0..x0 + side {
            out.push(fig.get_pixel(x, y).0);
        }
    }
    out
}

#[test]
fn edges_figure_changes_gouraud_and_phong_but_not_flat() {
    let dir = scratch("figure");
    let f = dir.join("edges.png");
    ok(&["edges", "--size", "96x96", "-o", s(&f)]);
    let fig = png(&f);
    let side = 96;
    let lit = |p: &[[u8; 3]]| p.iter().filter(|c| c.iter().any(|&v| v > 40)).count();
    for col in 0..3 {
        for row in 0..2 {
            let share = lit(&panel(&fig, col, row, side)) as f64 / f64::from(side * side);
            assert!(
                (0.2..0.8).contains(&share),
                "panel ({col}, {row}) shows the part: {share}"
            );
        }
    }
    assert_eq!(
        panel(&fig, 0, 0, side),
        panel(&fig, 0, 1, side),
        "flat shading uses face normals only: both rows are the same picture"
    );
    for (col, name) in [(1, "Gouraud"), (2, "Phong")] {
        let (top, bottom) = (panel(&fig, col, 0, side), panel(&fig, col, 1, side));
        let differ = top
            .iter()
            .zip(&bottom)
            .filter(|(a, b)| a.iter().zip(*b).any(|(p, q)| p.abs_diff(*q) > 8))
            .count();
        assert!(
            differ > 300,
            "{name}: split vs smooth differ in {differ} pixels"
        );
    }
    let canvas_w = GAP + 3 * (side + GAP);
    assert!(
        fig.width() >= canvas_w,
        "three columns: {} < {canvas_w}",
        fig.width()
    );
}

#[test]
fn edges_refuses_shading_and_takes_a_model() {
    fails_with(
        &["edges", "--shading", "flat", "-o", "never.png"],
        1,
        &["--shading does not apply to `phong edges`"],
    );
    assert!(!Path::new("never.png").exists(), "nothing written");
    let dir = scratch("figure-model");
    let f = dir.join("e.png");
    let out = ok(&[
        "edges",
        &part(),
        "--size",
        "48x48",
        "--crease",
        "50",
        "--weighting",
        "area",
        "-o",
        s(&f),
    ]);
    assert_contains(&text(&out.stderr), "wrote", "the figure is announced");
    assert!(png(&f).width() > 3 * 48, "three columns");
    // A missing model: the message names the file.
    fails_with(&["edges", "no/such.obj", "-o", s(&f)], 1, &["no/such.obj"]);
}

// --- --save-scene writes every override -------------------------------------------------

/// Renders `input` with `overrides` and `--save-scene`, renders the saved scene with no
/// options, and checks that both images are the same bit for bit; returns the saved text.
fn saved_renders_the_same(name: &str, input: Option<&str>, overrides: &[&str]) -> String {
    let dir = scratch(&format!("save-{name}"));
    let (a, b, saved) = (dir.join("a.png"), dir.join("b.png"), dir.join("s.json"));
    let mut args = vec!["render"];
    args.extend(input);
    args.extend_from_slice(overrides);
    args.extend_from_slice(&["-o", s(&a), "--save-scene", s(&saved)]);
    ok(&args);
    ok(&["render", s(&saved), "-o", s(&b)]);
    let (ia, ib) = (png(&a), png(&b));
    assert_eq!(ia.dimensions(), ib.dimensions(), "{name}: size");
    assert!(
        ia.as_raw() == ib.as_raw(),
        "{name}: the saved scene renders bit-identically"
    );
    std::fs::read_to_string(&saved).expect("saved scene")
}

#[test]
fn every_render_override_goes_into_the_saved_scene() {
    let p = part();
    let small = ["--size", "80x60"];
    let cases: [(&str, &[&str], &str); 8] = [
        (
            "shading",
            &["--shading", "gouraud"],
            "\"shading\": \"gouraud\"",
        ),
        ("flat", &["--shading", "flat"], "\"shading\": \"flat\""),
        (
            "specular",
            &["--specular", "half-vector", "--material", "chrome"],
            "\"specular\": \"half-vector\"",
        ),
        (
            "material",
            &["--material", "jade"],
            "\"material\": \"jade\"",
        ),
        (
            "size",
            &["--size", "72x40"],
            "\"resolution\": [\n    72,\n    40\n  ]",
        ),
        (
            "weighting",
            &["--weighting", "max"],
            "\"weighting\": \"max\"",
        ),
        ("crease", &["--crease", "30"], "\"crease_deg\": 30.0"),
        (
            "budget",
            &["--shading", "adaptive", "--budget", "1.5"],
            "\"adaptive_budget\": 1.5",
        ),
    ];
    for (name, options, expected) in cases {
        let mut all: Vec<&str> = Vec::new();
        if !options.contains(&"--size") {
            all.extend_from_slice(&small);
        }
        all.extend_from_slice(options);
        let saved = saved_renders_the_same(name, Some(&p), &all);
        assert_contains(&saved, expected, name);
    }
    // All of them at once, on a scene file whose own keys they replace.
    let saved = saved_renders_the_same(
        "all",
        Some(&p),
        &[
            "--size",
            "64x48",
            "--shading",
            "phong-slerp",
            "--specular",
            "half-vector",
            "--material",
            "polished gold",
            "--weighting",
            "angle",
            "--crease",
            "45.5",
        ],
    );
    for key in [
        "\"shading\": \"phong-slerp\"",
        "\"specular\": \"half-vector\"",
        "\"material\": \"polished gold\"",
        "\"weighting\": \"angle\"",
        "\"crease_deg\": 45.5",
    ] {
        assert_contains(&saved, key, "all");
    }
}

#[test]
fn the_builtin_scene_saves_its_overrides_too() {
    let saved = saved_renders_the_same(
        "builtin",
        None,
        &[
            "--size",
            "100x60",
            "--shading",
            "gouraud",
            "--specular",
            "half-vector",
            "--material",
            "jade",
            "--crease",
            "40",
        ],
    );
    assert_contains(&saved, "\"shading\": \"gouraud\"", "builtin");
    assert!(
        !saved.contains("\"material\": {"),
        "every object jade: {saved}"
    );
}

#[test]
fn crease_none_removes_a_scenes_crease_from_the_saved_scene() {
    let dir = scratch("save-none");
    let (a, saved) = (dir.join("a.png"), dir.join("s.json"));
    let scene = repo_scene("part_hard_edges.json");
    ok(&[
        "render",
        &scene,
        "--size",
        "40x30",
        "--crease",
        "none",
        "-o",
        s(&a),
        "--save-scene",
        s(&saved),
    ]);
    let saved = std::fs::read_to_string(&saved).expect("saved");
    assert!(!saved.contains("crease_deg"), "{saved}");
    assert_contains(&saved, "\"weighting\": \"angle\"", "the scene's own");
}

#[test]
fn options_the_format_cannot_hold_are_named() {
    let dir = scratch("save-unsaved");
    let (a, b, saved) = (dir.join("a.png"), dir.join("b.png"), dir.join("s.json"));
    let part = part();
    let out = ok(&[
        "render",
        &part,
        "--size",
        "40x30",
        "--supersample",
        "2",
        "--cull-backfaces",
        "--srgb",
        "-o",
        s(&a),
        "--save-scene",
        s(&saved),
    ]);
    assert_contains(
        &text(&out.stderr),
        "warning: --save-scene: the scene format has no key for --supersample 2, --cull-backfaces, --srgb;",
        "the warning",
    );
    assert!(saved.exists(), "the scene is still written");
    let out = ok(&[
        "render",
        &part,
        "--size",
        "40x30",
        "-o",
        s(&b),
        "--save-scene",
        s(&saved),
    ]);
    assert!(
        !text(&out.stderr).contains("no key for"),
        "no warning without them"
    );
}
