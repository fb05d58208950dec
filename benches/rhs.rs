//! One right-hand-side evaluation (`PlaningModel::evaluate`) of preset B in the seed's wave, at
//! 50, 200 and 1000 stations. Each iteration evaluates the 64 states of one encounter period;
//! the counter is station evaluations (stations × 64), so divan's throughput column reads as
//! station evaluations per second. `rhs_offsets` is the same hull given as a two-row offsets
//! table (the warped-hull kernel: every station's own section from its arrays) and
//! `rhs_fridsma_bow` preset B with Fridsma's bow, for the cost per station of per-station
//! geometry against the prism's.

mod common;

use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

#[divan::bench(args = [50, 200, 1000])]
fn rhs(bencher: Bencher, stations: usize) {
    let case = common::preset_b_wave(stations, common::LAMBDA_OVER_L, common::H_OVER_B);
    let (model, states) = common::sampled_states(&case);
    bencher
        .counter(ItemsCount::new(stations * states.len()))
        .bench_local(|| {
            let mut acc = 0.0;
            for (t, y) in &states {
                let e = model.evaluate(*t, divan::black_box(y));
                acc += e.z_ddot_m_s2 + e.theta_ddot_rad_s2;
            }
            acc
        });
}

#[divan::bench(args = [200, 1000])]
fn rhs_offsets(bencher: Bencher, stations: usize) {
    let case = common::preset_b_wave(stations, common::LAMBDA_OVER_L, common::H_OVER_B);
    let case = common::prism_as_offsets(&case);
    bench_case(bencher, &case, stations);
}

#[divan::bench(args = [200, 1000])]
fn rhs_fridsma_bow(bencher: Bencher, stations: usize) {
    let case = common::preset_b_wave(stations, common::LAMBDA_OVER_L, common::H_OVER_B);
    let case = common::with_fridsma_bow(&case);
    bench_case(bencher, &case, stations);
}

fn bench_case(bencher: Bencher, case: &planing::io::case::Case, stations: usize) {
    let (model, states) = common::sampled_states(case);
    bencher
        .counter(ItemsCount::new(stations * states.len()))
        .bench_local(|| {
            let mut acc = 0.0;
            for (t, y) in &states {
                let e = model.evaluate(*t, divan::black_box(y));
                acc += e.z_ddot_m_s2 + e.theta_ddot_rad_s2;
            }
            acc
        });
}
