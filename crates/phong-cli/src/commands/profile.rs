//! `phong profile`: Mach bands made measurable. The intensity along one image row for
//! flat, Gouraud and Phong shading, plotted under the three images, with the kinks (the
//! discontinuities of the first derivative) found numerically and marked.

use super::*;
use crate::cli::ProfileArgs;
use crate::label::{DETAIL_COLOR, FIGURE_BACKGROUND, GAP, TITLE_COLOR, TextSize, fit_text};

/// A kink between pixels `x` and `x+1` where the change of slope
/// `S = ΔI(x+1) − ΔI(x−1) = I(x+2) − I(x+1) − I(x) + I(x−1)` (the two second differences
/// that share the break) exceeds this, in linear intensity per pixel: 0.05/255.
pub(super) const KINK_SLOPE: f64 = 0.05 / 255.0;
/// A step between `x` and `x+1` where `|ΔI(x)| = |I(x+1) − I(x)|` exceeds this: 0.5/255.
pub(super) const STEP_HEIGHT: f64 = 0.5 / 255.0;
/// A break is a kink (or step) only if it is this many times what the profile does just
/// beside it (`|Δ²I(x−1)| + |Δ²I(x+2)|` for a kink, `|ΔI(x−1)| + |ΔI(x+1)|` for a step):
/// a smooth curve's second difference changes little from pixel to pixel (ratio near
/// 1), a break of a piecewise-linear or piecewise-constant one stands alone.
pub(super) const ISOLATION: f64 = 3.0;

/// Rec. 709 luminance of a linear colour: the plotted intensity.
fn luminance(c: glam::Vec3) -> f64 {
    0.2126 * f64::from(c.x) + 0.7152 * f64::from(c.y) + 0.0722 * f64::from(c.z)
}

/// The profile of one row: intensity per pixel, `None` where the row shows the
/// background.
fn row_profile(frame: &Frame, y: u32, background: glam::Vec3) -> Vec<Option<f64>> {
    let w = frame.width as usize;
    frame.color[y as usize * w..(y as usize + 1) * w]
        .iter()
        .map(|&c| (c != background).then(|| luminance(c)))
        .collect()
}

/// A break of a profile, between pixel `x` and `x + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Break {
    /// The value jumps (flat shading between facets).
    Step(usize),
    /// The slope jumps (Gouraud's linear ramps meeting at an edge).
    Kink(usize),
}

impl Break {
    fn x(self) -> usize {
        match self {
            Break::Step(x) | Break::Kink(x) => x,
        }
    }
}

/// The steps and kinks of a profile (see [`KINK_SLOPE`], [`STEP_HEIGHT`],
/// [`ISOLATION`]), only where the row shows the object on two more pixels either side
/// (the silhouette is no break). Breaks one pixel apart count once (the larger); a kink
/// next to a step is part of the step.
pub(super) fn breaks(profile: &[Option<f64>]) -> Vec<Break> {
    let n = profile.len();
    let at = |i: usize| profile.get(i).copied().flatten();
    let d1 = |i: usize| Some(at(i + 1)? - at(i)?);
    let d2 = |i: usize| Some(at(i + 1)? - 2.0 * at(i)? + at(i.checked_sub(1)?)?);
    let mut found: Vec<(Break, f64)> = Vec::new();
    for x in 2..n.saturating_sub(3) {
        let (Some(s), Some(bl), Some(br)) = (
            d2(x).zip(d2(x + 1)).map(|(a, b)| a + b),
            d2(x - 1),
            d2(x + 2),
        ) else {
            continue;
        };
        let (Some(step), Some(sl), Some(sr)) = (d1(x), d1(x - 1), d1(x + 1)) else {
            continue;
        };
        let (b, size) =
            if step.abs() > STEP_HEIGHT && step.abs() > ISOLATION * (sl.abs() + sr.abs()) {
                (Break::Step(x), f64::INFINITY)
            } else if s.abs() > KINK_SLOPE && s.abs() > ISOLATION * (bl.abs() + br.abs()) {
                (Break::Kink(x), s.abs())
            } else {
                continue;
            };
        match found.last_mut() {
            Some((last, last_size)) if x <= last.x() + 1 => {
                if size > *last_size {
                    *last = b;
                    *last_size = size;
                }
            }
            _ => found.push((b, size)),
        }
    }
    found.into_iter().map(|(b, _)| b).collect()
}

