//! The real `phong` binary on good and bad input: messages, exit codes, images.

use phong_testkit::assert_contains;

use crate::common;
use common::{crate_file, fails_with, ok, phong, png, s, scratch, text};

/// A file of this crate's `tests/data`, as an argument.
fn data(rel: &str) -> String {
    crate_file(&format!("tests/data/{rel}"))
}

/// Runs `args`, expects exit code `code` and one `error:` line on stderr containing every
/// `needle`; no panic, no backtrace.
#[track_caller]
fn fails(args: &[&str], code: i32, needles: &[&str]) {
    let err = text(&fails_with(args, code, &[]).stderr);
    assert!(!err.contains("backtrace"), "{args:?} panicked: {err}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.starts_with("warning:")).collect();
    assert_eq!(lines.len(), 1, "one line for {args:?}, got: {err}");
    assert!(lines[0].starts_with("error: "), "{args:?}: {err}");
    for n in needles {
        assert!(lines[0].contains(n), "{args:?}: {n:?} missing from: {err}");
    }
}

/// A bad scene given to `render`: exit code 1, the message names the file and `needles`,
/// and no output file is created.
#[track_caller]
fn bad_scene(name: &str, needles: &[&str]) {
    let dir = scratch(&format!("bad-{name}"));
    let out = dir.join("out.png");
    let scene = data(&format!("bad/{name}"));
    let mut all = vec![name];
    all.extend_from_slice(needles);
    fails(&["render", &scene, "-o", s(&out)], 1, &all);
    assert!(!out.exists(), "{name}: nothing may be written");
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        0,
        "{name}: no temporary left"
    );
}

/// Share of pixels brighter than `level` in any channel.
fn lit_share(img: &image::RgbImage, level: u8) -> f64 {
    let lit = img
        .pixels()
        .filter(|p| p.0.iter().any(|&c| c > level))
        .count();
    lit as f64 / (img.width() * img.height()) as f64
}

// --- bad input -----------------------------------------------------------------------

#[test]
fn missing_scene_file() {
    fails(
        &["render", "no/such/scene.json", "-o", "never.png"],
        1,
        &["no/such/scene.json", "no such file"],
    );
}

#[test]
fn unknown_key_suggests_the_right_one() {
    bad_scene(
        "unknown_key.json",
        &[
            "key 'objects[0].trasform'",
            "unknown key",
            "did you mean 'transform'",
        ],
    );
}

#[test]
fn wrong_type_names_key_and_value() {
    bad_scene(
        "wrong_type.json",
        &["key 'objects[0].transform.scale': expected a finite number, got the string \"0.5\""],
    );
}

#[test]
fn duplicate_key() {
    bad_scene(
        "duplicate_key.json",
        &["key 'camera.fovy_deg': appears twice"],
    );
}

#[test]
fn nan_in_the_scene() {
    bad_scene(
        "nan.json",
        &[
            "invalid JSON at line",
            "NaN and Infinity are not JSON numbers",
        ],
    );
}

#[test]
fn truncated_and_non_object_json() {
    bad_scene("truncated.json", &["invalid JSON at line"]);
    bad_scene("not_an_object.json", &["expected an object, got an array"]);
}

#[test]
fn unknown_material_suggests_close_names() {
    bad_scene(
        "unknown_material.json",
        &[
            "key 'objects[0].material'",
            "\"jdae\"",
            "did you mean \"jade\"",
        ],
    );
    fails(
        &["render", "--material", "polished brnze", "-o", "never.png"],
        1,
        &["--material", "\"polished bronze\""],
    );
}

#[test]
fn zero_and_absurd_resolutions() {
    bad_scene(
        "zero_resolution.json",
        &["key 'resolution[0]': must be ≥ 1, got 0"],
    );
    bad_scene("absurd_resolution.json", &["key 'resolution'", "100000"]);
    // Clap refuses a zero size.
    fails_with(&["render", "--size", "0x480"], 2, &["at least 1 pixel"]);
    fails(
        &[
            "render",
            "--size",
            "16000x16000",
            "--supersample",
            "4",
            "-o",
            "never.png",
        ],
        1,
        &["too large"],
    );
}

#[test]
fn frame_over_the_renderer_pixel_limit_is_refused_before_rendering() {
    // 16384² at 1 sample is within the renderer's side limit but over its pixel
    // limit (2²⁶): refused by the pixel check, before the memory budget is asked.
    fails(
        &["render", "--size", "16384x16384", "-o", "never.png"],
        1,
        &["16384x16384", "too large"],
    );
}

