//! Measures the accuracy of the `f32` functions on hard inputs against an
//! `f64` reference, next to glam's equivalent and the textbook formula.
//! Prints the Markdown rows used in `docs/math-accuracy-and-speed.md`.
//!
//! `cargo run --release -p phong-math --example accuracy`

use phong_math::glam::{DVec3, Vec3};

/// The same seeded inputs on every run.
use phong_testkit::SplitMix64 as Rng;

const TRIALS: usize = 20_000;

/// Worst error in units of ε = `f32::EPSILON`, and how many results were
/// unusable (NaN, infinite, zero where a direction exists).
#[derive(Default)]
struct Stat {
    worst: f64,
    failed: usize,
}

impl Stat {
    fn add(&mut self, got: Option<Vec3>, exact: DVec3) {
        match got {
            Some(v) if v.is_finite() && v != Vec3::ZERO => {
                let e = (v.as_dvec3() - exact).abs().max_element() / f64::from(f32::EPSILON);
                self.worst = self.worst.max(e);
            }
            _ => self.failed += 1,
        }
    }
    /// Error in ulps of the exact value rounded to `f32`.
    fn add_scalar(&mut self, got: f32, exact: f64) {
        if got.is_finite() {
            let e = exact as f32;
            let ulp = f64::from(f32::from_bits(e.to_bits() + 1)) - f64::from(e);
            self.worst = self.worst.max((f64::from(got) - exact).abs() / ulp);
        } else {
            self.failed += 1;
        }
    }
    fn cell(&self, unit: &str) -> String {
        let worst = if self.worst < 100.0 {
            format!("{:.2}", self.worst)
        } else {
            format!("{:.1e}", self.worst)
        };
        if self.failed == 0 {
            format!("{worst} {unit}")
        } else {
            format!("{worst} {unit}, {} failed", self.failed)
        }
    }
}

fn row(case: &str, cells: &[(&str, &Stat, &str)]) {
    let cells: Vec<String> = cells
        .iter()
        .map(|(name, s, unit)| format!("{name}: {}", s.cell(unit)))
        .collect();
    println!("| {case} | {} |", cells.join(" | "));
}

fn normalize(r: &mut Rng) {
    let (mut ours, mut glam, mut glam_try) = (Stat::default(), Stat::default(), Stat::default());
    for _ in 0..TRIALS {
        let v = (r.unit() * 10f64.powf(r.next_f64() * 76.0 - 38.0)).as_vec3();
        if v == Vec3::ZERO || !v.is_finite() {
            continue;
        }
        let exact = v.as_dvec3().normalize();
        ours.add(phong_math::normalize(v), exact);
        glam.add(Some(v.normalize()), exact);
        glam_try.add(v.try_normalize(), exact);
    }
    row(
        "normalize, \\|v\\| in 1e-38..1e38",
        &[
            ("phong", &ours, "ε"),
            ("glam normalize", &glam, "ε"),
            ("glam try_normalize", &glam_try, "ε"),
        ],
    );
}

fn reference_normal(t: [Vec3; 3]) -> DVec3 {
    let [a, b, c] = t.map(|v| v.as_dvec3());
    (b - a).cross(c - a).normalize()
}

/// Builds one random triangle of a test family.
type MakeTriangle = dyn Fn(&mut Rng) -> [Vec3; 3];

fn triangle_normal(r: &mut Rng) {
    let cases: [(&str, Box<MakeTriangle>); 4] = [
        (
            "triangle_normal, random in [−1,1]³",
            Box::new(|r: &mut Rng| {
                [r.unit(), r.unit(), r.unit()].map(|v| (v * r.next_f64()).as_vec3())
            }),
        ),
        (
            "triangle_normal, sliver 1:10⁶ (length 1000 at 10³)",
            Box::new(|r: &mut Rng| {
                let (o, d, h) = (r.unit() * 1000.0, r.unit() * 1000.0, r.unit() * 1e-3);
                [o, o + d, o + d * r.next_f64() + h].map(|v| v.as_vec3())
            }),
        ),
        (
            "triangle_normal, scale 1e-30",
            Box::new(|r: &mut Rng| [r.unit(), r.unit(), r.unit()].map(|v| (v * 1e-30).as_vec3())),
        ),
        (
            "triangle_normal, scale 1e30",
            Box::new(|r: &mut Rng| [r.unit(), r.unit(), r.unit()].map(|v| (v * 1e30).as_vec3())),
        ),
    ];
    for (name, make) in cases {
        let (mut ours, mut naive) = (Stat::default(), Stat::default());
        for _ in 0..TRIALS {
            let t = make(r);
            let exact = reference_normal(t);
            if !exact.is_finite() {
                continue;
            }
            ours.add(phong_math::triangle_normal(t[0], t[1], t[2]), exact);
            naive.add(Some((t[1] - t[0]).cross(t[2] - t[0]).normalize()), exact);
        }
        row(name, &[("phong", &ours, "ε"), ("naive f32", &naive, "ε")]);
    }
}

