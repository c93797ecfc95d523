//! The scene-file parser on arbitrary bytes, with a resolver that serves two small
//! fixed files (`m.obj`, which names `m.mtl`, and `m.mtl`) and nothing else. It must
//! not panic; an error must name the file and be located inside the text; a scene it
//! accepts must build into a consistent renderer scene and survive `save` then `parse`
//! unchanged.
#![no_main]

use std::io;
use std::path::Path;

use libfuzzer_sys::fuzz_target;
use phong_scene::{MeshSpec, SceneFile};

const OBJ: &[u8] = b"mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\nvn 0 0 1\n\
                     usemtl a\nf 1//1 2//1 3//1\nusemtl nope\nf 2 4 3\n";
const MTL: &[u8] = b"newmtl a\nKa 0.1 0.1 0.1\nKd 0.6 0.2 0.2\nKs 0.4 0.4 0.4\nNs 30\n";

/// Triangles above which a generated mesh is not built: the parser allows 2^25, which
/// takes seconds; the building code is the same for every size.
const MAX_FUZZ_TRIANGLES: u64 = 50_000;

fn serve(path: &Path) -> io::Result<Vec<u8>> {
    match path.to_str() {
        Some("m.obj") => Ok(OBJ.to_vec()),
        Some("m.mtl") => Ok(MTL.to_vec()),
        _ => Err(io::Error::new(io::ErrorKind::NotFound, "not served")),
    }
}

fn triangles(mesh: &MeshSpec) -> u64 {
    match *mesh {
        MeshSpec::Icosphere { level } => 20u64 << (2 * level.min(20)),
        MeshSpec::UvSphere { rings, segments } => {
            2 * u64::from(segments) * u64::from(rings.saturating_sub(1))
        }
        _ => 2,
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let file = match SceneFile::parse(text, "fuzz.json", Path::new("")) {
        Ok(file) => file,
        Err(e) => {
            assert!(e.to_string().starts_with("fuzz.json: "), "names the file");
            if let Some(l) = e.location() {
                assert!(l.line >= 1 && l.column >= 1, "1-based");
                // The end of a text that ends in a newline is on the line after the last.
                assert!(l.line <= text.lines().count() + 1, "inside the text");
            }
            return;
        }
    };

    // What is saved reads back to the same scene.
    let saved = phong_scene::save(&file);
    let again = SceneFile::parse(&saved, "fuzz.json", Path::new("")).expect("saved text parses");
    assert_eq!(again, file, "save then parse is the identity");

    let total: u64 = file.objects.iter().map(|o| triangles(&o.mesh)).sum();
    if total > MAX_FUZZ_TRIANGLES {
        return;
    }
    let objects = file.objects.len();
    match file.build(None, serve) {
        Ok(loaded) => {
            assert_eq!(loaded.scene.meshes.len(), objects, "one mesh per object");
            assert_eq!(loaded.objects.len(), objects, "one report per object");
            let materials = loaded.scene.materials.len();
            for mesh in &loaded.scene.meshes {
                assert!(
                    mesh.runs.iter().all(|r| (r.material as usize) < materials),
                    "material indices in range"
                );
                let n = mesh.positions.len();
                assert!(
                    mesh.triangles.iter().flatten().all(|&i| (i as usize) < n),
                    "vertex indices in range"
                );
            }
        }
        Err(e) => {
            assert!(e.to_string().starts_with("fuzz.json: "), "names the file");
            assert!(e.key.is_some(), "a build error names its key");
        }
    }
});
