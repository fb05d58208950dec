//! The equations of motion (MODEL.md, "Totals, friction and the equations of motion"):
//! - the 2×2 added-mass matrix is symmetric and positive definite at every attitude, because
//!   C_A C_N ≥ C_D² (Cauchy–Schwarz with the weight C_tr m_a ≥ 0) and M, I_yy > 0;
//! - the seed's assembly of the heave and pitch equations from its named integrals C_A … C_R
//!   (Appendix A, eqs. A20–A21, with MODEL.md's signs) gives the same accelerations as the
//!   direct sum of the sectional forces: the named coefficients mean what the seed says.

use planing::dynamics::PlaningModel;
use planing::io::presets::preset;
use planing::run::model_of;
use planing::waves::{RegularWave, Wave};

/// Two summations of the same terms in a different order: round-off relative to the force.
const SUM_ORDER_REL: f64 = 1e-9;

fn wave_model() -> PlaningModel {
    let case = preset("fridsma-b").unwrap().resolve().unwrap();
    model_of(&case).with_wave(Wave::Regular(RegularWave::new(0.0255, 3.45, 9.80665)))
}

#[test]
fn added_mass_matrix_is_symmetric_positive_definite_over_attitudes() {
    let m = wave_model();
    let mut wet = 0;
    for i in 0..12 {
        for j in 0..12 {
            let z = -0.05 + 0.008 * i as f64;
            let theta = (-2.0 + 1.5 * j as f64).to_radians();
            for (t, zd, td) in [(0.0, 0.0, 0.0), (0.37, 0.4, -0.6), (1.1, -0.5, 0.9)] {
                let e = m.evaluate(t, &[z, theta, zd, td]);
                let ig = &e.integrals;
                assert!(ig.c_a >= 0.0 && ig.c_n >= 0.0);
                assert!(
                    ig.c_a * ig.c_n >= ig.c_d * ig.c_d * (1.0 - 1e-12),
                    "Cauchy–Schwarz fails at z {z}, θ {theta}"
                );
                assert!(
                    e.mass_matrix.is_positive_definite(),
                    "not positive definite at z {z}, θ {theta}"
                );
                if ig.c_a > 0.0 {
                    wet += 1;
                }
            }
        }
    }
    assert!(wet > 100, "the sweep must cover wetted attitudes ({wet})");
}

#[test]
fn seed_appendix_assembly_matches_the_direct_sum() {
    let m = wave_model();
    let y = [-0.022, 4.5f64.to_radians(), 0.12, -0.3];
    let t = 0.8;
    let e = m.evaluate(t, &y);
    let c = &e.integrals;
    let (s, co) = y[1].sin_cos();
    let (u0, zd, td) = (m.speed_m_s, y[2], y[3]);
    let (zdd, tdd) = (e.z_ddot_m_s2, e.theta_ddot_rad_s2);
    // A20 inner bracket (ẍ_G = 0, towed): F_h from the named integrals.
    let f_h = u0 * co * td * c.c_a + zdd * co * c.c_a - zd * s * td * c.c_a - co * c.c_b
        + s * td * c.c_c
        - tdd * c.c_d
        + c.c_e
        - c.c_f
        + co * c.c_g
        + td * c.c_h;
    // A21: M_h from the named integrals.
    let m_h = u0 * co * td * c.c_d + zdd * co * c.c_d - zd * s * td * c.c_d - co * c.c_k
        + s * td * c.c_m
        - tdd * c.c_n
        + c.c_o
        - c.c_p
        + co * c.c_q
        + td * c.c_r;
    let scale = m.weight_n();
    assert!(
        (f_h - e.f_h_n).abs() < SUM_ORDER_REL * scale,
        "F_h {f_h} vs {}",
        e.f_h_n
    );
    assert!(
        (m_h - e.m_h_n_m).abs() < SUM_ORDER_REL * scale,
        "M_h {m_h} vs {}",
        e.m_h_n_m
    );
    // And the accelerations satisfy the equations of motion with these totals.
    let hull = &m.hull;
    let lhs_z = hull.mass_kg * zdd;
    let rhs_z = scale - co * (f_h + c.f_cfd_n) - c.f_b_n + e.friction_n * s;
    assert!((lhs_z - rhs_z).abs() < SUM_ORDER_REL * scale);
    let lhs_t = hull.pitch_inertia_kg_m2() * tdd;
    let rhs_t = m_h + c.m_cfd_n_m + c.m_b_n_m - e.friction_n * hull.friction_lever_m();
    assert!((lhs_t - rhs_t).abs() < SUM_ORDER_REL * scale);
}
