//! `xⁿ` for the specular term: the reference and the faster options.

/// Defines `FLUSH_THRESHOLD`, `specular_power` and the private `Power` for one float type.
///
/// `$U` is the unsigned integer of the same width, `$mant` the number of
/// explicit mantissa bits, `$bias` the exponent bias.
macro_rules! power_items {
    ($t:ident, $U:ident, $mant:literal, $bias:literal, $path:literal) => {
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
        pub const FLUSH_THRESHOLD: $t = 1.0 / 4_294_967_296.0;

        /// `n` as the option needs it, computed once per material.
        #[derive(Debug, Clone, Copy)]
        enum Power {
            Powf($t),
            /// An integer exponent, evaluated by squaring.
            Integer(u32),
            Fast($t),
            Schlick($t),
        }

        impl Power {
            /// Sanitises `n` (negative or NaN → 0) and picks the evaluation.
            #[inline(always)]
            fn new(n: $t, power: crate::SpecularPower) -> Self {
                let n = if n > 0.0 { n } else { 0.0 };
                match power {
                    crate::SpecularPower::Powf => Self::Powf(n),
                    crate::SpecularPower::Integer => {
                        // `n < 2³²` so that the cast is exact; `as` saturates anyway.
                        if n < 4_294_967_296.0 && ((n as u32) as $t) == n {
                            Self::Integer(n as u32)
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
            fn eval(self, x: $t) -> $t {
                if !(x > 0.0) {
                    return 0.0;
                }
                if x >= 1.0 {
                    return 1.0;
                }
                match self {
                    Self::Powf(n) => flush(crate::float::Real::pow_(x, n)),
                    Self::Integer(e) => pow_integer(x, e),
                    Self::Fast(n) => pow_fast(x, n),
                    Self::Schlick(n) => flush(x / (n * (1.0 - x) + x)),
                }
            }
        }

        #[inline(always)]
        fn flush(p: $t) -> $t {
            if p < FLUSH_THRESHOLD { 0.0 } else { p }
        }

        /// `xᵉ` for x in (0, 1) by binary exponentiation in f64, returning 0 as
        /// soon as the result is known to be below `FLUSH_THRESHOLD` (so no
        /// intermediate is ever below 2⁻⁶⁴).
        #[inline(always)]
        fn pow_integer(x: $t, mut e: u32) -> $t {
            let threshold = FLUSH_THRESHOLD as f64;
            let mut base = x as f64;
            let mut acc = 1.0_f64;
            loop {
                if e & 1 == 1 {
                    acc *= base;
                    if acc < threshold {
                        return 0.0;
                    }
                }
                e >>= 1;
                if e == 0 {
                    return acc as $t;
                }
                if base < threshold {
                    // Every remaining factor is below the threshold and acc ≤ 1.
                    return 0.0;
                }
                base *= base;
            }
        }

        /// `log₂ x` for finite x > 0: exponent from the bits, mantissa m in
        /// [√½, √2) through the series
        /// `log₂ m = (2/ln 2)·(t + t³/3 + t⁵/5 + t⁷/7)`, `t = (m − 1)/(m + 1)`,
        /// |t| ≤ 0.1716; truncation error ≤ (2/(9 ln 2))·t⁹ ≤ 4.2e-8.
        #[inline(always)]
        fn log2_fast(x: $t) -> $t {
            const MANT_MASK: $U = (1 << $mant) - 1;
            // 2^(mantissa bits + 2): lifts subnormals into the normal range.
            const LIFT: $t = (1u64 << ($mant + 2)) as $t;
            let (x, lifted) = if x < $t::MIN_POSITIVE {
                (x * LIFT, ($mant + 2) as i32)
            } else {
                (x, 0)
            };
            let bits = x.to_bits();
            let mut e = (bits >> $mant) as i32 - $bias - lifted;
            let mut m = $t::from_bits((bits & MANT_MASK) | (($bias as $U) << $mant));
            if m > core::$t::consts::SQRT_2 {
                m *= 0.5;
                e += 1;
            }
            // m − 1 is exact (Sterbenz), so t keeps full relative accuracy near x = 1.
            let t = (m - 1.0) / (m + 1.0);
            let t2 = t * t;
            const C1: $t = 2.0 / core::$t::consts::LN_2;
            const C3: $t = C1 / 3.0;
            const C5: $t = C1 / 5.0;
            const C7: $t = C1 / 7.0;
            let series = t * (C1 + t2 * (C3 + t2 * (C5 + t2 * C7)));
            e as $t + series
        }

        /// `2ʸ` for y in [−32, 0]: `2ᵏ·2ᶠ`, k = round(y), f in [−½, ½], with the
        /// degree-7 Taylor polynomial of `e^(f·ln 2)` (truncation ≤ 5.3e-9 relative).
        #[inline(always)]
        fn exp2_fast(y: $t) -> $t {
            // y − ½ in [−32.5, −½]; `as` truncates towards zero.
            let k = (y - 0.5) as i32;
            let f = (y - k as $t) * core::$t::consts::LN_2;
            const P2: $t = 1.0 / 2.0;
            const P3: $t = 1.0 / 6.0;
            const P4: $t = 1.0 / 24.0;
            const P5: $t = 1.0 / 120.0;
            const P6: $t = 1.0 / 720.0;
            const P7: $t = 1.0 / 5040.0;
            let p = 1.0 + f * (1.0 + f * (P2 + f * (P3 + f * (P4 + f * (P5 + f * (P6 + f * P7))))));
            let scale = $t::from_bits(((k + $bias) as $U) << $mant);
            p * scale
        }

        /// `xⁿ = 2^(n·log₂ x)` for x in (0, 1), zero below `FLUSH_THRESHOLD`.
        #[inline(always)]
        #[expect(
            clippy::neg_cmp_op_on_partial_ord,
            reason = "NaN must take the early return"
        )]
        fn pow_fast(x: $t, n: $t) -> $t {
            let y = n * log2_fast(x);
            // 2ʸ < 2⁻³² = FLUSH_THRESHOLD exactly when y < −32 (also catches −∞).
            if !(y >= -32.0) {
                return 0.0;
            }
            exp2_fast(y)
        }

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
            Power::new(n, power).eval(x)
        }
    };
}

pub(crate) use power_items;
