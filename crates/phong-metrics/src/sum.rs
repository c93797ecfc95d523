//! Compensated summation (Neumaier 1974, the improved Kahan–Babuška sum).

/// A running sum whose error does not grow with the number of terms.
///
/// Error bound (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed.,
/// §4.3): `|computed − exact| ≤ 2ε·Σ|xᵢ| + O(n·ε²)·Σ|xᵢ|` with ε = 2⁻⁵³; for
/// non-negative terms and n < 2⁴⁰ that is below 3ε relative.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Sum {
    sum: f64,
    compensation: f64,
}

impl Sum {
    pub(crate) fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if self.sum.abs() >= x.abs() {
            self.compensation += (self.sum - t) + x;
        } else {
            self.compensation += (x - t) + self.sum;
        }
        self.sum = t;
    }

    pub(crate) fn value(self) -> f64 {
        self.sum + self.compensation
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compensates_what_a_plain_sum_loses() {
        // 1 + 1e-16 ten million times: a plain f64 sum stays at 1.
        let mut s = Sum::default();
        s.add(1.0);
        let mut plain = 1.0f64;
        for _ in 0..10_000_000 {
            s.add(1e-16);
            plain += 1e-16;
        }
        assert_eq!(plain, 1.0, "the plain sum loses every term");
        // Exact: 1 + 1e-9; three ulps of margin.
        assert!(
            (s.value() - (1.0 + 1e-9)).abs() < 3.0 * f64::EPSILON,
            "{}",
            s.value()
        );
    }
}
