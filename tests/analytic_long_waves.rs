//! The long-wave limit (MODEL.md, "Post-processing"): as λ/L → ∞ the hull follows the wave, so
//! heave and pitch RAOs tend to 1. Pitch approaches slowly, because the wave's vertical
//! acceleration modulates the effective weight and so the trim; hence the bands (heave
//! within 3 % of 1, pitch within 10 % at λ/L = 60) and the check that pitch is closer to 1 at
//! λ/L = 120 than at 60.
//!
//! Numerics: 40 stations and Δt = 2 ms. Long waves change the immersion slowly and smoothly
//! (encounter periods of 4–8 s), so neither the station count nor the step limits accuracy
//! here; the run covers the ramp and at least six steady encounter cycles.

use planing::io::presets::{preset, regular_wave};
use planing::run::{Response, run_case};

const HEAVE_BAND: f64 = 0.03;
const PITCH_BAND: f64 = 0.10;

fn long_wave(lambda_over_l: f64) -> Response {
    let mut f = preset("fridsma-a").unwrap();
    f.wave = Some(regular_wave(0.111, lambda_over_l));
    f.numerics.sections = 40;
    f.numerics.dt_s = 0.002;
    f.numerics.output_interval_s = 0.1;
    let case = f.resolve().unwrap();
    let period = case
        .wave
        .regular()
        .unwrap()
        .encounter_period_s(case.speed_m_s);
    f.numerics.duration_s = Some((3.0 + 14.0) * period);
    run_case(&f.resolve().unwrap()).unwrap().response.unwrap()
}

#[test]
fn raos_tend_to_one_in_long_waves() {
    let r60 = long_wave(60.0);
    assert!(
        (r60.heave_rao - 1.0).abs() < HEAVE_BAND,
        "heave RAO at λ/L 60: {}",
        r60.heave_rao
    );
    assert!(
        (r60.pitch_rao - 1.0).abs() < PITCH_BAND,
        "pitch RAO at λ/L 60: {}",
        r60.pitch_rao
    );
    let r120 = long_wave(120.0);
    assert!(
        (r120.pitch_rao - 1.0).abs() < (r60.pitch_rao - 1.0).abs(),
        "pitch RAO must approach 1: {} at λ/L 60, {} at 120",
        r60.pitch_rao,
        r120.pitch_rao
    );
    assert!(
        (r120.heave_rao - 1.0).abs() < HEAVE_BAND,
        "heave RAO at λ/L 120: {}",
        r120.heave_rao
    );
}
