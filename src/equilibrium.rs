//! The steady calm-water running attitude and its stability (MODEL.md, "Initial condition").
//!
//! The attitude solves `ż = θ̇ = z̈ = θ̈ = 0`: the vertical force balance
//! `W − cosθ (F_h + F_cfd) − F_b + D sinθ = 0` and the moment balance
//! `M_h + M_cfd + M_b − D x_D = 0`, a two-unknown root find in (z_G, θ). It is solved nested:
//! for each trim the heave that balances the weight (bracketed, monotone in depth), then the trim
//! at which the balanced moment changes sign from bow-up to bow-down (statically stable in
//! pitch). Both roots are bracketed, so the small force jumps of uniform strips cannot derail
//! them.
//!
//! Stability is judged by a calm time march from that attitude with a small pitch disturbance:
//! a run whose pitch keeps oscillating by more than a threshold after the start transient is
//! porpoising, and is reported with its limit cycle, never as a steady attitude.

use crate::dynamics::{Evaluation, HEAVE, PITCH, PlaningModel, State};
use crate::integrate::Scheme;
use crate::roots::{Bracket, find_root};
use crate::simulate::{MarchError, march};
use crate::waves::Wave;
use serde::Serialize;
use std::ops::ControlFlow;

/// Heave and trim of the hull.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Attitude {
    /// Depth of G below the calm surface z_G (m, down).
    pub heave_m: f64,
    /// Trim θ (rad, bow up).
    pub trim_rad: f64,
}

/// A solved steady attitude with the evaluation there.
#[derive(Clone, Copy, Debug)]
pub struct SteadyAttitude {
    pub attitude: Attitude,
    pub evaluation: Evaluation,
}

/// Why no steady attitude was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    #[error(
        "no heave balances the weight at trim {trim_deg:.2}° (searched down to {depth_m:.3} m)"
    )]
    NoHeaveBalance { trim_deg: f64, depth_m: f64 },
    #[error(
        "no trim between {lo_deg}° and {hi_deg}° balances the pitch moment (moment {m_lo_n_m:.4} N m at the low end, {m_hi_n_m:.4} N m at the high end)"
    )]
    NoTrimBalance {
        lo_deg: f64,
        hi_deg: f64,
        m_lo_n_m: f64,
        m_hi_n_m: f64,
    },
}

/// Trim search range (deg): covers a hull at rest (a few degrees either way) and any planing
/// attitude the model means anything for.
pub const TRIM_SEARCH_DEG: (f64, f64) = (-10.0, 30.0);
/// Scan step of the trim bracket search (deg).
const TRIM_SCAN_STEP_DEG: f64 = 0.25;
/// Convergence of the nested roots: heave to 1e-9 m, trim to 1e-9 rad (far below the uniform
/// strips' own ±0.02° artefact).
const HEAVE_TOL_M: f64 = 1e-9;
const TRIM_TOL_RAD: f64 = 1e-9;

/// Solve the steady calm-water attitude of `model` (its wave is ignored).
pub fn steady_attitude(model: &PlaningModel) -> Result<SteadyAttitude, EquilibriumError> {
    let calm = model.with_wave(Wave::Calm);
    let moment = |theta: f64| -> Result<f64, EquilibriumError> {
        let z = balance_heave(&calm, theta)?;
        Ok(calm.evaluate(0.0, &[z, theta, 0.0, 0.0]).r_theta_n_m)
    };
    let (lo, hi) = (
        TRIM_SEARCH_DEG.0.to_radians(),
        TRIM_SEARCH_DEG.1.to_radians(),
    );
    let step = TRIM_SCAN_STEP_DEG.to_radians();
    let m_lo = moment(lo)?;
    let (mut a, mut fa) = (lo, m_lo);
    let mut bracket = None;
    while a < hi {
        let b = (a + step).min(hi);
        let fb = moment(b)?;
        if fa > 0.0 && fb <= 0.0 {
            bracket = Some(Bracket { a, fa, b, fb });
            break;
        }
        (a, fa) = (b, fb);
    }
    let Some(br) = bracket else {
        return Err(EquilibriumError::NoTrimBalance {
            lo_deg: TRIM_SEARCH_DEG.0,
            hi_deg: TRIM_SEARCH_DEG.1,
            m_lo_n_m: m_lo,
            m_hi_n_m: fa,
        });
    };
    let mut failure = None;
    let theta = find_root(
        |t| match moment(t) {
            Ok(m) => m,
            Err(e) => {
                failure = Some(e);
                f64::NAN
            }
        },
        br,
        TRIM_TOL_RAD,
        200,
    );
    if let Some(e) = failure {
        return Err(e);
    }
    // The scan checked the signs, but an infinite end value makes no usable bracket.
    let Some(theta) = theta else {
        return Err(EquilibriumError::NoTrimBalance {
            lo_deg: TRIM_SEARCH_DEG.0,
            hi_deg: TRIM_SEARCH_DEG.1,
            m_lo_n_m: br.fa,
            m_hi_n_m: br.fb,
        });
    };
    let z = balance_heave(&calm, theta)?;
    Ok(SteadyAttitude {
        attitude: Attitude {
            heave_m: z,
            trim_rad: theta,
        },
        evaluation: calm.evaluate(0.0, &[z, theta, 0.0, 0.0]),
    })
}

