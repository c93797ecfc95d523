//! `parse_obj` on arbitrary bytes; the same bytes also serve as the `.mtl`
//! file of any `mtllib`, so both parsers see them. It must not panic, and a
//! model it returns must be consistent.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong_mtl::{ObjOptions, Strictness, parse_obj};

fuzz_target!(|data: &[u8]| {
    for strictness in [Strictness::Strict, Strictness::Lenient] {
        let opts = ObjOptions {
            strictness,
            ..ObjOptions::default()
        };
        if let Ok(m) = parse_obj(data, "fuzz.obj", &opts, |_| Ok(data.to_vec())) {
            let n = m.positions.len();
            assert!(
                m.triangles.iter().flatten().all(|&i| (i as usize) < n),
                "indices in range"
            );
            assert!(
                m.positions.iter().all(|p| p.is_finite()),
                "finite positions"
            );
            assert_eq!(m.normal_indices.len(), m.triangles.len(), "per triangle");
            assert_eq!(m.smoothing_groups.len(), m.triangles.len(), "per triangle");
            let covered: u64 = m.runs.iter().map(|r| u64::from(r.count)).sum();
            assert_eq!(
                covered,
                m.triangles.len() as u64,
                "runs cover the triangles"
            );
        }
    }
});
