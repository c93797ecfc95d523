//! SVG plots of the report, drawn with plotters.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

use phong_lighting::SpecularPower;
use phong_raster::Shading;

use crate::StudyError;
use crate::config::shading_name;
use crate::fit::pareto_front;
use crate::report::{Measurement, StudyReport, ms};

/// Size of every plot in SVG user units (pixels).
const PLOT_SIZE: (u32, u32) = (900, 620);

/// Colour of each technique's curve (colour-blind-safe Okabe–Ito palette).
fn colour(shading: Shading) -> RGBColor {
    match shading {
        Shading::Flat => RGBColor(230, 159, 0),
        Shading::Gouraud => RGBColor(0, 114, 178),
        Shading::Phong => RGBColor(0, 158, 115),
        Shading::PhongSlerp => RGBColor(204, 121, 167),
        // Vermilion, lighter for larger budgets.
        Shading::Adaptive(b) => {
            let t = (b.lsb().log2() + 2.0).clamp(0.0, 3.0) / 3.0;
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "in [0, 255]"
            )]
            let mix = |a: f64, z: f64| (a + (z - a) * t * 0.6) as u8;
            RGBColor(mix(213.0, 255.0), mix(94.0, 255.0), mix(0.0, 255.0))
        }
        // A technique added to phong-raster after this palette: grey.
        _ => RGBColor(120, 120, 120),
    }
}

/// The exact-power measurements of one exponent, for one technique.
fn series(report: &StudyReport, shading: Shading, n: f32) -> Vec<&Measurement> {
    report
        .measurements
        .iter()
        .filter(|m| {
            m.candidate.shading == shading
                && m.candidate.shininess == n
                && m.candidate.power == SpecularPower::Powf
                && m.error.rmse > 0.0
        })
        .collect()
}

/// A tick label with two significant digits at most: `0.25`, `1.5`, `12`, `300`.
fn short_number(v: f64) -> String {
    if v >= 10.0 {
        format!("{v:.0}")
    } else if v >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// The values 1, 2, 5 × 10ᵏ inside `range`, for the ticks of a log axis.
fn one_two_five(range: &std::ops::Range<f64>) -> Vec<f64> {
    let mut out = Vec::new();
    if !(range.start > 0.0 && range.end > range.start && range.end.is_finite()) {
        return out;
    }
    let mut decade = 10f64.powf(range.start.log10().floor());
    while decade <= range.end {
        for m in [1.0, 2.0, 5.0] {
            let v = m * decade;
            if v >= range.start && v <= range.end {
                out.push(v);
            }
        }
        decade *= 10.0;
    }
    out
}

/// A log-scale range around positive values, widened by a factor on each side.
fn log_range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for v in values.filter(|v| v.is_finite() && *v > 0.0) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 1e-3..1.0;
    }
    if hi <= lo {
        hi = lo * 10.0;
    }
    lo / 1.5..hi * 1.5
}

fn plot_err<E: std::error::Error + Send + Sync>(
    name: &str,
) -> impl FnOnce(DrawingAreaErrorKind<E>) -> StudyError + '_ {
    move |e| StudyError::Plot {
        name: name.to_owned(),
        message: e.to_string(),
    }
}

/// The drawing area of a plot: an SVG canvas of [`PLOT_SIZE`].
type Canvas<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// What drawing on a [`Canvas`] gives.
type Drawn = Result<(), DrawingAreaErrorKind<std::io::Error>>;

/// The SVG text of the figure `draw` makes on a [`Canvas`]; `name` names the
/// figure in the error.
fn svg_of(
    name: &str,
    draw: impl for<'a> FnOnce(&Canvas<'a>) -> Drawn,
) -> Result<String, StudyError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, PLOT_SIZE).into_drawing_area();
        draw(&root).map_err(plot_err(name))?;
        root.present().map_err(plot_err(name))?;
    }
    Ok(svg)
}

/// The exact-power measurements of exponent `n`, of every technique of the study.
fn all_series(report: &StudyReport, n: f32) -> Vec<&Measurement> {
    report
        .config
        .shadings
        .iter()
        .flat_map(|&s| series(report, s, n))
        .collect()
}

/// The median time per frame of `m`, in milliseconds.
fn median_ms(m: &Measurement) -> f64 {
    ms(m.time.median)
}

/// The (median time in ms, RMSE) points of `measurements` on their Pareto front.
fn time_error_front(measurements: &[&Measurement]) -> Vec<(f64, f64)> {
    let xy: Vec<(f64, f64)> = measurements
        .iter()
        .map(|m| (median_ms(m), m.error.rmse))
        .collect();
    pareto_front(&xy).into_iter().map(|i| xy[i]).collect()
}

