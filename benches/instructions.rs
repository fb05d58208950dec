//! A fixed workload for instruction counts (callgrind), which, unlike timings, do not depend on
//! what else the machine is doing. `rhs_workload` evaluates the 64 sampled states of preset B in
//! the seed's wave `REPS` times; `accelerations_workload` the same through
//! `PlaningModel::accelerations` (the stages' path); `march_workload` marches preset B `STEPS` RK4 steps;
//! `run_case_workload` is one whole `run_case` of the one-run benchmark's case. Run
//! (benches/README.md):
//!
//! ```sh
//! valgrind --tool=callgrind --toggle-collect=instructions::rhs_workload \
//!     target/release/deps/instructions-<hash> 200
//! ```
//!
//! and divide the collected instructions by the printed station evaluations. A second argument
//! `offsets` (the same prism as a two-row offsets table) or `fridsma-bow` runs the same
//! workloads on the warped-hull path (cost per station against the prism's). Without valgrind
//! (`cargo bench --bench instructions`) it prints the wall-clock time of the same workloads.

mod common;

use planing::dynamics::{PlaningModel, State};
use planing::integrate::Scheme;
use planing::simulate::march;
use std::hint::black_box;
use std::ops::ControlFlow;
use std::time::Instant;

const REPS: usize = 50;
const STEPS: u64 = 500;

#[inline(never)]
fn rhs_workload(model: &PlaningModel, states: &[(f64, State)]) -> f64 {
    let mut acc = 0.0;
    for _ in 0..REPS {
        for (t, y) in states {
            acc += model.evaluate(*t, black_box(y)).z_ddot_m_s2;
        }
    }
    acc
}

#[inline(never)]
fn accelerations_workload(model: &PlaningModel, states: &[(f64, State)]) -> f64 {
    let mut acc = 0.0;
    for _ in 0..REPS {
        for (t, y) in states {
            acc += model.accelerations(*t, black_box(y))[0];
        }
    }
    acc
}

#[inline(never)]
fn run_case_workload(case: &planing::io::case::Case) -> f64 {
    planing::run::run_case(case)
        .expect("preset B runs")
        .response
        .expect("a wave run has a response")
        .heave_rao
}

#[inline(never)]
fn march_workload(model: &mut PlaningModel, t0: f64, y0: State) -> (State, u64) {
    let (y, stats) = march(model, Scheme::Rk4, common::DT_S, t0, y0, STEPS, |_| {
        ControlFlow::Continue(())
    })
    .expect("preset B marches");
    (y, stats.rhs_evaluations + stats.diagnostic_evaluations)
}

fn main() {
    // `cargo bench` passes `--bench`; a bare number chooses the stations.
    let stations = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(200usize);
    let case = common::preset_b_wave(stations, common::LAMBDA_OVER_L, common::H_OVER_B);
    let case = match std::env::args()
        .skip(1)
        .find(|a| a == "offsets" || a == "fridsma-bow")
    {
        Some(a) if a == "offsets" => common::prism_as_offsets(&case),
        Some(_) => common::with_fridsma_bow(&case),
        None => case,
    };
    println!("lines: {}", case.lines.kind());
    let (mut model, states) = common::sampled_states(&case);

    let wet: f64 = states
        .iter()
        .map(|(t, y)| model.evaluate(*t, y).integrals.wetted_keel_m)
        .sum::<f64>()
        / (states.len() as f64 * case.hull.length_m);
    println!(
        "wetted keel over the sampled states: {:.1} % of the length",
        100.0 * wet
    );
    let clock = Instant::now();
    black_box(rhs_workload(&model, &states));
    let rhs_s = clock.elapsed().as_secs_f64();
    let rhs_stations = (REPS * states.len() * stations) as f64;
    println!(
        "rhs_workload: {} evaluations x {stations} stations = {rhs_stations} station evaluations, {:.2} ns each (wall clock)",
        REPS * states.len(),
        1e9 * rhs_s / rhs_stations
    );

    let clock = Instant::now();
    black_box(accelerations_workload(&model, &states));
    println!(
        "accelerations_workload: the same {rhs_stations} station evaluations through PlaningModel::accelerations (what the stages take), {:.2} ns each (wall clock)",
        1e9 * clock.elapsed().as_secs_f64() / rhs_stations
    );

    let (t0, y0) = states[0];
    let clock = Instant::now();
    let (_, evaluations) = black_box(march_workload(&mut model, t0, y0));
    let march_s = clock.elapsed().as_secs_f64();
    let march_stations = (evaluations as usize * stations) as f64;
    println!(
        "march_workload: {STEPS} RK4 steps, {evaluations} evaluations x {stations} stations = {march_stations} station evaluations, {:.2} ns each (wall clock)",
        1e9 * march_s / march_stations
    );

    let clock = Instant::now();
    black_box(run_case_workload(&case));
    println!(
        "run_case_workload: one whole run_case, {:.1} ms (wall clock)",
        1e3 * clock.elapsed().as_secs_f64()
    );
}
