//! Time integrators for first-order ODE systems `y' = f(t, y)` with a small fixed-size state.
//!
//! The simulator's state is `[z_G, θ, ż_G, θ̇]` (depth of G, down; pitch, bow up; their rates),
//! so every integrator here is generic over the state length `N` with `[f64; N]` arrays and
//! makes no heap allocation per step.
//!
//! Fixed-step schemes (MODEL.md "Integrators"; the seed compares these five), one file each
//! behind the [`StepRule`] trait and selected at run time through [`FixedStepper`]:
//!
//! | [`Scheme`] | file | method | order | f per step |
//! |---|---|---|---|---|
//! | `pce` | `pce.rs` | Euler predictor + trapezoidal corrector (Heun) | 2 | 2 |
//! | `pca` | `pca.rs` | Adams–Bashforth 4 / Adams–Moulton 4, PECE, RK4 start | 4 | 2 (after start-up) |
//! | `rk4` | `rk4.rs` | classical Runge–Kutta | 4 | 4 |
//! | `rkm` | `rkm.rs` | Runge–Kutta–Merson, 4th-order solution propagated | 4 | 5 |
//! | `rkf` | `rkf.rs` | Runge–Kutta–Fehlberg 4(5), 4th-order solution propagated | 4 | 6 |
//!
//! The explicit Runge–Kutta schemes (PCE, RK4, RKM, RKF and Dormand–Prince) are Butcher
//! tableaus in `tableau.rs` evaluated by one stage driver there; their files hold the
//! [`StepRule`] and what is particular to each (the propagated solution, the error estimate).
//!
//! An adaptive Dormand–Prince 5(4) integrator with error control ([`AdaptiveStepper`],
//! `adaptive.rs`) is the "natural step beyond the seed" MODEL.md names; as [`Scheme::Dopri`]
//! (`dopri`) a time march runs it with error control (`simulate::march_with`), and a
//! [`FixedStepper`] runs its 5th-order formula at a fixed step (6 f per step, FSAL).
//!
//! [`reference`](mod@reference) holds reference problems with closed-form solutions; the tests run every
//! scheme through every problem and check the observed order of accuracy.

mod adaptive;
mod fixed;
mod pca;
mod pce;
pub mod reference;
mod rk4;
mod rkf;
mod rkm;
mod scheme;
mod tableau;

#[cfg(test)]
mod tests;

pub use adaptive::{AdaptiveError, AdaptiveSettings, AdaptiveStats, AdaptiveStepper};
pub use fixed::FixedStepper;
pub use pca::Pca;
pub use pce::Pce;
pub use rk4::Rk4;
pub use rkf::Rkf;
pub use rkm::Rkm;
pub use scheme::{Scheme, UnknownScheme};

/// A first-order ODE system `y' = f(t, y)`.
///
/// Implemented for every `FnMut(f64, &[f64; N]) -> [f64; N]` closure; a struct holding
/// model data can implement it directly (`&mut self` lets it keep caches or counters).
pub trait OdeSystem<const N: usize> {
    /// The derivative `f(t, y)`; `t` in seconds, `y` in the system's own units.
    fn rhs(&mut self, t: f64, y: &[f64; N]) -> [f64; N];
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
{
    fn rhs(&mut self, t: f64, y: &[f64; N]) -> [f64; N] {
        self(t, y)
    }
}

/// What one step of a [`StepRule`] did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    /// Right-hand-side evaluations made during the step.
    pub rhs_evaluations: u32,
    /// Max-norm of the scheme's embedded local error estimate, for the schemes that carry one
    /// (RKM, RKF); `None` otherwise.
    pub local_error_estimate: Option<f64>,
}

/// One fixed-step integration scheme: the rule that advances `y` from `t` to `t + dt`.
///
/// Single-step rules are stateless; a multistep rule (PCA) keeps its history in `self` and
/// must detect when the caller did not continue from where its last step ended.
pub trait StepRule<const N: usize> {
    /// Advance `y` in place from `t` to `t + dt` (seconds).
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &mut [f64; N],
        dt: f64,
    ) -> StepOutcome;

    /// Forget any multistep history; a no-op for single-step rules.
    fn reset(&mut self) {}
}

/// `y + h Σ cᵢ kᵢ`: the stage and update sums of every Runge–Kutta-type formula here.
#[inline]
pub(crate) fn combine<const N: usize>(
    y: &[f64; N],
    h: f64,
    terms: &[(f64, &[f64; N])],
) -> [f64; N] {
    let mut out = *y;
    for (c, k) in terms {
        let hc = h * c;
        for (o, ki) in out.iter_mut().zip(k.iter()) {
            *o += hc * ki;
        }
    }
    out
}

/// Max-norm `maxᵢ |aᵢ − bᵢ|`; NaN if any difference is NaN (so a failed step is never
/// mistaken for an accurate one).
#[inline]
pub(crate) fn max_abs_diff<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    let mut m = 0.0_f64;
    for (x, y) in a.iter().zip(b.iter()) {
        let d = (x - y).abs();
        if d.is_nan() {
            return f64::NAN;
        }
        m = m.max(d);
    }
    m
}
