//! `specular_power`: policy, hard cases and the error of each option.

mod common;

use phong_lighting::{FLUSH_THRESHOLD, SpecularPower, specular_power};
use proptest::prelude::*;

const ALL: [SpecularPower; 4] = [
    SpecularPower::Powf,
    SpecularPower::Integer,
    SpecularPower::Fast,
    SpecularPower::Schlick,
];

/// Two f32 ULP of the result, relative (an ULP is 2⁻²³ relative at worst):
/// glibc's and libm's powf are below 1 ULP; the f64 squaring adds at most
/// n·2⁻⁵³ ≤ 1.1e-12 for n ≤ 10⁴ before the final rounding to f32.
const POWF_REL_F32: f64 = 2.0 * f32::EPSILON as f64;

/// The documented bound of `Fast`: the series' truncation (≤ 4.2e-8 in log₂)
/// times |n·log₂ x| ≤ 32 (larger values are flushed), times ln 2, plus the f32
/// rounding of `n·log₂ x` (≤ 32·2⁻²⁴) and of the polynomial: ≤ 1e-5 with margin.
const FAST_REL: f64 = 1e-5;

/// Schlick's lobe against xⁿ for n ≥ 1: sup |1/(1 + u) − e⁻ᵘ| = 0.2036… as
/// n → ∞ (u = n(1 − x)); the difference grows with n. Below n = 1 the two
/// differ more (n = 0.25, x ≈ 0.01: 0.45), which is outside the bound.
const SCHLICK_MAX_ABS: f64 = 0.204;

/// The exact xⁿ for an f32 x (f64 powf: ≤ 1 f64 ULP, far below the f32 tolerances).
fn exact(x: f32, n: f32) -> f64 {
    f64::from(x).powf(f64::from(n))
}

fn grid() -> impl Iterator<Item = (f32, f32)> {
    let xs =
        (1..=1000)
            .map(|i| i as f32 / 1001.0)
            .chain([1e-30, 1e-6, 0.999_999, 1.0 - f32::EPSILON]);
    let xs: Vec<f32> = xs.collect();
    [
        0.0, 0.25, 1.0, 2.0, 3.0, 5.0, 10.0, 12.8, 27.897_436, 32.0, 76.8, 128.0, 500.0, 1000.0,
        1e4,
    ]
    .into_iter()
    .flat_map(move |n| xs.clone().into_iter().map(move |x| (x, n)))
}

#[test]
fn negative_cosine_gives_zero_for_every_n() {
    for power in ALL {
        for n in [0.0, 1.0, 2.0, 10.0, 1e4] {
            for x in [0.0, -0.0, -1e-30, -0.5, -1.0, f32::NAN] {
                assert_eq!(specular_power(x, n, power), 0.0, "{power:?} x {x} n {n}");
            }
        }
    }
    // What the policy avoids: powf of a negative base and an even exponent.
    assert!((-0.5f32).powf(10.0) > 9e-4, "powf(−0.5, 10) = 9.8e-4");
}

#[test]
fn cosine_one_gives_exactly_one_for_every_n() {
    for power in ALL {
        for n in [0.0, 0.5, 1.0, 76.8, 1e4, 1e30, f32::MAX] {
            assert_eq!(specular_power(1.0, n, power), 1.0, "{power:?} n {n}");
            assert_eq!(
                specular_power(1.0 + f32::EPSILON, n, power),
                1.0,
                "{power:?} just above 1"
            );
        }
    }
}

/// "x ≥ 1 gives exactly 1 for every n" includes n = +∞: no ∞·0 = NaN from
/// the logarithm of 1 (Fast) or from n·(1 − x) (Schlick). Both precisions.
#[test]
fn cosine_one_gives_one_even_for_infinite_n() {
    for power in ALL {
        assert_eq!(specular_power(1.0, f32::INFINITY, power), 1.0, "{power:?}");
        assert_eq!(
            phong_lighting::f64::specular_power(1.0, f64::INFINITY, power),
            1.0,
            "f64 {power:?}"
        );
    }
}

