//! `phong diff`, `phong check` and `phong profile` on good and bad input: metrics,
//! thresholds and exit codes (0 within, 1 exceeded, 2 trouble), heat maps, profiles.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::common;
use common::{crate_file, fails_with, ok, png, s, scratch, text};
use phong_testkit::assert_contains;

/// A 10×10 grey picture, and the same with pixel (3, 4) 3/255 brighter in red.
fn pair(dir: &Path) -> (PathBuf, PathBuf) {
    let a = image::RgbImage::from_fn(10, 10, |x, y| image::Rgb([(10 * x + y) as u8, 50, 60]));
    let mut b = a.clone();
    b.get_pixel_mut(3, 4).0[0] += 3;
    let (pa, pb) = (dir.join("a.png"), dir.join("b.png"));
    a.save(&pa).expect("a.png");
    b.save(&pb).expect("b.png");
    (pa, pb)
}

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}: {}", text(&out.stdout)))
}

#[test]
fn one_pixel_off_gives_exact_metrics_in_json() {
    let dir = scratch("json");
    let (a, b) = pair(&dir);
    let out = ok(&["diff", s(&a), s(&b), "--json", "-", "--max-over", "2:1"]);
    let j = json(&out);
    // 3/255 in one channel of one pixel out of 100: mean over 300 values = 0.01/255.
    assert_eq!(j["mean_abs"]["all"], 0.01, "{j}");
    assert_eq!(j["mean_abs"]["r"], 0.03, "{j}");
    assert_eq!(j["mean_abs"]["g"], 0.0, "{j}");
    assert_eq!(j["max_abs"]["all"], 3.0, "{j}");
    assert_eq!(j["pixels"], 100, "{j}");
    let over = j["over"].as_array().expect("over");
    let k2 = over.iter().find(|o| o["k"] == 2).expect("k = 2");
    assert_eq!(k2["pixels"], 1, "{j}");
    assert_eq!(k2["percent"], 1.0, "{j}");
    // RMSE = √(9/300)/255 ⇒ PSNR = 20·log10(255/√0.03) = 20·(2.406540 + 0.761439)
    // = 63.3596 dB.
    let psnr = j["psnr_db"].as_f64().expect("psnr");
    assert!((psnr - 63.3596).abs() < 1e-3, "{psnr}");
    assert_eq!(j["pass"], true, "1 % ≤ 1 %");
    // The report goes to standard error when the JSON takes standard output.
    assert_contains(
        &text(&out.stderr),
        "pixels off by > 2/255: 1 (1.000 %)",
        "the report",
    );
}

#[test]
fn thresholds_exceeded_exit_1_with_the_reason() {
    let dir = scratch("thresholds");
    let (a, b) = pair(&dir);
    let args = [
        "diff",
        s(&a),
        s(&b),
        "--max-over",
        "2:0.5",
        "--max-mean",
        "0.5",
    ];
    let out = fails_with(&args, 1, &[]);
    assert_eq!(
        text(&out.stderr),
        "thresholds exceeded: pixels off by > 2/255 1.0000 % > 0.5 %\n"
    );
    let report = text(&out.stdout);
    assert_contains(&report, "ok: mean |d| 0.0100/255 <= 0.5/255", "report");
    assert_contains(&report, "FAIL: pixels off by > 2/255", "report");
    let args = ["diff", s(&a), s(&b), "--max-abs", "2", "--min-psnr", "70"];
    let out = fails_with(&args, 1, &[]);
    assert_eq!(
        text(&out.stderr),
        "thresholds exceeded: max |d| 3.0000/255 > 2/255; PSNR 63.36 dB < 70 dB\n"
    );
    // Identical images pass the strictest thresholds.
    ok(&["diff", s(&a), s(&a), "--max-abs", "0", "--min-psnr", "200"]);
}

#[test]
fn trouble_exits_2_with_one_clear_line() {
    let dir = scratch("trouble");
    let (a, _) = pair(&dir);
    let small = dir.join("small.png");
    image::RgbImage::new(4, 3).save(&small).expect("small");
    let not_png = dir.join("notes.png");
    std::fs::write(&not_png, "hello").expect("text");
    let missing = dir.join("missing.png");
    for (args, message) in [
        (
            vec!["diff", s(&a), s(&missing)],
            format!(
                "error: {}: cannot read the image: no such file or directory\n",
                s(&missing)
            ),
        ),
        (
            vec!["diff", s(&a), s(&small)],
            format!(
                "error: {} is 10x10 but {} is 4x3: images of different sizes cannot be compared\n",
                s(&a),
                s(&small)
            ),
        ),
    ] {
        let out = fails_with(&args, 2, &[]);
        assert_eq!(text(&out.stderr), message, "{args:?}");
    }
    let err = text(&fails_with(&["diff", s(&a), s(&not_png)], 2, &[]).stderr);
    assert!(
        err.starts_with(&format!(
            "error: {}: not a PNG image this program reads: ",
            s(&not_png)
        )),
        "not a PNG: {err}"
    );
    for bad in [
        &["--max-over", "2"][..],
        &["--max-over", "300:1"],
        &["--max-mean=-1"],
        &["--max-over", "2:101"],
        &["--scale", "0"],
    ] {
        let mut args = vec!["diff", s(&a), s(&a)];
        args.extend_from_slice(bad);
        let err = text(&fails_with(&args, 2, &[]).stderr);
        assert!(
            err.starts_with("error: invalid value"),
            "{bad:?} is a usage error: {err}"
        );
    }
}

