//! The plausibility bands (src/plausibility.rs) and the random physical cases of
//! tests/random_cases.rs describe the same craft: no hull drawn over the random cases'
//! ranges (L 0.5–30 m, L/B 3–7, β 5°–35°, C_Δ 0.3–0.9, LCG/L 0.30–0.45, VCG/B 0.15–0.40,
//! k/L 0.22–0.30, V/√L 2–8, H/B up to 0.4, λ/L 1–8, fresh water) is refused as implausible; a
//! warning (an unusual deadrise, say) is allowed. A unit slip on any of them (×1000 on a
//! length, degrees typed as radians, kg as tonnes) is refused.

use planing::io::case::{CaseFile, HullSpec, NumericsSpec, SpeedSpec};
use planing::io::presets;
use planing::model::ModelOptions;
use planing::plausibility::{Scope, Severity, check};
use planing::water::Water;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};

fn file(
    (l, lb, beta, cd): (f64, f64, f64, f64),
    (lcg, vcg, k, v): (f64, f64, f64, f64),
    wave: Option<(f64, f64)>,
) -> CaseFile {
    let water = Water::default();
    let b = l / lb;
    CaseFile {
        name: Some("draw".into()),
        hull: HullSpec {
            length_m: l,
            beam_m: b,
            deadrise_deg: beta,
            lcg_from_transom_m: lcg * l,
            vcg_m: vcg * b,
            mass_kg: Some(cd * water.density_kg_m3 * b.powi(3)),
            displacement_m3: None,
            gyradius_m: k * l,
            offsets: None,
            interpolation: None,
            bow: None,
        },
        speed: SpeedSpec {
            v_over_sqrt_l: Some(v),
            ..SpeedSpec::default()
        },
        water,
        wave: wave.map(|(h, l)| presets::regular_wave(h, l)),
        numerics: NumericsSpec::default(),
        model: ModelOptions::default(),
    }
}

fn errors(f: &CaseFile) -> Vec<String> {
    let case = f.resolve().expect("drawn case is valid");
    check(f, &case, Scope::ALL)
        .into_iter()
        .filter(|x| x.severity == Severity::Error)
        .map(|x| x.to_string())
        .collect()
}

#[test]
fn random_physical_cases_are_never_refused_as_implausible() {
    let mut runner = TestRunner::new(Config {
        cases: 2000,
        rng_seed: RngSeed::Fixed(18),
        failure_persistence: None,
        ..Config::default()
    });
    let strategy = (
        (0.5..30.0f64, 3.0..7.0f64, 5.0..35.0f64, 0.3..0.9f64),
        (0.30..0.45f64, 0.15..0.40f64, 0.22..0.30f64, 2.0..8.0f64),
        prop::option::of((0.001..0.4f64, 1.0..8.0f64)),
    );
    runner
        .run(&strategy, |(h, m, w)| {
            let e = errors(&file(h, m, w));
            prop_assert!(e.is_empty(), "{e:?}");
            Ok(())
        })
        .unwrap();
}

/// A change a user's unit slip makes to a case file.
type Slip = fn(&mut CaseFile);

#[test]
fn unit_slips_on_a_random_case_range_hull_are_refused() {
    let base = || file((12.0, 3.75, 18.0, 0.42), (0.38, 0.31, 0.25, 4.8), None);
    assert!(errors(&base()).is_empty());
    let slips: [(&str, Slip); 6] = [
        ("hull.beam_m", |f| f.hull.beam_m *= 1000.0),
        ("hull.length_m", |f| f.hull.length_m *= 1000.0),
        ("hull.deadrise_deg", |f| {
            f.hull.deadrise_deg = f.hull.deadrise_deg.to_radians()
        }),
        ("hull.mass_kg", |f| {
            f.hull.mass_kg = f.hull.mass_kg.map(|m| m / 1000.0)
        }),
        ("water.density_kg_m3", |f| f.water.density_kg_m3 /= 1000.0),
        ("hull.gyradius_m", |f| f.hull.gyradius_m *= 10.0),
    ];
    for (field, slip) in slips {
        let mut f = base();
        slip(&mut f);
        let e = errors(&f);
        assert!(
            e.first().is_some_and(|m| m.starts_with(field)),
            "{field}: {e:?}"
        );
    }
}