/// Subnormal cosines (below 2⁻¹²⁶ in f32, 2⁻¹⁰²² in f64) with the small n
/// that keeps xⁿ above the flush: Fast lifts them into the normal range
/// before taking the logarithm, and stays within its documented 1e-5
/// relative there; Powf within its 2 ULP.
#[test]
fn fast_and_powf_are_accurate_on_subnormal_cosines() {
    let mut checked = 0;
    for x in [1e-45f32, 3e-43, 1e-40, 1.1e-38] {
        assert!(x < f32::MIN_POSITIVE, "{x} is subnormal");
        for n in [0.02f32, 0.1, 0.2] {
            let e = exact(x, n);
            if e < 2.0 * f64::from(FLUSH_THRESHOLD) {
                continue;
            }
            let fast = f64::from(specular_power(x, n, SpecularPower::Fast));
            assert!(
                (fast - e).abs() <= FAST_REL * e,
                "Fast x {x:e} n {n}: {fast:e} vs {e:e}"
            );
            let powf = f64::from(specular_power(x, n, SpecularPower::Powf));
            assert!(
                (powf - e).abs() <= POWF_REL_F32 * e,
                "Powf x {x:e} n {n}: {powf:e} vs {e:e}"
            );
            checked += 1;
        }
    }
    for x in [5e-324f64, 1e-315, 2e-309] {
        assert!(x < f64::MIN_POSITIVE, "{x} is subnormal");
        for n in [0.005f64, 0.01, 0.02] {
            let e = x.powf(n);
            if e < 2.0 * phong_lighting::f64::FLUSH_THRESHOLD {
                continue;
            }
            let fast = phong_lighting::f64::specular_power(x, n, SpecularPower::Fast);
            assert!(
                (fast - e).abs() <= FAST_REL * e,
                "f64 Fast x {x:e} n {n}: {fast:e} vs {e:e}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 12, "enough unflushed cases: {checked}");
}

#[test]
fn n_zero_gives_one_and_negative_n_counts_as_zero() {
    for power in ALL {
        for x in [1e-30, 1e-3, 0.5, 0.999] {
            assert_eq!(specular_power(x, 0.0, power), 1.0, "{power:?} x {x}");
            assert_eq!(specular_power(x, -3.0, power), 1.0, "{power:?} x {x} n −3");
            assert_eq!(
                specular_power(x, f32::NAN, power),
                1.0,
                "{power:?} x {x} n NaN"
            );
        }
    }
}

#[test]
fn far_below_one_8bit_step_is_flushed_to_zero() {
    // 0.5⁴⁰ = 2⁻⁴⁰ < 2⁻³²; 0.99^10⁴ = 2e-44 would be subnormal in f32.
    for power in [
        SpecularPower::Powf,
        SpecularPower::Integer,
        SpecularPower::Fast,
    ] {
        assert_eq!(specular_power(0.5, 40.0, power), 0.0, "{power:?} 2⁻⁴⁰");
        assert_eq!(
            specular_power(0.99, 1e4, power),
            0.0,
            "{power:?} subnormal range"
        );
        assert_eq!(specular_power(1e-30, 2.0, power), 0.0, "{power:?} tiny x");
        // Just above the threshold survives: 0.5³² = 2⁻³² exactly.
        assert_eq!(
            specular_power(0.5, 32.0, power),
            FLUSH_THRESHOLD,
            "{power:?} at the threshold"
        );
    }
    assert_eq!(
        specular_power(1e-12, 1.0, SpecularPower::Schlick),
        0.0,
        "Schlick below the threshold"
    );
}

const _: () = assert!(
    FLUSH_THRESHOLD < 1.0 / 255.0 / 1e6,
    "far below one 8-bit step"
);

#[test]
fn integer_falls_back_to_powf_for_fractional_n() {
    for (x, n) in grid() {
        if n.fract() != 0.0 {
            assert_eq!(
                specular_power(x, n, SpecularPower::Integer),
                specular_power(x, n, SpecularPower::Powf),
                "x {x} n {n}"
            );
        }
    }
}

/// Max relative error of an option over the grid (results where the exact value
/// is at least 2× the flush threshold; below, both must be tiny).
fn max_rel_error(power: SpecularPower) -> f64 {
    let mut worst = 0.0f64;
    for (x, n) in grid() {
        let e = exact(x, n);
        let got = f64::from(specular_power(x, n, power));
        if e >= 2.0 * f64::from(FLUSH_THRESHOLD) {
            worst = worst.max((got - e).abs() / e);
        } else {
            assert!(
                got <= 2.0 * f64::from(FLUSH_THRESHOLD),
                "{power:?} x {x} n {n}: {got} vs {e}"
            );
        }
    }
    worst
}

#[test]
fn powf_and_integer_are_within_two_ulp() {
    for power in [SpecularPower::Powf, SpecularPower::Integer] {
        let worst = max_rel_error(power);
        assert!(worst <= POWF_REL_F32, "{power:?}: {worst:e}");
    }
}

#[test]
fn fast_is_within_its_documented_bound() {
    let worst = max_rel_error(SpecularPower::Fast);
    assert!(worst <= FAST_REL, "Fast: {worst:e}");
}

#[test]
fn schlick_is_a_different_lobe_with_bounded_difference() {
    let mut worst = 0.0f64;
    for (x, n) in grid().filter(|&(_, n)| n >= 1.0) {
        let got = f64::from(specular_power(x, n, SpecularPower::Schlick));
        worst = worst.max((got - exact(x, n)).abs());
    }
    assert!(worst <= SCHLICK_MAX_ABS, "Schlick: {worst}");
    assert!(worst >= 0.19, "a different lobe, not x^n: {worst}");
    // Where it must agree: n = 1 gives x exactly.
    assert_eq!(
        specular_power(0.3, 1.0, SpecularPower::Schlick),
        0.3,
        "n = 1"
    );
}

#[test]
fn f64_options_match_the_f64_reference() {
    use phong_lighting::f64::{SpecularPower as P, specular_power as pow64};
    // f64 powf: 1 ULP; Integer: n·2⁻⁵³ from the squarings; Fast: as in f32 (the
    // same series); the tolerance is relative to the exact value.
    for n in [0.0, 1.0, 3.0, 10.0, 32.0, 76.8, 500.0, 1e4] {
        for i in 1..1000 {
            let x = f64::from(i) / 1000.0;
            let e = x.powf(n);
            if e < 2.0 * phong_lighting::f64::FLUSH_THRESHOLD {
                continue;
            }
            let tol_int = (4.0 + n) * f64::EPSILON;
            assert!(
                (pow64(x, n, P::Powf) - e).abs() <= 2.0 * f64::EPSILON * e,
                "Powf {x} {n}"
            );
            assert!(
                (pow64(x, n, P::Integer) - e).abs() <= tol_int * e,
                "Integer {x} {n}"
            );
            assert!(
                (pow64(x, n, P::Fast) - e).abs() <= FAST_REL * e,
                "Fast {x} {n}"
            );
        }
    }
}

proptest! {
    #[test]
    fn result_is_in_unit_interval_and_never_subnormal(
        x in proptest::num::f32::ANY,
        n in proptest::num::f32::ANY,
        which in 0usize..4,
    ) {
        let p = specular_power(x, n, ALL[which]);
        prop_assert!((0.0..=1.0).contains(&p), "{p}");
        prop_assert!(p == 0.0 || p >= FLUSH_THRESHOLD, "{p}");
    }

    #[test]
    fn options_agree_with_the_exact_power(x in 0.0f32..1.0, n in common::shininess(), which in 0usize..3) {
        let n = n as f32;
        let power = [SpecularPower::Powf, SpecularPower::Integer, SpecularPower::Fast][which];
        let rel = if which == 2 { FAST_REL } else { POWF_REL_F32 };
        let e = exact(x, n);
        let got = f64::from(specular_power(x, n, power));
        let threshold = f64::from(FLUSH_THRESHOLD);
        if e >= 2.0 * threshold {
            prop_assert!((got - e).abs() <= rel * e, "{power:?} x {x} n {n}: {got} vs {e}");
        } else {
            prop_assert!(got <= 2.0 * threshold, "{power:?} x {x} n {n}: {got} vs {e}");
        }
    }

    #[test]
    fn schlick_stays_within_its_bound(x in 0.0f32..1.0, n in common::shininess()) {
        let n = (n as f32).max(1.0);
        let got = f64::from(specular_power(x, n, SpecularPower::Schlick));
        prop_assert!((got - exact(x, n)).abs() <= SCHLICK_MAX_ABS, "x {x} n {n}");
    }
}
