//! Wagner's wetted width on the seed's prismatic model B at V/√L 6, λ/L 3, H/B 0.111 (MODEL.md,
//! "Wetted width of an entering section"): an independent implementation of the same equations
//! gave a mean upward CG acceleration of 0.80 g and a bow acceleration of 3.6 g with Wagner
//! (0.33 g and 1.86 g with von Kármán). A cross-check of our implementation, not a target we
//! tuned to: the band is the 10 %, wide enough for differences in numerics (steps,
//! stations, where the statistic's cycles start) and far narrower than the factor of 2.4
//! between the two rules, so a Wagner factor lost in ṁ_a or the chine-wetting point fails it.
//!
//! Numerics: the example's (RK4, Δt 1 ms, 100 stations).

use planing::io::presets::{preset, regular_wave};
use planing::model::WettedWidth;
use planing::run::{Response, run_case};

const CROSS_CHECK_BAND: f64 = 0.10;

fn preset_b(wetted_width: WettedWidth) -> Response {
    let mut f = preset("fridsma-b").unwrap();
    f.wave = Some(regular_wave(0.111, 3.0));
    f.numerics.sections = 100;
    f.numerics.dt_s = 0.001;
    f.numerics.duration_s = Some(12.0);
    f.model.wetted_width = wetted_width;
    run_case(&f.resolve().unwrap()).unwrap().response.unwrap()
}

#[test]
fn wagner_accelerations_of_model_b_agree_with_an_independent_implementation() {
    let r = preset_b(WettedWidth::Wagner);
    for (name, ours, theirs) in [("CG", r.cg_accel_g, 0.80), ("bow", r.bow_accel_g, 3.6)] {
        assert!(
            (ours / theirs - 1.0).abs() < CROSS_CHECK_BAND,
            "{name} acceleration {ours} g vs the independent {theirs} g"
        );
    }
}

#[test]
fn von_karman_accelerations_of_model_b_agree_with_an_independent_implementation() {
    // The seed's rule against the same implementation's 0.33 g at λ/L 3 (MODEL.md); the bow
    // figure the issue quotes at λ/L 2 is not for this point, so only the CG is checked.
    let r = preset_b(WettedWidth::VonKarman);
    assert!(
        (r.cg_accel_g / 0.33 - 1.0).abs() < CROSS_CHECK_BAND,
        "CG acceleration {} g vs 0.33 g",
        r.cg_accel_g
    );
}
