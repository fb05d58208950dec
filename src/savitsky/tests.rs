//! Tests of the Savitsky (1964) prediction: identities its own relations impose at the solved
//! trim, closed forms of the fits, physical trends, range flags and input errors.

use super::fits::*;
use super::*;

/// Relative tolerance for the lift identity and the moment balance at the returned trim. The
/// trim is bisected to adjacent floats and the inner solves stop at rounding, so the identities
/// hold to ~1e-13; 1e-9 leaves room for conditioning while still catching any wrong formula.
const BALANCE_TOL: f64 = 1e-9;

/// Relative tolerance for closed-form relations evaluated from the result's own fields
/// (a handful of floating-point operations, so a few ulps of error at most).
const CLOSED_FORM_TOL: f64 = 1e-12;

/// Relative tolerance for a fit inverted by safeguarded Newton and re-evaluated: the solves
/// stop at adjacent floats, and the fits are well conditioned (derivatives of order one).
const INVERSE_TOL: f64 = 1e-12;

const G: f64 = 9.80665;

/// A Fridsma-like prismatic model (MODEL.md's Table 1, model A/B particulars) in fresh water.
fn fridsma_like(speed_m_s: f64) -> SavitskyInput {
    SavitskyInput {
        beam_m: 0.23,
        deadrise_rad: 20f64.to_radians(),
        lcg_from_transom_m: 0.44,
        vcg_m: 0.06,
        weight_n: 7.4 * G,
        speed_m_s,
        density_kg_m3: 999.1,
        kinematic_viscosity_m2_s: 1.14e-6,
        gravity_m_s2: G,
        roughness_allowance: 0.0,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs())
}

/// Speeds 3–8 m/s at deadrise 10°, 20°, 30°.
fn cases() -> Vec<SavitskyInput> {
    let mut v = Vec::new();
    for beta_deg in [10.0, 20.0, 30.0] {
        for i in 0..=10 {
            let mut c = fridsma_like(3.0 + 0.5 * i as f64);
            c.deadrise_rad = f64::to_radians(beta_deg);
            v.push(c);
        }
    }
    v
}

#[test]
fn lift_identity_and_moment_balance_hold_at_returned_trim() {
    // The solved attitude must satisfy Savitsky's lift relation (C_Lβ from the load equals the
    // deadrise-corrected C_L0 of τ and λ_w) and the moment balance about G, N(l_p − LCG) =
    // D_f x_D; a wrong inversion or a root found at the wrong place breaks one of them.
    for c in cases() {
        let r = savitsky(&c).unwrap();
        let c_l_beta_load =
            c.weight_n / (0.5 * c.density_kg_m3 * c.speed_m_s.powi(2) * 0.23f64.powi(2));
        let c_l0_fit = zero_deadrise_lift(r.trim_rad, r.lambda_w, r.beam_froude);
        let c_l_beta_fit = c_l0_fit - 0.0065 * c.deadrise_rad.to_degrees() * c_l0_fit.powf(0.6);
        assert!(
            rel(c_l_beta_load, c_l_beta_fit) < BALANCE_TOL,
            "lift at {c:?}"
        );
        assert!(rel(r.c_l_beta, c_l_beta_load) < CLOSED_FORM_TOL);

        let x_d = c.vcg_m - 0.25 * c.beam_m * c.deadrise_rad.tan();
        let pressure_moment = r.normal_force_n * (r.lp_m - c.lcg_from_transom_m);
        let friction_moment = r.friction_n * x_d;
        assert!(
            rel(pressure_moment, friction_moment) < BALANCE_TOL,
            "moment at {c:?}"
        );

        // Vertical force balance that defines N: N cosτ − D_f sinτ = Δ.
        let (s, co) = r.trim_rad.sin_cos();
        assert!(rel(r.normal_force_n * co - r.friction_n * s, c.weight_n) < CLOSED_FORM_TOL);
    }
}

