//! `phong study`: the speed-against-error study and its tables and plots.

use super::*;

/// `phong study`: `phong_study::run` with the full or quick configuration, then its writers.
pub(super) fn study(a: &StudyArgs) -> Result<()> {
    if a.out.exists() && !a.out.is_dir() {
        bail!("{}: not a folder", a.out.display());
    }
    let config = if a.quick {
        phong_study::StudyConfig::quick()
    } else {
        phong_study::StudyConfig::full()
    };
    let spinner = Progress::spinner("study", interactive(a.quiet));
    let report = phong_study::run(&config, &mut |line| spinner.set_message(line))
        .map_err(|e| anyhow!("study: {e}"))?;
    spinner.finish();
    phong_study::write_outputs(&report, &a.out).map_err(|e| match e {
        // Names the file and the reason already.
        phong_study::StudyError::Output(e) => anyhow::Error::new(e),
        e => anyhow!("{}: {e}", a.out.display()),
    })?;
    let names = phong_study::output_names(&report);
    say(
        a.quiet,
        &format!(
            "wrote {} files to {}: {}",
            names.len(),
            a.out.display(),
            names.join(", ")
        ),
    );
    Ok(())
}
