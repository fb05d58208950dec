//! PCA: Adams–Bashforth–Moulton 4th-order predictor–corrector in PECE mode, started by RK4.

use super::rk4::Rk4;
use super::{OdeSystem, StepOutcome, StepRule, combine};

/// Steps needed before the four-value history is full: RK4 supplies f₁, f₂, f₃ after f₀.
const START_UP_STEPS: usize = 3;

/// Tolerance, as a fraction of `dt`, for "same step size" and "continues where the last step
/// ended". The caller's `t` may be `t₀ + n·dt` while the end of our last step is `t + dt`; the
/// two differ by a rounding of order ε·|t| (≪ 10⁻⁶·dt for any run under ~10⁹ steps). A real
/// step change of this relative size would perturb the Adams weights by as little, so treating
/// it as constant is harmless.
const CONTINUATION_REL_TOL: f64 = 1e-6;

/// Adams–Bashforth–Moulton predictor–corrector, 4th order, PECE mode (MODEL.md "Integrators",
/// PCA; Hairer, Nørsett & Wanner 1993, §III.1):
///
/// ```text
/// P:  y*    = yₙ + h/24 (55fₙ − 59fₙ₋₁ + 37fₙ₋₂ − 9fₙ₋₃)     (Adams–Bashforth 4)
/// E:  f*    = f(tₙ₊₁, y*)
/// C:  yₙ₊₁  = yₙ + h/24 (9f* + 19fₙ − 5fₙ₋₁ + fₙ₋₂)          (Adams–Moulton 4)
/// E:  fₙ₊₁  = f(tₙ₊₁, yₙ₊₁)
/// ```
///
/// 2 right-hand-side evaluations per step once the history `fₙ … fₙ₋₃` is full.
///
/// **Start-up:** the first 3 steps are RK4 steps (using the stored fₙ as k₁ and evaluating
/// fₙ₊₁ at the end), costing 1 + 3 + 1 = 5 evaluations on the first step and 4 on the
/// second and third.
///
/// **Constant step required.** The Adams coefficients assume equally spaced history. The rule
/// therefore restarts from RK4 whenever the caller does not continue the previous step: when
/// `dt` differs from the previous step's, when `t` is not where the previous step ended, or
/// when `y` is not bit-for-bit the state it returned (the caller changed it, e.g. after a
/// discontinuity). [`Pca::restarts`] counts these automatic restarts.
#[derive(Clone, Debug)]
pub struct Pca<const N: usize> {
    /// `history[0]` = fₙ (at the current point), `history[1]` = fₙ₋₁, …
    history: [[f64; N]; 4],
    /// Valid entries in `history`; 0 means no history.
    filled: usize,
    /// Step size the history was built with (s).
    dt_s: f64,
    /// Time and state at the end of the previous step, where `history[0]` was evaluated.
    t_end_s: f64,
    y_end: [f64; N],
    restarts: u64,
}

impl<const N: usize> Default for Pca<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Pca<N> {
    /// A rule with empty history.
    pub fn new() -> Self {
        Self {
            history: [[0.0; N]; 4],
            filled: 0,
            dt_s: 0.0,
            t_end_s: 0.0,
            y_end: [0.0; N],
            restarts: 0,
        }
    }

    /// Number of times the history was discarded automatically because the caller changed
    /// `dt`, `t` or `y` between steps (explicit [`StepRule::reset`] calls are not counted).
    pub fn restarts(&self) -> u64 {
        self.restarts
    }

    /// Whether this step continues the previous one with the same step size.
    fn continues(&self, t: f64, y: &[f64; N], dt: f64) -> bool {
        let tol = CONTINUATION_REL_TOL * dt.abs();
        let t_tol = tol + 16.0 * f64::EPSILON * t.abs();
        (dt - self.dt_s).abs() <= tol && (t - self.t_end_s).abs() <= t_tol && *y == self.y_end
    }

    /// Record the new point and its slope as the newest history entry.
    fn push(&mut self, t: f64, y: &[f64; N], f: [f64; N]) {
        self.history.rotate_right(1);
        self.history[0] = f;
        self.filled = (self.filled + 1).min(4);
        self.t_end_s = t;
        self.y_end = *y;
    }
}

impl<const N: usize> StepRule<N> for Pca<N> {
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
    ) -> StepOutcome {
        let mut evaluations = 0;
        if self.filled > 0 && !self.continues(t, y, dt) {
            self.restarts += 1;
            self.filled = 0;
        }
        if self.filled == 0 {
            let f0 = sys.rhs(t, y);
            evaluations += 1;
            self.dt_s = dt;
            self.push(t, y, f0);
        }
        let t_next = t + dt;
        if self.filled <= START_UP_STEPS {
            let k1 = self.history[0];
            Rk4::advance_with_k1(sys, t, y, dt, &k1);
            evaluations += 3;
        } else {
            let [f0, f1, f2, f3] = &self.history;
            let predicted = combine(
                y,
                dt / 24.0,
                &[(55.0, f0), (-59.0, f1), (37.0, f2), (-9.0, f3)],
            );
            let f_predicted = sys.rhs(t_next, &predicted);
            *y = combine(
                y,
                dt / 24.0,
                &[(9.0, &f_predicted), (19.0, f0), (-5.0, f1), (1.0, f2)],
            );
            evaluations += 1;
        }
        let f_next = sys.rhs(t_next, y);
        evaluations += 1;
        self.push(t_next, y, f_next);
        StepOutcome {
            rhs_evaluations: evaluations,
            local_error_estimate: None,
        }
    }

    fn reset(&mut self) {
        self.filled = 0;
    }
}
