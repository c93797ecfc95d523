//! `phong diff`: two images compared pixel by pixel, with a heat map and thresholds.
//!
//! The metrics are `phong_metrics::Difference`'s (one implementation for this command,
//! the study and the reference comparison); every value is reported in 1/255 (one 8-bit
//! step) of the stored values.

use std::fmt;

use phong_metrics::{DiffAccumulator, Difference, srgb_decode};

use super::*;
use crate::cli::{DiffArgs, DiffOptions};
use crate::label::{DETAIL_COLOR, FIGURE_BACKGROUND, GAP, TITLE_COLOR, TextSize};

/// The error of `phong diff` and `phong check` when a threshold is exceeded: the command
/// exits with status 1 (any other error: 2).
#[derive(Debug)]
pub struct ThresholdsExceeded {
    /// One line per threshold exceeded, e.g. `mean |d| 0.61/255 > 0.5/255`.
    pub failures: Vec<String>,
}

impl fmt::Display for ThresholdsExceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "thresholds exceeded: {}", self.failures.join("; "))
    }
}

impl std::error::Error for ThresholdsExceeded {}

/// An image as stored: RGB channels of `depth` (255 or 65535) levels.
#[derive(Clone, Debug)]
pub(super) struct StoredImage {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) depth: u16,
    pub(super) pixels: Vec<[u16; 3]>,
}

impl StoredImage {
    /// From 8-bit RGBA bytes (alpha dropped).
    pub(super) fn from_rgba8(width: u32, height: u32, rgba: &[u8]) -> StoredImage {
        StoredImage {
            width,
            height,
            depth: 255,
            pixels: rgba
                .chunks_exact(4)
                .map(|p| [p[0], p[1], p[2]].map(u16::from))
                .collect(),
        }
    }

    fn value(&self, i: usize) -> [f64; 3] {
        let d = f64::from(self.depth);
        self.pixels[i].map(|v| f64::from(v) / d)
    }
}

/// Reads a PNG (8 or 16 bits, grey or colour, alpha ignored).
pub(super) fn read_image(path: &Path) -> Result<StoredImage> {
    let bytes = std::fs::read(path).map_err(|e| {
        anyhow!(
            "{}: cannot read the image: {}",
            path.display(),
            phong_output::describe_io(&e)
        )
    })?;
    let img =
        image::load_from_memory_with_format(&bytes, image::ImageFormat::Png).map_err(|e| {
            anyhow!(
                "{}: not a PNG image this program reads: {e}",
                path.display()
            )
        })?;
    let (width, height) = (img.width(), img.height());
    let sixteen = matches!(
        img.color(),
        image::ColorType::L16
            | image::ColorType::La16
            | image::ColorType::Rgb16
            | image::ColorType::Rgba16
    );
    Ok(if sixteen {
        let rgb = img.to_rgb16();
        StoredImage {
            width,
            height,
            depth: 65535,
            pixels: rgb.pixels().map(|p| p.0).collect(),
        }
    } else {
        let rgb = img.to_rgb8();
        StoredImage {
            width,
            height,
            depth: 255,
            pixels: rgb.pixels().map(|p| p.0.map(u16::from)).collect(),
        }
    })
}

/// `phong diff`.
pub(super) fn diff(a: &DiffArgs) -> Result<()> {
    check_outputs(&a.diff)?;
    let ia = read_image(&a.a)?;
    let ib = read_image(&a.b)?;
    compare_images(
        (&a.a.display().to_string(), &ia),
        (&a.b.display().to_string(), &ib),
        &a.diff,
        a.srgb,
        a.quiet,
    )
}

/// Refuses unwritable outputs before any work.
pub(super) fn check_outputs(o: &DiffOptions) -> Result<()> {
    let mut outs = Vec::new();
    if let Some(h) = &o.heatmap {
        h.check_writable()?;
        outs.push(("--heatmap", h));
    }
    if let Some(j) = &o.json {
        j.check_writable()?;
        outs.push(("--json", j));
    }
    check_one_stdout(&outs)?;
    Ok(())
}

