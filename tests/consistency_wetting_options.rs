//! The wetting, slam, after-chine-wetting and buoyancy options (MODEL.md, "Wetted width of an
//! entering section", "Slam force of an entering section", "Added mass after chine wetting"
//! and "Direction of the buoyancy force") in both evaluations of the strip integrals: the fast
//! station-parallel kernel (`integrate` on uniform strips) and the readable node-by-node
//! statement (`integrate_by_node`, through `section_forces`) must agree under every option, on
//! the prism and on Fridsma's bow, in waves and calm; and the buoyancy's direction moves the
//! heave equation and the tow force by exactly the projections MODEL.md states.

use planing::dynamics::PlaningModel;
use planing::hull::{HullLines, PrismaticHull};
use planing::model::{
    AddedMassCoefficient, AfterChineWetting, BuoyancyDirection, CrossflowSign, Immersion,
    ModelOptions, SlamForce, WettedWidth,
};
use planing::strip::{Needed, Quadrature, QuadratureChoice, integrate, integrate_by_node};
use planing::water::Water;
use planing::waves::{RegularWave, Wave};

/// The two paths sum the same terms in different orders (lanes, hoisted constants, the wave
/// phase by rotation): round-off of sums of ~200 partly cancelling terms, relative to the
/// larger of the two (as the kernel's own warped-hull test).
const SUM_ORDER_REL: f64 = 1e-9;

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

fn model(lines: HullLines, wave: Wave, options: ModelOptions) -> PlaningModel {
    PlaningModel::of_hull(
        hull(),
        lines,
        Water::default(),
        6.0,
        wave,
        options,
        QuadratureChoice::Uniform { sections: 203 },
        1.2,
    )
}

fn variants() -> Vec<ModelOptions> {
    let d = ModelOptions::default();
    let wagner = ModelOptions {
        wetted_width: WettedWidth::Wagner,
        ..d
    };
    vec![
        d,
        wagner,
        ModelOptions {
            wetting_factor: Some(1.25),
            ..d
        },
        ModelOptions {
            added_mass_coefficient: AddedMassCoefficient::Constant(1.0),
            ..wagner
        },
        ModelOptions {
            immersion: Immersion::Cos,
            exit_rule: true,
            ..wagner
        },
        ModelOptions {
            crossflow_sign: CrossflowSign::Signed,
            orbital_depth_decay: true,
            transom_on_buoyancy: true,
            ..wagner
        },
        ModelOptions {
            buoyancy_direction: BuoyancyDirection::Normal,
            ..wagner
        },
        ModelOptions {
            slam_force: SlamForce::Logvinovich,
            ..wagner
        },
        ModelOptions {
            after_chine_wetting: AfterChineWetting::Continue,
            added_mass_coefficient: AddedMassCoefficient::Constant(1.0),
            ..wagner
        },
        ModelOptions {
            slam_force: SlamForce::Logvinovich,
            after_chine_wetting: AfterChineWetting::Continue,
            exit_rule: true,
            ..d
        },
    ]
}

#[test]
fn kernel_equals_the_node_by_node_formulas_under_every_wetting_option() {
    let g = Water::default().gravity_m_s2;
    for (vi, o) in variants().into_iter().enumerate() {
        for lines in [HullLines::Prism, HullLines::FridsmaBow] {
            for calm in [false, true] {
                let wave = if calm {
                    Wave::Calm
                } else {
                    Wave::Regular(RegularWave::new(0.0255, 1.2, g))
                };
                let m = model(lines.clone(), wave, o);
                assert!(matches!(m.quadrature, Quadrature::Uniform(_)));
                let mut growing = 0;
                for i in 0..16 {
                    let t = 0.15 * i as f64;
                    let y = [-0.03 + 0.001 * i as f64, 0.07, 0.1, -0.3];
                    let inst = m.snapshot(t, &y);
                    let fast = integrate(&inst, &m.hull, &m.lines, &m.quadrature, Needed::All);
                    let plain = integrate_by_node(&inst, &m.hull, &m.lines, &m.quadrature);
                    if plain.c_e != 0.0 {
                        growing += 1;
                    }
                    let a = serde_json::to_value(fast).unwrap();
                    let b = serde_json::to_value(plain).unwrap();
                    for (k, va) in a.as_object().unwrap() {
                        let (va, vb) = (va.as_f64().unwrap(), b[k].as_f64().unwrap());
                        let scale = va.abs().max(vb.abs()).max(1e-6);
                        assert!(
                            (va - vb).abs() <= SUM_ORDER_REL * scale,
                            "variant {vi}, {lines:?}, calm {calm}, state {i}: {k} kernel {va} vs by node {vb}"
                        );
                    }
                }
                // The scatter must reach entering sections (ṁ_a ≠ 0), or it tests less.
                assert!(growing > 0, "variant {vi}: no entering section");
            }
        }
    }
}

