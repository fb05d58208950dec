//! Adaptive step-size integration: the Dormand–Prince 5(4) embedded pair with error control.

use super::OdeSystem;
use super::tableau::{DORMAND_PRINCE, DORMAND_PRINCE_ERROR, combine_row};

/// Safety factor on the step-size proposal, so the next step is accepted with high
/// probability (Hairer, Nørsett & Wanner 1993, §II.4, eq. 4.13: "fac").
const SAFETY: f64 = 0.9;
/// Largest shrink per attempt (facmin in HNW eq. 4.13).
const FACTOR_MIN: f64 = 0.2;
/// Largest growth per accepted step (facmax in HNW eq. 4.13).
const FACTOR_MAX: f64 = 5.0;
/// Exponent of the controller: 1/(q+1) with q = 4, the lower order of the pair.
const CONTROLLER_EXPONENT: f64 = 0.2;
/// Smallest relative tolerance accepted: about 500 ε, below which the error estimate is
/// dominated by rounding and the controller cannot meet it.
const RTOL_MIN: f64 = 1e-13;

/// Tolerances and step-size bounds of an [`AdaptiveStepper`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdaptiveSettings {
    /// Relative tolerance on each state component, in [1e-13, 1).
    pub rtol: f64,
    /// Absolute tolerance on each state component (state units), > 0.
    pub atol: f64,
    /// First step tried (s), in [dt_min_s, dt_max_s].
    pub dt_initial_s: f64,
    /// Smallest step the controller may ask for (s), > 0; below it the run fails with
    /// [`AdaptiveError::StepSizeTooSmall`].
    pub dt_min_s: f64,
    /// Largest step (s), ≥ dt_min_s.
    pub dt_max_s: f64,
}

impl Default for AdaptiveSettings {
    /// rtol 10⁻⁶, atol 10⁻⁹, first step 1 ms, steps between 10⁻¹⁰ s and 0.1 s (a tenth of a
    /// second keeps several steps in the shortest encounter periods of a planing model).
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            dt_initial_s: 1e-3,
            dt_min_s: 1e-10,
            dt_max_s: 0.1,
        }
    }
}

impl AdaptiveSettings {
    /// Check every field against its allowed range; the error names field, value and range.
    pub fn validate(&self) -> Result<(), AdaptiveError> {
        let invalid = |field: &'static str, value: f64, allowed: String| {
            Err(AdaptiveError::InvalidSetting {
                field,
                value,
                allowed,
            })
        };
        if !(self.rtol >= RTOL_MIN && self.rtol < 1.0) {
            return invalid("rtol", self.rtol, format!("[{RTOL_MIN:e}, 1)"));
        }
        if !(self.atol > 0.0 && self.atol.is_finite()) {
            return invalid("atol", self.atol, "finite and > 0".to_owned());
        }
        if !(self.dt_min_s > 0.0 && self.dt_min_s.is_finite()) {
            return invalid("dt_min_s", self.dt_min_s, "finite and > 0".to_owned());
        }
        if !(self.dt_max_s >= self.dt_min_s && self.dt_max_s.is_finite()) {
            let allowed = format!("finite and >= dt_min_s = {}", self.dt_min_s);
            return invalid("dt_max_s", self.dt_max_s, allowed);
        }
        if !(self.dt_initial_s >= self.dt_min_s && self.dt_initial_s <= self.dt_max_s) {
            let allowed = format!(
                "[dt_min_s, dt_max_s] = [{}, {}]",
                self.dt_min_s, self.dt_max_s
            );
            return invalid("dt_initial_s", self.dt_initial_s, allowed);
        }
        Ok(())
    }
}

