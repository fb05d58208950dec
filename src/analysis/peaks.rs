//! Local extrema of a sampled signal, refined by the parabola through the three samples around
//! each.
//!
//! A sample (or a run of equal samples, a plateau) is a local **maximum** when the samples just
//! before and just after it are both strictly lower, a local **minimum** when both are strictly
//! higher. Runs touching either end of the history are never extrema (their other side is
//! unknown). A single-sample extremum is refined to the vertex of the parabola through it and
//! its two neighbours (any spacing; see [`parabola_vertex`]); a plateau is reported at its
//! middle time with its value.
//!
//! Accuracy (used by the tests): if the sampled signal f is smooth, the interpolating parabola
//! p through t₀ < t₁ < t₂ satisfies |f − p| ≤ max|f'''|/6 · max|(t−t₀)(t−t₁)(t−t₂)|, which for a
//! uniform step h is max|f'''| h³ /(9√3) on [t₀, t₂]. Both the true peak and the parabola's
//! vertex lie in that bracket, so the refined peak value is within that bound of the true one.

use super::series::Series;

/// Whether an extremum is a maximum or a minimum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtremumKind {
    /// Local maximum.
    Maximum,
    /// Local minimum.
    Minimum,
}

/// A (refined) local extremum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// Maximum or minimum.
    pub kind: ExtremumKind,
    /// Time of the refined extremum, s.
    pub t_s: f64,
    /// Refined value, in the signal's units.
    pub value: f64,
}

/// Vertex `(t, value)` of the parabola through three points with `t0 < t1 < t2` (any spacing),
/// or `None` when the points are collinear.
///
/// Newton form: p(t) = x₀ + d₁(t − t₀) + c(t − t₀)(t − t₁) with d₁ = (x₁−x₀)/(t₁−t₀),
/// d₂ = (x₂−x₁)/(t₂−t₁), c = (d₂ − d₁)/(t₂ − t₀); p'(t*) = 0 at t* = (t₀+t₁)/2 − d₁/(2c).
/// When (t₁, x₁) is a strict local extremum of the three, t* lies in [(t₀+t₁)/2, (t₁+t₂)/2].
pub fn parabola_vertex(p0: (f64, f64), p1: (f64, f64), p2: (f64, f64)) -> Option<(f64, f64)> {
    let (t0, x0) = p0;
    let (t1, x1) = p1;
    let (t2, x2) = p2;
    let d1 = (x1 - x0) / (t1 - t0);
    let d2 = (x2 - x1) / (t2 - t1);
    let c = (d2 - d1) / (t2 - t0);
    if c == 0.0 || !c.is_finite() {
        return None;
    }
    let t_star = 0.5 * (t0 + t1) - d1 / (2.0 * c);
    let value = x0 + d1 * (t_star - t0) + c * (t_star - t0) * (t_star - t1);
    (t_star.is_finite() && value.is_finite()).then_some((t_star, value))
}

/// Refined extremum at sample `i` whose neighbours `i − 1`, `i + 1` exist: the parabola vertex,
/// or the sample itself if the three are collinear.
pub(crate) fn refine(series: &Series, i: usize) -> (f64, f64) {
    let (t, x) = (series.t_s(), series.x());
    parabola_vertex((t[i - 1], x[i - 1]), (t[i], x[i]), (t[i + 1], x[i + 1]))
        .unwrap_or((t[i], x[i]))
}

/// Iterator over the local extrema of a [`Series`], in time order. No allocation; cheap to
/// clone (two passes over the same extrema cost two scans).
#[derive(Debug, Clone)]
pub struct Extrema<'a> {
    series: Series<'a>,
    next: usize,
}

impl Iterator for Extrema<'_> {
    type Item = Extremum;

    fn next(&mut self) -> Option<Extremum> {
        let (t, x) = (self.series.t_s(), self.series.x());
        let n = x.len();
        while self.next + 1 < n {
            let start = self.next.max(1);
            let value = x[start];
            // End of the run of samples equal to x[start].
            let mut end = start;
            while end + 1 < n && x[end + 1] == value {
                end += 1;
            }
            self.next = end + 1;
            if end + 1 >= n {
                return None;
            }
            let (before, after) = (x[start - 1], x[end + 1]);
            let kind = if before < value && after < value {
                ExtremumKind::Maximum
            } else if before > value && after > value {
                ExtremumKind::Minimum
            } else {
                continue;
            };
            let (t_s, value) = if start == end {
                refine(&self.series, start)
            } else {
                (0.5 * (t[start] + t[end]), value)
            };
            return Some(Extremum { kind, t_s, value });
        }
        None
    }
}

