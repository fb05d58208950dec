//! Irregular-sea studies (`planing irregular`): a case over a grid of sea states (H_1/3/B ×
//! modal period T_p) with K seeds each, every (sea state, seed) one long record run in
//! parallel with a progress bar and a resumable journal ([`crate::sweep`]), reduced to the
//! statistics of MODEL.md, "Irregular head seas": per sea state the mean over seeds of each
//! record statistic and its standard error over seeds, Savitsky & Brown's (1976) prediction
//! beside them with its validity flagged ([`crate::savitsky::brown`]), and Fridsma's (1971)
//! measurement where the case is one of his conditions ([`crate::reference::fridsma_1971_for`]).
//!
//! Each run also keeps what the plots need: its positive acceleration peaks (exceedance), the
//! Welch auto and cross spectra of wave elevation at G with heave and pitch (response spectra
//! and the transfer function, [`crate::analysis::welch_cross`]) and a stretch of its record.
//!
//! The calm running condition does not depend on the sea, so it is solved once per study and
//! every run starts from it ([`crate::run::run_case_with`]). A run that fails (for example a
//! trim outside the envelope in a big sea) is recorded with its reason and the sweep goes on:
//! a sea state's statistics are over the seeds that finished, with the failures counted.
//!
//! | file | concept |
//! |---|---|
//! | `mod.rs` | the study: sea states × seeds, one run's record reduced, statistics over seeds |
//! | `table.rs` | the per-sea-state table as a labelled [`crate::io::dataset::Dataset`] |
//! | `fridsma1971.rs` | Fridsma's (1971) five conditions as cases, the band of modal periods |
//! | `plot.rs` | spectrum and discretisation, record stretch, exceedance, transfer function, accelerations against height |

pub mod fridsma1971;
pub mod plot;
pub mod table;

use crate::analysis::{CrossSpectrum, positive_peaks, welch_cross};
use crate::io::case::{Case, CaseError, CaseFile, WaveKind, WaveSpec};
use crate::io::seaway::SpectrumKind;
use crate::reference::{Fridsma1971Point, fridsma_1971_for};
use crate::run::{CalmCondition, EquilibriumReport, IrregularResponse, RunResult};
use crate::run::{calm_condition, run_case_with};
use crate::savitsky::brown::{SavitskyBrown, SavitskyBrownInput, savitsky_brown};
use crate::sweep::{self, Outcome};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Default number of seeds per sea state.
pub const DEFAULT_SEEDS: usize = 2;
/// Spectra are kept up to this multiple of the peak encounter frequency.
pub const SPECTRUM_CUT_OVER_PEAK: f64 = 4.0;
/// Welch segments: the largest power of two at most the record over this (about 15 half
/// overlapping segments), and at least [`MIN_SEGMENT`] samples.
pub const RECORD_OVER_SEGMENT: usize = 8;
pub const MIN_SEGMENT: usize = 256;
/// The stretch of record kept for the time-history plot, in peak encounter periods, and the
/// most samples it keeps.
pub const STRETCH_ENCOUNTERS: f64 = 20.0;
pub const STRETCH_SAMPLES: usize = 2000;

/// A case over sea states and seeds.
#[derive(Clone, Debug)]
pub struct IrregularStudy {
    pub label: String,
    /// The case; its `[wave]`, if irregular, supplies the spectrum and what the lists leave.
    pub file: CaseFile,
    /// H_1/3/B of the sea states; empty = the case's own.
    pub significant_height_over_beam: Vec<f64>,
    /// Modal (peak) periods T_p (s); empty = the case's own.
    pub peak_period_s: Vec<f64>,
    /// Record length after the ramp in peak encounters; `None` = the case's (default 500).
    pub encounters: Option<f64>,
    /// Seeds per sea state: the case's seed (default 1) and the next `seeds − 1`.
    pub seeds: usize,
}

/// Why a study could not run at all (runs that fail are recorded, not errors): a bad case, its
/// journal, or no calm running condition, the wave studies' one error type.
pub use crate::rao::RaoError as IrregularError;