/// The legend sample of a line drawn with `style`: a horizontal stroke `len` wide.
fn legend_line(
    len: i32,
    style: impl Into<ShapeStyle>,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    let style = style.into();
    move |(x, y)| PathElement::new(vec![(x, y), (x + len, y)], style)
}

/// Draws the chart's legend at `position`, on a translucent white box.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
}

/// The RMSE label of a log axis tick: `1e-3`.
fn exponent_label(v: &f64) -> String {
    format!("{v:.0e}")
}

/// A log–log chart on `area` of RMSE over `yr` against `x`, with its caption
/// and its axes drawn: `x_desc` names the x axis and `x_label` labels its ticks.
fn rmse_chart<'a, DB, X>(
    area: &'a DrawingArea<DB, Shift>,
    caption: String,
    x: X,
    x_desc: &str,
    x_label: &dyn Fn(&f64) -> String,
    yr: std::ops::Range<f64>,
) -> Result<RmseChart<'a, DB, X>, DrawingAreaErrorKind<DB::ErrorType>>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x, yr.log_scale())?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("RMSE (linear intensity)")
        .x_label_formatter(x_label)
        .y_label_formatter(&exponent_label)
        .max_light_lines(1)
        .light_line_style(RGBColor(240, 240, 240))
        .draw()?;
    Ok(chart)
}

/// The chart [`rmse_chart`] makes with the x axis `X`.
type RmseChart<'a, DB, X> =
    ChartContext<'a, DB, Cartesian2d<<X as AsRangedCoord>::CoordDescType, LogCoord<f64>>>;

/// Error against time for exponent `n`, log–log: every candidate as a marker (circle:
/// icosphere, triangle: UV sphere), each technique's own Pareto front as a line, and
/// the Pareto front over all techniques as a thick black line.
///
/// # Errors
/// [`StudyError::Plot`] if plotters fails to draw (it does not for an SVG string).
pub fn error_vs_time_svg(report: &StudyReport, n: f32) -> Result<String, StudyError> {
    svg_of(&format!("error-vs-time-n{n}"), |root| {
        draw_error_vs_time(root, report, n)
    })
}

fn draw_error_vs_time(root: &Canvas<'_>, report: &StudyReport, n: f32) -> Drawn {
    root.fill(&WHITE)?;
    let (upper, lower) = root.split_vertically(PLOT_SIZE.1 - 28);
    let all = all_series(report, n);
    let xr = log_range(all.iter().map(|m| median_ms(m)));
    let yr = log_range(all.iter().map(|m| m.error.rmse));
    let caption = format!(
        "RMSE against time per frame, n = {n} ({}×{}, {} thread)",
        report.config.width,
        report.config.height,
        report
            .config
            .threads
            .map_or_else(|| "all".to_owned(), |t| t.to_string())
    );
    let x = xr.clone().log_scale().with_key_points(one_two_five(&xr));
    let x_label = |v: &f64| short_number(*v);
    let x_desc = "median time per frame (ms)";
    let mut chart = rmse_chart(&upper, caption, x, x_desc, &x_label, yr)?;
    for &shading in &report.config.shadings {
        let pts = series(report, shading, n);
        let c = colour(shading);
        chart
            .draw_series(LineSeries::new(time_error_front(&pts), c.stroke_width(2)))?
            .label(shading_name(shading))
            .legend(legend_line(20, c.stroke_width(2)));
        chart.draw_series(pts.iter().map(|m| {
            let p = (median_ms(m), m.error.rmse);
            if m.candidate.mesh.family() == "ico" {
                Circle::new(p, 3, c.filled()).into_dyn()
            } else {
                TriangleMarker::new(p, 4, c.stroke_width(1)).into_dyn()
            }
        }))?;
    }
    let thick = BLACK.mix(0.6).stroke_width(4);
    chart
        .draw_series(LineSeries::new(time_error_front(&all), thick))?
        .label("Pareto front (all)")
        .legend(legend_line(20, thick));
    draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    lower.draw(&Text::new(
        "markers: ● icosphere, ▲ UV sphere; thin lines: each technique's Pareto front; \
         thick grey line: the Pareto front over all techniques",
        (90, 4),
        ("sans-serif", 13),
    ))?;
    Ok(())
}

/// Error against triangle count for exponent `n`, log–log: one curve per technique
/// and mesh family (solid: icosphere, dashed: UV sphere), with the fitted order of
/// convergence in the legend and guide lines of order 1 and 2.
///
/// # Errors
/// [`StudyError::Plot`] if plotters fails to draw (it does not for an SVG string).
pub fn error_vs_triangles_svg(report: &StudyReport, n: f32) -> Result<String, StudyError> {
    svg_of(&format!("error-vs-triangles-n{n}"), |root| {
        draw_error_vs_triangles(root, report, n)
    })
}

