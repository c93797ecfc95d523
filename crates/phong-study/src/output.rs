//! Writing the report's files: CSV, Markdown and SVG plots, each through `phong-output`.

use std::fs;
use std::path::Path;

use phong_output::Destination;

use crate::StudyError;
use crate::plot::{error_vs_time_svg, error_vs_triangles_svg};
use crate::report::StudyReport;

/// Names of the files [`write_outputs`] writes into its directory, in order:
/// `study.csv`, `study.md`, then `error-vs-time-n{n}.svg` and
/// `error-vs-triangles-n{n}.svg` for every exponent `n` of the configuration.
pub fn output_names(report: &StudyReport) -> Vec<String> {
    let mut names = vec!["study.csv".to_owned(), "study.md".to_owned()];
    for n in &report.config.shininess {
        names.push(format!("error-vs-time-n{n}.svg"));
        names.push(format!("error-vs-triangles-n{n}.svg"));
    }
    names
}

/// Writes the CSV ([`StudyReport::to_csv`]), the Markdown tables
/// ([`StudyReport::to_markdown`]) and the plots ([`error_vs_time_svg`],
/// [`error_vs_triangles_svg`]) into `dir`, creating it if needed; the file
/// names are those of [`output_names`].
///
/// Each file is written by [`phong_output::write`]: a regular file is written to a
/// temporary file in the same directory, flushed to disk and renamed over `NAME`, so a
/// reader never sees a half-written file and an interrupted run leaves the previous
/// version in place; a symbolic link is followed (it stays a link) and a named pipe is
/// written directly.
///
/// # Errors
/// [`StudyError::Io`] if `dir` cannot be created; [`StudyError::Output`] naming the file
/// that cannot be written and why; [`StudyError::Plot`] if a plot cannot be drawn.
pub fn write_outputs(report: &StudyReport, dir: &Path) -> Result<(), StudyError> {
    fs::create_dir_all(dir).map_err(|source| StudyError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let names = output_names(report);
    let mut contents = vec![report.to_csv(), report.to_markdown()];
    for &n in &report.config.shininess {
        contents.push(error_vs_time_svg(report, n)?);
        contents.push(error_vs_triangles_svg(report, n)?);
    }
    for (name, text) in names.iter().zip(&contents) {
        Destination::file(dir.join(name)).write(text.as_bytes())?;
    }
    Ok(())
}