#[test]
fn memory_budget_refuses_a_frame_within_the_pixel_limit() {
    // The largest frame the pixel check lets through, 8192² (= 2²⁶ pixels) at one
    // sample, needs 8192²·(32 + 8) B = 2.5 GiB. The CLI checks it against the
    // memory the system reports as available (`memory_budget`), so on a machine
    // with more than that free the binary cannot be driven onto this path;
    // the check it calls is exercised here with explicit budgets instead.
    use phong_cli::{FrameSize, SizeError};
    let size = FrameSize {
        width: 8192,
        height: 8192,
    };
    let needed = size.bytes_needed(1);
    assert_eq!(needed, (8192 * 8192) * 40, "the documented estimate");
    let refused = size.check_memory(1, 2 << 30);
    assert_eq!(
        refused,
        Err(SizeError::TooBig {
            needed,
            budget: 2 << 30
        }),
        "over a 2 GiB budget"
    );
    let message = refused.map_err(|e| e.to_string()).unwrap_err();
    assert!(
        message.contains("would need about 2.5 GiB") && message.contains("only 2.0 GiB"),
        "{message}"
    );
    assert_eq!(
        size.check_memory(1, 3 << 30),
        Ok(()),
        "within a 3 GiB budget"
    );
    // Supersampling multiplies the samples, not the output pixels.
    let small = FrameSize {
        width: 4096,
        height: 4096,
    };
    assert_eq!(
        small.bytes_needed(2),
        4096 * 4096 * (4 * 32 + 8),
        "2× supersampling"
    );
    assert!(phong_cli::memory_budget() > 0, "a budget is always found");
}

#[test]
fn figures_that_would_not_fit_in_memory_are_refused_before_rendering() {
    fails(
        &["materials", "--size", "8192x8192", "-o", "never.png"],
        1,
        &["29 panels of 8192x8192", "smaller --size"],
    );
    fails(
        &["compare", "--size", "8000x8000", "-o", "never.png"],
        1,
        &["3 panels"],
    );
}

#[test]
fn missing_and_broken_obj() {
    bad_scene(
        "missing_obj.json",
        &["key 'objects[0].mesh.path'", "\"nope.obj\" not found"],
    );
    bad_scene(
        "broken_obj.json",
        &["key 'objects[0].mesh.path'", "broken.obj:3"],
    );
    let obj = data("bad/broken.obj");
    fails(&["render", &obj, "-o", "never.png"], 1, &["broken.obj:3"]);
    fails(
        &["render", "no_such_model.obj", "-o", "never.png"],
        1,
        &["no_such_model.obj", "not found"],
    );
}

#[test]
fn missing_and_broken_mtl() {
    bad_scene(
        "missing_mtl.json",
        &["key 'objects[0].material.mtl'", "\"nope.mtl\" not found"],
    );
    bad_scene(
        "broken_mtl.json",
        &["key 'objects[0].material.mtl'", "broken.mtl:2"],
    );
    bad_scene(
        "mtl_name.json",
        &[
            "key 'objects[0].material.name'",
            "no material \"green\"",
            "\"red\", \"blue\"",
        ],
    );
}

#[test]
fn other_scene_errors() {
    bad_scene(
        "scale_zero.json",
        &["key 'objects[0].transform.scale': must be > 0"],
    );
    bad_scene("light_type.json", &["key 'lights[0].type'", "\"spot\""]);
    bad_scene(
        "missing_camera_key.json",
        &["key 'camera.far': required key is missing"],
    );
    bad_scene(
        "uv_sphere_params.json",
        &["key 'objects[0].mesh.segments': required key is missing"],
    );
}

#[test]
fn unwritable_outputs() {
    let dir = scratch("unwritable");
    let scene = data("ok/sphere.json");
    let missing = dir.join("no/such/folder/out.png");
    fails(
        &["render", &scene, "-o", s(&missing)],
        1,
        &["out.png", "does not exist"],
    );
    fails(&["render", &scene, "-o", s(&dir)], 1, &["is a directory"]);
    let a = dir.join("a.png");
    fails(
        &["render", &scene, "-o", s(&a), "--stats-json", s(&missing)],
        1,
        &["does not exist"],
    );
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        0,
        "nothing written when any output is bad"
    );
}

#[test]
fn study_refuses_a_file_as_its_folder() {
    let f = data("ok/sphere.json");
    fails(
        &["study", "--quick", "--out", &f],
        1,
        &["sphere.json", "not a folder"],
    );
}

#[test]
fn usage_errors_exit_with_2() {
    for args in [
        &["render", "--shading", "smooth"][..],
        &["frobnicate"],
        &["render", "--repeat", "0"],
    ] {
        fails_with(args, 2, &[]);
    }
}

// --- good input ----------------------------------------------------------------------

