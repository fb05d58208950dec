//! The equations of motion (MODEL.md, "Totals, friction and the equations of motion"):
//! - the 2×2 added-mass matrix equals its closed form for the prism (C_A, C_D, C_N as
//!   polynomial integrals of m_a, `tests/wedge/mod.rs`) and is positive definite because those
//!   integrals satisfy C_A C_N ≥ C_D² (Cauchy–Schwarz) and M, I_yy > 0;
//! - the seed's assembly of the heave and pitch equations from its named integrals C_A … C_R
//!   (Appendix A, eqs. A20–A21, with MODEL.md's signs) gives the same accelerations as the
//!   direct sum of the sectional forces: the named coefficients mean what the seed says.

mod wedge;

use planing::dynamics::PlaningModel;
use planing::io::case::QuadratureKind;
use planing::io::presets::preset;
use planing::run::model_of;
use planing::waves::{RegularWave, Wave};
use wedge::Wetted;

/// Two summations of the same terms in a different order: round-off relative to the force.
const SUM_ORDER_REL: f64 = 1e-9;

fn wave_model() -> PlaningModel {
    let case = preset("fridsma-b").unwrap().resolve().unwrap();
    model_of(&case).with_wave(Wave::Regular(RegularWave::new(0.0255, 3.45, 9.80665)))
}

/// Gauss–Legendre on each smooth piece is exact for these piecewise polynomials; what is left is
/// the location of the keel entry and chine wetting (to 1e-12 m) and round-off.
const CLOSED_FORM_REL: f64 = 1e-9;

#[test]
fn added_mass_matrix_matches_its_closed_form_and_is_positive_definite() {
    // Calm water, at rest in the body frame, C_tr ≡ 1: C_A, C_D, C_N are ∫ m_a x'ⁿ dx' of the
    // prism in closed form (`tests/wedge/mod.rs`), m_a = C_m (π/2) ρ b² with Payne's C_m.
    let mut f = preset("fridsma-b").unwrap();
    f.numerics.quadrature = QuadratureKind::Gauss;
    f.model.transom_correction = false;
    let m = model_of(&f.resolve().unwrap()).with_wave(Wave::Calm);
    let h = &m.hull;
    let k = m.options.added_mass_coefficient.value(h.deadrise_rad)
        * 0.5
        * std::f64::consts::PI
        * m.water.density_kg_m3;
    let cot = 1.0 / h.deadrise_rad.tan();
    let mut checked = 0;
    for z in [-0.04, -0.025, -0.01, 0.0] {
        for theta_deg in [1.0, 2.5, 4.0, 6.0, 9.0] {
            let theta = f64::to_radians(theta_deg);
            let wet = Wetted::new(h, z, theta);
            // b = B/2 with the chine wet, b = h cotβ with it dry.
            let c = |n: i32| {
                k * (0.25 * h.beam_m * h.beam_m * wet.moment(wet.chine_wet, 0, n)
                    + cot * cot * wet.moment(wet.chine_dry, 2, n))
            };
            let (c_a, c_d, c_n) = (c(0), c(1), c(2));
            if c_a == 0.0 {
                continue;
            }
            let ct = theta.cos();
            let (a, b, cc) = (
                h.mass_kg + c_a * ct * ct,
                -c_d * ct,
                h.pitch_inertia_kg_m2() + c_n,
            );
            let e = m.evaluate(0.0, &[z, theta, 0.0, 0.0]);
            let mm = e.mass_matrix;
            for (what, got, want) in [("M₁₁", mm.a, a), ("M₁₂", mm.b, b), ("M₂₂", mm.c, cc)]
            {
                assert!(
                    (got - want).abs() <= CLOSED_FORM_REL * want.abs().max(h.mass_kg),
                    "{what} at z {z}, θ {theta_deg}°: {got} vs closed form {want}"
                );
            }
            // Positive definite from the closed-form integrals themselves: M₁₁ > 0 and
            // det = (M + C_A cos²θ)(I + C_N) − C_D² cos²θ > 0 (C_A C_N ≥ C_D², Cauchy–Schwarz).
            assert!(a > 0.0 && a * cc - b * b > 0.0);
            assert!(c_a * c_n >= c_d * c_d);
            checked += 1;
        }
    }
    assert!(checked >= 12, "the attitudes must wet the hull ({checked})");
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