fn invalid(field: &str, value: impl std::fmt::Display, allowed: &str) -> CaseError {
    CaseError::Invalid {
        field: field.to_owned(),
        value: value.to_string(),
        allowed: allowed.to_owned(),
    }
}

/// One (sea state, seed) run, resolved.
#[derive(Clone, Debug)]
pub struct Job {
    pub sea_state: usize,
    pub seed: u64,
    pub file: CaseFile,
    pub case: Case,
}

/// One sea state of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SeaState {
    pub significant_height_over_beam: f64,
    pub peak_period_s: f64,
}

/// The case file of one (sea state, seed).
fn sea_file(
    study: &IrregularStudy,
    h: Option<f64>,
    tp: Option<f64>,
    seed_offset: u64,
) -> Result<CaseFile, CaseError> {
    let mut f = study.file.clone();
    let mut w = match f.wave.take() {
        Some(w) if w.kind == WaveKind::Irregular => w,
        Some(w) if w.kind == WaveKind::Record => {
            return Err(invalid(
                "wave.kind",
                "record",
                "an irregular case with a spectrum (a measured record has one sea state and no seeds: use `planing run`)",
            ));
        }
        _ => WaveSpec {
            kind: WaveKind::Irregular,
            spectrum: Some(SpectrumKind::PiersonMoskowitz),
            ..WaveSpec::default()
        },
    };
    if w.spectrum == Some(SpectrumKind::Table) && (h.is_some() || tp.is_some()) {
        return Err(invalid(
            "wave.spectrum",
            "table",
            "pierson-moskowitz, ittc or jonswap to sweep heights or periods (a table fixes both)",
        ));
    }
    if let Some(h) = h {
        w.significant_height_over_beam = Some(h);
        w.significant_height_m = None;
    }
    if let Some(tp) = tp {
        if w.spectrum == Some(SpectrumKind::Ittc) {
            return Err(invalid(
                "--peak-period-s",
                tp,
                "a pierson-moskowitz or jonswap case (ITTC takes wave.mean_period_s)",
            ));
        }
        w.peak_period_s = Some(tp);
    }
    if let Some(e) = study.encounters {
        w.encounters = Some(e);
    }
    w.seed = Some(w.seed.unwrap_or(crate::io::seaway::DEFAULT_SEED) + seed_offset);
    f.wave = Some(w);
    Ok(f)
}

/// The sea states and every resolved run (sea state outer, seed inner), so that bad input
/// fails before anything runs.
pub fn jobs(study: &IrregularStudy) -> Result<(Vec<SeaState>, Vec<Job>), CaseError> {
    if study.seeds == 0 {
        return Err(invalid("--seeds", 0, "at least 1"));
    }
    let heights: Vec<Option<f64>> = if study.significant_height_over_beam.is_empty() {
        vec![None]
    } else {
        study
            .significant_height_over_beam
            .iter()
            .map(|&h| Some(h))
            .collect()
    };
    let periods: Vec<Option<f64>> = if study.peak_period_s.is_empty() {
        vec![None]
    } else {
        study.peak_period_s.iter().map(|&t| Some(t)).collect()
    };
    let (mut states, mut jobs) = (Vec::new(), Vec::new());
    for &h in &heights {
        for &tp in &periods {
            let index = states.len();
            for k in 0..study.seeds {
                let file = sea_file(study, h, tp, k as u64)?;
                let case = file.resolve()?;
                if k == 0 {
                    let sea = case
                        .wave
                        .irregular()
                        .ok_or_else(|| invalid("wave.kind", "not irregular", "an irregular sea"))?;
                    let tp_s = match &sea.source {
                        crate::waves::irregular::SeaSource::Spectrum { .. } => {
                            std::f64::consts::TAU / sea.peak_frequency_rad_s
                        }
                        crate::waves::irregular::SeaSource::Record { .. } => f64::NAN,
                    };
                    states.push(SeaState {
                        significant_height_over_beam: sea.significant_height_m / case.hull.beam_m,
                        peak_period_s: tp_s,
                    });
                }
                let seed = file.wave.as_ref().and_then(|w| w.seed).unwrap_or(0);
                jobs.push(Job {
                    sea_state: index,
                    seed,
                    file,
                    case,
                });
            }
        }
    }
    Ok((states, jobs))
}

