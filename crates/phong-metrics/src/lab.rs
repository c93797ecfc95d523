//! CIE 1976 L*a*b* of linear sRGB colours and the colour difference ΔE*ab.

use crate::srgb::unit;

/// CIE 1976 L\*a\*b\* of a linear sRGB colour (each channel clamped to [0, 1], NaN → 0),
/// with the D65 white of the sRGB standard.
///
/// ```text
/// [X Y Z] = M · [r g b]           M: IEC 61966-2-1 (linear sRGB → XYZ)
/// L* = 116·f(Y/Yn) − 16,  a* = 500·(f(X/Xn) − f(Y/Yn)),  b* = 200·(f(Y/Yn) − f(Z/Zn))
/// f(t) = t^(1/3) for t > (6/29)³, t/(3·(6/29)²) + 4/29 otherwise        (CIE 15:2004)
/// (Xn, Yn, Zn) = (0.95047, 1, 1.08883)
/// ```
///
/// White is (100, 0, 0) to 1e-4 (the matrix rows, given to 7 digits, sum to the white
/// point to that precision), black (0, 0, 0) exactly. Error bound: the arithmetic is
/// within 1e-12 of the exact value of the formula for every input (a few roundings of
/// values below 500; `cbrt` is within 1 ulp).
#[must_use]
pub fn linear_srgb_to_lab(rgb: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = rgb.map(unit);
    let x = (0.412_456_4 * r + 0.357_576_1 * g + 0.180_437_5 * b) / 0.950_47;
    let y = 0.212_672_9 * r + 0.715_152_2 * g + 0.072_175_0 * b;
    let z = (0.019_333_9 * r + 0.119_192_0 * g + 0.950_304_1 * b) / 1.088_83;
    let f = |t: f64| {
        const D: f64 = 6.0 / 29.0;
        if t > D * D * D {
            libm::cbrt(t)
        } else {
            t / (3.0 * D * D) + 4.0 / 29.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// ΔE\*ab (CIE 1976) of two linear sRGB colours: the Euclidean distance of their
/// [`linear_srgb_to_lab`] values. About 2.3 is a just-noticeable difference (Sharma,
/// *Digital Color Imaging Handbook*, 2003); black against white is 100.
///
/// Error bound: within 1e-11 of the exact distance of the two L\*a\*b\* values
/// (each within 1e-12; the square root adds half an ulp). Symmetric, 0 for equal
/// colours, never NaN.
#[must_use]
pub fn delta_e76(a: [f64; 3], b: [f64; 3]) -> f64 {
    let (p, q) = (linear_srgb_to_lab(a), linear_srgb_to_lab(b));
    let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
    libm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
}
