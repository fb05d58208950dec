//! Property tests: on arbitrary valid histories and parameters, every entry point returns
//! (`Ok` or `Err`) without panicking, and what it returns respects its documented range.

use std::f64::consts::PI;

use proptest::prelude::*;

use super::*;

/// Histories with strictly increasing times built from positive steps, values of any sign.
fn history() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    prop::collection::vec((1e-3f64..2.0, -10.0f64..10.0), 0..80).prop_map(|pairs| {
        let mut t = Vec::with_capacity(pairs.len());
        let mut clock = 0.0;
        for (step, _) in &pairs {
            clock += step;
            t.push(clock);
        }
        (t, pairs.into_iter().map(|(_, x)| x).collect())
    })
}

proptest! {
    #[test]
    fn no_entry_point_panics(
        (t, x) in history(),
        (t2, x2) in history(),
        t0 in -5.0f64..50.0,
        period in prop_oneof![Just(0.0), Just(-1.0), Just(f64::NAN), 1e-3f64..20.0],
        window in (0.0f64..60.0, -1.0f64..30.0),
        dt in prop_oneof![Just(0.0), 1e-2f64..5.0],
        n_cycles in 0usize..4,
    ) {
        let s = Series::new(&t, &x).unwrap();
        let s2 = Series::new(&t2, &x2).unwrap();
        for e in s.extrema() {
            prop_assert!(e.t_s >= t[0] && e.t_s <= t[t.len() - 1]);
        }
        if let Ok(cycles) = s.cycle_extrema(t0, period) {
            for c in cycles {
                prop_assert!(c.max.value >= c.min.value);
            }
        }
        if let Ok(st) = ExtremaStatistics::local(&s) {
            prop_assert!(st.maxima.variance >= 0.0 && st.maxima.count >= 1);
        }
        let _ = ExtremaStatistics::per_cycle(&s, t0, period);
        if let Ok(p) = PeakStatistics::per_cycle(&s, t0, period) {
            prop_assert!(p.highest >= p.mean_highest_tenth && p.mean_highest_third >= p.mean);
        }
        let omega = 2.0 * PI / period;
        if let Ok(lead) = phase_lead(&s, &s2, omega, t0, n_cycles) {
            prop_assert!(lead > -PI && lead <= PI);
        }
        let (a, len) = window;
        if let Ok(r) = rmse(&s, &s2, a, a + len, dt) {
            prop_assert!(r >= 0.0 && r.is_finite());
        }
        for q in [t0, a, a + len] {
            let _ = s.interpolate(q);
        }
        let metrics: Vec<[f64; 2]> = x.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
        if let Some(w) = find_steady_window(&metrics, SteadyCriterion::default()).unwrap() {
            prop_assert_eq!(w.last_cycle - w.first_cycle, 5);
        }
    }

    #[test]
    fn malformed_histories_are_errors(
        t in prop::collection::vec(prop_oneof![Just(f64::NAN), -5.0f64..5.0], 0..20),
        x in prop::collection::vec(prop_oneof![Just(f64::INFINITY), -5.0f64..5.0], 0..20),
    ) {
        let valid = t.len() == x.len()
            && t.iter().chain(&x).all(|v| v.is_finite())
            && t.windows(2).all(|w| w[1] > w[0]);
        prop_assert_eq!(Series::new(&t, &x).is_ok(), valid);
    }
}