#[test]
fn help_has_an_example_for_every_command_and_version_works() {
    for cmd in [
        "render",
        "compare",
        "materials",
        "shininess",
        "info",
        "study",
    ] {
        let out = ok(&[cmd, "--help"]);
        assert_contains(
            &text(&out.stdout),
            &format!("Examples:\n  phong {cmd}"),
            &format!("{cmd} --help has an example"),
        );
    }
    let out = phong(&["--version"]);
    assert_eq!(
        text(&out.stdout).trim(),
        format!("phong {}", env!("CARGO_PKG_VERSION")),
        "--version"
    );
}

#[test]
fn builtin_scene_renders_a_lit_picture() {
    let dir = scratch("builtin");
    let out = dir.join("render.png");
    ok(&["render", "-o", s(&out)]);
    let img = png(&out);
    assert_eq!(
        img.dimensions(),
        (800, 480),
        "the built-in scene's resolution"
    );
    let share = lit_share(&img, 60);
    assert!(
        (0.10..0.8).contains(&share),
        "objects cover a fair part of the frame: {share}"
    );
}

#[test]
fn scene_with_obj_and_its_own_materials() {
    let dir = scratch("sphere");
    let out = dir.join("s.png");
    let r = ok(&["render", &data("ok/sphere.json"), "-o", s(&out)]);
    assert_contains(
        &text(&r.stderr),
        "missing",
        "the unknown usemtl is reported",
    );
    let img = png(&out);
    assert_eq!(img.dimensions(), (96, 64), "scene resolution");
    assert!(lit_share(&img, 30) > 0.1, "something is lit");
}

#[test]
fn model_is_framed_automatically() {
    let dir = scratch("model");
    let out = dir.join("bunny.png");
    let bunny = crate_file("scenes/bunny.obj");
    ok(&["render", &bunny, "-o", s(&out), "--size", "200x150"]);
    let img = png(&out);
    assert_eq!(img.dimensions(), (200, 150), "--size");
    let share = lit_share(&img, 30);
    assert!(
        (0.15..0.7).contains(&share),
        "the bunny fills the frame but is not cut: {share}"
    );
    // The border rows and columns are background: the whole bounding sphere is in view.
    for x in 0..200 {
        assert_eq!(img.get_pixel(x, 0).0, [0, 0, 0], "top row is background");
        assert_eq!(
            img.get_pixel(x, 149).0,
            [0, 0, 0],
            "bottom row is background"
        );
    }
}

#[test]
fn stats_json_has_exactly_the_documented_shape() {
    let dir = scratch("stats");
    let out = dir.join("s.png");
    let json = dir.join("t.json");
    let r = ok(&[
        "render",
        &data("ok/sphere.json"),
        "-o",
        s(&out),
        "--repeat",
        "3",
        "--stats",
        "--stats-json",
        s(&json),
    ]);
    assert_contains(&text(&r.stdout), "median of 3 runs", "--stats");
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).expect("stats file")).expect("JSON");
    let obj = v.as_object().expect("object");
    let mut keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        ["pixels_shaded", "techniques", "times_ms", "triangles"],
        "top-level keys"
    );
    // The scene is Phong: every pixel counts as Phong.
    assert_eq!(
        v["techniques"]["phong"]["pixels"], v["pixels_shaded"],
        "per technique"
    );
    assert_eq!(v["techniques"]["gouraud"]["pixels"], 0, "no Gouraud pixel");
    let times = v["times_ms"].as_object().expect("times");
    let mut tk: Vec<&str> = times.keys().map(String::as_str).collect();
    tk.sort_unstable();
    assert_eq!(tk, ["encode", "load", "raster", "setup"], "stage keys");
    assert!(
        times.values().all(|t| t.as_f64().is_some_and(|x| x >= 0.0)),
        "times are numbers ≥ 0"
    );
    // icosphere level 2 (320) + the cube (12 triangles).
    assert_eq!(v["triangles"], 332, "triangles");
    assert!(
        v["pixels_shaded"]
            .as_u64()
            .is_some_and(|p| p > 0 && p <= 96 * 64 * 2),
        "pixels shaded"
    );
}

#[test]
fn saved_scene_renders_the_same_image() {
    let dir = scratch("save");
    let (a, b, saved) = (dir.join("a.png"), dir.join("b.png"), dir.join("scene.json"));
    let bunny = crate_file("scenes/bunny.obj");
    ok(&[
        "render",
        &bunny,
        "--size",
        "120x90",
        "-o",
        s(&a),
        "--save-scene",
        s(&saved),
    ]);
    ok(&["render", s(&saved), "-o", s(&b)]);
    assert_eq!(
        png(&a),
        png(&b),
        "the saved scene is the scene that was rendered"
    );
}

