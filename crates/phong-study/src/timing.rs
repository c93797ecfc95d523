//! Timing: medians of repeated runs, interleaved round-robin.
//!
//! On a shared machine the speed drifts (other processes, frequency scaling,
//! cache state). Timing every candidate's repeats back to back would let the
//! drift land on some candidates and not others; running one round over all
//! candidates, then the next round, spreads it over all of them alike, so the
//! *ratios* between candidates stay meaningful. The median of the rounds then
//! discards the rounds that another process disturbed. The first round is a
//! warm-up (page faults, caches, thread start-up) and is not timed.

use std::time::{Duration, Instant};

/// Summary of the timed repeats of one candidate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TimingStats {
    /// Median of the repeats (mean of the two middle ones for an even count).
    pub median: Duration,
    /// Fastest repeat.
    pub min: Duration,
    /// Slowest repeat.
    pub max: Duration,
    /// Number of timed repeats.
    pub repeats: u32,
}

impl TimingStats {
    /// Summarises a set of durations; all zero for an empty set.
    pub fn from_samples(samples: &[Duration]) -> Self {
        if samples.is_empty() {
            return Self::default();
        }
        let mut s = samples.to_vec();
        s.sort_unstable();
        let n = s.len();
        let median = if n % 2 == 1 {
            s[n / 2]
        } else {
            (s[n / 2 - 1] + s[n / 2]) / 2
        };
        Self {
            median,
            min: s[0],
            max: s[n - 1],
            repeats: u32::try_from(n).unwrap_or(u32::MAX),
        }
    }
}

/// Timed samples of several items, collected in interleaved rounds.
///
/// ```text
/// round r:   for i in 0..items { t[i][r] = duration of run(i) }
/// result[i] = TimingStats::from_samples(t[i])
/// ```
///
/// The caller runs the untimed warm-up round itself (it is where the error of
/// each candidate is measured) and then calls [`RoundRobin::round`] once per
/// timed round, so that it can report progress between rounds.
#[derive(Clone, Debug, Default)]
pub(crate) struct RoundRobin {
    samples: Vec<Vec<Duration>>,
}

impl RoundRobin {
    /// An empty collection for `items` items.
    pub(crate) fn new(items: usize) -> Self {
        Self {
            samples: vec![Vec::new(); items],
        }
    }

    /// Runs one timed round: `run(i)` for every item, in order, each timed.
    ///
    /// # Errors
    /// The first error returned by `run`, which stops the round (the samples of
    /// the round so far are kept).
    pub(crate) fn round<E>(&mut self, run: impl FnMut(usize) -> Result<(), E>) -> Result<(), E> {
        let origin = Instant::now();
        self.round_with_clock(|| origin.elapsed(), run)
    }

    /// [`RoundRobin::round`] with the clock passed in: `now()` is the time
    /// since any fixed origin (monotonic), read before and after each run.
    fn round_with_clock<E>(
        &mut self,
        mut now: impl FnMut() -> Duration,
        mut run: impl FnMut(usize) -> Result<(), E>,
    ) -> Result<(), E> {
        for (i, s) in self.samples.iter_mut().enumerate() {
            let start = now();
            run(i)?;
            s.push(now().saturating_sub(start));
        }
        Ok(())
    }