/// `-q` silences the "wrote" line of the heat map; without it the line names the file.
#[test]
fn quiet_silences_the_heat_map_message() {
    let dir = scratch("quiet");
    let (a, b) = pair(&dir);
    let h = dir.join("h.png");
    let loud = ok(&["diff", s(&a), s(&b), "--heatmap", s(&h)]);
    assert_contains(
        &text(&loud.stderr),
        &format!("wrote {}", s(&h)),
        "the heat map is announced",
    );
    let quiet = ok(&["diff", s(&a), s(&b), "--heatmap", s(&h), "-q"]);
    assert!(
        quiet.stderr.is_empty(),
        "-q: nothing on standard error: {}",
        text(&quiet.stderr)
    );
}

#[test]
fn heat_map_colours_the_differing_pixel() {
    let dir = scratch("heatmap");
    let (a, b) = pair(&dir);
    let h = dir.join("h.png");
    ok(&["diff", s(&a), s(&b), "--heatmap", s(&h), "-q"]);
    let img = png(&h);
    // The image at (12, 12) (the figure's gap), the legend below; at least 360 wide.
    assert_eq!(img.width(), 360 + 24, "width");
    assert!(
        img.height() > 10 + 24 + 30,
        "legend below: {}",
        img.height()
    );
    // The scale's top is the largest difference: that pixel is inferno's top colour.
    assert_eq!(
        img.get_pixel(12 + 3, 12 + 4).0,
        [252, 255, 164],
        "the differing pixel"
    );
    assert_eq!(
        img.get_pixel(12, 12).0,
        [0, 0, 4],
        "an identical pixel: the bottom colour"
    );
    let h2 = dir.join("h2.png");
    ok(&[
        "diff",
        s(&a),
        s(&b),
        "--heatmap",
        s(&h2),
        "-q",
        "--differing-only",
        "--scale",
        "6",
    ]);
    let img = png(&h2);
    // 3 of 6: the middle of the scale (inferno at 0.5).
    assert_eq!(
        img.get_pixel(12 + 3, 12 + 4).0,
        [188, 55, 84],
        "half-way colour"
    );
    // Pixel (9, 9) of a is (99, 50, 60): luminance 0.2126·99/255 + 0.7152·50/255 +
    // 0.0722·60/255 = 0.2389, drawn at 35 %: round(0.2389·0.35·255) = 21.
    assert_eq!(
        img.get_pixel(12 + 9, 12 + 9).0,
        [21, 21, 21],
        "the first image, dim"
    );
}

#[test]
fn check_renders_and_compares() {
    let dir = scratch("check");
    let ours = dir.join("ours.png");
    let scene = crate_file("scenes/compare.json");
    ok(&["render", &scene, "-o", s(&ours), "-q"]);
    let out = ok(&["check", &scene, s(&ours), "--max-abs", "0"]);
    assert_contains(
        &text(&out.stdout),
        "PSNR infinite (identical)",
        "the same renderer",
    );
    // Gouraud against our Phong render: the highlight differs.
    let args = [
        "check",
        &scene,
        s(&ours),
        "--shading",
        "gouraud",
        "--max-abs",
        "10",
    ];
    let err = text(&fails_with(&args, 1, &[]).stderr);
    assert!(err.starts_with("thresholds exceeded: max |d| "), "{err}");
    let small = dir.join("small.png");
    image::RgbImage::new(4, 3).save(&small).expect("small");
    // The sizes differ.
    fails_with(&["check", &scene, s(&small)], 2, &["is 320x320 but"]);
}

#[test]
fn profile_finds_steps_for_flat_and_kinks_for_gouraud() {
    let dir = scratch("profile");
    let (figure, csv) = (dir.join("p.png"), dir.join("p.csv"));
    ok(&["profile", "-o", s(&figure), "--csv", s(&csv), "-q"]);
    let table = std::fs::read_to_string(&csv).expect("csv");
    let rows: Vec<Vec<&str>> = table
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 320, "one row per pixel");
    let count = |col: usize, kind: &str| rows.iter().filter(|r| r[col] == kind).count();
    // Columns: x, flat, flat_break, gouraud, gouraud_break, phong, phong_break.
    assert!(
        count(2, "step") >= 3,
        "flat facets meet in steps: {}",
        count(2, "step")
    );
    assert_eq!(count(2, "kink"), 0, "flat is constant on each facet");
    assert!(
        count(4, "kink") >= 3,
        "Gouraud's ramps meet in kinks: {}",
        count(4, "kink")
    );
    assert_eq!(count(4, "step"), 0, "Gouraud is continuous");
    assert_eq!(count(6, "step"), 0, "Phong is continuous");
    // The object covers the middle of the row; the background has no value.
    assert_eq!(rows[0][1], "", "background");
    assert!(rows[160][5].parse::<f64>().is_ok_and(|v| v > 0.0), "object");
    // The figure is no blank: the three curve colours are drawn.
    let img = png(&figure);
    for colour in [[230, 159, 0], [86, 180, 233], [0, 158, 115]] {
        let n = img.pixels().filter(|p| p.0 == colour).count();
        assert!(n > 300, "{colour:?} drawn {n} times");
    }
}

#[test]
fn profile_refuses_a_row_outside_the_image() {
    let dir = scratch("profile-row");
    let p = dir.join("p.png");
    let out = fails_with(&["profile", "-o", s(&p), "--row", "320"], 1, &[]);
    assert_eq!(
        text(&out.stderr),
        "error: --row 320: the image has rows 0 to 319 (320x320)\n"
    );
    fails_with(
        &["profile", "-o", s(&p), "--shading", "flat"],
        1,
        &["--shading does not apply to `phong profile`"],
    );
}
