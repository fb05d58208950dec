//! Time marching: advance a [`PlaningModel`] with a fixed-step scheme, evaluate the equations of
//! motion at every step for the observer (accelerations, forces), and stop with the time and
//! state when the run diverges. A hull that leaves the water entirely flies on: with every
//! section dry the integrals vanish (no hydrodynamic, cross-flow, buoyancy or friction force,
//! C_A = C_D = C_N = 0, so the 2×2 system is the rigid-body `M z̈ = W`, `I_yy θ̈ = 0`) and it
//! falls back and re-enters like any other impact (Zarnick 1978); flights are counted by the
//! run (`run::flight`), not stopped here.
//!
//! A step's end state is where the observer evaluates the model and, for the single-step
//! schemes (PCE, RK4, RKM, RKF), where the next step's first stage (k₁) evaluates it again.
//! The march remembers the observer's evaluation (`Shared`) so that each such point is
//! evaluated once: the same bits, one evaluation per step fewer (a fifth of RK4's). The other
//! stages need only the accelerations ([`PlaningModel::accelerations`]), not every integral.
//!
//! [`march_adaptive`] does the same with the Dormand–Prince 5(4) pair and error control: the
//! integrator takes its own steps and the observer sees the state on a fixed sampling grid,
//! interpolated between accepted steps (cubic Hermite on the states and derivatives at both
//! ends of the step), so the analysis gets the evenly spaced samples it needs. [`march_with`]
//! chooses between the two from a [`Stepping`].

use crate::dynamics::{DEPTH_RATE, Evaluation, PITCH, PITCH_RATE, PlaningModel, State};
use crate::integrate::{
    AdaptiveError, AdaptiveSettings, AdaptiveStepper, FixedStepper, OdeSystem, Scheme,
};
use std::ops::ControlFlow;

/// Trim beyond which a run is taken to have diverged (rad): far outside any planing attitude
/// and past where small-angle strip theory means anything (the crate's trim limits are listed
/// in [`crate::envelope`]).
pub const MAX_TRIM_RAD: f64 = 45.0 * std::f64::consts::PI / 180.0;

/// Why a march stopped early.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MarchError {
    /// The state became NaN or infinite.
    #[error(
        "run diverged at t = {time_s:.4} s: state became non-finite (depth of G {:.6} m, pitch {:.4}°, depth rate {:.4} m/s, pitch rate {:.4}°/s); try a smaller time step",
        state[0], state[1].to_degrees(), state[2], state[3].to_degrees()
    )]
    NonFinite { time_s: f64, state: State },
    /// The trim left ±[`MAX_TRIM_RAD`].
    #[error(
        "run diverged at t = {time_s:.4} s: trim {:.2}° beyond ±45° (depth of G {:.6} m, depth rate {:.4} m/s, pitch rate {:.4}°/s)",
        state[1].to_degrees(), state[0], state[2], state[3].to_degrees()
    )]
    TrimDiverged { time_s: f64, state: State },
    /// The adaptive integrator stopped (a step below its minimum, or bad settings).
    #[error(
        "adaptive integration stopped at t = {time_s:.4} s (depth of G {:.6} m, pitch {:.4}°): {source}",
        state[0], state[1].to_degrees()
    )]
    Adaptive {
        time_s: f64,
        state: State,
        source: AdaptiveError,
    },
}

/// Counts of one march.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MarchStats {
    /// Time steps taken (accepted steps when adaptive).
    pub steps: u64,
    /// Step attempts the adaptive error test rejected (0 for fixed steps).
    pub rejected_steps: u64,
    /// Right-hand-side evaluations by the integrator (its stages, shared or not).
    pub rhs_evaluations: u64,
    /// Evaluations made for the observer (one per step plus the start) less those a stage
    /// shared, so that `rhs_evaluations + diagnostic_evaluations` is the number of
    /// evaluations computed (of which `steps + 1` full ones, for the observer, and the rest
    /// the stages' accelerations only).
    pub diagnostic_evaluations: u64,
    /// Stages that took the observer's evaluation at the same time and state, bit for bit.
    pub shared_evaluations: u64,
}

