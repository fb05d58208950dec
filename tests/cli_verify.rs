//! From the command line: `planing converge` (grid, reference, a diverging grid point
//! reported while the study goes on, resume from the journal, bad input) and `planing
//! sections`, and `run` with the adaptive integrator and the Gauss quadrature.

use assert_cmd::Command;
use std::path::Path;

fn planing() -> Command {
    Command::cargo_bin("planing").unwrap()
}

/// Model B at λ/L = 4, H/B = 0.111 for 5 s: 3 whole encounter cycles after the ramp, enough
/// for a response and cheap enough for a test.
const WAVE_ARGS: [&str; 8] = [
    "--preset",
    "fridsma-b",
    "--lambda-over-l",
    "4",
    "--h-over-b",
    "0.111",
    "--duration",
    "5",
];

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_owned).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_owned).collect())
        .collect();
    (header, rows)
}

fn col(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn converge_reports_a_diverged_point_goes_on_and_resumes_from_its_journal() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("conv");
    // pca at 0.05 s diverges; the rest of the grid runs.
    let args = |c: &mut Command| {
        c.arg("converge").args(WAVE_ARGS).args([
            "--quadrature",
            "gauss",
            "--sections",
            "4",
            "--dt",
            "0.05,0.01",
            "--integrators",
            "pca,rk4,dopri",
            "--rtol",
            "1e-5",
            "--resume",
            "--out",
        ]);
        c.arg(&out);
    };
    let mut first = planing();
    args(&mut first);
    // Every other run is written; the failed one makes the command exit with the documented
    // code for a sweep with failed points (3).
    let text = String::from_utf8(first.assert().code(3).get_output().stdout.clone()).unwrap();
    assert!(text.contains("1 failed"), "{text}");
    assert!(text.contains("pca 4 sections dt 0.05 s: failed"), "{text}");
    let (header, rows) = csv(&out.join("converge.csv"));
    for name in [
        "integrator",
        "sections",
        "dt_s",
        "rmse_heave",
        "rmse_pitch",
        "rmse_cg_accel",
        "rmse_bow_accel",
        "heave_max_mean",
        "heave_max_std",
        "relative_cost",
        "rhs_evaluations",
        "rejected_steps",
    ] {
        col(&header, name);
    }
    assert_eq!(rows.len(), 5, "2 pca + 2 rk4 + 1 dopri");
    let status = col(&header, "status");
    let reference: Vec<&Vec<String>> = rows.iter().filter(|r| r[status] == "reference").collect();
    assert_eq!(reference.len(), 1);
    let r = reference[0];
    assert_eq!(
        (
            r[col(&header, "integrator")].as_str(),
            r[col(&header, "dt_s")].as_str()
        ),
        ("rk4", "0.01")
    );
    // Every finished run other than the reference is another march, so it differs from it:
    // its RMSE is finite and positive (the reference's own is zero by definition).
    for row in rows
        .iter()
        .filter(|r| r[status] != "reference" && !r[status].starts_with("failed"))
    {
        for name in [
            "rmse_heave",
            "rmse_pitch",
            "rmse_cg_accel",
            "rmse_bow_accel",
        ] {
            let v: f64 = row[col(&header, name)].parse().unwrap();
            assert!(v.is_finite() && v > 0.0, "{name} = {v} in {row:?}");
        }
    }
    let failed: Vec<&Vec<String>> = rows
        .iter()
        .filter(|r| r[status].starts_with("failed"))
        .collect();
    assert_eq!(failed.len(), 1);
    assert!(
        failed[0][col(&header, "rmse_heave")].is_empty(),
        "no numbers for a failed run"
    );
    for f in [
        "table2.md",
        "converge_summary.json",
        "fig5_rmse_vs_dt.png",
        "fig6_heave_maxima.svg",
        "fig10_12_rmse_heave.png",
        "work_precision.png",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let journal = std::fs::read_to_string(out.join("converge.journal.jsonl")).unwrap();
    assert_eq!(journal.lines().count(), 5);
    // Resumed: everything is in the journal, nothing runs again, same table.
    let mut again = planing();
    args(&mut again);
    again.assert().code(3);
    let journal_after = std::fs::read_to_string(out.join("converge.journal.jsonl")).unwrap();
    assert_eq!(journal_after, journal, "no run repeated");
    assert_eq!(csv(&out.join("converge.csv")).1.len(), 5);
}

#[test]
fn converge_rejects_bad_lists_with_exit_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 5] = [
        (&["--integrators", "rk5"], "--integrators"),
        (&["--quadrature", "simpson"], "--quadrature"),
        (&["--sections", "1"], "numerics.sections"),
        (&["--dt", "0"], "--dt"),
        (&["--integrators", "dopri", "--rtol", "2"], "numerics.rtol"),
    ];
    for (bad, field) in cases {
        let out = dir.path().join("bad");
        let err = planing()
            .arg("converge")
            .args(WAVE_ARGS)
            .args(bad)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(2)
            .get_output()
            .stderr
            .clone();
        let err = String::from_utf8(err).unwrap();
        assert!(err.contains(field), "{bad:?}: {err}");
        assert!(!out.exists(), "{bad:?} wrote output");
    }
}