#[test]
fn wagner_wetting_adds_the_pile_up_to_the_added_mass_not_to_the_buoyancy() {
    // Same state, both rules: Wagner's c ≥ b at every station, so C_A grows; A (volume, f_b)
    // is the geometric one and must not move.
    let g = Water::default().gravity_m_s2;
    let wave = Wave::Regular(RegularWave::new(0.0255, 1.2, g));
    let vk = model(HullLines::Prism, wave.clone(), ModelOptions::default());
    let wg = model(
        HullLines::Prism,
        wave,
        ModelOptions {
            wetted_width: WettedWidth::Wagner,
            ..ModelOptions::default()
        },
    );
    let y = [-0.025, 0.07, 0.1, -0.3];
    let (a, b) = (vk.evaluate(0.5, &y), wg.evaluate(0.5, &y));
    assert!(b.integrals.c_a > a.integrals.c_a);
    assert_eq!(a.integrals.volume_m3, b.integrals.volume_m3);
    assert_eq!(a.integrals.f_b_n, b.integrals.f_b_n);
}

#[test]
fn normal_buoyancy_is_the_vertical_one_projected_on_the_keel_normal() {
    // MODEL.md: "normal" puts −F_b cosθ in the heave equation and F_b sinθ in R_T; F_b itself,
    // the moment and everything else are unchanged. Round-off of a few products.
    const ROUND_OFF_REL: f64 = 1e-12;
    let g = Water::default().gravity_m_s2;
    let wave = Wave::Regular(RegularWave::new(0.0255, 1.2, g));
    let vertical = model(HullLines::Prism, wave.clone(), ModelOptions::default());
    let normal = model(
        HullLines::Prism,
        wave,
        ModelOptions {
            buoyancy_direction: BuoyancyDirection::Normal,
            ..ModelOptions::default()
        },
    );
    let theta = 0.07f64;
    let y = [-0.025, theta, 0.1, -0.3];
    let (v, n) = (vertical.evaluate(0.5, &y), normal.evaluate(0.5, &y));
    let fb = v.integrals.f_b_n;
    assert!(fb > 0.0);
    assert_eq!(n.integrals.f_b_n, fb);
    assert_eq!(n.r_theta_n_m, v.r_theta_n_m);
    assert_eq!(v.f_b_vertical_n, fb);
    assert!((n.f_b_vertical_n - fb * theta.cos()).abs() <= ROUND_OFF_REL * fb);
    // R_z gains F_b (1 − cosθ) of upward force removed.
    let dz = n.r_z_n - v.r_z_n;
    assert!((dz - fb * (1.0 - theta.cos())).abs() <= ROUND_OFF_REL * v.r_z_n.abs().max(fb));
    // R_T: with the accelerations (which differ) in F_h, compare the buoyancy's part directly.
    let f_h_part = |e: &planing::dynamics::Evaluation| {
        (e.f_h_n + e.integrals.f_cfd_n) * theta.sin() + e.friction_n * theta.cos()
    };
    assert!((v.resistance_n - f_h_part(&v)).abs() <= ROUND_OFF_REL * v.resistance_n.abs());
    assert!(
        (n.resistance_n - f_h_part(&n) - fb * theta.sin()).abs()
            <= ROUND_OFF_REL * n.resistance_n.abs()
    );
}
