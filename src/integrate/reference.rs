//! Reference ODE problems with closed-form solutions, for testing integrators.
//!
//! Each problem carries its right-hand side, initial condition, time span, exact solution and
//! a coarse step size from which halving sequences stay in every fixed-step scheme's
//! asymptotic range. Usable by any test in the crate (the simulator's state has N = 4, like
//! [`two_oscillators`]).

/// A test problem `y' = f(t, y)`, `y(t₀) = y₀`, with exact solution `y(t)` on `[t₀, t_end]`.
#[derive(Clone, Copy, Debug)]
pub struct ReferenceProblem<const N: usize> {
    /// Short identifier for test messages.
    pub name: &'static str,
    /// The right-hand side `f(t, y)`; a `fn` pointer implements [`super::OdeSystem`].
    pub rhs: fn(f64, &[f64; N]) -> [f64; N],
    /// The closed-form solution `y(t)`.
    pub exact: fn(f64) -> [f64; N],
    /// Initial state `y(t₀)` (equal to `exact(t₀)`).
    pub y0: [f64; N],
    /// Start time (s).
    pub t0_s: f64,
    /// End time (s).
    pub t_end_s: f64,
    /// Coarsest step (s) of an order study: it divides the span into a whole number of steps,
    /// and it and its halvings lie in the asymptotic range of all five fixed-step schemes
    /// (observed orders within 0.2 of nominal).
    pub dt_coarse_s: f64,
}

/// Decay rate λ of [`exponential_decay`] (1/s).
const DECAY_RATE: f64 = 0.8;

fn decay_rhs(_t: f64, y: &[f64; 1]) -> [f64; 1] {
    [-DECAY_RATE * y[0]]
}

fn decay_exact(t: f64) -> [f64; 1] {
    [(-DECAY_RATE * t).exp()]
}

/// `y' = −λy`, `y(0) = 1`: `y = e^{−λt}`, λ = 0.8 /s, t ∈ [0, 5] s. Linear, autonomous.
pub fn exponential_decay() -> ReferenceProblem<1> {
    ReferenceProblem {
        name: "exponential decay",
        rhs: decay_rhs,
        exact: decay_exact,
        y0: decay_exact(0.0),
        t0_s: 0.0,
        t_end_s: 5.0,
        dt_coarse_s: 0.125,
    }
}

/// Natural frequencies of [`two_oscillators`] (rad/s): heave-like and pitch-like.
const OMEGA_1: f64 = 1.0;
const OMEGA_2: f64 = 2.5;
/// Initial displacements and velocities of [`two_oscillators`].
const X1_0: f64 = 1.0;
const X2_0: f64 = 0.5;
const V1_0: f64 = 0.0;
const V2_0: f64 = 1.0;

fn oscillators_rhs(_t: f64, y: &[f64; 4]) -> [f64; 4] {
    [
        y[2],
        y[3],
        -OMEGA_1 * OMEGA_1 * y[0],
        -OMEGA_2 * OMEGA_2 * y[1],
    ]
}

fn oscillators_exact(t: f64) -> [f64; 4] {
    let (s1, c1) = (OMEGA_1 * t).sin_cos();
    let (s2, c2) = (OMEGA_2 * t).sin_cos();
    [
        X1_0 * c1 + V1_0 / OMEGA_1 * s1,
        X2_0 * c2 + V2_0 / OMEGA_2 * s2,
        -X1_0 * OMEGA_1 * s1 + V1_0 * c1,
        -X2_0 * OMEGA_2 * s2 + V2_0 * c2,
    ]
}

/// Two uncoupled undamped oscillators `ẍᵢ = −ωᵢ² xᵢ` in the simulator's state layout
/// `[x₁, x₂, ẋ₁, ẋ₂]`, ω₁ = 1 rad/s, ω₂ = 2.5 rad/s, t ∈ [0, 10] s:
/// `xᵢ = xᵢ₀ cos ωᵢt + (vᵢ₀/ωᵢ) sin ωᵢt`.
pub fn two_oscillators() -> ReferenceProblem<4> {
    ReferenceProblem {
        name: "two oscillators",
        rhs: oscillators_rhs,
        exact: oscillators_exact,
        y0: [X1_0, X2_0, V1_0, V2_0],
        t0_s: 0.0,
        t_end_s: 10.0,
        dt_coarse_s: 0.05,
    }
}

/// Parameters of [`damped_forced_oscillator`]: natural frequency ω (rad/s), damping ratio ζ,
/// forcing frequency Ω (rad/s), forcing amplitude per unit mass F (m/s²), x₀ (m), v₀ (m/s).
const DF_OMEGA: f64 = 2.0;
const DF_ZETA: f64 = 0.1;
const DF_FORCING_OMEGA: f64 = 3.0;
const DF_FORCE: f64 = 1.0;
const DF_X0: f64 = 1.0;
const DF_V0: f64 = 0.0;

fn damped_forced_rhs(t: f64, y: &[f64; 2]) -> [f64; 2] {
    let acceleration = DF_FORCE * (DF_FORCING_OMEGA * t).cos()
        - 2.0 * DF_ZETA * DF_OMEGA * y[1]
        - DF_OMEGA * DF_OMEGA * y[0];
    [y[1], acceleration]
}