#[test]
fn friction_follows_ittc_line_on_bottom_velocity() {
    // D_f = ½ρV_1²λ_wB²C_F/cosβ with C_F = ITTC-1957(V_1λ_wB/ν) + ΔC_F (MODEL.md).
    let mut c = fridsma_like(6.0);
    c.roughness_allowance = 4e-4;
    let r = savitsky(&c).unwrap();
    let re = r.mean_bottom_velocity_m_s * r.lambda_w * c.beam_m / c.kinematic_viscosity_m2_s;
    let c_f = 0.075 / (re.log10() - 2.0).powi(2) + 4e-4;
    assert!(rel(r.friction_coefficient, c_f) < CLOSED_FORM_TOL);
    let d_f = 0.5
        * c.density_kg_m3
        * r.mean_bottom_velocity_m_s.powi(2)
        * r.lambda_w
        * c.beam_m.powi(2)
        * c_f
        / c.deadrise_rad.cos();
    assert!(rel(r.friction_n, d_f) < CLOSED_FORM_TOL);
    // Mean bottom velocity from Savitsky's expression.
    let t = r.trim_rad.to_degrees();
    let k = 0.012 * r.lambda_w.sqrt() * t.powf(1.1);
    let v1 = c.speed_m_s
        * (1.0 - (k - 0.0065 * 20.0 * k.powf(0.6)) / (r.lambda_w * r.trim_rad.cos())).sqrt();
    assert!(rel(r.mean_bottom_velocity_m_s, v1) < CLOSED_FORM_TOL);
}

#[test]
fn trim_falls_with_speed_in_the_planing_range() {
    // At high C_v the centre of pressure tends to l_p = 0.75 λ_w B, so holding it at LCG fixes
    // λ_w ≈ LCG/(0.75 B); the λ_w^2.5/C_v² term fades and C_L0 ∝ 1/U0², so τ^1.1 ∝ 1/U0² and
    // trim falls with speed at fixed load. At low C_v instead l_p → 0.332 λ_w B and the
    // λ_w^2.5/C_v² term dominates: λ_w shrinks from ≈ LCG/(0.332 B) as speed rises and τ^1.1
    // ∝ λ_w^−2.5 rises (Savitsky's trim hump, near C_v ≈ 2.7 for this loading). So the fall
    // is asserted clear of the hump, from C_v ≈ 3.3 (5 m/s) to 5.3 (8 m/s).
    let mut prev = f64::INFINITY;
    for i in 0..=6 {
        let u = 5.0 + 0.5 * i as f64;
        let r = savitsky(&fridsma_like(u)).unwrap();
        assert!(
            r.trim_rad < prev,
            "trim {} rad at {u} m/s not below {prev}",
            r.trim_rad
        );
        prev = r.trim_rad;
    }
}

#[test]
fn more_deadrise_gives_less_lift_at_same_trim_and_wetted_length() {
    // The deadrise term −0.0065 β C_L0^0.6 is negative and grows with β.
    for (t_deg, lam, cv) in [(2.0, 1.0, 1.0), (4.0, 3.0, 4.0), (12.0, 4.0, 10.0)] {
        let c_l0 = zero_deadrise_lift(f64::to_radians(t_deg), lam, cv);
        let lifts: Vec<f64> = [10.0, 20.0, 30.0]
            .iter()
            .map(|b: &f64| lift_coefficient_deadrise(c_l0, b.to_radians()))
            .collect();
        assert!(
            lifts[0] < c_l0 && lifts[1] < lifts[0] && lifts[2] < lifts[1],
            "{lifts:?}"
        );
    }
}

#[test]
fn zero_deadrise_reduces_c_l_beta_to_c_l0() {
    for c_l0 in [1e-3, 0.05, 0.3, 2.0] {
        assert_eq!(lift_coefficient_deadrise(c_l0, 0.0), c_l0);
        let back = zero_deadrise_lift_from_c_l_beta(c_l0, 0.0).unwrap();
        assert!(rel(back, c_l0) < INVERSE_TOL);
    }
}

#[test]
fn inverse_fits_round_trip() {
    for beta_deg in [0.0, 10.0, 20.0, 30.0, 50.0] {
        for c_l_beta in [1e-3, 0.02, 0.1, 0.6, 3.0] {
            let beta = f64::to_radians(beta_deg);
            let c_l0 = zero_deadrise_lift_from_c_l_beta(c_l_beta, beta).unwrap();
            assert!(c_l0 >= c_l_beta);
            assert!(rel(lift_coefficient_deadrise(c_l0, beta), c_l_beta) < INVERSE_TOL);
        }
    }
    for t_deg in [0.5, 4.0, 15.0, 25.0] {
        for cv in [0.6, 3.0, 13.0] {
            for c_l0 in [1e-3, 0.05, 0.5, 5.0] {
                let t = f64::to_radians(t_deg);
                let lam = wetted_length_ratio(c_l0, t, cv).unwrap();
                assert!(rel(zero_deadrise_lift(t, lam, cv), c_l0) < INVERSE_TOL);
            }
        }
    }
    assert_eq!(zero_deadrise_lift_from_c_l_beta(0.0, 0.3), None);
    assert_eq!(wetted_length_ratio(0.1, 0.0, 3.0), None);
}

