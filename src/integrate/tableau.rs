//! Explicit Runge–Kutta methods as data: each scheme is a Butcher tableau (Butcher 1964; HNW
//! 1993, §II.1) and one driver evaluates the stages of any of them, so PCE, RK4, RKM, RKF and
//! Dormand–Prince share one stage loop instead of repeating it (the layout diffsol uses).
//!
//! Bit for bit with the hand-written steps they replace: a node `cᵢ` is kept as the fraction
//! `num/den` and the stage time is `t + num·h/den` (for `cᵢ = 1/3` that is `t + h/3`, which
//! differs in the last bit from `t + (1/3)·h`); the coefficients are the same `f64` constants;
//! and only the non-zero `aᵢⱼ`, `bⱼ` are listed, summed in increasing `j` exactly as
//! [`combine`](super::combine) sums its terms (adding a zero term could flip the sign of a
//! zero or turn an infinite slope into NaN).

use super::{OdeSystem, StepOutcome, max_abs_diff};

/// One row of a tableau: its non-zero coefficients `(j, coefficient)`, `j` increasing.
pub(crate) type Row = &'static [(usize, f64)];

/// An explicit `S`-stage Runge–Kutta method.
pub(crate) struct Tableau<const S: usize> {
    /// Nodes `cᵢ = num/den`; stage 1 is at `t` (`c₁ = 0`).
    pub nodes: [(f64, f64); S],
    /// Row `i` of the strictly lower triangular `A` (row 0 is empty).
    pub a: [Row; S],
    /// Weights `b` of the propagated solution.
    pub b: Row,
}

/// `y + h Σⱼ cⱼ kⱼ` over a row's non-zero coefficients: the arithmetic of
/// [`combine`](super::combine), term by term.
#[inline]
pub(crate) fn combine_row<const N: usize>(
    y: &[f64; N],
    h: f64,
    row: Row,
    k: &[[f64; N]],
) -> [f64; N] {
    let mut out = *y;
    for &(j, c) in row {
        let hc = h * c;
        for (o, kj) in out.iter_mut().zip(k[j].iter()) {
            *o += hc * kj;
        }
    }
    out
}

impl<const S: usize> Tableau<S> {
    /// The stage slopes `k₁ … k_S` of one step of size `h` from `(t, y)`, given
    /// `k₁ = f(t, y)` (so a caller holding it, PCA's start-up or a first-same-as-last pair,
    /// does not evaluate it again): `S − 1` evaluations of `f`.
    #[inline]
    pub(crate) fn stages<const N: usize, Sys: OdeSystem<N>>(
        &self,
        sys: &mut Sys,
        t: f64,
        y: &[f64; N],
        h: f64,
        k1: &[f64; N],
    ) -> [[f64; N]; S] {
        let mut k = [[0.0; N]; S];
        k[0] = *k1;
        for i in 1..S {
            let (num, den) = self.nodes[i];
            let yi = combine_row(y, h, self.a[i], &k);
            k[i] = sys.rhs(t + num * h / den, &yi);
        }
        k
    }

    /// The propagated solution `y + h Σ bⱼ kⱼ` from the stages `k`.
    #[inline]
    pub(crate) fn solution<const N: usize>(
        &self,
        y: &[f64; N],
        h: f64,
        k: &[[f64; N]],
    ) -> [f64; N] {
        combine_row(y, h, self.b, k)
    }
}

/// One step of an explicit scheme: `S` evaluations, the propagated solution, and, for a scheme
/// with an embedded solution `(row, divisor)`, the error estimate `|y − ŷ|∞ / divisor`.
#[inline]
pub(crate) fn explicit_step<const N: usize, const S: usize, Sys: OdeSystem<N>>(
    tab: &Tableau<S>,
    embedded: Option<(Row, f64)>,
    sys: &mut Sys,
    t: f64,
    y: &mut [f64; N],
    dt: f64,
) -> StepOutcome {
    let k1 = sys.rhs(t, y);
    let k = tab.stages(sys, t, y, dt, &k1);
    let other = embedded.map(|(row, divisor)| (combine_row(y, dt, row, &k), divisor));
    *y = tab.solution(y, dt, &k);
    StepOutcome {
        rhs_evaluations: S as u32,
        local_error_estimate: other.map(|(y_hat, divisor)| max_abs_diff(y, &y_hat) / divisor),
    }
}

