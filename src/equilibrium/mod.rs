//! The steady calm-water running attitude and its stability (MODEL.md, "Initial condition").
//!
//! The attitude solves `ż = θ̇ = z̈ = θ̈ = 0`: the vertical force balance
//! `W − cosθ (F_h + F_cfd) − F_b + D sinθ = 0` and the moment balance
//! `M_h + M_cfd + M_b − D x_D = 0`, a two-unknown root find in (z_G, θ). It is solved nested:
//! for each trim the heave that balances the weight (bracketed, monotone in depth), then the trim
//! at which the balanced moment changes sign from bow-up to bow-down (statically stable in
//! pitch). Both roots are bracketed, so the small force jumps of uniform strips cannot derail
//! them. A stable root bow-down of the run envelope's least trim (−5°) is taken only when there
//! is no other: a hull whose bow narrows and rises (Fridsma's bow) also balances near −9° with
//! its stem dug in, which no tank test ran at.
//!
//! Stability is judged by a calm time march from that attitude with a small pitch disturbance
//! ([`porpoising`]): a run whose pitch keeps oscillating by more than a threshold after the
//! start transient is porpoising, and is reported with its limit cycle, never as a steady
//! attitude. A hull can have more than one statically stable root; [`running_attitude`]
//! reports the one the calm run settles on ([`roots_near`]).

pub mod porpoising;
pub mod roots_near;

pub use porpoising::{PorpoisingReport, PorpoisingSettings, Verdict, calm_march};
pub use roots_near::{SETTLED_SHIFT_TOL_RAD, attitude_near};

use crate::dynamics::{Evaluation, PlaningModel};
use crate::integrate::Scheme;
use crate::roots::{Bracket, find_root};
use crate::waves::Wave;
use serde::Serialize;

/// Heave and trim of the hull.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Attitude {
    /// Depth of G below the calm surface z_G (m, down).
    pub depth_m: f64,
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
        "no depth of G balances the weight at trim {trim_deg:.2}° (searched down to {depth_m:.3} m)"
    )]
    NoDepthBalance { trim_deg: f64, depth_m: f64 },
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
/// attitude the model means anything for, and is wider than the envelope of reportable results
/// (the crate's trim limits are listed in [`crate::envelope`]).
pub const TRIM_SEARCH_DEG: (f64, f64) = (-10.0, 30.0);
/// Scan step of the trim bracket search (deg).
const TRIM_SCAN_STEP_DEG: f64 = 0.25;
/// Convergence of the nested roots: depth to 1e-9 m, trim to 1e-9 rad (far below the uniform
/// strips' own ±0.02° artefact).
const DEPTH_TOL_M: f64 = 1e-9;
const TRIM_TOL_RAD: f64 = 1e-9;

