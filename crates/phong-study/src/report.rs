//! The study's results and their CSV and Markdown forms.

use std::fmt::Write as _;
use std::time::Duration;

use phong_lighting::SpecularPower;
use phong_raster::Shading;

use crate::config::{Candidate, MeshSpec, StudyConfig, power_name, shading_name};
use crate::fit::log_log_fit;
use crate::metrics::ErrorMetrics;
use crate::timing::TimingStats;

/// Time and error of one candidate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// What was rendered.
    pub candidate: Candidate,
    /// Triangles of the mesh.
    pub triangles: usize,
    /// Wall-clock time of `phong_raster::render`, over the timed repeats.
    pub time: TimingStats,
    /// Error against the exact reference.
    pub error: ErrorMetrics,
    /// Adaptive shading only: how it compares with per-pixel Phong on the
    /// same mesh, exponent and power option.
    pub vs_phong: Option<VsPhong>,
}

/// An adaptive frame against the per-pixel Phong frame of the same candidate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VsPhong {
    /// Largest difference of a channel of the linear images, in 8-bit steps
    /// (what the budget bounds).
    pub max_linear_lsb: f64,
    /// Largest difference of a channel after `round(255·I)`, in steps.
    pub max_byte: u8,
    /// Share of the shaded pixels lit per pixel.
    pub phong_pixels: f64,
    /// Share of the shaded pixels shaded flat.
    pub flat_pixels: f64,
    /// Share of the shaded pixels where the Gouraud frame differs from the
    /// Phong frame by more than the budget: a lower bound on the share any
    /// correct per-triangle choice must light per pixel (per pixel; a
    /// triangle with one such pixel must be Phong as a whole).
    pub gouraud_over_budget: f64,
}

/// A fitted order of convergence: `rmse ≈ C·T^slope` over the meshes of one family
/// with at least `StudyConfig::fit_min_triangles` triangles `T`.
///
/// ```text
/// h ∝ T^(−1/2)   (edge length of a mesh of T triangles on a fixed surface)
/// rmse ∝ h^order  ⇒  order = −2·slope
/// ```
///
/// Flat shading is expected to converge with order 1 (the face normal is off by
/// O(h)), Gouraud and Phong with order 2 (linear interpolation of smooth data).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergenceFit {
    /// The technique.
    pub shading: Shading,
    /// Mesh family: `"ico"` or `"uv"`.
    pub family: &'static str,
    /// Phong exponent.
    pub shininess: f32,
    /// Fitted `d log rmse / d log T`.
    pub slope: f64,
    /// Order in the edge length, `−2·slope`.
    pub order: f64,
    /// The order fitted the same way to `ErrorMetrics::interior_rmse` (the RMSE away
    /// from the silhouette); NaN if it could not be fitted.
    pub interior_order: f64,
    /// Number of meshes in the fit.
    pub points: usize,
    /// Triangle count of the coarsest mesh in the fit.
    pub min_triangles: usize,
    /// Triangle count of the finest mesh in the fit.
    pub max_triangles: usize,
}

/// Everything a study run measured.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyReport {
    /// The configuration that was run.
    pub config: StudyConfig,
    /// One entry per candidate, in the order of [`StudyConfig::candidates`].
    pub measurements: Vec<Measurement>,
    /// Orders of convergence, per technique, mesh family and exponent (exact power
    /// only), over the meshes with at least `StudyConfig::fit_min_triangles` triangles.
    pub fits: Vec<ConvergenceFit>,
    /// The same over the meshes with at least `StudyConfig::fine_fit_min_triangles`
    /// triangles: the asymptotic order, once the highlight spans several triangles.
    pub fine_fits: Vec<ConvergenceFit>,
    /// Error of f32 lighting at the exact hit points and normals (no mesh at all),
    /// per exponent: the floor that f32 arithmetic alone puts under every technique.
    pub f32_floor: Vec<(f32, ErrorMetrics)>,
    /// Wall-clock time of the whole run.
    pub elapsed: Duration,
}

impl StudyReport {
    /// The measurement of one candidate, if it was part of the run.
    pub fn find(
        &self,
        mesh: MeshSpec,
        shading: Shading,
        shininess: f32,
        power: SpecularPower,
    ) -> Option<&Measurement> {
        self.measurements.iter().find(|m| {
            m.candidate.mesh == mesh
                && m.candidate.shading == shading
                && m.candidate.shininess == shininess
                && m.candidate.power == power
        })
    }

