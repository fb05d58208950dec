//! Clear diagnostics for numerics that cannot work, through `planing run`.
//! Warnings go to stderr and to summary.json (`warnings`: kind, message and the numbers);
//! a porpoising calm run where a steady attitude is required is an error (exit 1, no output
//! files) that gives the limit cycle; a hull that leaves the water flies and lands.
//!
//! Numerics are coarse (40 stations, 2 ms) except where the point is that they are too coarse:
//! the verdicts tested here (flying, porpoising) hold at these settings, and each run takes a
//! fraction of a second.

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

fn planing() -> Command {
    Command::cargo_bin("planing").unwrap()
}

const COARSE: [&str; 4] = ["--sections", "40", "--dt", "0.002"];

fn summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn kinds(s: &Value) -> Vec<String> {
    s["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap().to_owned())
        .collect()
}

#[test]
fn a_fine_case_has_no_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let a = planing()
        .args(["run", "--preset", "fridsma-b"])
        .args(COARSE)
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    assert!(!String::from_utf8_lossy(&a.get_output().stderr).contains("warning"));
    assert_eq!(kinds(&summary(dir.path())), Vec::<String>::new());
}

#[test]
fn coarse_step_and_sections_are_warned_with_their_numbers() {
    // λ/L = 1 at V/√L 6: T_e = 2π/(ω + kU) ≈ 0.157 s, so 5 ms gives about 31 steps per period
    // (< 50); 10 stations on λ = L give 10 per wavelength (< 20).
    let dir = tempfile::tempdir().unwrap();
    let a = planing()
        .args(["run", "--preset", "fridsma-b", "--lambda-over-l", "1"])
        .args(["--h-over-b", "0.111", "--sections", "10", "--dt", "0.005"])
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let stderr = String::from_utf8_lossy(&a.get_output().stderr).to_string();
    assert!(
        stderr.contains("warning: time step 0.005 s is coarse") && stderr.contains("31.4 steps"),
        "{stderr}"
    );
    assert!(
        stderr.contains("warning: 10 sections are too few") && stderr.contains("≥ 20"),
        "{stderr}"
    );
    let s = summary(dir.path());
    // These numerics also keep the response from settling, and model B's keel reaches the stem
    // for part of each cycle at λ/L 1 (MODEL.md: 15–43 % at λ/L 1–4): both are said too.
    assert_eq!(
        kinds(&s),
        [
            "coarse_time_step",
            "coarse_sections",
            "unsteady_response",
            "bow_immersed_in_waves"
        ]
    );
    let w = &s["warnings"];
    // Steps per period is T_e/dt with T_e the run's own encounter period.
    let period = s["response"]["encounter_period_s"].as_f64().unwrap();
    let per = w[0]["steps_per_period"].as_f64().unwrap();
    assert!(
        (per - period / 0.005).abs() < 1e-9,
        "{per} vs {}",
        period / 0.005
    );
    assert_eq!(w[1]["stations_per_wavelength"].as_f64().unwrap(), 10.0);
    assert_eq!(w[1]["suggested_sections"].as_u64().unwrap(), 20);
}

#[test]
fn a_speed_below_the_planing_range_is_warned() {
    let dir = tempfile::tempdir().unwrap();
    planing()
        .args(["run", "--preset", "fridsma-b", "--v-over-sqrt-l", "2"])
        .args(COARSE)
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success()
        .stderr(predicates::str::contains(
            "below the planing range V/√L ≥ 3",
        ));
    let s = summary(dir.path());
    assert_eq!(kinds(&s), ["speed_below_planing"]);
    let v = s["warnings"][0]["v_over_sqrt_l"].as_f64().unwrap();
    // V/√L through m/s and back: equal to round-off.
    assert!((v - 2.0).abs() < 1e-12, "{v}");
}

#[test]
fn a_flying_hull_flies_on_lands_and_reports_its_flights() {
    // Model B at V/√L 6 in steep waves of λ/L = 3, H/B = 0.4 (H/λ = 0.027) is thrown clear of
    // the water on every encounter. With no section wet only weight acts (MODEL.md), so the
    // run continues ballistically, re-enters, and reports its flights; it reaches no periodic
    // state, which `warnings` says.
    let dir = tempfile::tempdir().unwrap();
    let a = planing()
        .args([
            "run",
            "--preset",
            "fridsma-b",
            "--lambda-over-l",
            "3",
            "--h-over-b",
            "0.4",
        ])
        .args(COARSE)
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success();
    let stdout = String::from_utf8_lossy(&a.get_output().stdout).to_string();
    assert!(stdout.contains("the hull left the water"), "{stdout}");
    let s = summary(dir.path());
    let f = &s["flight"];
    let flights = f["flights"].as_u64().unwrap();
    assert!(flights > 10, "{f}");
    assert_eq!(f["landings"].as_u64().unwrap(), flights);
    let frac = f["airborne_fraction"].as_f64().unwrap();
    assert!(frac > 0.0 && frac < 1.0, "{frac}");
    let peak = f["reentry_cg_accel_highest_g"].as_f64().unwrap();
    assert!(peak > 0.0 && peak < 50.0, "{peak}");
    let w = &s["response"]["flight"];
    assert!(w["flights"].as_u64().unwrap() > 0, "{w}");
}

#[test]
fn porpoising_is_a_warning_and_an_error_where_a_steady_attitude_is_required() {
    // Model J (β = 10°) porpoises at V/√L 7 at these numerics (its calm march keeps a pitch
    // limit cycle of about 5.7° double amplitude, far above the 0.1° threshold).
    let args = ["run", "--preset", "fridsma-j", "--v-over-sqrt-l", "7"];
    let dir = tempfile::tempdir().unwrap();
    planing()
        .args(args)
        .args(COARSE)
        .arg("--out")
        .arg(dir.path())
        .assert()
        .success()
        .stderr(predicates::str::contains("warning: the calm run porpoises"));
    let s = summary(dir.path());
    assert_eq!(kinds(&s), ["porpoising"]);
    let w = &s["warnings"][0];
    assert!(
        w["pitch_double_amplitude_deg"].as_f64().unwrap() > w["threshold_deg"].as_f64().unwrap()
    );
    assert_eq!(s["equilibrium"]["stable"], false);

    let out = dir.path().join("required");
    planing()
        .args(args)
        .args(COARSE)
        .arg("--require-steady")
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1)
        .stderr(predicates::str::contains(
            "a steady running attitude was required, but the calm run porpoises: pitch double amplitude",
        ));
    assert!(
        !out.exists(),
        "no output when the required steady attitude does not exist"
    );
}
