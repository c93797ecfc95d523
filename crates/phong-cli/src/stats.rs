//! Stage timings for `--stats`, `--stats-json` and `--repeat`.
//!
//! The JSON written by `--stats-json` has exactly this shape (milliseconds as numbers):
//!
//! ```text
//! {"triangles": u64, "pixels_shaded": u64,
//!  "techniques": {"flat": {"triangles": u64, "pixels": u64}, "gouraud": {..}, "phong": {..}},
//!  "times_ms": {"load": f64, "setup": f64, "raster": f64, "encode": f64}}
//! ```
//!
//! `techniques` counts, per shading technique, the triangles that reached the
//! rasterizer and the pixels shaded with it (`RenderStats::flat`, `gouraud`,
//! `phong`): all in one technique except with `--shading adaptive`.
//!
//! - `load`: reading and checking the scene, OBJ and MTL files and building the meshes;
//! - `setup`: the renderer's transforms, normals and binning (`RenderStats::setup`);
//! - `raster`: rasterisation and shading of the frame (`RenderStats::raster`);
//! - `encode`: the PNG encoding in memory (writing the file is not timed).
//!
//! With `--repeat N` every stage runs once untimed (warm-up) and then `N` times; each
//! reported time is the median of its `N` samples (the mean of the two middle ones for even
//! `N`), so one slow run caused by another process does not move it. The stages run one
//! after another (all loads, then all frames back to back, then all encodings), so each
//! frame is timed as an animation's next frame, not after a pause.

use std::time::Duration;

use serde::Serialize;

/// Times of one run of every stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Loading the inputs.
    pub load: Duration,
    /// The renderer's setup.
    pub setup: Duration,
    /// Rasterisation and shading.
    pub raster: Duration,
    /// PNG encoding.
    pub encode: Duration,
}

/// Milliseconds per stage, as written to the JSON.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TimesMs {
    /// Loading the inputs.
    pub load: f64,
    /// The renderer's setup.
    pub setup: f64,
    /// Rasterisation and shading.
    pub raster: f64,
    /// PNG encoding.
    pub encode: f64,
}

/// Triangles and pixels of one technique.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct TechniqueCount {
    /// Triangles that reached the rasterizer with it.
    pub triangles: u64,
    /// Pixels (samples) shaded with it.
    pub pixels: u64,
}

/// [`TechniqueCount`] of each technique.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Techniques {
    /// Flat.
    pub flat: TechniqueCount,
    /// Gouraud.
    pub gouraud: TechniqueCount,
    /// Per pixel (Phong, Phong-SLERP).
    pub phong: TechniqueCount,
}

impl Techniques {
    /// The counts of a frame.
    pub fn of(stats: &phong_raster::RenderStats) -> Techniques {
        let c = |t: phong_raster::TechniqueStats| TechniqueCount {
            triangles: t.triangles as u64,
            pixels: t.pixels as u64,
        };
        Techniques {
            flat: c(stats.flat),
            gouraud: c(stats.gouraud),
            phong: c(stats.phong),
        }
    }
}

/// The report of `--stats` and `--stats-json`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StatsReport {
    /// Triangles submitted to the renderer.
    pub triangles: u64,
    /// Pixels (samples) whose colour was computed.
    pub pixels_shaded: u64,
    /// Triangles and pixels per technique.
    pub techniques: Techniques,
    /// Median time of each stage.
    pub times_ms: TimesMs,
}