/// Compares two images, prints the report, writes the heat map and JSON, and checks the
/// thresholds.
pub(super) fn compare_images(
    (name_a, a): (&str, &StoredImage),
    (name_b, b): (&str, &StoredImage),
    o: &DiffOptions,
    srgb: bool,
    quiet: bool,
) -> Result<()> {
    if (a.width, a.height) != (b.width, b.height) {
        bail!(
            "{name_a} is {}x{} but {name_b} is {}x{}: images of different sizes cannot be compared",
            a.width,
            a.height,
            b.width,
            b.height
        );
    }
    let d = measure(a, b, srgb);
    let mut ks: Vec<u32> = vec![0, 1, 2];
    ks.extend(o.max_over.iter().map(|l| l.k));
    ks.sort_unstable();
    ks.dedup();
    let verdicts = thresholds(&d, o);
    let r = Report {
        name_a,
        name_b,
        a,
        d: &d,
        ks: &ks,
        verdicts: &verdicts,
    };
    let report = text_report(&r);
    let to_stdout = matches!(o.json, Some(Destination::Stdout));
    if to_stdout {
        eprint!("{report}");
    } else {
        print_out(&report)?;
    }
    if let Some(h) = &o.heatmap {
        write_figure(&heatmap(a, b, o), h, quiet || to_stdout)?;
    }
    if let Some(j) = &o.json {
        let json = json_report(&r);
        j.write(format!("{json}\n").as_bytes())?;
        say(quiet || to_stdout, &format!("wrote {j}"));
    }
    let failures: Vec<String> = verdicts
        .into_iter()
        .filter(|v| !v.pass)
        .map(|v| v.text)
        .collect();
    if failures.is_empty() {
        Ok(())
    } else {
        Err(ThresholdsExceeded { failures }.into())
    }
}

/// The metrics of two images of one size. With `srgb`, ΔE\*ab sees decoded values
/// (the other metrics stay in stored units either way).
pub(super) fn measure(a: &StoredImage, b: &StoredImage, srgb: bool) -> Difference {
    let mut acc = DiffAccumulator::new();
    let mut lab = DiffAccumulator::new();
    for i in 0..a.pixels.len() {
        let (va, vb) = (a.value(i), b.value(i));
        acc.add(va, vb);
        if srgb {
            lab.add(va.map(srgb_decode), vb.map(srgb_decode));
        }
    }
    let mut d = acc.finish();
    if srgb {
        d.delta_e = lab.finish().delta_e;
    }
    d
}

/// One threshold's verdict.
#[derive(Clone, Debug)]
struct Verdict {
    name: String,
    limit: f64,
    value: Option<f64>,
    pass: bool,
    text: String,
}

fn thresholds(d: &Difference, o: &DiffOptions) -> Vec<Verdict> {
    let mut v = Vec::new();
    let mut upper = |name: &str, shown: &str, unit: &str, value: f64, limit: Option<f64>| {
        if let Some(limit) = limit {
            let pass = value <= limit;
            v.push(Verdict {
                name: name.to_owned(),
                limit,
                value: Some(value),
                pass,
                text: format!(
                    "{shown} {value:.4}{unit} {} {limit}{unit}",
                    if pass { "<=" } else { ">" }
                ),
            });
        }
    };
    upper(
        "max_mean",
        "mean |d|",
        "/255",
        255.0 * d.mean_abs_all(),
        o.max_mean,
    );
    upper("max_rmse", "RMSE", "/255", 255.0 * d.rmse_all(), o.max_rmse);
    upper(
        "max_abs",
        "max |d|",
        "/255",
        255.0 * d.max_abs_all(),
        o.max_abs,
    );
    let de = d.delta_e.map_or(0.0, |e| e.mean);
    upper("max_delta_e", "mean ΔE*ab", "", de, o.max_delta_e);
    for l in &o.max_over {
        upper(
            &format!("max_over {}:{}", l.k, l.percent),
            &format!("pixels off by > {}/255", l.k),
            " %",
            100.0 * d.fraction_over(l.k),
            Some(l.percent),
        );
    }
    if let Some(min) = o.min_psnr {
        let psnr = d.psnr();
        let pass = psnr.is_none_or(|p| p >= min);
        v.push(Verdict {
            name: "min_psnr".into(),
            limit: min,
            value: psnr,
            pass,
            text: match psnr {
                None => format!("PSNR infinite >= {min} dB"),
                Some(p) => format!("PSNR {p:.2} dB {} {min} dB", if pass { ">=" } else { "<" }),
            },
        });
    }
    v
}

