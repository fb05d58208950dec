//! Analytic checks of one section (MODEL.md, "One section at body station x'"): the wedge's
//! area and added mass against their closed forms, and the analytic rates ṁ_a (time, at fixed
//! x') and ∂m_a/∂x' against finite differences of m_a itself, so that the momentum force uses
//! the true derivatives of the added mass it is built from.

use planing::hull::PrismaticHull;
use planing::model::{AddedMassCoefficient, ModelOptions};
use planing::strip::{Snapshot, section_forces};
use planing::waves::{RegularWave, Wave};
use std::f64::consts::PI;

/// Closed forms evaluated in a few operations: round-off only.
const ROUND_OFF_REL: f64 = 1e-12;
/// Central differences with step 1e-6 of smooth functions: truncation ~1e-12 relative,
/// round-off ~1e-10 relative of the added mass; 1e-6 leaves a wide margin.
const FD_REL: f64 = 1e-6;

fn hull() -> PrismaticHull {
    PrismaticHull {
        length_m: 1.15,
        beam_m: 0.23,
        deadrise_rad: 20f64.to_radians(),
        lcg_from_transom_m: 0.44,
        vcg_m: 0.06,
        mass_kg: 7.39,
        gyradius_m: 0.29235,
    }
}

fn instant<'a>(wave: &'a Wave, options: &'a ModelOptions, t: f64, y: [f64; 4]) -> Snapshot<'a> {
    let (s, c) = y[1].sin_cos();
    Snapshot {
        t_s: t,
        x_g_m: 6.0 * t,
        z_g_m: y[0],
        sin_theta: s,
        cos_theta: c,
        z_g_dot_m_s: y[2],
        theta_dot_rad_s: y[3],
        speed_m_s: 6.0,
        vcg_m: 0.06,
        density_kg_m3: 1000.0,
        gravity_m_s2: 9.81,
        wave,
        ramp: (1.0, 0.0),
        options,
    }
}

#[test]
fn added_mass_is_payne_times_the_flat_lamina_value() {
    // m_a = C_m (π/2) ρ b² with C_m = (1 − β/π)² and b = h cotβ (chine dry).
    let h = hull();
    let o = ModelOptions::default();
    let calm = Wave::Calm;
    let theta = 4f64.to_radians();
    // Put G so that station x' = 0.3 is immersed 0.02 m (below h_c = 0.0419 m).
    let x = 0.3;
    let d = 0.02 * theta.cos();
    let z = d + x * theta.sin() - 0.06 * theta.cos();
    let inst = instant(&calm, &o, 0.0, [z, theta, 0.0, 0.0]);
    let s = section_forces(&inst, &h.section_at(x), x);
    let beta = h.deadrise_rad;
    let b = 0.02 / beta.tan();
    let cm = (1.0 - beta / PI).powi(2);
    let expected = cm * 0.5 * PI * 1000.0 * b * b;
    assert!((s.immersion_m - 0.02).abs() < 1e-15);
    assert!((s.half_beam_m - b).abs() < ROUND_OFF_REL * b);
    assert!((s.added_mass_kg_m - expected).abs() < ROUND_OFF_REL * expected);
    assert!((s.area_m2 - 0.02 * 0.02 / beta.tan()).abs() < ROUND_OFF_REL * s.area_m2);
    // A constant C_m scales it exactly.
    let o2 = ModelOptions {
        added_mass_coefficient: AddedMassCoefficient::Constant(1.0),
        ..o
    };
    let inst2 = instant(&calm, &o2, 0.0, [z, theta, 0.0, 0.0]);
    let s2 = section_forces(&inst2, &h.section_at(x), x);
    assert!((s2.added_mass_kg_m - expected / cm).abs() < ROUND_OFF_REL * expected / cm);
}

#[test]
fn added_mass_rates_are_the_derivatives_of_added_mass() {
    // In a wave, with heave and pitch velocities, at a chine-dry station: ṁ_a must equal
    // d m_a/dt along the trajectory y(t) = y0 + t·ẏ at fixed x', and ∂m_a/∂x' the x' slope.
    let h = hull();
    let o = ModelOptions::default();
    let wave = Wave::Regular(RegularWave::new(0.0255, 3.45, 9.81));
    let y0 = [-0.021, 4f64.to_radians(), 0.05, 0.1];
    let ydot = [y0[2], y0[3]];
    let x = 0.1;
    let at = |t: f64, x: f64| {
        let y = [y0[0] + t * ydot[0], y0[1] + t * ydot[1], y0[2], y0[3]];
        let inst = instant(&wave, &o, 1.0 + t, y);
        section_forces(&inst, &h.section_at(x), x)
    };
    let s = at(0.0, x);
    assert!(
        s.immersion_m > 0.0 && s.immersion_m < h.chine_height_m(),
        "station must be chine-dry: h = {}",
        s.immersion_m
    );
    let dt = 1e-6;
    let fd_t = (at(dt, x).added_mass_kg_m - at(-dt, x).added_mass_kg_m) / (2.0 * dt);
    let fd_x = (at(0.0, x + dt).added_mass_kg_m - at(0.0, x - dt).added_mass_kg_m) / (2.0 * dt);
    let fd_h = (at(dt, x).immersion_m - at(-dt, x).immersion_m) / (2.0 * dt);
    let scale = s.added_mass_kg_m;
    assert!(
        (s.added_mass_rate_kg_m_s - fd_t).abs() < FD_REL * scale,
        "ṁ_a {} vs {}",
        s.added_mass_rate_kg_m_s,
        fd_t
    );
    assert!(
        (s.added_mass_slope_kg_m2 - fd_x).abs() < FD_REL * scale,
        "∂m_a/∂x' {} vs {}",
        s.added_mass_slope_kg_m2,
        fd_x
    );
    assert!(
        (s.immersion_rate_m_s - fd_h).abs() < FD_REL,
        "ḣ {} vs {}",
        s.immersion_rate_m_s,
        fd_h
    );
}

#[test]
fn wetted_chine_section_has_constant_added_mass() {
    // Once the chine is wet, b = B/2: m_a no longer changes, so ṁ_a = ∂m_a/∂x' = 0.
    let h = hull();
    let o = ModelOptions::default();
    let calm = Wave::Calm;
    let theta = 4f64.to_radians();
    let x = -0.4;
    let inst = instant(&calm, &o, 0.0, [0.0, theta, 0.1, 0.2]);
    let s = section_forces(&inst, &h.section_at(x), x);
    assert!(s.immersion_m > h.chine_height_m());
    assert_eq!(s.half_beam_m, 0.115);
    assert_eq!(s.added_mass_rate_kg_m_s, 0.0);
    assert_eq!(s.added_mass_slope_kg_m2, 0.0);
}