#[test]
fn sections_writes_distributions_integrals_and_the_force_study() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sec");
    let text = planing()
        .arg("sections")
        .args(WAVE_ARGS)
        .args([
            "--at",
            "4.0",
            "--compare",
            "80,160",
            "--force-sections",
            "40,80,160",
            "--gauss-nodes",
            "2,4,8",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(text).unwrap();
    assert!(text.contains("C_A") && text.contains("C_R"), "{text}");
    let (header, rows) = csv(&out.join("sections.csv"));
    for name in [
        "x_m",
        "f_total_n_m",
        "f_hydro_n_m",
        "f_crossflow_n_m",
        "f_buoyancy_n_m",
        "added_mass_kg_m",
        "added_mass_rate_kg_m_s",
        "added_mass_slope_kg_m2",
        "momentum_rate_n_m",
        "u_v_slope_n_m",
    ] {
        col(&header, name);
    }
    assert_eq!(rows.len(), 100, "the preset's 100 uniform stations");
    let (_, compare) = csv(&out.join("sections_compare.csv"));
    assert_eq!(compare.len(), 80 + 160);
    let (h, force) = csv(&out.join("force_convergence.csv"));
    assert_eq!(force.len(), 3 + 3);
    let rel = col(&h, "relative_rmse_total_force");
    // The finest of each quadrature is its own reference.
    assert_eq!(force[2][rel].parse::<f64>().unwrap(), 0.0);
    assert_eq!(force[5][rel].parse::<f64>().unwrap(), 0.0);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sections_summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["t_s"].as_f64().unwrap(), 4.0);
    assert!(summary["integrals"]["c_a"].as_f64().unwrap() > 0.0);
    assert_eq!(summary["needed"].as_array().unwrap().len(), 2);
    for f in [
        "fig1_sectional_forces.png",
        "fig9_added_mass.png",
        "fig7_8_force_convergence.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
}

#[test]
fn run_with_dopri_and_gauss_reports_steps_rejections_and_evaluations() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    let text = planing()
        .args(["presets", "fridsma-b"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let toml = String::from_utf8(text).unwrap().replace(
        "[numerics]",
        "[numerics]\nquadrature = \"gauss\"\nnodes_per_piece = 8\nrtol = 1e-7\natol = 1e-10",
    );
    std::fs::write(&case, toml).unwrap();
    let out = dir.path().join("run");
    planing()
        .arg("run")
        .arg(&case)
        .args([
            "--integrator",
            "dopri",
            "--dt",
            "0.005",
            "--lambda-over-l",
            "4",
            "--h-over-b",
            "0.111",
            "--duration",
            "5",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let (steps, rejected, rhs) = (
        s["steps"].as_u64().unwrap(),
        s["rejected_steps"].as_u64().unwrap(),
        s["rhs_evaluations"].as_u64().unwrap(),
    );
    // Dormand–Prince with first-same-as-last: 1 evaluation to start, 6 per attempt.
    assert_eq!(rhs, 1 + 6 * (steps + rejected), "{s}");
    assert!(steps > 0 && steps < 5000, "adaptive steps: {steps}");
    assert_eq!(s["resolved"]["numerics"]["quadrature"]["kind"], "gauss");
    assert_eq!(
        s["resolved"]["numerics"]["adaptive"]["rtol"]
            .as_f64()
            .unwrap(),
        1e-7
    );
    assert!(s["response"]["heave_rao"].as_f64().unwrap() > 1.0);
}

#[test]
fn bad_quadrature_and_tolerance_keys_name_the_field_with_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let base = String::from_utf8(
        planing()
            .args(["presets", "fridsma-b"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap();
    for (extra, field) in [
        (
            "quadrature = \"gauss\"\nnodes_per_piece = 0",
            "numerics.nodes_per_piece",
        ),
        (
            "quadrature = \"gauss\"\nnodes_per_piece = 65",
            "numerics.nodes_per_piece",
        ),
        ("rtol = 0.0", "numerics.rtol"),
        ("atol = -1.0", "numerics.atol"),
        ("quadrature = \"simpson\"", "quadrature"),
    ] {
        let case = dir.path().join("bad.toml");
        std::fs::write(
            &case,
            base.replace("[numerics]", &format!("[numerics]\n{extra}")),
        )
        .unwrap();
        let out = dir.path().join("out");
        let err = planing()
            .arg("run")
            .arg(&case)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(2)
            .get_output()
            .stderr
            .clone();
        let err = String::from_utf8(err).unwrap();
        assert!(err.contains(field), "{extra}: {err}");
        assert!(!out.exists());
    }
}