fn lsb3(x: [f64; 3]) -> String {
    format!(
        "{:>9.4} {:>9.4} {:>9.4}",
        255.0 * x[0],
        255.0 * x[1],
        255.0 * x[2]
    )
}

/// What both reports of one comparison show.
struct Report<'a> {
    /// The names of the two images, as the command line gave them.
    name_a: &'a str,
    name_b: &'a str,
    /// The first image (its size).
    a: &'a StoredImage,
    /// The measured difference.
    d: &'a Difference,
    /// The levels `k` whose "pixels off by more than k/255" are counted.
    ks: &'a [u32],
    /// The thresholds asked for and how they came out.
    verdicts: &'a [Verdict],
}

fn text_report(r: &Report<'_>) -> String {
    use std::fmt::Write as _;
    let d = r.d;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} vs {}: {}x{}, {} pixels (values in 1/255)",
        r.name_a, r.name_b, r.a.width, r.a.height, d.pixels
    );
    let _ = writeln!(
        s,
        "            {:>9} {:>9} {:>9} {:>9}",
        "all", "r", "g", "b"
    );
    let _ = writeln!(
        s,
        "mean |d|    {:>9.4} {}",
        255.0 * d.mean_abs_all(),
        lsb3(d.mean_abs)
    );
    let _ = writeln!(
        s,
        "RMSE        {:>9.4} {}",
        255.0 * d.rmse_all(),
        lsb3(d.rmse)
    );
    let _ = writeln!(
        s,
        "max |d|     {:>9.4} {}",
        255.0 * d.max_abs_all(),
        lsb3(d.max_abs)
    );
    for &k in r.ks {
        let _ = writeln!(
            s,
            "pixels off by > {k}/255: {} ({:.3} %)",
            d.pixels_over(k),
            100.0 * d.fraction_over(k)
        );
    }
    match d.psnr() {
        Some(p) => {
            let _ = writeln!(s, "PSNR {p:.2} dB");
        }
        None => {
            let _ = writeln!(s, "PSNR infinite (identical)");
        }
    }
    if let Some(e) = d.delta_e {
        let _ = writeln!(s, "ΔE*ab (CIE 1976) mean {:.4}, max {:.4}", e.mean, e.max);
    }
    for v in r.verdicts {
        let _ = writeln!(s, "{}: {}", if v.pass { "ok" } else { "FAIL" }, v.text);
    }
    s
}

fn json_report(r: &Report<'_>) -> serde_json::Value {
    let d = r.d;
    // In 1/255, rounded to 1e-9 so that 8-bit steps read as integers (75, not
    // 74.99999999999999).
    let lsb = |x: f64| (255.0 * x * 1e9).round() / 1e9;
    let per = |all: f64, c: [f64; 3]| serde_json::json!({"all": lsb(all), "r": lsb(c[0]), "g": lsb(c[1]), "b": lsb(c[2])});
    let over: Vec<_> = r
        .ks
        .iter()
        .map(|&k| serde_json::json!({"k": k, "pixels": d.pixels_over(k), "percent": 100.0 * d.fraction_over(k)}))
        .collect();
    let th: Vec<_> = r
        .verdicts
        .iter()
        .map(|v| serde_json::json!({"name": v.name, "limit": v.limit, "value": v.value, "pass": v.pass}))
        .collect();
    serde_json::json!({
        "a": r.name_a, "b": r.name_b, "width": r.a.width, "height": r.a.height, "pixels": d.pixels,
        "units": "1/255",
        "mean_abs": per(d.mean_abs_all(), d.mean_abs),
        "rmse": per(d.rmse_all(), d.rmse),
        "max_abs": per(d.max_abs_all(), d.max_abs),
        "over": over,
        "psnr_db": d.psnr(),
        "delta_e": d.delta_e.map(|e| serde_json::json!({"mean": e.mean, "max": e.max})),
        "thresholds": th,
        "pass": r.verdicts.iter().all(|v| v.pass),
    })
}

