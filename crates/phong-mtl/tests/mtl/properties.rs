//! Property tests: the parsers never panic, values written with `{}` read
//! back exactly, our reading of well-formed files equals tobj's, and the
//! XYZ conversion matches an f64 reference.

use crate::common;

use glam::{DVec3, Vec3};
use phong_mtl::{
    ColorSpec, ObjError, ObjOptions, Strictness, parse_mtl, parse_obj, xyz_to_linear_srgb,
};
use proptest::prelude::*;

/// A well-formed material: name, Ka, Kd, Ks, Ns, illum, d.
#[derive(Debug, Clone)]
struct Gen {
    name: String,
    ka: [f32; 3],
    kd: [f32; 3],
    ks: [f32; 3],
    ns: f32,
    illum: u32,
    d: f32,
}

fn unit3() -> impl Strategy<Value = [f32; 3]> {
    [0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0]
}

fn material() -> impl Strategy<Value = Gen> {
    (
        "[a-zA-Z_][a-zA-Z0-9_.-]{0,12}",
        unit3(),
        unit3(),
        unit3(),
        0.0f32..=1000.0,
        0u32..=10,
        0.0f32..=1.0,
    )
        .prop_map(|(name, ka, kd, ks, ns, illum, d)| Gen {
            name,
            ka,
            kd,
            ks,
            ns,
            illum,
            d,
        })
}

fn write(ms: &[Gen]) -> String {
    let mut s = String::new();
    for m in ms {
        let c = |v: [f32; 3]| format!("{} {} {}", v[0], v[1], v[2]);
        s += &format!(
            "newmtl {}\nKa {}\nKd {}\nKs {}\nNs {}\nillum {}\nd {}\n\n",
            m.name,
            c(m.ka),
            c(m.kd),
            c(m.ks),
            m.ns,
            m.illum,
            m.d
        );
    }
    s
}

/// Fewer than `max_lines` lines, each a keyword from `kw` followed by up to
/// five arguments from `arg`.
fn soup(
    kw: impl Strategy<Value = &'static str>,
    arg: impl Strategy<Value = String>,
    max_lines: usize,
) -> impl Strategy<Value = String> {
    prop::collection::vec((kw, prop::collection::vec(arg, 0..6)), 0..max_lines).prop_map(|lines| {
        lines
            .into_iter()
            .map(|(k, a)| format!("{k} {}\n", a.join(" ")))
            .collect()
    })
}

/// Lines that look like MTL: known keywords with random arguments.
fn mtl_soup() -> impl Strategy<Value = String> {
    let kw = prop::sample::select(vec![
        "newmtl",
        "Ka",
        "Kd",
        "Ks",
        "Ke",
        "Tf",
        "Ns",
        "Ni",
        "d",
        "Tr",
        "illum",
        "sharpness",
        "map_Kd",
        "bump",
        "refl",
        "map_aat",
        "KD",
        "#",
        "spectral",
        "xyz",
        "-halo",
        "-s",
        "-o",
        "-mm",
        "-bm",
        "-type",
        "-clamp",
        "on",
        "sphere",
        "\\",
    ]);
    let arg = prop_oneof![
        kw.clone().prop_map(str::to_owned),
        any::<f32>().prop_map(|f| f.to_string()),
        (-20i64..20).prop_map(|i| i.to_string()),
        "[ -~]{0,6}",
    ];
    soup(kw, arg, 30)
}

/// Lines that look like OBJ.
fn obj_soup() -> impl Strategy<Value = String> {
    let kw = prop::sample::select(vec![
        "v", "vn", "vt", "f", "s", "usemtl", "mtllib", "o", "g", "l", "p", "\\", "#",
    ]);
    let arg = prop_oneof![
        (-8i64..8).prop_map(|i| i.to_string()),
        ((-8i64..8), (-8i64..8)).prop_map(|(a, b)| format!("{a}//{b}")),
        ((-8i64..8), (-8i64..8), (-8i64..8)).prop_map(|(a, b, c)| format!("{a}/{b}/{c}")),
        any::<f32>().prop_map(|f| f.to_string()),
        "[ -~]{0,5}",
    ];
    soup(kw, arg, 40)
}

