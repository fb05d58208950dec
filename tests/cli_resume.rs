//! Interrupted sweeps. A real `planing calm`, `planing rao`,
//! `planing converge` and `planing validate` are started as child processes, killed once a
//! few runs are in their journal (SIGKILL, and separately SIGINT), and resumed with `--resume`. The resumed sweep must run only what is
//! missing (the journal ends with exactly one record per run) and write a CSV equal byte for
//! byte to that of an uninterrupted sweep (converge.csv: every column but its two wall-time
//! ones, which differ between any two sweeps). A kill can also cut a journal line short: the
//! SIGKILL cases append such a partial line before resuming.
//!
//! SIGINT stops a sweep cleanly: the runs in flight finish and are journaled, no result file is
//! written, and the exit code is 130 with a message saying how to resume.
//!
//! The sweeps are sized so that each run takes a noticeable time (fine steps) while a whole
//! sweep stays a few seconds: the kill lands mid-sweep, which the test checks.

#![cfg(unix)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Runs in the journal before the kill.
const KILL_AFTER: usize = 3;
/// Longest wait for a child (s): far above a sweep's few seconds, only to stop a hung test.
const PATIENCE_S: f64 = 120.0;

unsafe extern "C" {
    fn kill(pid: i32, sig: i32) -> i32;
}
const SIGINT: i32 = 2;

struct Sweep {
    /// Subcommand and arguments, without `--out` and `--resume`.
    args: &'static [&'static str],
    csv: &'static str,
    journal: &'static str,
    runs: usize,
    /// Columns holding wall times, which no two sweeps share, resumed or not: left out of the
    /// comparison (every other column must match exactly).
    timing_columns: &'static [&'static str],
}

/// 16 speeds of preset B in calm water, 20 s calm marches at 0.5 ms with 60 stations.
const CALM: Sweep = Sweep {
    args: &[
        "calm",
        "--preset",
        "fridsma-b",
        "--speeds",
        "4:7.75:0.25",
        "--sections",
        "60",
        "--dt",
        "0.0005",
    ],
    csv: "calm.csv",
    journal: "calm.journal.jsonl",
    runs: 16,
    timing_columns: &[],
};

/// 12 wavelengths of preset B at H/B 0.111, 0.4 ms steps with 50 stations.
const RAO: Sweep = Sweep {
    args: &[
        "rao",
        "--preset",
        "fridsma-b",
        "--lambda-over-l",
        "1.5:7:0.5",
        "--h-over-b",
        "0.111",
        "--sections",
        "50",
        "--dt",
        "0.0004",
    ],
    csv: "rao.csv",
    journal: "rao.journal.jsonl",
    runs: 12,
    timing_columns: &[],
};

/// 18 convergence runs of preset B (2 section counts × 3 steps × 3 integrators, 4 s each).
/// converge.csv reports each run's wall time and the cost relative to the cheapest run.
const CONVERGE: Sweep = Sweep {
    args: &[
        "converge",
        "--preset",
        "fridsma-b",
        "--duration",
        "4",
        "--sections",
        "60,80",
        "--dt",
        "0.001,0.0005,0.00025",
        "--integrators",
        "pce,rk4,rkf",
    ],
    csv: "converge.csv",
    journal: "converge.journal.jsonl",
    runs: 18,
    timing_columns: &["wall_time_s", "relative_cost"],
};

/// The validation suite at its default (accurate) numerics: 17 calm speeds, then 76 wave runs
/// (52 at H/B 0.111, 24 for models A and B at H/B 0.222 and 0.333);
/// killed during the wave runs. Each model's wave table must come out the same.
const VALIDATE: Sweep = Sweep {
    args: &["validate"],
    csv: "waves-fridsma-b.csv",
    journal: "waves.journal.jsonl",
    runs: 76,
    timing_columns: &[],
};

