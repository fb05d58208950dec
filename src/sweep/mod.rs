//! Sweeps: many independent runs in parallel (rayon) with a progress bar (indicatif, shown only
//! when stderr is a terminal), each finished run appended to a journal on disk as it finishes,
//! so that an interrupted sweep resumed with the same journal runs only what is missing.
//!
//! The journal is JSON lines: one `{"key": …, "outcome": …}` record per finished run, written
//! with a single `write` of a whole line and flushed. A line cut short by a kill is ignored on
//! resume (that run simply runs again). Results are returned in the order of the jobs, so the
//! final files do not depend on which thread finished first or on where a sweep was resumed.
//!
//! A journal key must identify everything that determines a run's result, or a resume with
//! changed settings would mix old results into new files: [`content_key`] makes one from the
//! job itself. Keys must be unique within a sweep ([`SweepError::DuplicateKey`]). A journaled
//! sweep stops cleanly on the first SIGINT or SIGTERM ([`interrupt`],
//! [`SweepError::Interrupted`]).
//!
//! | file | concept |
//! |---|---|
//! | `journal.rs` | the journal: JSON lines, bit-exact floats, partial last lines cut off |
//! | `interrupt.rs` | the first SIGINT/SIGTERM stops a journaled sweep cleanly |
//! | `vary.rs` | a design sweep's cases: dotted case-file keys and their values |
//! | `design.rs` | a design sweep (calm or waves over those cases), sweep.csv/json and plot |
//! | `shard.rs` | shards `I/N` of any journaled sweep, and merging them |
//! | `slurm.rs` | a sharded sweep as a Slurm job array with a merge job |

pub mod design;
pub mod interrupt;
pub mod journal;
pub mod shard;
pub mod slurm;
pub mod status;
pub mod vary;

use indicatif::{ParallelProgressIterator, ProgressBar, ProgressDrawTarget, ProgressStyle};
use journal::Journal;
use rayon::prelude::*;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// Merge-only mode (process-wide): every journaled sweep must find all its runs in its journal
/// and runs nothing ([`SweepError::Missing`] otherwise). `planing merge` sets it, so a merged
/// sweep's files are made from the shards' results only.
static MERGE_ONLY: AtomicBool = AtomicBool::new(false);

/// Switch merge-only mode on or off for this process.
pub fn set_merge_only(on: bool) {
    MERGE_ONLY.store(on, Ordering::SeqCst);
}

/// The outcome of one run: its result, or the error that stopped it (as text, so that a sweep
/// goes on and reports it).
#[derive(Clone, Debug, PartialEq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outcome<T> {
    Done(T),
    Failed(String),
}

/// Why a sweep could not run.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    #[error("sweep journal {path}: {message}")]
    Journal { path: String, message: String },
    #[error("two jobs of one sweep share the journal key \"{key}\"")]
    DuplicateKey { key: String },
    #[error(
        "interrupted: {finished} of {total} runs are finished and in the journal {journal}; rerun the same command with --resume to run only the {} missing",
        total - finished
    )]
    Interrupted {
        finished: usize,
        total: usize,
        journal: String,
    },
    #[error(
        "{missing} of {total} runs are not in the journal {journal} (the first: {first}); merge runs nothing, so every shard must have finished with the same inputs"
    )]
    Missing {
        missing: usize,
        total: usize,
        journal: String,
        first: String,
    },
}

/// A journal key from a job's content: `label` and a 64-bit FNV-1a hash of the job as JSON, so
/// that a job whose settings changed is not taken from an old journal.
pub fn content_key<J: Serialize>(label: &str, job: &J) -> String {
    let text = serde_json::to_string(job).unwrap_or_default();
    format!("{label}#{:016x}", fnv1a_64(text.as_bytes()))
}

/// FNV-1a, 64 bit (Fowler, Noll, Vo): stable across runs and platforms, unlike std's hasher.
fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// A progress bar on stderr when it is a terminal, hidden otherwise.
pub fn progress_bar(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(
        Some(len),
        if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} runs, {elapsed_precise} elapsed, eta {eta}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.set_message(what.to_owned());
    bar
}