#[test]
fn centre_of_pressure_limits() {
    // l_p/(λ_w B) → 0.75 − 1/2.39 as C_v → 0 and → 0.75 as C_v → ∞.
    const LIMIT_TOL: f64 = 1e-9; // residual of the limit at C_v = 1e-6 / 1e6 is ~1e-12
    assert!((centre_of_pressure_m(2.0, 1e-6, 1.0) / 2.0 - (0.75 - 1.0 / 2.39)).abs() < LIMIT_TOL);
    assert!((centre_of_pressure_m(2.0, 1e6, 1.0) / 2.0 - 0.75).abs() < LIMIT_TOL);
}

#[test]
fn keel_chine_difference_and_cg_depth_match_geometry() {
    // L_k − L_c = B tanβ/(π tanτ), (L_k + L_c)/2 = λ_w B, and the keel at the transom
    // (x' = −LCG, z' = VCG) maps to depth L_k sinτ: z_G + LCG sinτ + VCG cosτ = L_k sinτ.
    for c in cases() {
        let r = savitsky(&c).unwrap();
        let diff = c.beam_m * c.deadrise_rad.tan() / (std::f64::consts::PI * r.trim_rad.tan());
        assert!(rel(r.keel_wetted_m - r.chine_wetted_m, diff) < CLOSED_FORM_TOL);
        assert!(
            rel(
                0.5 * (r.keel_wetted_m + r.chine_wetted_m),
                r.lambda_w * c.beam_m
            ) < CLOSED_FORM_TOL
        );
        let (s, co) = r.trim_rad.sin_cos();
        let transom_keel_depth = r.cg_depth_m + c.lcg_from_transom_m * s + c.vcg_m * co;
        assert!((transom_keel_depth - r.keel_wetted_m * s).abs() < CLOSED_FORM_TOL * c.vcg_m);
    }
}

#[test]
fn resistance_equals_horizontal_force_balance() {
    // Towed horizontally through G: R_T = N sinτ + D_f cosτ = Δ tanτ + D_f/cosτ.
    for c in cases() {
        let r = savitsky(&c).unwrap();
        let (s, co) = r.trim_rad.sin_cos();
        let horizontal = r.normal_force_n * s + r.friction_n * co;
        let model = c.weight_n * s / co + r.friction_n / co;
        assert!(rel(r.resistance_n, model) < CLOSED_FORM_TOL);
        assert!(rel(r.resistance_n, horizontal) < CLOSED_FORM_TOL);
        assert!(rel(r.resistance_over_weight, r.resistance_n / c.weight_n) < CLOSED_FORM_TOL);
        // The split: pressure N sinτ plus friction D_f cosτ, each as defined, summing to R_T.
        assert!(rel(r.pressure_resistance_n, r.normal_force_n * s) < CLOSED_FORM_TOL);
        assert!(rel(r.friction_resistance_n, r.friction_n * co) < CLOSED_FORM_TOL);
        assert!(
            rel(
                r.pressure_resistance_n + r.friction_resistance_n,
                r.resistance_n
            ) < CLOSED_FORM_TOL
        );
    }
}

#[test]
fn cg_rise_is_measured_from_the_callers_rest_depth() {
    // Rise up = rest depth − running depth (z down): a running G 1 cm shallower than at rest
    // has risen 1 cm.
    let r = savitsky(&fridsma_like(6.0)).unwrap();
    let rest = r.cg_depth_m + 0.01;
    assert!((r.cg_rise_m(rest) - 0.01).abs() < CLOSED_FORM_TOL);
}

