//! Which instruction set the tile loop runs with, chosen at run time.
//!
//! The hot loop (visibility, interpolation, lighting over
//! [`phong_lighting::LANES`] lanes) is written once, generic over a
//! [`pulp::Simd`] token, with every function `#[inline(always)]`: the
//! lighting, the interpolation, the unit vectors, the clamp and the colour
//! packing with the token's vector operations, the visibility pass as plain
//! loops over fixed-size lane arrays that the compiler vectorises. The
//! [`pulp`] crate compiles that one body several times, each inside a
//! function with different `#[target_feature]`s (AVX-512, AVX2 + FMA, the
//! target's baseline: SSE2 on x86-64, NEON on aarch64), and picks the widest
//! the CPU has at run time: so the ordinary release binary uses 512-bit
//! vectors where they exist and still runs on any x86-64. `pulp` holds the
//! one `unsafe` call this needs (a `#[target_feature]` function is called
//! only after the feature was detected); the workspace itself stays
//! `forbid(unsafe_code)`.
//!
//! The lanes never use fused multiply-adds (Rust does not contract `a·b + c`),
//! and `sqrt` and `/` are correctly rounded on every instruction set, so
//! every path gives the same bits: the image does not depend on the CPU.
//! The tests render with every path the machine has and compare them.
//!
//! Alternatives turned down: `multiversion` (its macro expands to `unsafe`
//! in our crate, which `forbid(unsafe_code)` rejects); `fearless_simd` (needs
//! Rust 1.89 and its own vector types for every operation, where plain loops
//! vectorise as well here); `wide` and `safe_arch` (chosen at compile time
//! only: the release binary would be SSE2).

use pulp::{Simd, WithSimd};

/// The instruction set of the tile loop.
///
/// `Auto` (the default) takes the widest the CPU has. The others force a
/// path, for tests and measurements: asking for one the CPU lacks falls back
/// to the widest it has below it ([`SimdPath::resolve`] tells which ran).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
#[non_exhaustive]
pub enum SimdPath {
    /// The widest path this CPU supports.
    #[default]
    Auto,
    /// No lanes: one scalar `phong_lighting::shade` call per pixel, the
    /// reference the lane paths are tested against (slowest).
    Scalar,
    /// Lanes compiled for the target's baseline (SSE2 on x86-64, NEON on
    /// aarch64, scalar code elsewhere).
    Baseline,
    /// Lanes with AVX2 and FMA (x86-64-v3).
    Avx2,
    /// Lanes with AVX-512 F/BW/CD/DQ/VL (x86-64-v4).
    Avx512,
}

impl SimdPath {
    /// Every path, narrowest first.
    pub const ALL: [SimdPath; 4] = [
        SimdPath::Scalar,
        SimdPath::Baseline,
        SimdPath::Avx2,
        SimdPath::Avx512,
    ];

    /// The path that actually runs for this request on this CPU: `Auto`
    /// becomes the widest available one, an unavailable one the widest
    /// available below it.
    #[must_use]
    pub fn resolve(self) -> SimdPath {
        let best = best_available();
        match self {
            SimdPath::Auto => best,
            SimdPath::Scalar | SimdPath::Baseline => self,
            SimdPath::Avx512 => best,
            SimdPath::Avx2 => {
                if best == SimdPath::Avx512 {
                    SimdPath::Avx2
                } else {
                    best
                }
            }
        }
    }

    /// Whether this CPU runs this path as asked (no fallback).
    #[must_use]
    pub fn is_available(self) -> bool {
        self == SimdPath::Auto || self.resolve() == self
    }

    /// A short lower-case name: `auto`, `scalar`, `baseline`, `avx2`, `avx512`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            SimdPath::Auto => "auto",
            SimdPath::Scalar => "scalar",
            SimdPath::Baseline => "baseline",
            SimdPath::Avx2 => "avx2",
            SimdPath::Avx512 => "avx512",
        }
    }

    /// The path named `name` (as [`SimdPath::name`] gives it), if any.
    #[must_use]
    pub fn from_name(name: &str) -> Option<SimdPath> {
        [SimdPath::Auto]
            .into_iter()
            .chain(SimdPath::ALL)
            .find(|p| p.name() == name)
    }
}

#[cfg(target_arch = "x86_64")]
fn best_available() -> SimdPath {
    if pulp::x86::V4::try_new().is_some() {
        SimdPath::Avx512
    } else if pulp::x86::V3::try_new().is_some() {
        SimdPath::Avx2
    } else {
        SimdPath::Baseline
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn best_available() -> SimdPath {
    SimdPath::Baseline
}

/// Whether any word of `words` is nonzero: an OR of its words, which the
/// compiler turns into one vector test (the mask tests of the lane code).
#[inline(always)]
pub(crate) fn any_word_set<S: Simd>(_simd: S, words: S::u32s) -> bool {
    pulp::bytemuck::cast_slice::<_, u32>(core::slice::from_ref(&words))
        .iter()
        .any(|&w| w != 0)
}

/// Runs `op` compiled for `path` (already resolved; `Scalar` and `Baseline`
/// run the baseline code). `op.with_simd` and everything it calls must be
/// `#[inline(always)]` for the target features to reach it.
#[inline(always)]
pub(crate) fn dispatch<Op: WithSimd>(path: SimdPath, op: Op) -> Op::Output {
    #[cfg(target_arch = "x86_64")]
    {
        match path {
            SimdPath::Avx512 => {
                if let Some(v4) = pulp::x86::V4::try_new() {
                    return Simd::vectorize(v4, op);
                }
            }
            SimdPath::Avx2 => {
                if let Some(v3) = pulp::x86::V3::try_new() {
                    return Simd::vectorize(v3, op);
                }
            }
            _ => {}
        }
    }
    let _ = path;
    Simd::vectorize(pulp::Scalar::new(), op)
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_lighting::LANES;

    /// `any_word_set` on every path: false for no word set, true for each
    /// single word (each bit position of it) set. Every caller only skips
    /// work on `false`, so a wrong `true` changes no image: this is the test
    /// that sees it.
    #[test]
    fn any_word_set_sees_each_word_and_only_set_ones() {
        struct Op([u32; LANES]);
        impl WithSimd for Op {
            type Output = bool;
            #[inline(always)]
            fn with_simd<S: Simd>(self, simd: S) -> bool {
                S::as_simd_u32s(&self.0)
                    .0
                    .iter()
                    .any(|&v| any_word_set(simd, v))
            }
        }
        for path in SimdPath::ALL.into_iter().filter(|p| p.is_available()) {
            assert!(!dispatch(path, Op([0; LANES])), "{path:?}: all zero");
            for lane in 0..LANES {
                for bit in [0, 17, 31] {
                    let mut words = [0; LANES];
                    words[lane] = 1 << bit;
                    assert!(dispatch(path, Op(words)), "{path:?}: lane {lane} bit {bit}");
                }
            }
        }
    }
}
