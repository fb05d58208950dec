//! The physical envelope of a run's results (issue 7): outside it the model's assumptions fail
//! and a run is stopped with a named error rather than reported as a plausible answer.
//!
//! - Trim between −5° and 20°: beyond 20° bow up the small-angle strip theory (forces normal to
//!   the keel, `h = d/cosθ`) and Payne's wedge added mass are far outside what they were fitted
//!   and validated on (MODEL.md's cases run at 2°–8°); below −5° the bow digs in (broaching,
//!   spray-root flow the model does not have).
//! - Vertical accelerations below 50 g at G and at the bow gauge: Fridsma's worst bow peaks are
//!   about 10 g, and 50 g is a structural-failure level; a larger value is a numerical impulse
//!   (a time step too coarse for an impact), not a result.
//! - RAOs below 10: heave RAO tends to 1 in long waves and the resonance peaks of planing hulls
//!   are 1.5–3 (Fridsma 1969); 10 only arises from a run that has left its linear response.

//!
//! The crate has three trim limits, each with its own meaning:
//! - [`TRIM_ENVELOPE_DEG`] (−5° … 20°): the results a run may report (above);
//! - [`crate::equilibrium::TRIM_SEARCH_DEG`] (−10° … 30°): where the steady-attitude root is
//!   searched, wider than the envelope so that an attitude outside it is found and reported as
//!   such rather than missed;
//! - [`crate::simulate::MAX_TRIM_RAD`] (±45°): a march beyond it has diverged numerically; it
//!   stops every march, including the calm stability march, which the envelope does not check.

use crate::dynamics::{PITCH, State};
use serde::Serialize;

/// Trim range of a run's reportable results (deg, bow up); see the module docs.
pub const TRIM_ENVELOPE_DEG: (f64, f64) = (-5.0, 20.0);
/// Largest |vertical acceleration| at G or the bow gauge (g); see the module docs.
pub const MAX_ACCEL_G: f64 = 50.0;
/// Largest heave or pitch RAO; see the module docs.
pub const MAX_RAO: f64 = 10.0;

/// The bounds (issue 7's physical bounds).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Envelope {
    /// Trim range (deg, bow up).
    pub trim_deg: (f64, f64),
    /// Largest |vertical acceleration| at G or the bow gauge (g).
    pub max_accel_g: f64,
    /// Largest heave or pitch RAO.
    pub max_rao: f64,
}

impl Default for Envelope {
    fn default() -> Self {
        Self {
            trim_deg: TRIM_ENVELOPE_DEG,
            max_accel_g: MAX_ACCEL_G,
            max_rao: MAX_RAO,
        }
    }
}

/// A run left the envelope: what, where and when.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "{quantity} {value:.3} at t = {time_s:.4} s is outside the model's physical range {range} (depth of G {:.6} m, pitch {:.3}°, depth rate {:.4} m/s, pitch rate {:.3}°/s): the run is stopped, not reported",
    state[0], state[1].to_degrees(), state[2], state[3].to_degrees()
)]
pub struct OutOfEnvelope {
    pub quantity: &'static str,
    pub value: f64,
    pub range: String,
    pub time_s: f64,
    pub state: State,
}

impl Envelope {
    /// Check one sample: trim of `y`, upward accelerations at G and at the bow (g).
    pub fn check_sample(
        &self,
        time_s: f64,
        y: &State,
        cg_accel_g: f64,
        bow_accel_g: f64,
    ) -> Result<(), OutOfEnvelope> {
        let out = |quantity, value, range: String| OutOfEnvelope {
            quantity,
            value,
            range,
            time_s,
            state: *y,
        };
        let trim_deg = y[PITCH].to_degrees();
        let (lo, hi) = self.trim_deg;
        if !(lo..=hi).contains(&trim_deg) {
            return Err(out("trim (deg)", trim_deg, format!("{lo}° to {hi}°")));
        }
        for (quantity, a) in [
            ("CG acceleration (g)", cg_accel_g),
            ("bow acceleration (g)", bow_accel_g),
        ] {
            if a.abs() >= self.max_accel_g {
                return Err(out(quantity, a, format!("below {} g", self.max_accel_g)));
            }
        }
        Ok(())
    }

    /// [`Self::check_sample`] on one evaluation of the model: the upward accelerations at G and
    /// at body station `bow_x_m` (m) formed from `e` as a run forms them, with gravity `g`.
    pub fn check_evaluation(
        &self,
        time_s: f64,
        y: &State,
        e: &crate::dynamics::Evaluation,
        bow_x_m: f64,
        gravity_m_s2: f64,
    ) -> Result<(), OutOfEnvelope> {
        let (cg_up, bow_up) = crate::dynamics::PlaningModel::upward_accelerations_g(
            bow_x_m,
            gravity_m_s2,
            y[PITCH],
            e,
        );
        self.check_sample(time_s, y, cg_up, bow_up)
    }

    /// Check the RAOs of a steady response (`time_s`, `y`: the end of the run, for the report).
    pub fn check_raos(
        &self,
        heave_rao: f64,
        pitch_rao: f64,
        time_s: f64,
        y: &State,
    ) -> Result<(), OutOfEnvelope> {
        for (quantity, r) in [("heave RAO", heave_rao), ("pitch RAO", pitch_rao)] {
            if r.is_nan() || r >= self.max_rao {
                return Err(OutOfEnvelope {
                    quantity,
                    value: r,
                    range: format!("below {}", self.max_rao),
                    time_s,
                    state: *y,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_inclusive_for_trim_and_strict_for_accelerations() {
        let env = Envelope::default();
        let at = |deg: f64| [0.0, deg.to_radians(), 0.0, 0.0];
        assert!(env.check_sample(0.0, &at(20.0), 0.0, 0.0).is_ok());
        assert!(env.check_sample(0.0, &at(-5.0), 49.9, -49.9).is_ok());
        let e = env.check_sample(1.5, &at(20.5), 0.0, 0.0).unwrap_err();
        assert_eq!(e.quantity, "trim (deg)");
        let shown = e.to_string();
        assert!(
            shown.contains("20.500") && shown.contains("t = 1.5000 s"),
            "{shown}"
        );
        let e = env.check_sample(0.0, &at(3.0), 0.0, -50.0).unwrap_err();
        assert_eq!(e.quantity, "bow acceleration (g)");
        assert!(env.check_raos(1.0, 9.99, 0.0, &at(3.0)).is_ok());
        assert!(env.check_raos(f64::NAN, 1.0, 0.0, &at(3.0)).is_err());
        assert_eq!(
            env.check_raos(1.0, 10.0, 0.0, &at(3.0))
                .unwrap_err()
                .quantity,
            "pitch RAO"
        );
    }
}
