//! The linearised heave–pitch system at the calm running attitude: its Jacobian, stability
//! derivatives, eigenvalues, modes and the verdict they give.
//!
//! The equations of motion (MODEL.md, "Totals, friction and the equations of motion") are
//! `𝐌(y) ẍ = R(y)` with `x = (z_G, θ)`, the 2×2 mass matrix 𝐌 (body mass and inertia plus the
//! added-inertia integrals C_A, C_D, C_N) and the right-hand sides `R = (R_z, R_θ)` holding
//! everything but the accelerations. At the steady attitude `R = 0`, so the derivative of
//! `ẍ = 𝐌⁻¹ R` is exactly `𝐌⁻¹ ∂R/∂y` (the term `∂𝐌⁻¹ R` vanishes), and the Jacobian of the
//! state `y = (z_G, θ, ż_G, θ̇)` is
//!
//! ```text
//! J = [ 0        I       ]        𝐌 = [ M + C_A cos²θ   −C_D cosθ ]
//!     [ 𝐌⁻¹ ∂R/∂x  𝐌⁻¹ ∂R/∂ẋ ],         [ −C_D cosθ      I_yy + C_N ]
//! ```
//!
//! `∂R/∂y` are the stability derivatives `Z_z, Z_θ, Z_ż, Z_θ̇, M_z, M_θ, M_ż, M_θ̇`, found by
//! central differences ([`super::jacobian`]); the added-inertia derivatives are read off 𝐌:
//! `Z_z̈ = −C_A cos²θ`, `Z_θ̈ = M_z̈ = C_D cosθ`, `M_θ̈ = −C_N`.
//!
//! **Non-dimensional form.** The SNAME (1950) prime system (*Nomenclature for treating the
//! motion of a submerged body through a fluid*, Technical and Research Bulletin 1-5) with the
//! speed U and, as reference length, the beam B (planing coefficients C_Lβ and C_v are
//! beam-based, Savitsky 1964): forces over ½ρU²B², moments over ½ρU²B³, lengths over B, time
//! over B/U, masses over ½ρB³, inertias over ½ρB⁵. So `Z_z' = Z_z / (½ρU²B)`,
//! `Z_θ' = Z_θ / (½ρU²B²)`, `Z_ż' = Z_ż / (½ρUB²)`, `Z_θ̇' = Z_θ̇ / (½ρUB³)`,
//! `M_z' = M_z / (½ρU²B²)`, `M_θ' = M_θ / (½ρU²B³)`, `M_ż' = M_ż / (½ρUB³)`,
//! `M_θ̇' = M_θ̇ / (½ρUB⁴)`, `Z_z̈' = Z_z̈ / (½ρB³)`, `Z_θ̈' = M_z̈' = · / (½ρB⁴)`,
//! `M_θ̈' = M_θ̈ / (½ρB⁵)`.
//!
//! **Modes.** Each complex-conjugate pair `λ = σ ± iω_d` is an oscillatory mode with natural
//! frequency `ω_n = |λ|` and damping ratio `ζ = −σ/|λ|`; each real eigenvalue is a
//! non-oscillatory mode with `ω_n = |λ|`, `ζ = ±1` (the sign of −λ). A mode's heave and pitch
//! participation are the shares of its rigid-body kinetic energy,
//! `M |v_z|² / (M |v_z|² + I_yy |v_θ|²)` and the complement, from its eigenvector v.
//!
//! **Uniform strips.** With the seed's uniform strips a station switches wet as a whole when
//! the keel reaches it, so the forces are a staircase in z_G and θ: a two-point difference
//! inside one tread misses the wetted length's growth, which carries much of the heave and
//! pitch stiffness (at preset J it finds a stable 3.3 Hz mode where the march and the Gauss
//! quadrature show a growing 2.4 Hz one). The position columns of a uniform-strip case are
//! therefore the least-squares slope ([`super::jacobian::fitted_slope`]) over ±h, with h
//! chosen so that the wetted keel crosses [`STAIRCASE_STATIONS`] stations each way: the slope
//! of the staircase averaged over its steps, i.e. the linearisation the march feels. The rate
//! columns (velocities do not move the wetted length) and every column of the Gauss
//! quadrature, which places keel entry and chine wetting exactly and is smooth in the state,
//! use the ladder of central differences ([`super::jacobian`]). Chine wetting inside a section
//! changes its added-mass law (a kink, not a jump); the Gauss rule puts a piece boundary there,
//! so the kink is between nodes, never inside a piece.
//!
//! **Verdict.** `divergent` when a real eigenvalue is positive (a static instability),
//! `porpoising` when a complex pair has a positive real part (the oscillatory instability,
//! reported with its frequency ω_d/2π), otherwise `stable`. "Positive" means `σ > 10⁻⁶ |λ|`:
//! the central differences' relative error (see `relative_error`) is far below that, and a mode
//! growing slower would need 10⁵ cycles to double.