impl<'a> Series<'a> {
    /// All local extrema, in time order (see the module documentation for the definition).
    /// A history with fewer than three samples has none.
    pub fn extrema(&self) -> Extrema<'a> {
        Extrema {
            series: *self,
            next: 1,
        }
    }

    /// Local maxima only.
    pub fn maxima(&self) -> impl Iterator<Item = Extremum> + Clone + 'a {
        self.extrema().filter(|e| e.kind == ExtremumKind::Maximum)
    }

    /// Local minima only.
    pub fn minima(&self) -> impl Iterator<Item = Extremum> + Clone + 'a {
        self.extrema().filter(|e| e.kind == ExtremumKind::Minimum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A parabola through three points of a parabola is that parabola: its vertex is found to
    /// round-off (a few ulps of values of order 1).
    const QUADRATIC_EXACT_TOL: f64 = 1e-12;

    #[test]
    fn vertex_of_a_sampled_parabola_is_exact_on_any_spacing() {
        // x = 2 − 3 (t − 0.37)², sampled unevenly around its vertex.
        let f = |t: f64| 2.0 - 3.0 * (t - 0.37) * (t - 0.37);
        let (tv, xv) = parabola_vertex((0.2, f(0.2)), (0.35, f(0.35)), (0.6, f(0.6))).unwrap();
        assert!((tv - 0.37).abs() < QUADRATIC_EXACT_TOL);
        assert!((xv - 2.0).abs() < QUADRATIC_EXACT_TOL);
        assert_eq!(parabola_vertex((0.0, 0.0), (1.0, 1.0), (2.0, 2.0)), None);
    }

    #[test]
    fn sine_extrema_alternate_and_sit_at_quarter_periods() {
        // x = a sin(ωt), 20 samples per period, phase chosen so no sample hits a peak.
        let (a, omega, h): (f64, f64, f64) = (1.5, TAU, 0.05);
        // Parabola bound from the module docs: max|f'''| = aω³, uniform step h.
        let value_tol = a * omega.powi(3) * h.powi(3) / (9.0 * 3f64.sqrt());
        let t: Vec<f64> = (0..=100).map(|k| 0.013 + k as f64 * h).collect();
        let x: Vec<f64> = t.iter().map(|&s| a * (omega * s).sin()).collect();
        let series = Series::new(&t, &x).unwrap();
        let found: Vec<Extremum> = series.extrema().collect();
        assert_eq!(found.len(), 10, "five periods: five maxima and five minima");
        for (k, e) in found.iter().enumerate() {
            let expected_kind = if k % 2 == 0 {
                ExtremumKind::Maximum
            } else {
                ExtremumKind::Minimum
            };
            assert_eq!(e.kind, expected_kind);
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            assert!((e.value - sign * a).abs() <= value_tol, "{e:?}");
            // Time of the peak: (k/2 + 1/4) periods; the vertex is within half a step of it.
            let t_true = (0.25 + 0.5 * k as f64) * TAU / omega;
            assert!((e.t_s - t_true).abs() < 0.5 * h, "{e:?}");
        }
        assert_eq!(series.maxima().count(), 5);
        assert_eq!(series.minima().count(), 5);
    }

    #[test]
    fn plateaus_and_edges() {
        // A flat top between rises, a flat shoulder (not an extremum), and a run at the end.
        let t: Vec<f64> = (0..9).map(f64::from).collect();
        let x = [0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 2.0, 2.0];
        let series = Series::new(&t, &x).unwrap();
        let found: Vec<Extremum> = series.extrema().collect();
        assert_eq!(
            found,
            vec![
                Extremum {
                    kind: ExtremumKind::Maximum,
                    t_s: 2.0,
                    value: 1.0
                },
                Extremum {
                    kind: ExtremumKind::Minimum,
                    t_s: 4.0,
                    value: 0.0
                },
            ]
        );
    }

    #[test]
    fn short_histories_have_no_extrema() {
        assert_eq!(Series::new(&[], &[]).unwrap().extrema().count(), 0);
        assert_eq!(Series::new(&[0.0], &[1.0]).unwrap().extrema().count(), 0);
        let two = Series::new(&[0.0, 1.0], &[0.0, 1.0]).unwrap();
        assert_eq!(two.extrema().count(), 0);
        let three = Series::new(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        assert_eq!(three.extrema().count(), 1);
    }
}
