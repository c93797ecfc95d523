//! Speed against error: flat, Gouraud, Phong and Phong-SLERP shading measured
//! against an exact ray-cast sphere.
//!
//! ```
//! use phong_raster::Shading;
//! use phong_study::{StudyConfig, run};
//!
//! # fn main() -> Result<(), phong_study::StudyError> {
//! // A tiny study: 64×64 pixels, two tessellations, two techniques, one exponent.
//! let config = StudyConfig {
//!     width: 64,
//!     height: 64,
//!     shadings: vec![Shading::Flat, Shading::Phong],
//!     icosphere_levels: vec![2, 4],
//!     uv_rings: vec![],
//!     shininess: vec![10.0],
//!     power_shadings: vec![],
//!     repeats: 1,
//!     ..StudyConfig::quick()
//! };
//! let report = run(&config, &mut |_| {})?;
//! assert_eq!(report.measurements.len(), 4);
//! // Refining the mesh makes Phong shading more accurate.
//! let rmse = |level| {
//!     report.measurements.iter()
//!         .find(|m| m.candidate.shading == Shading::Phong
//!               && m.candidate.mesh == phong_study::MeshSpec::Icosphere { level })
//!         .map(|m| m.error.rmse)
//! };
//! assert!(rmse(4) < rmse(2));
//! # Ok(())
//! # }
//! ```
//!
//! # Method
//!
//! - **Truth**: `phong_raster::raycast_sphere`, one ray per pixel centre, the
//!   exact hit point and normal, the lighting equation in f64 with the exact
//!   power. The candidates are rendered by `phong_raster::render` (f32) under the
//!   same camera and lights ([`study_scene`]), without supersampling, with
//!   back faces culled.
//! - **Candidates** ([`StudyConfig::candidates`]): a *convergence sweep* (every
//!   technique × icospheres and UV spheres from about 20 to about 300,000
//!   triangles × every exponent, exact power) and a *power sweep* (Gouraud and
//!   Phong × each `SpecularPower` option × every exponent, on a coarse and a
//!   fine mesh). The power option's error does not depend on the tessellation,
//!   so it is not crossed with every mesh.
//! - **Error** ([`ErrorMetrics`]): over the pixels covered by both images,
//!   RMSE in linear units, the largest error and the highlight's error in
//!   8-bit steps, the fraction of pixels off by more than 1/255, the largest
//!   error after sRGB encoding and the mean CIE 1976 ΔE*ab. Pixels covered by
//!   only one image (the polygonal silhouette) are counted apart. FLIP is not
//!   computed: the one maintained Rust crate (`nv-flip`) binds the C++
//!   implementation, and no pure-Rust implementation was available.
//! - **Time**: wall-clock time of `render`, on a thread pool of
//!   [`StudyConfig::threads`] threads; one untimed warm-up round (where the
//!   error is measured), then [`StudyConfig::repeats`] rounds over all
//!   candidates in turn, so that the machine's drift hits all alike; the median
//!   is reported ([`TimingStats`]).
//! - **Orders of convergence** ([`ConvergenceFit`]): the least-squares slope of
//!   log RMSE against log triangle count, `order = −2·slope`.
//! - **f32 floor** ([`StudyReport::f32_floor`]): the f32 lighting evaluated at
//!   the exact f64 geometry, against the f64 truth.
//!
//! [`write_outputs`] writes `study.csv`, `study.md` and the SVG plots; the
//! `phong study --out DIR [--quick]` command of `phong-cli` runs [`run`] with
//! [`StudyConfig::full`] or [`StudyConfig::quick`] and then [`write_outputs`].
//!
//! # Feature flags
//!
//! None.

mod config;
mod fit;
mod metrics;
mod output;
mod plot;
mod report;
mod run;
mod timing;

pub use config::{ADAPTIVE_BUDGETS, Candidate, MeshSpec, StudyConfig, power_name, shading_name};
pub use fit::{log_log_fit, pareto_front};
pub use metrics::{ErrorMetrics, compare};
pub use output::{output_names, write_outputs};
pub use plot::{error_vs_time_svg, error_vs_triangles_svg};
pub use report::{ConvergenceFit, Measurement, StudyReport, VsPhong};
pub use run::{run, study_scene};
pub use timing::TimingStats;

use std::path::PathBuf;

/// Why a study could not be run or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A parameter of [`StudyConfig`] is out of range (see [`StudyConfig::validate`]).
    #[error("invalid study configuration: {0}")]
    InvalidConfig(String),
    /// Two images to compare have different sizes.
    #[error("image sizes differ: the reference has {reference} pixels, the candidate {candidate}")]
    SizeMismatch {
        /// Pixels of the reference.
        reference: usize,
        /// Pixels of the candidate (or of its coverage mask).
        candidate: usize,
    },
    /// The renderer refused a candidate.
    #[error("rendering {candidate} failed")]
    Render {
        /// The candidate, as `technique/mesh/n=…/power`.
        candidate: String,
        /// The renderer's error.
        #[source]
        source: phong_raster::RenderError,
    },
    /// The reference image could not be ray-cast (the camera was rejected).
    #[error("the reference image could not be ray-cast")]
    Reference,
    /// A file or directory could not be written.
    #[error("writing {}", path.display())]
    Io {
        /// The path that failed.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// An output file could not be written (the message names it and says why).
    #[error(transparent)]
    Output(#[from] phong_output::OutputError),
    /// plotters could not draw a plot.
    #[error("drawing plot {name}: {message}")]
    Plot {
        /// The plot's file stem.
        name: String,
        /// plotters' message.
        message: String,
    },
}

/// The examples of the crate's `README.md`, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
