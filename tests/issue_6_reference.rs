//! Issue 6 regression: the optimised right-hand side must be the same physics as the
//! straightforward one. The hot path (`PlaningModel::evaluate` → `integrate`) was rewritten for
//! speed (structure of arrays over stations, wave phase advanced by rotation, dry stations
//! skipped, work shared between a step's observer evaluation and the next step's first stage).
//! None of that may change a result beyond round-off. This file keeps, frozen, a plain
//! per-station evaluation of MODEL.md written the way the code read before the rewrite (one
//! `sin_cos` per station, every quantity spelt out, a sequential sum), and holds the library to
//! it: every force integral C_A … C_R and total, the accelerations, and a short preset-B
//! regular-wave march.
//!
//! What a violation looks like: a dropped or doubled term, a station skipped that is wet, a
//! rotation that drifts, a wrong sign under an option, or a shared evaluation taken at the wrong
//! state; each moves some integral by far more than round-off.

use planing::dynamics::friction::friction_drag_n;
use planing::dynamics::{PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::hull::PrismaticHull;
use planing::integrate::Scheme;
use planing::io::presets::{preset, regular_wave};
use planing::model::{AddedMassCoefficient, CrossflowSign, Immersion, ModelOptions};
use planing::run::model_of;
use planing::simulate::march;
use planing::strip::ForceIntegrals;
use planing::waves::Wave;
use std::f64::consts::PI;
use std::ops::ControlFlow;

/// Relative agreement of an integral with the reference, measured against the integral of the
/// integrand's absolute value (so that an integral which cancels along the hull is not held to
/// a relative tolerance its own round-off cannot meet). The two paths differ only in the order
/// of sums (lanes), in multiplying by 1/cosθ instead of dividing, and in the wave phase
/// (rotation by k Δx' cosθ instead of `sin_cos` of k x_k + ω t, whose argument itself carries
/// |k x_k + ω t| ε ≈ 1e-14 at t = 10 s): each is 1e-16 … 1e-14, so 1e-12 leaves a margin of
/// about a hundred and still catches any physics change.
const REL_TOL: f64 = 1e-12;

/// Number of integrals compared, in the order of [`as_array`].
const N_INTEGRALS: usize = 24;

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
        f.f_h_known_n,
        f.m_h_known_n_m,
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
    "f_h_known",
    "m_h_known",
    "f_cfd",
    "m_cfd",
    "f_b",
    "m_b",
    "volume",
    "wetted_area",
    "wetted_keel",
];

/// The reference integrals and, term by term, the integrals of their absolute values.
struct Reference {
    value: [f64; N_INTEGRALS],
    scale: [f64; N_INTEGRALS],
    /// Stations seen with the keel dry, the chine dry, the chine wet, and leaving (ḣ < 0).
    zones: [usize; 4],
}

