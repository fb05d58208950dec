//! RKF: Runge–Kutta–Fehlberg 4(5), 4th-order solution propagated at a fixed step.

use super::{OdeSystem, StepOutcome, StepRule, combine, max_abs_diff};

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
/// evaluations per step, and global error O(h⁴).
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
        let k2 = sys.rhs(t + dt / 4.0, &combine(y, dt, &[(1.0 / 4.0, &k1)]));
        let k3 = sys.rhs(
            t + 3.0 * dt / 8.0,
            &combine(y, dt, &[(3.0 / 32.0, &k1), (9.0 / 32.0, &k2)]),
        );
        let k4 = sys.rhs(
            t + 12.0 * dt / 13.0,
            &combine(
                y,
                dt,
                &[
                    (1932.0 / 2197.0, &k1),
                    (-7200.0 / 2197.0, &k2),
                    (7296.0 / 2197.0, &k3),
                ],
            ),
        );
        let k5 = sys.rhs(
            t + dt,
            &combine(
                y,
                dt,
                &[
                    (439.0 / 216.0, &k1),
                    (-8.0, &k2),
                    (3680.0 / 513.0, &k3),
                    (-845.0 / 4104.0, &k4),
                ],
            ),
        );
        let k6 = sys.rhs(
            t + 0.5 * dt,
            &combine(
                y,
                dt,
                &[
                    (-8.0 / 27.0, &k1),
                    (2.0, &k2),
                    (-3544.0 / 2565.0, &k3),
                    (1859.0 / 4104.0, &k4),
                    (-11.0 / 40.0, &k5),
                ],
            ),
        );
        let fifth_order = combine(
            y,
            dt,
            &[
                (16.0 / 135.0, &k1),
                (6656.0 / 12825.0, &k3),
                (28561.0 / 56430.0, &k4),
                (-9.0 / 50.0, &k5),
                (2.0 / 55.0, &k6),
            ],
        );
        *y = combine(
            y,
            dt,
            &[
                (25.0 / 216.0, &k1),
                (1408.0 / 2565.0, &k3),
                (2197.0 / 4104.0, &k4),
                (-1.0 / 5.0, &k5),
            ],
        );
        StepOutcome {
            rhs_evaluations: 6,
            local_error_estimate: Some(max_abs_diff(y, &fifth_order)),
        }
    }
}
