//! The reference problems themselves: each closed form must satisfy its ODE and start at y₀,
//! checked without any integrator (central differences of the exact solution).

use crate::integrate::reference::{self, ReferenceProblem};

/// Central-difference half-width (s).
const FD_STEP_S: f64 = 1e-5;
/// Allowed |(y(t+δ) − y(t−δ))/2δ − f(t, y(t))|, relative to max(1, |f|). The difference
/// quotient's truncation error is δ²/6·|y'''| ≈ 10⁻¹⁰·|y'''| and its rounding ε/δ ≈ 10⁻¹¹;
/// with |y'''| ≲ 30 here (ω₂³ = 15.6 for the oscillators), 10⁻⁷ leaves a wide margin while a
/// wrong sign, factor or phase in a closed form gives errors of order 1.
const ODE_RESIDUAL_TOL: f64 = 1e-7;
/// Sample points across each span.
const SAMPLES: usize = 50;

fn residual_failures<const N: usize>(p: &ReferenceProblem<N>, t_last: f64) -> Vec<String> {
    let mut failures = Vec::new();
    if (p.exact)(p.t0_s) != p.y0 {
        failures.push(format!("{}: y0 is not exact(t0)", p.name));
    }
    for k in 0..=SAMPLES {
        let t =
            p.t0_s + FD_STEP_S + (t_last - p.t0_s - 2.0 * FD_STEP_S) * k as f64 / SAMPLES as f64;
        let ahead = (p.exact)(t + FD_STEP_S);
        let behind = (p.exact)(t - FD_STEP_S);
        let f = (p.rhs)(t, &(p.exact)(t));
        for i in 0..N {
            let derivative = (ahead[i] - behind[i]) / (2.0 * FD_STEP_S);
            if (derivative - f[i]).abs() > ODE_RESIDUAL_TOL * f[i].abs().max(1.0) {
                failures.push(format!(
                    "{} at t = {t}, component {i}: y' = {derivative}, f = {}",
                    p.name, f[i]
                ));
            }
        }
    }
    failures
}

#[test]
fn every_exact_solution_satisfies_its_ode_and_initial_condition() {
    let mut failures = Vec::new();
    for p in reference::scalar_problems() {
        failures.extend(residual_failures(&p, p.t_end_s));
    }
    let osc = reference::two_oscillators();
    failures.extend(residual_failures(&osc, osc.t_end_s));
    let df = reference::damped_forced_oscillator();
    failures.extend(residual_failures(&df, df.t_end_s));
    // The blow-up solution only up to 0.5 s, where |y'''| = 6/(1−t)⁴ ≤ 96 stays moderate.
    failures.extend(residual_failures(&reference::finite_time_blowup(), 0.5));
    assert!(failures.is_empty(), "{failures:#?}");
}

fn is_whole_number_of_steps<const N: usize>(p: &ReferenceProblem<N>) -> bool {
    // Order studies step with n = span/dt; the end must fall on a step.
    const WHOLE_TOL: f64 = 1e-9;
    let n = (p.t_end_s - p.t0_s) / p.dt_coarse_s;
    (n - n.round()).abs() < WHOLE_TOL
}

#[test]
fn spans_are_whole_multiples_of_the_coarse_step() {
    for p in reference::scalar_problems() {
        assert!(is_whole_number_of_steps(&p), "{}", p.name);
    }
    assert!(is_whole_number_of_steps(&reference::two_oscillators()));
    assert!(is_whole_number_of_steps(
        &reference::damped_forced_oscillator()
    ));
}
