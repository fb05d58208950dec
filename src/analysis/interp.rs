//! Piecewise-linear interpolation of a [`Series`].
//!
//! Choice: a query outside `[t_first, t_last]` is an error ([`AnalysisError::OutsideSpan`]),
//! never a clamped or extrapolated value, so a window that runs off the end of a history is
//! reported instead of silently flattened. At a sample time the sample itself is returned
//! exactly.
//!
//! [`Cursor`] serves queries in increasing time in amortised O(1) each (it walks forward from
//! the last segment instead of searching), which the RMSE grid and the Fourier projection use.

use super::error::AnalysisError;
use super::series::Series;

impl Series<'_> {
    /// `x(t_q_s)` by linear interpolation between the bracketing samples (binary search,
    /// O(log n)). Needs at least one sample; a single-sample history answers only at its time.
    pub fn interpolate(&self, t_q_s: f64) -> Result<f64, AnalysisError> {
        Cursor::new(*self).at(t_q_s)
    }
}

/// Linear interpolation with a remembered segment, for monotone sequences of queries.
/// Backward queries are still answered correctly (by a fresh binary search).
#[derive(Debug, Clone, Copy)]
pub struct Cursor<'a> {
    series: Series<'a>,
    /// Index `i` of the segment `[t_i, t_{i+1}]` of the last answer.
    segment: usize,
}

impl<'a> Cursor<'a> {
    /// A cursor at the start of `series`.
    pub fn new(series: Series<'a>) -> Self {
        Self { series, segment: 0 }
    }

    /// `x(t_q_s)` by linear interpolation; see the module documentation for the rules.
    pub fn at(&mut self, t_q_s: f64) -> Result<f64, AnalysisError> {
        let t = self.series.t_s();
        let x = self.series.x();
        let Some((first, last)) = self.series.span_s() else {
            return Err(AnalysisError::TooFewSamples {
                what: "interpolation",
                need: 1,
                got: 0,
            });
        };
        if !(first..=last).contains(&t_q_s) {
            return Err(AnalysisError::OutsideSpan {
                t_s: t_q_s,
                t_first_s: first,
                t_last_s: last,
            });
        }
        let n = t.len();
        if t_q_s == last {
            self.segment = n.saturating_sub(2);
            return Ok(x[n - 1]);
        }
        // Now first <= t_q < last, so n >= 2 and a segment i with t_i <= t_q < t_{i+1} exists.
        let mut i = self.segment.min(n - 2);
        if t[i] > t_q_s {
            i = t.partition_point(|&s| s <= t_q_s) - 1;
        } else {
            while t[i + 1] <= t_q_s {
                i += 1;
            }
        }
        self.segment = i;
        if t_q_s == t[i] {
            return Ok(x[i]);
        }
        let frac = (t_q_s - t[i]) / (t[i + 1] - t[i]);
        Ok(x[i] + frac * (x[i + 1] - x[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Linear interpolation reproduces a linear function to round-off: a few ulps of values
    /// of order 10.
    const LINEAR_EXACT_TOL: f64 = 1e-13;

    #[test]
    fn reproduces_a_linear_function_on_a_nonuniform_grid() {
        let t = [0.0, 0.1, 0.35, 0.4, 1.0, 2.5];
        let x: Vec<f64> = t.iter().map(|&s| 3.0 * s - 1.0).collect();
        let series = Series::new(&t, &x).unwrap();
        let mut cursor = Cursor::new(series);
        for k in 0..=250 {
            let q = 0.01 * k as f64;
            let expected = 3.0 * q - 1.0;
            assert!((series.interpolate(q).unwrap() - expected).abs() < LINEAR_EXACT_TOL);
            assert!((cursor.at(q).unwrap() - expected).abs() < LINEAR_EXACT_TOL);
        }
        // Backward query after forward ones.
        assert!((cursor.at(0.05).unwrap() - (3.0 * 0.05 - 1.0)).abs() < LINEAR_EXACT_TOL);
    }

    #[test]
    fn returns_samples_exactly_at_sample_times() {
        let t = [0.0, 0.3, 0.7, 1.1];
        let x = [1.0, -2.0, 0.1, 0.3];
        let series = Series::new(&t, &x).unwrap();
        for (tq, xq) in t.iter().zip(x) {
            assert_eq!(series.interpolate(*tq).unwrap(), xq);
        }
    }

    #[test]
    fn refuses_to_extrapolate_and_handles_short_input() {
        let series = Series::new(&[0.0, 1.0], &[0.0, 1.0]).unwrap();
        assert!(matches!(
            series.interpolate(1.0 + 1e-12),
            Err(AnalysisError::OutsideSpan { .. })
        ));
        assert!(series.interpolate(-1e-12).is_err());
        assert!(series.interpolate(f64::NAN).is_err());
        let empty = Series::new(&[], &[]).unwrap();
        assert!(matches!(
            empty.interpolate(0.0),
            Err(AnalysisError::TooFewSamples { .. })
        ));
        let single = Series::new(&[2.0], &[5.0]).unwrap();
        assert_eq!(single.interpolate(2.0), Ok(5.0));
        assert!(single.interpolate(2.1).is_err());
    }
}
