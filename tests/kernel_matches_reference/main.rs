//! The optimised right-hand side must be the same physics as the
//! straightforward one. The hot path (`PlaningModel::evaluate` → `integrate`) was rewritten for
//! speed (structure of arrays over stations, wave phase advanced by rotation, dry stations
//! skipped, work shared between a step's observer evaluation and the next step's first stage,
//! stages that sum only the integrals the motion needs).
//! None of that may change a result beyond round-off. [`reference`] keeps, frozen, a plain
//! per-station evaluation of MODEL.md as the code read before the rewrite, and these tests hold
//! the library to it: every force integral C_A … C_R and total, the accelerations, and a short
//! preset-B regular-wave march.
//!
//! What a violation looks like: a dropped or doubled term, a wet station skipped, a rotation
//! that drifts, a wrong sign under an option, or a shared evaluation taken at the wrong state;
//! each moves some integral by a fraction of its terms' size, ≫ round-off.

mod bounded;
mod reference;

use planing::dynamics::{PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::integrate::Scheme;
use planing::io::presets::{preset, regular_wave};
use planing::model::{AddedMassCoefficient, CrossflowSign, Immersion, ModelOptions};
use planing::run::model_of;
use planing::simulate::march;
use planing::strip::ForceIntegrals;
use reference::N_INTEGRALS;
use std::ops::ControlFlow;

/// Agreement with the reference, relative to each result's first-order round-off bound m (in
/// units of ε; see `bounded.rs`): m is the size of what a result was computed from, a few
/// times |value| where nothing cancels. Either path's round-off is about ε m; the optimised
/// path arranges the same formulas differently (hoisted constants, 1/cosθ, sums by lane, the
/// phase by rotation, re-anchored every 1024 stations), which changes round-off, not its size.
/// Observed: at most 5e-15 m (2500 stations). 1e-12 m leaves a margin of two hundred; a phase
/// step off by 1e-9, or any dropped term, fails it.
const REL_TOL: f64 = 1e-12;

fn as_array(f: &ForceIntegrals) -> [f64; N_INTEGRALS] {
    [
        f.c_a,
        f.c_b,
        f.c_c,
        f.c_d,
        f.c_e,
        f.c_f,
        f.c_g,
        f.c_h,
        f.c_k,
        f.c_m,
        f.c_n,
        f.c_o,
        f.c_p,
        f.c_q,
        f.c_r,
        f.f_h_no_accel_n,
        f.m_h_no_accel_n_m,
        f.f_cfd_n,
        f.m_cfd_n_m,
        f.f_b_n,
        f.m_b_n_m,
        f.volume_m3,
        f.wetted_area_m2,
        f.wetted_keel_m,
    ]
}

const NAMES: [&str; N_INTEGRALS] = [
    "c_a",
    "c_b",
    "c_c",
    "c_d",
    "c_e",
    "c_f",
    "c_g",
    "c_h",
    "c_k",
    "c_m",
    "c_n",
    "c_o",
    "c_p",
    "c_q",
    "c_r",
    "f_h_no_accel",
    "m_h_known",
    "f_cfd",
    "m_cfd",
    "f_b",
    "m_b",
    "volume",
    "wetted_area",
    "wetted_keel",
];

/// Preset B with `sections` stations, in the seed's wave (λ/L 3, H/B 0.111) or calm.
fn preset_b(sections: usize, waves: bool, options: ModelOptions) -> PlaningModel {
    let mut file = preset("fridsma-b").unwrap();
    if waves {
        file.wave = Some(regular_wave(0.111, 3.0));
    }
    file.numerics.sections = sections;
    file.numerics.dt_s = 0.002;
    file.model = options;
    model_of(&file.resolve().unwrap())
}

/// A deterministic scatter of states around the calm attitude `(z0, θ0)` and of times through
/// the ramp and beyond (t up to 10 s, where the wave phase argument is largest): wet and dry
/// bows, entering and leaving sections, chine dry and wet.
fn states(z0: f64, theta0: f64, ramp_s: f64) -> Vec<(f64, State)> {
    (0..40)
        .map(|i| {
            let f = i as f64;
            // Incommensurate fractions of a turn: a low-discrepancy spread without a generator.
            let p = |c: f64| ((f * c).fract() - 0.5) * 2.0;
            let t = if i % 5 == 0 {
                0.5 * ramp_s * (1.0 + p(0.618))
            } else {
                10.0 * (0.5 + 0.5 * p(0.414))
            };
            let y = [
                z0 + 0.015 * p(0.732),
                theta0 + 2f64.to_radians() * p(0.236),
                0.4 * p(0.162),
                0.8 * p(0.577),
            ];
            (t, y)
        })
        .collect()
}

fn check_integrals(model: &PlaningModel, label: &str) {
    let eq = steady_attitude(model).unwrap();
    let mut zones = [0; 4];
    for (t, y) in states(eq.attitude.depth_m, eq.attitude.trim_rad, model.ramp_s) {
        let fast = as_array(&model.evaluate(t, &y).integrals);
        let r = reference::integrals(model, t, &y);
        for (z, n) in zones.iter_mut().zip(r.zones) {
            *z += n;
        }
        for j in 0..N_INTEGRALS {
            let (v, m) = (r.integrals[j].v, r.integrals[j].m);
            assert!(
                (fast[j] - v).abs() <= REL_TOL * m,
                "{label}: {} at t {t}, y {y:?}: {} vs reference {v} (magnitude {m})",
                NAMES[j],
                fast[j],
            );
        }
    }
    // The scatter must reach every zone and leaving sections, or it tests less than it claims.
    assert!(
        zones.iter().all(|&n| n > 0),
        "{label}: zones seen {zones:?}"
    );
}

#[test]
fn integrals_match_the_reference_in_waves_and_calm_at_every_station_count() {
    // Station counts that are and are not multiples of any lane width, down to the minimum,
    // and past the phase's re-anchoring interval.
    for sections in [2, 7, 50, 131, 200, 1000, 2500] {
        for waves in [true, false] {
            let model = preset_b(sections, waves, ModelOptions::default());
            check_integrals(&model, &format!("{sections} stations, waves {waves}"));
        }
    }
}

fn option_variants() -> Vec<ModelOptions> {
    let d = ModelOptions::default();
    vec![
        ModelOptions {
            immersion: Immersion::Cos,
            ..d
        },
        ModelOptions {
            crossflow_sign: CrossflowSign::Signed,
            ..d
        },
        ModelOptions {
            exit_rule: true,
            ..d
        },
        ModelOptions {
            orbital_depth_decay: true,
            ..d
        },
        ModelOptions {
            transom_on_buoyancy: true,
            ..d
        },
        ModelOptions {
            transom_correction: false,
            ..d
        },
        ModelOptions {
            added_mass_coefficient: AddedMassCoefficient::Constant(1.0),
            buoyancy_factor: 1.0,
            crossflow_drag_coefficient: 0.8,
            ..d
        },
        ModelOptions {
            hydrodynamic: false,
            friction: false,
            ..d
        },
    ]
}

#[test]
fn integrals_match_the_reference_under_every_model_option() {
    for (i, o) in option_variants().iter().enumerate() {
        check_integrals(&preset_b(77, true, *o), &format!("option variant {i}"));
    }
}

#[test]
fn the_stages_accelerations_are_the_full_evaluations_bit_for_bit() {
    // Integrator stages take `accelerations`, which skips the integrals only diagnostics use;
    // the motion must not notice: the same bits as `evaluate`, in waves and calm, every option.
    for o in option_variants()
        .into_iter()
        .chain([ModelOptions::default()])
    {
        for waves in [true, false] {
            let model = preset_b(61, waves, o);
            let eq = steady_attitude(&model).unwrap();
            for (t, y) in states(eq.attitude.depth_m, eq.attitude.trim_rad, model.ramp_s) {
                let e = model.evaluate(t, &y);
                let [z, th] = model.accelerations(t, &y);
                assert_eq!(z.to_bits(), e.z_ddot_m_s2.to_bits(), "{o:?} t {t} y {y:?}");
                assert_eq!(
                    th.to_bits(),
                    e.theta_ddot_rad_s2.to_bits(),
                    "{o:?} t {t} y {y:?}"
                );
            }
        }
    }
}

#[test]
fn accelerations_match_the_reference() {
    let model = preset_b(200, true, ModelOptions::default());
    let eq = steady_attitude(&model).unwrap();
    for (t, y) in states(eq.attitude.depth_m, eq.attitude.trim_rad, model.ramp_s) {
        let e = model.evaluate(t, &y);
        let [z_dd, t_dd] = reference::accelerations(&model, t, &y);
        assert!(
            (e.z_ddot_m_s2 - z_dd.v).abs() <= REL_TOL * z_dd.m,
            "z̈ {} vs {z_dd:?}",
            e.z_ddot_m_s2
        );
        assert!(
            (e.theta_ddot_rad_s2 - t_dd.v).abs() <= REL_TOL * t_dd.m,
            "θ̈ {} vs {t_dd:?}",
            e.theta_ddot_rad_s2
        );
    }
}

/// Agreement of a marched state after 400 RK4 steps of 2 ms (through the ramp and two wave
/// encounters), relative to the motion's own sizes. The per-evaluation differences of ≈ 1e-14
/// are carried and amplified by the motion over this stretch of stable, damped heave and pitch
/// by at most a few hundred: 1e-10 of the state's scale.
const MARCH_REL_TOL: f64 = 1e-10;

#[test]
fn a_short_preset_b_wave_run_matches_a_reference_march() {
    let mut model = preset_b(200, true, ModelOptions::default());
    let eq = steady_attitude(&model).unwrap();
    let (dt, steps) = (0.002, 400u64);
    let y0: State = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
    // The library's march, with the accelerations its observer sees at every step.
    let mut seen = Vec::new();
    let (y_end, _) = march(&mut model, Scheme::Rk4, dt, 0.0, y0, steps, |s| {
        seen.push((*s.state, s.evaluation.z_ddot_m_s2));
        ControlFlow::Continue(())
    })
    .unwrap();
    // The reference: classical RK4 on the reference right-hand side, written out.
    let f = |t: f64, y: &State| -> State {
        let [a, b] = reference::accelerations(&model, t, y);
        [y[2], y[3], a.v, b.v]
    };
    let add = |y: &State, k: &State, h: f64| -> State {
        [
            y[0] + h * k[0],
            y[1] + h * k[1],
            y[2] + h * k[2],
            y[3] + h * k[3],
        ]
    };
    let scale = [0.01, 0.01, 0.1, 1.0]; // m, rad, m/s, rad/s: the motion's own sizes.
    let g = model.water.gravity_m_s2;
    let mut y = y0;
    for i in 0..steps {
        let t = i as f64 * dt;
        let k1 = f(t, &y);
        let k2 = f(t + 0.5 * dt, &add(&y, &k1, 0.5 * dt));
        let k3 = f(t + 0.5 * dt, &add(&y, &k2, 0.5 * dt));
        let k4 = f(t + dt, &add(&y, &k3, dt));
        for j in 0..4 {
            y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        let (ys, z_dd) = seen[(i + 1) as usize];
        for j in 0..4 {
            assert!(
                (ys[j] - y[j]).abs() <= MARCH_REL_TOL * scale[j],
                "step {}: state {j} {} vs reference {}",
                i + 1,
                ys[j],
                y[j]
            );
        }
        let z_ref = reference::accelerations(&model, t + dt, &y)[0].v;
        assert!((z_dd - z_ref).abs() <= MARCH_REL_TOL * g, "step {}", i + 1);
    }
    assert_eq!(y_end, seen.last().unwrap().0);
}