// Matrix code indexes rows and columns together; index loops read as the formulas do.
#![allow(clippy::needless_range_loop)]

use super::complex::Complex;
use super::eigen::{EigenError, EigenPair, Matrix4, eigen4};
use super::jacobian::{Jacobian, central_jacobian, fitted_slope};
use crate::dynamics::{DEPTH, DEPTH_RATE, PITCH, PITCH_RATE, PlaningModel, State};
use crate::equilibrium::Attitude;
use crate::strip::Quadrature;
use crate::waves::Wave;
use serde::{Deserialize, Serialize};

/// An eigenvalue counts as unstable when its real part exceeds this fraction of its modulus.
pub const NEUTRAL_DAMPING_RATIO: f64 = 1e-6;

/// The linear verdict on a running attitude.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EigenVerdict {
    /// Every eigenvalue in the left half-plane.
    Stable,
    /// A complex pair in the right half-plane: the heave–pitch oscillation grows.
    Porpoising,
    /// A real eigenvalue in the right half-plane: the attitude runs away without oscillating.
    Divergent,
}

impl EigenVerdict {
    pub fn is_stable(self) -> bool {
        self == EigenVerdict::Stable
    }
}

impl std::fmt::Display for EigenVerdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            EigenVerdict::Stable => "stable",
            EigenVerdict::Porpoising => "porpoising",
            EigenVerdict::Divergent => "divergent",
        })
    }
}

/// One mode of the linearised system.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// The eigenvalue (the one with Im ≥ 0 of a pair), 1/s.
    pub eigenvalue: Complex,
    /// True for a complex pair.
    pub oscillatory: bool,
    /// ω_n = |λ| (rad/s).
    pub natural_frequency_rad_s: f64,
    /// ω_d / 2π = Im λ / 2π (Hz); 0 for a real eigenvalue.
    pub damped_frequency_hz: f64,
    /// ζ = −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Shares of the mode's rigid-body kinetic energy in heave and in pitch (sum 1).
    pub heave_participation: f64,
    pub pitch_participation: f64,
    /// The eigenvector (z_G, θ, ż_G, θ̇), unit norm.
    pub eigenvector: [Complex; 4],
}

/// The stability derivatives, dimensional (SI: N, N m, m, rad, s) or in the prime system.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Derivatives {
    pub z_z: f64,
    pub z_theta: f64,
    pub z_zdot: f64,
    pub z_thetadot: f64,
    pub m_z: f64,
    pub m_theta: f64,
    pub m_zdot: f64,
    pub m_thetadot: f64,
    /// Added-inertia derivatives Z_z̈, Z_θ̈, M_z̈, M_θ̈.
    pub z_zddot: f64,
    pub z_thetaddot: f64,
    pub m_zddot: f64,
    pub m_thetaddot: f64,
}