    /// The fitted order for a technique, family and exponent, if there were enough meshes.
    pub fn fit(&self, shading: Shading, family: &str, shininess: f32) -> Option<&ConvergenceFit> {
        self.fits
            .iter()
            .find(|f| f.shading == shading && f.family == family && f.shininess == shininess)
    }

    /// Every measurement as CSV (RFC 4180, comma-separated, one header line).
    ///
    /// Columns: `shading, power, mesh, family, triangles, shininess, width, height,
    /// repeats, time_median_ms, time_min_ms, time_max_ms, rmse, interior_rmse, max_lsb, interior_max_lsb, frac_over_lsb,
    /// peak_lsb, srgb_max_lsb, mean_delta_e, pixels_compared, reference_only,
    /// candidate_only`. Floating-point values are printed with enough digits to
    /// be read back to their f64 value's first 6 significant digits.
    pub fn to_csv(&self) -> String {
        let mut s = String::from(
            "shading,power,mesh,family,triangles,shininess,width,height,repeats,\
             time_median_ms,time_min_ms,time_max_ms,rmse,interior_rmse,max_lsb,interior_max_lsb,frac_over_lsb,peak_lsb,\
             srgb_max_lsb,mean_delta_e,pixels_compared,reference_only,candidate_only\n",
        );
        for m in &self.measurements {
            let c = &m.candidate;
            let e = &m.error;
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{:.6},{:.6},{:.6},{:.6e},{:.6e},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{}",
                shading_name(c.shading),
                power_name(c.power),
                c.mesh.label(),
                c.mesh.family(),
                m.triangles,
                c.shininess,
                self.config.width,
                self.config.height,
                m.time.repeats,
                ms(m.time.median),
                ms(m.time.min),
                ms(m.time.max),
                e.rmse,
                e.interior_rmse,
                e.max_lsb,
                e.interior_max_lsb,
                e.frac_over_lsb,
                e.peak_lsb,
                e.srgb_max_lsb,
                e.mean_delta_e,
                e.pixels_compared,
                e.reference_only,
                e.candidate_only,
            );
        }
        s
    }

    /// A Markdown summary: the fitted orders, a table at about 1,000 triangles, the
    /// specular power options, the f32 floor, then every measurement.
    pub fn to_markdown(&self) -> String {
        let cfg = &self.config;
        let mut s = String::new();
        let _ = writeln!(s, "# Speed against error: measured tables\n");
        let _ = writeln!(
            s,
            "Generated by `phong-study`: {}×{} pixels, {} timed repeats per candidate \
             (median reported, rounds interleaved), render threads: {}, whole run {:.0} s. \
             Error is against the exact f64 ray-cast sphere; LSB = 1/255 of linear intensity; \
             `> 1 LSB` is the fraction of compared pixels off by more than 1/255; \
             silhouette = pixels covered by only one of the two images (not in the other metrics).\n",
            cfg.width,
            cfg.height,
            cfg.repeats,
            cfg.threads
                .map_or_else(|| "all".to_owned(), |t| t.to_string()),
            self.elapsed.as_secs_f64(),
        );

        let _ = writeln!(s, "## Orders of convergence\n");
        let _ = writeln!(
            s,
            "Least-squares slope of log RMSE against log triangle count over meshes with at \
             least {} triangles; order = −2·slope (error ∝ edge length^order). \
             Expected: 1 for flat, 2 for Gouraud and Phong.\n",
            cfg.fit_min_triangles
        );
        write_fit_table(&mut s, &self.fits);

        if !self.fine_fits.is_empty() {
            let _ = writeln!(
                s,
                "\nThe same over the meshes with at least {} triangles (asymptotic regime):\n",
                cfg.fine_fit_min_triangles
            );
            write_fit_table(&mut s, &self.fine_fits);
        }

        let _ = writeln!(s, "\n## About 1,000 triangles\n");
        let _ = writeln!(
            s,
            "Time relative to Gouraud on the same mesh and exponent, by the medians and by \
             the fastest frames (less sensitive to other load on the machine).\n"
        );
        let _ = writeln!(
            s,
            "| n | mesh | triangles | technique | ms | × Gouraud | × Gouraud (fastest frames) | RMSE | max (LSB) | max off silhouette (LSB) | peak (LSB) | > 1 LSB | ΔE*ab |"
        );
        let _ = writeln!(
            s,
            "|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for &n in &cfg.shininess {
            for mesh in [
                MeshSpec::Icosphere { level: 3 },
                MeshSpec::UvSphere { rings: 16 },
            ] {
                let base = self.find(mesh, Shading::Gouraud, n, SpecularPower::Powf);
                for &sh in &cfg.shadings {
                    if let Some(m) = self.find(mesh, sh, n, SpecularPower::Powf) {
                        let ratio_min = base.map_or(f64::NAN, |b| ratio(m.time.min, b.time.min));
                        let ratio = base.map_or(f64::NAN, |b| ratio(m.time.median, b.time.median));
                        let _ = writeln!(
                            s,
                            "| {} | {} | {} | {} | {:.3} | {:.2} | {:.2} | {} |",
                            n,
                            mesh.label(),
                            m.triangles,
                            shading_name(sh),
                            ms(m.time.median),
                            ratio,
                            ratio_min,
                            error_cells(&m.error),
                        );
                    }
                }
            }
        }

        let adaptive: Vec<&Measurement> = self
            .measurements
            .iter()
            .filter(|m| m.vs_phong.is_some())
            .collect();
        if !adaptive.is_empty() {
            let _ = writeln!(s, "\n## Adaptive against per-pixel Phong\n");
            let _ = writeln!(
                s,
                "Each adaptive frame against the Phong frame of the same mesh and exponent: \
                 the largest channel difference of the linear images (the budget bounds it) and \
                 of the 8-bit images (at most ⌊budget⌋ + 1, the rounding step), the share of \
                 pixels lit per pixel, the share of pixels where the Gouraud frame is off Phong by more \
                 than the budget (no correct choice can light fewer per pixel), the share shaded \
                 flat, and the time relative to Phong and to Gouraud.\n"
            );
            let _ = writeln!(
                s,
                "| n | mesh | triangles | budget (LSB) | max vs Phong (LSB, linear) | max vs Phong (8-bit) | Phong pixels | Gouraud over budget | flat pixels | × Phong | × Gouraud | max vs truth (LSB) |"
            );
            let _ = writeln!(
                s,
                "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
            );
            for m in adaptive {
                let c = &m.candidate;
                let (Shading::Adaptive(b), Some(v)) = (c.shading, m.vs_phong) else {
                    continue;
                };
                let base = self.find(c.mesh, Shading::Phong, c.shininess, c.power);
                let r = base.map_or(f64::NAN, |p| ratio(m.time.median, p.time.median));
                let g = self
                    .find(c.mesh, Shading::Gouraud, c.shininess, c.power)
                    .map_or(f64::NAN, |p| ratio(m.time.median, p.time.median));
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {:.3} | {} | {:.1} % | {:.1} % | {:.1} % | {:.2} | {:.2} | {:.1} |",
                    c.shininess,
                    c.mesh.label(),
                    m.triangles,
                    b.lsb(),
                    v.max_linear_lsb,
                    v.max_byte,
                    100.0 * v.phong_pixels,
                    100.0 * v.gouraud_over_budget,
                    100.0 * v.flat_pixels,
                    r,
                    g,
                    m.error.max_lsb,
                );
            }
        }

        let _ = writeln!(s, "\n## Specular power options\n");
        let _ = writeln!(
            s,
            "Each option against the same truth (exact power in f64); time relative to \
             `powf` for the same technique, mesh and exponent.\n"
        );
        let _ = writeln!(
            s,
            "| n | mesh | technique | power | ms | × powf | RMSE | max (LSB) | > 1 LSB |"
        );
        let _ = writeln!(s, "|---:|---|---|---|---:|---:|---:|---:|---:|");
        for &n in &cfg.shininess {
            for &mesh in &cfg.power_meshes {
                for &sh in &cfg.power_shadings {
                    let base = self.find(mesh, sh, n, SpecularPower::Powf);
                    for &p in &cfg.powers {
                        if let Some(m) = self.find(mesh, sh, n, p) {
                            let r = base.map_or(f64::NAN, |b| ratio(m.time.median, b.time.median));
                            let _ = writeln!(
                                s,
                                "| {} | {} | {} | {} | {:.3} | {:.2} | {:.2e} | {:.1} | {:.1} % |",
                                n,
                                mesh.label(),
                                shading_name(sh),
                                power_name(p),
                                ms(m.time.median),
                                r,
                                m.error.rmse,
                                m.error.max_lsb,
                                100.0 * m.error.frac_over_lsb,
                            );
                        }
                    }
                }
            }
        }

        if !self.f32_floor.is_empty() {
            let _ = writeln!(s, "\n## f32 floor\n");
            let _ = writeln!(
                s,
                "f32 lighting (`phong_lighting::shade_clamped`) at the exact f64 hit points and \
                 normals, rounded to f32, against the f64 truth: the error of the arithmetic alone.\n"
            );
            let _ = writeln!(s, "| n | RMSE | max (LSB) | > 1 LSB | silhouette px |");
            let _ = writeln!(s, "|---:|---:|---:|---:|---:|");
            for (n, e) in &self.f32_floor {
                let _ = writeln!(
                    s,
                    "| {} | {:.2e} | {:.4} | {:.2} % | {} |",
                    n,
                    e.rmse,
                    e.max_lsb,
                    100.0 * e.frac_over_lsb,
                    e.reference_only + e.candidate_only
                );
            }
        }

        let _ = writeln!(s, "\n## Every measurement\n");
        let _ = writeln!(
            s,
            "| technique | power | n | mesh | triangles | ms (median) | ms (min) | RMSE | max (LSB) | max off silhouette (LSB) | peak (LSB) | > 1 LSB | ΔE*ab | silhouette px |"
        );
        let _ = writeln!(
            s,
            "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for m in &self.measurements {
            let c = &m.candidate;
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {:.3} | {:.3} | {} | {} |",
                shading_name(c.shading),
                power_name(c.power),
                c.shininess,
                c.mesh.label(),
                m.triangles,
                ms(m.time.median),
                ms(m.time.min),
                error_cells(&m.error),
                m.error.reference_only + m.error.candidate_only,
            );
        }
        s
    }
}

