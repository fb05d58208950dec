//! Right-hand-side evaluation counts per step, and PCA's history restarts.
//!
//! The counts follow from the formulas alone (stages per step; PCA's RK4 start-up reuses the
//! stored slope and evaluates the slope at the new point), so they are written down here by
//! hand as a snapshot: a change means a scheme's cost or structure changed.

use crate::integrate::reference;
use crate::integrate::{FixedStepper, OdeSystem, Scheme};

/// A system that counts its own evaluations: checks the stepper's count independently, and
/// that a plain struct can implement [`OdeSystem`] beside the closure blanket impl.
struct Counting<F> {
    inner: F,
    calls: u64,
}

impl<F: FnMut(f64, &[f64; 4]) -> [f64; 4]> OdeSystem<4> for Counting<F> {
    fn rhs(&mut self, t: f64, y: &[f64; 4]) -> [f64; 4] {
        self.calls += 1;
        (self.inner)(t, y)
    }
}

/// Evaluations made by each of the first `steps` steps of `scheme` on the two oscillators.
fn per_step_counts(scheme: Scheme, steps: usize) -> Vec<u64> {
    let p = reference::two_oscillators();
    let mut sys = Counting {
        inner: p.rhs,
        calls: 0,
    };
    let mut stepper = FixedStepper::new(scheme);
    let mut y = p.y0;
    let dt = p.dt_coarse_s;
    let mut counts = Vec::new();
    for n in 0..steps {
        let before = sys.calls;
        stepper.step(&mut sys, n as f64 * dt, &mut y, dt);
        counts.push(sys.calls - before);
    }
    assert_eq!(
        stepper.rhs_evaluations(),
        sys.calls,
        "{scheme}: stepper's own count"
    );
    counts
}

#[test]
fn rhs_evaluations_per_step_snapshot() {
    // PCA: step 1 = f₀ + 3 RK4 stages + f₁ = 5; steps 2, 3 = 3 + 1 = 4; then P-E-C-E = 2.
    // Dormand–Prince at a fixed step: 7 the first time, then 6 (its last stage is the next
    // step's first).
    let expected: [(Scheme, [u64; 6]); 6] = [
        (Scheme::Pce, [2, 2, 2, 2, 2, 2]),
        (Scheme::Pca, [5, 4, 4, 2, 2, 2]),
        (Scheme::Rk4, [4, 4, 4, 4, 4, 4]),
        (Scheme::Rkm, [5, 5, 5, 5, 5, 5]),
        (Scheme::Rkf, [6, 6, 6, 6, 6, 6]),
        (Scheme::Dopri, [7, 6, 6, 6, 6, 6]),
    ];
    for (scheme, counts) in expected {
        assert_eq!(per_step_counts(scheme, 6), counts, "{scheme}");
        assert_eq!(
            u64::from(scheme.rhs_evaluations_per_step()),
            counts[5],
            "{scheme}: steady cost"
        );
    }
}

/// Run PCA for `warm` steps of the oscillators' coarse step from their start; returns stepper,
/// state, time and the step.
fn warmed_pca(warm: usize) -> (FixedStepper<4>, [f64; 4], f64, f64) {
    let p = reference::two_oscillators();
    let (mut sys, dt) = (p.rhs, p.dt_coarse_s);
    let mut stepper = FixedStepper::new(Scheme::Pca);
    let mut y = p.y0;
    for n in 0..warm {
        stepper.step(&mut sys, n as f64 * dt, &mut y, dt);
    }
    (stepper, y, warm as f64 * dt, dt)
}

/// Evaluations one step of `stepper` from `(t, y)` costs on the two oscillators.
fn step_cost(stepper: &mut FixedStepper<4>, t: f64, y: &mut [f64; 4], dt: f64) -> u64 {
    let before = stepper.rhs_evaluations();
    stepper.step(&mut reference::two_oscillators().rhs, t, y, dt);
    stepper.rhs_evaluations() - before
}

#[test]
fn pca_restarts_from_rk4_when_dt_changes() {
    let mut sys = reference::two_oscillators().rhs;
    let (mut stepper, mut y, t, dt) = warmed_pca(6);
    let y_at_change = y;
    assert_eq!(
        step_cost(&mut stepper, t, &mut y, 0.5 * dt),
        5,
        "restart costs f₀ + RK4 + f₁"
    );
    assert_eq!(stepper.history_restarts(), 1);

    // The restarted step is exactly what a fresh stepper does from the same point: no
    // trace of the old history remains.
    let mut fresh = FixedStepper::new(Scheme::Pca);
    let mut y_fresh = y_at_change;
    fresh.step(&mut sys, t, &mut y_fresh, 0.5 * dt);
    assert_eq!(y, y_fresh);

    // Then the start-up runs again at the new step: 4, 4, then 2 per step.
    let counts: Vec<u64> = (1..5)
        .map(|n| step_cost(&mut stepper, t + n as f64 * 0.5 * dt, &mut y, 0.5 * dt))
        .collect();
    assert_eq!(counts, [4, 4, 2, 2]);
    assert_eq!(
        stepper.history_restarts(),
        1,
        "no further restarts at constant dt"
    );
}

#[test]
fn pca_restarts_when_the_caller_changes_the_state_or_skips_time() {
    let mut sys = reference::two_oscillators().rhs;

    let (mut stepper, mut y, t, dt) = warmed_pca(6);
    y[2] += 0.1; // e.g. a velocity jump at an impact
    assert_eq!(step_cost(&mut stepper, t, &mut y, dt), 5);
    assert_eq!(stepper.history_restarts(), 1);

    let (mut stepper, mut y, t, _) = warmed_pca(6);
    stepper.step(&mut sys, t + dt, &mut y, dt); // a gap of one step
    assert_eq!(stepper.history_restarts(), 1);
}

#[test]
fn pca_does_not_restart_on_rounding_of_t() {
    // t = n·dt with dt = 0.05 (not exactly representable) differs from PCA's running sum
    // t + dt by rounding only; that must not count as a discontinuity.
    let (stepper, ..) = warmed_pca(2000);
    assert_eq!(stepper.history_restarts(), 0);
    assert_eq!(stepper.rhs_evaluations(), 5 + 4 + 4 + 2 * 1997);

    // Late in a long run with a small step, ulp(t) is comparable to 10⁻⁹·dt.
    let (t0, dt) = (1000.0, 1e-4);
    let mut sys = reference::two_oscillators().rhs;
    let mut stepper = FixedStepper::new(Scheme::Pca);
    let mut y = reference::two_oscillators().y0;
    for n in 0..100 {
        stepper.step(&mut sys, t0 + n as f64 * dt, &mut y, dt);
    }
    assert_eq!(stepper.history_restarts(), 0);
}

#[test]
fn reset_forgets_pca_history_without_counting_a_restart() {
    let (mut stepper, mut y, t, dt) = warmed_pca(6);
    stepper.reset();
    assert_eq!(step_cost(&mut stepper, t, &mut y, dt), 5);
    assert_eq!(stepper.history_restarts(), 0);
    assert_eq!(stepper.scheme(), Scheme::Pca);
}

#[test]
fn closures_with_captured_state_are_systems() {
    let mut calls = 0_u32;
    let mut sys = |_t: f64, y: &[f64; 1]| {
        calls += 1;
        [-y[0]]
    };
    let mut stepper = FixedStepper::new(Scheme::Rk4);
    let mut y = [1.0];
    stepper.step(&mut sys, 0.0, &mut y, 0.1);
    assert_eq!(calls, 4);
}
