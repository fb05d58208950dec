//! Savitsky's (1964) empirical fits, one function per formula. The beam Froude number, the
//! ITTC-1957 line and the friction lever are the model's own ([`crate::units::beam_froude`],
//! [`crate::dynamics::friction::ittc57`], [`crate::hull::friction_lever_m`]).
//!
//! Every argument is SI and radians. Savitsky fitted his lift relations with the trim τ and the
//! deadrise β **in degrees**, so the functions below convert to degrees internally, only where a
//! fit demands it; nothing in degrees crosses this module's boundary. Formulas as stated in
//! MODEL.md, section "Calm-water comparison: Savitsky (1964)" (Savitsky, D., "Hydrodynamic design
//! of planing hulls", Marine Technology 1(1), 1964).

use std::f64::consts::PI;

/// Maximum iterations of the safeguarded Newton solves; each halves its bracket at worst, so
/// 200 is far more than the ~1100 binary exponents an f64 bracket can span once doubling found it.
const MAX_ITERATIONS: usize = 200;

/// Lift coefficient of the loaded hull, `C_Lβ = Δ / (½ ρ U0² B²)` (MODEL.md).
pub fn lift_coefficient_from_load(
    weight_n: f64,
    density_kg_m3: f64,
    speed_m_s: f64,
    beam_m: f64,
) -> f64 {
    weight_n / (0.5 * density_kg_m3 * speed_m_s * speed_m_s * beam_m * beam_m)
}

/// Deadrise correction `C_Lβ = C_L0 − 0.0065 β C_L0^0.6`, β in degrees inside the fit
/// (MODEL.md, Savitsky 1964). At β = 0 it returns `C_L0` unchanged.
pub fn lift_coefficient_deadrise(c_l0: f64, deadrise_rad: f64) -> f64 {
    c_l0 - 0.0065 * deadrise_rad.to_degrees() * c_l0.powf(0.6)
}

/// Invert [`lift_coefficient_deadrise`] for `C_L0 > 0` given `C_Lβ > 0`.
///
/// `g(x) = x − a x^0.6` (a = 0.0065 β°) is negative on `(0, a^2.5)`, zero at `a^2.5`, and convex
/// and increasing beyond its minimum, so for `C_Lβ > 0` the positive root is unique and lies
/// above `a^2.5`; a safeguarded Newton iteration on that bracket finds it to rounding.
/// Returns `None` only if `C_Lβ` is not positive and finite.
pub fn zero_deadrise_lift_from_c_l_beta(c_l_beta: f64, deadrise_rad: f64) -> Option<f64> {
    if !(c_l_beta.is_finite() && c_l_beta > 0.0) {
        return None;
    }
    let a = 0.0065 * deadrise_rad.to_degrees();
    let g = |x: f64| {
        let x06 = x.powf(0.6);
        (
            x - a * x06 - c_l_beta,
            1.0 - 0.6 * a * x06 / x.max(f64::MIN_POSITIVE),
        )
    };
    let lo = if a > 0.0 { a.powf(2.5) } else { 0.0 };
    solve_increasing(g, lo, (lo + c_l_beta).max(f64::MIN_POSITIVE))
}

/// Zero-deadrise lift `C_L0 = τ^1.1 (0.012 λ_w^0.5 + 0.0055 λ_w^2.5 / C_v²)`, τ in degrees
/// inside the fit, λ_w the mean wetted length over beam (MODEL.md, Savitsky 1964).
pub fn zero_deadrise_lift(trim_rad: f64, lambda_w: f64, beam_froude: f64) -> f64 {
    trim_rad.to_degrees().powf(1.1)
        * (0.012 * lambda_w.sqrt() + 0.0055 * lambda_w.powf(2.5) / (beam_froude * beam_froude))
}

