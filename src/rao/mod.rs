//! Regular-wave sweeps (issue 4, item 3): a case run over a grid of wavelengths λ/L and wave
//! heights H/B, in parallel with a progress bar and a resumable journal ([`crate::sweep`]),
//! giving per point the steady RAOs, phases and accelerations of [`crate::run::Response`].
//!
//! The calm running condition depends on hull, speed, water, model and numerics but not on the
//! wave, so it is solved once per study and every wave run starts from it
//! ([`crate::run::run_case_with`]).

pub mod grid;
pub mod plot;

use crate::io::case::{Case, CaseError, CaseFile};
use crate::io::presets::regular_wave;
use crate::run::{CalmCondition, EquilibriumReport, Response, calm_condition, run_case_with};
use crate::sweep::status::PointStatus;
use crate::sweep::{self, Outcome, SweepError};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// Wave height used when neither the command nor the case gives one: Fridsma's H/B = 0.111
/// (about 1 inch on his 9-inch beam), the height of the seed's Figs 16–19.
pub const DEFAULT_H_OVER_B: f64 = 0.111;

/// A case to run over a grid of regular waves.
#[derive(Clone, Debug)]
pub struct RaoStudy {
    /// Names the study in the journal and in reports.
    pub label: String,
    /// The case; its `[wave]` (if any) supplies the height when `h_over_b` is empty.
    pub file: CaseFile,
    /// Wave heights H/B; empty = the case's own height, or [`DEFAULT_H_OVER_B`] for a calm case.
    pub h_over_b: Vec<f64>,
    /// Wavelengths λ/L.
    pub lambda_over_l: Vec<f64>,
}

/// One point of a sweep: the columns of rao.csv. A typed record because it is journaled (a
/// resumed sweep reads finished points back) and the plots and validation errors read it; the
/// tables are its dataset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RaoRow {
    pub lambda_over_l: f64,
    pub h_over_b: f64,
    pub encounter_frequency_rad_s: f64,
    pub heave_rao: f64,
    pub pitch_rao: f64,
    pub heave_phase_deg: f64,
    pub pitch_phase_deg: f64,
    /// Mean of the per-cycle upward peaks (g).
    pub cg_accel_g: f64,
    pub bow_accel_g: f64,
    /// Cycles the statistics were taken over.
    pub cycles: usize,
    /// True when the run became steady (otherwise it reached its maximum duration).
    pub converged: bool,
    /// `ok`, `unsteady` (no periodic state by the maximum duration: the statistics are of an
    /// unsteady record) or `failed` (no result; `reason` says why).
    #[serde(default)]
    pub status: PointStatus,
    /// `steady`, `max_duration`, `disabled` or `failed`.
    pub stop: String,
    pub cg_accel_highest_g: f64,
    pub cg_accel_third_g: f64,
    pub cg_accel_tenth_g: f64,
    pub bow_accel_highest_g: f64,
    pub bow_accel_third_g: f64,
    pub bow_accel_tenth_g: f64,
    /// Mean levels of heave/H and Δpitch/(kH) over the window (offset from the calm attitude).
    pub heave_mean_level: f64,
    pub pitch_mean_level: f64,
    /// Standard deviations of the maxima of heave/H and Δpitch/(kH) (cycle-to-cycle spread).
    pub heave_maxima_std: f64,
    pub pitch_maxima_std: f64,
    /// n: the steady response repeats every n encounter cycles (2: period doubling).
    #[serde(default)]
    pub period_cycles: usize,
    /// Double amplitude over each whole n-cycle (highest maximum less lowest minimum) of
    /// heave/H and Δpitch/(kH), averaged.
    #[serde(default)]
    pub heave_n_cycle_double_amplitude: f64,
    #[serde(default)]
    pub pitch_n_cycle_double_amplitude: f64,
    /// Flights (take-offs) in the analysed window and the fraction of it airborne.
    #[serde(default)]
    pub flights: usize,
    #[serde(default)]
    pub airborne_fraction: f64,
    /// Mean over the window's landings of each landing's highest upward acceleration at G and
    /// at the bow (g); empty without a landing.
    #[serde(default)]
    pub reentry_cg_accel_g: Option<f64>,
    #[serde(default)]
    pub reentry_bow_accel_g: Option<f64>,
    /// Simulated time when the run stopped, and its wall time (s).
    pub stop_time_s: f64,
    /// Not written (to rao.csv or the journal): a result file must be the same whether the
    /// sweep ran in one go or was resumed (issue 7), and a wall time never is.
    #[serde(skip_serializing, default)]
    pub wall_time_s: f64,
    /// Why the run failed, or why it is flagged unsteady; empty when its status is `ok`.
    #[serde(alias = "error")]
    pub reason: String,
}

