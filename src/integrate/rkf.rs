//! RKF: Runge–Kutta–Fehlberg 4(5), 4th-order solution propagated at a fixed step.

use super::tableau::{FEHLBERG, FEHLBERG_FIFTH_ORDER, combine_row};
use super::{OdeSystem, StepOutcome, StepRule, max_abs_diff};

/// Runge–Kutta–Fehlberg 4(5) (Fehlberg 1969; Hairer, Nørsett & Wanner 1993, §II.4,
/// Table 4.3), six stages with nodes `c = (0, 1/4, 3/8, 12/13, 1, 1/2)` and the embedded pair
///
/// ```text
/// yₙ₊₁ = yₙ + h (25/216 k₁ + 1408/2565 k₃ + 2197/4104 k₄ − 1/5 k₅)             (4th order)
/// ŷₙ₊₁ = yₙ + h (16/135 k₁ + 6656/12825 k₃ + 28561/56430 k₄ − 9/50 k₅ + 2/55 k₆) (5th order)
/// ```
///
/// **Choice:** in fixed-step mode the 4th-order solution is propagated, as Fehlberg designed
/// the pair (the 4th-order formula is the one whose error `ŷ − y` estimates), and as the seed
/// treats RKF as a 4th-order method beside RK4 and RKM. The sixth stage is still evaluated so
/// that the embedded estimate `|ŷ − y|∞` is reported each step; hence 6 right-hand-side
/// evaluations per step, and global error O(h⁴). The tableau is
/// `FEHLBERG` in `tableau.rs`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rkf;

impl<const N: usize> StepRule<N> for Rkf {
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
    ) -> StepOutcome {
        let k1 = sys.rhs(t, y);
        let k = FEHLBERG.stages(sys, t, y, dt, &k1);
        let fifth_order = combine_row(y, dt, FEHLBERG_FIFTH_ORDER, &k);
        *y = FEHLBERG.solution(y, dt, &k);
        StepOutcome {
            rhs_evaluations: 6,
            local_error_estimate: Some(max_abs_diff(y, &fifth_order)),
        }
    }
}