/// The error columns both Markdown tables share: RMSE, max, interior max and peak
/// error in 8-bit steps, the share of pixels off by more than one step, mean ΔE.
fn error_cells(e: &ErrorMetrics) -> String {
    format!(
        "{:.2e} | {:.1} | {:.1} | {:.1} | {:.1} % | {:.2}",
        e.rmse,
        e.max_lsb,
        e.interior_max_lsb,
        e.peak_lsb,
        100.0 * e.frac_over_lsb,
        e.mean_delta_e
    )
}

/// Fits the orders of convergence of every technique, family and exponent (exact power).
pub(crate) fn fit_orders(
    config: &StudyConfig,
    measurements: &[Measurement],
    min_triangles: u32,
) -> Vec<ConvergenceFit> {
    let mut fits = Vec::new();
    for &n in &config.shininess {
        for family in ["ico", "uv"] {
            for &shading in &config.shadings {
                let pts: Vec<&Measurement> = measurements
                    .iter()
                    .filter(|m| {
                        let c = &m.candidate;
                        c.shading == shading
                            && c.shininess == n
                            && c.power == SpecularPower::Powf
                            && c.mesh.family() == family
                            && m.triangles >= min_triangles as usize
                    })
                    .collect();
                let xy: Vec<(f64, f64)> = pts
                    .iter()
                    .map(|m| (m.triangles as f64, m.error.rmse))
                    .collect();
                let xy_interior: Vec<(f64, f64)> = pts
                    .iter()
                    .map(|m| (m.triangles as f64, m.error.interior_rmse))
                    .collect();
                let interior_order =
                    log_log_fit(&xy_interior).map_or(f64::NAN, |(slope, _)| -2.0 * slope);
                if let Some((slope, _)) = log_log_fit(&xy) {
                    fits.push(ConvergenceFit {
                        shading,
                        family,
                        shininess: n,
                        slope,
                        order: -2.0 * slope,
                        interior_order,
                        points: xy.len(),
                        min_triangles: pts.iter().map(|m| m.triangles).min().unwrap_or(0),
                        max_triangles: pts.iter().map(|m| m.triangles).max().unwrap_or(0),
                    });
                }
            }
        }
    }
    fits
}

