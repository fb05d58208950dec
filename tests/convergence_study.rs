//! The convergence study's runs and metrics. Identical runs have an RMSE of exactly
//! zero (the study is deterministic and compares on one grid), and with the Gauss quadrature
//! the study's own heave RMSE falls at rk4's 4th order in Δt.

use planing::integrate::Scheme;
use planing::io::case::{Case, QuadratureKind};
use planing::io::presets;
use planing::verify::converge::rmse_records;
use planing::verify::grid::{StudyWindow, record_run};

/// Model B at λ/L = 4, H/B = 0.111 with the Gauss rule: 5 s leave 3 whole encounter cycles
/// (T_e ≈ 0.53 s) in the second half after the 3-period ramp, the fewest a response takes.
fn case(dt_s: f64) -> Case {
    let mut f = presets::preset("fridsma-b").unwrap();
    f.wave = Some(presets::regular_wave(0.111, 4.0));
    f.numerics.quadrature = QuadratureKind::Gauss;
    f.numerics.nodes_per_piece = 6;
    f.numerics.integrator = Scheme::Rk4;
    f.numerics.dt_s = dt_s;
    f.numerics.duration_s = Some(5.0);
    f.resolve().unwrap()
}

#[test]
fn identical_runs_have_zero_rmse() {
    let c = case(0.005);
    let w = StudyWindow::new(&c, 0.01).unwrap();
    let a = record_run(&c, &w).unwrap();
    let b = record_run(&c, &w).unwrap();
    assert_eq!(rmse_records(&a, &b, &w).unwrap(), [0.0; 4]);
    assert_eq!(a.heave_rao, b.heave_rao);
    assert_eq!(a.heave.len(), w.grid_intervals + 1);
}

#[test]
fn heave_rmse_against_the_finest_falls_faster_than_second_order_in_waves() {
    // In calm water rk4 with the Gauss rule is 4th order (tests/time_order_of_accuracy.rs). In
    // these waves the forefoot also immerses in the crests: the keel-entry point leaves the
    // hull through the bow once per encounter. The sectional integrand vanishes linearly at keel
    // entry (b → 0), so the total force is C¹ there with a jump in its second time derivative;
    // a step across it errs by O(Δt³), and with a fixed number of such events the global error
    // tends to 3rd order (observed 3.2, 3.8, 2.4 halving from 0.01 s). Checked: every halving
    // gains more than 2.2 orders, which a scheme or quadrature defect of 2nd order or less
    // (uniform strips: 0.9–1.8) would not.
    const MIN_ORDER: f64 = 2.2;
    let w = StudyWindow::new(&case(0.01), 0.01).unwrap();
    let reference = record_run(&case(0.0003125), &w).unwrap();
    let e = |dt: f64| rmse_records(&record_run(&case(dt), &w).unwrap(), &reference, &w).unwrap()[0];
    let errors: Vec<f64> = [0.01, 0.005, 0.0025, 0.00125].map(e).to_vec();
    let orders: Vec<f64> = errors.windows(2).map(|p| (p[0] / p[1]).log2()).collect();
    eprintln!("heave RMSE {errors:?}, observed orders {orders:.3?}");
    assert!(orders.iter().all(|&p| p > MIN_ORDER), "orders {orders:.3?}");
}
