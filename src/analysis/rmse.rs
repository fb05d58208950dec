//! Root-mean-square error between two time histories over a common window (Kanyoo, Taunton &
//! Blake, "Root Mean Square Errors Analysis"; MODEL.md, "Convergence": interpolate both onto
//! one grid).
//!
//! Both histories are linearly interpolated (see [`super::interp`]) onto the uniform grid
//! t_k = t_a + k·h, k = 0…N, with N = ⌈(t_b − t_a)/Δt⌉ (less 10⁻⁹ of round-off) and
//! h = (t_b − t_a)/N ≤ Δt, so the grid spans the window exactly. The error is the time-average
//!
//! ```text
//! RMSE = √( (1/(t_b − t_a)) ∫ (x₁ − x₂)² dt ),
//! ```
//!
//! the integral by the trapezoidal rule on that grid (end points weighted ½). This weighting
//! makes the result independent of the grid to O(h²) and exact for periodic differences over
//! whole periods; a plain mean over the N + 1 points would differ by O(1/N). The cost is one
//! forward walk through each history (O(n₁ + n₂ + N)); no allocation.

use super::error::{AnalysisError, finite_param, positive_param};
use super::interp::Cursor;
use super::series::Series;

/// Largest grid accepted, to keep a mistaken tiny `dt_s` from running for hours.
pub const MAX_GRID_INTERVALS: f64 = 1e9;

