//! Case-file fuzzing with proptest, on a fixed seed and a fixed budget.
//!
//! Four generators feed the parser and the validator (the contract they must meet is in
//! `case_file_common/contract.rs`): arbitrary unicode text, "token soup" built from the schema's
//! own tables, keys and value forms, the shipped example files with random edits, and
//! structurally valid case files whose numbers are drawn from everything an f64 can be (NaN,
//! ±inf, ±0, subnormals, ±huge, ordinary). A single-field generator also checks that a value
//! outside a field's own range is rejected naming exactly that field, and a value inside it is
//! never blamed on an unrelated field.
//!
//! Budget: `PLANING_FUZZ_CASES` cases per generator (default 2000; parsing and validation take
//! microseconds, so CI spends about a second here) on fixed seeds, shifted by
//! `PLANING_FUZZ_SEED` (default 0). A longer search on new inputs:
//! `PLANING_FUZZ_CASES=200000 PLANING_FUZZ_SEED=1000 cargo test --release --test case_file_fuzz -- --nocapture`.

mod case_file_common;

use case_file_common::contract::{Verdict, check_file, check_text};
use planing::io::case::{CaseError, CaseFile, MAX_STEPS};
use planing::io::presets;
use planing::model::AddedMassCoefficient;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use std::collections::BTreeMap;
use std::sync::Mutex;

const EXAMPLES: [&str; 5] = [
    include_str!("../examples/fridsma-a.toml"),
    include_str!("../examples/fridsma-b.toml"),
    include_str!("../examples/fridsma-b-regular-waves.toml"),
    include_str!("../examples/fridsma-j.toml"),
    include_str!("../examples/fridsma-m.toml"),
];

fn budget() -> u32 {
    std::env::var("PLANING_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000)
}

/// Added to every generator's seed: `PLANING_FUZZ_SEED` explores new inputs (default 0).
fn seed_offset() -> u64 {
    std::env::var("PLANING_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0)
}

/// A runner with a fixed seed (reproducible in CI) and no failure files written.
fn runner(seed: u64) -> TestRunner {
    TestRunner::new(Config {
        cases: budget(),
        rng_seed: RngSeed::Fixed(seed + seed_offset()),
        failure_persistence: None,
        ..Config::default()
    })
}

/// Run `strategy` through `check`, tally the verdicts, print them, and fail on a violation.
fn fuzz<S: Strategy>(
    name: &str,
    seed: u64,
    strategy: S,
    check: impl Fn(&S::Value) -> Result<Verdict, String>,
) where
    S::Value: std::fmt::Debug,
{
    let tally = Mutex::new(BTreeMap::<String, usize>::new());
    let result = runner(seed).run(&strategy, |v| {
        let verdict = check(&v).map_err(TestCaseError::fail)?;
        let key = match verdict {
            Verdict::ParseError => "parse error".to_owned(),
            Verdict::Invalid(f) => format!("invalid {f}"),
            Verdict::Resolved => "resolved".to_owned(),
        };
        *tally.lock().unwrap().entry(key).or_default() += 1;
        Ok(())
    });
    let tally = tally.into_inner().unwrap();
    let total: usize = tally.values().sum();
    println!("{name}: {total} executions (with shrinking), verdicts {tally:?}");
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
}

/// Every kind of f64, the special ones often.
fn wild_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        Just(5e-324),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(-1.0),
        any::<f64>(),
        -1e3..1e3f64,
        (-300.0..300.0f64).prop_map(|e| 10f64.powf(e)),
        (-300.0..300.0f64).prop_map(|e| -(10f64.powf(e))),
    ]
}

/// A value for a TOML key: numbers in every spelling, strings, booleans, arrays, tables, dates.
fn toml_value() -> impl Strategy<Value = String> {
    prop_oneof![
        wild_f64().prop_map(|v| format!("{v:?}")),
        wild_f64().prop_map(|v| format!("{v:e}")),
        any::<i64>().prop_map(|v| v.to_string()),
        (0usize..20_000).prop_map(|v| v.to_string()),
        prop::sample::select(vec![
            "\"dopri\"",
            "\"gauss\"",
            "nan",
            "+nan",
            "-nan",
            "inf",
            "+inf",
            "-inf",
            "1e400",
            "-1e400",
            "1e-400",
            "0x10",
            "0o7",
            "0b1",
            "1_000",
            "1.",
            ".5",
            "+1.5",
            "07",
            "true",
            "false",
            "\"payne\"",
            "\"rk4\"",
            "\"pce\"",
            "\"regular\"",
            "\"signed\"",
            "\"cos\"",
            "\"\"",
            "\"..\"",
            "\"a/b\"",
            "\"\\u001b[2J\"",
            "[]",
            "[1, 2]",
            "{}",
            "{ a = 1 }",
            "1979-05-27",
            "'''x'''",
            "\"unterminated",
        ])
        .prop_map(str::to_owned),
        "[ -~]{0,12}".prop_map(|s| format!("\"{}\"", s.replace(['"', '\\'], ""))),
    ]
}