/// The [`StepRule`](super::StepRule) of an explicit scheme `$rule`: [`explicit_step`] with its
/// tableau and embedded solution.
macro_rules! explicit_step_rule {
    ($rule:ty, $tableau:expr, $embedded:expr) => {
        impl<const N: usize> $crate::integrate::StepRule<N> for $rule {
            fn advance<S: $crate::integrate::OdeSystem<N>>(
                &mut self,
                sys: &mut S,
                t: f64,
                y: &mut [f64; N],
                dt: f64,
            ) -> $crate::integrate::StepOutcome {
                $crate::integrate::tableau::explicit_step(&$tableau, $embedded, sys, t, y, dt)
            }
        }
    };
}
pub(crate) use explicit_step_rule;

/// Heun's method, PCE (MODEL.md "Integrators"): Euler predictor, trapezoidal corrector.
pub(crate) const HEUN: Tableau<2> = Tableau {
    nodes: [(0.0, 1.0), (1.0, 1.0)],
    a: [&[], &[(0, 1.0)]],
    b: &[(0, 0.5), (1, 0.5)],
};

/// The classical Runge–Kutta method (Kutta 1901; HNW 1993, Table II.1.1).
pub(crate) const RK4: Tableau<4> = Tableau {
    nodes: [(0.0, 1.0), (1.0, 2.0), (1.0, 2.0), (1.0, 1.0)],
    a: [&[], &[(0, 0.5)], &[(1, 0.5)], &[(2, 1.0)]],
    b: &[
        (0, 1.0 / 6.0),
        (1, 2.0 / 6.0),
        (2, 2.0 / 6.0),
        (3, 1.0 / 6.0),
    ],
};

/// Runge–Kutta–Merson (Merson 1957; HNW 1993, §II.4, Table 4.1), 4th-order solution. Its
/// fifth stage is taken at the 3rd-order solution, row [`MERSON_THIRD_ORDER`].
pub(crate) const MERSON: Tableau<5> = Tableau {
    nodes: [(0.0, 1.0), (1.0, 3.0), (1.0, 3.0), (1.0, 2.0), (1.0, 1.0)],
    a: [
        &[],
        &[(0, 1.0 / 3.0)],
        &[(0, 1.0 / 6.0), (1, 1.0 / 6.0)],
        &[(0, 1.0 / 8.0), (2, 3.0 / 8.0)],
        MERSON_THIRD_ORDER,
    ],
    b: &[(0, 1.0 / 6.0), (3, 4.0 / 6.0), (4, 1.0 / 6.0)],
};

/// Merson's 3rd-order solution `ŷ = y + h/2 (k₁ − 3k₃ + 4k₄)`, also his fifth stage's point.
pub(crate) const MERSON_THIRD_ORDER: Row = &[(0, 0.5), (2, -1.5), (3, 2.0)];

/// Runge–Kutta–Fehlberg 4(5) (Fehlberg 1969; HNW 1993, §II.4, Table 4.3), 4th-order solution
/// propagated; [`FEHLBERG_FIFTH_ORDER`] is the embedded 5th-order one.
pub(crate) const FEHLBERG: Tableau<6> = Tableau {
    nodes: [
        (0.0, 1.0),
        (1.0, 4.0),
        (3.0, 8.0),
        (12.0, 13.0),
        (1.0, 1.0),
        (1.0, 2.0),
    ],
    a: [
        &[],
        &[(0, 1.0 / 4.0)],
        &[(0, 3.0 / 32.0), (1, 9.0 / 32.0)],
        &[
            (0, 1932.0 / 2197.0),
            (1, -7200.0 / 2197.0),
            (2, 7296.0 / 2197.0),
        ],
        &[
            (0, 439.0 / 216.0),
            (1, -8.0),
            (2, 3680.0 / 513.0),
            (3, -845.0 / 4104.0),
        ],
        &[
            (0, -8.0 / 27.0),
            (1, 2.0),
            (2, -3544.0 / 2565.0),
            (3, 1859.0 / 4104.0),
            (4, -11.0 / 40.0),
        ],
    ],
    b: &[
        (0, 25.0 / 216.0),
        (2, 1408.0 / 2565.0),
        (3, 2197.0 / 4104.0),
        (4, -1.0 / 5.0),
    ],
};

