//! Every file of the project's shared test data (`../shared/data` beside the
//! workspace, present in CI): it loads or fails with a clear message, and
//! where tobj 4.0.5 reads an `.mtl` file without failing, both parsers agree.
//!
//! Outside CI the test is skipped (with a note) when the shared data is
//! absent; in CI (`CI` set to `true` or `1`, as `.ci/run` does) a missing
//! folder is a failure, since CI always has it. It writes the table of `docs/mtl-files.md` to
//! `target/tmp/mtl-files-table.md`.

use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use phong_mtl::{ColorSpec, MapKind, MtlLibrary, ObjOptions, Strictness, load_obj, parse_mtl};

fn shared_data() -> Option<PathBuf> {
    let p = phong_testkit::shared_dir()?.join("data");
    p.is_dir().then_some(p)
}

/// Whether the tests run in CI, where the shared data must be present.
fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

type TobjMtl = Result<Vec<tobj::Material>, String>;

fn tobj_mtl(bytes: &[u8]) -> TobjMtl {
    match catch_unwind(AssertUnwindSafe(|| tobj::load_mtl_buf(&mut &bytes[..]))) {
        Ok(Ok((m, _))) => Ok(m),
        Ok(Err(e)) => Err(format!("error: {e}")),
        Err(_) => Err("panics".to_owned()),
    }
}

fn tobj_obj(path: &Path) -> (String, Option<usize>) {
    let opts = crate::common::tobj_options();
    match catch_unwind(|| tobj::load_obj(path, &opts)) {
        Ok(Ok((models, mats))) => {
            let tris: usize = models.iter().map(|m| m.mesh.indices.len() / 3).sum();
            let text = match mats {
                Ok(m) => format!("{tris} triangles, {} materials", m.len()),
                Err(e) => format!("{tris} triangles, materials: {e}"),
            };
            (text, Some(tris))
        }
        Ok(Err(e)) => (format!("error: {e}"), None),
        Err(_) => ("panics".to_owned(), None),
    }
}

fn rgb(c: &Option<ColorSpec>) -> Option<[f32; 3]> {
    match c {
        Some(ColorSpec::Rgb(v)) => Some(v.to_array()),
        _ => None,
    }
}

