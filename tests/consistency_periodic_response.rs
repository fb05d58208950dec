//! n-periodic wave responses (period doubling and beyond) on a real run: model B in waves of
//! H/B 0.222 at λ/L 4 (the wave in which it flies; Fridsma tested this height) settles into a
//! response that repeats every 4 encounter cycles. With the default `numerics.steady_max_period`
//! (4) the run is steady with n = 4 over K + 1 = 6 whole 4-cycles; with 1 (period-1 states only,
//! the detector before n-periodic states were recognised) the same run never becomes steady.
//! The double amplitude over a whole n-cycle bounds every per-cycle one from above, so it is at
//! least the RAO (the mean per-cycle double amplitude).

use planing::io::presets::{preset, regular_wave};
use planing::run::{StopReason, run_case};

fn case(max_period: usize) -> planing::io::case::CaseFile {
    let mut f = preset("fridsma-b").unwrap();
    f.wave = Some(regular_wave(0.222, 4.0));
    f.numerics.steady_max_period = max_period;
    f
}

#[test]
fn model_b_in_larger_waves_repeats_every_four_encounters_and_is_steady_only_with_period_detection()
{
    let r = run_case(&case(4).resolve().unwrap()).unwrap();
    let resp = r.response.unwrap();
    assert_eq!(resp.steady.stop, StopReason::Steady);
    assert_eq!(resp.steady.period_cycles, 4, "{:?}", resp.steady);
    assert_eq!(resp.cycles, (5 + 1) * 4);
    assert!(resp.heave_n_cycle_double_amplitude >= resp.heave_rao);
    assert!(resp.pitch_n_cycle_double_amplitude >= resp.pitch_rao);
    // The alternation is visible in the spread of the maxima.
    assert!(resp.heave.maxima.std_dev > 0.05 * resp.heave.maxima.mean.abs());

    let one = run_case(&case(1).resolve().unwrap())
        .unwrap()
        .response
        .unwrap();
    assert_eq!(one.steady.stop, StopReason::MaxDuration);
    assert_eq!(one.steady.period_cycles, 1);
}

#[test]
fn model_b_flying_in_fridsmas_largest_waves_period_doubles_once_its_impacts_are_resolved() {
    // H/B 0.333, λ/L 3: the hull flies on alternate encounters (heave maxima alternate by a
    // factor of about 3). At the seed's Δt 1 ms the re-entry peaks, resolved to a step, jitter
    // by up to 0.7 % between landings, above the 0.5 % tolerance: no periodic state, flagged
    // with the hint to refine Δt. At Δt 0.5 ms the jitter is below the tolerance and the
    // response is steady with period 2, with the same RAOs within the unsteady record's spread.
    let mut f = preset("fridsma-b").unwrap();
    f.wave = Some(regular_wave(0.333, 3.0));
    let coarse = run_case(&f.resolve().unwrap()).unwrap();
    let rc = coarse.response.unwrap();
    assert_eq!(rc.steady.stop, StopReason::MaxDuration);
    let warned = planing::diagnostics::check_run(&coarse)
        .into_iter()
        .any(|w| w.to_string().contains("a smaller numerics.dt_s"));
    assert!(warned, "the unsteady warning says the hull flies");
    f.numerics.dt_s = 0.0005;
    let fine = run_case(&f.resolve().unwrap()).unwrap().response.unwrap();
    assert_eq!(fine.steady.stop, StopReason::Steady);
    assert_eq!(fine.steady.period_cycles, 2);
    assert!(fine.flight.unwrap().flew());
    // Both are means of the same alternation (the unsteady window of 50 cycles holds 25 whole
    // 2-cycles): they agree within the standard errors of its mean maximum and mean minimum,
    // std/√N each.
    let n = rc.cycles as f64;
    let se = (rc.heave.maxima.std_dev + rc.heave.minima.std_dev) / n.sqrt();
    assert!(
        (fine.heave_rao - rc.heave_rao).abs() <= se,
        "{} vs {} (±{se})",
        fine.heave_rao,
        rc.heave_rao
    );
    assert!(fine.heave_n_cycle_double_amplitude > 1.5 * fine.heave_rao);
}

#[test]
fn a_longest_period_outside_one_to_eight_is_rejected_naming_the_field() {
    for bad in [0, 9] {
        let e = case(bad).resolve().unwrap_err().to_string();
        assert!(e.contains("numerics.steady_max_period"), "{e}");
    }
}
