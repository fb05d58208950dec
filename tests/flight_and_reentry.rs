//! Flight and re-entry (MODEL.md; Zarnick 1978): with every section dry the strip integrals
//! vanish, so the hull is a rigid body under its weight alone (`z̈_G = g`, `θ̈ = 0`); it falls
//! back and lands with a finite impact, and a wave run in which the hull flies completes and
//! reports its flights.

use planing::dynamics::{PITCH, PlaningModel};
use planing::io::presets::{preset, regular_wave};
use planing::run::{flight_statistics, model_of, run_case};
use planing::simulate::march;
use planing::strip::Quadrature;
use std::ops::ControlFlow;

/// Round-off of a free-fall acceleration from sums of zero integrals: exact in exact
/// arithmetic, so a few ulps of g.
const FREE_FALL_TOL_M_S2: f64 = 1e-12;

#[test]
fn a_hull_dropped_from_above_the_water_falls_at_g_and_lands_with_a_finite_impact() {
    // Preset B's hull in calm water at its speed, held at its calm trim with the aftmost
    // station's keel point h0 above the surface, at rest vertically. Free fall:
    // z_k(t) = −h0 + g t²/2, so the first station wets at t_f = √(2 h0 / g).
    // With Zarnick's exit rule on too: ṁ_a V is dropped per section where ḣ < 0, so at zero
    // wetted length both readings must give the same free fall and a finite landing.
    for exit_rule in [false, true] {
        let mut f = preset("fridsma-b").unwrap();
        f.model.exit_rule = exit_rule;
        drop_and_land(&f.resolve().unwrap());
    }
}

fn drop_and_land(case: &planing::io::case::Case) {
    let mut model = model_of(case);
    let g = case.water.gravity_m_s2;
    let theta = 4f64.to_radians();
    let x_s = match &model.quadrature {
        Quadrature::Uniform(u) => u.stations_m()[0],
        Quadrature::Gauss(_) => unreachable!("the preset uses uniform strips"),
    };
    let h0 = 0.05;
    // Keel point of station x': z_k = z_G − x' sinθ + VCG cosθ (MODEL.md); set it to −h0.
    let z_g0 = -h0 + x_s * theta.sin() - case.hull.vcg_m * theta.cos();
    let dt = 2e-4;
    let steps = 2500; // 0.5 s: the fall (0.10 s) and the impact after it.
    let (mut t, mut wet, mut cg, mut bow) = (vec![], vec![], vec![], vec![]);
    let mut airborne_accel = vec![];
    let bow_x = case.hull.bow_gauge_x_m();
    march(
        &mut model,
        case.numerics.integrator,
        dt,
        0.0,
        [z_g0, theta, 0.0, 0.0],
        steps,
        |s| {
            let e = s.evaluation;
            let w = e.integrals.wetted_keel_m;
            if w <= 0.0 {
                airborne_accel.push((e.z_ddot_m_s2, e.theta_ddot_rad_s2, s.state[PITCH]));
            }
            t.push(s.t_s);
            wet.push(w);
            let (cg_up, bow_up) = PlaningModel::upward_accelerations_g(bow_x, g, s.state[PITCH], e);
            cg.push(cg_up);
            bow.push(bow_up);
            ControlFlow::Continue(())
        },
    )
    .expect("a flying hull marches on");
    // In the air: z̈ = g exactly, no pitch acceleration, trim held.
    assert!(!airborne_accel.is_empty());
    for (z_ddot, theta_ddot, pitch) in &airborne_accel {
        assert!((z_ddot - g).abs() < FREE_FALL_TOL_M_S2, "z̈ {z_ddot}");
        assert!(theta_ddot.abs() < FREE_FALL_TOL_M_S2, "θ̈ {theta_ddot}");
        assert_eq!(*pitch, theta);
    }
    let f = flight_statistics(&t, &wet, &cg, &bow, 0.0, f64::INFINITY);
    assert_eq!((f.flights, f.landings), (1, 1), "{f:?}");
    // Flight time: the first wet sample lies within one step after the closed-form contact.
    let t_f = (2.0 * h0 / g).sqrt();
    let first_wet = f.longest_flight_s;
    assert!(
        first_wet >= t_f - 1e-12 && first_wet <= t_f + dt + 1e-12,
        "flight {first_wet} s, closed form {t_f} s"
    );
    assert!((f.time_airborne_s - first_wet).abs() < 1e-12);
    // The landing decelerates the fall: a finite upward peak above 1 g (the hull entering at
    // g t_f ≈ 1 m/s is stopped within its immersion) and below the 50 g envelope.
    let peak = f.reentry_cg_accel_highest_g.unwrap();
    assert!(
        peak.is_finite() && peak > 1.0 && peak < 50.0,
        "peak {peak} g"
    );
}

#[test]
fn model_b_in_fridsmas_largest_waves_completes_and_reports_its_flights() {
    // H/B 0.333 at λ/L 3 and 4: the hull leaves the water on every or every other encounter
    // (an independent check on the history: 11 % and 15 % of the time airborne); the run must
    // go to its end and say so, with finite re-entry peaks inside the 50 g envelope.
    for lambda_over_l in [3.0, 4.0] {
        let mut f = preset("fridsma-b").unwrap();
        f.wave = Some(regular_wave(0.333, lambda_over_l));
        let r = run_case(&f.resolve().unwrap()).expect("the run completes");
        assert!(r.flight.flights > 10, "λ/L {lambda_over_l}: {:?}", r.flight);
        assert_eq!(r.flight.landings, r.flight.flights);
        assert!(r.flight.airborne_fraction > 0.01 && r.flight.airborne_fraction < 0.5);
        let resp = r.response.expect("a wave response");
        let w = resp.flight.expect("flights in the window");
        assert!(w.flew(), "λ/L {lambda_over_l}: {w:?}");
        for p in [w.reentry_cg_accel_highest_g, w.reentry_bow_accel_highest_g] {
            let p = p.unwrap();
            assert!(p.is_finite() && p > 0.0 && p < 50.0, "{p}");
        }
        assert!(resp.heave_rao.is_finite() && resp.pitch_rao.is_finite());
    }
}
