//! Output files: written whole or not at all.
//!
//! [`write_atomic`] writes to a temporary file in the destination's folder and renames it
//! over the destination, so a reader never sees half a PNG and an interrupted run leaves
//! the old file untouched. [`check_writable`] runs before any rendering, so a typo in
//! `-o` fails in milliseconds rather than after the frame.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// An output path that cannot be written, with the reason.
#[derive(Debug)]
pub struct OutputError {
    /// The path as given.
    pub path: PathBuf,
    /// What went wrong.
    pub message: String,
}

impl std::fmt::Display for OutputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for OutputError {}

/// A short, lower-case reason for an I/O error, prefixed with `what`.
pub(crate) fn describe_io(e: &io::Error, what: &str) -> String {
    let why = match e.kind() {
        io::ErrorKind::NotFound => "no such file or directory".to_owned(),
        io::ErrorKind::PermissionDenied => "permission denied".to_owned(),
        io::ErrorKind::IsADirectory => "is a directory".to_owned(),
        _ => {
            let s = e.to_string();
            // "Read-only file system (os error 30)" → "read-only file system"
            let s = s.split(" (os error").next().unwrap_or(&s).to_owned();
            let mut c = s.chars();
            c.next().map_or(s.clone(), |f| {
                f.to_lowercase().collect::<String>() + c.as_str()
            })
        }
    };
    format!("{what}: {why}")
}

fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn temp_name(path: &Path, tag: &str) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    folder_of(path).join(format!(".{name}.{tag}-{}", std::process::id()))
}

/// Checks that `path` can be written: its folder exists and accepts a new file, and the
/// path itself is not a folder. Creates and removes a probe file.
///
/// # Errors
/// An [`OutputError`] naming the path and the reason.
pub fn check_writable(path: &Path) -> Result<(), OutputError> {
    let fail = |message: String| OutputError {
        path: path.to_path_buf(),
        message,
    };
    if path.as_os_str().is_empty() {
        return Err(fail("empty output path".into()));
    }
    if path.is_dir() {
        return Err(fail(
            "is a directory; give a file name such as out.png".into(),
        ));
    }
    let folder = folder_of(path);
    if !folder.is_dir() {
        return Err(fail(format!(
            "cannot write the output: folder {} does not exist",
            folder.display()
        )));
    }
    let probe = temp_name(path, "probe");
    match fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
    {
        Ok(f) => {
            drop(f);
            let _ = fs::remove_file(&probe);
        }
        Err(e) => return Err(fail(describe_io(&e, "cannot write the output"))),
    }
    if path.exists() {
        // Renaming over a read-only file works on Unix; refuse it so `chmod -w` protects.
        let ro = fs::metadata(path)
            .map(|m| m.permissions().readonly())
            .unwrap_or(false);
        if ro {
            return Err(fail(
                "cannot write the output: the file is read-only".into(),
            ));
        }
    }
    Ok(())
}

/// Writes `bytes` to `path` through a temporary file in the same folder, then renames it.
///
/// # Errors
/// An [`OutputError`]; the temporary file is removed and `path` is left as it was.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let fail = |e: &io::Error, what: &str| OutputError {
        path: path.to_path_buf(),
        message: describe_io(e, what),
    };
    let tmp = temp_name(path, "part");
    let result = (|| {
        let mut f = fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        Ok(())
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(fail(&e, "cannot write the output"));
    }
    if let Err(e) = fs::rename(&tmp, path) {
        let _ = fs::remove_file(&tmp);
        return Err(fail(&e, "cannot replace the output"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("phong-cli-output-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).expect("temp dir");
        d
    }

    #[test]
    fn writes_whole_and_leaves_no_temporary() {
        let d = scratch("whole");
        let p = d.join("a.png");
        write_atomic(&p, b"first").expect("write");
        write_atomic(&p, b"second").expect("overwrite");
        assert_eq!(fs::read(&p).expect("read back"), b"second", "content");
        let names: Vec<_> = fs::read_dir(&d)
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names.len(), 1, "no temporary left: {names:?}");
        let _ = fs::remove_dir_all(&d);
    }

    #[test]
    fn refuses_missing_folders_and_directories() {
        let d = scratch("refuse");
        let e = check_writable(&d.join("no/such/dir/a.png")).expect_err("missing folder");
        assert!(e.message.contains("does not exist"), "{e}");
        let e = check_writable(&d).expect_err("a directory");
        assert!(e.message.contains("is a directory"), "{e}");
        assert!(
            check_writable(&d.join("ok.png")).is_ok(),
            "a new file in an existing folder"
        );
        assert!(!d.join("ok.png").exists(), "the check creates nothing");
        let e = write_atomic(&d.join("no/a.png"), b"x").expect_err("missing folder");
        assert!(e.message.contains("no such file"), "{e}");
        let _ = fs::remove_dir_all(&d);
    }
}