/// The stability derivatives and their non-dimensional form.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StabilityDerivatives {
    /// Units: Z_z N/m, Z_θ N/rad, Z_ż N s/m, Z_θ̇ N s/rad, M_z N m/m, M_θ N m/rad,
    /// M_ż N m s/m, M_θ̇ N m s/rad, Z_z̈ kg, Z_θ̈ kg m, M_z̈ kg m, M_θ̈ kg m².
    pub dimensional: Derivatives,
    /// SNAME (1950) prime system on U and the beam B (module docs).
    pub prime: Derivatives,
    /// The body mass and pitch inertia in the prime system, M/(½ρB³) and I_yy/(½ρB⁵).
    pub mass_prime: f64,
    pub inertia_prime: f64,
    /// The normalisation named.
    pub nondimensionalisation: &'static str,
}

/// The linearisation at one attitude and what it says.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Linearisation {
    pub trim_rad: f64,
    pub depth_m: f64,
    /// J = ∂ẏ/∂y, row-major in (z_G, θ, ż_G, θ̇).
    pub jacobian: Matrix4,
    /// Central-difference steps (m, rad, m/s, rad/s) and their relative error estimates.
    pub fd_step: [f64; 4],
    pub fd_relative_error: [f64; 4],
    pub derivatives: StabilityDerivatives,
    /// Eigenvalues (1/s) sorted by |λ|.
    pub eigenvalues: [Complex; 4],
    /// Largest relative eigen-residual ‖Jv − λv‖/(‖J‖‖v‖).
    pub eigen_residual: f64,
    /// Modes sorted by natural frequency; oscillatory pairs count once.
    pub modes: [Option<Mode>; 4],
    pub verdict: EigenVerdict,
    /// ω_d/2π of the most unstable complex pair when porpoising (Hz).
    pub porpoising_frequency_hz: Option<f64>,
    /// The largest real part over the eigenvalues (1/s): the stability margin's sign.
    pub max_real_part_1_s: f64,
}

impl Linearisation {
    /// The modes present.
    pub fn modes(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().flatten()
    }
}

/// Why a linearisation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LinearisationError {
    #[error("linearised system at trim {trim_deg:.3}°: {source}")]
    Eigen { trim_deg: f64, source: EigenError },
}

/// The reference perturbations the difference ladder starts from: 2 % of the beam in heave,
/// 0.01 rad in pitch, and those times √(g/B) (the hull's hydrostatic frequency scale) for
/// the rates.
fn ladder_start(model: &PlaningModel) -> [f64; 4] {
    let b = model.hull.beam_m;
    let omega = (model.water.gravity_m_s2 / b).sqrt();
    let (dz, dth) = (0.02 * b, 0.01);
    [dz, dth, dz * omega, dth * omega]
}

/// Stations the wetted keel must cross each way for a uniform-strip slope.
pub const STAIRCASE_STATIONS: usize = 8;
/// Points each side of the attitude in that fitted slope.
pub const STAIRCASE_SAMPLES: usize = 64;

/// The half-width h along component `j` over which the wetted keel of `calm` at `y0` changes
/// each way by [`STAIRCASE_STATIONS`] strip widths `width_m`, or by a quarter of the wetted
/// keel when that is less (coarse strips): found by doubling or halving from `h_start`, kept
/// within `h_start/64 … 4 h_start` so the slope stays a local one.
fn staircase_span(calm: &PlaningModel, y0: &State, j: usize, h_start: f64, width_m: f64) -> f64 {
    let wetted = |y: &State| calm.evaluate_motion(0.0, y).integrals.wetted_keel_m;
    let each_way = (STAIRCASE_STATIONS as f64 * width_m).min(0.25 * wetted(y0));
    let target = 2.0 * each_way;
    let change = |h: f64| {
        let (mut yp, mut ym) = (*y0, *y0);
        yp[j] += h;
        ym[j] -= h;
        (wetted(&yp) - wetted(&ym)).abs()
    };
    let (lo, hi) = (h_start / 64.0, 4.0 * h_start);
    let mut h = h_start;
    for _ in 0..16 {
        let c = change(h);
        if c < target && h < hi {
            h = (2.0 * h).min(hi);
        } else if c > 2.0 * target && h > lo {
            h = (0.5 * h).max(lo);
        } else {
            break;
        }
    }
    h
}

