//! Orders of convergence and Pareto fronts.

/// Least-squares slope and intercept of `log₁₀ y` against `log₁₀ x`.
///
/// ```text
/// minimise Σᵢ (log y_i − (a + b·log x_i))²
/// b = Σ (u − ū)(v − v̄) / Σ (u − ū)²,   u = log₁₀ x,  v = log₁₀ y,   a = v̄ − b·ū
/// ```
///
/// Points with a non-finite or non-positive coordinate are skipped. Returns
/// `None` with fewer than two usable points or when all `x` are equal.
///
/// Error bound: the sums are formed in f64 over centred values, so for the
/// dozens of points of the study the slope is exact to about 1e-12 relative
/// (the test fits an exact power law).
pub fn log_log_fit(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| x.is_finite() && y.is_finite() && *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.log10(), y.log10()))
        .collect();
    if logs.len() < 2 {
        return None;
    }
    let n = logs.len() as f64;
    let mu = logs.iter().map(|p| p.0).sum::<f64>() / n;
    let mv = logs.iter().map(|p| p.1).sum::<f64>() / n;
    let (mut suv, mut suu) = (0.0, 0.0);
    for (u, v) in &logs {
        suv += (u - mu) * (v - mv);
        suu += (u - mu) * (u - mu);
    }
    if suu <= 0.0 {
        return None;
    }
    let b = suv / suu;
    Some((b, mv - b * mu))
}

/// Indices of the Pareto-optimal points when both coordinates are to be
/// minimised (time, error), sorted by increasing first coordinate.
///
/// ```text
/// i is on the front  ⇔  no j with x_j ≤ x_i and y_j ≤ y_i and (x_j, y_j) ≠ (x_i, y_i)
/// ```
///
/// Of several identical points the first is kept. Points with a NaN coordinate
/// are never on the front.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len())
        .filter(|&i| !points[i].0.is_nan() && !points[i].1.is_nan())
        .collect();
    order.sort_by(|&a, &b| {
        points[a]
            .0
            .total_cmp(&points[b].0)
            .then(points[a].1.total_cmp(&points[b].1))
            .then(a.cmp(&b))
    });
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for i in order {
        if points[i].1 < best {
            best = points[i].1;
            front.push(i);
        }
    }
    front
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    /// A fit of exact power-law data in f64: rounding of the logarithms only.
    const FIT: f64 = 1e-10;

    #[test]
    fn exact_power_laws_are_recovered() {
        for (b, a) in [(-0.5, 0.3), (-1.0, -2.0), (2.0, 0.0)] {
            let pts: Vec<(f64, f64)> = [20.0, 80.0, 320.0, 1280.0, 5120.0]
                .iter()
                .map(|&x: &f64| (x, 10f64.powf(a) * x.powf(b)))
                .collect();
            let (slope, intercept) = log_log_fit(&pts).unwrap();
            assert_relative_eq!(slope, b, epsilon = FIT);
            assert_relative_eq!(intercept, a, epsilon = FIT);
        }
    }

    #[test]
    fn degenerate_fits_are_none() {
        assert!(log_log_fit(&[]).is_none(), "no point");
        assert!(log_log_fit(&[(1.0, 1.0)]).is_none(), "one point");
        assert!(log_log_fit(&[(2.0, 1.0), (2.0, 3.0)]).is_none(), "equal x");
        assert!(
            log_log_fit(&[(0.0, 1.0), (-1.0, 3.0), (f64::NAN, 1.0)]).is_none(),
            "unusable"
        );
    }

    #[test]
    fn front_of_a_known_set() {
        // (time, error)
        let pts = [
            (1.0, 10.0),
            (2.0, 5.0),
            (3.0, 6.0),
            (4.0, 1.0),
            (0.5, 20.0),
            (4.0, 1.0),
        ];
        assert_eq!(pareto_front(&pts), vec![4, 0, 1, 3], "front sorted by time");
    }

    proptest! {
        #[test]
        fn fit_recovers_any_power_law(b in -3.0f64..3.0, a in -3.0f64..3.0, x0 in 1.0f64..100.0) {
            // Five points spread over two decades: the fit is exact up to rounding
            // of the logarithms (1e-9 leaves room for |b| up to 3).
            let pts: Vec<(f64, f64)> = (0..5)
                .map(|i| {
                    let x = x0 * 3f64.powi(i);
                    (x, 10f64.powf(a) * x.powf(b))
                })
                .collect();
            let (slope, intercept) = log_log_fit(&pts).unwrap();
            prop_assert!((slope - b).abs() < 1e-9, "{slope} vs {b}");
            prop_assert!((intercept - a).abs() < 1e-8, "{intercept} vs {a}");
        }

        #[test]
        fn front_is_not_dominated(pts in proptest::collection::vec((0.0f64..10.0, 0.0f64..10.0), 0..40)) {
            let front = pareto_front(&pts);
            for &i in &front {
                for (j, p) in pts.iter().enumerate() {
                    let dominates = p.0 <= pts[i].0 && p.1 <= pts[i].1 && *p != pts[i];
                    prop_assert!(!dominates, "{j} dominates {i}");
                }
            }
            // Every point off the front is dominated by (or equal to) a front point.
            for (j, p) in pts.iter().enumerate() {
                if !front.contains(&j) {
                    prop_assert!(front.iter().any(|&i| pts[i].0 <= p.0 && pts[i].1 <= p.1));
                }
            }
        }
    }
}
