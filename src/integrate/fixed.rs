//! The fixed-step integrator: one of the five schemes chosen at run time.

use super::adaptive::dormand_prince_attempt;
use super::{OdeSystem, Pca, Pce, Rk4, Rkf, Rkm, Scheme, StepOutcome, StepRule};

/// Fixed-step integrator; holds the multistep history PCA needs.
///
/// Each [`FixedStepper::step`] advances the state by the given `dt` with the chosen
/// [`Scheme`]; nothing is allocated per step. PCA requires a constant `dt` and restarts from
/// RK4 by itself when `dt`, `t` or `y` do not continue the previous step (see [`Pca`]).
#[derive(Clone, Debug)]
pub struct FixedStepper<const N: usize> {
    scheme: Scheme,
    pca: Pca<N>,
    rhs_evaluations: u64,
    last_error_estimate: Option<f64>,
    /// Dormand–Prince's last stage `(t, y, f(t, y))`, the next step's first when it continues.
    dopri_fsal: Option<(f64, [f64; N], [f64; N])>,
}

impl<const N: usize> FixedStepper<N> {
    /// A stepper for `scheme` with no history and zero counters.
    pub fn new(scheme: Scheme) -> Self {
        Self {
            scheme,
            pca: Pca::new(),
            rhs_evaluations: 0,
            last_error_estimate: None,
            dopri_fsal: None,
        }
    }

    /// The scheme this stepper runs.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Advance `y` in place from `t` to `t + dt` (seconds).
    ///
    /// A negative `dt` integrates backwards; a non-finite `dt` or right-hand side yields a
    /// non-finite state (never a panic), which callers check for divergence.
    pub fn step<S: OdeSystem<N>>(&mut self, sys: &mut S, t: f64, y: &mut [f64; N], dt: f64) {
        let outcome: StepOutcome = match self.scheme {
            Scheme::Pce => Pce.advance(sys, t, y, dt),
            Scheme::Pca => self.pca.advance(sys, t, y, dt),
            Scheme::Rk4 => Rk4.advance(sys, t, y, dt),
            Scheme::Rkm => Rkm.advance(sys, t, y, dt),
            Scheme::Rkf => Rkf.advance(sys, t, y, dt),
            Scheme::Dopri => self.dopri_step(sys, t, y, dt),
        };
        self.rhs_evaluations += u64::from(outcome.rhs_evaluations);
        self.last_error_estimate = outcome.local_error_estimate;
    }

    /// One fixed Dormand–Prince 5(4) step (5th-order solution propagated, the embedded error
    /// reported): 6 evaluations when continuing from the last step (first same as last), 7
    /// otherwise.
    fn dopri_step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
    ) -> StepOutcome {
        let mut evaluations = 6;
        let k1 = match self.dopri_fsal {
            Some((tc, yc, fc)) if tc == t && yc == *y => fc,
            _ => {
                evaluations += 1;
                sys.rhs(t, y)
            }
        };
        let (y5, error, k7) = dormand_prince_attempt(sys, t, y, &k1, dt);
        *y = y5;
        self.dopri_fsal = Some((t + dt, y5, k7));
        StepOutcome {
            rhs_evaluations: evaluations,
            local_error_estimate: Some(error.iter().fold(0.0_f64, |m, e| m.max(e.abs()))),
        }
    }

    /// Total right-hand-side evaluations so far.
    pub fn rhs_evaluations(&self) -> u64 {
        self.rhs_evaluations
    }

    /// The embedded local error estimate (max-norm, state units) of the last step, for the
    /// schemes that carry one: RKM (Merson's estimate), RKF (|ŷ₅ − y₄|) and Dormand–Prince
    /// (|y₅ − y₄|). `None` for the others and before the first step.
    pub fn local_error_estimate(&self) -> Option<f64> {
        self.last_error_estimate
    }

    /// How many times PCA discarded its history automatically (changed `dt`, `t` or `y`);
    /// always 0 for the single-step schemes.
    pub fn history_restarts(&self) -> u64 {
        self.pca.restarts()
    }

    /// Forget PCA history (e.g. after a discontinuity); the next PCA step starts with RK4.
    /// Counters are kept.
    pub fn reset(&mut self) {
        self.dopri_fsal = None;
        StepRule::<N>::reset(&mut self.pca);
    }
}
