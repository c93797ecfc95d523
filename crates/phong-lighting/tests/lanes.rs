//! `shade_lanes` and `specular_power_lanes` against the scalar reference
//! (`shade`, `specular_power`) and against f64.

mod common;

use common::powf_lanes::{powf_lanes_bound, unflushed_powf_lanes};
use common::{hemisphere_dvec3, rgb, shininess, to_f32, unit_dvec3};
use glam::Vec3;
use phong_lighting::{
    FLUSH_THRESHOLD, Illum, LANES, LaneMask, Lanes, Light, Material, ShadeOptions, SpecularModel,
    SpecularPower, SurfaceLanes, SurfacePoint, Vec3Lanes, shade, shade_lanes, shade_lanes_with,
    specular_power, specular_power_lanes,
};
use proptest::prelude::*;
use pulp::{Simd, WithSimd};

const POWERS: [SpecularPower; 4] = [
    SpecularPower::Powf,
    SpecularPower::Integer,
    SpecularPower::Fast,
    SpecularPower::Schlick,
];
const MODELS: [SpecularModel; 2] = [SpecularModel::Reflection, SpecularModel::HalfVector];

/// Whether the option evaluates `powf` (`Integer` falls back to it for an
/// exponent that is not an integer).
fn uses_powf(power: SpecularPower, n: f32) -> bool {
    let n = if n > 0.0 { n } else { 0.0 };
    match power {
        SpecularPower::Powf => true,
        SpecularPower::Integer => !(n < 4_294_967_296.0 && n.fract() == 0.0),
        _ => false,
    }
}

/// Sixteen points in the structure of arrays, and the same points one by one.
fn pack(points: &[SurfacePoint; LANES]) -> SurfaceLanes {
    let mut s = SurfaceLanes {
        position: Vec3Lanes::ZERO,
        normal: Vec3Lanes::ZERO,
        to_viewer: Vec3Lanes::ZERO,
    };
    for (i, p) in points.iter().enumerate() {
        s.position.set_lane(i, p.position);
        s.normal.set_lane(i, p.normal);
        s.to_viewer.set_lane(i, p.to_viewer);
    }
    s
}

fn bits(v: Vec3) -> [u32; 3] {
    v.to_array().map(f32::to_bits)
}

fn material(ka: Vec3, kd: Vec3, ks: Vec3, n: f32, illum: Illum) -> Material {
    Material {
        ka,
        kd,
        ks,
        ke: Vec3::new(0.01, 0.0, 0.02),
        shininess: n,
        illum,
    }
}

/// A point light above, one at the side and a directional light: every
/// kind, with lights below the horizon of some points.
fn lights() -> [Light; 3] {
    [
        Light::Point {
            position: Vec3::new(2.0, 3.0, 3.0),
            intensity: Vec3::splat(0.8),
        },
        Light::Point {
            position: Vec3::new(-3.0, 1.0, 1.0),
            intensity: Vec3::new(0.3, 0.3, 0.45),
        },
        Light::Directional {
            to_light: Vec3::new(0.0, 1.0, 0.5),
            intensity: Vec3::splat(0.1),
        },
    ]
}

/// `shade_lanes_with` as one operation for `Simd::vectorize`, so that it
/// is compiled for the instruction set it runs on.
struct ShadeOp<'a> {
    m: &'a Material,
    ambient: Vec3,
    lights: &'a [Light],
    points: &'a SurfaceLanes,
    mask: LaneMask,
    options: ShadeOptions,
}

impl WithSimd for ShadeOp<'_> {
    type Output = Vec3Lanes;
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> Vec3Lanes {
        shade_lanes_with(
            simd,
            self.m,
            self.ambient,
            self.lights,
            self.points,
            self.mask,
            &self.options,
        )
    }
}