impl RaoRow {
    /// The row of a finished run.
    pub fn from_response(
        lambda_over_l: f64,
        h_over_b: f64,
        r: &Response,
        wall_time_s: f64,
    ) -> Self {
        let stop = serde_json::to_value(r.steady.stop)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_default();
        let (status, reason) = if r.steady.stop == crate::run::StopReason::MaxDuration {
            (
                PointStatus::Unsteady,
                format!(
                    "no periodic state (periods up to {} cycles) by the maximum duration: statistics of an unsteady record, last cycle-to-cycle change {:.2} %",
                    r.steady.max_period_cycles,
                    100.0 * r.steady.last_relative_change.unwrap_or(f64::NAN)
                ),
            )
        } else {
            (PointStatus::Ok, String::new())
        };
        let flight = r.flight.unwrap_or_default();
        Self {
            lambda_over_l,
            h_over_b,
            encounter_frequency_rad_s: r.encounter_frequency_rad_s,
            heave_rao: r.heave_rao,
            pitch_rao: r.pitch_rao,
            heave_phase_deg: r.heave_phase_deg,
            pitch_phase_deg: r.pitch_phase_deg,
            cg_accel_g: r.cg_accel_g,
            bow_accel_g: r.bow_accel_g,
            cycles: r.cycles,
            converged: r.steady.converged,
            status,
            stop,
            cg_accel_highest_g: r.cg_accel.highest_g,
            cg_accel_third_g: r.cg_accel.highest_third_g,
            cg_accel_tenth_g: r.cg_accel.highest_tenth_g,
            bow_accel_highest_g: r.bow_accel.highest_g,
            bow_accel_third_g: r.bow_accel.highest_third_g,
            bow_accel_tenth_g: r.bow_accel.highest_tenth_g,
            heave_mean_level: r.heave.mean_level,
            pitch_mean_level: r.pitch.mean_level,
            heave_maxima_std: r.heave.maxima.std_dev,
            pitch_maxima_std: r.pitch.maxima.std_dev,
            period_cycles: r.steady.period_cycles,
            heave_n_cycle_double_amplitude: r.heave_n_cycle_double_amplitude,
            pitch_n_cycle_double_amplitude: r.pitch_n_cycle_double_amplitude,
            flights: flight.flights,
            airborne_fraction: flight.airborne_fraction,
            reentry_cg_accel_g: flight.reentry_cg_accel_mean_g,
            reentry_bow_accel_g: flight.reentry_bow_accel_mean_g,
            stop_time_s: r.steady.stop_time_s,
            wall_time_s,
            reason,
        }
    }

    /// The row of a run that failed with `error` (results NaN, `stop = "failed"`).
    pub fn failed(case: &Case, lambda_over_l: f64, h_over_b: f64, error: String) -> Self {
        let nan = f64::NAN;
        Self {
            lambda_over_l,
            h_over_b,
            encounter_frequency_rad_s: case
                .wave
                .regular()
                .map_or(nan, |w| w.encounter_frequency_rad_s(case.speed_m_s)),
            heave_rao: nan,
            pitch_rao: nan,
            heave_phase_deg: nan,
            pitch_phase_deg: nan,
            cg_accel_g: nan,
            bow_accel_g: nan,
            cycles: 0,
            converged: false,
            status: PointStatus::Failed,
            stop: "failed".to_owned(),
            cg_accel_highest_g: nan,
            cg_accel_third_g: nan,
            cg_accel_tenth_g: nan,
            bow_accel_highest_g: nan,
            bow_accel_third_g: nan,
            bow_accel_tenth_g: nan,
            heave_mean_level: nan,
            pitch_mean_level: nan,
            heave_maxima_std: nan,
            pitch_maxima_std: nan,
            period_cycles: 0,
            heave_n_cycle_double_amplitude: nan,
            pitch_n_cycle_double_amplitude: nan,
            flights: 0,
            airborne_fraction: nan,
            reentry_cg_accel_g: None,
            reentry_bow_accel_g: None,
            stop_time_s: nan,
            wall_time_s: nan,
            reason: error,
        }
    }
}

