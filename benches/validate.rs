//! The validation suite, `planing::validate::validate` (what `planing validate` computes before
//! it writes its report): calm-water speed sweeps of the β = 20°, 10° and 30° hulls and
//! Fridsma's own A and B, and the regular-wave RAO studies of A and B, on all threads. `accurate`
//! is the default numerics (RK4, Δt = 0.001 s, 100 stations), `quick` the `--quick` smoke run.

use divan::Bencher;
use planing::validate::{ACCURATE, QUICK, ValidationNumerics, validate};

fn main() {
    divan::main();
}

fn suite(bencher: Bencher, n: &ValidationNumerics) {
    bencher.bench_local(|| validate(divan::black_box(n), None, false).expect("validation runs"));
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn quick(bencher: Bencher) {
    suite(bencher, &QUICK);
}

#[divan::bench(sample_count = 1, sample_size = 1)]
fn accurate(bencher: Bencher) {
    suite(bencher, &ACCURATE);
}