/// The colour map of the heat map (stops of matplotlib's "inferno", which is monotonic
/// in lightness, so the map reads in grey too): `t` in [0, 1].
fn inferno(t: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [0.0, 0.0, 4.0],
        [87.0, 16.0, 110.0],
        [188.0, 55.0, 84.0],
        [249.0, 142.0, 9.0],
        [252.0, 255.0, 164.0],
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) } * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let (p, q) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|c| (p[c] + (q[c] - p[c]) * f).round() as u8)
}

/// The heat map: each pixel's largest channel difference in false colour over
/// `[0, scale]`, a legend below.
fn heatmap(a: &StoredImage, b: &StoredImage, o: &DiffOptions) -> Canvas {
    let e: Vec<f64> = (0..a.pixels.len())
        .map(|i| {
            let (va, vb) = (a.value(i), b.value(i));
            255.0 * (0..3).map(|c| (va[c] - vb[c]).abs()).fold(0.0, f64::max)
        })
        .collect();
    let top = e.iter().copied().fold(0.0, f64::max);
    let scale = o.scale.unwrap_or(top.max(1.0));
    let legend_h = 2 * TextSize::Small.height() + 28;
    let width = a.width.max(360) + 2 * GAP;
    let mut c = Canvas::new(width, a.height + legend_h + 2 * GAP, FIGURE_BACKGROUND);
    let mut img = Canvas::new(a.width, a.height, [0, 0, 0, 255]);
    for (i, &v) in e.iter().enumerate() {
        let px = if o.differing_only && v == 0.0 {
            // The first image as dim grey: where the picture is, nothing differs.
            let [r, g, b] = a.value(i);
            let y = (0.2126 * r + 0.7152 * g + 0.0722 * b) * 0.35 * 255.0;
            [y.round() as u8; 3]
        } else {
            inferno(v / scale)
        };
        img.pixels[i] = [px[0], px[1], px[2], 255];
    }
    c.blit(&img, GAP, GAP);
    // Legend: the colour bar, its ends and middle labelled.
    let (bx, by, bw) = (GAP, a.height + 2 * GAP, width - 2 * GAP);
    for x in 0..bw {
        let col = inferno(f64::from(x) / f64::from(bw - 1));
        c.fill_rect(bx + x, by, 1, 14, [col[0], col[1], col[2], 255]);
    }
    let ty = by + 18;
    c.draw_text(bx, ty, "0", TextSize::Small, DETAIL_COLOR);
    let mid = format!("{:.3}", scale / 2.0);
    let end = format!("{scale:.3}");
    let mw = crate::label::text_width(&mid, TextSize::Small);
    let ew = crate::label::text_width(&end, TextSize::Small);
    c.draw_text(
        bx + bw / 2 - mw / 2,
        ty,
        &mid,
        TextSize::Small,
        DETAIL_COLOR,
    );
    c.draw_text(bx + bw - ew, ty, &end, TextSize::Small, DETAIL_COLOR);
    let title = format!(
        "max channel |d| in 1/255 (largest {top:.2}){}",
        if o.differing_only {
            ", differing pixels only"
        } else {
            ""
        }
    );
    let title = crate::label::fit_text(&title, TextSize::Small, bw);
    c.draw_text(
        bx,
        ty + TextSize::Small.height() + 2,
        &title,
        TextSize::Small,
        TITLE_COLOR,
    );
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_map_ends_and_is_monotonic_in_lightness() {
        assert_eq!(inferno(0.0), [0, 0, 4], "bottom");
        assert_eq!(inferno(1.0), [252, 255, 164], "top");
        assert_eq!(inferno(f64::NAN), [0, 0, 4], "NaN is the bottom");
        let luma = |c: [u8; 3]| {
            0.2126 * f64::from(c[0]) + 0.7152 * f64::from(c[1]) + 0.0722 * f64::from(c[2])
        };
        for i in 0..100 {
            let (p, q) = (
                inferno(f64::from(i) / 100.0),
                inferno(f64::from(i + 1) / 100.0),
            );
            assert!(luma(q) + 1.0 >= luma(p), "lightness grows: {i}");
        }
    }
}