fn damped_forced_exact(t: f64) -> [f64; 2] {
    let (w, z, wf) = (DF_OMEGA, DF_ZETA, DF_FORCING_OMEGA);
    // Steady particular solution A cos Ωt + B sin Ωt.
    let detuning = w * w - wf * wf;
    let damping = 2.0 * z * w * wf;
    let denominator = detuning * detuning + damping * damping;
    let a = DF_FORCE * detuning / denominator;
    let b = DF_FORCE * damping / denominator;
    // Transient e^{−ζωt}(C₁ cos ω_d t + C₂ sin ω_d t) matching x(0), ẋ(0).
    let wd = w * (1.0 - z * z).sqrt();
    let c1 = DF_X0 - a;
    let c2 = (DF_V0 - b * wf + z * w * c1) / wd;
    let decay = (-z * w * t).exp();
    let (sd, cd) = (wd * t).sin_cos();
    let (sf, cf) = (wf * t).sin_cos();
    let x = decay * (c1 * cd + c2 * sd) + a * cf + b * sf;
    let v = decay * ((-z * w * c1 + wd * c2) * cd + (-z * w * c2 - wd * c1) * sd)
        + wf * (-a * sf + b * cf);
    [x, v]
}

/// `ẍ + 2ζωẋ + ω²x = F cos Ωt`, ω = 2 rad/s, ζ = 0.1, Ω = 3 rad/s, F = 1 m/s², x(0) = 1 m,
/// ẋ(0) = 0, t ∈ [0, 10] s, state `[x, ẋ]`. Exact: the steady response
/// `(F/D)[(ω²−Ω²) cos Ωt + 2ζωΩ sin Ωt]`, `D = (ω²−Ω²)² + (2ζωΩ)²`, plus the decaying
/// transient `e^{−ζωt}(C₁ cos ω_d t + C₂ sin ω_d t)`, `ω_d = ω√(1−ζ²)`, fitted to x(0), ẋ(0).
/// Linear with time-dependent forcing.
pub fn damped_forced_oscillator() -> ReferenceProblem<2> {
    ReferenceProblem {
        name: "damped forced oscillator",
        rhs: damped_forced_rhs,
        exact: damped_forced_exact,
        y0: [DF_X0, DF_V0],
        t0_s: 0.0,
        t_end_s: 10.0,
        dt_coarse_s: 0.05,
    }
}

fn riccati_rhs(_t: f64, y: &[f64; 1]) -> [f64; 1] {
    [-y[0] * y[0]]
}

fn riccati_exact(t: f64) -> [f64; 1] {
    [1.0 / (1.0 + t)]
}

/// `y' = −y²`, `y(0) = 1`: `y = 1/(1+t)`, t ∈ [0, 5] s. Nonlinear, autonomous.
pub fn quadratic_decay() -> ReferenceProblem<1> {
    ReferenceProblem {
        name: "quadratic decay",
        rhs: riccati_rhs,
        exact: riccati_exact,
        y0: riccati_exact(0.0),
        t0_s: 0.0,
        t_end_s: 5.0,
        dt_coarse_s: 0.0625,
    }
}

fn time_dependent_rhs(t: f64, y: &[f64; 1]) -> [f64; 1] {
    [-2.0 * t * y[0] * y[0]]
}

fn time_dependent_exact(t: f64) -> [f64; 1] {
    [1.0 / (1.0 + t * t)]
}

/// `y' = −2t y²`, `y(0) = 1`: `y = 1/(1+t²)`, t ∈ [0, 3] s. Nonlinear and time-dependent.
pub fn time_dependent_quadratic() -> ReferenceProblem<1> {
    ReferenceProblem {
        name: "time-dependent quadratic",
        rhs: time_dependent_rhs,
        exact: time_dependent_exact,
        y0: time_dependent_exact(0.0),
        t0_s: 0.0,
        t_end_s: 3.0,
        dt_coarse_s: 0.05,
    }
}

/// The one-state reference problems.
pub fn scalar_problems() -> [ReferenceProblem<1>; 3] {
    [
        exponential_decay(),
        quadratic_decay(),
        time_dependent_quadratic(),
    ]
}

/// Time (s) at which [`finite_time_blowup`]'s solution becomes infinite.
pub const BLOW_UP_TIME_S: f64 = 1.0;

fn blowup_rhs(_t: f64, y: &[f64; 1]) -> [f64; 1] {
    [y[0] * y[0]]
}

fn blowup_exact(t: f64) -> [f64; 1] {
    [1.0 / (BLOW_UP_TIME_S - t)]
}

/// `y' = y²`, `y(0) = 1`: `y = 1/(1−t)`, infinite at t = [`BLOW_UP_TIME_S`]. The span
/// [0, 2] s runs past the singularity on purpose: an error-controlled integrator must give up
/// (step size too small) near t = 1 s rather than step across it. `exact` is meaningful only
/// for t < 1 s; `dt_coarse_s` is not meant for order studies here.
pub fn finite_time_blowup() -> ReferenceProblem<1> {
    ReferenceProblem {
        name: "finite-time blow-up",
        rhs: blowup_rhs,
        exact: blowup_exact,
        y0: blowup_exact(0.0),
        t0_s: 0.0,
        t_end_s: 2.0,
        dt_coarse_s: 0.01,
    }
}
