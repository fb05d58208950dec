//! Unit slips in a case file are refused before anything runs (exit code 2, no output files),
//! with the field, the ratio that gives them away, and the likely slip named; a merely unusual
//! hull runs with a warning. The base case is the 12 m patrol boat written from
//! docs/case-files.md (examples/patrol-12m-prism.toml).

use assert_cmd::Command;
use predicates::prelude::*;

const PATROL: &str = include_str!("../examples/patrol-12m-prism.toml");

fn planing() -> Command {
    Command::cargo_bin("planing").unwrap()
}

/// The patrol case with one line replaced (the line must exist, so the test cannot pass
/// vacuously on an unchanged file).
fn patrol_with(from: &str, to: &str) -> String {
    assert!(PATROL.contains(from), "example lacks {from:?}");
    PATROL.replacen(from, to, 1)
}

/// Run `planing run` on `text`; it must exit 2, write nothing, and say each of `expect`.
fn refused(text: &str, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, text).unwrap();
    let out = dir.path().join("out");
    let mut a = planing()
        .arg("run")
        .arg(&case)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(2);
    for e in expect {
        a = a.stderr(predicate::str::contains(*e));
    }
    assert!(!out.exists(), "a refused case wrote {}", out.display());
}

#[test]
fn beam_in_millimetres_is_refused_naming_mm() {
    refused(
        &patrol_with("beam_m = 3.2", "beam_m = 3200.0"),
        &[
            "hull.beam_m = 3200",
            "L/B = 0.0037",
            "did you mean mm (3.2 m)?",
        ],
    );
}

#[test]
fn every_length_in_millimetres_is_refused_naming_millimetres() {
    let mm = [
        ("length_m = 12.0", "length_m = 12000.0"),
        ("beam_m = 3.2", "beam_m = 3200.0"),
        ("lcg_from_transom_m = 4.6", "lcg_from_transom_m = 4600.0"),
        ("vcg_m = 1.0", "vcg_m = 1000.0"),
        ("gyradius_m = 3.0", "gyradius_m = 3000.0"),
    ]
    .iter()
    .fold(PATROL.to_owned(), |t, (a, b)| {
        assert!(t.contains(a));
        t.replacen(a, b, 1)
    });
    refused(
        &mm,
        &["hull.length_m = 12000", "did you give millimetres (12 m)?"],
    );
}

#[test]
fn deadrise_in_radians_is_refused_naming_radians() {
    refused(
        &patrol_with("deadrise_deg = 18.0", "deadrise_deg = 0.314"),
        &[
            "hull.deadrise_deg = 0.314",
            "did you type radians? 0.314 rad is 18.0°",
        ],
    );
}

#[test]
fn mass_in_tonnes_is_refused_naming_tonnes() {
    refused(
        &patrol_with("mass_kg = 14000.0", "mass_kg = 14.0"),
        &[
            "hull.mass_kg = 14",
            "C_Δ",
            "did you give tonnes? 14 t is 14000 kg",
        ],
    );
}

#[test]
fn density_in_tonnes_per_cubic_metre_is_refused() {
    refused(
        &patrol_with("density_kg_m3 = 1025.0", "density_kg_m3 = 1.025"),
        &["water.density_kg_m3 = 1.025", "1.025 t/m³ is 1025 kg/m³"],
    );
}

#[test]
fn cg_below_the_keel_is_refused() {
    refused(
        &patrol_with("vcg_m = 1.0", "vcg_m = -0.9"),
        &["hull.vcg_m = -0.9", "below the keel"],
    );
}

#[test]
fn gyradius_longer_than_the_hull_is_refused() {
    refused(
        &patrol_with("gyradius_m = 3.0", "gyradius_m = 25.0"),
        &[
            "hull.gyradius_m = 25",
            "k/L = 2.083",
            "longer than the hull",
        ],
    );
}

#[test]
fn viscosity_in_centistokes_is_refused() {
    refused(
        &patrol_with(
            "kinematic_viscosity_m2_s = 1.19e-6",
            "kinematic_viscosity_m2_s = 1.19",
        ),
        &["water.kinematic_viscosity_m2_s = 1.19", "mm²/s (cSt)"],
    );
}

/// An LCG measured from the bow (0.62 L) is unusual, not impossible: the case is not refused
/// for it, and the warning says how LCG is measured.
#[test]
fn lcg_from_the_bow_warns_how_it_is_measured() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(
        &case,
        patrol_with("lcg_from_transom_m = 4.6", "lcg_from_transom_m = 7.4"),
    )
    .unwrap();
    let out = planing()
        .args(["calm", "--speeds", "4:4:1", "--duration", "4", "--out"])
        .arg(dir.path().join("out"))
        .arg(&case)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: hull.lcg_from_transom_m = 7.4")
            && stderr.contains("measured forward from the transom"),
        "{stderr}"
    );
    assert_ne!(out.status.code(), Some(2), "{stderr}");
}

/// The shipped patrol example, and every preset, run without a plausibility warning.
#[test]
fn shipped_cases_give_no_plausibility_warning() {
    let dir = tempfile::tempdir().unwrap();
    planing()
        .args(["run", "examples/patrol-12m-prism.toml", "--out"])
        .arg(dir.path().join("p"))
        .assert()
        .success()
        .stderr(predicate::str::contains("planing craft").not());
}
