//! Which steady attitude is reported when the model has more than one.
//!
//! [`crate::equilibrium::steady_attitude`] returns the lowest-trim statically stable root of
//! the moment balance. A hull with G far forward can have a second one at low speed: a
//! low-trim attitude with the keel wet to the bow (where the prismatic model, which has no bow
//! shape, means little) next to the planing attitude. The calm march started from the first
//! root with a small disturbance then leaves it and settles on the other. The sweep reports the
//! equilibrium the calm run settles on: when the run settles more than [`SETTLED_SHIFT_TOL_RAD`]
//! from the first root, the moment balance is re-solved near where it settled.

use super::{Attitude, SteadyAttitude, balance_depth};
use crate::dynamics::PlaningModel;
use crate::roots::{Bracket, find_root};
use crate::waves::Wave;

/// A settled mean trim this far from the solved root means the run found another equilibrium
/// (rad, 0.25°): ten times the uniform strips' ±0.02° artefact at 100 stations (MODEL.md,
/// "Uniform strips"), and above the ≈0.1° it grows to at 40–60 stations.
pub const SETTLED_SHIFT_TOL_RAD: f64 = 0.25 * std::f64::consts::PI / 180.0;
/// Half-width of the trim interval searched around the settled trim (rad, 0.5°).
const SEARCH_HALF_WIDTH_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Scan step inside that interval (rad, 0.05°).
const SEARCH_STEP_RAD: f64 = 0.05 * std::f64::consts::PI / 180.0;
/// Trim convergence of the re-solved root (rad), as the core's solver.
const TRIM_TOL_RAD: f64 = 1e-9;

/// The statically stable root of the calm moment balance (bow-up moment changing to bow-down
/// with rising trim) nearest `trim_rad`, within ±0.5°; `None` if there is none or the heave
/// balance fails there.
pub fn attitude_near(model: &PlaningModel, trim_rad: f64) -> Option<SteadyAttitude> {
    let calm = model.with_wave(Wave::Calm);
    let moment = |t: f64| -> Option<f64> {
        let z = balance_depth(&calm, t).ok()?;
        Some(calm.residuals(0.0, &[z, t, 0.0, 0.0])[1])
    };
    let n = (2.0 * SEARCH_HALF_WIDTH_RAD / SEARCH_STEP_RAD).round() as usize;
    let lo = trim_rad - SEARCH_HALF_WIDTH_RAD;
    let samples: Vec<(f64, f64)> = (0..=n)
        .map(|i| lo + i as f64 * SEARCH_STEP_RAD)
        .map(|t| moment(t).map(|m| (t, m)))
        .collect::<Option<_>>()?;
    let bracket = samples
        .windows(2)
        .filter(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
        .min_by(|a, b| {
            let d = |w: &&[(f64, f64)]| (0.5 * (w[0].0 + w[1].0) - trim_rad).abs();
            d(a).total_cmp(&d(b))
        })?;
    let br = Bracket {
        a: bracket[0].0,
        fa: bracket[0].1,
        b: bracket[1].0,
        fb: bracket[1].1,
    };
    let theta = find_root(|t| moment(t).unwrap_or(f64::NAN), br, TRIM_TOL_RAD, 200)?;
    let z = balance_depth(&calm, theta).ok()?;
    Some(SteadyAttitude {
        attitude: Attitude {
            depth_m: z,
            trim_rad: theta,
        },
        evaluation: calm.evaluate(0.0, &[z, theta, 0.0, 0.0]),
    })
}