/// A stretch of one record for the time-history plot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stretch {
    pub t_s: Vec<f64>,
    /// Wave elevation at G (m, up).
    pub wave_at_cg_m: Vec<f64>,
    /// Rise of G above its calm running position (m, up).
    pub heave_up_m: Vec<f64>,
    /// Pitch (deg, bow up).
    pub pitch_deg: Vec<f64>,
    /// Upward accelerations at G and at the bow gauge (g).
    pub cg_accel_g: Vec<f64>,
    pub bow_accel_g: Vec<f64>,
}

/// What one (sea state, seed) run keeps: its statistics, its peaks, its spectra, a stretch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SeedRun {
    pub seed: u64,
    pub response: IrregularResponse,
    pub cg_peaks_g: Vec<f64>,
    pub bow_peaks_g: Vec<f64>,
    /// x = wave elevation at G (m), y = heave (m, up).
    pub heave_spectrum: CrossSpectrum,
    /// x = wave elevation at G (m), y = pitch (rad).
    pub pitch_spectrum: CrossSpectrum,
    pub stretch: Stretch,
    pub flights: usize,
    pub airborne_fraction: f64,
    /// Not journaled (a resumed sweep writes the same files).
    #[serde(skip, default)]
    pub wall_time_s: f64,
}

/// `x` at the uniform times `t0 + i·dt`, i < n, by linear interpolation in `(t, x)`.
fn resample(t: &[f64], x: &[f64], t0: f64, dt: f64, n: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let ti = t0 + i as f64 * dt;
        while j + 2 < t.len() && t[j + 1] < ti {
            j += 1;
        }
        let (ta, tb) = (t[j], t[j + 1]);
        let f = if tb > ta {
            ((ti - ta) / (tb - ta)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(x[j] + f * (x[j + 1] - x[j]));
    }
    out
}

/// The largest power of two at most `n / RECORD_OVER_SEGMENT`, at least [`MIN_SEGMENT`].
pub fn segment_for(n: usize) -> usize {
    let target = (n / RECORD_OVER_SEGMENT).max(MIN_SEGMENT);
    let mut s = MIN_SEGMENT;
    while s * 2 <= target {
        s *= 2;
    }
    s
}

/// Auto and cross spectra of the record of `r` after `t0_s` (wave at G → heave and pitch),
/// on a uniform grid of the run's time step, kept up to `cut_rad_s`.
pub fn record_spectra(
    r: &RunResult,
    t0_s: f64,
    dt_s: f64,
    cut_rad_s: f64,
) -> (CrossSpectrum, CrossSpectrum) {
    let s = &r.signals;
    let i0 = s.t_s.partition_point(|&t| t < t0_s);
    let t = &s.t_s[i0..];
    if t.len() < 2 {
        return Default::default();
    }
    let n = ((t[t.len() - 1] - t[0]) / dt_s).floor() as usize + 1;
    let grid = |x: &[f64]| resample(t, &x[i0..], t[0], dt_s, n);
    let (wave, heave, pitch) = (
        grid(&s.wave_at_cg_m),
        grid(&s.heave_up_m),
        grid(&s.pitch_rad),
    );
    let seg = segment_for(n);
    let cut = |mut c: CrossSpectrum| {
        let k = c.omega_rad_s.partition_point(|&w| w <= cut_rad_s);
        c.omega_rad_s.truncate(k);
        c.sxx.truncate(k);
        c.syy.truncate(k);
        c.sxy_re.truncate(k);
        c.sxy_im.truncate(k);
        c
    };
    (
        cut(welch_cross(&wave, &heave, dt_s, seg)),
        cut(welch_cross(&wave, &pitch, dt_s, seg)),
    )
}

impl SeedRun {
    /// Reduce a finished irregular run.
    pub fn of(seed: u64, r: &RunResult, wall_time_s: f64) -> Result<Self, String> {
        let response = r
            .irregular
            .ok_or_else(|| "an irregular run without record statistics".to_owned())?;
        let case = &r.case;
        let sea = case
            .wave
            .irregular()
            .ok_or_else(|| "not an irregular sea".to_owned())?;
        let g = case.water.gravity_m_s2;
        let we = sea.peak_encounter_frequency_rad_s(case.speed_m_s, g);
        let t0 = response.analysed_from_s;
        let s = &r.signals;
        let i0 = s.t_s.partition_point(|&t| t < t0);
        let (heave_spectrum, pitch_spectrum) =
            record_spectra(r, t0, case.numerics.dt_s, SPECTRUM_CUT_OVER_PEAK * we);
        let t_end = t0 + STRETCH_ENCOUNTERS * std::f64::consts::TAU / we;
        let i1 = s.t_s.partition_point(|&t| t < t_end);
        let every = ((i1.saturating_sub(i0)) / STRETCH_SAMPLES).max(1);
        let pick = |x: &[f64], f: &dyn Fn(f64) -> f64| -> Vec<f64> {
            x[i0..i1].iter().step_by(every).map(|&v| f(v)).collect()
        };
        let id = |v: f64| v;
        let stretch = Stretch {
            t_s: pick(&s.t_s, &id),
            wave_at_cg_m: pick(&s.wave_at_cg_m, &id),
            heave_up_m: pick(&s.heave_up_m, &id),
            pitch_deg: pick(&s.pitch_rad, &|v: f64| v.to_degrees()),
            cg_accel_g: pick(&s.cg_accel_g, &id),
            bow_accel_g: pick(&s.bow_accel_g, &id),
        };
        Ok(Self {
            seed,
            response,
            cg_peaks_g: positive_peaks(&s.cg_accel_g[i0..]),
            bow_peaks_g: positive_peaks(&s.bow_accel_g[i0..]),
            heave_spectrum,
            pitch_spectrum,
            stretch,
            flights: r.flight.flights,
            airborne_fraction: r.flight.airborne_fraction,
            wall_time_s,
        })
    }
}

/// Mean and standard error of the mean `s/√n` (sample standard deviation; NaN for n < 2;
/// both NaN for none).
pub fn mean_and_standard_error(v: &[f64]) -> (f64, f64) {
    let n = v.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let mean = v.iter().sum::<f64>() / n as f64;
    if n < 2 {
        return (mean, f64::NAN);
    }
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, (var / n as f64).sqrt())
}