/// The model as the integrator and the observer see it. The observer's evaluation at a
/// step's end ([`PlaningModel::evaluate_motion`]) is remembered with the exact bits of its
/// time and state; a stage at exactly that point (the next step's first stage) takes its
/// accelerations from it instead of evaluating again. Every other stage takes
/// [`PlaningModel::accelerations`], which skips the integrals only the diagnostics use and
/// gives the same bits, at its own time or, when that is the step's end to round-off, at the
/// grid time the observer uses ([`on_grid`]).
struct Shared<'m> {
    model: &'m PlaningModel,
    /// The time the step under way ends at, `t0 + (i+1)Δt` ([`on_grid`]).
    step_end_s: f64,
    last: Option<(u64, [u64; 4], [f64; 2])>,
    observer_calls: u64,
    shared: u64,
}

impl<'m> Shared<'m> {
    fn new(model: &'m PlaningModel) -> Self {
        Self {
            model,
            step_end_s: f64::NAN,
            last: None,
            observer_calls: 0,
            shared: 0,
        }
    }

    /// The evaluation the observer sees at `(t, y)`.
    fn observe(&mut self, t: f64, y: &State) -> Evaluation {
        self.observer_calls += 1;
        let e = self.model.evaluate_motion(t, y);
        self.last = Some((
            t.to_bits(),
            y.map(f64::to_bits),
            [e.z_ddot_m_s2, e.theta_ddot_rad_s2],
        ));
        e
    }
}

impl OdeSystem<4> for Shared<'_> {
    /// The state derivative `(ż, θ̇, z̈, θ̈)`, as [`PlaningModel::derivative`].
    #[inline]
    fn rhs(&mut self, t: f64, y: &State) -> State {
        let [z_ddot, theta_ddot] = match self.last {
            Some((tb, yb, a)) if tb == t.to_bits() && yb == y.map(f64::to_bits) => {
                // Each observed point serves one stage (so `shared` ≤ the observer's calls).
                self.last = None;
                self.shared += 1;
                a
            }
            _ => self.model.accelerations(on_grid(t, self.step_end_s), y),
        };
        [y[DEPTH_RATE], y[PITCH_RATE], z_ddot, theta_ddot]
    }
}

/// A stage time `t` that is the step's end `t + Δt` to round-off is taken as the grid time
/// `t0 + (i+1)Δt` the observer sees (the two differ in the last bit about one step in three), so
/// that the last stage and the observer evaluate at the same instant and share what depends on
/// the instant only (the irregular sea's series coefficients, `strip::kernel`).
fn on_grid(t: f64, step_end_s: f64) -> f64 {
    if (t - step_end_s).abs() <= 4.0 * f64::EPSILON * step_end_s.abs() {
        step_end_s
    } else {
        t
    }
}

/// One sample handed to the observer: time, state and the evaluation at that state, from the
/// integrals the motion needs ([`PlaningModel::evaluate_motion`]: accelerations, forces,
/// friction, resistance and wetted length bit for bit those of [`PlaningModel::evaluate`];
/// the coefficients only diagnostics use are NaN, and an observer that wants them evaluates
/// the model itself).
pub struct Sample<'a> {
    pub t_s: f64,
    pub state: &'a State,
    pub evaluation: &'a Evaluation,
}