/// Invert [`zero_deadrise_lift`] for λ_w given `C_L0 > 0`, τ > 0 and `C_v > 0`.
///
/// In `s = √λ_w` the relation is the polynomial `τ^1.1 (0.012 s + 0.0055 s⁵ / C_v²)`, zero at
/// s = 0 and convex increasing for s > 0, so the root is unique; safeguarded Newton on a bracket
/// grown by doubling finds it to rounding. Returns `None` for non-positive or non-finite input.
pub fn wetted_length_ratio(c_l0: f64, trim_rad: f64, beam_froude: f64) -> Option<f64> {
    let t11 = trim_rad.to_degrees().powf(1.1);
    if !(c_l0.is_finite() && c_l0 > 0.0 && t11.is_finite() && t11 > 0.0 && beam_froude > 0.0) {
        return None;
    }
    let k = 0.0055 / (beam_froude * beam_froude);
    let f = |s: f64| {
        let s4 = s * s * s * s;
        (
            t11 * (0.012 * s + k * s4 * s) - c_l0,
            t11 * (0.012 + 5.0 * k * s4),
        )
    };
    solve_increasing(f, 0.0, 1.0).map(|s| s * s)
}

/// Centre of pressure forward of the transom,
/// `l_p = λ_w B (0.75 − 1 / (5.21 C_v² / λ_w² + 2.39))` (MODEL.md, Savitsky 1964).
pub fn centre_of_pressure_m(lambda_w: f64, beam_froude: f64, beam_m: f64) -> f64 {
    let cv2 = beam_froude * beam_froude;
    lambda_w * beam_m * (0.75 - 1.0 / (5.21 * cv2 / (lambda_w * lambda_w) + 2.39))
}

/// Keel and chine wetted lengths `(L_k, L_c)` from `L_k − L_c = B tanβ / (π tanτ)` and
/// `λ_w B = (L_k + L_c) / 2` (MODEL.md, Savitsky 1964).
pub fn keel_and_chine_wetted_m(
    lambda_w: f64,
    beam_m: f64,
    deadrise_rad: f64,
    trim_rad: f64,
) -> (f64, f64) {
    let half_difference = beam_m * deadrise_rad.tan() / (2.0 * PI * trim_rad.tan());
    let mean = lambda_w * beam_m;
    (mean + half_difference, mean - half_difference)
}

/// Square of the mean-bottom-velocity ratio, `(V_1/U0)² =
/// 1 − (0.012 λ_w^0.5 τ^1.1 − 0.0065 β (0.012 λ_w^0.5 τ^1.1)^0.6) / (λ_w cosτ)`, τ and β in
/// degrees inside the fit (MODEL.md, Savitsky 1964). Outside the fit's domain this can be ≤ 0,
/// where V_1 is undefined; the caller decides.
pub fn bottom_velocity_ratio_squared(lambda_w: f64, trim_rad: f64, deadrise_rad: f64) -> f64 {
    let c = 0.012 * lambda_w.sqrt() * trim_rad.to_degrees().powf(1.1);
    let excess = c - 0.0065 * deadrise_rad.to_degrees() * c.powf(0.6);
    1.0 - excess / (lambda_w * trim_rad.cos())
}

/// Root of an increasing function `f` (returning value and derivative) with `f(lo) ≤ 0`.
/// `hi` is doubled until `f(hi) > 0`, then safeguarded Newton (bisection whenever the Newton
/// step leaves the bracket) runs until the bracket closes to adjacent floats or `f = 0`.
fn solve_increasing(f: impl Fn(f64) -> (f64, f64), mut lo: f64, mut hi: f64) -> Option<f64> {
    let mut grown = 0;
    while f(hi).0 <= 0.0 {
        lo = hi;
        hi *= 2.0;
        grown += 1;
        if grown > 1100 || !hi.is_finite() {
            return None;
        }
    }
    let mut x = hi;
    for _ in 0..MAX_ITERATIONS {
        let (fx, dfx) = f(x);
        if fx == 0.0 {
            return Some(x);
        }
        if fx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            // Bracket is two adjacent floats: return the better end.
            return Some(if f(lo).0.abs() < f(hi).0.abs() {
                lo
            } else {
                hi
            });
        }
        let step = fx / dfx;
        let newton = x - step;
        if newton > lo && newton < hi && newton.is_finite() {
            if step.abs() <= 4.0 * f64::EPSILON * newton.abs() {
                return Some(newton);
            }
            x = newton;
        } else {
            x = mid;
        }
    }
    Some(x)
}
