//! A 48-run RAO sweep of preset B on 1 and on 2 threads: λ/L = 1.0, 1.5, …, 6.5 (12) ×
//! H/B = 0.056, 0.083, 0.111, 0.139 (4), each run `planing::run::run_case` (rest, calm
//! attitude and its stability, the wave march, the response) at the one-run benchmark's
//! numerics (10 s, Δt = 0.002 s, RK4, 200 stations), through `planing::sweep::run` (the
//! engine every sweep uses) in a rayon pool pinned to the thread count. The counter is runs,
//! so the throughput column reads as runs per second; the speed-up is the ratio of the two.

mod common;

use divan::Bencher;
use divan::counter::ItemsCount;
use planing::io::case::Case;
use planing::run::run_case;
use planing::sweep::{self, Outcome};

fn main() {
    divan::main();
}

const STATIONS: usize = 200;
const LAMBDA_OVER_L: [f64; 12] = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5];
const H_OVER_B: [f64; 4] = [0.056, 0.083, 0.111, 0.139];

fn grid() -> Vec<Case> {
    LAMBDA_OVER_L
        .iter()
        .flat_map(|&l| {
            H_OVER_B
                .iter()
                .map(move |&h| common::preset_b_wave(STATIONS, l, h))
        })
        .collect()
}

/// The heave RAOs of the grid (the sweep's product), `None` where a run failed.
fn sweep(cases: &[Case]) -> Vec<Option<f64>> {
    let outcomes = sweep::run(
        cases,
        |c| format!("{:?}", c.wave),
        None,
        false,
        "bench",
        |c| {
            run_case(c)
                .map(|r| r.response.map(|x| x.heave_rao).unwrap_or(f64::NAN))
                .map_err(|e| e.to_string())
        },
    )
    .expect("no journal, no journal error");
    outcomes
        .into_iter()
        .map(|o| match o {
            Outcome::Done(h) => Some(h),
            Outcome::Failed(_) => None,
        })
        .collect()
}

#[divan::bench(args = [1, 2], sample_count = 3, sample_size = 1)]
fn rao_sweep_48(bencher: Bencher, threads: usize) {
    let cases = grid();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a rayon pool");
    bencher
        .counter(ItemsCount::new(cases.len()))
        .bench_local(|| pool.install(|| sweep(divan::black_box(&cases))));
}