/// March `model` from `(t0, y0)` for `steps` steps of `dt_s` with `scheme`. The observer sees
/// the start and every step and may stop the march early with `ControlFlow::Break`.
pub fn march(
    model: &mut PlaningModel,
    scheme: Scheme,
    dt_s: f64,
    t0_s: f64,
    y0: State,
    steps: u64,
    mut observer: impl FnMut(&Sample) -> ControlFlow<()>,
) -> Result<(State, MarchStats), MarchError> {
    let mut stepper = FixedStepper::<4>::new(scheme);
    let mut sys = Shared::new(model);
    let mut y = y0;
    let mut stats = MarchStats::default();
    let e0 = sys.observe(t0_s, &y);
    if offer(&mut observer, t0_s, &y, &e0)? {
        return Ok((y, stats.counted(&stepper, &sys)));
    }
    for i in 0..steps {
        let t = t0_s + i as f64 * dt_s;
        let t_new = t0_s + (i + 1) as f64 * dt_s;
        sys.step_end_s = t_new;
        stepper.step(&mut sys, t, &mut y, dt_s);
        stats.steps += 1;
        let e = sys.observe(t_new, &y);
        if offer(&mut observer, t_new, &y, &e)? {
            break;
        }
    }
    Ok((y, stats.counted(&stepper, &sys)))
}

impl MarchStats {
    fn counted(mut self, stepper: &FixedStepper<4>, sys: &Shared) -> Self {
        self.rhs_evaluations = stepper.rhs_evaluations();
        self.shared_evaluations = sys.shared;
        self.diagnostic_evaluations = sys.observer_calls - sys.shared;
        self
    }
}

/// How a march advances: a fixed-step scheme at `dt_s`, or the adaptive pair with its
/// settings, sampled every `sample_dt_s` for the observer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stepping {
    Fixed {
        scheme: Scheme,
        dt_s: f64,
    },
    Adaptive {
        settings: AdaptiveSettings,
        sample_dt_s: f64,
    },
}

impl Stepping {
    /// Interval between the samples the observer sees (s).
    pub fn sample_dt_s(&self) -> f64 {
        match *self {
            Stepping::Fixed { dt_s, .. } => dt_s,
            Stepping::Adaptive { sample_dt_s, .. } => sample_dt_s,
        }
    }
}

/// March with `stepping` from `(t0, y0)` for `samples` sample intervals: [`march`] or
/// [`march_adaptive`].
pub fn march_with(
    model: &mut PlaningModel,
    stepping: &Stepping,
    t0_s: f64,
    y0: State,
    samples: u64,
    observer: impl FnMut(&Sample) -> ControlFlow<()>,
) -> Result<(State, MarchStats), MarchError> {
    match *stepping {
        Stepping::Fixed { scheme, dt_s } => march(model, scheme, dt_s, t0_s, y0, samples, observer),
        Stepping::Adaptive {
            settings,
            sample_dt_s,
        } => march_adaptive(model, &settings, sample_dt_s, t0_s, y0, samples, observer),
    }
}

/// Cubic Hermite interpolation at `t` between `(t0, y0, f0)` and `(t1, y1, f1)`: exact for
/// cubics, local error O(h⁴) (de Boor 1978, ch. IV), below the 5(4) pair's own error for the
/// step sizes its controller accepts.
fn hermite(t0: f64, y0: &State, f0: &State, t1: f64, y1: &State, f1: &State, t: f64) -> State {
    let h = t1 - t0;
    let [h00, h10, h01, h11] = crate::hermite::basis((t - t0) / h);
    let mut y = [0.0; 4];
    for i in 0..4 {
        y[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i];
    }
    y
}