/// One sea state's result: its runs, the failures, the formula and the data beside them.
#[derive(Clone, Debug)]
pub struct SeaStateResult {
    pub sea_state: SeaState,
    /// The first seed's resolved case (its sea, for the spectrum plot).
    pub case: Case,
    pub runs: Vec<SeedRun>,
    /// (seed, reason) of every run that failed.
    pub failures: Vec<(u64, String)>,
    /// Savitsky & Brown (1976) at the calm running trim and the nominal H_1/3.
    pub savitsky_brown: SavitskyBrown,
    pub fridsma: Option<Fridsma1971Point>,
}

impl SeaStateResult {
    /// Mean and standard error over the finished seeds of `f` of each run.
    pub fn over_seeds(&self, f: impl Fn(&SeedRun) -> f64) -> (f64, f64) {
        mean_and_standard_error(&self.runs.iter().map(f).collect::<Vec<_>>())
    }
}

/// A study's results.
#[derive(Clone, Debug)]
pub struct IrregularSweep {
    pub label: String,
    /// The first resolved case (hull, speed, numerics, model).
    pub case: Case,
    pub calm: EquilibriumReport,
    pub seeds: usize,
    pub states: Vec<SeaStateResult>,
}

impl IrregularSweep {
    /// Runs that failed, over all sea states.
    pub fn failed(&self) -> usize {
        self.states.iter().map(|s| s.failures.len()).sum()
    }

