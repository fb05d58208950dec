//! PCE: Euler predictor with trapezoidal corrector (Heun's method), 2nd order.

use super::tableau::HEUN;
use super::{OdeSystem, StepOutcome, StepRule};

/// Heun's method (MODEL.md "Integrators", PCE): one explicit Euler predictor and one
/// trapezoidal-rule corrector using the predicted slope,
///
/// ```text
/// k₁ = f(tₙ, yₙ),   y* = yₙ + h k₁,   k₂ = f(tₙ + h, y*),   yₙ₊₁ = yₙ + h/2 (k₁ + k₂)
/// ```
///
/// Local error O(h³), global error O(h²); 2 right-hand-side evaluations per step. The
/// tableau is `HEUN` in `tableau.rs`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Pce;

impl<const N: usize> StepRule<N> for Pce {
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
    ) -> StepOutcome {
        let k1 = sys.rhs(t, y);
        let k = HEUN.stages(sys, t, y, dt, &k1);
        *y = HEUN.solution(y, dt, &k);
        StepOutcome {
            rhs_evaluations: 2,
            local_error_estimate: None,
        }
    }
}
