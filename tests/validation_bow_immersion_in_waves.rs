//! Bow immersion in waves (MODEL.md, "Fridsma's bow"): in regular waves of λ/L 1–4 (H/B 0.111)
//! the keel of model B is wet to the stem for 15–43 % of each cycle, by an independent
//! implementation of the same prismatic model. `run` must warn with that fraction of the
//! analysed cycles, as `calm` flags a steady attitude wet to the bow. The independent figures
//! are a cross-check, not a target: the band allows ±3 points for the different quadrature
//! and steady window, far below the 28-point spread across λ/L that the warning reports.

use planing::diagnostics::{Warning, check_run};
use planing::io::presets::{preset, regular_wave};
use planing::run::run_case;

/// Percentage points between this model's and the independent implementation's fractions.
const CROSS_CHECK_BAND_PCT: f64 = 3.0;

fn bow_wet_fraction_pct(lambda_over_l: f64) -> Option<f64> {
    let mut f = preset("fridsma-b").unwrap();
    f.wave = Some(regular_wave(0.111, lambda_over_l));
    let r = run_case(&f.resolve().unwrap()).unwrap();
    check_run(&r).into_iter().find_map(|w| match w {
        Warning::BowImmersedInWaves { fraction_pct, .. } => Some(fraction_pct),
        _ => None,
    })
}

#[test]
fn model_b_keel_is_wet_to_the_stem_for_part_of_each_cycle_and_run_says_how_much() {
    // The independent figures at the ends of the range: 15 % at λ/L 1, 43 % at λ/L 3.
    for (lambda_over_l, expected_pct) in [(1.0, 15.0), (3.0, 43.0)] {
        let got = bow_wet_fraction_pct(lambda_over_l).expect("a bow-immersion warning");
        assert!(
            (got - expected_pct).abs() <= CROSS_CHECK_BAND_PCT,
            "λ/L {lambda_over_l}: {got:.1} % of the cycle, independent {expected_pct} %"
        );
    }
    // In long waves the hull follows the surface at its calm attitude, whose wetted keel
    // (0.95 m of 1.15 m) stays short of the stem: no warning.
    assert_eq!(bow_wet_fraction_pct(10.0), None);
}
