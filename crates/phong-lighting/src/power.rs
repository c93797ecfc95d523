//! `xⁿ` for the specular term: the reference and the faster options.
//!
//! One body for both precisions, generic over [`Real`]; `power_items!`
//! only declares the public constant and the forwarding function of each.

use crate::float::Real;

/// `n` as the option needs it, computed once per material.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Power<T> {
    Powf(T),
    /// An integer exponent, evaluated by squaring.
    Integer(u32),
    Fast(T),
    Schlick(T),
}

impl<T: Real> Power<T> {
    /// Sanitises `n` (negative or NaN → 0) and picks the evaluation.
    #[inline(always)]
    pub(crate) fn new(n: T, power: crate::SpecularPower) -> Self {
        let zero = T::lit(0.0);
        let n = if n > zero { n } else { zero };
        match power {
            crate::SpecularPower::Powf => Self::Powf(n),
            crate::SpecularPower::Integer => {
                // `n < 2³²` so that the cast is exact; `as` saturates anyway.
                if n < T::lit(4_294_967_296.0) && T::from_u32(n.to_u32()) == n {
                    Self::Integer(n.to_u32())
                } else {
                    Self::Powf(n)
                }
            }
            crate::SpecularPower::Fast => Self::Fast(n),
            crate::SpecularPower::Schlick => Self::Schlick(n),
        }
    }

    /// `xⁿ` with the common policy: x ≤ 0 (or NaN) → 0, x ≥ 1 → 1, results
    /// below `FLUSH_THRESHOLD` → 0.
    #[inline(always)]
    #[expect(
        clippy::neg_cmp_op_on_partial_ord,
        reason = "NaN must take the early return"
    )]
    pub(crate) fn eval(self, x: T) -> T {
        let one = T::lit(1.0);
        if !(x > T::lit(0.0)) {
            return T::lit(0.0);
        }
        if x >= one {
            return one;
        }
        match self {
            Self::Powf(n) => flush(x.pow_(n)),
            Self::Integer(e) => pow_integer(x, e),
            Self::Fast(n) => pow_fast(x, n),
            Self::Schlick(n) => flush(x / (n * (one - x) + x)),
        }
    }
}

/// `p`, or 0 below `FLUSH_THRESHOLD`.
#[inline(always)]
fn flush<T: Real>(p: T) -> T {
    if p < T::FLUSH_THRESHOLD {
        T::lit(0.0)
    } else {
        p
    }
}

/// `xᵉ` for x in (0, 1) by binary exponentiation in f64, returning 0 as
/// soon as the result is known to be below `FLUSH_THRESHOLD` (so no
/// intermediate is ever below 2⁻⁶⁴).
#[inline(always)]
fn pow_integer<T: Real>(x: T, mut e: u32) -> T {
    let threshold = T::FLUSH_THRESHOLD.to_f64();
    let mut base = x.to_f64();
    let mut acc = 1.0_f64;
    loop {
        if e & 1 == 1 {
            acc *= base;
            if acc < threshold {
                return T::lit(0.0);
            }
        }
        e >>= 1;
        if e == 0 {
            return T::from_f64(acc);
        }
        if base < threshold {
            // Every remaining factor is below the threshold and acc ≤ 1.
            return T::lit(0.0);
        }
        base *= base;
    }
}

/// `log₂ x` for finite x > 0: exponent from the bits, mantissa m in
/// [√½, √2) through the series
/// `log₂ m = (2/ln 2)·(t + t³/3 + t⁵/5 + t⁷/7)`, `t = (m − 1)/(m + 1)`,
/// |t| ≤ 0.1716; truncation error ≤ (2/(9 ln 2))·t⁹ ≤ 4.2e-8.
#[inline(always)]
fn log2_fast<T: Real>(x: T) -> T {
    let one = T::lit(1.0);
    // 2^(mantissa bits + 2): lifts subnormals into the normal range.
    let (x, lifted) = if x < T::MIN_POSITIVE {
        (x * T::LIFT, T::MANT as i32 + 2)
    } else {
        (x, 0)
    };
    let bits = x.to_bits64();
    #[expect(
        clippy::cast_possible_truncation,
        reason = "the sign and exponent fields"
    )]
    let mut e = (bits >> T::MANT) as i32 - T::BIAS - lifted;
    #[expect(clippy::cast_sign_loss, reason = "the bias is positive")]
    let mut m = T::from_bits64((bits & T::MANT_MASK) | ((T::BIAS as u64) << T::MANT));
    if m > T::SQRT_2 {
        m = m * T::lit(0.5);
        e += 1;
    }
    // m − 1 is exact (Sterbenz), so t keeps full relative accuracy near x = 1.
    let t = (m - one) / (m + one);
    let t2 = t * t;
    let [c1, c3, c5, c7] = T::LOG2_SERIES;
    let series = t * (c1 + t2 * (c3 + t2 * (c5 + t2 * c7)));
    T::from_i32(e) + series
}

