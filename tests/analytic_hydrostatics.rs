//! The hull floating at rest (MODEL.md's hydrostatic check): with the momentum and cross-flow
//! terms off, buoyancy factor 1, no transom correction and zero speed (which must not divide
//! by zero anywhere: C_tr, friction, C_v), the equilibrium is Archimedes'. Held to the closed
//! form of the prism (`tests/wedge/mod.rs`) at the attitude the root finder found, not to the
//! quadrature's own sums: the wedge's displaced volume there is the hull's mass over the water
//! density, and its centre of buoyancy lies under G (the first moment ∫ A x' dx' vanishes).

mod wedge;

use planing::io::presets::{names, preset};
use planing::run::rest_attitude;
use wedge::Wetted;

/// The bound on the displaced volume: 0.1 %. The root is found with 100 uniform
/// strips, whose midpoint rule is first order across the chine-wetting kink (MODEL.md,
/// "Uniform strips"): about 1e-4 of the volume at this spacing.
const VOLUME_REL_TOL: f64 = 1e-3;
/// The centre of buoyancy under G to the same relative accuracy, in units of V·L.
const MOMENT_REL_TOL: f64 = 1e-3;

#[test]
fn the_wedge_at_the_rest_attitude_displaces_the_hulls_volume_under_g() {
    for name in names() {
        let case = preset(name).unwrap().resolve().unwrap();
        // The wedge is the prism's closed form; the presets with Fridsma's bow are held to
        // theirs in tests/analytic_hull_lines.rs.
        if !case.lines.is_prism() {
            continue;
        }
        let rest = rest_attitude(&case).unwrap();
        let (z, theta) = (rest.attitude.depth_m, rest.attitude.trim_rad);
        let h = &case.hull;
        let wet = Wetted::new(h, z, theta);
        let (hc, b) = (h.chine_height_m(), h.beam_m);
        let cot = 1.0 / h.deadrise_rad.tan();
        // A = h² cotβ with the chine dry; A = h_c B/2 + B (h − h_c) with it wet (MODEL.md).
        let area_moment = |n: i32| {
            (0.5 * hc * b - b * hc) * wet.moment(wet.chine_wet, 0, n)
                + b * wet.moment(wet.chine_wet, 1, n)
                + cot * wet.moment(wet.chine_dry, 2, n)
        };
        let volume = area_moment(0);
        let expected = h.mass_kg / case.water.density_kg_m3;
        assert!(
            ((volume - expected) / expected).abs() < VOLUME_REL_TOL,
            "{name}: wedge volume {volume:.6e} m³ at z {z:.5} m, θ {:.3}° vs M/ρ {expected:.6e} m³",
            theta.to_degrees()
        );
        let lever = area_moment(1) / volume;
        assert!(
            lever.abs() < MOMENT_REL_TOL * h.length_m,
            "{name}: centre of buoyancy {lever:.5} m from G along the keel"
        );
        assert!(rest.evaluation.friction_n == 0.0 && rest.evaluation.integrals.f_cfd_n == 0.0);
    }
}

#[test]
fn hull_at_rest_floats_deeper_than_when_planing() {
    // Fully planing (V/√L 6, C_v ≈ 4), dynamic lift raises the hull: the running G is above the
    // resting G. At V/√L 4 this need not hold (the R-1275 particulars of model A sink slightly
    // in the model), so only the V/√L-6 presets are held to it.
    for name in names() {
        let case = preset(name).unwrap().resolve().unwrap();
        if case.v_over_sqrt_l() < 5.9 {
            continue;
        }
        let (_, report, _) = planing::run::calm_condition(&case).unwrap();
        assert!(
            report.cg_rise_m > 0.0,
            "{name}: CG rise {} m",
            report.cg_rise_m
        );
    }
}
