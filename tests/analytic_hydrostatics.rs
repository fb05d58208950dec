//! The hull floating at rest (MODEL.md's hydrostatic check): with the momentum and cross-flow
//! terms off, buoyancy factor 1, no transom correction and zero speed (which must not divide
//! by zero anywhere: C_tr, friction, C_v), the equilibrium is Archimedes': the displaced volume
//! equals the hull's mass over the water density, and the centre of buoyancy lies under G
//! (zero moment).

use planing::io::presets::{names, preset};
use planing::run::rest_attitude;

/// The bound on the displaced volume: 0.1 %.
const VOLUME_REL_TOL: f64 = 1e-3;

#[test]
fn displaced_volume_equals_the_hulls_for_every_preset() {
    for name in names() {
        let case = preset(name).unwrap().resolve().unwrap();
        let rest = rest_attitude(&case).unwrap();
        let volume = rest.evaluation.integrals.volume_m3;
        let expected = case.hull.mass_kg / case.water.density_kg_m3;
        assert!(
            ((volume - expected) / expected).abs() < VOLUME_REL_TOL,
            "{name}: displaced {volume:.6e} m³ vs {expected:.6e} m³"
        );
        // Buoyancy alone holds the weight: F_b = W, and the moment vanishes.
        let w = case.hull.mass_kg * case.water.gravity_m_s2;
        assert!((rest.evaluation.integrals.f_b_n - w).abs() < VOLUME_REL_TOL * w);
        assert!(rest.evaluation.friction_n == 0.0 && rest.evaluation.integrals.f_cfd_n == 0.0);
        assert!(
            rest.attitude.depth_m.is_finite() && rest.attitude.trim_rad.abs() < 10f64.to_radians()
        );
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
