//! The sRGB transfer function (IEC 61966-2-1:1999) and its inverse.

/// The sRGB encoding of a linear value, clamped to [0, 1] first (NaN → 0).
///
/// ```text
/// srgb(x) = 12.92·x                   for x ≤ 0.0031308
///         = 1.055·x^(1/2.4) − 0.055   otherwise
/// ```
///
/// Error bound: within 2⁻⁵⁰ (about 9e-16) of the exact value of the formula: `libm`'s
/// `pow` is within 1 ulp and the scaling adds two roundings (tests check it against
/// values computed to 30 digits).
#[must_use]
pub fn srgb_encode(x: f64) -> f64 {
    let x = unit(x);
    if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * libm::pow(x, 1.0 / 2.4) - 0.055
    }
}

/// The linear value of an sRGB-encoded one, clamped to [0, 1] first (NaN → 0).
///
/// ```text
/// lin(v) = v / 12.92                    for v ≤ 0.04045
///        = ((v + 0.055) / 1.055)^2.4    otherwise
/// ```
///
/// Error bound: within 2⁻⁵⁰ of the exact value of the formula, as [`srgb_encode`];
/// `srgb_decode(srgb_encode(x))` is within 1e-14 of `x` (property test).
#[must_use]
pub fn srgb_decode(v: f64) -> f64 {
    let v = unit(v);
    if v <= 0.040_45 {
        v / 12.92
    } else {
        libm::pow((v + 0.055) / 1.055, 2.4)
    }
}

/// [`srgb_encode`] for an `f32` value: computed in f64 and rounded once, so within
/// half an f32 ulp (plus 2⁻⁵⁰) of the exact value.
#[must_use]
pub fn srgb_encode_f32(x: f32) -> f32 {
    srgb_encode(f64::from(x)) as f32
}

/// `x` clamped to [0, 1], NaN mapped to 0.
pub(crate) fn unit(x: f64) -> f64 {
    if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) }
}
