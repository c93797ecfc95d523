//! tobj checks our OBJ geometry on every OBJ file of the project: the shared data
//! (`../shared/data` beside the workspace, present in CI; skipped with a note when
//! absent), this crate's test data, the CLI's test data and built-in scenes. See
//! `common/mod.rs` for the two checks.

use crate::common;

use std::path::Path;

use common::Verdict;
use phong_mtl::{ObjOptions, Strictness, load_obj};

#[test]
fn tobj_agrees_with_our_geometry_on_every_obj_file() {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    let shared = phong_testkit::shared_dir().map(|d| d.join("data"));
    if let Some(shared) = &shared {
        common::walk(shared, &mut files, &["obj"]);
    } else {
        println!("note: ../shared/data not found beside the workspace; only the crates' files");
    }
    for d in [
        "tests/data",
        "../phong-cli/tests/data",
        "../phong-cli/scenes",
    ] {
        common::walk(&here.join(d), &mut files, &["obj"]);
    }
    files.sort();
    assert!(files.len() >= 20, "{} OBJ files found", files.len());
    let (mut accepted, mut agreed, mut skipped, mut refused) = (0, 0, Vec::new(), Vec::new());
    let mut disagreements = Vec::new();
    for path in &files {
        let bytes = std::fs::read(path).expect("readable test file");
        let name = match shared.as_ref().and_then(|s| path.strip_prefix(s).ok()) {
            Some(rel) => format!("shared data: {}", rel.display()),
            None => path
                .strip_prefix(here)
                .unwrap_or(path)
                .display()
                .to_string(),
        };
        for strictness in [Strictness::Lenient, Strictness::Strict] {
            let opts = ObjOptions {
                strictness,
                ..ObjOptions::default()
            };
            let Ok(model) = load_obj(path, &opts) else {
                continue;
            };
            if let Err(e) = common::normalised(&model) {
                disagreements.push(format!("{name} ({strictness:?}): {e}"));
            }
            if strictness == Strictness::Strict {
                continue;
            }
            accepted += 1;
            match common::original(&bytes, &model) {
                Ok(Verdict::Agrees) => agreed += 1,
                Ok(Verdict::Skipped(why)) => skipped.push(format!("{name}: {why}")),
                Ok(Verdict::TobjRefuses(why)) => refused.push(format!("{name}: {why}")),
                Err(e) => disagreements.push(format!("{name}: {e}")),
            }
        }
    }
    println!(
        "{} OBJ files, {accepted} loaded; tobj read {agreed} of them the same way, \
         skipped {} (documented differences), could not read {}:",
        files.len(),
        skipped.len(),
        refused.len()
    );
    for line in skipped.iter().chain(&refused) {
        println!("  {line}");
    }
    assert!(disagreements.is_empty(), "{disagreements:#?}");
    // tobj must really have read most of the files, or the oracle checks nothing.
    assert!(
        agreed * 3 >= accepted * 2,
        "tobj read only {agreed} of {accepted} files"
    );
}