/// The reference: the integrals over the model's uniform strips at `(t, y)`, one station at a
/// time, exactly as MODEL.md states them (see the file's head).
fn reference_integrals(m: &PlaningModel, t: f64, y: &State) -> Reference {
    let h: &PrismaticHull = &m.hull;
    let o: &ModelOptions = &m.options;
    let rho = m.water.density_kg_m3;
    let g = m.water.gravity_m_s2;
    let u0 = m.speed_m_s;
    let n = m.quadrature.nodes();
    let x_tr = -h.lcg_from_transom_m;
    let x_bow = h.length_m - h.lcg_from_transom_m;
    let width = (x_bow - x_tr) / n as f64;
    // Garme's C_tr = tanh(2.5 (x' − x_tr) / (0.34 B C_v)).
    let cv = u0 / (g * h.beam_m).sqrt();
    let c_tr = |x: f64| {
        if o.transom_correction && cv > 0.0 {
            (2.5 * (x - x_tr) / (0.34 * h.beam_m * cv)).tanh()
        } else {
            1.0
        }
    };
    // The amplitude ramp r = ½(1 − cos(π t / T_r)) and its rate.
    let (r, r_dot) = if m.ramp_s <= 0.0 || t >= m.ramp_s {
        (1.0, 0.0)
    } else if t <= 0.0 {
        (0.0, 0.0)
    } else {
        let w = PI / m.ramp_s;
        (0.5 * (1.0 - (w * t).cos()), 0.5 * w * (w * t).sin())
    };
    let (z, theta, z_dot, td) = (y[0], y[1], y[2], y[3]);
    let (st, ct) = theta.sin_cos();
    let (tan_b, cos_b) = (h.deadrise_rad.tan(), h.deadrise_rad.cos());
    let half_beam = 0.5 * h.beam_m;
    let hc = half_beam * tan_b;
    let cm = match o.added_mass_coefficient {
        AddedMassCoefficient::Payne => (1.0 - h.deadrise_rad / PI).powi(2),
        AddedMassCoefficient::Constant(c) => c,
    };
    let mut value = [0.0; N_INTEGRALS];
    let mut scale = [0.0; N_INTEGRALS];
    let mut zones = [0; 4];
    for i in 0..n {
        let x = x_tr + (i as f64 + 0.5) * width;
        let xk = u0 * t + x * ct + h.vcg_m * st;
        let zk = z - x * st + h.vcg_m * ct;
        let x_dot = u0 - x * st * td + h.vcg_m * ct * td;
        // ζ = a cos(k x + ω t) (up), w_w = a ω sin(k x + ω t) (down), a = r a₀.
        let (zeta, zeta_x, zeta_t, ww0, ww_x, ww_t, k) = match m.wave {
            Wave::Calm => (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            Wave::Regular(w) => {
                let (k, om, a0) = (w.wavenumber_rad_m, w.frequency_rad_s, w.amplitude_m);
                let a = r * a0;
                let (s, c) = (k * xk + om * t).sin_cos();
                (
                    a * c,
                    -a * k * s,
                    -a * om * s + r_dot * a0 * c,
                    a * om * s,
                    a * om * k * c,
                    a * om * om * c + r_dot * a0 * om * s,
                    k,
                )
            }
        };
        let d = zk + zeta;
        let imm = match o.immersion {
            Immersion::Normal => d / ct,
            Immersion::Cos => d * ct,
        };
        if imm <= 0.0 {
            zones[0] += 1;
            continue;
        }
        let chine_dry = imm < hc;
        zones[if chine_dry { 1 } else { 2 }] += 1;
        let b = if chine_dry { imm / tan_b } else { half_beam };
        let area = if chine_dry {
            imm * imm / tan_b
        } else {
            hc * half_beam + h.beam_m * (imm - hc)
        };
        let decay = if o.orbital_depth_decay {
            (-k * d.max(0.0)).exp()
        } else {
            1.0
        };
        let ww = decay * ww0;
        let ww_dot = decay * (ww_t + x_dot * ww_x);
        let ww_slope = decay * ct * ww_x;
        let d_dot = z_dot - x * ct * td - h.vcg_m * st * td + zeta_t + zeta_x * x_dot;
        let (h_dot, dh_dx) = match o.immersion {
            Immersion::Normal => (
                d_dot / ct + d * st * td / (ct * ct),
                (-st + zeta_x * ct) / ct,
            ),
            Immersion::Cos => (d_dot * ct - d * st * td, (-st + zeta_x * ct) * ct),
        };
        if h_dot < 0.0 {
            zones[3] += 1;
        }
        let (b_dot, b_slope) = if chine_dry {
            (h_dot / tan_b, dh_dx / tan_b)
        } else {
            (0.0, 0.0)
        };
        let cm = if o.hydrodynamic { cm } else { 0.0 };
        let m_a = cm * 0.5 * PI * rho * b * b;
        let m_a_dot = cm * PI * rho * b * b_dot;
        let m_a_slope = cm * PI * rho * b * b_slope;
        let rel = z_dot - ww;
        let u = u0 * ct - rel * st;
        let v = u0 * st + rel * ct - td * x;
        let v_dot_known = -ww_dot * ct + td * u;
        let dv_dx = -td - ww_slope;
        let momentum = if o.exit_rule && h_dot < 0.0 {
            0.0
        } else {
            m_a_dot * v
        };
        let f_h_known = momentum + m_a * v_dot_known - u * (v * m_a_slope + m_a * dv_dx);
        let v2 = match o.crossflow_sign {
            CrossflowSign::Squared => v * v,
            CrossflowSign::Signed => v * v.abs(),
        };
        let f_cfd = o.crossflow_drag_coefficient * cos_b * rho * b * v2;
        let f_b = o.buoyancy_factor * rho * g * area;
        let wc = width * c_tr(x);
        let wb = if o.transom_on_buoyancy { wc } else { width };
        let terms = [
            wc * m_a,
            wc * m_a * ww_dot,
            wc * m_a * ww,
            wc * m_a * x,
            wc * momentum,
            wc * u * v * m_a_slope,
            wc * u * m_a * ww_slope,
            wc * u * m_a,
            wc * m_a * ww_dot * x,
            wc * m_a * ww * x,
            wc * m_a * x * x,
            wc * momentum * x,
            wc * u * v * m_a_slope * x,
            wc * u * m_a * ww_slope * x,
            wc * u * m_a * x,
            wc * f_h_known,
            wc * f_h_known * x,
            wc * f_cfd,
            wc * f_cfd * x,
            wb * f_b,
            wb * f_b * x,
            width * area,
            width * 2.0 * b / cos_b,
            width,
        ];
        for (j, t) in terms.iter().enumerate() {
            value[j] += t;
            scale[j] += t.abs();
        }
    }
    Reference {
        value,
        scale,
        zones,
    }
}

/// The reference accelerations `(z̈_G, θ̈)`: MODEL.md's totals, friction and the 2×2
/// added-mass system solved by Cramer's rule, from [`reference_integrals`].
fn reference_accelerations(m: &PlaningModel, t: f64, y: &State) -> [f64; 2] {
    let r = reference_integrals(m, t, y).value;
    let (c_a, c_d, c_n) = (r[0], r[3], r[10]);
    let (fh, mh, fc, mc, fb, mb) = (r[15], r[16], r[17], r[18], r[19], r[20]);
    let (s_w, l_w) = (r[22], r[23]);
    let h = &m.hull;
    let (st, ct) = y[1].sin_cos();
    let d = if m.options.friction {
        friction_drag_n(
            m.water.density_kg_m3,
            m.water.kinematic_viscosity_m2_s,
            m.speed_m_s,
            s_w,
            l_w,
            m.options.roughness_allowance,
        )
    } else {
        0.0
    };
    let x_d = h.vcg_m - 0.25 * h.beam_m * h.deadrise_rad.tan();
    let weight = h.mass_kg * m.water.gravity_m_s2;
    let r_z = weight - ct * (fh + fc) - fb + d * st;
    let r_t = mh + mc + mb - d * x_d;
    let a = h.mass_kg + c_a * ct * ct;
    let b = -c_d * ct;
    let c = h.mass_kg * h.gyradius_m * h.gyradius_m + c_n;
    let det = a * c - b * b;
    [(r_z * c - b * r_t) / det, (a * r_t - b * r_z) / det]
}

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
    let mut out = Vec::new();
    for i in 0..40 {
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
        out.push((t, y));
    }
    out
}

