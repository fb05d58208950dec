//! RKM: Runge–Kutta–Merson, five stages, 4th-order solution propagated.

use super::tableau::{MERSON, MERSON_THIRD_ORDER, explicit_step_rule};

/// Runge–Kutta–Merson (Merson 1957; Hairer, Nørsett & Wanner 1993, §II.4, Table 4.1):
///
/// ```text
/// k₁ = f(tₙ, yₙ)
/// k₂ = f(tₙ + h/3, yₙ + h/3 k₁)
/// k₃ = f(tₙ + h/3, yₙ + h/6 (k₁ + k₂))
/// k₄ = f(tₙ + h/2, yₙ + h/8 (k₁ + 3k₃))
/// k₅ = f(tₙ + h,   yₙ + h/2 (k₁ − 3k₃ + 4k₄))
/// yₙ₊₁ = yₙ + h/6 (k₁ + 4k₄ + k₅)                       (4th order, propagated)
/// ŷₙ₊₁ = yₙ + h/2 (k₁ − 3k₃ + 4k₄)                      (3rd order, = stage 5's argument)
/// E    = (yₙ₊₁ − ŷₙ₊₁)/5 = h/30 (−2k₁ + 9k₃ − 8k₄ + k₅)  (Merson's error estimate)
/// ```
///
/// Merson's estimate equals the leading local error exactly for linear constant-coefficient
/// problems (both are h⁵λ⁵/720 for y' = λy) and is only a rough guide otherwise. Global error
/// O(h⁴); 5 right-hand-side evaluations per step. The stability polynomial is
/// `1 + z + z²/2 + z³/6 + z⁴/24 + z⁵/144`, so it is 4th order (not 5th) on linear problems too.
/// The tableau is `MERSON` in `tableau.rs`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Rkm;

// Merson's estimate is a fifth of the difference to his 3rd-order solution.
explicit_step_rule!(Rkm, MERSON, Some((MERSON_THIRD_ORDER, 5.0)));