/// `2ʸ` for y in [−32, 0]: `2ᵏ·2ᶠ`, k = round(y), f in [−½, ½], with the
/// degree-7 Taylor polynomial of `e^(f·ln 2)` (truncation ≤ 5.3e-9 relative).
#[inline(always)]
fn exp2_fast<T: Real>(y: T) -> T {
    let one = T::lit(1.0);
    // y − ½ in [−32.5, −½]; `as` truncates towards zero.
    let k = (y - T::lit(0.5)).to_i32();
    let f = (y - T::from_i32(k)) * T::LN_2;
    let [p2, p3, p4, p5, p6, p7] = T::EXP2_SERIES;
    let p = one + f * (one + f * (p2 + f * (p3 + f * (p4 + f * (p5 + f * (p6 + f * p7))))));
    #[expect(clippy::cast_sign_loss, reason = "k + bias ≥ 94 for y ≥ −32")]
    let scale = T::from_bits64(((k + T::BIAS) as u64) << T::MANT);
    p * scale
}

/// `xⁿ = 2^(n·log₂ x)` for x in (0, 1), zero below `FLUSH_THRESHOLD`.
#[inline(always)]
#[expect(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "NaN must take the early return"
)]
fn pow_fast<T: Real>(x: T, n: T) -> T {
    let y = n * log2_fast(x);
    // 2ʸ < 2⁻³² = FLUSH_THRESHOLD exactly when y < −32 (also catches −∞).
    if !(y >= T::lit(-32.0)) {
        return T::lit(0.0);
    }
    exp2_fast(y)
}

/// The body of `specular_power` for both precisions.
#[inline(always)]
pub(crate) fn specular_power<T: Real>(x: T, n: T, power: crate::SpecularPower) -> T {
    Power::new(n, power).eval(x)
}

/// Declares `FLUSH_THRESHOLD` and `specular_power` for one float type.
macro_rules! power_items {
    ($t:ident, $path:literal) => {
        /// Specular powers below this value are returned as exactly 0.
        ///
        /// ```text
        /// FLUSH_THRESHOLD = 2⁻³² ≈ 2.33e-10
        /// ```
        ///
        /// Why this size: a flushed term contributes less than `2⁻³²·ks·Il`,
        /// which is below one 8-bit step (1/255) for any intensity `Il < 1.6e7`,
        /// and below half an f32 ULP of anything ≥ 2⁻⁸ it is added to. Why at
        /// all: without it, `xⁿ` for high n runs into subnormal numbers (below
        /// 1.2e-38 in f32), whose arithmetic was measured 35× slower; with it,
        /// every intermediate of every option stays ≥ 2⁻⁶⁴ (normal). The same
        /// value in f32 and f64 so both paths put their zeros in the same places.
        pub const FLUSH_THRESHOLD: $t = <$t as crate::float::Real>::FLUSH_THRESHOLD;

        /// `xⁿ` for the specular term, evaluated as `power` says.
        ///
        /// ```text
        /// Powf     xⁿ = powf(x, n)                                   the reference
        /// Integer  xⁿ by squaring (in f64) if n ∈ {0, 1, …, 2³² − 1}, else powf
        /// Fast     xⁿ ≈ 2^(n·log₂ x), polynomial log₂ and exp₂
        /// Schlick  xⁿ ≈ x / (n − n·x + x)                           (Schlick 1994)
        /// ```
        ///
        /// Policy, the same for every option: `x ≤ 0` (and NaN) gives 0 for every n,
        /// so `0⁰` never arises and a negative cosine never gives a positive power
        /// (`powf(−0.5, 10)` would be 9.8e-4); `x ≥ 1` gives exactly 1 for every n
        /// (the mirror direction gives exactly `ks·Il`); `n < 0` (and NaN) is
        /// treated as 0, and `n = 0` gives 1 for every x in (0, 1]; results below
        /// [`FLUSH_THRESHOLD`] are 0. The result is always in [0, 1].
        ///
        /// Error against the exact `xⁿ` (x in (0, 1), n in [0, 10⁴]), as checked by
        /// the tests; `docs/lighting.md` has the measured values:
        ///
        /// ```text
        /// Powf     ≤ 2 ULP relative (measured with glibc: correctly rounded)
        /// Integer  ≤ 2 ULP relative in f32 (f64 squaring: ≤ n·2⁻⁵³ before the final
        ///          rounding; measured: correctly rounded); f64: ≤ (4 + n)·2⁻⁵²
        /// Fast     ≤ 1e-5 relative in f32 and f64 (measured maximum 3.8e-6)
        /// Schlick  a different function: the same value at x = 0, x = 1, n = 0 and n = 1;
        ///          for n ≥ 1 the absolute difference is below 0.2036 (its limit as n → ∞);
        ///          for 0 < n < 1 it is larger (0.45 at n = 0.25)
        /// ```
        ///
        /// Source of the rational form: C. Schlick, "A Fast Alternative to
        /// Phong's Specular Model", *Graphics Gems IV*, 1994, 385–387.
        ///
        #[doc = concat!("```\nuse ", $path, "::{specular_power, SpecularPower};\n")]
        #[doc = "assert_eq!(specular_power(0.5, 3.0, SpecularPower::Integer), 0.125);"]
        #[doc = "assert_eq!(specular_power(-0.5, 10.0, SpecularPower::Powf), 0.0);"]
        #[doc = "assert_eq!(specular_power(1.0, 1e4, SpecularPower::Fast), 1.0);"]
        #[doc = "assert_eq!(specular_power(0.5, 1.0, SpecularPower::Schlick), 0.5);\n```"]
        #[inline]
        #[must_use]
        pub fn specular_power(x: $t, n: $t, power: crate::SpecularPower) -> $t {
            crate::power::specular_power(x, n, power)
        }
    };
}

pub(crate) use power_items;
