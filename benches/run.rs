//! One preset-B regular-wave run, as issue 6 specifies it: λ/L = 3, H/B = 0.111, 10 s simulated,
//! Δt = 0.002 s, RK4, 200 stations.
//!
//! - `wave_march`: the run proper, the 10 s time march from the calm running attitude with the
//!   amplitude ramped in (5000 steps). The counter is station evaluations (evaluations
//!   computed × stations), so the throughput column reads as station evaluations per second.
//! - `run_case_whole`: everything `planing run` computes for this case: the hull at rest, the
//!   calm running attitude (nested root find) and its porpoising check (a calm march), the
//!   wave march with its full-resolution signals and history (stopping once the response is
//!   steady, at most 10 s), and the response analysis.

mod common;

use divan::Bencher;
use divan::counter::ItemsCount;
use planing::equilibrium::steady_attitude;
use planing::run::{model_of, run_case};
use planing::simulate::march;
use std::ops::ControlFlow;

fn main() {
    divan::main();
}

const STATIONS: usize = 200;

#[divan::bench(sample_count = 20, sample_size = 1)]
fn wave_march(bencher: Bencher) {
    let case = common::preset_b_wave(STATIONS, common::LAMBDA_OVER_L, common::H_OVER_B);
    let model = model_of(&case);
    let eq = steady_attitude(&model).expect("preset B has a calm attitude");
    let y0 = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
    let steps = (common::DURATION_S / common::DT_S).round() as u64;
    let run = |m: &mut planing::dynamics::PlaningModel| {
        march(
            m,
            case.numerics.integrator,
            common::DT_S,
            0.0,
            y0,
            steps,
            |s| {
                divan::black_box(s.evaluation.z_ddot_m_s2);
                ControlFlow::Continue(())
            },
        )
        .expect("preset B marches through the seed's wave")
    };
    let (_, stats) = run(&mut model.clone());
    let evaluations = stats.rhs_evaluations + stats.diagnostic_evaluations;
    bencher
        .counter(ItemsCount::new(evaluations as usize * STATIONS))
        .with_inputs(|| model.clone())
        .bench_local_values(|mut m| run(&mut m));
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn run_case_whole(bencher: Bencher) {
    let case = common::preset_b_wave(STATIONS, common::LAMBDA_OVER_L, common::H_OVER_B);
    bencher.bench_local(|| run_case(divan::black_box(&case)).expect("preset B runs"));
}
