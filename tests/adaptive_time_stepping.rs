//! Adaptive time stepping (Dormand–Prince 5(4)) as a further integrator: the march
//! samples on a fixed grid, agrees with a fine fixed-step run, counts its steps, rejections and
//! evaluations, and reports a step that cannot meet the tolerance.

use planing::dynamics::{DEPTH, PITCH, PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::hull::HullLines;
use planing::integrate::{AdaptiveSettings, Scheme};
use planing::io::presets;
use planing::simulate::{MarchError, march, march_adaptive};
use planing::strip::QuadratureChoice;
use std::ops::ControlFlow;

/// Simulated span (s) and sampling interval (s) of the comparison: about 4 encounter periods of
/// model B at λ/L = 4, sampled 100 times per period.
const SPAN_S: f64 = 2.0;
const SAMPLE_DT_S: f64 = 0.005;

fn model_b_in_waves(choice: QuadratureChoice) -> (PlaningModel, State) {
    let mut f = presets::preset("fridsma-b").unwrap();
    f.wave = Some(presets::regular_wave(0.111, 4.0));
    let case = f.resolve().unwrap();
    let m = PlaningModel::of_hull(
        case.hull,
        HullLines::Prism,
        case.water,
        case.speed_m_s,
        case.wave,
        case.model,
        choice,
        case.numerics.ramp_s,
    );
    let eq = steady_attitude(&m).unwrap().attitude;
    (m, [eq.depth_m, eq.trim_rad, 0.0, 0.0])
}

fn settings(rtol: f64) -> AdaptiveSettings {
    AdaptiveSettings {
        rtol,
        atol: 1e-3 * rtol,
        ..AdaptiveSettings::default()
    }
}

/// `(t, heave, pitch)` samples of an adaptive march.
fn adaptive_samples(
    m: &PlaningModel,
    y0: State,
    rtol: f64,
) -> (Vec<(f64, f64, f64)>, planing::simulate::MarchStats) {
    let mut m = m.clone();
    let samples = (SPAN_S / SAMPLE_DT_S).round() as u64;
    let mut out = Vec::new();
    let (_, stats) = march_adaptive(
        &mut m,
        &settings(rtol),
        SAMPLE_DT_S,
        0.0,
        y0,
        samples,
        |s| {
            out.push((s.t_s, s.state[DEPTH], s.state[PITCH]));
            ControlFlow::Continue(())
        },
    )
    .unwrap();
    (out, stats)
}

#[test]
fn adaptive_march_samples_the_grid_and_matches_a_fine_rk4_run() {
    // Agreement bound (m and rad): rk4 at 0.25 ms has an error near 10⁻¹¹ here (its order test
    // gives 7·10⁻¹⁰ at 4 ms, ÷ 2⁴ per halving); dopri at rtol 10⁻⁹ keeps the global error
    // within a small multiple of rtol·|y| (|z_G|, |θ| < 0.1) and the cubic Hermite sampling
    // adds O(h⁴ y⁗) ≈ 10⁻¹⁰ at its accepted steps; observed 2.5·10⁻⁹. 10⁻⁸ is 10⁻⁶ of the
    // heave amplitude.
    const AGREEMENT: f64 = 1e-8;
    let (m, y0) = model_b_in_waves(QuadratureChoice::Gauss {
        nodes_per_piece: 10,
    });
    let (adaptive, stats) = adaptive_samples(&m, y0, 1e-9);
    let samples = (SPAN_S / SAMPLE_DT_S).round() as usize;
    assert_eq!(adaptive.len(), samples + 1, "the start and every sample");
    for (k, (t, _, _)) in adaptive.iter().enumerate() {
        assert_eq!(*t, k as f64 * SAMPLE_DT_S, "sample {k} on the grid");
    }
    // First same as last: one evaluation to start, then 6 per attempt, accepted or rejected.
    assert_eq!(
        stats.rhs_evaluations,
        1 + 6 * (stats.steps + stats.rejected_steps)
    );
    assert_eq!(stats.diagnostic_evaluations, samples as u64 + 1);

    let dt = 0.00025;
    let every = (SAMPLE_DT_S / dt).round() as u64;
    let mut fixed = Vec::new();
    let mut k = 0u64;
    march(
        &mut m.clone(),
        Scheme::Rk4,
        dt,
        0.0,
        y0,
        (SPAN_S / dt).round() as u64,
        |s| {
            if k.is_multiple_of(every) {
                fixed.push((s.state[DEPTH], s.state[PITCH]));
            }
            k += 1;
            ControlFlow::Continue(())
        },
    )
    .unwrap();
    assert_eq!(fixed.len(), adaptive.len());
    let worst = adaptive
        .iter()
        .zip(&fixed)
        .map(|(a, f)| (a.1 - f.0).abs().max((a.2 - f.1).abs()))
        .fold(0.0, f64::max);
    assert!(worst < AGREEMENT, "largest difference {worst:e}");
    assert!(
        stats.steps < (SPAN_S / dt) as u64 / 10,
        "{} accepted steps: the controller should need far fewer than rk4's {}",
        stats.steps,
        (SPAN_S / dt) as u64
    );
}

#[test]
fn uniform_strips_make_the_controller_reject_more_steps() {
    // The uniform rule's force jumps at each station's chine wetting look like local errors
    // to the embedded estimate, so at the same tolerance the controller rejects more often
    // than with the smooth Gauss rule (observed 844 against 26 at rtol 10⁻⁶ over 2 s). A
    // factor 4 is checked.
    const REJECTION_RATIO: u64 = 4;
    let (mg, y0g) = model_b_in_waves(QuadratureChoice::Gauss {
        nodes_per_piece: 10,
    });
    let (mu, y0u) = model_b_in_waves(QuadratureChoice::Uniform { sections: 100 });
    let (_, gauss) = adaptive_samples(&mg, y0g, 1e-6);
    let (_, uniform) = adaptive_samples(&mu, y0u, 1e-6);
    eprintln!(
        "rtol 1e-6 over {SPAN_S} s: gauss {} steps {} rejected; uniform {} steps {} rejected",
        gauss.steps, gauss.rejected_steps, uniform.steps, uniform.rejected_steps
    );
    assert!(
        uniform.rejected_steps > REJECTION_RATIO * gauss.rejected_steps.max(1),
        "gauss {gauss:?}, uniform {uniform:?}"
    );
}

#[test]
fn a_tolerance_that_needs_steps_below_the_minimum_is_an_error_with_time_and_state() {
    let (m, y0) = model_b_in_waves(QuadratureChoice::Gauss { nodes_per_piece: 4 });
    let tight = AdaptiveSettings {
        rtol: 1e-13,
        atol: 1e-16,
        dt_initial_s: 1e-2,
        dt_min_s: 1e-3,
        dt_max_s: 0.1,
    };
    let err = march_adaptive(&mut m.clone(), &tight, 0.01, 0.0, y0, 100, |_| {
        ControlFlow::Continue(())
    })
    .unwrap_err();
    assert!(matches!(err, MarchError::Adaptive { .. }), "{err}");
    assert!(
        err.to_string()
            .contains("adaptive integration stopped at t ="),
        "{err}"
    );
}