const KEYS: &[&str] = &[
    "name",
    "length_m",
    "beam_m",
    "deadrise_deg",
    "lcg_from_transom_m",
    "vcg_m",
    "mass_kg",
    "displacement_m3",
    "gyradius_m",
    "speed_m_s",
    "speed_kn",
    "v_over_sqrt_l",
    "beam_froude",
    "density_kg_m3",
    "kinematic_viscosity_m2_s",
    "gravity_m_s2",
    "kind",
    "height_m",
    "height_over_beam",
    "length_m",
    "length_over_hull",
    "integrator",
    "dt_s",
    "duration_s",
    "sections",
    "output_interval_s",
    "ramp_periods",
    "steady_cycles",
    "steady_tolerance",
    "quadrature",
    "nodes_per_piece",
    "rtol",
    "atol",
    "added_mass_coefficient",
    "crossflow_drag_coefficient",
    "crossflow_sign",
    "buoyancy_factor",
    "transom_correction",
    "transom_on_buoyancy",
    "exit_rule",
    "immersion",
    "friction",
    "roughness_allowance",
    "orbital_depth_decay",
    "hydrodynamic",
    "hull.length_m",
    "\"quoted key\"",
    "bogus",
];

const HEADERS: &[&str] = &[
    "[hull]",
    "[speed]",
    "[water]",
    "[wave]",
    "[numerics]",
    "[model]",
    "[[hull]]",
    "[hull.sub]",
    "[bogus]",
    "[",
    "[]",
    "",
    "# comment",
];

/// One line of TOML-like text.
fn toml_line() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => (prop::sample::select(KEYS), toml_value()).prop_map(|(k, v)| format!("{k} = {v}")),
        1 => prop::sample::select(HEADERS).prop_map(str::to_owned),
        1 => "\\PC{0,20}",
    ]
}

#[test]
fn arbitrary_unicode_text_is_parsed_or_rejected_with_a_line() {
    fuzz("unicode text", 1, "\\PC*|.*", |t: &String| check_text(t));
}

/// An edit that keeps the file's TOML shape: drop a line, give a `key = value` line another
/// value (valid or wild), or add a line of a schema key (positions modulo the line count).
#[derive(Clone, Debug)]
enum KeyEdit {
    Drop(usize),
    Revalue(usize, String),
    Add(usize, String),
}

fn key_edit() -> impl Strategy<Value = KeyEdit> {
    prop_oneof![
        1 => any::<usize>().prop_map(KeyEdit::Drop),
        3 => (any::<usize>(), toml_value()).prop_map(|(i, v)| KeyEdit::Revalue(i, v)),
        1 => (any::<usize>(), prop::sample::select(KEYS), toml_value())
            .prop_map(|(i, k, v)| KeyEdit::Add(i, format!("{k} = {v}"))),
    ]
}

fn apply_key_edit(text: &str, e: &KeyEdit) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let n = lines.len().max(1);
    match e {
        KeyEdit::Drop(i) if !lines.is_empty() => {
            lines.remove(i % n);
        }
        KeyEdit::Revalue(i, v) => {
            if let Some(l) = lines.get_mut(i % n)
                && let Some((k, _)) = l.split_once(" = ")
            {
                *l = format!("{k} = {v}");
            }
        }
        KeyEdit::Add(i, l) => lines.insert(i % (lines.len() + 1), l.clone()),
        KeyEdit::Drop(_) => {}
    }
    lines.join("\n")
}

#[test]
fn example_files_with_keys_dropped_added_or_revalued_resolve_or_name_a_field() {
    fuzz(
        "key edits",
        6,
        (0..EXAMPLES.len(), prop::collection::vec(key_edit(), 0..4)),
        |(i, edits): &(usize, Vec<KeyEdit>)| {
            let text = edits
                .iter()
                .fold(EXAMPLES[*i].to_owned(), |t, e| apply_key_edit(&t, e));
            check_text(&text)
        },
    );
}