/// Valid OBJ files: random vertices and faces with in-range indices
/// (absolute or relative), so that every case reaches tobj.
fn valid_obj() -> impl Strategy<Value = String> {
    (3usize..12)
        .prop_flat_map(|nv| {
            let v = prop::collection::vec([-1e3f32..1e3, -1e3f32..1e3, -1e3f32..1e3], nv);
            let f =
                prop::collection::vec(prop::collection::vec((0..nv, any::<bool>()), 3..7), 1..10);
            (v, f)
        })
        .prop_map(|(v, f)| {
            let mut s = String::new();
            for p in &v {
                s += &format!("v {} {} {}\n", p[0], p[1], p[2]);
            }
            for face in f {
                s.push('f');
                for (i, rel) in face {
                    if rel {
                        s += &format!(" -{}", v.len() - i);
                    } else {
                        s += &format!(" {}", i + 1);
                    }
                }
                s.push('\n');
            }
            s
        })
}

fn tiny_mtl(_: &str) -> std::io::Result<Vec<u8>> {
    Ok(b"newmtl a\nKd 1 0 0\nnewmtl b\nKd 0\n".to_vec())
}

/// Per channel, the f32 product may differ from the f64 one by the
/// rounding of three products and two sums: |error| ≤ 4·ε·Σⱼ|mᵢⱼ·xⱼ|
/// (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1), plus
/// the rounding of the f32 matrix entries, ε/2 each, covered by using 4ε.
const XYZ_ERROR_EPS_FACTOR: f64 = 4.0;

const M64: [[f64; 3]; 3] = [
    [3.240_454_2, -1.537_138_5, -0.498_531_4],
    [-0.969_266, 1.876_010_8, 0.041_556],
    [0.055_643_4, -0.204_025_9, 1.057_225_2],
];

