//! A small seeded generator for benchmarks and examples whose inputs must be the
//! same on every run (so timings and instruction counts compare).

use glam::DVec3;

/// `SplitMix64` (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014): a 64-bit state advanced by the golden-ratio increment
/// and mixed by two multiply–xorshift rounds.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next value, uniform on [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A unit vector, uniform on the sphere (uniform height and azimuth).
    pub fn unit(&mut self) -> DVec3 {
        let z = 2.0 * self.next_f64() - 1.0;
        let phi = std::f64::consts::TAU * self.next_f64();
        let r = (1.0 - z * z).sqrt();
        DVec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    /// A point uniform in the cube [−1, 1)³.
    pub fn point(&mut self) -> DVec3 {
        DVec3::new(self.next_f64(), self.next_f64(), self.next_f64()) * 2.0 - DVec3::ONE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first outputs of the reference implementation for seed 0
    /// (0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4: Vigna's `splitmix64.c`).
    #[test]
    fn matches_the_reference_sequence() {
        let mut r = SplitMix64(0);
        let expect = [0xe220_a839_7b1d_cdafu64, 0x6e78_9e6a_a1b9_65f4];
        for e in expect {
            let got = r.next_f64();
            assert_eq!(
                got,
                (e >> 11) as f64 / (1u64 << 53) as f64,
                "SplitMix64 output"
            );
        }
    }

    #[test]
    fn units_are_unit_and_points_in_the_cube() {
        let mut r = SplitMix64(7);
        for _ in 0..1000 {
            let u = r.unit();
            assert!((u.length() - 1.0).abs() < 1e-15, "|u| = {}", u.length());
            let p = r.point();
            assert!(p.abs().max_element() <= 1.0, "p = {p}");
        }
    }
}
