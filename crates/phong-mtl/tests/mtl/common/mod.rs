//! tobj 4.0.5 as a differential oracle for `parse_obj`'s geometry (tests only: the
//! pre-pass is the runtime parser, and tobj costs users nothing).
//!
//! Two checks, both comparing triangle by triangle and corner by corner, positions
//! bit for bit:
//!
//! - [`normalised`]: tobj reads a copy of our reading that holds only `v` lines (our
//!   positions, printed so that they parse back exactly) and `f` lines (our fans
//!   merged back into polygons). It applies to every file we accept, and checks our
//!   fan triangulation and that our numbers are tobj's.
//! - [`original`]: tobj reads the file itself, where it can: our number parsing,
//!   relative indices and triangulation against an independent implementation. It is
//!   skipped where tobj is documented to differ (`docs/mtl-files.md`): a `w` weight
//!   (tobj divides by it) and `l` polylines (tobj turns them into triangles).

#![allow(dead_code, reason = "each test file uses part of the oracle")]

use std::collections::HashMap;
use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};

use phong_mtl::ObjModel;

/// What [`original`] concluded, when it is no disagreement.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Verdict {
    /// tobj read the file and agrees with us.
    Agrees,
    /// tobj cannot read the file (an error or a panic): nothing to compare.
    TobjRefuses(String),
    /// The file uses a feature tobj reads differently, on purpose (documented).
    Skipped(&'static str),
}

/// How the tests have tobj read an OBJ file: positions with their own indices,
/// polygons triangulated, points and lines ignored (as `parse_obj` reads them).
#[allow(
    clippy::needless_update,
    reason = "tobj's cargo features, which other crates may enable, add fields"
)]
pub(crate) fn tobj_options() -> tobj::LoadOptions {
    tobj::LoadOptions {
        single_index: false,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..tobj::LoadOptions::default()
    }
}

fn tobj_triangles(bytes: &[u8]) -> Result<Vec<[[u32; 3]; 3]>, String> {
    let options = tobj_options();
    let result = catch_unwind(AssertUnwindSafe(|| {
        tobj::load_obj_buf(&mut &bytes[..], &options, |_| {
            Ok((Vec::new(), HashMap::new()))
        })
    }))
    .map_err(|_| "tobj panicked".to_owned())?;
    let (models, _) = result.map_err(|e| format!("tobj: {e}"))?;
    let mut out = Vec::new();
    for m in &models {
        let mesh = &m.mesh;
        for t in mesh.indices.chunks(3) {
            let mut tri = [[0; 3]; 3];
            for (j, &i) in t.iter().enumerate() {
                let i = i as usize;
                let p = mesh
                    .positions
                    .get(3 * i..3 * i + 3)
                    .ok_or_else(|| format!("tobj index {i} out of its positions"))?;
                tri[j] = [p[0].to_bits(), p[1].to_bits(), p[2].to_bits()];
            }
            out.push(tri);
        }
    }
    Ok(out)
}

fn ours(model: &ObjModel) -> Vec<[[u32; 3]; 3]> {
    model
        .triangles
        .iter()
        .map(|t| t.map(|i| model.positions[i as usize].to_array().map(f32::to_bits)))
        .collect()
}

fn compare(what: &str, ours: &[[[u32; 3]; 3]], theirs: &[[[u32; 3]; 3]]) -> Result<(), String> {
    if ours.len() != theirs.len() {
        return Err(format!(
            "{what}: {} triangles, tobj {}",
            ours.len(),
            theirs.len()
        ));
    }
    for (k, (a, b)) in ours.iter().zip(theirs).enumerate() {
        if a != b {
            let f = |t: &[[u32; 3]; 3]| t.map(|p| p.map(f32::from_bits));
            return Err(format!(
                "{what}: triangle {k}: ours {:?}, tobj {:?}",
                f(a),
                f(b)
            ));
        }
    }
    Ok(())
}

/// The `v`/`f` text of our reading: one `v` per position (`{:?}` of an f32 is the
/// shortest text that parses back exactly), consecutive fan triangles
/// `(a b c) (a c d) …` merged back into one polygon `f a b c d …`.
pub(crate) fn normalised_text(model: &ObjModel) -> String {
    let mut text = String::new();
    for p in &model.positions {
        let _ = writeln!(text, "v {:?} {:?} {:?}", p.x, p.y, p.z);
    }
    let mut polygon: Vec<u32> = Vec::new();
    let flush = |polygon: &mut Vec<u32>, text: &mut String| {
        if !polygon.is_empty() {
            text.push('f');
            for i in polygon.drain(..) {
                let _ = write!(text, " {}", i + 1);
            }
            text.push('\n');
        }
    };
    for t in &model.triangles {
        let continues = polygon.len() >= 3 && polygon[0] == t[0] && polygon.last() == Some(&t[1]);
        if continues {
            polygon.push(t[2]);
        } else {
            flush(&mut polygon, &mut text);
            polygon.extend_from_slice(t);
        }
    }
    flush(&mut polygon, &mut text);
    text
}

/// tobj on [`normalised_text`] gives our triangles, bit for bit.
///
/// # Errors
/// The first difference, or tobj's error on the copy (which it must always read).
pub(crate) fn normalised(model: &ObjModel) -> Result<(), String> {
    let theirs = tobj_triangles(normalised_text(model).as_bytes())?;
    compare("normalised copy", &ours(model), &theirs)
}

/// tobj on the original `bytes` of `model`'s file gives our triangles, bit for bit,
/// wherever it reads the file and is not documented to read it differently.
///
/// # Errors
/// The first difference when both read the file.
pub(crate) fn original(bytes: &[u8], model: &ObjModel) -> Result<Verdict, String> {
    let said = |statement: &str| model.warnings.iter().any(|w| w.statement == statement);
    if said("v (w)") {
        return Ok(Verdict::Skipped("a `w` weight: tobj divides by it"));
    }
    if said("l") {
        return Ok(Verdict::Skipped(
            "`l` polylines: tobj makes triangles of them",
        ));
    }
    match tobj_triangles(bytes) {
        Err(e) => Ok(Verdict::TobjRefuses(e)),
        Ok(theirs) => compare("original file", &ours(model), &theirs).map(|()| Verdict::Agrees),
    }
}

/// Every file below `dir` (recursively) whose extension is one of `exts`,
/// compared without regard to ASCII case; a missing folder adds nothing.
pub(crate) fn walk(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>, exts: &[&str]) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            walk(&p, out, exts);
        } else if p
            .extension()
            .is_some_and(|e| exts.iter().any(|x| e.eq_ignore_ascii_case(x)))
        {
            out.push(p);
        }
    }
}