/// Counters of an [`AdaptiveStepper`] since it was created.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AdaptiveStats {
    /// Steps accepted by the error test.
    pub accepted_steps: u64,
    /// Step attempts rejected by the error test (and retried with a smaller step).
    pub rejected_steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// Errors of adaptive integration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AdaptiveError {
    /// A setting is outside its allowed range.
    #[error("adaptive setting {field} = {value} is out of range: allowed {allowed}")]
    InvalidSetting {
        /// Field name in [`AdaptiveSettings`].
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range.
        allowed: String,
    },
    /// The controller needed a step below `dt_min_s` to meet the tolerance.
    #[error(
        "step size {dt_s:e} s is below dt_min_s at t = {time_s} s: the solution may be \
         singular there, or the tolerance unattainable"
    )]
    StepSizeTooSmall {
        /// Time reached (s).
        time_s: f64,
        /// The step the controller asked for (s).
        dt_s: f64,
    },
    /// The end time is not finite or not after the start time.
    #[error(
        "cannot integrate from t = {t_s} s to t = {t_end_s} s: the end must be finite and later"
    )]
    InvalidInterval {
        /// Start time (s).
        t_s: f64,
        /// Requested end time (s).
        t_end_s: f64,
    },
    /// The state handed to the stepper is not finite.
    #[error("state is not finite at t = {time_s} s")]
    NonFiniteState {
        /// Time of the state (s).
        time_s: f64,
    },
}

/// One Dormand–Prince 5(4) attempt (Dormand & Prince 1980; HNW 1993, §II.5, Table 5.2).
/// Given `k1 = f(t, y)`, returns the 5th-order solution, the embedded error vector
/// `y₅ − y₄` and `k7 = f(t + h, y₅)` (first-same-as-last: the next step's k₁). 6 evaluations.
pub(crate) fn dormand_prince_attempt<const N: usize, S: OdeSystem<N>>(
    sys: &mut S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> ([f64; N], [f64; N], [f64; N]) {
    let k = DORMAND_PRINCE.stages(sys, t, y, h, k1);
    let y5 = DORMAND_PRINCE.solution(y, h, &k);
    let error = combine_row(&[0.0; N], h, DORMAND_PRINCE_ERROR, &k);
    let k7 = k[6];
    (y5, error, k7)
}

/// Scaled RMS error norm (HNW 1993, eq. II.4.11):
/// `√(1/N Σ (eᵢ / (atol + rtol·max(|yᵢ|, |ŷᵢ|)))²)`; NaN if anything is NaN.
fn error_norm<const N: usize>(
    error: &[f64; N],
    y_old: &[f64; N],
    y_new: &[f64; N],
    s: &AdaptiveSettings,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let scale = s.atol + s.rtol * y_old[i].abs().max(y_new[i].abs());
        let r = error[i] / scale;
        sum += r * r;
    }
    (sum / N.max(1) as f64).sqrt()
}

/// Adaptive Dormand–Prince 5(4) integrator: the 5th-order solution is propagated (local
/// extrapolation), the embedded 4th-order one only estimates the error, and the step follows
/// the standard controller `h_new = h · clamp(0.9 · err^{−1/5}, 0.2, 5)` (HNW eq. II.4.13;
/// growth capped at 1 right after a rejection). The last derivative is reused as the next
/// step's first stage (FSAL) when the caller continues from the returned `t` and `y`
/// unchanged, so an accepted step costs 6 evaluations and a rejected attempt 6.
#[derive(Clone, Debug)]
pub struct AdaptiveStepper<const N: usize> {
    settings: AdaptiveSettings,
    /// Step the controller proposes for the next attempt (s).
    dt_next_s: f64,
    /// FSAL cache: `f(t_cache, y_cache)`, valid when `cache_valid`.
    cache_valid: bool,
    t_cache_s: f64,
    y_cache: [f64; N],
    f_cache: [f64; N],
    stats: AdaptiveStats,
}