#[test]
fn figures_have_their_panels() {
    let dir = scratch("figures");
    let c = dir.join("compare.png");
    ok(&["compare", "-o", s(&c), "--repeat", "1"]);
    let img = png(&c);
    assert!(
        img.width() > 3 * 320 && img.height() > 320,
        "three 320² panels: {:?}",
        img.dimensions()
    );
    let m = dir.join("materials.png");
    ok(&["materials", "-o", s(&m), "--size", "64x64"]);
    assert!(png(&m).width() > 6 * 64, "six columns");
    let sh = dir.join("shininess.png");
    ok(&[
        "shininess",
        "-o",
        s(&sh),
        "--exponents",
        "5,10,500",
        "--size",
        "80x80",
    ]);
    assert!(png(&sh).width() > 3 * 80, "three panels");
}

#[test]
fn info_reports_counts_materials_and_warnings() {
    let shown = text(&ok(&["info", &data("ok/sphere.json")]).stdout);
    for (needle, what) in [
        (
            "objects[0] icosphere 2: 162 vertices, 320 triangles",
            "the icosphere",
        ),
        ("objects[1] cube: 8 vertices, 12 triangles", "the cube"),
        ("\"red\"", "the cube's MTL materials are listed"),
        ("missing", "the unknown usemtl is a warning"),
    ] {
        assert_contains(&shown, needle, what);
    }
    let bunny = crate_file("scenes/bunny.obj");
    let shown = text(&ok(&["info", &bunny]).stdout);
    assert_contains(&shown, "1839 vertices, 3674 triangles", "the bunny");
}

/// `--shading adaptive --budget`, `--show-choice` and the per-technique
/// counts of `--stats-json`; `--budget` and `--show-choice` are refused
/// without adaptive shading.
#[test]
fn adaptive_shading_budget_and_show_choice() {
    let dir = scratch("adaptive");
    let path = |name: &str| dir.join(name).to_string_lossy().into_owned();
    let scene = path("s.json");
    std::fs::write(
        &scene,
        r#"{"resolution": [96, 96],
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 45, "near": 0.1, "far": 10},
 "ambient": [0.2, 0.2, 0.2],
 "lights": [{"type": "point", "position": [3, 3, 4], "intensity": [1, 1, 1]}],
 "shading": "adaptive", "adaptive_budget": 1,
 "objects": [{"mesh": {"generator": "icosphere", "level": 3},
   "material": {"ka": [0.2, 0.2, 0.2], "kd": [0.6, 0.45, 0.3], "ks": [0.4, 0.4, 0.4], "shininess": 500}}]}"#,
    )
    .expect("write scene");
    let (json, png, choice) = (path("stats.json"), path("a.png"), path("c.png"));
    ok(&["render", &scene, "-q", "-o", &png, "--stats-json", &json]);
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).expect("stats file")).expect("JSON");
    let t = &v["techniques"];
    let pixels = ["flat", "gouraud", "phong"].map(|k| t[k]["pixels"].as_u64().expect("a count"));
    assert_eq!(
        pixels.iter().sum::<u64>(),
        v["pixels_shaded"].as_u64().expect("a count")
    );
    assert!(
        pixels[1] > 0 && pixels[2] > 0,
        "Gouraud and Phong both used: {t}"
    );
    // --show-choice: green (Gouraud) and red (Phong) triangles appear.
    ok(&[
        "render",
        &scene,
        "-q",
        "--show-choice",
        "--budget",
        "1",
        "-o",
        &choice,
    ]);
    let img = image::open(&choice).expect("a PNG").to_rgb8();
    let mut seen = [0usize; 4];
    for p in img.pixels() {
        let [r, g, b] = p.0;
        let k = if g > r.saturating_add(40) && g > b.saturating_add(40) {
            1
        } else if r > g.saturating_add(40) && r > b.saturating_add(40) {
            2
        } else if b > r.saturating_add(40) && b > g.saturating_add(40) {
            0
        } else {
            3
        };
        seen[k] += 1;
    }
    assert!(
        seen[1] > 100 && seen[2] > 10,
        "green and red triangles: {seen:?}"
    );
    // Refused without adaptive shading, or out of range.
    for (args, needle) in [
        (&["--shading", "phong", "--budget", "1"][..], "--budget"),
        (
            &["--shading", "gouraud", "--show-choice"][..],
            "--show-choice",
        ),
        (&["--budget", "300"][..], "[0, 255]"),
    ] {
        let mut a = vec!["render", scene.as_str(), "-q"];
        a.extend(args);
        a.extend(["-o", png.as_str()]);
        let r = phong(&a);
        assert!(!r.status.success(), "{args:?} must be refused");
        let e = text(&r.stderr);
        assert!(e.contains(needle), "{args:?}: {e}");
    }
}
