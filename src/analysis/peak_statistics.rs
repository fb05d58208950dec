//! Statistics of upward peaks, as the seed treats accelerations ("CG and bow accelerations are
//! treated by analysing statistic mean of peaks"; MODEL.md, "Post-processing that the seed
//! defines"): one peak per encounter cycle (the cycle maximum), then the mean of the peaks, the
//! highest peak, and the averages of the highest 1/3 and highest 1/10 of the peaks.
//!
//! "Upward" is the caller's sign: pass a signal that is positive upward (negate a z-down
//! acceleration first). This module knows no axes.
//!
//! Rounding of the fractions: of n peaks, the highest `max(1, ⌊n/3⌋)` form the "highest 1/3"
//! and the highest `max(1, ⌊n/10⌋)` the "highest 1/10" (rounded down, so the average is never
//! diluted by peaks below the fraction, but always at least one peak).

use super::error::AnalysisError;
use super::series::Series;

/// Mean, highest and highest-fraction averages of a set of peaks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakStatistics {
    /// Number of peaks n.
    pub count: usize,
    /// Mean of all peaks.
    pub mean: f64,
    /// Highest peak.
    pub highest: f64,
    /// Number of peaks in the highest 1/3: `max(1, ⌊n/3⌋)`.
    pub third_count: usize,
    /// Average of the highest 1/3 of the peaks.
    pub mean_highest_third: f64,
    /// Number of peaks in the highest 1/10: `max(1, ⌊n/10⌋)`.
    pub tenth_count: usize,
    /// Average of the highest 1/10 of the peaks.
    pub mean_highest_tenth: f64,
}

/// Number of peaks in "the highest 1/`denominator`" of `n`: `max(1, ⌊n/denominator⌋)`, but
/// never more than `n` (0 only for `n = 0`).
pub fn highest_fraction_count(n: usize, denominator: usize) -> usize {
    (n / denominator.max(1)).max(1).min(n)
}

impl PeakStatistics {
    /// Statistics of the given peak values, in any order. Sorts one copy (one allocation).
    ///
    /// Errors: [`AnalysisError::Empty`] for no peaks, [`AnalysisError::NonFinite`] (field
    /// `"peaks"`) for a non-finite one.
    pub fn from_peaks(peaks: &[f64]) -> Result<Self, AnalysisError> {
        Self::from_owned(peaks.to_vec())
    }