fn check_integrals(model: &PlaningModel, label: &str) {
    let eq = steady_attitude(model).unwrap();
    let mut zones = [0; 4];
    for (t, y) in states(eq.attitude.heave_m, eq.attitude.trim_rad, model.ramp_s) {
        let fast = as_array(&model.evaluate(t, &y).integrals);
        let r = reference_integrals(model, t, &y);
        for (z, n) in zones.iter_mut().zip(r.zones) {
            *z += n;
        }
        for j in 0..N_INTEGRALS {
            let err = (fast[j] - r.value[j]).abs();
            assert!(
                err <= REL_TOL * r.scale[j],
                "{label}: {} at t {t}, y {y:?}: {} vs reference {} (|Σ| {})",
                NAMES[j],
                fast[j],
                r.value[j],
                r.scale[j]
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
    // Station counts that are and are not multiples of any lane width, down to the minimum.
    for sections in [2, 7, 50, 131, 200, 1000] {
        for waves in [true, false] {
            let model = preset_b(sections, waves, ModelOptions::default());
            check_integrals(&model, &format!("{sections} stations, waves {waves}"));
        }
    }
}

#[test]
fn integrals_match_the_reference_under_every_model_option() {
    let d = ModelOptions::default();
    let variants = [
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
    ];
    for (i, o) in variants.iter().enumerate() {
        check_integrals(&preset_b(77, true, *o), &format!("option variant {i}"));
    }
}

/// The accelerations divide by the 2×2 determinant, which is far from singular (M, I_yy > 0):
/// the integrals' relative agreement carries over with a small factor.
const ACCEL_REL_TOL: f64 = 1e-11;

#[test]
fn accelerations_match_the_reference() {
    let model = preset_b(200, true, ModelOptions::default());
    let eq = steady_attitude(&model).unwrap();
    let g = model.water.gravity_m_s2;
    for (t, y) in states(eq.attitude.heave_m, eq.attitude.trim_rad, model.ramp_s) {
        let e = model.evaluate(t, &y);
        let [z_dd, t_dd] = reference_accelerations(&model, t, &y);
        // Scales: g for heave, g/L for pitch (the accelerations' natural sizes).
        assert!((e.z_ddot_m_s2 - z_dd).abs() <= ACCEL_REL_TOL * (z_dd.abs() + g));
        let l = model.hull.length_m;
        assert!((e.theta_ddot_rad_s2 - t_dd).abs() <= ACCEL_REL_TOL * (t_dd.abs() + g / l));
    }
}

/// Relative agreement of a marched state after 0.8 s (400 RK4 steps through the ramp, one
/// wave encounter and more): the per-evaluation differences of 1e-14 are carried and mildly
/// amplified by the motion (at most a few hundred-fold over this stretch of stable, damped
/// heave and pitch), so 1e-10 of the state's scale.
const MARCH_REL_TOL: f64 = 1e-10;

#[test]
fn a_short_preset_b_wave_run_matches_a_reference_march() {
    let mut model = preset_b(200, true, ModelOptions::default());
    let eq = steady_attitude(&model).unwrap();
    let (dt, steps) = (0.002, 400u64);
    let y0: State = [eq.attitude.heave_m, eq.attitude.trim_rad, 0.0, 0.0];
    // The library's march, with the accelerations its observer sees at every step.
    let mut seen = Vec::new();
    let (y_end, _) = march(&mut model, Scheme::Rk4, dt, 0.0, y0, steps, |s| {
        seen.push((
            *s.state,
            s.evaluation.z_ddot_m_s2,
            s.evaluation.theta_ddot_rad_s2,
        ));
        ControlFlow::Continue(())
    })
    .unwrap();
    // The reference: classical RK4 on the reference right-hand side, written out.
    let f = |t: f64, y: &State| -> State {
        let [a, b] = reference_accelerations(&model, t, y);
        [y[2], y[3], a, b]
    };
    let mut y = y0;
    let scale = [0.01, 0.01, 0.1, 1.0]; // m, rad, m/s, rad/s: the motion's own sizes.
    for i in 0..steps {
        let t = i as f64 * dt;
        let add = |y: &State, k: &State, h: f64| -> State {
            [
                y[0] + h * k[0],
                y[1] + h * k[1],
                y[2] + h * k[2],
                y[3] + h * k[3],
            ]
        };
        let k1 = f(t, &y);
        let k2 = f(t + 0.5 * dt, &add(&y, &k1, 0.5 * dt));
        let k3 = f(t + 0.5 * dt, &add(&y, &k2, 0.5 * dt));
        let k4 = f(t + dt, &add(&y, &k3, dt));
        for j in 0..4 {
            y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        let (ys, z_dd, _) = seen[(i + 1) as usize];
        for j in 0..4 {
            assert!(
                (ys[j] - y[j]).abs() <= MARCH_REL_TOL * scale[j],
                "step {}: state {j} {} vs reference {}",
                i + 1,
                ys[j],
                y[j]
            );
        }
        let [z_ref, _] = reference_accelerations(&model, t + dt, &y);
        assert!((z_dd - z_ref).abs() <= MARCH_REL_TOL * model.water.gravity_m_s2);
    }
    assert_eq!(y_end, seen.last().unwrap().0);
}
