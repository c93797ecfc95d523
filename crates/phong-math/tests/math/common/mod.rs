//! Shared strategies and helpers for the integration tests.
//!
//! Unit vectors are built from a uniform height `z` and an azimuth `φ`
//! (Archimedes: uniform on the sphere), never by rejection, so that
//! shrinking stays on the sphere.

#![allow(dead_code, reason = "each test file uses a different subset")]
#![allow(
    unused_imports,
    reason = "each test file uses a different subset of the shared strategies"
)]

use phong_math::glam::{DQuat, DVec3, Vec3};
use proptest::prelude::*;

/// The unit-vector strategies every crate's tests share.
pub(crate) use phong_testkit::{unit_dvec3, unit_vec3};

/// A random rotation (unit quaternion from a uniform axis and angle).
pub(crate) fn rotation() -> impl Strategy<Value = DQuat> {
    (unit_dvec3(), -core::f64::consts::PI..core::f64::consts::PI)
        .prop_map(|(axis, angle)| DQuat::from_axis_angle(axis, angle))
}

/// A power of ten for `f32` vectors: 10^k, k in −35..=35.
pub(crate) fn f32_magnitude() -> impl Strategy<Value = f32> {
    (-35i32..=35).prop_map(|k| 10f32.powi(k))
}

/// An `f32` vector of any direction and a magnitude from 10⁻³⁵ to 10³⁵.
pub(crate) fn vec3_any_scale() -> impl Strategy<Value = Vec3> {
    (unit_vec3(), f32_magnitude()).prop_map(|(u, m)| u * m)
}

/// A point with coordinates in [−1, 1].
pub(crate) fn point() -> impl Strategy<Value = Vec3> {
    proptest::array::uniform3(-1.0f32..=1.0).prop_map(Vec3::from)
}

/// A point with coordinates in [−1, 1] (`f64`).
pub(crate) fn dpoint() -> impl Strategy<Value = DVec3> {
    proptest::array::uniform3(-1.0f64..=1.0).prop_map(DVec3::from)
}

/// Distance from `a` to the exact value `exact`, in ulps of `exact` rounded
/// to `f32` (subnormal spacing below `f32::MIN_POSITIVE`).
pub(crate) fn ulps_f32(a: f32, exact: f64) -> f64 {
    let e = exact as f32;
    let spacing = if e.abs() < f32::MIN_POSITIVE {
        f64::from(f32::MIN_POSITIVE) * f64::from(f32::EPSILON)
    } else {
        let bits = e.abs().to_bits();
        f64::from(f32::from_bits(bits + 1)) - f64::from(f32::from_bits(bits))
    };
    (f64::from(a) - exact).abs() / spacing
}

/// Largest per-component [`ulps_f32`] distance.
pub(crate) fn max_ulps_f32(a: Vec3, exact: DVec3) -> f64 {
    ulps_f32(a.x, exact.x)
        .max(ulps_f32(a.y, exact.y))
        .max(ulps_f32(a.z, exact.z))
}

/// Largest per-component absolute difference.
pub(crate) fn max_abs_diff(a: DVec3, b: DVec3) -> f64 {
    (a - b).abs().max_element()
}

/// The textbook normal in `f64`: `normalize((v1 − v0) × (v2 − v0))`. For `f32`
/// vertices the differences and products are exact in `f64`, so this is a
/// reference to about 10⁻¹⁶ × (aspect ratio), far below one `f32` ulp.
pub(crate) fn reference_normal(v0: Vec3, v1: Vec3, v2: Vec3) -> DVec3 {
    let (a, b, c) = (v0.as_dvec3(), v1.as_dvec3(), v2.as_dvec3());
    (b - a).cross(c - a).normalize()
}

/// A unit vector `a` and a unit vector `b` at an angle `θ` from it, with
/// `log10 θ` uniform in `[log10 θ_min, log10 π]`: small angles (where
/// independent uniform pairs almost never land) are as likely as large ones.
/// Built in `f64` without rejection: `b = a·cos θ + ŵ·sin θ`, `ŵ ⊥ a`.
pub(crate) fn dpair_log_angle(theta_min: f64) -> impl Strategy<Value = (DVec3, DVec3)> {
    let (lo, hi) = (theta_min.log10(), core::f64::consts::PI.log10());
    (unit_dvec3(), 0.0f64..core::f64::consts::TAU, lo..=hi).prop_map(|(a, phi, e)| {
        let theta = 10f64.powf(e);
        let (u, v) = a.any_orthonormal_pair();
        let w = u * phi.cos() + v * phi.sin();
        (a, a * theta.cos() + w * theta.sin())
    })
}

/// A magnitude for `f32` vectors over the whole normal range: `10^k` with
/// `k` uniform in `[−38, log10 MAX]` (from 10⁻³⁸ to `f32::MAX`).
pub(crate) fn f32_full_magnitude() -> impl Strategy<Value = f32> {
    (-38.0f64..=f64::from(f32::MAX).log10()).prop_map(|k| (10f64.powf(k) as f32).min(f32::MAX))
}

/// An `f32` vector of any direction and a magnitude from 10⁻³⁸ to `f32::MAX`
/// (components may be subnormal).
pub(crate) fn vec3_full_range() -> impl Strategy<Value = Vec3> {
    (unit_vec3(), f32_full_magnitude()).prop_map(|(u, m)| u * m)
}