#[test]
fn range_flags_fire_with_their_numbers() {
    // U0 = 0.8 m/s on B = 0.23 m: C_v = 0.8/√(9.80665 × 0.23) = 0.5327 < 0.6.
    let r = savitsky(&fridsma_like(0.8)).unwrap();
    assert!(!r.in_range);
    assert!(
        r.range_notes
            .iter()
            .any(|n| n.contains("C_v 0.533") && n.contains("0.6–13")),
        "{:?}",
        r.range_notes
    );
    // 5° deadrise is below Savitsky's 10°–30°.
    let mut c = fridsma_like(6.0);
    c.deadrise_rad = 5f64.to_radians();
    let r = savitsky(&c).unwrap();
    assert!(
        r.range_notes
            .iter()
            .any(|n| n == "deadrise 5.00° outside 10°–30°"),
        "{:?}",
        r.range_notes
    );
}

#[test]
fn range_notes_match_their_conditions() {
    // Each note is present exactly when its condition on the result holds.
    for u in [0.8, 1.5, 3.0, 6.0, 12.0, 20.0] {
        let r = savitsky(&fridsma_like(u)).unwrap();
        let t = r.trim_rad.to_degrees();
        let has = |p: &str| r.range_notes.iter().any(|n| n.starts_with(p));
        assert_eq!(
            has("trim "),
            !(2.0..=15.0).contains(&t),
            "{u}: {:?}",
            r.range_notes
        );
        assert_eq!(has("mean wetted length"), r.lambda_w > 4.0);
        assert_eq!(has("beam Froude"), !(0.6..=13.0).contains(&r.beam_froude));
        assert_eq!(has("chine wetted"), r.chine_wetted_m < 0.0);
        assert!(!has("deadrise"));
        assert_eq!(r.in_range, r.range_notes.is_empty());
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    type Setter = fn(&mut SavitskyInput, f64);
    let fields: [(&str, Setter); 9] = [
        ("beam_m", |c, v| c.beam_m = v),
        ("deadrise_rad", |c, v| c.deadrise_rad = v),
        ("lcg_from_transom_m", |c, v| c.lcg_from_transom_m = v),
        ("vcg_m", |c, v| c.vcg_m = v),
        ("weight_n", |c, v| c.weight_n = v),
        ("speed_m_s", |c, v| c.speed_m_s = v),
        ("density_kg_m3", |c, v| c.density_kg_m3 = v),
        ("kinematic_viscosity_m2_s", |c, v| {
            c.kinematic_viscosity_m2_s = v
        }),
        ("gravity_m_s2", |c, v| c.gravity_m_s2 = v),
    ];
    for (name, set) in fields {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut c = fridsma_like(6.0);
            set(&mut c, bad);
            match savitsky(&c) {
                Err(SavitskyError::InvalidInput { field, .. }) => assert_eq!(field, name),
                other => panic!("{name} = {bad}: {other:?}"),
            }
        }
    }
    let mut c = fridsma_like(6.0);
    c.deadrise_rad = 60f64.to_radians();
    assert!(matches!(
        savitsky(&c),
        Err(SavitskyError::InvalidInput {
            field: "deadrise_rad",
            ..
        })
    ));
    let mut c = fridsma_like(6.0);
    c.roughness_allowance = -1e-4;
    let e = savitsky(&c).unwrap_err();
    assert!(matches!(
        e,
        SavitskyError::InvalidInput {
            field: "roughness_allowance",
            ..
        }
    ));
    assert!(
        e.to_string().contains("roughness_allowance = -0.0001"),
        "{e}"
    );
}

#[test]
fn no_trim_root_reports_end_residuals() {
    // With G 20 m forward of the transom the pressure centre (at most λ_w B ≈ a few beams
    // aft of it) can never reach G: N(l_p − LCG) < 0 throughout, so no root, and the low-end
    // residual is negative.
    let mut c = fridsma_like(5.0);
    c.lcg_from_transom_m = 20.0;
    let e = savitsky(&c).unwrap_err();
    match &e {
        SavitskyError::NoTrimRoot {
            low_deg,
            high_deg,
            residual_low_n_m,
            ..
        } => {
            assert_eq!((*low_deg, *high_deg), TRIM_BRACKET_DEG);
            assert!(residual_low_n_m.unwrap() < 0.0);
        }
        other => panic!("{other:?}"),
    }
    assert!(
        e.to_string().starts_with("no running trim in 0.5°–25°"),
        "{e}"
    );
}
