//! RK4: the classical four-stage, 4th-order Runge–Kutta method.

use super::OdeSystem;
use super::tableau::{RK4, explicit_step_rule};

/// Classical Runge–Kutta (Kutta 1901; e.g. Hairer, Nørsett & Wanner 1993, Table II.1.1):
///
/// ```text
/// k₁ = f(tₙ, yₙ)
/// k₂ = f(tₙ + h/2, yₙ + h/2 k₁)
/// k₃ = f(tₙ + h/2, yₙ + h/2 k₂)
/// k₄ = f(tₙ + h,   yₙ + h k₃)
/// yₙ₊₁ = yₙ + h/6 (k₁ + 2k₂ + 2k₃ + k₄)
/// ```
///
/// Global error O(h⁴); 4 right-hand-side evaluations per step. The tableau is
/// `RK4` in `tableau.rs`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rk4;

impl Rk4 {
    /// One RK4 step given `k1 = f(t, y)` already evaluated (PCA's start-up reuses its stored
    /// slope this way); makes 3 further evaluations.
    pub(crate) fn advance_with_k1<const N: usize, S: OdeSystem<N>>(
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
        k1: &[f64; N],
    ) {
        let k = RK4.stages(sys, t, y, dt, k1);
        *y = RK4.solution(y, dt, &k);
    }
}

explicit_step_rule!(Rk4, RK4, None);