#[test]
fn token_soup_from_the_schema_is_parsed_or_rejected_clearly() {
    fuzz(
        "token soup",
        2,
        prop::collection::vec(toml_line(), 0..40).prop_map(|l| l.join("\n")),
        |t: &String| check_text(t),
    );
}

/// One edit of a text: delete a span, insert a line or characters, replace a line, or
/// duplicate a line (positions taken modulo the text's length).
#[derive(Clone, Debug)]
enum Edit {
    Delete(usize, usize),
    InsertLine(usize, String),
    InsertChars(usize, String),
    ReplaceLine(usize, String),
    DuplicateLine(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1usize..30).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), toml_line()).prop_map(|(a, l)| Edit::InsertLine(a, l)),
        (any::<usize>(), "\\PC{1,4}|[\\[\\]=\"'#.,{}]").prop_map(|(a, s)| Edit::InsertChars(a, s)),
        (any::<usize>(), toml_line()).prop_map(|(a, l)| Edit::ReplaceLine(a, l)),
        any::<usize>().prop_map(Edit::DuplicateLine),
    ]
}

fn apply(text: &str, e: &Edit) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let at = |a: usize, n: usize| if n == 0 { 0 } else { a % n };
    match e {
        Edit::Delete(a, n) => {
            let s = at(*a, chars.len());
            let end = (s + n).min(chars.len());
            chars[..s].iter().chain(&chars[end..]).collect()
        }
        Edit::InsertChars(a, ins) => {
            let s = at(*a, chars.len() + 1);
            let mut out: String = chars[..s].iter().collect();
            out.push_str(ins);
            out.extend(&chars[s..]);
            out
        }
        Edit::InsertLine(a, l) => {
            lines.insert(at(*a, lines.len() + 1), l.clone());
            lines.join("\n")
        }
        Edit::ReplaceLine(a, l) => {
            if !lines.is_empty() {
                let i = at(*a, lines.len());
                lines[i] = l.clone();
            }
            lines.join("\n")
        }
        Edit::DuplicateLine(a) => {
            if !lines.is_empty() {
                let i = at(*a, lines.len());
                lines.insert(i, lines[i].clone());
            }
            lines.join("\n")
        }
    }
}

#[test]
fn edited_example_files_are_parsed_or_rejected_clearly() {
    fuzz(
        "edited examples",
        3,
        (0..EXAMPLES.len(), prop::collection::vec(edit(), 1..8)),
        |(i, edits): &(usize, Vec<Edit>)| {
            let text = edits
                .iter()
                .fold(EXAMPLES[*i].to_owned(), |t, e| apply(&t, e));
            check_text(&text)
        },
    );
}

/// Every number of preset B in waves, each drawn from [`wild_f64`], sections and a name too.
#[test]
fn structurally_valid_files_with_arbitrary_numbers_resolve_or_name_a_field() {
    // Each number is the preset's own value (index-matched below) most of the time, so that
    // checks late in validation are reached too.
    let numbers = prop::collection::vec(prop::option::weighted(0.15, wild_f64()), 23);
    let strategy = (
        numbers,
        any::<bool>(),
        any::<bool>(),
        prop_oneof![4 => Just(40usize), 1 => 0usize..20_000],
        prop_oneof![
            4 => Just(None),
            1 => prop::option::of("\\PC{0,12}|[./\\\\]{1,3}"),
        ],
    );
    fuzz(
        "arbitrary numbers",
        4,
        strategy,
        |(drawn, by_mass, with_duration, sections, name)| {
            const BASE: [f64; 23] = [
                1.15, 0.23, 20.0, 0.44, 0.06, 0.29235, 0.0074, 6.0, 999.1, 1.1386e-6, 9.80665,
                0.111, 3.0, -1.0, 0.002, 0.01, 3.0, 5.0, 1.0, 1.33, 0.5, 0.0, 0.005,
            ];
            let v: Vec<f64> = drawn
                .iter()
                .zip(BASE)
                .map(|(d, b)| d.unwrap_or(b))
                .collect();
            let mut f = presets::preset("fridsma-b").unwrap();
            f.name = name.clone();
            let h = &mut f.hull;
            (h.length_m, h.beam_m, h.deadrise_deg) = (v[0], v[1], v[2]);
            (h.lcg_from_transom_m, h.vcg_m, h.gyradius_m) = (v[3], v[4], v[5]);
            (h.mass_kg, h.displacement_m3) = if *by_mass {
                (Some(v[6]), None)
            } else {
                (None, Some(v[6]))
            };
            f.speed.v_over_sqrt_l = Some(v[7]);
            f.water.density_kg_m3 = v[8];
            f.water.kinematic_viscosity_m2_s = v[9];
            f.water.gravity_m_s2 = v[10];
            let mut w = presets::regular_wave(v[11], v[12]);
            if v[13] > 0.0 {
                (w.height_m, w.height_over_beam) = (Some(v[13]), None);
            }
            f.wave = Some(w);
            let n = &mut f.numerics;
            (n.dt_s, n.output_interval_s, n.ramp_periods) = (v[14], v[15], v[16]);
            n.duration_s = with_duration.then_some(v[17]);
            n.sections = *sections;
            n.steady_tolerance = v[22];
            n.steady_cycles = *sections % 7;
            let m = &mut f.model;
            m.added_mass_coefficient = AddedMassCoefficient::Constant(v[18]);
            m.crossflow_drag_coefficient = v[19];
            m.buoyancy_factor = v[20];
            m.roughness_allowance = v[21];
            check_file(&f)
        },
    );
}