/// Differences between our reading and tobj's, minus those documented in
/// `docs/mtl-files.md` (keywords in non-standard case, statements tobj does
/// not know, texture options tobj folds into the file name, lenient clamping).
fn differences(ours: &MtlLibrary, theirs: &[tobj::Material]) -> Vec<String> {
    let mut d = Vec::new();
    if ours.materials.len() != theirs.len() {
        d.push(format!(
            "{} materials vs tobj's {}",
            ours.materials.len(),
            theirs.len()
        ));
        return d;
    }
    let respelled = |kw: &str| {
        ours.warnings.iter().any(|w| {
            w.statement.eq_ignore_ascii_case(kw) && w.message.contains("spells this keyword")
        })
    };
    for (m, t) in ours.materials.iter().zip(theirs) {
        if m.name != t.name {
            d.push(format!("name {:?} vs {:?}", m.name, t.name));
        }
        for (kw, a, b) in [
            ("Ka", rgb(&m.ka), t.ambient),
            ("Kd", rgb(&m.kd), t.diffuse),
            ("Ks", rgb(&m.ks), t.specular),
            ("Ke", rgb(&m.ke), t.emissive),
        ] {
            let clamped = matches!((a, b), (Some(a), Some(b)) if a.iter().zip(&b).all(|(x, y)| x == y || (*y < 0.0 && *x == 0.0)));
            if a != b && !clamped && !(b.is_none() && respelled(kw)) {
                d.push(format!("{}: {kw} {a:?} vs {b:?}", m.name));
            }
        }
        let ns_ok =
            m.ns == t.shininess || matches!((m.ns, t.shininess), (Some(0.0), Some(y)) if y < 0.0);
        if !ns_ok {
            d.push(format!("{}: Ns {:?} vs {:?}", m.name, m.ns, t.shininess));
        }
        if m.ni != t.optical_density {
            d.push(format!(
                "{}: Ni {:?} vs {:?}",
                m.name, m.ni, t.optical_density
            ));
        }
        if m.d.map(|x| x.factor) != t.dissolve {
            d.push(format!("{}: d {:?} vs {:?}", m.name, m.d, t.dissolve));
        }
        if m.illum != t.illumination_model.map(u32::from) {
            d.push(format!(
                "{}: illum {:?} vs {:?}",
                m.name, m.illum, t.illumination_model
            ));
        }
        for (kind, theirs) in [
            (MapKind::Ambient, &t.ambient_texture),
            (MapKind::Diffuse, &t.diffuse_texture),
            (MapKind::Specular, &t.specular_texture),
            (MapKind::Bump, &t.normal_texture),
            (MapKind::Shininess, &t.shininess_texture),
            (MapKind::Dissolve, &t.dissolve_texture),
        ] {
            let ours = m.map(kind);
            let ok = match (ours, theirs) {
                (None, None) => true,
                (Some(o), Some(t)) => {
                    if o.options == Default::default() {
                        o.file == *t
                    } else {
                        t.contains(o.file.as_str())
                    }
                }
                _ => false,
            };
            if !ok {
                d.push(format!(
                    "{}: {kind:?} map {:?} vs {theirs:?}",
                    m.name,
                    ours.map(|o| &o.file)
                ));
            }
        }
        // Every statement tobj did not know is one we read, or one we kept
        // as unknown.
        for key in t.unknown_param.keys() {
            let ours_unknown = m.unknown.iter().any(|u| &u.keyword == key);
            let known_to_us = [
                "Tr", "Tf", "Kt", "sharpness", "map_aat", "map_Ke", "disp", "decal", "refl",
            ]
            .contains(&key.as_str())
                || respelled(key)
                // tobj reads a comment without a blank after `#` as a statement.
                || key.starts_with('#');
            if !ours_unknown && !known_to_us {
                d.push(format!("{}: tobj kept unknown {key:?}, we did not", m.name));
            }
        }
    }
    d
}

fn summarize_lib(lib: &MtlLibrary) -> String {
    let names: Vec<&str> = lib.materials.iter().map(|m| m.name.as_str()).collect();
    let mut s = format!("{} ({})", lib.materials.len(), names.join(", "));
    if s.len() > 60 {
        s = format!("{}", lib.materials.len());
    }
    s
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', "<br>")
}

