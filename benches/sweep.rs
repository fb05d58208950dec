//! A 48-run RAO sweep of preset B on 1 and on 2 threads: `planing::rao::run_study` (what
//! `planing rao` runs: the calm running condition solved once, then every grid point's wave run
//! from it, in parallel through `planing::sweep::run`) over λ/L = 1.0, 1.5, …, 6.5 (12) ×
//! H/B = 0.056, 0.083, 0.111, 0.139 (4), at the one-run benchmark's numerics (RK4,
//! Δt = 0.002 s, 200 stations, at most 10 s, stopping once steady), in a rayon pool pinned to
//! the thread count. The counter is runs, so the throughput column reads as runs per second;
//! the speed-up is the ratio of the two.

mod common;

use divan::Bencher;
use divan::counter::ItemsCount;
use planing::rao::{RaoStudy, run_study};

fn main() {
    divan::main();
}

const STATIONS: usize = 200;
const LAMBDA_OVER_L: [f64; 12] = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5];
const H_OVER_B: [f64; 4] = [0.056, 0.083, 0.111, 0.139];

fn study() -> RaoStudy {
    let mut file = planing::io::presets::preset("fridsma-b").expect("preset B exists");
    let case = common::preset_b_wave(STATIONS, common::LAMBDA_OVER_L, common::H_OVER_B);
    file.numerics.sections = STATIONS;
    file.numerics.dt_s = case.numerics.dt_s;
    file.numerics.duration_s = Some(case.numerics.duration_s);
    file.numerics.integrator = case.numerics.integrator;
    RaoStudy {
        label: "bench".into(),
        file,
        h_over_b: H_OVER_B.to_vec(),
        lambda_over_l: LAMBDA_OVER_L.to_vec(),
    }
}

#[divan::bench(args = [1, 2], sample_count = 3, sample_size = 1)]
fn rao_sweep_48(bencher: Bencher, threads: usize) {
    let study = study();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a rayon pool");
    bencher
        .counter(ItemsCount::new(LAMBDA_OVER_L.len() * H_OVER_B.len()))
        .bench_local(|| {
            let sweep = pool
                .install(|| run_study(divan::black_box(&study), None, false))
                .expect("the grid is valid");
            assert!(
                sweep.rows.iter().all(|r| r.stop != "failed"),
                "every run of the grid succeeds"
            );
            sweep
        });
}