fn angle(r: &mut Rng) {
    for (name, theta_of) in [
        (
            "angle_between, θ in 1e-6..1e-2",
            (|x: f64| 10f64.powf(-6.0 + 4.0 * x)) as fn(f64) -> f64,
        ),
        ("angle_between, θ in π − (1e-6..1e-2)", |x: f64| {
            std::f64::consts::PI - 10f64.powf(-6.0 + 4.0 * x)
        }),
        ("angle_between, θ in 0..π", |x: f64| {
            std::f64::consts::PI * x
        }),
    ] {
        let (mut ours, mut glam, mut naive) = (Stat::default(), Stat::default(), Stat::default());
        for _ in 0..TRIALS {
            let theta = theta_of(r.next_f64());
            let (u, v) = r.unit().any_orthonormal_pair();
            let (a, b) = (u.as_vec3(), (u * theta.cos() + v * theta.sin()).as_vec3());
            let (ad, bd) = (a.as_dvec3(), b.as_dvec3());
            let exact = ad.cross(bd).length().atan2(ad.dot(bd));
            ours.add_scalar(phong_math::angle_between(a, b), exact);
            glam.add_scalar(a.angle_between(b), exact);
            naive.add_scalar(a.cross(b).length().atan2(a.dot(b)), exact);
        }
        row(
            name,
            &[
                ("phong", &ours, "ulp"),
                ("glam (acos)", &glam, "ulp"),
                ("atan2 in f32", &naive, "ulp"),
            ],
        );
    }
}

fn lecture_slerp(a: Vec3, b: Vec3, t: f32) -> Vec3 {
    let theta = a.dot(b).clamp(-1.0, 1.0).acos();
    (a * (theta * (1.0 - t)).sin() + b * (theta * t).sin()) / theta.sin()
}

fn slerp(r: &mut Rng) {
    for (name, theta) in [
        ("slerp, θ = 1e-6", 1e-6),
        ("slerp, θ = 1e-3", 1e-3),
        ("slerp, θ = 1", 1.0),
        ("slerp, θ = π − 1e-2", std::f64::consts::PI - 1e-2),
    ] {
        let (mut ours, mut glam, mut lecture) = (Stat::default(), Stat::default(), Stat::default());
        for _ in 0..TRIALS {
            let (u, v) = r.unit().any_orthonormal_pair();
            let (a, b) = (u.as_vec3(), (u * theta.cos() + v * theta.sin()).as_vec3());
            let t = r.next_f64() as f32;
            // Reference: the lecture formula in f64 on the same (normalised) f32 inputs.
            let (ad, bd) = (a.as_dvec3().normalize(), b.as_dvec3().normalize());
            let th = ad.cross(bd).length().atan2(ad.dot(bd));
            let tt = f64::from(t);
            let exact = (ad * (th * (1.0 - tt)).sin() + bd * (th * tt).sin()) / th.sin();
            ours.add(Some(phong_math::slerp(a, b, t)), exact);
            glam.add(Some(a.slerp(b, t)), exact);
            lecture.add(Some(lecture_slerp(a, b, t)), exact);
        }
        row(
            name,
            &[
                ("phong", &ours, "ε"),
                ("glam", &glam, "ε"),
                ("lecture f32", &lecture, "ε"),
            ],
        );
    }
}

fn main() {
    let mut r = Rng(0x5eed);
    println!("| case | worst error (and unusable results) over {TRIALS} random inputs |");
    println!("|---|---|");
    normalize(&mut r);
    triangle_normal(&mut r);
    angle(&mut r);
    slerp(&mut r);
}