/// A double-double number `hi + lo` (|lo| ≤ ½ ulp(hi)): about 106 bits, enough
/// to judge `f64` results to a small fraction of an ulp. Test-side only,
/// written from Dekker (1971) and Shewchuk (1997) with `mul_add` for the
/// exact product.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dd(pub(crate) f64, pub(crate) f64);

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}

fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd(s, b - (s - a))
}

impl Dd {
    /// An exact `f64`.
    pub(crate) fn from_f64(x: f64) -> Self {
        Dd(x, 0.0)
    }
    /// An `i128`, to 106 bits.
    pub(crate) fn from_i128(x: i128) -> Self {
        let hi = x as f64;
        quick_two_sum(hi, (x - hi as i128) as f64)
    }
    /// The exact product of two `f64`.
    pub(crate) fn product(a: f64, b: f64) -> Self {
        let p = a * b;
        Dd(p, a.mul_add(b, -p))
    }
    pub(crate) fn add(self, o: Self) -> Self {
        let s = two_sum(self.0, o.0);
        quick_two_sum(s.0, s.1 + self.1 + o.1)
    }
    pub(crate) fn neg(self) -> Self {
        Dd(-self.0, -self.1)
    }
    pub(crate) fn sub(self, o: Self) -> Self {
        self.add(o.neg())
    }
    pub(crate) fn mul(self, o: Self) -> Self {
        let p = Self::product(self.0, o.0);
        quick_two_sum(p.0, p.1 + self.0 * o.1 + self.1 * o.0)
    }
    pub(crate) fn div(self, o: Self) -> Self {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd(q1, 0.0)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd(q2, 0.0)));
        quick_two_sum(q1, q2).add(Dd(r.0 / o.0, 0.0))
    }
    pub(crate) fn sqrt(self) -> Self {
        let x = self.0.sqrt();
        let r = self.sub(Self::product(x, x));
        quick_two_sum(x, r.0 / (2.0 * x))
    }
    /// `|got − self|`, rounded once.
    pub(crate) fn distance(self, got: f64) -> f64 {
        ((got - self.0) - self.1).abs()
    }
}

/// The unit vector along `v` to about 10⁻³⁰ (`v` must not overflow when
/// squared: scale it by a power of two first).
pub(crate) fn dd_unit(v: [Dd; 3]) -> [Dd; 3] {
    let len = v[0]
        .mul(v[0])
        .add(v[1].mul(v[1]))
        .add(v[2].mul(v[2]))
        .sqrt();
    v.map(|c| c.div(len))
}

/// `u × v` to about 10⁻³⁰·|u||v| from exact products.
pub(crate) fn dd_cross(u: DVec3, v: DVec3) -> [Dd; 3] {
    let d = |a: f64, b: f64, c: f64, e: f64| Dd::product(a, b).sub(Dd::product(c, e));
    [
        d(u.y, v.z, u.z, v.y),
        d(u.z, v.x, u.x, v.z),
        d(u.x, v.y, u.y, v.x),
    ]
}

/// Largest per-component distance from `got` to the double-double `exact`.
pub(crate) fn max_dd_distance(got: DVec3, exact: [Dd; 3]) -> f64 {
    exact[0]
        .distance(got.x)
        .max(exact[1].distance(got.y))
        .max(exact[2].distance(got.z))
}

/// The exact cross product of two integer vectors (components below 2⁶²).
pub(crate) fn cross_i128(u: [i128; 3], v: [i128; 3]) -> [i128; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// The exact unit normal of the counter-clockwise integer triangle `v`, to
/// about 10⁻³⁰ per component (coordinates below 2⁶⁰ in magnitude).
pub(crate) fn exact_normal_i128(v: [[i64; 3]; 3]) -> [Dd; 3] {
    let e = |a: [i64; 3], b: [i64; 3]| [0, 1, 2].map(|k| i128::from(b[k]) - i128::from(a[k]));
    let n = cross_i128(e(v[0], v[1]), e(v[0], v[2]));
    // Bring the largest component near 1 (a power of two, exact in Dd).
    let m = n.iter().map(|c| c.unsigned_abs()).max().unwrap_or(0).max(1);
    let k = 127 - m.leading_zeros() as i32;
    let s = 2f64.powi(-k);
    dd_unit(n.map(|c| {
        let d = Dd::from_i128(c);
        Dd(d.0 * s, d.1 * s)
    }))
}

/// The unit cube (8 shared vertices) with side `i` split along its second diagonal
/// where bit `i` of `diagonals` is set, along its first otherwise: 12 triangles,
/// counter-clockwise seen from outside.
pub(crate) fn cube(diagonals: u8) -> (Vec<Vec3>, Vec<[u32; 3]>) {
    let p: Vec<Vec3> = (0..8)
        .map(|i| Vec3::new((i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32))
        .collect();
    // Quads counter-clockwise seen from outside.
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut t = Vec::new();
    for (i, q) in quads.iter().enumerate() {
        if diagonals >> i & 1 == 0 {
            t.extend([[q[0], q[1], q[2]], [q[0], q[2], q[3]]]);
        } else {
            t.extend([[q[0], q[1], q[3]], [q[1], q[2], q[3]]]);
        }
    }
    (p, t)
}