/// A duration in milliseconds.
pub(crate) fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// `a / b` for durations; NaN when `b` is zero.
fn ratio(a: Duration, b: Duration) -> f64 {
    let b = b.as_secs_f64();
    if b > 0.0 {
        a.as_secs_f64() / b
    } else {
        f64::NAN
    }
}

/// Appends the Markdown table of convergence fits (one row per fit).
fn write_fit_table(s: &mut String, fits: &[ConvergenceFit]) {
    let _ = writeln!(
        s,
        "| technique | mesh | n | order | slope | order off silhouette | meshes | triangles |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---|");
    for f in fits {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.3} | {:.2} | {} | {}–{} |",
            shading_name(f.shading),
            f.family,
            f.shininess,
            f.order,
            f.slope,
            f.interior_order,
            f.points,
            f.min_triangles,
            f.max_triangles
        );
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn measurement(mesh: MeshSpec, shading: Shading, triangles: usize, rmse: f64) -> Measurement {
        Measurement {
            candidate: Candidate {
                mesh,
                shading,
                shininess: 10.0,
                power: SpecularPower::Powf,
            },
            triangles,
            time: TimingStats::from_samples(&[Duration::from_millis(2)]),
            error: ErrorMetrics {
                rmse,
                pixels_compared: 100,
                ..ErrorMetrics::default()
            },
            vs_phong: None,
        }
    }

    pub(crate) fn synthetic_report() -> StudyReport {
        let mut config = StudyConfig::quick();
        config.shininess = vec![10.0];
        let mut ms = Vec::new();
        for level in 0..=5u32 {
            let t = 20 * 4usize.pow(level);
            let h = (t as f64).powf(-0.5);
            let mesh = MeshSpec::Icosphere { level };
            ms.push(measurement(mesh, Shading::Flat, t, 0.3 * h));
            ms.push(measurement(mesh, Shading::Gouraud, t, 2.0 * h * h));
        }
        let fits = fit_orders(&config, &ms, config.fit_min_triangles);
        let fine_fits = fit_orders(&config, &ms, 5000);
        StudyReport {
            config,
            measurements: ms,
            fits,
            fine_fits,
            f32_floor: vec![(10.0, ErrorMetrics::default())],
            elapsed: Duration::from_secs(1),
        }
    }

    #[test]
    fn fits_recover_synthetic_orders() {
        let r = synthetic_report();
        // Exact power laws: the fit is exact up to rounding.
        const ORDER: f64 = 1e-9;
        let flat = r.fit(Shading::Flat, "ico", 10.0).unwrap();
        assert!((flat.order - 1.0).abs() < ORDER, "{flat:?}");
        let g = r.fit(Shading::Gouraud, "ico", 10.0).unwrap();
        assert!((g.order - 2.0).abs() < ORDER, "{g:?}");
        // Only levels with ≥ 300 triangles: 320, 1280, 5120, 20480.
        assert_eq!(g.points, 4, "coarse meshes excluded");
        assert_eq!(g.min_triangles, 320, "coarsest in fit");
        assert!(
            r.fit(Shading::Phong, "ico", 10.0).is_none(),
            "no Phong data"
        );
    }

    #[test]
    fn csv_has_one_line_per_measurement_and_fixed_columns() {
        let r = synthetic_report();
        let csv = r.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), r.measurements.len() + 1, "header + rows");
        let cols = lines[0].split(',').count();
        assert_eq!(cols, 23, "column count");
        for l in &lines[1..] {
            assert_eq!(l.split(',').count(), cols, "row {l}");
        }
        assert!(
            lines[1].starts_with("flat,powf,ico0,ico,20,10,"),
            "{}",
            lines[1]
        );
        // The RMSE column reads back.
        let rmse: f64 = lines[1].split(',').nth(12).unwrap().parse().unwrap();
        assert!((rmse - 0.3 / 20f64.sqrt()).abs() < 1e-6, "rmse {rmse}");
    }

    #[test]
    fn markdown_tables_are_well_formed() {
        let md = synthetic_report().to_markdown();
        assert!(md.contains("## Orders of convergence"), "fits section");
        assert!(
            md.contains("| flat | ico | 10 | 1.00 |"),
            "flat order row:\n{md}"
        );
        assert!(
            md.contains("| gouraud | ico | 10 | 2.00 |"),
            "gouraud order row"
        );
        // Every table row of a table has the same number of cells as its header.
        let mut cells = None;
        for line in md.lines() {
            if line.starts_with('|') {
                let n = line.matches('|').count();
                match cells {
                    None => cells = Some(n),
                    Some(c) => assert_eq!(c, n, "ragged row {line}"),
                }
            } else {
                cells = None;
            }
        }
    }
}