/// One field of a valid base case, with its own allowed range and the fields whose checks
/// depend on it (a cross-field rule may name them instead).
struct Field {
    name: &'static str,
    set: fn(&mut CaseFile, f64),
    own_range: fn(f64) -> bool,
    related: &'static [&'static str],
}

fn pos(v: f64) -> bool {
    v.is_finite() && v > 0.0
}
fn nonneg(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// Steps and the default duration depend on every input of the encounter period.
const TIMING: &[&str] = &["numerics.dt_s", "wave.length_m", "wave.height_m"];

const FIELDS: &[Field] = &[
    Field {
        name: "hull.length_m",
        set: |f, v| f.hull.length_m = v,
        own_range: pos,
        related: &[
            "hull.lcg_from_transom_m",
            "speed.v_over_sqrt_l",
            "numerics.dt_s",
            "wave.length_m",
            "wave.length_over_hull",
            "wave.height_m",
        ],
    },
    Field {
        name: "hull.beam_m",
        set: |f, v| f.hull.beam_m = v,
        own_range: pos,
        related: &["wave.height_m", "wave.height_over_beam"],
    },
    Field {
        name: "hull.deadrise_deg",
        set: |f, v| f.hull.deadrise_deg = v,
        own_range: |v| v > 0.0 && v < 60.0,
        related: &[],
    },
    Field {
        name: "hull.lcg_from_transom_m",
        set: |f, v| f.hull.lcg_from_transom_m = v,
        own_range: |v| v > 0.0 && v < 1.15,
        related: &[],
    },
    Field {
        name: "hull.vcg_m",
        set: |f, v| f.hull.vcg_m = v,
        own_range: f64::is_finite,
        related: &[],
    },
    Field {
        name: "hull.displacement_m3",
        set: |f, v| f.hull.displacement_m3 = Some(v),
        own_range: pos,
        related: &["hull.gyradius_m"],
    },
    Field {
        name: "hull.gyradius_m",
        set: |f, v| f.hull.gyradius_m = v,
        own_range: pos,
        related: &[],
    },
    Field {
        name: "speed.v_over_sqrt_l",
        set: |f, v| f.speed.v_over_sqrt_l = Some(v),
        own_range: pos,
        related: TIMING,
    },
    Field {
        name: "water.density_kg_m3",
        set: |f, v| f.water.density_kg_m3 = v,
        own_range: pos,
        related: &["hull.displacement_m3", "hull.gyradius_m"],
    },
    Field {
        name: "water.kinematic_viscosity_m2_s",
        set: |f, v| f.water.kinematic_viscosity_m2_s = v,
        own_range: pos,
        related: &[],
    },
    Field {
        name: "water.gravity_m_s2",
        set: |f, v| f.water.gravity_m_s2 = v,
        own_range: pos,
        related: &[
            "hull.displacement_m3",
            "numerics.dt_s",
            "wave.length_m",
            "wave.height_m",
        ],
    },
    Field {
        name: "wave.height_over_beam",
        set: |f, v| f.wave.as_mut().unwrap().height_over_beam = Some(v),
        own_range: pos,
        related: &["wave.height_m"],
    },
    Field {
        name: "wave.length_over_hull",
        set: |f, v| f.wave.as_mut().unwrap().length_over_hull = Some(v),
        own_range: pos,
        related: TIMING,
    },
    Field {
        name: "numerics.dt_s",
        set: |f, v| f.numerics.dt_s = v,
        // At most the base case's duration; at least the step that keeps its longest march
        // (its own, or the 20 s calm stability march) within MAX_STEPS.
        own_range: |v| {
            let d = base_case().resolve().unwrap().numerics.duration_s;
            (d.max(20.0) / MAX_STEPS..=d).contains(&v)
        },
        related: &[],
    },
    Field {
        name: "numerics.duration_s",
        set: |f, v| f.numerics.duration_s = Some(v),
        own_range: pos,
        related: &["numerics.dt_s"],
    },
    Field {
        name: "numerics.output_interval_s",
        set: |f, v| f.numerics.output_interval_s = v,
        own_range: pos,
        related: &[],
    },
    Field {
        name: "numerics.ramp_periods",
        set: |f, v| f.numerics.ramp_periods = v,
        own_range: nonneg,
        related: &["numerics.dt_s"],
    },
    Field {
        name: "numerics.steady_tolerance",
        set: |f, v| f.numerics.steady_tolerance = v,
        own_range: pos,
        related: &[],
    },
    Field {
        name: "model.added_mass_coefficient",
        set: |f, v| f.model.added_mass_coefficient = AddedMassCoefficient::Constant(v),
        own_range: pos,
        related: &[],
    },
    Field {
        name: "model.crossflow_drag_coefficient",
        set: |f, v| f.model.crossflow_drag_coefficient = v,
        own_range: nonneg,
        related: &[],
    },
    Field {
        name: "model.buoyancy_factor",
        set: |f, v| f.model.buoyancy_factor = v,
        own_range: nonneg,
        related: &[],
    },
    Field {
        name: "model.roughness_allowance",
        set: |f, v| f.model.roughness_allowance = v,
        own_range: nonneg,
        related: &[],
    },
    Field {
        name: "model.wetting_factor",
        set: |f, v| f.model.wetting_factor = Some(v),
        own_range: |v| v.is_finite() && (0.5..=3.0).contains(&v),
        related: &[],
    },
];

/// Preset B in regular waves, λ/L = 3, H/B = 0.111.
fn base_case() -> CaseFile {
    let mut f = presets::preset("fridsma-b").unwrap();
    f.wave = Some(presets::regular_wave(0.111, 3.0));
    f
}

/// True when resolve rejects `f` by a rule on a derived quantity ("a value whose … is finite").
fn overflow_rule(f: &CaseFile) -> bool {
    matches!(f.resolve(), Err(CaseError::Invalid { allowed, .. }) if allowed.contains("whose"))
}

/// Preset B in regular waves (λ/L = 3, H/B = 0.111) with one field set to an arbitrary value:
/// outside the field's own range it must be rejected naming exactly that field; inside it,
/// it may only be rejected by a cross-field rule on a related field.
#[test]
fn one_bad_field_is_named_and_one_good_field_is_not_blamed() {
    fuzz(
        "one field",
        5,
        (0..FIELDS.len(), wild_f64()),
        |(i, v): &(usize, f64)| {
            let field = &FIELDS[*i];
            let mut f = base_case();
            (field.set)(&mut f, *v);
            let verdict = check_file(&f)?;
            let named = match f.resolve() {
                Ok(_) => None,
                Err(CaseError::Invalid { field, .. }) => Some(field),
                Err(e) => return Err(format!("unexpected error {e}")),
            };
            let own = (field.own_range)(*v);
            match (own, named.as_deref()) {
                (false, Some(n)) if n == field.name => Ok(verdict),
                (false, other) => Err(format!(
                    "{} = {v:?} is outside its range but resolve named {other:?}",
                    field.name
                )),
                (true, None) => Ok(verdict),
                (true, Some(n)) if field.related.contains(&n) => Ok(verdict),
                // A value in range whose derived quantity overflows (M g, M k², U) is named.
                (true, Some(n)) if n == field.name && overflow_rule(&f) => Ok(verdict),
                (true, Some(n)) => Err(format!(
                    "{} = {v:?} is inside its range but resolve blamed {n}",
                    field.name
                )),
            }
        },
    );
}
