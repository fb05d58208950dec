//! The calm-water part of the validation (seed Figs 13–15): the model's steady running attitude
//! and resistance at a few speeds, with Savitsky's (1964) prediction for the same hull.
//!
//! SEAM: this is a small stand-in built directly on [`calm_condition`] and [`savitsky`]. The
//! calm speed-sweep library function (issue 3, `planing calm`) is meant to replace
//! [`calm_sweep`]'s body; the report only needs [`CalmRow`]s.

use crate::calm::savitsky_input;
use crate::io::case::{CaseError, CaseFile, SpeedSpec};
use crate::run::calm_condition;
use crate::savitsky::savitsky;
use crate::sweep::status::PointStatus;
use crate::sweep::{self, Outcome, SweepError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The model and Savitsky at one calm-water speed (a row of validate's calm*.csv). A typed
/// record because the calm sweep journals it (resume) and the report's tables, plots and error
/// statistics read it. Rise is of G above the hull floating at rest
/// (the model's hydrostatic rest attitude is the datum for both).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalmRow {
    /// The study (hull) this row belongs to.
    pub study: String,
    pub v_over_sqrt_l: f64,
    pub speed_m_s: f64,
    pub trim_deg: f64,
    pub cg_rise_over_beam: f64,
    pub resistance_over_weight: f64,
    /// The calm march settles (false: porpoising, with its pitch double amplitude).
    pub stable: bool,
    pub porpoising_pitch_double_amplitude_deg: f64,
    /// Mean trim where the calm march settles; differs from `trim_deg` by more than
    /// [`SETTLE_MISMATCH_DEG`] when the root found is not where the hull runs.
    pub settled_trim_deg: f64,
    pub savitsky_trim_deg: f64,
    pub savitsky_cg_rise_over_beam: f64,
    pub savitsky_resistance_over_weight: f64,
    /// Savitsky's range flags (empty: inside his stated range).
    pub savitsky_notes: String,
    /// `ok`, or `failed` when the model has no result at this speed (`error` says why).
    #[serde(default)]
    pub status: PointStatus,
    /// Why the model or Savitsky failed here (empty: neither did).
    pub error: String,
}

/// A calm march that settles farther than this from the solved attitude's trim (deg) is
/// flagged: uniform strips alone move it by a few hundredths of a degree (MODEL.md, "Uniform
/// strips and their artefact"), so a tenth means the root found is not where the hull runs.
pub const SETTLE_MISMATCH_DEG: f64 = 0.1;

/// One speed: resolve, solve the model's calm condition and Savitsky's, never failing the sweep.
fn calm_row(label: &str, file: &CaseFile, v_over_sqrt_l: f64) -> Result<CalmRow, String> {
    let mut f = file.clone();
    f.wave = None;
    f.speed = SpeedSpec {
        v_over_sqrt_l: Some(v_over_sqrt_l),
        ..SpeedSpec::default()
    };
    let case = f.resolve().map_err(|e| e.to_string())?;
    let (_, eq, _) = calm_condition(&case).map_err(|e| e.to_string())?;
    let h = &case.hull;
    let input = savitsky_input(&case);
    let nan = f64::NAN;
    let mut row = CalmRow {
        study: label.to_owned(),
        v_over_sqrt_l,
        speed_m_s: case.speed_m_s,
        trim_deg: eq.trim_deg,
        cg_rise_over_beam: eq.cg_rise_over_beam,
        resistance_over_weight: eq.resistance_over_weight,
        stable: eq.stable,
        porpoising_pitch_double_amplitude_deg: if eq.stable {
            0.0
        } else {
            eq.pitch_double_amplitude_deg
        },
        settled_trim_deg: eq.settled_trim_deg,
        savitsky_trim_deg: nan,
        savitsky_cg_rise_over_beam: nan,
        savitsky_resistance_over_weight: nan,
        savitsky_notes: String::new(),
        status: PointStatus::Ok,
        error: String::new(),
    };
    match savitsky(&input) {
        Ok(s) => {
            row.savitsky_trim_deg = s.trim_rad.to_degrees();
            row.savitsky_cg_rise_over_beam = (eq.rest_depth_m - s.cg_depth_m) / h.beam_m;
            row.savitsky_resistance_over_weight = s.resistance_over_weight;
            row.savitsky_notes = s.range_notes.join("; ");
        }
        Err(e) => row.error = format!("Savitsky: {e}"),
    }
    Ok(row)
}

/// A hull to run in calm water over speeds.
#[derive(Clone, Debug)]
pub struct CalmStudy {
    pub label: String,
    pub file: CaseFile,
    pub v_over_sqrt_l: Vec<f64>,
}

/// The calm-water rows of every study at each of its V/√L, in one parallel journalled sweep
/// (key: label, speed and case file). A speed whose model solution fails gives a row of NaN
/// with the error.
///
/// Errors: [`SweepError`] if the journal cannot be used.
pub fn calm_sweep(
    studies: &[CalmStudy],
    journal: Option<&Path>,
    resume: bool,
) -> Result<Vec<Vec<CalmRow>>, SweepError> {
    let jobs: Vec<(usize, f64)> = studies
        .iter()
        .enumerate()
        .flat_map(|(i, s)| s.v_over_sqrt_l.iter().map(move |&v| (i, v)))
        .collect();
    let keys: Vec<String> = studies
        .iter()
        .map(|s| {
            format!(
                "{} {}",
                s.label,
                serde_json::to_string(&s.file).unwrap_or_default()
            )
        })
        .collect();
    let outcomes = sweep::run(
        &jobs,
        None,
        |&(i, v)| format!("calm V/√L {v} {}", keys[i]),
        journal,
        resume,
        "calm",
        |&(i, v)| calm_row(&studies[i].label, &studies[i].file, v),
    )?;
    let mut rows: Vec<Vec<CalmRow>> = vec![Vec::new(); studies.len()];
    for (&(i, v), o) in jobs.iter().zip(outcomes) {
        rows[i].push(match o {
            Outcome::Done(r) => r,
            Outcome::Failed(error) => failed_row(&studies[i].label, v, error),
        });
    }
    Ok(rows)
}

fn failed_row(label: &str, v_over_sqrt_l: f64, error: String) -> CalmRow {
    let nan = f64::NAN;
    CalmRow {
        study: label.to_owned(),
        v_over_sqrt_l,
        speed_m_s: nan,
        trim_deg: nan,
        cg_rise_over_beam: nan,
        resistance_over_weight: nan,
        stable: false,
        porpoising_pitch_double_amplitude_deg: nan,
        settled_trim_deg: nan,
        savitsky_trim_deg: nan,
        savitsky_cg_rise_over_beam: nan,
        savitsky_resistance_over_weight: nan,
        savitsky_notes: String::new(),
        status: PointStatus::Failed,
        error,
    }
}

/// Check a calm study's case before anything runs (so bad input is a [`CaseError`]).
pub fn check(file: &CaseFile) -> Result<(), CaseError> {
    file.resolve().map(|_| ())
}
