//! No heap allocation per step. The right-hand side runs millions of times per sweep;
//! an allocation in it (a `Vec` of stations, a boxed closure) would cost more than the physics
//! and serialise threads on the allocator. A counting global allocator holds the code to it:
//! every allocation made on the test's thread is counted, and the counts over a right-hand-side
//! evaluation and over a whole march (integrator stages, the observer's evaluation, the shared
//! evaluation, the divergence checks) must be zero. What a violation looks like: any count above
//! zero, growing with the number of evaluations or steps.

use planing::dynamics::{PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::hull::HullLines;
use planing::integrate::Scheme;
use planing::io::presets::{preset, regular_wave};
use planing::run::model_of;
use planing::simulate::march;
use planing::strip::QuadratureChoice;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ops::ControlFlow;

/// The system allocator, counting the allocations each thread makes.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the thread's counter may already be gone while the thread is being torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is a
// const-initialised thread-local `Cell`, which itself never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: forwarded with the caller's pointer, layout and size.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded with the caller's pointer and layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made on this thread while `f` runs.
fn allocations_in<T>(f: impl FnOnce() -> T) -> (u64, T) {
    let before = ALLOCATIONS.with(Cell::get);
    let out = f();
    (ALLOCATIONS.with(Cell::get) - before, out)
}

/// Preset B with `sections` stations, in the seed's wave or calm, and its calm attitude.
fn preset_b(sections: usize, waves: bool) -> (PlaningModel, State) {
    let mut file = preset("fridsma-b").unwrap();
    if waves {
        file.wave = Some(regular_wave(0.111, 3.0));
    }
    file.numerics.sections = sections;
    let model = model_of(&file.resolve().unwrap());
    let eq = steady_attitude(&model).unwrap();
    (model, [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0])
}

#[test]
fn a_right_hand_side_evaluation_allocates_nothing() {
    for sections in [7, 200, 1000] {
        for waves in [true, false] {
            let (model, y) = preset_b(sections, waves);
            let (n, sum) = allocations_in(|| {
                (0..100)
                    .map(|i| model.evaluate(0.01 * i as f64, &y).z_ddot_m_s2)
                    .sum::<f64>()
            });
            assert!(sum.is_finite());
            assert_eq!(n, 0, "{sections} stations, waves {waves}: {n} allocations");
        }
    }
}

#[test]
fn the_gauss_quadrature_allocates_nothing_either() {
    // The piecewise Gauss–Legendre rule locates keel entry and chine wetting per instant; it
    // must do so without a heap allocation too.
    let (uniform, y) = preset_b(200, true);
    let model = PlaningModel::of_hull(
        uniform.hull,
        HullLines::Prism,
        uniform.water,
        uniform.speed_m_s,
        uniform.wave,
        uniform.options,
        QuadratureChoice::Gauss { nodes_per_piece: 8 },
        uniform.ramp_s,
    );
    let (n, sum) = allocations_in(|| {
        (0..100)
            .map(|i| model.evaluate(0.01 * i as f64, &y).z_ddot_m_s2)
            .sum::<f64>()
    });
    assert!(sum.is_finite());
    assert_eq!(n, 0, "Gauss pieces: {n} allocations in 100 evaluations");
}

#[test]
fn hulls_with_lines_allocate_nothing_either() {
    // The warped example (an offsets table: per-station sections in the kernel, fixed breaks
    // and a local chine height in the Gauss pieces) and Fridsma's bow, in waves.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/patrol-11m.toml");
    let patrol = planing::io::case::CaseFile::read(&path)
        .unwrap()
        .resolve()
        .unwrap();
    let mut bow = preset("fridsma-b-r1275").unwrap();
    bow.wave = Some(regular_wave(0.111, 3.0));
    let bow = bow.resolve().unwrap();
    for case in [patrol, bow] {
        for choice in [
            QuadratureChoice::Uniform { sections: 200 },
            QuadratureChoice::Gauss { nodes_per_piece: 8 },
        ] {
            let mut c = case.clone();
            c.numerics.quadrature = choice;
            let model = model_of(&c);
            let eq = steady_attitude(&model).unwrap();
            let y = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
            let (n, sum) = allocations_in(|| {
                (0..100)
                    .map(|i| model.evaluate(0.01 * i as f64, &y).z_ddot_m_s2)
                    .sum::<f64>()
            });
            assert!(sum.is_finite());
            assert_eq!(n, 0, "{} {choice:?}: {n} allocations", c.name);
        }
    }
}

#[test]
fn a_march_allocates_nothing_per_step_under_every_scheme_and_dopri() {
    let (mut model, y0) = preset_b(200, true);
    for scheme in Scheme::EVERY {
        let mut seen = 0u64;
        let (n, result) = allocations_in(|| {
            march(&mut model, scheme, 0.002, 0.0, y0, 500, |s| {
                seen += u64::from(s.evaluation.integrals.wetted_keel_m > 0.0);
                ControlFlow::Continue(())
            })
        });
        let (_, stats) = result.unwrap();
        assert_eq!(stats.steps, 500);
        assert_eq!(seen, 501, "the observer saw the start and every step");
        assert_eq!(n, 0, "{scheme}: {n} allocations in a 500-step march");
    }
}

#[test]
fn an_irregular_sea_allocates_nothing_after_a_thread_s_first_evaluation() {
    // The irregular sums need a scratch row per field and station (a thread-local buffer,
    // `strip::kernel`): it grows on a thread's first evaluation at the largest station count and
    // is reused after, so evaluations and marches after the first allocate nothing.
    use planing::io::case::{WaveKind, WaveSpec};
    use planing::io::seaway::SpectrumKind;
    let mut file = preset("fridsma-b").unwrap();
    file.wave = Some(WaveSpec {
        kind: WaveKind::Irregular,
        spectrum: Some(SpectrumKind::Jonswap),
        significant_height_over_beam: Some(0.222),
        peak_period_s: Some(1.4),
        ..WaveSpec::default()
    });
    let mut model = model_of(&file.resolve().unwrap());
    let eq = steady_attitude(&model).unwrap();
    let y = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
    let _ = model.evaluate(0.0, &y);
    let (n, sum) = allocations_in(|| {
        (0..100)
            .map(|i| model.evaluate(0.01 * i as f64, &y).z_ddot_m_s2)
            .sum::<f64>()
    });
    assert!(sum.is_finite());
    assert_eq!(n, 0, "irregular sea: {n} allocations in 100 evaluations");
    let (n, result) = allocations_in(|| {
        march(&mut model, Scheme::Rk4, 0.001, 0.0, y, 500, |_| {
            ControlFlow::Continue(())
        })
    });
    assert!(result.is_ok());
    assert_eq!(n, 0, "irregular sea: {n} allocations in a 500-step march");
}