/// Run `f` on every job in parallel. With a journal path, finished runs are appended to it as
/// they finish; with `resume`, runs already in the journal are taken from it and not run again
/// (without `resume` an existing journal is started afresh). `key` identifies a job in the
/// journal and must be unique within a sweep.
///
/// With `cost` (an upper bound of each job's work, for example its most time steps) the jobs
/// start in decreasing order of it from one queue, each worker taking the next job as it
/// finishes one: the longest possible jobs go first, so the sweep's end is not one long job on
/// one core while the others idle (greedy longest-processing-time scheduling; Graham 1969,
/// SIAM J. Appl. Math. 17, 416–429). The results, journal and files are the same either way:
/// only the order in which the runs start differs.
pub fn run<J, T, K, F>(
    jobs: &[J],
    cost: Option<&(dyn Fn(&J) -> f64 + Sync)>,
    key: K,
    journal_path: Option<&Path>,
    resume: bool,
    what: &str,
    f: F,
) -> Result<Vec<Outcome<T>>, SweepError>
where
    J: Sync,
    T: Serialize + DeserializeOwned + Send + Clone,
    K: Fn(&J) -> String + Sync,
    F: Fn(&J) -> Result<T, String> + Sync,
{
    let mut seen = std::collections::HashSet::with_capacity(jobs.len());
    if let Some(k) = jobs.iter().map(&key).find(|k| !seen.insert(k.clone())) {
        return Err(SweepError::DuplicateKey { key: k });
    }
    let journal = match journal_path {
        Some(p) => Some(Journal::open(p, resume)?),
        None => None,
    };
    // Only a journaled sweep has something to save by stopping cleanly.
    let _interrupts = journal.as_ref().map(|_| interrupt::install());
    let done: HashMap<String, Outcome<T>> = match &journal {
        Some(j) if resume => j.finished()?,
        _ => HashMap::new(),
    };
    let todo: Vec<usize> = (0..jobs.len())
        .filter(|&i| !done.contains_key(&key(&jobs[i])))
        .collect();
    if MERGE_ONLY.load(Ordering::SeqCst) && !todo.is_empty() {
        return Err(SweepError::Missing {
            missing: todo.len(),
            total: jobs.len(),
            journal: journal_path
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
            first: key(&jobs[todo[0]]),
        });
    }
    if let (true, Some(p)) = (resume, journal_path) {
        eprintln!(
            "note: {}",
            resume_note(&p.display().to_string(), done.len(), jobs.len(), todo.len())
        );
    }
    let bar = progress_bar(todo.len() as u64, what);
    let one = |i: usize| {
        if journal.is_some() && interrupt::requested() {
            return (i, None);
        }
        let outcome = match f(&jobs[i]) {
            Ok(t) => Outcome::Done(t),
            Err(e) => Outcome::Failed(e),
        };
        if let Some(j) = &journal {
            // A journal that cannot be written must not lose the run's result in memory.
            let _ = j.append(&key(&jobs[i]), &outcome);
        }
        (i, Some(outcome))
    };
    let fresh: Vec<(usize, Option<Outcome<T>>)> = match cost {
        None => todo
            .par_iter()
            .progress_with(bar.clone())
            .map(|&i| one(i))
            .collect(),
        Some(cost) => {
            let mut order = todo.clone();
            let costs: Vec<f64> = jobs.iter().map(cost).collect();
            // Stable: equal costs keep the jobs' order.
            order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
            let next = std::sync::atomic::AtomicUsize::new(0);
            // One worker per thread, each taking the next job of the queue until it is empty.
            (0..rayon::current_num_threads())
                .into_par_iter()
                .flat_map_iter(|_| {
                    let mut mine = Vec::new();
                    while let Some(&i) = order.get(next.fetch_add(1, Ordering::Relaxed)) {
                        mine.push(one(i));
                        bar.inc(1);
                    }
                    mine
                })
                .collect()
        }
    };
    bar.finish_and_clear();
    let skipped = fresh.iter().filter(|(_, o)| o.is_none()).count();
    if skipped > 0 {
        return Err(SweepError::Interrupted {
            finished: jobs.len() - skipped,
            total: jobs.len(),
            journal: journal_path
                .map(|p| p.display().to_string())
                .unwrap_or_default(),
        });
    }
    let mut by_index: HashMap<usize, Outcome<T>> = fresh
        .into_iter()
        .filter_map(|(i, o)| o.map(|o| (i, o)))
        .collect();
    Ok((0..jobs.len())
        .map(|i| {
            by_index
                .remove(&i)
                .unwrap_or_else(|| done[&key(&jobs[i])].clone())
        })
        .collect())
}