fn draw_error_vs_triangles(root: &Canvas<'_>, report: &StudyReport, n: f32) -> Drawn {
    root.fill(&WHITE)?;
    let all = all_series(report, n);
    let xr = log_range(all.iter().map(|m| m.triangles as f64));
    let yr = log_range(all.iter().map(|m| m.error.rmse));
    let caption = format!(
        "RMSE against triangle count, n = {n} ({}×{})",
        report.config.width, report.config.height
    );
    let x_label = |v: &f64| format!("{v:.0}");
    let x = xr.clone().log_scale();
    let mut chart = rmse_chart(root, caption, x, "triangles", &x_label, yr.clone())?;
    // Guide lines: error ∝ h ∝ T^(-1/2) and error ∝ h² ∝ T^(-1), through the
    // top-left corner region so that they do not cover the data.
    let (x0, x1) = (xr.start, xr.end);
    let y0 = yr.end / 1.5;
    for (order, label) in [(1.0, "order 1 (∝ h)"), (2.0, "order 2 (∝ h²)")] {
        let y1 = y0 * (x1 / x0).powf(-order / 2.0);
        let style = BLACK.mix(0.35);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x0, y0), (x1, y1.max(yr.start))],
                6,
                4,
                style.stroke_width(1),
            ))?
            .label(label)
            .legend(legend_line(20, style));
    }
    for &shading in &report.config.shadings {
        let c = colour(shading);
        for family in ["ico", "uv"] {
            let mut pts: Vec<(f64, f64)> = series(report, shading, n)
                .iter()
                .filter(|m| m.candidate.mesh.family() == family)
                .map(|m| (m.triangles as f64, m.error.rmse))
                .collect();
            if pts.is_empty() {
                continue;
            }
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let order = report
                .fit(shading, family, n)
                .map_or_else(|| "–".to_owned(), |f| format!("{:.2}", f.order));
            let fine = report
                .fine_fits
                .iter()
                .find(|f| f.shading == shading && f.family == family && f.shininess == n)
                .map_or_else(|| "–".to_owned(), |f| format!("{:.2}", f.order));
            let label = format!(
                "{} {family}: order {order} (≥ {} tri.), {fine} (≥ {})",
                shading_name(shading),
                report.config.fit_min_triangles,
                report.config.fine_fit_min_triangles
            );
            // Phong-SLERP often coincides with Phong: draw it thinner, on top.
            let width = if shading == Shading::PhongSlerp { 1 } else { 3 };
            let style = c.stroke_width(width);
            if family == "ico" {
                chart
                    .draw_series(LineSeries::new(pts.clone(), style))?
                    .label(label)
                    .legend(legend_line(20, style));
                chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))?;
            } else {
                chart
                    .draw_series(DashedLineSeries::new(pts.clone(), 8, 4, style))?
                    .label(label)
                    .legend(legend_line(8, style));
                chart.draw_series(
                    pts.iter()
                        .map(|&p| TriangleMarker::new(p, 4, c.stroke_width(1))),
                )?;
            }
        }
    }
    draw_legend(&mut chart, SeriesLabelPosition::LowerLeft)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::tests::synthetic_report;

    #[test]
    fn plots_of_a_synthetic_report_are_svg_with_legends() {
        let r = synthetic_report();
        let time = error_vs_time_svg(&r, 10.0).unwrap();
        let tris = error_vs_triangles_svg(&r, 10.0).unwrap();
        for svg in [&time, &tris] {
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "SVG document"
            );
            assert!(svg.contains("gouraud"), "legend names the techniques");
            assert!(!svg.contains("NaN"), "no NaN coordinate");
        }
        assert!(time.contains("Pareto front (all)"), "front in the legend");
        // The fitted orders of the synthetic power laws (1 and 2) are in the legend.
        assert!(tris.contains("flat ico: order 1.00"), "flat order");
        assert!(tris.contains("gouraud ico: order 2.00"), "gouraud order");
    }

    #[test]
    fn an_exponent_without_data_still_draws() {
        let r = synthetic_report();
        assert!(error_vs_time_svg(&r, 123.0).is_ok(), "empty time plot");
        assert!(
            error_vs_triangles_svg(&r, 123.0).is_ok(),
            "empty triangle plot"
        );
    }

    #[test]
    fn ticks_are_one_two_five() {
        assert_eq!(
            one_two_five(&(0.8..30.0)),
            vec![1.0, 2.0, 5.0, 10.0, 20.0],
            "ticks"
        );
        assert!(one_two_five(&(0.0..1.0)).is_empty(), "non-positive range");
    }
}