/// March `model` adaptively (Dormand–Prince 5(4), `settings`) from `(t0, y0)` to
/// `t0 + samples·sample_dt_s`. The observer sees the start and the state at every
/// `t0 + k·sample_dt_s`, interpolated within the accepted step that covers it and then
/// evaluated (so accelerations and forces are the model's at that state); divergence is
/// checked there, and non-finite states and trim at every accepted step. No allocation.
pub fn march_adaptive(
    model: &mut PlaningModel,
    settings: &AdaptiveSettings,
    sample_dt_s: f64,
    t0_s: f64,
    y0: State,
    samples: u64,
    mut observer: impl FnMut(&Sample) -> ControlFlow<()>,
) -> Result<(State, MarchStats), MarchError> {
    let adaptive_err = |time_s: f64, state: State| {
        move |source: AdaptiveError| MarchError::Adaptive {
            time_s,
            state,
            source,
        }
    };
    let mut stepper = AdaptiveStepper::<4>::new(*settings).map_err(adaptive_err(t0_s, y0))?;
    let mut stats = MarchStats::default();
    let mut y = y0;
    let e0 = model.evaluate_motion(t0_s, &y);
    stats.diagnostic_evaluations += 1;
    if offer(&mut observer, t0_s, &y, &e0)? {
        return Ok((y, stats));
    }
    let t_end = t0_s + samples as f64 * sample_dt_s;
    let mut f: State = [
        y[DEPTH_RATE],
        y[PITCH_RATE],
        e0.z_ddot_m_s2,
        e0.theta_ddot_rad_s2,
    ];
    let mut t = t0_s;
    let mut k = 1u64;
    'march: while k <= samples {
        let (t_prev, y_prev, f_prev) = (t, y, f);
        t = stepper
            .step(model, t, &mut y, t_end)
            .map_err(adaptive_err(t, y))?;
        stats.steps += 1;
        check_state(t, &y)?;
        f = match stepper.last_derivative() {
            Some((_, d)) => *d,
            None => model.derivative(t, &y),
        };
        while k <= samples {
            let ts = t0_s + k as f64 * sample_dt_s;
            if ts > t {
                break;
            }
            let ys = if ts == t {
                y
            } else {
                hermite(t_prev, &y_prev, &f_prev, t, &y, &f, ts)
            };
            let e = model.evaluate_motion(ts, &ys);
            stats.diagnostic_evaluations += 1;
            let stop = offer(&mut observer, ts, &ys, &e)?;
            k += 1;
            if stop {
                break 'march;
            }
        }
    }
    let a = stepper.stats();
    stats.rejected_steps = a.rejected_steps;
    stats.rhs_evaluations = a.rhs_evaluations;
    Ok((y, stats))
}

/// Check a sample for divergence ([`check`]), then hand it to the observer: true when the
/// observer stops the march.
fn offer(
    observer: &mut impl FnMut(&Sample) -> ControlFlow<()>,
    t_s: f64,
    state: &State,
    evaluation: &Evaluation,
) -> Result<bool, MarchError> {
    check(t_s, state, evaluation)?;
    Ok(observer(&Sample {
        t_s,
        state,
        evaluation,
    })
    .is_break())
}

/// A state and its accelerations: non-finite anywhere, or the trim beyond ±[`MAX_TRIM_RAD`],
/// is divergence.
fn check(t_s: f64, y: &State, e: &Evaluation) -> Result<(), MarchError> {
    if !e.z_ddot_m_s2.is_finite() || !e.theta_ddot_rad_s2.is_finite() {
        return Err(MarchError::NonFinite {
            time_s: t_s,
            state: *y,
        });
    }
    check_state(t_s, y)
}