/// Fehlberg's embedded 5th-order weights `b̂`.
pub(crate) const FEHLBERG_FIFTH_ORDER: Row = &[
    (0, 16.0 / 135.0),
    (2, 6656.0 / 12825.0),
    (3, 28561.0 / 56430.0),
    (4, -9.0 / 50.0),
    (5, 2.0 / 55.0),
];

/// Dormand–Prince 5(4) (Dormand & Prince 1980; HNW 1993, §II.5, Table 5.2) with its seventh,
/// first-same-as-last stage: row 7 of `A` is `b`, so `k₇ = f(t + h, y₅)` is the next step's `k₁`.
pub(crate) const DORMAND_PRINCE: Tableau<7> = Tableau {
    nodes: [
        (0.0, 1.0),
        (1.0, 5.0),
        (3.0, 10.0),
        (4.0, 5.0),
        (8.0, 9.0),
        (1.0, 1.0),
        (1.0, 1.0),
    ],
    a: [
        &[],
        &[(0, 1.0 / 5.0)],
        &[(0, 3.0 / 40.0), (1, 9.0 / 40.0)],
        &[(0, 44.0 / 45.0), (1, -56.0 / 15.0), (2, 32.0 / 9.0)],
        &[
            (0, 19372.0 / 6561.0),
            (1, -25360.0 / 2187.0),
            (2, 64448.0 / 6561.0),
            (3, -212.0 / 729.0),
        ],
        &[
            (0, 9017.0 / 3168.0),
            (1, -355.0 / 33.0),
            (2, 46732.0 / 5247.0),
            (3, 49.0 / 176.0),
            (4, -5103.0 / 18656.0),
        ],
        DORMAND_PRINCE_FIFTH_ORDER,
    ],
    b: DORMAND_PRINCE_FIFTH_ORDER,
};

/// Dormand–Prince's 5th-order weights `b₅` (also row 7 of its `A`).
const DORMAND_PRINCE_FIFTH_ORDER: Row = &[
    (0, 35.0 / 384.0),
    (2, 500.0 / 1113.0),
    (3, 125.0 / 192.0),
    (4, -2187.0 / 6784.0),
    (5, 11.0 / 84.0),
];

/// `e = b₅ − b₄` with b₄ = (5179/57600, 0, 7571/16695, 393/640, −92097/339200, 187/2100, 1/40):
/// the embedded error `y₅ − y₄ = h Σ eⱼ kⱼ`.
pub(crate) const DORMAND_PRINCE_ERROR: Row = &[
    (0, 71.0 / 57600.0),
    (2, -71.0 / 16695.0),
    (3, 71.0 / 1920.0),
    (4, -17253.0 / 339200.0),
    (5, 22.0 / 525.0),
    (6, -1.0 / 40.0),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Row sums of A equal the nodes and b sums to 1 (consistency, HNW 1993 eq. II.1.9), to
    /// the round-off of a few additions of the rounded coefficients.
    const CONSISTENCY_TOL: f64 = 1e-14;

    fn check<const S: usize>(name: &str, tab: &Tableau<S>) {
        for i in 0..S {
            let (num, den) = tab.nodes[i];
            let sum: f64 = tab.a[i].iter().map(|&(_, c)| c).sum();
            assert!((sum - num / den).abs() < CONSISTENCY_TOL, "{name} row {i}");
            assert!(tab.a[i].iter().all(|&(j, _)| j < i), "{name}: explicit");
            assert!(tab.a[i].windows(2).all(|w| w[0].0 < w[1].0));
        }
        let b: f64 = tab.b.iter().map(|&(_, c)| c).sum();
        assert!((b - 1.0).abs() < CONSISTENCY_TOL, "{name}: Σb = {b}");
    }

    #[test]
    fn every_tableau_is_explicit_and_consistent() {
        check("heun", &HEUN);
        check("rk4", &RK4);
        check("merson", &MERSON);
        check("fehlberg", &FEHLBERG);
        check("dormand-prince", &DORMAND_PRINCE);
        for (name, row) in [
            ("merson ŷ", MERSON_THIRD_ORDER),
            ("fehlberg ŷ", FEHLBERG_FIFTH_ORDER),
        ] {
            let s: f64 = row.iter().map(|&(_, c)| c).sum();
            assert!((s - 1.0).abs() < CONSISTENCY_TOL, "{name}");
        }
        let e: f64 = DORMAND_PRINCE_ERROR.iter().map(|&(_, c)| c).sum();
        assert!(e.abs() < CONSISTENCY_TOL, "Σe = {e}");
    }
}