impl RaoSweep {
    /// Points that failed (no result).
    pub fn failed(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| r.status == PointStatus::Failed)
            .count()
    }

    /// Points that ran to the maximum duration without a periodic state.
    pub fn unsteady(&self) -> usize {
        self.rows
            .iter()
            .filter(|r| r.status == PointStatus::Unsteady)
            .count()
    }
}

/// The results of one study.
#[derive(Clone, Debug)]
pub struct RaoSweep {
    pub label: String,
    /// The study's first resolved case (its hull, speed, numerics and model).
    pub case: Case,
    /// The calm running condition every wave run started from, or why it failed.
    pub calm: Result<EquilibriumReport, String>,
    /// One row per (H/B, λ/L), H/B outer, in the order given.
    pub rows: Vec<RaoRow>,
}

/// Why a wave study could not run at all: a regular-wave sweep here, an irregular-sea study
/// (`irregular`'s `IrregularError` is this type). Single runs that fail are not errors:
/// they are rows with `stop = "failed"`, or recorded failures of a sea state.
#[derive(Debug, thiserror::Error)]
pub enum RaoError {
    #[error(transparent)]
    Case(#[from] CaseError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// A regular-wave study with no wavelength.
    #[error("study {label}: no wavelengths given")]
    Empty { label: String },
    /// The calm running condition an irregular study's runs start from was not found.
    #[error("calm running condition: {0}")]
    Calm(String),
}

/// The case file of one grid point.
fn point_file(study: &RaoStudy, h_over_b: Option<f64>, lambda_over_l: f64) -> CaseFile {
    let mut f = study.file.clone();
    f.wave = Some(match (f.wave.take(), h_over_b) {
        (Some(mut w), None) => {
            w.length_over_hull = Some(lambda_over_l);
            w.length_m = None;
            w
        }
        (_, h) => regular_wave(h.unwrap_or(DEFAULT_H_OVER_B), lambda_over_l),
    });
    f
}

/// One resolved grid point.
struct Job {
    study: usize,
    file: CaseFile,
    case: Case,
    lambda_over_l: f64,
    h_over_b: f64,
}

/// Resolve every grid point of every study (so bad input fails before anything runs).
fn jobs(studies: &[RaoStudy]) -> Result<Vec<Job>, RaoError> {
    let mut jobs = Vec::new();
    for (i, s) in studies.iter().enumerate() {
        if s.lambda_over_l.is_empty() {
            return Err(RaoError::Empty {
                label: s.label.clone(),
            });
        }
        let heights: Vec<Option<f64>> = if s.h_over_b.is_empty() {
            vec![None]
        } else {
            s.h_over_b.iter().copied().map(Some).collect()
        };
        for h in heights {
            for &l in &s.lambda_over_l {
                let file = point_file(s, h, l);
                let case = file.resolve()?;
                let h_over_b =
                    case.wave.regular().map_or(f64::NAN, |w| w.height_m()) / case.hull.beam_m;
                jobs.push(Job {
                    study: i,
                    file,
                    case,
                    lambda_over_l: l,
                    h_over_b,
                });
            }
        }
    }
    Ok(jobs)
}

/// Run every study's grid in one parallel sweep. With `journal`, finished points are appended
/// to it; with `resume`, points already in it are not run again (the key is the study label
/// and the point's whole case file, so changed numerics or options run afresh).
///
/// Errors: [`RaoError::Case`] for a grid point that is not a valid case (nothing runs),
/// [`RaoError::Sweep`] if the journal cannot be used.
pub fn run_studies(
    studies: &[RaoStudy],
    journal: Option<&Path>,
    resume: bool,
) -> Result<Vec<RaoSweep>, RaoError> {
    run_studies_where(studies, journal, resume, &|_| true)
}

/// How many grid points the studies have (every study's H/B × λ/L), in the order the points
/// are numbered for [`run_studies_where`].
pub fn point_count(studies: &[RaoStudy]) -> usize {
    studies
        .iter()
        .map(|s| s.h_over_b.len().max(1) * s.lambda_over_l.len())
        .sum()
}

/// [`run_studies`] for the grid points `keep` selects, by their index in the order of the rows
/// (study, then H/B, then λ/L): one shard of the sweep ([`crate::sweep::shard`]). Every point is
/// still resolved first, and each study's calm condition solved, so a shard fails on bad input
/// exactly as the whole sweep does; the rows hold the kept points only.
pub fn run_studies_where(
    studies: &[RaoStudy],
    journal: Option<&Path>,
    resume: bool,
    keep: &dyn Fn(usize) -> bool,
) -> Result<Vec<RaoSweep>, RaoError> {
    let all = jobs(studies)?;
    let first: Vec<&Job> = (0..studies.len())
        .map(|i| all.iter().find(|j| j.study == i))
        .collect::<Option<_>>()
        .ok_or_else(|| RaoError::Empty { label: "?".into() })?;
    let jobs: Vec<&Job> = all
        .iter()
        .enumerate()
        .filter(|(k, _)| keep(*k))
        .map(|(_, j)| j)
        .collect();
    // Studies of one case file (differing only in their waves, as A and B at several heights
    // in `validate`) share one calm condition: solved once, for the first of them.
    let owner: Vec<usize> = (0..studies.len())
        .map(|i| {
            (0..i)
                .find(|&k| studies[k].file == studies[i].file)
                .unwrap_or(i)
        })
        .collect();
    let solved: Vec<Option<Result<CalmCondition, String>>> = first
        .par_iter()
        .enumerate()
        .map(|(i, j)| (owner[i] == i).then(|| calm_condition(&j.case).map_err(|e| e.to_string())))
        .collect();
    let calm: Vec<Result<CalmCondition, String>> = owner
        .iter()
        .map(|&o| solved[o].clone().expect("every owner solved"))
        .collect();
    // Most RK steps × stations a run may take: the sweep starts the longest possible first.
    let most_work = |j: &&Job| {
        (j.case.numerics.duration_s / j.case.numerics.dt_s) * j.case.numerics.sections as f64
    };
    let outcomes = sweep::run(
        &jobs,
        Some(&most_work),
        |j| {
            format!(
                "{} {}",
                studies[j.study].label,
                serde_json::to_string(&j.file).unwrap_or_default()
            )
        },
        journal,
        resume,
        "waves",
        |j| {
            let calm = calm[j.study].clone()?;
            let clock = Instant::now();
            let result = run_case_with(&j.case, calm).map_err(|e| e.to_string())?;
            let response = result
                .response
                .ok_or_else(|| "a wave run without a response".to_owned())?;
            Ok(RaoRow::from_response(
                j.lambda_over_l,
                j.h_over_b,
                &response,
                clock.elapsed().as_secs_f64(),
            ))
        },
    )?;
    let mut sweeps: Vec<RaoSweep> = studies
        .iter()
        .zip(&first)
        .zip(&calm)
        .map(|((s, j), c)| RaoSweep {
            label: s.label.clone(),
            case: j.case.clone(),
            calm: c.as_ref().map(|c| c.1).map_err(Clone::clone),
            rows: Vec::new(),
        })
        .collect();
    for (j, o) in jobs.iter().zip(outcomes) {
        let row = match o {
            Outcome::Done(row) => row,
            Outcome::Failed(e) => RaoRow::failed(&j.case, j.lambda_over_l, j.h_over_b, e),
        };
        sweeps[j.study].rows.push(row);
    }
    Ok(sweeps)
}

/// One study: [`run_studies`] with a single entry.
pub fn run_study(
    study: &RaoStudy,
    journal: Option<&Path>,
    resume: bool,
) -> Result<RaoSweep, RaoError> {
    let mut v = run_studies(std::slice::from_ref(study), journal, resume)?;
    v.pop().ok_or_else(|| RaoError::Empty {
        label: study.label.clone(),
    })
}

/// One study's grid points that `keep` selects ([`run_studies_where`]).
pub fn run_study_where(
    study: &RaoStudy,
    journal: Option<&Path>,
    resume: bool,
    keep: &dyn Fn(usize) -> bool,
) -> Result<RaoSweep, RaoError> {
    let mut v = run_studies_where(std::slice::from_ref(study), journal, resume, keep)?;
    v.pop().ok_or_else(|| RaoError::Empty {
        label: study.label.clone(),
    })
}