/// Colours of the three curves (Okabe–Ito, distinguishable with colour blindness).
const CURVE_COLORS: [[u8; 3]; 3] = [[230, 159, 0], [86, 180, 233], [0, 158, 115]];

/// `phong profile`.
pub(super) fn profile(a: &ProfileArgs) -> Result<()> {
    if a.frame.shading.is_some() {
        bail!(
            "--shading does not apply to `phong profile`: it shows flat, Gouraud and Phong shading"
        );
    }
    a.output.check_writable()?;
    let outs: Vec<(&str, &Destination)> = std::iter::once(("-o", &a.output))
        .chain(a.csv.as_ref().map(|c| ("--csv", c)))
        .collect();
    check_one_stdout(&outs)?;
    if let Some(c) = &a.csv {
        c.check_writable()?;
    }
    let input = Input::from_arg(a.input.as_deref(), COMPARE_SCENE);
    let loaded = figure_scene(&input, &a.frame, &EdgeArgs::default())?;
    let size = a.frame.size.unwrap_or(frame_size(loaded.file.resolution));
    check_figure(3, 3, size)?;
    let spec = a.frame.specular.unwrap_or(loaded.file.specular);
    let modes = [
        (Shading::Flat, "Flat"),
        (Shading::Gouraud, "Gouraud"),
        (Shading::Phong, "Phong"),
    ];
    let mut frames = Vec::new();
    for (mode, _) in &modes {
        let opts = options(size, *mode, spec, &a.frame)?;
        frames.push(render_frame(&loaded, &opts, &loaded.file.file)?);
    }
    let background = loaded
        .scene
        .background
        .clamp(glam::Vec3::ZERO, glam::Vec3::ONE);
    let row = match a.row {
        Some(r) if r >= size.height => bail!(
            "--row {r}: the image has rows 0 to {} ({}x{})",
            size.height - 1,
            size.width,
            size.height
        ),
        Some(r) => r,
        // The row through the Phong highlight: where the three differ most.
        None => brightest_row(&frames[2]),
    };
    let profiles: Vec<Vec<Option<f64>>> = frames
        .iter()
        .map(|f| row_profile(f, row, background))
        .collect();
    let marks: Vec<Vec<Break>> = profiles.iter().map(|p| breaks(p)).collect();
    if let Some(c) = &a.csv {
        c.write(csv(&profiles, &marks).as_bytes())?;
        say(a.frame.quiet, &format!("wrote {c}"));
    }
    let images: Vec<Canvas> = frames
        .iter()
        .map(|f| {
            Canvas::from_rgba8(f.width, f.height, &frame_rgba(f, a.frame.srgb))
                .ok_or_else(|| anyhow!("frame size"))
        })
        .collect::<Result<_>>()?;
    let titles: Vec<String> = modes
        .iter()
        .zip(&marks)
        .map(|((_, t), m)| {
            let steps = m.iter().filter(|b| matches!(b, Break::Step(_))).count();
            let kinks = m.len() - steps;
            match (steps, kinks) {
                (0, k) => format!("{t}: {k} kinks"),
                (s, 0) => format!("{t}: {s} steps"),
                (s, k) => format!("{t}: {s} steps, {k} kinks"),
            }
        })
        .collect();
    let what = input.name("icosphere level 1");
    let heading =
        format!("{what}: intensity I along row {row} (marked at the sides), breaks circled");
    let figure = draw(&images, &titles, &heading, row, &profiles, &marks);
    write_figure(&figure, &a.output, a.frame.quiet)
}

fn brightest_row(frame: &Frame) -> u32 {
    let w = frame.width.max(1) as usize;
    let (mut best, mut at) = (f64::NEG_INFINITY, frame.height / 2);
    for (i, &c) in frame.color.iter().enumerate() {
        let l = luminance(c);
        if l > best {
            best = l;
            at = (i / w) as u32;
        }
    }
    at
}

