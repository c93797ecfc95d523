//! `phong check`: render a scene and compare it with another renderer's image of it.

use super::diff::{StoredImage, check_outputs, compare_images, read_image};
use super::*;
use crate::cli::CheckArgs;

/// `phong check`.
pub(super) fn check(a: &CheckArgs) -> Result<()> {
    check_outputs(&a.diff)?;
    if let Some(o) = &a.ours {
        o.check_writable()?;
    }
    let theirs = read_image(&a.theirs)?;
    let input = Input::from_arg(Some(&a.input), DEFAULT_SCENE);
    let model_size = a.frame.size.unwrap_or(FrameSize {
        width: theirs.width,
        height: theirs.height,
    });
    let loaded = load_with(&input, &a.frame, &EdgeArgs::default(), model_size)?;
    warn_all(&loaded.warnings);
    let size = a.frame.size.unwrap_or(frame_size(loaded.file.resolution));
    let opts = options(
        size,
        a.frame.shading.unwrap_or(loaded.file.shading),
        a.frame.specular.unwrap_or(loaded.file.specular),
        &a.frame,
    )?;
    let mut rgba = Vec::new();
    render_rgba(
        &mut None,
        &loaded,
        &opts,
        a.frame.srgb,
        &mut rgba,
        &loaded.file.file,
    )?;
    if let Some(o) = &a.ours {
        o.write(&encode_png(size.width, size.height, &rgba, a.frame.png)?)?;
        say(
            a.frame.quiet,
            &format!("wrote {o} ({}x{})", size.width, size.height),
        );
    }
    let ours = StoredImage::from_rgba8(size.width, size.height, &rgba);
    let name = format!("{} (rendered)", a.input.display());
    compare_images(
        (&name, &ours),
        (&a.theirs.display().to_string(), &theirs),
        &a.diff,
        a.frame.srgb,
        a.frame.quiet,
    )
}
