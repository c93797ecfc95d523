//! Writing the report's files: CSV, Markdown and SVG plots, each atomically.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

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
/// Each file is written to `NAME.tmp` in the same directory, flushed to disk and
/// renamed over `NAME`, so a reader never sees a half-written file and an
/// interrupted run leaves the previous version in place.
///
/// # Errors
/// [`StudyError::Io`] with the path that could not be created, written or renamed;
/// [`StudyError::Plot`] if a plot cannot be drawn.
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
        write_atomically(&dir.join(name), text.as_bytes())?;
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same directory and a rename.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), StudyError> {
    let mut tmp = PathBuf::from(path);
    let mut file_name = path.file_name().unwrap_or_default().to_os_string();
    file_name.push(".tmp");
    tmp.set_file_name(file_name);
    let io = |p: &Path| {
        let p = p.to_path_buf();
        move |source| StudyError::Io { path: p, source }
    };
    let mut f = fs::File::create(&tmp).map_err(io(&tmp))?;
    f.write_all(bytes).map_err(io(&tmp))?;
    f.sync_all().map_err(io(&tmp))?;
    drop(f);
    fs::rename(&tmp, path).map_err(io(path))
}