    /// Runs in all.
    pub fn runs(&self) -> usize {
        self.states
            .iter()
            .map(|s| s.failures.len() + s.runs.len())
            .sum()
    }
}

/// Run a study: every (sea state, seed) in parallel, journaled in `journal` (resumed with
/// `resume`; the key is the run's whole case file).
///
/// Errors: [`IrregularError::Case`] for bad input (nothing runs), [`IrregularError::Calm`] if
/// the calm running condition cannot be found, [`IrregularError::Sweep`] for the journal.
pub fn run_study(
    study: &IrregularStudy,
    journal: Option<&Path>,
    resume: bool,
) -> Result<IrregularSweep, IrregularError> {
    let (states, jobs) = jobs(study)?;
    let first = &jobs[0].case;
    let calm: CalmCondition =
        calm_condition(first).map_err(|e| IrregularError::Calm(e.to_string()))?;
    let outcomes = sweep::run(
        &jobs,
        None,
        |j| {
            format!(
                "{} {}",
                study.label,
                serde_json::to_string(&j.file).unwrap_or_default()
            )
        },
        journal,
        resume,
        "irregular",
        |j| {
            let clock = std::time::Instant::now();
            let r = run_case_with(&j.case, calm.clone()).map_err(|e| e.to_string())?;
            SeedRun::of(j.seed, &r, clock.elapsed().as_secs_f64())
        },
    )?;
    let report = calm.1;
    let mut results: Vec<SeaStateResult> = states
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let case = jobs
                .iter()
                .find(|j| j.sea_state == i)
                .map(|j| j.case.clone())
                .unwrap_or_else(|| first.clone());
            let hs_m = s.significant_height_over_beam * case.hull.beam_m;
            SeaStateResult {
                sea_state: *s,
                savitsky_brown: savitsky_brown(&SavitskyBrownInput::of_case(
                    &case,
                    report.trim_deg.to_radians(),
                    hs_m,
                )),
                fridsma: fridsma_1971_for(&case, s.significant_height_over_beam),
                case,
                runs: Vec::new(),
                failures: Vec::new(),
            }
        })
        .collect();
    for (j, o) in jobs.iter().zip(outcomes) {
        match o {
            Outcome::Done(r) => results[j.sea_state].runs.push(r),
            Outcome::Failed(e) => results[j.sea_state].failures.push((j.seed, e)),
        }
    }
    Ok(IrregularSweep {
        label: study.label.clone(),
        case: first.clone(),
        calm: report,
        seeds: study.seeds,
        states: results,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_error_of_a_known_sample() {
        // 1, 2, 3, 6: mean 3, sample variance (4 + 1 + 0 + 9)/3 = 14/3, SE √(14/12).
        let (m, se) = mean_and_standard_error(&[1.0, 2.0, 3.0, 6.0]);
        assert_eq!(m, 3.0);
        assert!((se - (14.0f64 / 12.0).sqrt()).abs() < 1e-15);
        let (m1, se1) = mean_and_standard_error(&[2.5]);
        assert!(m1 == 2.5 && se1.is_nan());
    }

    #[test]
    fn segments_are_powers_of_two_near_an_eighth_of_the_record() {
        assert_eq!(segment_for(100), MIN_SEGMENT);
        assert_eq!(segment_for(188_000), 16_384);
        assert_eq!(segment_for(8 * 4096), 4096);
    }

    #[test]
    fn resampling_a_line_is_exact() {
        let t = [0.0, 0.1, 0.3, 0.35, 0.5];
        let x: Vec<f64> = t.iter().map(|v| 2.0 * v + 1.0).collect();
        let y = resample(&t, &x, 0.0, 0.05, 11);
        for (i, v) in y.iter().enumerate() {
            assert!((v - (2.0 * 0.05 * i as f64 + 1.0)).abs() < 1e-12);
        }
    }
}