/// Solve the steady calm-water attitude of `model` (its wave is ignored).
pub fn steady_attitude(model: &PlaningModel) -> Result<SteadyAttitude, EquilibriumError> {
    let calm = model.with_wave(Wave::Calm);
    let moment = |theta: f64| -> Result<f64, EquilibriumError> {
        let z = balance_depth(&calm, theta)?;
        Ok(calm.residuals(0.0, &[z, theta, 0.0, 0.0])[1])
    };
    let (lo, hi) = (
        TRIM_SEARCH_DEG.0.to_radians(),
        TRIM_SEARCH_DEG.1.to_radians(),
    );
    let step = TRIM_SCAN_STEP_DEG.to_radians();
    // A root bow-down of the physical envelope's least trim (a narrowing bow, e.g. Fridsma's,
    // can balance there with the stem dug in) is kept only if no other is found above it. So
    // the scan first runs from the last grid point whose successor is not bow-down of it, and
    // only when it finds nothing there goes back over the trims below for such a root: the
    // grid (`lo` plus steps, added one by one as before) and every value on it are the same as
    // one scan from `lo`, so is the bracket, and the moments below are not computed for a hull
    // that balances above (the usual case: a third of the scan). One thing differs: a heave
    // balance that fails only at trims bow-down of the least trim no longer stops the search.
    let least_trim = crate::envelope::Envelope::default().trim_deg.0.to_radians();
    let next = |a: f64| (a + step).min(hi);
    let mut start = lo;
    while start < hi && next(start) < least_trim {
        start = next(start);
    }
    // The first bracket of a bow-up to bow-down change from `from` on, and the moment where
    // the scan ended.
    let scan = |from: f64, to: f64, f_from: f64| -> Result<_, EquilibriumError> {
        let (mut a, mut fa) = (from, f_from);
        while a < to {
            let b = next(a);
            let fb = moment(b)?;
            if fa > 0.0 && fb <= 0.0 {
                return Ok((Some(Bracket { a, fa, b, fb }), fb));
            }
            (a, fa) = (b, fb);
        }
        Ok((None, fa))
    };
    let (above, m_hi) = scan(start, hi, moment(start)?)?;
    let br = match above {
        Some(br) => br,
        // Nothing at or above the least trim: the first bow-down root, scanning from `lo`.
        None => {
            let m_lo = moment(lo)?;
            match scan(lo, start, m_lo)?.0 {
                Some(br) => br,
                None => {
                    return Err(EquilibriumError::NoTrimBalance {
                        lo_deg: TRIM_SEARCH_DEG.0,
                        hi_deg: TRIM_SEARCH_DEG.1,
                        m_lo_n_m: m_lo,
                        m_hi_n_m: m_hi,
                    });
                }
            }
        }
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
    let z = balance_depth(&calm, theta)?;
    Ok(SteadyAttitude {
        attitude: Attitude {
            depth_m: z,
            trim_rad: theta,
        },
        evaluation: calm.evaluate(0.0, &[z, theta, 0.0, 0.0]),
    })
}

/// The depth of G at which the vertical forces balance at trim `theta` (calm, at rest in the
/// body frame).
pub fn balance_depth(model: &PlaningModel, theta: f64) -> Result<f64, EquilibriumError> {
    let (s, c) = theta.sin_cos();
    let h = &model.hull;
    // Deepest keel point: z_k = z_G − x' sinθ + VCG cosθ over x' in [x_tr, x_bow].
    let deepest_offset = (-h.transom_x_m() * s).max(-h.bow_x_m() * s) + h.vcg_m * c;
    let z_dry = -deepest_offset;
    // R_z from the integrals the motion needs: the same bits as `evaluate`'s (`residuals`).
    let r = |z: f64| model.residuals(0.0, &[z, theta, 0.0, 0.0])[0];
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
    let br = found.ok_or(EquilibriumError::NoDepthBalance {
        trim_deg: theta.to_degrees(),
        depth_m: depth,
    })?;
    // The search checked the signs, but an infinite end value makes no usable bracket.
    find_root(r, br, DEPTH_TOL_M, 200).ok_or(EquilibriumError::NoDepthBalance {
        trim_deg: theta.to_degrees(),
        depth_m: br.b - br.a,
    })
}

/// The calm running condition: the steady attitude the calm run settles on, with the march's
/// verdict. `moved_from` holds the first root's trim (rad) and wetted keel (m) when the run
/// left it for another root.
#[derive(Clone, Debug)]
pub struct RunningAttitude {
    pub steady: SteadyAttitude,
    pub porpoising: PorpoisingReport,
    pub moved_from: Option<(f64, f64)>,
}

/// Solve the steady attitude, march from it in calm water with `scheme` and `dt_s`, and when
/// the run settles more than [`SETTLED_SHIFT_TOL_RAD`] away, re-solve near where it settled.
pub fn running_attitude(
    model: &PlaningModel,
    scheme: Scheme,
    dt_s: f64,
    settings: &PorpoisingSettings,
) -> Result<RunningAttitude, EquilibriumError> {
    let first = steady_attitude(model)?;
    Ok(running_attitude_from(model, first, scheme, dt_s, settings))
}

/// [`running_attitude`] from an already solved first root `first` (`steady_attitude(model)`).
pub fn running_attitude_from(
    model: &PlaningModel,
    first: SteadyAttitude,
    scheme: Scheme,
    dt_s: f64,
    settings: &PorpoisingSettings,
) -> RunningAttitude {
    let porpoising = calm_march(model, first.attitude, scheme, dt_s, settings);
    if porpoising.verdict == Verdict::Settles
        && (porpoising.mean_pitch_rad - first.attitude.trim_rad).abs() > SETTLED_SHIFT_TOL_RAD
        && let Some(other) = attitude_near(model, porpoising.mean_pitch_rad)
    {
        return RunningAttitude {
            steady: other,
            porpoising,
            moved_from: Some((
                first.attitude.trim_rad,
                first.evaluation.integrals.wetted_keel_m,
            )),
        };
    }
    RunningAttitude {
        steady: first,
        porpoising,
        moved_from: None,
    }
}