/// A state alone (an adaptive step's end, not evaluated for the observer): non-finite, or
/// the trim beyond ±[`MAX_TRIM_RAD`], is divergence.
fn check_state(t_s: f64, y: &State) -> Result<(), MarchError> {
    if !y.iter().all(|v| v.is_finite()) {
        return Err(MarchError::NonFinite {
            time_s: t_s,
            state: *y,
        });
    }
    if y[PITCH].abs() > MAX_TRIM_RAD {
        return Err(MarchError::TrimDiverged {
            time_s: t_s,
            state: *y,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelOptions;
    use crate::water::Water;
    use crate::waves::{RegularWave, Wave};

    /// Preset B's hull in the seed's wave (λ/L 3, H/B 0.111) at 6 m/s, 60 stations (enough
    /// to be wet and dynamic; the test compares two marches of the same model bit for bit).
    fn model() -> PlaningModel {
        let hull = crate::hull::MODEL_B;
        let water = Water::default();
        let wave = Wave::Regular(RegularWave::new(0.0255, 3.45, water.gravity_m_s2));
        PlaningModel::new(hull, water, 6.0, wave, ModelOptions::default(), 60, 0.6)
    }

    #[test]
    fn sharing_evaluations_changes_no_bit_and_saves_one_per_step() {
        // The plain march this one replaced: the stepper on the model itself and a separate
        // full evaluation for the observer at every step. Sharing must reproduce it bit for
        // bit (and so must the stages' accelerations-only path, checked against full
        // evaluations below).
        let y0: State = [-0.0165, 0.0745, 0.0, 0.0];
        let (dt, steps) = (0.002, 300u64);
        for scheme in Scheme::SEED {
            let mut m = model();
            let mut plain = Vec::new();
            let mut stepper = FixedStepper::<4>::new(scheme);
            // Every stage a full evaluation, as before the accelerations-only path existed.
            // Stage times at the step's end are taken on the grid (`on_grid`), as the march does.
            let step_end = std::cell::Cell::new(f64::NAN);
            let mut full = |t: f64, y: &State| -> State {
                let e = m.evaluate(on_grid(t, step_end.get()), y);
                [y[2], y[3], e.z_ddot_m_s2, e.theta_ddot_rad_s2]
            };
            let mut y = y0;
            let mut observed = vec![(y, 0.0)];
            for i in 0..steps {
                step_end.set((i + 1) as f64 * dt);
                stepper.step(&mut full, i as f64 * dt, &mut y, dt);
                observed.push((y, (i + 1) as f64 * dt));
            }
            for (y, t) in observed {
                plain.push((y, m.evaluate_motion(t, &y)));
            }
            let mut shared = Vec::new();
            let (_, stats) = march(&mut m, scheme, dt, 0.0, y0, steps, |s| {
                shared.push((*s.state, *s.evaluation));
                ControlFlow::Continue(())
            })
            .unwrap();
            // By bits: the coefficients the observer does not get are NaN in both.
            let bits = |v: &[(State, Evaluation)]| -> Vec<String> {
                v.iter()
                    .map(|(y, e)| format!("{:?} {:?}", y.map(f64::to_bits), e))
                    .collect()
            };
            assert!(
                bits(&plain) == bits(&shared),
                "{scheme}: shared march differs from the plain one"
            );
            // What the observer gets is the full evaluation's, bit for bit, but for the
            // diagnostics' coefficients.
            let (y, e) = shared[steps as usize];
            let full = m.evaluate(steps as f64 * dt, &y);
            for (a, b) in [
                (e.z_ddot_m_s2, full.z_ddot_m_s2),
                (e.theta_ddot_rad_s2, full.theta_ddot_rad_s2),
                (e.f_h_n, full.f_h_n),
                (e.m_h_n_m, full.m_h_n_m),
                (e.friction_n, full.friction_n),
                (e.resistance_n, full.resistance_n),
                (e.integrals.f_cfd_n, full.integrals.f_cfd_n),
                (e.integrals.f_b_n, full.integrals.f_b_n),
                (e.integrals.wetted_keel_m, full.integrals.wetted_keel_m),
            ] {
                assert_eq!(a.to_bits(), b.to_bits(), "{scheme}");
            }
            assert!(e.integrals.c_e.is_nan() && !full.integrals.c_e.is_nan());
            assert_eq!(stats.rhs_evaluations, stepper.rhs_evaluations());
            assert_eq!(
                stats.diagnostic_evaluations + stats.shared_evaluations,
                steps + 1,
                "{scheme}: the observer saw every step and the start"
            );
            // Every single-step scheme's first stage is the previous step's observed end
            // state; PCA's history supplies f at a step's start, except for its very first
            // (the observed start).
            let expected = if scheme == Scheme::Pca { 1 } else { steps };
            assert_eq!(stats.shared_evaluations, expected, "{scheme}");
        }
    }
}