fn csv(profiles: &[Vec<Option<f64>>], marks: &[Vec<Break>]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("x,flat,flat_break,gouraud,gouraud_break,phong,phong_break\n");
    for x in 0..profiles[0].len() {
        let _ = write!(s, "{x}");
        for (p, m) in profiles.iter().zip(marks) {
            let v = p[x].map_or_else(String::new, |v| format!("{v:.6}"));
            let kind = match m.iter().find(|b| b.x() == x) {
                Some(Break::Step(_)) => "step",
                Some(Break::Kink(_)) => "kink",
                None => "",
            };
            let _ = write!(s, ",{v},{kind}");
        }
        s.push('\n');
    }
    s
}

/// A 2-pixel line from `(x0, y0)` to `(x1, y1)`, clipped.
fn line(c: &mut Canvas, (x0, y0): (f64, f64), (x1, y1): (f64, f64), col: [u8; 3]) {
    let steps = (x1 - x0).abs().max((y1 - y0).abs()).ceil().max(1.0) as u32;
    for i in 0..=steps {
        let t = f64::from(i) / f64::from(steps);
        let (x, y) = (x0 + (x1 - x0) * t, y0 + (y1 - y0) * t);
        if x >= 0.0 && y >= 0.0 {
            c.fill_rect(x as u32, y as u32, 2, 2, [col[0], col[1], col[2], 255]);
        }
    }
}

