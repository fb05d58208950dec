//! Time marching: advance a [`PlaningModel`] with a fixed-step scheme, evaluate the equations of
//! motion at every step for the observer (accelerations, forces), and stop with the time and
//! state when the run diverges or the hull leaves the water.
//!
//! [`march_adaptive`] does the same with the Dormand–Prince 5(4) pair and error control: the
//! integrator takes its own steps and the observer sees the state on a fixed sampling grid,
//! interpolated between accepted steps (cubic Hermite on the states and derivatives at both
//! ends of the step), so the analysis gets the evenly spaced samples it needs. [`march_with`]
//! chooses between the two from a [`Stepping`].

use crate::dynamics::{Evaluation, HEAVE_VEL, PITCH, PITCH_RATE, PlaningModel, State};
use crate::integrate::{AdaptiveError, AdaptiveSettings, AdaptiveStepper, FixedStepper, Scheme};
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
    /// The adaptive integrator stopped (a step below its minimum, or bad settings).
    #[error(
        "adaptive integration stopped at t = {time_s:.4} s (heave {:.6} m, pitch {:.4}°): {source}",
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
    let s = (t - t0) / h;
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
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
    let t_end = t0_s + samples as f64 * sample_dt_s;
    let mut f: State = [
        y[HEAVE_VEL],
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
        if !y.iter().all(|v| v.is_finite()) {
            return Err(MarchError::NonFinite {
                time_s: t,
                state: y,
            });
        }
        if y[PITCH].abs() > MAX_TRIM_RAD {
            return Err(MarchError::TrimDiverged {
                time_s: t,
                state: y,
            });
        }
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
            let e = model.evaluate(ts, &ys);
            stats.diagnostic_evaluations += 1;
            check(ts, &ys, &e)?;
            k += 1;
            if observer(&Sample {
                t_s: ts,
                state: &ys,
                evaluation: &e,
            })
            .is_break()
            {
                break 'march;
            }
        }
    }
    let a = stepper.stats();
    stats.rejected_steps = a.rejected_steps;
    stats.rhs_evaluations = a.rhs_evaluations;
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