fn command(s: &Sweep, out: &Path, resume: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_planing"));
    c.args(s.args).arg("--out").arg(out);
    if resume {
        c.arg("--resume");
    }
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

fn run_to_end(s: &Sweep, out: &Path, resume: bool) -> Output {
    let o = command(s, out, resume).output().unwrap();
    assert!(
        o.status.success(),
        "{:?} failed: {}",
        s.args,
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Complete lines in the journal (a partial last line does not count).
fn journal_lines(path: &Path) -> usize {
    std::fs::read(path)
        .map(|b| b.iter().filter(|&&c| c == b'\n').count())
        .unwrap_or(0)
}

/// Wait until `n` runs are journaled; the sweep must still be running then.
fn wait_for_runs(child: &mut Child, journal: &Path, n: usize) {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("sweep ended ({status}) before {n} runs were journaled: the kill cannot land");
        }
        if journal_lines(journal) >= n {
            return;
        }
        assert!(start.elapsed().as_secs_f64() < PATIENCE_S, "sweep hung");
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// The reference: the sweep run once without interruption.
fn reference(s: &Sweep, root: &Path) -> Vec<u8> {
    let dir = root.join("whole");
    run_to_end(s, &dir, false);
    assert_eq!(journal_lines(&dir.join(s.journal)), s.runs);
    std::fs::read(dir.join(s.csv)).unwrap()
}

/// Resume in `dir` and check the files against the reference.
fn resume_and_compare(s: &Sweep, dir: &Path, before: usize, reference_csv: &[u8]) {
    run_to_end(s, dir, true);
    let csv = std::fs::read(dir.join(s.csv)).unwrap();
    assert!(
        without_timings(&csv, s.timing_columns) == without_timings(reference_csv, s.timing_columns),
        "{:?}: resumed CSV differs from the uninterrupted one",
        s.args
    );
    // One record per run: the resumed sweep ran the missing ones and nothing twice.
    assert_eq!(
        journal_lines(&dir.join(s.journal)),
        s.runs,
        "{} runs were journaled before the kill",
        before
    );
}

fn sigkill_then_resume(s: &Sweep, root: &Path, reference_csv: &[u8]) {
    let dir = root.join("killed");
    let journal = dir.join(s.journal);
    let mut child = command(s, &dir, false).spawn().unwrap();
    wait_for_runs(&mut child, &journal, KILL_AFTER);
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(!status.success(), "SIGKILL must end the sweep");
    let before = journal_lines(&journal);
    assert!(
        (KILL_AFTER..s.runs).contains(&before),
        "{before} of {} runs journaled: the kill must land mid-sweep",
        s.runs
    );
    assert!(
        !dir.join(s.csv).exists(),
        "no result file from a killed sweep"
    );
    // A kill in the middle of a journal write leaves a partial line.
    let mut text = std::fs::read(&journal).unwrap();
    text.extend_from_slice(br#"{"key":"cut short by a kil"#);
    std::fs::write(&journal, text).unwrap();
    resume_and_compare(s, &dir, before, reference_csv);
}

fn sigint_then_resume(s: &Sweep, root: &Path, reference_csv: &[u8]) {
    let dir = root.join("interrupted");
    let journal = dir.join(s.journal);
    let mut child = command(s, &dir, false).spawn().unwrap();
    wait_for_runs(&mut child, &journal, KILL_AFTER);
    let pid = i32::try_from(child.id()).unwrap();
    // SAFETY: sends SIGINT to our own child process.
    assert_eq!(unsafe { kill(pid, SIGINT) }, 0);
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "stderr: {stderr}");
    assert!(
        stderr.contains("interrupted:") && stderr.contains("--resume"),
        "{stderr}"
    );
    assert!(
        !dir.join(s.csv).exists(),
        "no result file from a stopped sweep"
    );
    // A clean stop leaves only whole records, each a JSON object.
    let text = std::fs::read_to_string(&journal).unwrap();
    assert!(text.ends_with('\n'), "journal ends mid-line");
    for line in text.lines() {
        serde_json::from_str::<serde_json::Value>(line).expect("whole JSON records");
    }
    let before = text.lines().count();
    assert!(
        (KILL_AFTER..s.runs).contains(&before),
        "{before} of {} runs journaled: SIGINT must stop the sweep early",
        s.runs
    );
    resume_and_compare(s, &dir, before, reference_csv);
}

/// The CSV's bytes, or (with timing columns) its records without those columns.
fn without_timings(csv: &[u8], timing: &[&str]) -> Vec<Vec<String>> {
    let mut r = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(csv);
    let rows: Vec<Vec<String>> = r
        .records()
        .map(|rec| rec.unwrap().iter().map(str::to_owned).collect())
        .collect();
    if timing.is_empty() {
        return vec![vec![String::from_utf8_lossy(csv).into_owned()]];
    }
    let keep: Vec<bool> = rows[0]
        .iter()
        .map(|h| !timing.contains(&h.as_str()))
        .collect();
    assert_eq!(
        keep.iter().filter(|k| !**k).count(),
        timing.len(),
        "timing columns {timing:?} not all in the header {:?}",
        rows[0]
    );
    rows.into_iter()
        .map(|row| {
            row.into_iter()
                .zip(&keep)
                .filter_map(|(v, &k)| k.then_some(v))
                .collect()
        })
        .collect()
}

fn tempdir() -> PathBuf {
    let d = tempfile::tempdir().unwrap();
    d.keep()
}

#[test]
fn calm_sweep_killed_or_interrupted_resumes_to_the_same_csv() {
    let root = tempdir();
    let reference_csv = reference(&CALM, &root);
    sigkill_then_resume(&CALM, &root, &reference_csv);
    sigint_then_resume(&CALM, &root, &reference_csv);
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn rao_sweep_killed_or_interrupted_resumes_to_the_same_csv() {
    let root = tempdir();
    let reference_csv = reference(&RAO, &root);
    sigkill_then_resume(&RAO, &root, &reference_csv);
    sigint_then_resume(&RAO, &root, &reference_csv);
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn converge_sweep_killed_or_interrupted_resumes_to_the_same_csv() {
    let root = tempdir();
    let reference_csv = reference(&CONVERGE, &root);
    sigkill_then_resume(&CONVERGE, &root, &reference_csv);
    sigint_then_resume(&CONVERGE, &root, &reference_csv);
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn validate_killed_or_interrupted_resumes_to_the_same_tables() {
    let root = tempdir();
    let reference_csv = reference(&VALIDATE, &root);
    sigkill_then_resume(&VALIDATE, &root, &reference_csv);
    sigint_then_resume(&VALIDATE, &root, &reference_csv);
    // Every other table of the report is the same too.
    for table in [
        "calm.csv",
        "waves-fridsma-a.csv",
        "waves-fridsma-j.csv",
        "waves-fridsma-m.csv",
    ] {
        let whole = std::fs::read(root.join("whole").join(table)).unwrap();
        for run in ["killed", "interrupted"] {
            assert!(
                std::fs::read(root.join(run).join(table)).unwrap() == whole,
                "{run}/{table} differs"
            );
        }
    }
    std::fs::remove_dir_all(&root).unwrap();
}