/// The central-difference Jacobian of the model's own state derivative at `y0` (a check of
/// [`linearise`]; it differentiates `𝐌⁻¹ R` directly), ladder started at `h0` or the default.
pub fn state_jacobian(model: &PlaningModel, y0: &State, h0: Option<[f64; 4]>) -> Jacobian<4> {
    let calm = model.with_wave(Wave::Calm);
    let h0 = h0.unwrap_or_else(|| ladder_start(&calm));
    central_jacobian(|y| calm.derivative(0.0, y), y0, &h0)
}

/// Linearise `model` (its wave is ignored) about the calm attitude `at` (a root of the steady
/// balance), find its eigenvalues and modes, and judge it.
pub fn linearise(model: &PlaningModel, at: Attitude) -> Result<Linearisation, LinearisationError> {
    let calm = model.with_wave(Wave::Calm);
    let y0: State = [at.depth_m, at.trim_rad, 0.0, 0.0];
    let h0 = ladder_start(&calm);
    let mut dr = central_jacobian(|y| calm.residuals(0.0, y), &y0, &h0);
    if let Quadrature::Uniform(strips) = &calm.quadrature {
        // Uniform strips: the position columns by a fitted slope spanning the stations the
        // wetted keel crosses (module docs, "Uniform strips").
        for j in [DEPTH, PITCH] {
            let h = staircase_span(&calm, &y0, j, h0[j], strips.width_m());
            let col = fitted_slope(|y| calm.residuals(0.0, y), &y0, j, h, STAIRCASE_SAMPLES);
            dr.d[0][j] = col[0];
            dr.d[1][j] = col[1];
            dr.step[j] = h;
            dr.relative_error[j] = 1.0 / STAIRCASE_STATIONS as f64;
        }
    }
    let e0 = calm.evaluate(0.0, &y0);
    let mm = e0.mass_matrix;
    // 𝐌⁻¹ ∂R/∂y, column by column.
    let mut jac = [[0.0; 4]; 4];
    jac[DEPTH][DEPTH_RATE] = 1.0;
    jac[PITCH][PITCH_RATE] = 1.0;
    for j in 0..4 {
        let [a, b] = mm.solve([dr.d[0][j], dr.d[1][j]]);
        jac[DEPTH_RATE][j] = a;
        jac[PITCH_RATE][j] = b;
    }
    let ct = at.trim_rad.cos();
    let ig = &e0.integrals;
    let dim = Derivatives {
        z_z: dr.d[0][DEPTH],
        z_theta: dr.d[0][PITCH],
        z_zdot: dr.d[0][DEPTH_RATE],
        z_thetadot: dr.d[0][PITCH_RATE],
        m_z: dr.d[1][DEPTH],
        m_theta: dr.d[1][PITCH],
        m_zdot: dr.d[1][DEPTH_RATE],
        m_thetadot: dr.d[1][PITCH_RATE],
        z_zddot: -ig.c_a * ct * ct,
        z_thetaddot: ig.c_d * ct,
        m_zddot: ig.c_d * ct,
        m_thetaddot: -ig.c_n,
    };
    let derivatives = prime(&calm, dim);
    let pairs = eigen4(&jac).map_err(|source| LinearisationError::Eigen {
        trim_deg: at.trim_rad.to_degrees(),
        source,
    })?;
    let mass = calm.hull.mass_kg;
    let inertia = calm.hull.pitch_inertia_kg_m2();
    let modes = modes_of(&pairs, mass, inertia);
    let (verdict, porpoising_frequency_hz) = verdict_of(&pairs);
    Ok(Linearisation {
        trim_rad: at.trim_rad,
        depth_m: at.depth_m,
        jacobian: jac,
        fd_step: dr.step,
        fd_relative_error: dr.relative_error,
        derivatives,
        eigenvalues: pairs.map(|p| p.value),
        eigen_residual: pairs
            .iter()
            .map(|p| p.relative_residual)
            .fold(0.0, f64::max),
        modes,
        verdict,
        porpoising_frequency_hz,
        max_real_part_1_s: pairs
            .iter()
            .map(|p| p.value.re)
            .fold(f64::NEG_INFINITY, f64::max),
    })
}