/// RMSE between `first` and `second` over `[t_a_s, t_b_s]` on a uniform grid of step at most
/// `dt_s` (see the module documentation).
///
/// Errors: [`AnalysisError::InvalidParameter`] for non-finite window ends, `t_b_s ≤ t_a_s`, a
/// non-positive `dt_s` or more than `MAX_GRID_INTERVALS` intervals;
/// [`AnalysisError::WindowOutside`] (`"first"` or `"second"`) if the window is not inside that
/// history's sampled span.
pub fn rmse(
    first: &Series,
    second: &Series,
    t_a_s: f64,
    t_b_s: f64,
    dt_s: f64,
) -> Result<f64, AnalysisError> {
    finite_param("t_a_s", t_a_s)?;
    finite_param("t_b_s", t_b_s)?;
    if t_b_s <= t_a_s {
        return Err(AnalysisError::InvalidParameter {
            name: "t_b_s",
            value: t_b_s,
            allowed: "> t_a_s",
        });
    }
    positive_param("dt_s", dt_s)?;
    let intervals = ((t_b_s - t_a_s) / dt_s - 1e-9).ceil().max(1.0);
    if intervals > MAX_GRID_INTERVALS {
        return Err(AnalysisError::InvalidParameter {
            name: "dt_s",
            value: dt_s,
            allowed: "≥ (t_b_s − t_a_s)/1e9",
        });
    }
    first.check_window("first", t_a_s, t_b_s)?;
    second.check_window("second", t_a_s, t_b_s)?;
    let n = intervals as usize;
    let h = (t_b_s - t_a_s) / intervals;
    let (mut c1, mut c2) = (Cursor::new(*first), Cursor::new(*second));
    let mut sum = 0.0;
    for k in 0..=n {
        let t = if k == n { t_b_s } else { t_a_s + k as f64 * h };
        let e = c1.at(t)? - c2.at(t)?;
        let weight = if k == 0 || k == n { 0.5 } else { 1.0 };
        sum += weight * e * e;
    }
    Ok((sum / intervals).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn sampled(f: impl Fn(f64) -> f64, t: Vec<f64>) -> (Vec<f64>, Vec<f64>) {
        let x = t.iter().map(|&s| f(s)).collect();
        (t, x)
    }

    fn uniform_times(h: f64, n: usize) -> Vec<f64> {
        (0..=n).map(|k| k as f64 * h).collect()
    }

    #[test]
    fn identical_histories_have_zero_error() {
        // Both interpolate identically at every grid point, so every difference is exactly 0.
        const IDENTICAL_TOL: f64 = 0.0;
        let (t, x) = sampled(|s| (2.0 * s).sin() + 0.1 * s, uniform_times(0.01, 1000));
        let s = Series::new(&t, &x).unwrap();
        assert!(rmse(&s, &s, 0.5, 9.7, 0.003).unwrap() <= IDENTICAL_TOL);
    }

    #[test]
    fn shifted_sine_matches_the_closed_form() {
        // x₁ = a sin ωt, x₂ = a sin ω(t − δ): x₁ − x₂ = 2a cos(ω(t − δ/2)) sin(ωδ/2), whose mean
        // square over whole periods is 2a² sin²(ωδ/2) = a²(1 − cos ωδ). So RMSE = a√(1 − cos ωδ).
        // Tolerance: RMSE is a (weighted) L2 norm, so interpolation errors move it by at most
        // their sup, ≤ h²·max|x''|/8 = h² aω²/8 per history; the trapezoidal mean of the exact
        // (trigonometric) difference over whole periods is exact to round-off.
        let (a, omega) = (0.9, 2.0);
        let period = TAU / omega;
        let h1 = period / 200.0;
        let h2 = period / 170.0;
        let tol = (h1 * h1 + h2 * h2) * a * omega * omega / 8.0 + 1e-12;
        for delta in [0.05, 0.3, 1.1] {
            let (t1, x1) = sampled(|s| a * (omega * s).sin(), uniform_times(h1, 2000));
            let (t2, x2) = sampled(|s| a * (omega * (s - delta)).sin(), uniform_times(h2, 1700));
            let s1 = Series::new(&t1, &x1).unwrap();
            let s2 = Series::new(&t2, &x2).unwrap();
            let expected = a * (1.0 - (omega * delta).cos()).sqrt();
            let got = rmse(&s1, &s2, period, 7.0 * period, period / 150.0).unwrap();
            assert!(
                (got - expected).abs() <= tol,
                "δ = {delta}: {got} vs {expected}"
            );
        }
    }

    #[test]
    fn same_signal_on_different_grids_agrees_to_interpolation_error() {
        // One smooth signal sampled on a uniform and on a jittered grid: the RMSE is at most the
        // sum of the two linear-interpolation error bounds h_max²·max|x''|/8.
        let f = |s: f64| (1.3 * s).sin() + 0.4 * (3.1 * s + 0.2).cos();
        let d2 = 1.3f64.powi(2) + 0.4 * 3.1f64.powi(2);
        let h = 0.02;
        let (t1, x1) = sampled(f, uniform_times(h, 1000));
        let jittered: Vec<f64> = (0..=700)
            .map(|k| k as f64 * 0.03 + 0.01 * (k as f64 * 0.77).sin())
            .collect();
        let h2_max = jittered.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let (t2, x2) = sampled(f, jittered);
        let s1 = Series::new(&t1, &x1).unwrap();
        let s2 = Series::new(&t2, &x2).unwrap();
        let tol = (h * h + h2_max * h2_max) * d2 / 8.0;
        let got = rmse(&s1, &s2, 1.0, 19.5, 0.01).unwrap();
        assert!(got <= tol, "{got} > {tol}");
        // Symmetric in its arguments (same grid, same squares).
        assert_eq!(got, rmse(&s2, &s1, 1.0, 19.5, 0.01).unwrap());
    }

    #[test]
    fn bad_windows_and_short_input_are_errors() {
        let (t, x) = sampled(f64::sin, uniform_times(0.1, 10));
        let s = Series::new(&t, &x).unwrap();
        let empty = Series::new(&[], &[]).unwrap();
        assert!(matches!(
            rmse(&s, &empty, 0.0, 0.5, 0.1),
            Err(AnalysisError::WindowOutside {
                which: "second",
                ..
            })
        ));
        assert!(matches!(
            rmse(&s, &s, 0.0, 1.5, 0.1),
            Err(AnalysisError::WindowOutside { which: "first", .. })
        ));
        assert!(rmse(&s, &s, 0.5, 0.5, 0.1).is_err());
        assert!(rmse(&s, &s, 0.0, 1.0, 0.0).is_err());
        assert!(rmse(&s, &s, 0.0, 1.0, 1e-300).is_err());
        assert!(rmse(&s, &s, f64::NAN, 1.0, 0.1).is_err());
        // A step longer than the window gives the two-point trapezoid, not an error.
        assert!(rmse(&s, &s, 0.0, 1.0, 5.0).is_ok());
    }
}
