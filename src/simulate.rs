//! Time marching: advance a [`PlaningModel`] with a fixed-step scheme, evaluate the equations of
//! motion at every step for the observer (accelerations, forces), and stop with the time and
//! state when the run diverges or the hull leaves the water.

use crate::dynamics::{Evaluation, PITCH, PlaningModel, State};
use crate::integrate::{FixedStepper, Scheme};
use std::ops::ControlFlow;

/// Trim beyond which a run is taken to have diverged (rad): far outside any planing attitude
/// and past where small-angle strip theory means anything.
pub const MAX_TRIM_RAD: f64 = 45.0 * std::f64::consts::PI / 180.0;

/// Why a march stopped early.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MarchError {
    /// The state became NaN or infinite.
    #[error(
        "run diverged at t = {time_s:.4} s: state became non-finite (heave {:.6} m, pitch {:.4}°, heave velocity {:.4} m/s, pitch rate {:.4}°/s); try a smaller time step",
        state[0], state[1].to_degrees(), state[2], state[3].to_degrees()
    )]
    NonFinite { time_s: f64, state: State },
    /// The trim left ±[`MAX_TRIM_RAD`].
    #[error(
        "run diverged at t = {time_s:.4} s: trim {:.2}° beyond ±45° (heave {:.6} m, heave velocity {:.4} m/s, pitch rate {:.4}°/s)",
        state[1].to_degrees(), state[0], state[2], state[3].to_degrees()
    )]
    TrimDiverged { time_s: f64, state: State },
    /// No station is wet: the hull has left the water entirely.
    #[error(
        "hull left the water at t = {time_s:.4} s (heave {:.6} m, pitch {:.4}°, heave velocity {:.4} m/s, pitch rate {:.4}°/s): the model has no forces but weight there",
        state[0], state[1].to_degrees(), state[2], state[3].to_degrees()
    )]
    LeftWater { time_s: f64, state: State },
}

/// Counts of one march.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MarchStats {
    /// Time steps taken.
    pub steps: u64,
    /// Right-hand-side evaluations by the integrator.
    pub rhs_evaluations: u64,
    /// Extra evaluations for the observer (one per step plus the start).
    pub diagnostic_evaluations: u64,
}

/// One sample handed to the observer: time, state and the evaluation at that state.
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
    let mut y = y0;
    let mut stats = MarchStats::default();
    let e0 = model.evaluate(t0_s, &y);
    stats.diagnostic_evaluations += 1;
    check(t0_s, &y, &e0)?;
    if observer(&Sample {
        t_s: t0_s,
        state: &y,
        evaluation: &e0,
    })
    .is_break()
    {
        return Ok((y, stats));
    }
    for i in 0..steps {
        let t = t0_s + i as f64 * dt_s;
        stepper.step(model, t, &mut y, dt_s);
        let t_new = t0_s + (i + 1) as f64 * dt_s;
        stats.steps += 1;
        let e = model.evaluate(t_new, &y);
        stats.diagnostic_evaluations += 1;
        check(t_new, &y, &e)?;
        if observer(&Sample {
            t_s: t_new,
            state: &y,
            evaluation: &e,
        })
        .is_break()
        {
            break;
        }
    }
    stats.rhs_evaluations = stepper.rhs_evaluations();
    Ok((y, stats))
}

fn check(t_s: f64, y: &State, e: &Evaluation) -> Result<(), MarchError> {
    if !y.iter().all(|v| v.is_finite())
        || !e.z_ddot_m_s2.is_finite()
        || !e.theta_ddot_rad_s2.is_finite()
    {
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
    if e.integrals.wetted_keel_m <= 0.0 {
        return Err(MarchError::LeftWater {
            time_s: t_s,
            state: *y,
        });
    }
    Ok(())
}