/// What a resume reuses and what it redoes: `recorded` runs in the journal, `jobs` in the
/// sweep, `todo` of them not found there. Records matching no job were made with other
/// settings (their keys name the case, numerics and options), so the journal does not match.
pub fn resume_note(journal: &str, recorded: usize, jobs: usize, todo: usize) -> String {
    let reused = jobs - todo;
    let stale = recorded.saturating_sub(reused);
    if recorded == 0 {
        format!("--resume: the journal {journal} holds no finished run; running all {jobs}")
    } else if stale > 0 {
        format!(
            "--resume: the journal {journal} does not match this sweep's settings for {stale} of its {recorded} runs (made with another case, numerics or options), which are not reused; reusing {reused} of {jobs} runs, redoing {todo}"
        )
    } else {
        format!(
            "--resume: reusing {reused} of {jobs} runs from the journal {journal}, running the {todo} missing"
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The note counts what a resume reuses, redoes and why.
    #[test]
    fn resume_note_says_what_is_reused_and_redone() {
        let n = resume_note("j", 5, 5, 5);
        assert!(
            n.contains("does not match") && n.contains("redoing 5"),
            "{n}"
        );
        let n = resume_note("j", 3, 5, 2);
        assert!(
            n.contains("reusing 3 of 5") && n.contains("2 missing"),
            "{n}"
        );
        assert!(resume_note("j", 0, 4, 4).contains("running all 4"));
    }

    #[test]
    fn results_in_job_order_and_resume_skips_finished() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("journal.jsonl");
        let jobs: Vec<u32> = (0..20).collect();
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let f = |j: &u32| {
            calls.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            if *j == 7 {
                Err("seven fails".to_owned())
            } else {
                Ok(j * j)
            }
        };
        let first = run(&jobs, None, |j| j.to_string(), Some(&path), false, "t", f).unwrap();
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 20);
        assert_eq!(first[3], Outcome::Done(9));
        assert_eq!(first[7], Outcome::Failed("seven fails".into()));
        // Resume: nothing left to run, same results.
        let again = run(&jobs, None, |j| j.to_string(), Some(&path), true, "t", f).unwrap();
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 20);
        assert_eq!(again, first);
        // A truncated last line (a kill mid-write) is ignored and that run repeats.
        let text = std::fs::read_to_string(&path).unwrap();
        let cut = text.trim_end().rfind('\n').unwrap() + 5;
        std::fs::write(&path, &text[..cut]).unwrap();
        let third = run(&jobs, None, |j| j.to_string(), Some(&path), true, "t", f).unwrap();
        assert_eq!(calls.load(std::sync::atomic::Ordering::SeqCst), 21);
        assert_eq!(third, first);
    }

    #[test]
    fn longest_first_starts_the_costliest_jobs_first_and_returns_run_s_results() {
        // One worker thread, so the order the jobs start in is the queue's: by cost, highest
        // first (ties in job order); the outcomes, in job order, are those of `run`, and a
        // resume from its journal reuses every run.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("journal.jsonl");
        let jobs: Vec<(usize, u32)> = [3, 9, 1, 9, 5, 0].into_iter().enumerate().collect();
        let cost = |j: &(usize, u32)| f64::from(j.1);
        let key = |j: &(usize, u32)| format!("{}:{}", j.0, j.1);
        let started = std::sync::Mutex::new(Vec::new());
        let f = |j: &(usize, u32)| -> Result<u32, String> {
            started.lock().unwrap().push(j.0);
            if j.1 == 5 {
                Err("five fails".into())
            } else {
                Ok(j.1 + 100)
            }
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let ordered = pool
            .install(|| run(&jobs, Some(&cost), key, Some(&path), false, "t", f))
            .unwrap();
        assert_eq!(*started.lock().unwrap(), vec![1, 3, 4, 0, 2, 5]);
        let plain = run(&jobs, None, key, None, false, "t", f).unwrap();
        assert_eq!(ordered, plain);
        assert_eq!(ordered[4], Outcome::Failed("five fails".into()));
        started.lock().unwrap().clear();
        let resumed = run(&jobs, Some(&cost), key, Some(&path), true, "t", f).unwrap();
        assert!(started.lock().unwrap().is_empty(), "nothing reruns");
        assert_eq!(resumed, ordered);
    }

    #[test]
    fn duplicate_keys_are_refused_before_anything_runs() {
        let jobs = [1u32, 2, 1];
        let r = run(
            &jobs,
            None,
            |j| j.to_string(),
            None,
            false,
            "t",
            |_| -> Result<u32, String> { panic!("nothing may run") },
        );
        assert!(matches!(r, Err(SweepError::DuplicateKey { key }) if key == "1"));
    }

    #[test]
    fn content_keys_follow_the_job_and_are_stable() {
        let a = content_key("rao", &(0.111, 3.0));
        assert_eq!(a, content_key("rao", &(0.111, 3.0)));
        assert_ne!(a, content_key("rao", &(0.111, 3.0000000001)));
        assert!(a.starts_with("rao#") && a.len() == 4 + 16, "{a}");
        // The published FNV-1a 64 test vectors.
        assert_eq!(fnv1a_64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_64(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