impl<const N: usize> AdaptiveStepper<N> {
    /// A stepper with validated `settings`.
    pub fn new(settings: AdaptiveSettings) -> Result<Self, AdaptiveError> {
        settings.validate()?;
        Ok(Self {
            settings,
            dt_next_s: settings.dt_initial_s,
            cache_valid: false,
            t_cache_s: 0.0,
            y_cache: [0.0; N],
            f_cache: [0.0; N],
            stats: AdaptiveStats::default(),
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &AdaptiveSettings {
        &self.settings
    }

    /// The step size (s) the controller will try next.
    pub fn dt_next_s(&self) -> f64 {
        self.dt_next_s
    }

    /// Take one accepted step from `t`, not past `t_max`; returns the new `t` (exactly `t_max`
    /// when the step was clipped to it).
    ///
    /// Fails with [`AdaptiveError::StepSizeTooSmall`] when a rejected attempt asks for a step
    /// below `dt_min_s` (a clipped final step may itself be shorter than `dt_min_s`).
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        t_max: f64,
    ) -> Result<f64, AdaptiveError> {
        if !(t.is_finite() && t_max.is_finite() && t_max > t) {
            return Err(AdaptiveError::InvalidInterval {
                t_s: t,
                t_end_s: t_max,
            });
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(AdaptiveError::NonFiniteState { time_s: t });
        }
        let k1 = if self.cache_valid && self.t_cache_s == t && self.y_cache == *y {
            self.f_cache
        } else {
            self.stats.rhs_evaluations += 1;
            sys.rhs(t, y)
        };
        let mut just_rejected = false;
        loop {
            let proposed = self.dt_next_s.min(self.settings.dt_max_s);
            let clipped = t + proposed >= t_max;
            let h = if clipped { t_max - t } else { proposed };
            if !clipped && t + h == t {
                return Err(AdaptiveError::StepSizeTooSmall { time_s: t, dt_s: h });
            }
            let (y_new, error, k7) = dormand_prince_attempt(sys, t, y, &k1, h);
            self.stats.rhs_evaluations += 6;
            let err = error_norm(&error, y, &y_new, &self.settings);
            if err <= 1.0 && y_new.iter().all(|v| v.is_finite()) {
                let growth_cap = if just_rejected { 1.0 } else { FACTOR_MAX };
                let factor = if err == 0.0 {
                    growth_cap
                } else {
                    (SAFETY * err.powf(-CONTROLLER_EXPONENT)).clamp(FACTOR_MIN, growth_cap)
                };
                let mut next = (h * factor).clamp(self.settings.dt_min_s, self.settings.dt_max_s);
                if clipped {
                    // A step shortened to land on t_max says nothing against the longer one.
                    next = next.max(proposed);
                }
                self.dt_next_s = next;
                let t_new = if clipped { t_max } else { t + h };
                *y = y_new;
                self.cache_valid = true;
                self.t_cache_s = t_new;
                self.y_cache = y_new;
                self.f_cache = k7;
                self.stats.accepted_steps += 1;
                return Ok(t_new);
            }
            self.stats.rejected_steps += 1;
            just_rejected = true;
            let factor = if err.is_finite() {
                (SAFETY * err.powf(-CONTROLLER_EXPONENT)).clamp(FACTOR_MIN, 1.0)
            } else {
                FACTOR_MIN
            };
            let next = h * factor;
            if next < self.settings.dt_min_s {
                return Err(AdaptiveError::StepSizeTooSmall {
                    time_s: t,
                    dt_s: next,
                });
            }
            self.dt_next_s = next;
        }
    }

    /// Integrate from `t` to exactly `t_end` (the last step clipped); `t_end == t` does nothing.
    pub fn integrate_to<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        t_end: f64,
    ) -> Result<(), AdaptiveError> {
        if t_end == t {
            return Ok(());
        }
        if !(t.is_finite() && t_end.is_finite() && t_end > t) {
            return Err(AdaptiveError::InvalidInterval {
                t_s: t,
                t_end_s: t_end,
            });
        }
        let mut now = t;
        while now < t_end {
            now = self.step(sys, now, y, t_end)?;
        }
        Ok(())
    }

    /// `f(t, y)` at the end of the last accepted step, with that `t` (the first-same-as-last
    /// stage): what a caller needs for Hermite interpolation between accepted steps without
    /// another evaluation. `None` before the first step.
    pub fn last_derivative(&self) -> Option<(f64, &[f64; N])> {
        self.cache_valid.then_some((self.t_cache_s, &self.f_cache))
    }

    /// Counters since creation.
    pub fn stats(&self) -> AdaptiveStats {
        self.stats
    }
}