#[test]
fn every_shared_file_loads_or_fails_clearly() {
    let Some(root) = shared_data() else {
        assert!(
            !in_ci(),
            "../shared/data not found beside the workspace, and CI always has it"
        );
        println!("note: ../shared/data not found beside the workspace; skipped");
        return;
    };
    let mut files = Vec::new();
    crate::common::walk(&root.join("mtl-cases"), &mut files, &["mtl", "obj"]);
    crate::common::walk(&root.join("models"), &mut files, &["mtl", "obj"]);
    files.sort();
    assert!(files.len() > 100, "shared data has {} files", files.len());
    let mut table =
        String::from("| file | ours (lenient) | strict | tobj 4.0.5 |\n|---|---|---|---|\n");
    let mut compared = 0;
    // tobj's panics are expected (and recorded in the table): keep them quiet.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut mismatches = Vec::new();
    let prefix = format!("{}/", root.display());
    for path in &files {
        let name = path
            .strip_prefix(&root)
            .unwrap_or(path)
            .display()
            .to_string();
        let rel_dir = Path::new(&name)
            .parent()
            .map(|p| format!("{}/", p.display()))
            .unwrap_or_default();
        let strip = |s: String| s.replace(&prefix, "").replace(&rel_dir, "");
        let is_mtl = path.extension().is_some_and(|e| e == "mtl");
        let (ours, strict, theirs) = if is_mtl {
            let bytes = std::fs::read(path).expect("readable test file");
            let lenient = parse_mtl(&bytes, &name, Strictness::Lenient);
            let strict = parse_mtl(&bytes, &name, Strictness::Strict);
            let tobj = tobj_mtl(&bytes);
            let ours = match &lenient {
                Ok(lib) => {
                    let mut s = format!("{} materials", summarize_lib(lib));
                    for w in &lib.warnings {
                        let _ = write!(
                            s,
                            "\nwarning: {}",
                            w.to_string().trim_start_matches(&format!("{name}:"))
                        );
                    }
                    if let Ok(t) = &tobj {
                        compared += 1;
                        let diff = differences(lib, t);
                        if !diff.is_empty() {
                            mismatches.push(format!("{name}: {diff:?}"));
                        }
                    }
                    s
                }
                Err(e) => {
                    let mut s = String::from("**error**");
                    for er in &e.errors {
                        let _ = write!(
                            s,
                            "\n{}",
                            er.to_string().trim_start_matches(&format!("{name}:"))
                        );
                    }
                    s
                }
            };
            let strict = match &strict {
                Ok(_) => "ok".to_owned(),
                Err(e) => format!("{} error(s)", e.errors.len()),
            };
            let theirs = match tobj {
                Ok(m) => {
                    let same = if lenient.is_ok() {
                        "same values"
                    } else {
                        "reads it"
                    };
                    format!("{} materials, {same}", m.len())
                }
                Err(e) => e,
            };
            (ours, strict, theirs)
        } else {
            let lenient = catch_unwind(|| load_obj(path, &ObjOptions::default()))
                .expect("load_obj never panics");
            let strict = catch_unwind(|| {
                load_obj(
                    path,
                    &ObjOptions {
                        strictness: Strictness::Strict,
                        ..Default::default()
                    },
                )
            })
            .expect("load_obj never panics");
            let ours = match &lenient {
                Ok(m) => {
                    let mut s = format!(
                        "{} triangles, {} materials, {} runs",
                        m.triangles.len(),
                        m.materials.len(),
                        m.runs.len()
                    );
                    for w in m.warnings.iter().take(4) {
                        let _ = write!(s, "\nwarning: {w}");
                    }
                    if m.warnings.len() > 4 {
                        let _ = write!(s, "\n… {} more warnings", m.warnings.len() - 4);
                    }
                    s
                }
                Err(e) => {
                    let msg = e.to_string();
                    let lines: Vec<&str> = msg.lines().collect();
                    let mut s = format!(
                        "**error**\n{}",
                        lines.iter().take(3).copied().collect::<Vec<_>>().join("\n")
                    );
                    if lines.len() > 3 {
                        let _ = write!(s, "\n… {} more", lines.len() - 3);
                    }
                    s
                }
            };
            let strict = match &strict {
                Ok(_) => "ok".to_owned(),
                Err(e) => format!("error ({})", e.to_string().lines().count()),
            };
            let (theirs, their_tris) = tobj_obj(path);
            // Same triangles where both load, except that tobj turns `l`
            // polylines of 3+ points into triangles.
            if let (Ok(m), Some(t)) = (&lenient, their_tris)
                && m.triangles.len() != t
                && !name.ends_with("line-prim.obj")
            {
                mismatches.push(format!(
                    "{name}: {} triangles vs tobj's {t}",
                    m.triangles.len()
                ));
            }
            (ours, strict, theirs)
        };
        let _ = writeln!(
            table,
            "| `{}` | {} | {} | {} |",
            name,
            cell(&strip(ours)),
            cell(&strict),
            cell(&theirs)
        );
    }
    std::panic::set_hook(hook);
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mtl-files-table.md");
    std::fs::write(&out, &table).expect("target/tmp is writable");
    println!(
        "table written to {}; {compared} MTL files compared with tobj",
        out.display()
    );
    assert!(compared > 40, "only {compared} files compared with tobj");
    let doc = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/mtl-files.md");
    let doc = std::fs::read_to_string(&doc).expect("docs/mtl-files.md exists");
    let missing: Vec<_> = files
        .iter()
        .map(|p| p.strip_prefix(&root).unwrap_or(p).display().to_string())
        .filter(|name| !doc.contains(&format!("| `{name}` |")))
        .collect();
    assert!(
        missing.is_empty(),
        "docs/mtl-files.md lacks rows for {missing:?}"
    );
    assert!(
        mismatches.is_empty(),
        "differences from tobj:\n{}",
        mismatches.join("\n")
    );
}