/// `shade_lanes_with` on every vector instruction set of this CPU that
/// `pulp` has (AVX2, AVX-512), each compiled for it, by name.
fn on_every_isa<'a>(op: impl Fn() -> ShadeOp<'a>) -> Vec<(&'static str, Vec3Lanes)> {
    let mut out = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        if let Some(v3) = pulp::x86::V3::try_new() {
            out.push(("avx2", Simd::vectorize(v3, op())));
        }
        if let Some(v4) = pulp::x86::V4::try_new() {
            out.push(("avx512", Simd::vectorize(v4, op())));
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = op;
    out
}

/// Every lane against `shade`: equal bit for bit, or (for `Powf` with a
/// specular term) within the documented bound of `shade_lanes`; and
/// `shade_lanes_with` on every vector instruction set equal to
/// `shade_lanes` bit for bit, in every lane.
fn check_lanes(m: &Material, points: &[SurfacePoint; LANES], mask: LaneMask) {
    check_lanes_with(&lights(), m, points, mask);
}

/// [`check_lanes`] with the given lights.
fn check_lanes_with(
    lights: &[Light],
    m: &Material,
    points: &[SurfacePoint; LANES],
    mask: LaneMask,
) {
    let ambient = Vec3::splat(0.2);
    let packed = pack(points);
    for power in POWERS {
        for specular in MODELS {
            let options = ShadeOptions { specular, power };
            let out = shade_lanes(m, ambient, lights, &packed, mask, &options);
            let op = || ShadeOp {
                m,
                ambient,
                lights,
                points: &packed,
                mask,
                options,
            };
            for (isa, wide) in on_every_isa(op) {
                for i in 0..LANES {
                    assert_eq!(
                        bits(wide.lane(i)),
                        bits(out.lane(i)),
                        "{isa} {options:?} lane {i}: {} vs {}",
                        wide.lane(i),
                        out.lane(i)
                    );
                }
            }
            for (i, p) in points.iter().enumerate() {
                let lane = out.lane(i);
                if !mask.get(i) {
                    assert_eq!(bits(lane), [0; 3], "masked lane {i} is +0");
                    continue;
                }
                let one = shade(m, ambient, lights, p, &options);
                let exact_match = !uses_powf(power, m.shininess)
                    || m.illum != Illum::Specular
                    || m.ks == Vec3::ZERO;
                if exact_match {
                    assert_eq!(
                        bits(lane),
                        bits(one),
                        "{options:?} lane {i}: {lane} vs {one}"
                    );
                } else {
                    // Σ|ks·Il|·(1.1ε + 6ε·s) + 2 ULP of |I|, with s ≤ 1.
                    let eps = f32::EPSILON;
                    let il: Vec3 = lights.iter().map(Light::intensity).sum();
                    let tol = (m.ks * il).abs() * (7.1 * eps) + one.abs() * (2.0 * eps);
                    let d = (lane - one).abs();
                    assert!(
                        d.cmple(tol).all(),
                        "{options:?} lane {i}: {lane} vs {one}, |d| {d} > {tol}"
                    );
                }
            }
        }
    }
}

fn points_from(
    normals: &[glam::DVec3],
    viewers: &[glam::DVec3],
    offset: glam::DVec3,
) -> [SurfacePoint; LANES] {
    std::array::from_fn(|i| SurfacePoint {
        position: to_f32(offset * (i as f64 / 7.0 - 1.0)),
        normal: to_f32(normals[i % normals.len()]),
        to_viewer: to_f32(viewers[i % viewers.len()]),
    })
}

proptest! {
    #[test]
    fn lanes_equal_shade_on_random_points(
        normals in proptest::collection::vec(unit_dvec3(), LANES),
        viewers in proptest::collection::vec(hemisphere_dvec3(), LANES),
        offset in unit_dvec3(),
        ka in rgb(), kd in rgb(), ks in rgb(),
        n in shininess(),
        active in 0usize..=LANES,
    ) {
        let points = points_from(&normals, &viewers, offset);
        let m = material(to_f32(ka), to_f32(kd), to_f32(ks), n as f32, Illum::Specular);
        check_lanes(&m, &points, LaneMask::first(active));
    }

    /// Points near the mirror direction with high n: the specular power is
    /// evaluated near 1, where its error is largest, and is not flushed.
    #[test]
    fn lanes_equal_shade_near_the_highlight(
        spread in 1e-4f64..0.05,
        n in 100.0f64..10_000.0,
        ks in rgb(),
    ) {
        // L = V = N at the centre: R·V = 1 − O(spread²).
        let l = glam::DVec3::new(2.0, 3.0, 3.0).normalize();
        let normals: Vec<_> = (0..LANES)
            .map(|i| {
                let a = spread * (i as f64 / LANES as f64 - 0.5);
                (l + glam::DVec3::new(a, -a * 0.5, a * 0.25)).normalize()
            })
            .collect();
        let points: [SurfacePoint; LANES] = std::array::from_fn(|i| SurfacePoint {
            position: Vec3::ZERO,
            normal: to_f32(normals[i]),
            to_viewer: to_f32(l),
        });
        let m = material(Vec3::splat(0.1), Vec3::splat(0.5), to_f32(ks), n as f32, Illum::Specular);
        check_lanes(&m, &points, LaneMask::ALL);
    }

    /// The lanes' `Powf` against the exact power, in f64: the documented
    /// bound, everywhere in x ∈ (0, 1), n ∈ [0, 10⁴], sampled densely near
    /// x = 1 where high exponents are not flushed.
    #[test]
    fn powf_lanes_within_the_documented_bound(
        xs in proptest::collection::vec(
            prop_oneof![0.0f32..1.0, (1u32..100_000).prop_map(|k| 1.0 - k as f32 * f32::EPSILON / 2.0)],
            LANES,
        ),
        n in shininess(),
    ) {
        let n = n as f32;
        let mut x = Lanes::ZERO;
        x.0.copy_from_slice(&xs);
        let p = specular_power_lanes(x, n, SpecularPower::Powf);
        for (i, &xi) in xs.iter().enumerate() {
            let exact = f64::from(xi).powf(f64::from(n));
            let got = f64::from(p.0[i]);
            if exact < f64::from(FLUSH_THRESHOLD) * 0.999 {
                prop_assert_eq!(got, 0.0, "flushed: x {} n {}", xi, n);
            } else if exact > f64::from(FLUSH_THRESHOLD) * 1.001 {
                let tol = powf_lanes_bound(xi, n);
                prop_assert!((got - exact).abs() <= tol, "x {} n {}: {} vs {} (tol {})", xi, n, got, exact, tol);
            }
        }
    }

    /// The other options equal `specular_power` bit for bit in every lane.
    #[test]
    fn other_powers_equal_the_scalar_function(
        xs in proptest::collection::vec(-0.5f32..1.5, LANES),
        n in shininess(),
    ) {
        let n = n as f32;
        let mut x = Lanes::ZERO;
        x.0.copy_from_slice(&xs);
        for power in [SpecularPower::Integer, SpecularPower::Fast, SpecularPower::Schlick] {
            if uses_powf(power, n) {
                continue;
            }
            let p = specular_power_lanes(x, n, power);
            for (i, &xi) in xs.iter().enumerate() {
                prop_assert_eq!(p.0[i].to_bits(), specular_power(xi, n, power).to_bits(), "{:?} x {} n {}", power, xi, n);
            }
        }
    }
}

/// The bit-for-bit claim at the cosines where the logarithm's range
/// reduction has a choice: mantissas exactly at the rounded √2 (the split
/// between `m` and `m/2`), just beside it, and subnormal cosines (lifted
/// into the normal range first), for Integer, Fast and Schlick.
#[test]
fn other_powers_equal_the_scalar_function_at_the_range_reduction_edges() {
    let sqrt2 = core::f32::consts::SQRT_2;
    let mut xs = Vec::new();
    for k in 1..=40 {
        let x = sqrt2 * 0.5f32.powi(k);
        xs.extend([
            x,
            f32::from_bits(x.to_bits() - 1),
            f32::from_bits(x.to_bits() + 1),
        ]);
    }
    xs.extend([1e-45f32, 3e-43, 1e-40, 1.1e-38, f32::MIN_POSITIVE]);
    let mut compared = 0;
    for n in [
        0.02f32, 0.1, 0.25, 0.5, 1.0, 2.5, 3.0, 7.0, 10.0, 31.0, 76.8,
    ] {
        for chunk in xs.chunks(LANES) {
            let mut x = Lanes::splat(0.5);
            x.0[..chunk.len()].copy_from_slice(chunk);
            for power in [
                SpecularPower::Integer,
                SpecularPower::Fast,
                SpecularPower::Schlick,
            ] {
                if uses_powf(power, n) {
                    continue;
                }
                let p = specular_power_lanes(x, n, power);
                for (i, &xi) in chunk.iter().enumerate() {
                    let s = specular_power(xi, n, power);
                    assert_eq!(p.0[i].to_bits(), s.to_bits(), "{power:?} x {xi:e} n {n}");
                    compared += usize::from(s > 0.0);
                }
            }
        }
    }
    assert!(compared > 500, "enough unflushed comparisons: {compared}");
}

/// The grid of `power.rs`, in lanes: the bound at every x of the grid and
/// at the largest f32 below 1, for the exponents users pick.
#[test]
fn powf_lanes_bound_on_a_grid() {
    let mut xs: Vec<f32> = (1..=1000).map(|i| i as f32 / 1001.0).collect();
    xs.extend([
        1e-30,
        1e-6,
        0.999_999,
        1.0 - f32::EPSILON / 2.0,
        1.0 - f32::EPSILON,
    ]);
    let mut worst = 0.0f64;
    for n in [
        0.0f32, 0.25, 1.0, 2.0, 5.0, 10.0, 27.897_436, 128.0, 500.0, 1e4,
    ] {
        for (xi, got, exact) in unflushed_powf_lanes(&xs, n) {
            let d = (got - exact).abs();
            let tol = powf_lanes_bound(xi, n);
            assert!(d <= tol, "x {xi} n {n}: {got} vs {exact}");
            worst = worst.max(d / tol);
        }
    }
    assert!(
        worst > 0.01,
        "the bound is not vacuous: worst {worst} of it used"
    );
}

#[test]
fn policy_cases_in_lanes() {
    for power in POWERS {
        let x = Lanes([
            0.0,
            -0.0,
            -0.5,
            f32::NAN,
            1.0,
            1.5,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1e-30,
            0.5,
            0.5,
            0.999,
            1e-45,
            0.25,
            0.75,
            0.9,
        ]);
        for n in [0.0f32, 1.0, 10.0, 1e4, -3.0, f32::NAN] {
            let p = specular_power_lanes(x, n, power);
            for i in 0..LANES {
                let s = specular_power(x.0[i], n, power);
                if uses_powf(power, n) {
                    let d = (p.0[i] - s).abs();
                    assert!(d <= 1e-6, "{power:?} x {} n {n}: {} vs {s}", x.0[i], p.0[i]);
                    assert_eq!(p.0[i] == 0.0, s == 0.0, "same zeros: x {} n {n}", x.0[i]);
                } else {
                    assert_eq!(
                        p.0[i].to_bits(),
                        s.to_bits(),
                        "{power:?} x {} n {n}",
                        x.0[i]
                    );
                }
            }
            // x ≤ 0, NaN → 0; x ≥ 1 → 1, for every n.
            assert_eq!(&p.0[..4], &[0.0; 4], "{power:?} n {n}");
            assert_eq!(&p.0[4..7], &[1.0; 3], "{power:?} n {n}");
            assert_eq!(p.0[7], 0.0, "−∞ gives 0");
        }
    }
}

/// Named hard cases, each checked against `shade` in all sixteen lanes.
#[test]
fn hard_cases_match_shade() {
    let shiny = material(
        Vec3::splat(0.2),
        Vec3::splat(0.6),
        Vec3::splat(0.9),
        1e4,
        Illum::Specular,
    );
    let z = Vec3::Z;
    let cases: [(&str, Material, SurfacePoint); 7] = [
        (
            "mirror direction (R·V = 1)",
            shiny,
            SurfacePoint {
                position: Vec3::ZERO,
                normal: Vec3::new(2.0, 3.0, 3.0).normalize(),
                to_viewer: Vec3::new(2.0, 3.0, 3.0).normalize(),
            },
        ),
        (
            "zero normal",
            shiny,
            SurfacePoint {
                position: Vec3::ZERO,
                normal: Vec3::ZERO,
                to_viewer: z,
            },
        ),
        (
            "point light at the point",
            shiny,
            SurfacePoint {
                position: Vec3::new(2.0, 3.0, 3.0),
                normal: z,
                to_viewer: z,
            },
        ),
        (
            "grazing viewer",
            shiny,
            SurfacePoint {
                position: Vec3::ZERO,
                normal: z,
                to_viewer: Vec3::X,
            },
        ),
        (
            "ks = 0",
            material(Vec3::ONE, Vec3::ONE, Vec3::ZERO, 50.0, Illum::Specular),
            SurfacePoint {
                position: Vec3::ZERO,
                normal: z,
                to_viewer: z,
            },
        ),
        (
            "illum 1",
            Material {
                illum: Illum::Diffuse,
                ..shiny
            },
            SurfacePoint {
                position: Vec3::ZERO,
                normal: z,
                to_viewer: z,
            },
        ),
        (
            "illum 0",
            Material {
                illum: Illum::Color,
                ..shiny
            },
            SurfacePoint {
                position: Vec3::ZERO,
                normal: z,
                to_viewer: z,
            },
        ),
    ];
    for (name, m, p) in cases {
        let mut points = [p; LANES];
        // Huge and tiny positions in some lanes: the robust normalisation path.
        points[3].position = Vec3::new(3e19, -2e19, 1e19);
        points[5].position = Vec3::new(2.0, 3.0, 3.0) + Vec3::new(1e-20, 0.0, 0.0);
        points[7].normal = Vec3::new(f32::NAN, 0.0, 1.0);
        for active in [LANES, 11, 1, 0] {
            check_lanes(&m, &points, LaneMask::first(active));
        }
        let out = shade_lanes(
            &m,
            Vec3::splat(0.2),
            &lights(),
            &pack(&points),
            LaneMask::ALL,
            &ShadeOptions::default(),
        );
        for i in 0..LANES {
            assert!(!out.lane(i).is_nan(), "{name}: lane {i} is NaN");
        }
    }
}

#[test]
fn masks() {
    assert!(!LaneMask::NONE.any(), "none");
    assert!(LaneMask::first(1).any(), "one");
    assert_eq!(LaneMask::first(LANES + 3), LaneMask::ALL, "saturates");
    let a = LaneMask::first(5).and_not(LaneMask::first(2));
    assert_eq!(a.count(), 3, "lanes 2, 3, 4: {a:?}");
    assert!(a.and(LaneMask::first(3)).get(2), "lane 2 in both");
    assert!(!a.get(1) && !a.get(LANES), "lane 1 off, past the end off");
    let mut alternate = [false; LANES];
    for (i, b) in alternate.iter_mut().enumerate() {
        *b = i % 2 == 0;
    }
    let m = LaneMask::from_array(alternate);
    assert_eq!(m.count(), LANES / 2, "every other lane");
    let picked = Lanes::select(m, Lanes::splat(1.0), Lanes::splat(-0.0));
    assert_eq!(picked.0[0], 1.0, "active lane takes the first");
    assert_eq!(
        picked.0[1].to_bits(),
        (-0.0f32).to_bits(),
        "inactive lane takes the second, bit for bit"
    );
}

/// Sixteen directions spread over the sphere (a Fibonacci lattice), in f64.
fn sphere_directions() -> [glam::DVec3; LANES] {
    std::array::from_fn(|i| {
        let z = 1.0 - (2.0 * i as f64 + 1.0) / LANES as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = 2.399_963_229_728_653 * i as f64; // the golden angle
        glam::DVec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// A point light at the origin and a shiny material, for the tests that
/// place points at chosen distances from the light.
fn light_at_the_origin() -> ([Light; 1], Material) {
    let light = [Light::Point {
        position: Vec3::ZERO,
        intensity: Vec3::new(0.7, 0.6, 0.5),
    }];
    let m = material(
        Vec3::splat(0.1),
        Vec3::new(0.6, 0.5, 0.4),
        Vec3::splat(0.5),
        10.0,
        Illum::Specular,
    );
    (light, m)
}

/// A point light at every distance that changes `normalize`'s path, in
/// sixteen directions that are not along an axis (so the rounding of each
/// path shows): at and 2·10⁻⁷ beyond unit length, where most squared
/// lengths are within 6ε of 1 (returned unchanged, not scaled),
/// 10⁻³…10⁻⁴ (‖L‖² far below 6ε, scaled), and 2⁻⁵⁰…2⁻⁶³ (‖L‖² from
/// 2⁻¹⁰⁰ to 2⁻¹²⁶, on both sides of the fast path's floor
/// `MIN_POSITIVE/ε = 2⁻¹⁰³`, below which `normalize` rescales by a power
/// of two first). Each lane equal to `shade` bit for bit (the exact
/// options), as `check_lanes` requires.
#[test]
fn point_lights_at_every_distance_match_shade() {
    let (light, m) = light_at_the_origin();
    let dirs = sphere_directions();
    let mut unit_but_not_one = 0;
    for scale in [
        1.0,
        1.0 + 2e-7,
        1e-3,
        1e-4,
        2f64.powi(-50),
        2f64.powi(-52),
        2f64.powi(-55),
        2f64.powi(-58),
        2f64.powi(-61),
        2f64.powi(-63),
    ] {
        let points: [SurfacePoint; LANES] = std::array::from_fn(|i| {
            let d = dirs[i];
            // Facing the light, tilted towards the next direction.
            let normal = (dirs[(i + 5) % LANES] * 0.4 - d).normalize();
            SurfacePoint {
                position: to_f32(d * scale),
                normal: to_f32(normal),
                to_viewer: to_f32((normal * 2.0 + dirs[(i + 3) % LANES]).normalize()),
            }
        });
        if scale > 0.5 {
            unit_but_not_one += points
                .iter()
                .filter(|p| {
                    let l2 = p.position.dot(p.position);
                    l2 != 1.0 && (l2 - 1.0).abs() <= 6.0 * f32::EPSILON
                })
                .count();
        }
        check_lanes_with(&light, &m, &points, LaneMask::ALL);
    }
    assert!(
        unit_but_not_one >= 4,
        "the unit-distance batches have lanes within 6ε of 1 but not 1: {unit_but_not_one}"
    );
}

/// Light directions whose squared length is exactly `1 ± 6ε`, the edge of
/// the range that `normalize` keeps as it is (lengths within 6ε of 1), and
/// just outside it (`1 ± 8ε`, scaled): each lane equal to `shade` bit for
/// bit, so the lanes' edge is `normalize`'s to the last bit (a `<` for its
/// `≤` keeps or scales the wrong lanes, and `N·L` moves in its last bit).
#[test]
fn light_directions_at_the_edge_of_unit_length_match_shade() {
    let eps = f32::EPSILON;
    // (1 + 3ε)² = 1 + 6ε + 9ε² rounds to 1 + 6ε; (1 − 3ε)² to 1 − 6ε
    // (the spacing is ε/2 below 1); 1 ± 4ε give 1 ± 8ε.
    let lengths = [
        1.0 + 3.0 * eps,
        1.0 - 3.0 * eps,
        1.0 + 4.0 * eps,
        1.0 - 4.0 * eps,
    ];
    for (k, want) in [6.0f32, -6.0, 8.0, -8.0].into_iter().enumerate() {
        assert_eq!(
            lengths[k] * lengths[k],
            1.0 + want * eps,
            "length {k}: its square is the intended edge"
        );
    }
    let (light, m) = light_at_the_origin();
    let axes = [Vec3::X, Vec3::Y, Vec3::Z, -Vec3::X];
    let points: [SurfacePoint; LANES] = std::array::from_fn(|i| {
        let (axis, length) = (axes[i % 4], lengths[i / 4]);
        // The point at −length·axis: its direction to the light is
        // length·axis, exactly. A normal between the axis and another, so
        // that N·L is not 1 (where the clamp would hide the difference).
        let other = axes[(i + 1) % 4];
        let normal = (axis * 0.6 + other.cross(axis).normalize() * 0.8).normalize();
        SurfacePoint {
            position: -axis * length,
            normal,
            to_viewer: (normal * 2.0 + other).normalize(),
        }
    });
    check_lanes_with(&light, &m, &points, LaneMask::ALL);
}

/// Finite but huge inputs whose channel sums `+∞` and `−∞` (an emission of
/// `f32::MAX` against a diffuse term of `−∞`): the channel is 0 in every
/// lane, as in `shade`, and no NaN reaches the caller.
#[test]
fn channels_that_overflow_both_ways_are_zero_as_in_shade() {
    let m = Material {
        ka: Vec3::ONE,
        kd: Vec3::new(-f32::MAX, 0.5, 0.5),
        ks: Vec3::splat(0.2),
        ke: Vec3::new(f32::MAX, 0.0, 0.0),
        shininess: 8.0,
        illum: Illum::Specular,
    };
    let light = [Light::Point {
        position: Vec3::new(0.0, 0.0, 2.0),
        intensity: Vec3::splat(f32::MAX),
    }];
    let points: [SurfacePoint; LANES] = std::array::from_fn(|i| SurfacePoint {
        position: Vec3::new(i as f32 * 0.01, 0.0, 0.0),
        normal: Vec3::Z,
        to_viewer: Vec3::Z,
    });
    let ambient = Vec3::splat(f32::MAX);
    for power in POWERS {
        let options = ShadeOptions {
            specular: SpecularModel::Reflection,
            power,
        };
        let out = shade_lanes(&m, ambient, &light, &pack(&points), LaneMask::ALL, &options);
        for (i, p) in points.iter().enumerate() {
            let one = shade(&m, ambient, &light, p, &options);
            assert_eq!(
                one.x, 0.0,
                "{power:?}: shade's channel is the NaN policy's 0"
            );
            assert_eq!(bits(out.lane(i)), bits(one), "{power:?} lane {i}");
        }
    }
}

/// A result of exactly `FLUSH_THRESHOLD` = 2⁻³² is kept (only results
/// below it are flushed), as by the scalar function: 0.5³² with `Powf`
/// and `Fast` (n·log₂ x = −32 exactly, so 2ʸ is exact), and Schlick's
/// x/(n(1 − x) + x) at x = 2⁻³², n = 1 (the denominator rounds to 1).
#[test]
fn a_power_of_exactly_the_flush_threshold_is_kept() {
    let t = FLUSH_THRESHOLD;
    assert_eq!(t, 2f32.powi(-32), "the threshold");
    for (power, x, n) in [
        (SpecularPower::Powf, 0.5f32, 32.0f32),
        (SpecularPower::Fast, 0.5, 32.0),
        (SpecularPower::Integer, 0.5, 32.0),
        (SpecularPower::Schlick, t, 1.0),
    ] {
        let lanes = specular_power_lanes(Lanes::splat(x), n, power);
        assert_eq!(lanes.0[0], t, "{power:?} x {x:e} n {n}: lanes");
        assert_eq!(
            specular_power(x, n, power),
            t,
            "{power:?} x {x:e} n {n}: scalar"
        );
    }
}

/// The power of two's range reduction `2ʸ = 2ᵏ·2ᶠ` where the reduced
/// `u = ½ − y` is an integer, the one place where the choice of k is a tie
/// (f = ½, or f = −½ with k one higher): the lanes' `Fast` must make the
/// scalar path's choice (f = ½, k = ⌈y − ½⌉), bit for bit. That happens at
/// every half-integer y from −0.5 to −31.5 and at the floats next to them
/// whose `½ − y` rounds to the integer (ties to even). x = 2⁻ʲ (j = 1, 2, 4)
/// has t = 0, so y = −j·n exactly.
#[test]
fn fast_power_at_half_integer_exponents_equals_the_scalar_function() {
    let mut ties = 0;
    for j in [1, 2, 4] {
        let x = 0.5f32.powi(j);
        for h in 0..32 {
            let centre = (0.5 + h as f32) / j as f32;
            for step in -2i32..=2 {
                let n = f32::from_bits(centre.to_bits().wrapping_add_signed(step));
                let y = -(j as f32) * n;
                let u = -(y - 0.5);
                ties += usize::from(u.fract() == 0.0);
                let p = specular_power_lanes(Lanes::splat(x), n, SpecularPower::Fast);
                let s = specular_power(x, n, SpecularPower::Fast);
                assert_eq!(p.0[0].to_bits(), s.to_bits(), "x {x} n {n} (y = {y})");
            }
        }
    }
    assert!(ties >= 3 * 32, "integer u reached: {ties}");
}

/// The half vector's guard at its boundary: L = (2⁻⁶³, 0.6, 0.8) and
/// V = (0, −0.6, −0.8) give H = L + V = (2⁻⁶³, 0, 0) exactly, so
/// ‖H‖² = 2⁻¹²⁶ = `f32::MIN_POSITIVE`, which `shade` does not count as a
/// half vector (`‖H‖² > MIN_POSITIVE` is required). With N = x̂ the lanes'
/// (N·L + N·V)/‖H‖ would be exactly 1 there, a full highlight; they must
/// agree with `shade` bit for bit instead (no highlight, for every option).
#[test]
fn half_vector_at_exactly_min_positive_matches_shade() {
    let tiny = 2f32.powi(-63);
    let light = [Light::Directional {
        to_light: Vec3::new(tiny, 0.6, 0.8),
        intensity: Vec3::ONE,
    }];
    let p = SurfacePoint {
        position: Vec3::ZERO,
        normal: Vec3::X,
        to_viewer: Vec3::new(0.0, -0.6, -0.8),
    };
    let h = Vec3::new(tiny, 0.6, 0.8) + p.to_viewer;
    assert_eq!(h.dot(h), f32::MIN_POSITIVE, "‖H‖² at the boundary");
    let m = material(
        Vec3::ZERO,
        Vec3::splat(0.5),
        Vec3::splat(0.8),
        10.0,
        Illum::Specular,
    );
    check_lanes_with(&light, &m, &[p; LANES], LaneMask::ALL);
}
