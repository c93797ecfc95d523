//! `parse_mtl` on arbitrary bytes, in both modes: it must not panic, and
//! every material it returns must convert to finite values.
#![no_main]

use libfuzzer_sys::fuzz_target;
use phong_mtl::{Strictness, parse_mtl};

fuzz_target!(|data: &[u8]| {
    for mode in [Strictness::Strict, Strictness::Lenient] {
        let lib = match parse_mtl(data, "fuzz.mtl", mode) {
            Ok(lib) => lib,
            Err(e) => {
                assert!(!e.errors.is_empty(), "an error result has errors");
                let _ = e.to_string();
                e.library
            }
        };
        for m in &lib.materials {
            let (mat, _) = m.to_material();
            assert!(
                mat.ka.is_finite()
                    && mat.kd.is_finite()
                    && mat.ks.is_finite()
                    && mat.ke.is_finite(),
                "finite colours"
            );
            assert!(
                mat.shininess.is_finite() && mat.shininess >= 0.0,
                "finite exponent"
            );
        }
    }
});