    /// As [`from_peaks`](Self::from_peaks), sorting the given buffer in place.
    fn from_owned(mut sorted: Vec<f64>) -> Result<Self, AnalysisError> {
        if let Some((index, &value)) = sorted.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(AnalysisError::NonFinite {
                field: "peaks",
                index,
                value,
            });
        }
        let n = sorted.len();
        if n == 0 {
            return Err(AnalysisError::Empty { what: "peaks" });
        }
        let mean = sorted.iter().sum::<f64>() / n as f64;
        sorted.sort_unstable_by(|a, b| b.total_cmp(a));
        let mean_of_top = |k: usize| sorted[..k].iter().sum::<f64>() / k as f64;
        let third_count = highest_fraction_count(n, 3);
        let tenth_count = highest_fraction_count(n, 10);
        Ok(Self {
            count: n,
            mean,
            highest: sorted[0],
            third_count,
            mean_highest_third: mean_of_top(third_count),
            tenth_count,
            mean_highest_tenth: mean_of_top(tenth_count),
        })
    }

    /// Statistics of the per-cycle maxima of complete cycle windows
    /// `[t0_s + iT, t0_s + (i+1)T)` (see [`Series::cycle_extrema`]).
    ///
    /// Errors: as [`Series::cycle_extrema`]; [`AnalysisError::Empty`] if no cycle is complete.
    pub fn per_cycle(series: &Series, t0_s: f64, period_s: f64) -> Result<Self, AnalysisError> {
        let peaks: Vec<f64> = series
            .cycle_extrema(t0_s, period_s)?
            .map(|c| c.max.value)
            .collect();
        Self::from_owned(peaks)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// Means of a few small integers are exact in floating point, up to one rounding of the
    /// final division: a few ulps of values of order 30.
    const SMALL_INTEGER_MEAN_TOL: f64 = 1e-13;

    #[test]
    fn highest_third_and_tenth_of_one_to_thirty() {
        // Peaks 1…30 in a scrambled order (7k mod 31 is a permutation of 1…30). Highest 1/3:
        // 21…30, mean 25.5; highest 1/10: 28, 29, 30, mean 29; mean 15.5; highest 30.
        let peaks: Vec<f64> = (1..=30).map(|k| ((7 * k) % 31) as f64).collect();
        let s = PeakStatistics::from_peaks(&peaks).unwrap();
        assert_eq!((s.count, s.third_count, s.tenth_count), (30, 10, 3));
        assert!((s.mean - 15.5).abs() < SMALL_INTEGER_MEAN_TOL);
        assert_eq!(s.highest, 30.0);
        assert!((s.mean_highest_third - 25.5).abs() < SMALL_INTEGER_MEAN_TOL);
        assert!((s.mean_highest_tenth - 29.0).abs() < SMALL_INTEGER_MEAN_TOL);
    }

    #[test]
    fn fractions_round_down_but_keep_one_peak() {
        // n = 7: ⌊7/3⌋ = 2 peaks (9, 8 → 8.5); ⌊7/10⌋ = 0 → 1 peak (9).
        let s = PeakStatistics::from_peaks(&[3.0, 9.0, 1.0, 7.0, 5.0, 2.0, 8.0]).unwrap();
        assert_eq!((s.third_count, s.tenth_count), (2, 1));
        assert!((s.mean_highest_third - 8.5).abs() < SMALL_INTEGER_MEAN_TOL);
        assert_eq!(s.mean_highest_tenth, 9.0);
        let one = PeakStatistics::from_peaks(&[-2.0]).unwrap();
        assert_eq!(
            (
                one.mean,
                one.highest,
                one.mean_highest_third,
                one.mean_highest_tenth
            ),
            (-2.0, -2.0, -2.0, -2.0)
        );
        assert_eq!(highest_fraction_count(0, 3), 0);
        assert_eq!(highest_fraction_count(2, 3), 1);
        assert_eq!(highest_fraction_count(20, 10), 2);
    }

    #[test]
    fn per_cycle_peaks_of_a_sine_are_its_amplitude() {
        // Every cycle maximum of a sin(ωt) is a (to the parabola bound of the peaks module,
        // max|x'''| = aω³), so every statistic is a.
        let (a, period) = (2.5, 0.5);
        let omega = TAU / period;
        let h = period / 100.0;
        let tol = a * omega.powi(3) * h.powi(3) / (9.0 * 3f64.sqrt());
        let t: Vec<f64> = (0..=1200).map(|k| k as f64 * h).collect();
        let x: Vec<f64> = t.iter().map(|&s| a * (omega * s).sin()).collect();
        let s = PeakStatistics::per_cycle(&Series::new(&t, &x).unwrap(), 0.0, period).unwrap();
        assert_eq!(s.count, 12);
        for v in [
            s.mean,
            s.highest,
            s.mean_highest_third,
            s.mean_highest_tenth,
        ] {
            assert!((v - a).abs() <= tol);
        }
    }

    #[test]
    fn empty_and_bad_input_are_errors() {
        assert!(matches!(
            PeakStatistics::from_peaks(&[]),
            Err(AnalysisError::Empty { .. })
        ));
        assert!(matches!(
            PeakStatistics::from_peaks(&[1.0, f64::INFINITY]),
            Err(AnalysisError::NonFinite { index: 1, .. })
        ));
        let empty = Series::new(&[], &[]).unwrap();
        assert!(PeakStatistics::per_cycle(&empty, 0.0, 1.0).is_err());
    }
}