    /// The summary of every item's samples.
    pub(crate) fn stats(&self) -> Vec<TimingStats> {
        self.samples
            .iter()
            .map(|s| TimingStats::from_samples(s))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ms(v: u64) -> Duration {
        Duration::from_millis(v)
    }

    #[test]
    fn median_of_odd_and_even_counts() {
        let s = TimingStats::from_samples(&[ms(5), ms(1), ms(9)]);
        assert_eq!(s.median, ms(5), "odd count: middle value");
        assert_eq!((s.min, s.max, s.repeats), (ms(1), ms(9), 3), "extremes");
        let s = TimingStats::from_samples(&[ms(4), ms(1), ms(2), ms(100)]);
        assert_eq!(s.median, ms(3), "even count: mean of the middle two");
        assert_eq!(
            TimingStats::from_samples(&[]),
            TimingStats::default(),
            "empty"
        );
    }

    proptest::proptest! {
        #[test]
        fn median_lies_between_min_and_max(v in proptest::collection::vec(0u64..1_000_000, 1..30)) {
            let d: Vec<Duration> = v.iter().map(|&n| Duration::from_nanos(n)).collect();
            let s = TimingStats::from_samples(&d);
            proptest::prop_assert!(s.min <= s.median && s.median <= s.max, "{s:?}");
            proptest::prop_assert_eq!(s.repeats as usize, d.len());
            proptest::prop_assert_eq!(s.min, *d.iter().min().unwrap());
            proptest::prop_assert_eq!(s.max, *d.iter().max().unwrap());
            // At least half of the samples are ≤ the median and half ≥ it.
            let below = d.iter().filter(|&&x| x <= s.median).count();
            let above = d.iter().filter(|&&x| x >= s.median).count();
            proptest::prop_assert!(2 * below >= d.len() && 2 * above >= d.len(), "{s:?}");
        }
    }

    #[test]
    fn median_ignores_one_disturbed_round() {
        let s = TimingStats::from_samples(&[ms(10), ms(11), ms(500), ms(10), ms(12)]);
        assert_eq!(s.median, ms(11), "outlier discarded");
    }

    #[test]
    fn rounds_interleave_items() {
        let mut calls = Vec::new();
        let mut rr = RoundRobin::new(3);
        for _ in 0..2 {
            rr.round::<()>(|i| {
                calls.push(i);
                Ok(())
            })
            .unwrap();
        }
        assert_eq!(
            calls,
            vec![0, 1, 2, 0, 1, 2],
            "items in order, round after round"
        );
        let stats = rr.stats();
        assert_eq!(stats.len(), 3, "one summary per item");
        assert!(stats.iter().all(|s| s.repeats == 2), "two rounds");
    }

    #[test]
    fn slower_item_gets_larger_median() {
        // A fake clock that each run advances by its item's cost, so the
        // samples are exact and the test does not depend on the machine's load.
        let clock = std::cell::Cell::new(Duration::ZERO);
        let cost = |i: usize, round: u64| ms(if i == 0 { 1 + round } else { 20 + 10 * round });
        let mut rr = RoundRobin::new(2);
        for round in 0..3 {
            rr.round_with_clock::<()>(
                || clock.get(),
                |i| {
                    clock.set(clock.get() + cost(i, round));
                    Ok(())
                },
            )
            .unwrap();
        }
        let stats = rr.stats();
        assert_eq!(stats[0].median, ms(2), "item 0: 1, 2, 3 ms");
        assert_eq!(stats[1].median, ms(30), "item 1: 20, 30, 40 ms");
        assert_eq!((stats[1].min, stats[1].max), (ms(20), ms(40)), "extremes");
    }

    #[test]
    fn the_real_clock_measures_at_least_the_sleep() {
        // `sleep` never returns early, so this holds however loaded the machine is.
        let mut rr = RoundRobin::new(2);
        rr.round::<()>(|i| {
            std::thread::sleep(ms(if i == 0 { 1 } else { 5 }));
            Ok(())
        })
        .unwrap();
        let stats = rr.stats();
        assert!(stats[0].min >= ms(1), "{stats:?}");
        assert!(stats[1].min >= ms(5), "{stats:?}");
    }

    #[test]
    fn error_stops_the_round() {
        let mut n = 0;
        let mut rr = RoundRobin::new(4);
        let r = rr.round(|i| {
            n += 1;
            if i == 2 { Err("boom") } else { Ok(()) }
        });
        assert_eq!(r, Err("boom"), "error returned");
        assert_eq!(n, 3, "stopped at the failing item");
        assert_eq!(rr.stats()[0].repeats, 1, "samples before the error kept");
    }
}