proptest! {
    #[test]
    fn mtl_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        for mode in [Strictness::Strict, Strictness::Lenient] {
            if let Ok(lib) = parse_mtl(&bytes, "fuzz.mtl", mode) {
                for m in &lib.materials {
                    let (mat, _) = m.to_material();
                    prop_assert!(mat.ka.is_finite() && mat.kd.is_finite() && mat.ks.is_finite(), "finite");
                    prop_assert!(mat.shininess.is_finite(), "finite n");
                }
            }
        }
    }

    #[test]
    fn mtl_like_text_never_panics_and_errors_point_into_the_file(text in mtl_soup()) {
        let lines = text.lines().count() as u32;
        match parse_mtl(text.as_bytes(), "soup.mtl", Strictness::Lenient) {
            Ok(lib) => {
                for m in &lib.materials {
                    let (mat, _) = m.to_material();
                    prop_assert!(mat.kd.min_element() >= 0.0 && mat.kd.is_finite(), "kd {:?}", mat.kd);
                    prop_assert!(mat.shininess >= 0.0 && mat.shininess.is_finite(), "n");
                }
            }
            Err(e) => {
                for d in e.errors.iter().filter_map(|e| e.diagnostic()) {
                    prop_assert!(d.line >= 1 && d.line <= lines.max(1), "line {} of {lines}", d.line);
                    prop_assert!(d.to_string().starts_with("soup.mtl:"), "{d}");
                }
            }
        }
    }

    #[test]
    fn obj_like_text_never_panics(text in obj_soup()) {
        for strictness in [Strictness::Strict, Strictness::Lenient] {
            let opts = ObjOptions { strictness, ..ObjOptions::default() };
            let result = parse_obj(text.as_bytes(), "soup.obj", &opts, tiny_mtl);
            prop_assert!(!matches!(result, Err(ObjError::Geometry { .. })), "{:?}", result.err());
            if let Ok(m) = result {
                // tobj must agree with our reading of every file we accept.
                if let Err(e) = common::normalised(&m) {
                    return Err(TestCaseError::fail(e));
                }
                let n = m.positions.len() as u32;
                prop_assert!(m.triangles.iter().flatten().all(|&i| i < n), "indices in range");
                prop_assert!(m.positions.iter().all(|p| p.is_finite()), "finite positions");
                prop_assert_eq!(m.smoothing_groups.len(), m.triangles.len(), "one group per triangle");
                let covered: u32 = m.runs.iter().map(|r| r.count).sum();
                prop_assert_eq!(covered as usize, m.triangles.len(), "runs cover the triangles");
            }
        }
    }

    #[test]
    fn valid_obj_loads_and_agrees_with_tobj(text in valid_obj()) {
        let m = parse_obj(text.as_bytes(), "valid.obj", &ObjOptions::default(), tiny_mtl)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let faces: Vec<Vec<u32>> = text
            .lines()
            .filter(|l| l.starts_with('f'))
            .map(|l| {
                l.split_whitespace()
                    .skip(1)
                    .map(|t| {
                        let i: i64 = t.parse().unwrap_or(1);
                        if i < 0 { (m.positions.len() as i64 + i) as u32 } else { (i - 1) as u32 }
                    })
                    .collect()
            })
            .collect();
        let fan: Vec<[u32; 3]> = faces
            .iter()
            .flat_map(|f| (1..f.len() - 1).map(move |i| [f[0], f[i], f[i + 1]]))
            .collect();
        prop_assert_eq!(&m.triangles, &fan, "fan triangulation from the first vertex");
        // tobj reads these files itself: the same triangles, positions bit for bit.
        let verdict = common::original(text.as_bytes(), &m).map_err(TestCaseError::fail)?;
        prop_assert_eq!(verdict, common::Verdict::Agrees, "tobj reads valid files");
        common::normalised(&m).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn obj_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        let _ = parse_obj(&bytes, "fuzz.obj", &ObjOptions::default(), tiny_mtl);
    }

    #[test]
    fn written_values_read_back_exactly(ms in prop::collection::vec(material(), 1..6)) {
        // Unique names, so that strict mode accepts the file.
        let mut ms = ms;
        for (i, m) in ms.iter_mut().enumerate() {
            m.name = format!("{}{i}", m.name);
        }
        let text = write(&ms);
        let lib = parse_mtl(text.as_bytes(), "gen.mtl", Strictness::Strict)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(lib.warnings.is_empty(), "{:?}", lib.warnings);
        prop_assert_eq!(lib.materials.len(), ms.len(), "count");
        for (got, want) in lib.materials.iter().zip(&ms) {
            prop_assert_eq!(&got.name, &want.name, "name");
            prop_assert_eq!(&got.ka, &Some(ColorSpec::Rgb(Vec3::from_array(want.ka))), "Ka");
            prop_assert_eq!(&got.kd, &Some(ColorSpec::Rgb(Vec3::from_array(want.kd))), "Kd");
            prop_assert_eq!(&got.ks, &Some(ColorSpec::Rgb(Vec3::from_array(want.ks))), "Ks");
            prop_assert_eq!(got.ns, Some(want.ns), "Ns");
            prop_assert_eq!(got.illum, Some(want.illum), "illum");
            prop_assert_eq!(got.d.map(|d| d.factor), Some(want.d), "d");
            let (mat, _) = got.to_material();
            prop_assert_eq!(mat.kd, Vec3::from_array(want.kd), "converted Kd");
            prop_assert_eq!(mat.shininess, want.ns, "converted Ns");
        }
    }

    #[test]
    fn same_values_as_tobj_on_well_formed_files(ms in prop::collection::vec(material(), 1..6)) {
        let text = write(&ms);
        let ours = parse_mtl(text.as_bytes(), "gen.mtl", Strictness::Lenient)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let (theirs, _) = tobj::load_mtl_buf(&mut text.as_bytes())
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(ours.materials.len(), theirs.len(), "count");
        for (o, t) in ours.materials.iter().zip(&theirs) {
            prop_assert_eq!(&o.name, &t.name, "name");
            prop_assert_eq!(&o.kd, &t.diffuse.map(|v| ColorSpec::Rgb(Vec3::from_array(v))), "Kd");
            prop_assert_eq!(&o.ka, &t.ambient.map(|v| ColorSpec::Rgb(Vec3::from_array(v))), "Ka");
            prop_assert_eq!(o.ns, t.shininess, "Ns");
            prop_assert_eq!(o.illum, t.illumination_model.map(u32::from), "illum");
            prop_assert_eq!(o.d.map(|d| d.factor), t.dissolve, "d");
        }
    }

    #[test]
    fn xyz_conversion_matches_f64(xyz in unit3()) {
        let got = xyz_to_linear_srgb(Vec3::from_array(xyz));
        let x = DVec3::from_array(xyz.map(f64::from));
        for (i, row) in M64.iter().enumerate() {
            let r = DVec3::from_array(*row);
            let exact = r.dot(x).max(0.0);
            let scale = (r * x).abs().element_sum();
            let bound = XYZ_ERROR_EPS_FACTOR * f64::from(f32::EPSILON) * scale;
            prop_assert!((f64::from(got[i]) - exact).abs() <= bound,
                "channel {i}: {} vs {exact} (bound {bound})", got[i]);
        }
    }
}