/// The derivatives in the prime system on U and B.
fn prime(model: &PlaningModel, d: Derivatives) -> StabilityDerivatives {
    let rho = model.water.density_kg_m3;
    let u = model.speed_m_s;
    let b = model.hull.beam_m;
    let q = 0.5 * rho;
    let qu2 = q * u * u;
    let qu = q * u;
    let p = Derivatives {
        z_z: d.z_z / (qu2 * b),
        z_theta: d.z_theta / (qu2 * b * b),
        z_zdot: d.z_zdot / (qu * b * b),
        z_thetadot: d.z_thetadot / (qu * b.powi(3)),
        m_z: d.m_z / (qu2 * b * b),
        m_theta: d.m_theta / (qu2 * b.powi(3)),
        m_zdot: d.m_zdot / (qu * b.powi(3)),
        m_thetadot: d.m_thetadot / (qu * b.powi(4)),
        z_zddot: d.z_zddot / (q * b.powi(3)),
        z_thetaddot: d.z_thetaddot / (q * b.powi(4)),
        m_zddot: d.m_zddot / (q * b.powi(4)),
        m_thetaddot: d.m_thetaddot / (q * b.powi(5)),
    };
    StabilityDerivatives {
        dimensional: d,
        prime: p,
        mass_prime: model.hull.mass_kg / (q * b.powi(3)),
        inertia_prime: model.hull.pitch_inertia_kg_m2() / (q * b.powi(5)),
        nondimensionalisation: "SNAME (1950) prime system on speed U and beam B: force/(½ρU²B²), moment/(½ρU²B³), length/B, time/(B/U), mass/(½ρB³), inertia/(½ρB⁵)",
    }
}

/// Group eigenpairs into modes (a conjugate pair once), sorted by natural frequency.
pub fn modes_of(pairs: &[EigenPair; 4], mass_kg: f64, inertia_kg_m2: f64) -> [Option<Mode>; 4] {
    let mut out: Vec<Mode> = pairs
        .iter()
        .filter(|p| p.value.im >= 0.0)
        .map(|p| {
            let l = p.value;
            let wn = l.abs();
            let ez = mass_kg * p.vector[DEPTH].norm_sqr();
            let et = inertia_kg_m2 * p.vector[PITCH].norm_sqr();
            let total = ez + et;
            let heave = if total > 0.0 { ez / total } else { 0.5 };
            Mode {
                eigenvalue: l,
                oscillatory: l.im > 0.0,
                natural_frequency_rad_s: wn,
                damped_frequency_hz: l.im / std::f64::consts::TAU,
                damping_ratio: if wn > 0.0 { -l.re / wn } else { 0.0 },
                heave_participation: heave,
                pitch_participation: 1.0 - heave,
                eigenvector: p.vector,
            }
        })
        .collect();
    out.sort_by(|a, b| {
        a.natural_frequency_rad_s
            .total_cmp(&b.natural_frequency_rad_s)
    });
    std::array::from_fn(|i| out.get(i).copied())
}

/// The verdict of a set of eigenvalues and the frequency of the most unstable complex pair.
pub fn verdict_of(pairs: &[EigenPair; 4]) -> (EigenVerdict, Option<f64>) {
    let unstable = |l: Complex| l.re > NEUTRAL_DAMPING_RATIO * l.abs();
    if pairs.iter().any(|p| p.value.im == 0.0 && unstable(p.value)) {
        return (EigenVerdict::Divergent, None);
    }
    let worst = pairs
        .iter()
        .filter(|p| p.value.im > 0.0 && unstable(p.value))
        .max_by(|a, b| a.value.re.total_cmp(&b.value.re));
    match worst {
        Some(p) => (
            EigenVerdict::Porpoising,
            Some(p.value.im / std::f64::consts::TAU),
        ),
        None => (EigenVerdict::Stable, None),
    }
}
