//! The lanes' `Powf` power against the exact power, shared by the lanes tests
//! and the `lanes_error` example (which includes this file).

use phong_lighting::{FLUSH_THRESHOLD, LANES, Lanes, SpecularPower, specular_power_lanes};

/// The documented bound of the lanes' `Powf`: `xⁿ·(4 + 2·|n·log₂ x|)·ε`
/// relative to the exact power (ε = 2⁻²³).
pub(crate) fn powf_lanes_bound(x: f32, n: f32) -> f64 {
    let exact = f64::from(x).powf(f64::from(n));
    let y = f64::from(n) * f64::from(x).log2();
    exact * (4.0 + 2.0 * y.abs()) * f64::from(f32::EPSILON)
}

/// `(x, lanes, exact)` for each x of `xs` whose exact power `xⁿ` (f64) is not
/// flushed (at least 1.001 × `FLUSH_THRESHOLD`), `lanes` being the value of
/// `specular_power_lanes` with `Powf` (sixteen x at a time, a short last
/// chunk padded with 0.5).
pub(crate) fn unflushed_powf_lanes(
    xs: &[f32],
    n: f32,
) -> impl Iterator<Item = (f32, f64, f64)> + '_ {
    xs.chunks(LANES).flat_map(move |chunk| {
        let mut x = Lanes::splat(0.5);
        x.0[..chunk.len()].copy_from_slice(chunk);
        let p = specular_power_lanes(x, n, SpecularPower::Powf);
        chunk.iter().enumerate().filter_map(move |(i, &xi)| {
            let exact = f64::from(xi).powf(f64::from(n));
            (exact >= f64::from(FLUSH_THRESHOLD) * 1.001).then(|| (xi, f64::from(p.0[i]), exact))
        })
    })
}
