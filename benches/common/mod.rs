//! Shared set-up for the benchmarks: preset B in the seed's regular wave and states sampled from
//! its steady response, so that every benchmark measures the hull as it actually runs.

#![allow(dead_code)]

use planing::dynamics::{PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::integrate::Scheme;
use planing::io::case::Case;
use planing::io::presets::{preset, regular_wave};
use planing::run::model_of;
use planing::simulate::march;
use std::ops::ControlFlow;

/// The wave: λ/L = 3, H/B = 0.111 (Fridsma's and the seed's central case).
pub const LAMBDA_OVER_L: f64 = 3.0;
pub const H_OVER_B: f64 = 0.111;
/// The numerics for the one-run benchmark: 10 s at Δt = 0.002 s with RK4.
pub const DT_S: f64 = 0.002;
pub const DURATION_S: f64 = 10.0;

/// Preset B (`fridsma-b`) in a regular wave of `h_over_b`, `lambda_over_l`, with `sections`
/// stations, RK4, Δt = 0.002 s, 10 s.
pub fn preset_b_wave(sections: usize, lambda_over_l: f64, h_over_b: f64) -> Case {
    let mut file = preset("fridsma-b").expect("preset B exists");
    file.wave = Some(regular_wave(h_over_b, lambda_over_l));
    file.numerics.sections = sections;
    file.numerics.dt_s = DT_S;
    file.numerics.duration_s = Some(DURATION_S);
    file.numerics.integrator = Scheme::Rk4;
    file.resolve()
        .expect("preset B in the seed's wave is a valid case")
}

/// How many states [`sampled_states`] returns: one encounter period in 64 phases.
pub const SAMPLES: usize = 64;

/// `SAMPLES` states `(t, y)` spread over the last encounter period of a march from the calm
/// attitude through the ramp and one further period: the right-hand side as the run sees it,
/// every wave phase (and so every wetted length) equally represented.
pub fn sampled_states(case: &Case) -> (PlaningModel, Vec<(f64, State)>) {
    let mut model = model_of(case);
    let eq = steady_attitude(&model).expect("preset B has a calm attitude");
    let period = case
        .wave
        .regular()
        .unwrap()
        .encounter_period_s(case.speed_m_s);
    let end = case.numerics.ramp_s + 2.0 * period;
    let steps = (end / DT_S).round() as u64;
    let start = end - period;
    let mut all = Vec::new();
    march(
        &mut model,
        Scheme::Rk4,
        DT_S,
        0.0,
        [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0],
        steps,
        |s| {
            if s.t_s >= start {
                all.push((s.t_s, *s.state));
            }
            ControlFlow::Continue(())
        },
    )
    .expect("preset B marches through the seed's wave");
    let stride = all.len() as f64 / SAMPLES as f64;
    let states = (0..SAMPLES)
        .map(|i| all[(i as f64 * stride) as usize])
        .collect();
    (model, states)
}

/// Preset B's prism given as a two-row offsets table (transom and stem, the same B, β and
/// straight keel): the same hull and states as [`preset_b_wave`] through the warped-hull path,
/// for the cost per station of per-station geometry against the prism's.
pub fn prism_as_offsets(case: &Case) -> Case {
    use planing::hull::{HullLines, Interpolation, Offsets, OffsetsRow};
    let h = &case.hull;
    let hc = h.chine_height_m();
    let row = |x: f64| OffsetsRow {
        x_from_transom_m: x,
        keel_height_m: 0.0,
        chine_half_beam_m: 0.5 * h.beam_m,
        chine_height_m: hc,
    };
    let rows = vec![row(0.0), row(h.length_m)];
    let mut c = case.clone();
    c.lines = HullLines::Offsets(std::sync::Arc::new(Offsets::new(
        "prism.csv".into(),
        rows,
        Interpolation::Pchip,
    )));
    c
}

/// Preset B with Fridsma's bow (MODEL.md's closed form).
pub fn with_fridsma_bow(case: &Case) -> Case {
    let mut c = case.clone();
    c.lines = planing::hull::HullLines::FridsmaBow;
    c
}