/// The depth of G at which the vertical forces balance at trim `theta` (calm, at rest in the
/// body frame).
pub fn balance_heave(model: &PlaningModel, theta: f64) -> Result<f64, EquilibriumError> {
    let (s, c) = theta.sin_cos();
    let h = &model.hull;
    // Deepest keel point: z_k = z_G − x' sinθ + VCG cosθ over x' in [x_tr, x_bow].
    let deepest_offset = (-h.transom_x_m() * s).max(-h.bow_x_m() * s) + h.vcg_m * c;
    let z_dry = -deepest_offset;
    let r = |z: f64| model.evaluate(0.0, &[z, theta, 0.0, 0.0]).r_z_n;
    let f_dry = model.weight_n();
    let mut depth = 0.01 * h.length_m.max(h.beam_m);
    let mut found = None;
    for _ in 0..40 {
        let fz = r(z_dry + depth);
        if fz <= 0.0 {
            found = Some(Bracket {
                a: z_dry,
                fa: f_dry,
                b: z_dry + depth,
                fb: fz,
            });
            break;
        }
        depth *= 1.6;
    }
    let br = found.ok_or(EquilibriumError::NoHeaveBalance {
        trim_deg: theta.to_degrees(),
        depth_m: depth,
    })?;
    // The search checked the signs, but an infinite end value makes no usable bracket.
    find_root(r, br, HEAVE_TOL_M, 200).ok_or(EquilibriumError::NoHeaveBalance {
        trim_deg: theta.to_degrees(),
        depth_m: br.b - br.a,
    })
}

/// Verdict of a calm time march from the steady attitude.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stability {
    /// True when the pitch oscillation in the final window stays below the threshold.
    pub stable: bool,
    /// Pitch double amplitude in the final window (rad): the limit cycle if porpoising.
    pub pitch_double_amplitude_rad: f64,
    /// Heave double amplitude in the final window (m).
    pub heave_double_amplitude_m: f64,
    /// Oscillation period in the final window (s), when at least two cycles were seen.
    pub period_s: Option<f64>,
    /// Mean attitude over the final window: where the calm run settles.
    pub settled: Attitude,
    /// Threshold on the pitch double amplitude (rad).
    pub threshold_rad: f64,
    /// Simulated duration (s).
    pub duration_s: f64,
}

/// Settings of the stability march.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StabilitySettings {
    pub scheme: Scheme,
    pub dt_s: f64,
    /// Simulated time (s); the final quarter is the judged window.
    pub duration_s: f64,
    /// Initial pitch disturbance (rad), to excite an instability the solved attitude hides.
    pub disturbance_rad: f64,
    /// Pitch double amplitude above which the run porpoises (rad); issue default 0.1°.
    pub threshold_rad: f64,
}

impl StabilitySettings {
    /// Defaults with the run's own scheme and step: 20 s, 0.2° disturbance, 0.1° threshold.
    pub fn new(scheme: Scheme, dt_s: f64) -> Self {
        Self {
            scheme,
            dt_s,
            duration_s: 20.0,
            disturbance_rad: 0.2f64.to_radians(),
            threshold_rad: 0.1f64.to_radians(),
        }
    }
}

/// March `model` in calm water from `start` (disturbed in pitch) and judge whether it settles.
pub fn calm_stability(
    model: &PlaningModel,
    start: Attitude,
    settings: &StabilitySettings,
) -> Result<Stability, MarchError> {
    let mut calm = model.with_wave(Wave::Calm);
    let steps = (settings.duration_s / settings.dt_s).round() as u64;
    let window_start = 0.75 * settings.duration_s;
    let y0: State = [
        start.heave_m,
        start.trim_rad + settings.disturbance_rad,
        0.0,
        0.0,
    ];
    let mut t_w = Vec::with_capacity((steps / 4 + 2) as usize);
    let mut z_w = Vec::with_capacity(t_w.capacity());
    let mut p_w = Vec::with_capacity(t_w.capacity());
    march(
        &mut calm,
        settings.scheme,
        settings.dt_s,
        0.0,
        y0,
        steps,
        |s| {
            if s.t_s >= window_start {
                t_w.push(s.t_s);
                z_w.push(s.state[HEAVE]);
                p_w.push(s.state[PITCH]);
            }
            ControlFlow::Continue(())
        },
    )?;
    let (p_min, p_max) = min_max(&p_w);
    let (z_min, z_max) = min_max(&z_w);
    let p_mean = mean(&p_w);
    let pitch_da = p_max - p_min;
    Ok(Stability {
        stable: pitch_da <= settings.threshold_rad,
        pitch_double_amplitude_rad: pitch_da,
        heave_double_amplitude_m: z_max - z_min,
        period_s: mean_crossing_period(&t_w, &p_w, p_mean),
        settled: Attitude {
            heave_m: mean(&z_w),
            trim_rad: p_mean,
        },
        threshold_rad: settings.threshold_rad,
        duration_s: settings.duration_s,
    })
}

fn min_max(x: &[f64]) -> (f64, f64) {
    x.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

/// Mean interval between upward crossings of `level`, if there are at least two.
fn mean_crossing_period(t: &[f64], x: &[f64], level: f64) -> Option<f64> {
    let ups: Vec<f64> = t
        .windows(2)
        .zip(x.windows(2))
        .filter(|(_, xs)| xs[0] < level && xs[1] >= level)
        .map(|(ts, xs)| ts[0] + (level - xs[0]) / (xs[1] - xs[0]) * (ts[1] - ts[0]))
        .collect();
    (ups.len() >= 3).then(|| (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64)
}