fn draw(
    images: &[Canvas],
    titles: &[String],
    heading: &str,
    row: u32,
    profiles: &[Vec<Option<f64>>],
    marks: &[Vec<Break>],
) -> Canvas {
    let (w, h) = (images[0].width, images[0].height);
    let head_h = TextSize::Heading.height() + GAP / 2;
    let label_h = 4 + TextSize::Title.height() + 4;
    let plot_h = 300u32;
    let width =
        (GAP + 3 * (w + GAP)).max(crate::label::text_width(heading, TextSize::Heading) + 2 * GAP);
    let height = GAP + head_h + h + label_h + GAP + plot_h + 3 * TextSize::Small.height() + GAP;
    let mut c = Canvas::new(width, height, FIGURE_BACKGROUND);
    c.draw_text(GAP, GAP, heading, TextSize::Heading, TITLE_COLOR);
    let top = GAP + head_h;
    for (i, (img, title)) in images.iter().zip(titles).enumerate() {
        let x = GAP + i as u32 * (w + GAP);
        c.blit(img, x, top);
        // The row, marked in the gaps either side of the image (the image stays as rendered).
        let col = CURVE_COLORS[i];
        let mark = [col[0], col[1], col[2], 255];
        c.fill_rect(
            x.saturating_sub(GAP - 2),
            top + row.saturating_sub(1),
            GAP - 4,
            3,
            mark,
        );
        c.fill_rect(x + w + 2, top + row.saturating_sub(1), GAP - 4, 3, mark);
        let t = fit_text(title, TextSize::Title, w);
        c.draw_text(x, top + h + 4, &t, TextSize::Title, col);
    }
    // The plot: x across one panel's width, intensity up.
    let axis_w = 6 * TextSize::Small.advance();
    let (px, py) = (GAP + axis_w, top + h + label_h + GAP);
    let pw = width - px - GAP;
    let imax = profiles
        .iter()
        .flatten()
        .flatten()
        .copied()
        .fold(0.0f64, f64::max);
    let imax = ((imax * 10.0).ceil() / 10.0).max(0.1);
    let grid = [60, 60, 66, 255];
    for k in 0..=4 {
        let gy = py + plot_h - plot_h * k / 4;
        c.fill_rect(px, gy, pw, 1, grid);
        let label = format!("{:.2}", imax * f64::from(k) / 4.0);
        c.draw_text(
            GAP,
            gy.saturating_sub(TextSize::Small.height() / 2),
            &label,
            TextSize::Small,
            DETAIL_COLOR,
        );
    }
    let sx = |x: f64| f64::from(px) + (x + 0.5) * f64::from(pw) / f64::from(w);
    let sy = |v: f64| f64::from(py + plot_h) - v / imax * f64::from(plot_h);
    for (i, (p, m)) in profiles.iter().zip(marks).enumerate() {
        let col = CURVE_COLORS[i];
        for x in 1..p.len() {
            if let (Some(a), Some(b)) = (p[x - 1], p[x]) {
                line(
                    &mut c,
                    (sx((x - 1) as f64), sy(a)),
                    (sx(x as f64), sy(b)),
                    col,
                );
            }
        }
        // Kinks: a ring around the point and a tick under the axis, in the curve's colour.
        for b in m {
            let x = b.x();
            if let (Some(v0), Some(v1)) = (p[x], p[x + 1]) {
                // Between the two pixels, at the mean of their values.
                let (cx, cy) = (sx(x as f64 + 0.5), sy(0.5 * (v0 + v1)));
                for k in 0..24 {
                    let a = f64::from(k) * std::f64::consts::TAU / 24.0;
                    let (rx, ry) = (cx + 5.0 * a.cos(), cy + 5.0 * a.sin());
                    if rx >= 0.0 && ry >= 0.0 {
                        c.fill_rect(rx as u32, ry as u32, 1, 1, [255, 255, 255, 255]);
                    }
                }
                let tx = cx as u32;
                c.fill_rect(
                    tx,
                    py + plot_h + 2 + 4 * i as u32,
                    1,
                    4,
                    [col[0], col[1], col[2], 255],
                );
            }
        }
    }
    let ly = py + plot_h + 16;
    let note = format!(
        "x: pixel 0 to {}; I: linear luminance; circles: steps (jump > 0.5/255) and kinks (slope change > 0.05/255 per pixel)",
        w - 1
    );
    let note = fit_text(&note, TextSize::Small, width - 2 * GAP);
    c.draw_text(GAP, ly, &note, TextSize::Small, DETAIL_COLOR);
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn some(v: &[f64]) -> Vec<Option<f64>> {
        v.iter().map(|&x| Some(x)).collect()
    }

    /// 40 pixels rising by 0.01 a pixel up to x = 20 and by `slope` after it.
    fn bent_ramp(slope: f64) -> Vec<f64> {
        (0..40)
            .map(|x| {
                if x <= 20 {
                    0.01 * f64::from(x)
                } else {
                    0.2 + slope * f64::from(x - 20)
                }
            })
            .collect()
    }

    #[test]
    fn a_ramp_has_no_break_and_a_bend_has_one_kink() {
        let ramp: Vec<f64> = (0..40).map(|x| 0.01 * f64::from(x)).collect();
        assert!(breaks(&some(&ramp)).is_empty(), "a straight line");
        // Slope 0.01 up to x = 20, then 0.012: a slope change of 0.002 > 0.05/255.
        let bend = bent_ramp(0.012);
        // The break lies between pixels 19 and 20 or 20 and 21: both second differences
        // around pixel 20 see it; the larger sum is at x = 19 (I(21) − I(20) − I(19) + I(18)).
        let b = breaks(&some(&bend));
        assert_eq!(b.len(), 1, "one kink: {b:?}");
        assert!(matches!(b[0], Break::Kink(19 | 20)), "{b:?}");
        // A slope change below the threshold (0.0001 < 0.05/255 = 0.000196) is none.
        let faint = bent_ramp(0.0101);
        assert!(breaks(&some(&faint)).is_empty(), "below the threshold");
    }

    #[test]
    fn a_step_counts_once_and_a_smooth_highlight_not_at_all() {
        let step: Vec<f64> = (0..30).map(|x| if x < 15 { 0.3 } else { 0.5 }).collect();
        assert_eq!(breaks(&some(&step)), [Break::Step(14)], "one step");
        // A Gaussian highlight of height 0.7 and width 8 pixels: curvature up to
        // 0.7/64 ≈ 0.011 per pixel², far above the kink threshold, but smooth.
        let bump: Vec<f64> = (0..80)
            .map(|x| 0.2 + 0.7 * (-(f64::from(x) - 40.0).powi(2) / 128.0).exp())
            .collect();
        assert!(
            breaks(&some(&bump)).is_empty(),
            "smooth: {:?}",
            breaks(&some(&bump))
        );
    }

    #[test]
    fn the_silhouette_is_not_a_break() {
        let mut p = vec![None; 5];
        p.extend(some(&[0.5; 20]));
        p.extend(vec![None; 5]);
        assert!(breaks(&p).is_empty(), "background to object is no break");
    }
}