/// The median of `samples` (mean of the two middle values for an even count; zero if
/// empty).
pub fn median(samples: &[Duration]) -> Duration {
    let mut s = samples.to_vec();
    s.sort_unstable();
    match s.len() {
        0 => Duration::ZERO,
        n if n % 2 == 1 => s[n / 2],
        n => (s[n / 2 - 1] + s[n / 2]) / 2,
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

impl StatsReport {
    /// The report of `runs` (the timed runs only, warm-up excluded): the median per stage.
    pub fn from_runs(triangles: u64, pixels_shaded: u64, runs: &[StageTimes]) -> StatsReport {
        let stage =
            |f: fn(&StageTimes) -> Duration| ms(median(&runs.iter().map(f).collect::<Vec<_>>()));
        StatsReport {
            triangles,
            pixels_shaded,
            techniques: Techniques::default(),
            times_ms: TimesMs {
                load: stage(|t| t.load),
                setup: stage(|t| t.setup),
                raster: stage(|t| t.raster),
                encode: stage(|t| t.encode),
            },
        }
    }

    /// The report with the per-technique counts `techniques`.
    #[must_use]
    pub fn with_techniques(self, techniques: Techniques) -> StatsReport {
        StatsReport { techniques, ..self }
    }

    /// The JSON text (one line, with a final newline).
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// Lines for the terminal.
    pub fn to_text(&self, runs: usize) -> String {
        let t = &self.times_ms;
        let what = if runs > 1 {
            format!(" (median of {runs} runs after 1 warm-up)")
        } else {
            String::new()
        };
        let k = &self.techniques;
        let row = |name: &str, c: TechniqueCount| {
            format!(
                "  {name:<8}{:>9} triangles {:>10} pixels\n",
                c.triangles, c.pixels
            )
        };
        let techniques = format!(
            "techniques\n{}{}{}",
            row("flat", k.flat),
            row("gouraud", k.gouraud),
            row("phong", k.phong)
        );
        format!(
            "triangles      {}\npixels shaded  {}\n{techniques}times{what}\n  load    {:9.3} ms\n  setup   {:9.3} ms\n  raster  {:9.3} ms\n  encode  {:9.3} ms\n  frame   {:9.3} ms (setup + raster)\n",
            self.triangles,
            self.pixels_shaded,
            t.load,
            t.setup,
            t.raster,
            t.encode,
            t.setup + t.raster
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn d(ms: u64) -> Duration {
        Duration::from_millis(ms)
    }

    #[test]
    fn techniques_are_reported_in_text_and_json() {
        let k = Techniques {
            flat: TechniqueCount {
                triangles: 3,
                pixels: 40,
            },
            gouraud: TechniqueCount {
                triangles: 5,
                pixels: 600,
            },
            phong: TechniqueCount {
                triangles: 7,
                pixels: 8000,
            },
        };
        let r = StatsReport::from_runs(15, 8640, &[StageTimes::default()]).with_techniques(k);
        assert_eq!(r.techniques, k);
        let text = r.to_text(1);
        assert!(
            text.contains("  gouraud         5 triangles        600 pixels"),
            "{text}"
        );
        assert!(
            text.contains("  phong           7 triangles       8000 pixels"),
            "{text}"
        );
        let v: serde_json::Value = serde_json::from_str(&r.to_json()).expect("JSON");
        assert_eq!(v["techniques"]["flat"]["pixels"], 40);
        assert_eq!(v["techniques"]["phong"]["triangles"], 7);
        assert_eq!(
            Techniques::of(&phong_raster::RenderStats::default()),
            Techniques::default()
        );
    }

    #[test]
    fn median_of_odd_even_and_empty() {
        assert_eq!(
            median(&[d(5), d(1), d(9)]),
            d(5),
            "odd count: the middle one"
        );
        assert_eq!(
            median(&[d(4), d(1), d(9), d(2)]),
            d(3),
            "even count: mean of 2 and 4"
        );
        assert_eq!(median(&[]), Duration::ZERO, "empty");
    }

    #[test]
    fn one_outlier_does_not_move_the_median() {
        let runs: Vec<_> = [10, 11, 500, 10, 12]
            .iter()
            .map(|&r| StageTimes {
                raster: d(r),
                ..StageTimes::default()
            })
            .collect();
        let r = StatsReport::from_runs(1, 2, &runs);
        assert_eq!(r.times_ms.raster, 11.0, "median of 10 10 11 12 500");
    }

    #[test]
    fn json_has_exactly_the_documented_keys() {
        let r = StatsReport::from_runs(3674, 92_000, &[StageTimes::default()]);
        let v: serde_json::Value = serde_json::from_str(&r.to_json()).expect("valid JSON");
        let top: Vec<_> = v.as_object().expect("object").keys().cloned().collect();
        assert_eq!(
            top,
            ["pixels_shaded", "techniques", "times_ms", "triangles"],
            "top-level keys (sorted by serde_json)"
        );
        let techniques: Vec<_> = v["techniques"]
            .as_object()
            .expect("object")
            .keys()
            .cloned()
            .collect();
        assert_eq!(techniques, ["flat", "gouraud", "phong"], "technique keys");
        let times: Vec<_> = v["times_ms"]
            .as_object()
            .expect("object")
            .keys()
            .cloned()
            .collect();
        assert_eq!(times, ["encode", "load", "raster", "setup"], "stage keys");
        assert_eq!(v["triangles"], 3674, "triangles");
    }

    proptest! {
        #[test]
        fn median_lies_between_min_and_max(v in proptest::collection::vec(0u64..1_000_000, 1..50)) {
            let s: Vec<_> = v.iter().map(|&x| Duration::from_micros(x)).collect();
            let m = median(&s);
            prop_assert!(m >= *s.iter().min().expect("non-empty"));
            prop_assert!(m <= *s.iter().max().expect("non-empty"));
        }
    }
}
