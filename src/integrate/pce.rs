//! PCE: Euler predictor with trapezoidal corrector (Heun's method), 2nd order.

use super::tableau::{HEUN, explicit_step_rule};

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

explicit_step_rule!(Pce, HEUN, None);
