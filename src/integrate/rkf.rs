//! RKF: Runge–Kutta–Fehlberg 4(5), 4th-order solution propagated at a fixed step.

use super::tableau::{FEHLBERG, FEHLBERG_FIFTH_ORDER, explicit_step_rule};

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

// The embedded estimate is the whole difference to the 5th-order solution.
explicit_step_rule!(Rkf, FEHLBERG, Some((FEHLBERG_FIFTH_ORDER, 1.0)));
