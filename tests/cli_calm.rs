//! `planing calm` input handling (issue 3, item 5): bad speed ranges are rejected with the
//! value and the allowed form, exit code 2 and no output files; speeds below the planing
//! range run but warn on stderr with their numbers.

use assert_cmd::Command;
use predicates::prelude::PredicateBooleanExt;
use predicates::str::contains;

fn planing() -> Command {
    Command::cargo_bin("planing").expect("the planing binary is built for integration tests")
}

#[test]
fn bad_speed_ranges_exit_2_naming_value_and_form_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (flag, text, expect) in [
        ("--speeds", "6:4:0.5", "FROM 6 > TO 4: the range is empty"),
        ("--speeds", "4:6", "three numbers FROM:TO:STEP"),
        ("--speeds", "0:6:1", "FROM is 0"),
        ("--speeds", "4:6:0", "STEP is 0"),
        ("--speeds", "4:fast:1", "TO \"fast\" is not a number"),
        ("--speeds-m-s", "3:4:0.0001", "at most 1000 speeds"),
    ] {
        let out = dir.path().join("out");
        planing()
            .args(["calm", "--preset", "fridsma-b", flag, text, "--out"])
            .arg(&out)
            .assert()
            .code(2)
            .stderr(contains(format!("{flag} = \"{text}\"")))
            .stderr(contains(expect));
        assert!(!out.exists(), "{flag} {text}: no output directory");
    }
}

#[test]
fn other_bad_calm_options_exit_2_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    for extra in [
        &["--speeds", "4:6:1", "--porpoising-threshold-deg", "0"][..],
        &["--speeds", "4:6:1", "--porpoising-cycles", "0"][..],
        &["--speeds", "4:6:1", "--v-over-sqrt-l", "5"][..],
        &["--speeds", "4:6:1", "--preset", "fridsma-x"][..],
        // Neither --speeds nor --speeds-m-s (a clap usage error, also exit 2).
        &[][..],
    ] {
        let mut cmd = planing();
        cmd.args(["calm", "--out"]).arg(&out);
        if !extra.contains(&"--preset") {
            cmd.args(["--preset", "fridsma-b"]);
        }
        cmd.args(extra).assert().code(2);
        assert!(!out.exists(), "{extra:?}: no output directory");
    }
}

#[test]
fn speeds_below_the_planing_range_warn_with_numbers_and_still_run() {
    // V/√L 2 on the 1.15 m model is 1.999 m/s, C_v = 1.999/√(9.80665 × 0.23) = 1.33. Coarse
    // numerics and a short march: this test is about the warning, not the physics.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    planing()
        .args(["calm", "--preset", "fridsma-b", "--speeds", "2:4:2"])
        .args(["--sections", "40", "--dt", "0.002", "--duration", "4"])
        .arg("--out")
        .arg(&out)
        .assert()
        .success()
        .stderr(contains("1 speed below the planing range"))
        .stderr(contains("V/√L 2.00 (1.999 m/s, C_v 1.33)"))
        .stderr(contains("omits wave-making"))
        .stderr(contains("V/√L 4.00 (").not());
    assert!(out.join("calm.csv").is_file());
}
