//! Eigenvalues and verdicts over speed and LCG: the engine of `planing stability`.
//!
//! Each (speed, LCG) job solves the calm running attitude, linearises there and judges it by
//! the eigenvalues (and, with `both`, by the march too), in parallel through
//! [`crate::sweep::run`] (progress bar). A job that fails (no attitude) is a row with its error.
//! The onset of porpoising over speed is located two ways: the lowest swept speed judged
//! porpoising, and the speed where the largest real part of the eigenvalues crosses zero
//! between two swept speeds (linear interpolation), which is finer than the grid.

use super::day_haag::{critical_trim_deg, sqrt_half_lift_coefficient};
use super::linear::{EigenVerdict, Mode};
use super::{Method, running_condition};
use crate::calm::case_at_speed;
use crate::equilibrium::{PorpoisingSettings, Verdict};
use crate::io::case::{Case, CaseError};
use crate::io::dataset::{Dataset, DatasetError};
use crate::run::model_of;
use crate::sweep::{self, Outcome, SweepError};
use crate::units;
use serde::{Deserialize, Serialize};

/// One (speed, LCG) of the sweep: a row of stability.csv ([`dataset`]). A typed result because
/// the plots, the onsets, the terminal table and Python read it; its modes are kept as
/// [`Mode`]s and become the table's `mode{k}_…` columns only in [`dataset`] (empty where there
/// are fewer modes or no attitude).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StabilityRow {
    pub v_over_sqrt_l: f64,
    pub speed_m_s: f64,
    pub lcg_from_transom_m: f64,
    pub trim_deg: Option<f64>,
    /// √(C_Lβ/2), C_Lβ = Δ/(½ρU²B²) (Savitsky 1964).
    pub sqrt_half_c_l_beta: f64,
    /// Day & Haag's critical trim at this loading and the hull's deadrise (deg), where the
    /// chart covers it (see `day_haag`).
    pub day_haag_critical_trim_deg: Option<f64>,
    /// stable | porpoising | divergent (eigenvalues).
    pub verdict: Option<EigenVerdict>,
    pub porpoising_frequency_hz: Option<f64>,
    /// Largest real part over the eigenvalues (1/s).
    pub max_real_part_1_s: Option<f64>,
    /// The modes sorted by natural frequency (a complex pair is one mode; at most [`MODES`]),
    /// stability.csv's `mode{k}_…` columns ([`MODE_COLUMNS`], written by [`dataset`]). Not a
    /// record field: the sweep keeps no journal, and a table cell holds one number.
    #[serde(skip)]
    pub modes: Vec<Mode>,
    /// The march's verdict and whether it agrees (with `both`).
    pub march_verdict: Option<Verdict>,
    pub verdicts_agree: Option<bool>,
    /// Why there is no result.
    pub error: String,
}

/// The most modes of the heave–pitch system (four states).
pub const MODES: usize = 4;

/// A mode's column: its name after `mode{k}_` and its value.
pub type ModeColumn = (&'static str, fn(&Mode) -> f64);

/// The columns of each mode in stability.csv, `mode{k}_{name}` for k = 1..=[`MODES`] (empty
/// where there are fewer modes).
pub const MODE_COLUMNS: [ModeColumn; 6] = [
    ("real_1_s", |m| m.eigenvalue.re),
    ("imag_1_s", |m| m.eigenvalue.im),
    ("natural_frequency_rad_s", |m| m.natural_frequency_rad_s),
    ("damped_frequency_hz", |m| m.damped_frequency_hz),
    ("damping_ratio", |m| m.damping_ratio),
    ("heave_participation", |m| m.heave_participation),
];

impl StabilityRow {
    /// The modes present, as (re, im) of the eigenvalue with Im ≥ 0.
    pub fn eigenvalues(&self) -> Vec<(f64, f64)> {
        self.modes
            .iter()
            .map(|m| (m.eigenvalue.re, m.eigenvalue.im))
            .collect()
    }
}

/// stability.csv as a labelled dataset over `point`: the rows' fields in order, with the
/// [`MODE_COLUMNS`] of each of the [`MODES`] modes in the place of `modes`.
pub fn dataset(rows: &[StabilityRow]) -> Result<Dataset, DatasetError> {
    let mut ds = Dataset::from_rows("point", rows)?;
    let at = ds
        .variables
        .iter()
        .position(|v| v.name == "march_verdict")
        .unwrap_or(ds.variables.len());
    let after = ds.variables.split_off(at);
    for k in 0..MODES {
        for (name, value) in MODE_COLUMNS {
            let column: Vec<Option<f64>> = rows.iter().map(|r| r.modes.get(k).map(value)).collect();
            ds = ds.with(&format!("mode{}_{name}", k + 1), column);
        }
    }
    ds.variables.extend(after);
    Ok(ds)
}

/// One job: a speed (m/s) and an LCG (m from the transom).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StabilityJob {
    pub speed_m_s: f64,
    pub lcg_from_transom_m: f64,
}

/// The case of one job: `case` at that speed in calm water with that LCG.
pub fn case_of(case: &Case, job: &StabilityJob) -> Case {
    let mut c = case_at_speed(case, job.speed_m_s);
    c.hull.lcg_from_transom_m = job.lcg_from_transom_m;
    c
}

/// The row of one job; `method` is eigen or both (march is treated as both: the eigenvalues
/// are what this sweep reports).
pub fn stability_row(case: &Case, job: &StabilityJob, method: Method) -> StabilityRow {
    let c = case_of(case, job);
    let model = model_of(&c);
    let x = sqrt_half_lift_coefficient(
        model.weight_n(),
        c.water.density_kg_m3,
        c.speed_m_s,
        c.hull.beam_m,
    );
    let mut row = StabilityRow {
        v_over_sqrt_l: units::v_over_sqrt_l_from_speed(c.speed_m_s, c.hull.length_m),
        speed_m_s: c.speed_m_s,
        lcg_from_transom_m: job.lcg_from_transom_m,
        sqrt_half_c_l_beta: x,
        day_haag_critical_trim_deg: critical_trim_deg(c.hull.deadrise_rad.to_degrees(), x),
        ..StabilityRow::default()
    };
    let method = if method == Method::March {
        Method::Both
    } else {
        method
    };
    match running_condition(
        &model,
        c.numerics.integrator,
        c.numerics.dt_s,
        &PorpoisingSettings::default(),
        method,
    ) {
        Ok(rc) => {
            row.trim_deg = Some(rc.running.steady.attitude.trim_rad.to_degrees());
            if let Some(l) = rc.stability.linear {
                row.verdict = Some(l.verdict);
                row.porpoising_frequency_hz = l.porpoising_frequency_hz;
                row.max_real_part_1_s = Some(l.max_real_part_1_s);
                row.modes = l.modes().take(MODES).copied().collect();
            }
            row.march_verdict = rc.stability.march_verdict;
            row.verdicts_agree = rc.stability.verdicts_agree;
        }
        Err(e) => row.error = e.to_string(),
    }
    row
}

/// Every LCG of `lcgs_from_transom_m` must lie inside the hull (> 0 and < L); the error names
/// `field` (the option or argument that gave them).
pub fn check_lcgs(case: &Case, field: &str, lcgs_from_transom_m: &[f64]) -> Result<(), CaseError> {
    let l = case.hull.length_m;
    match lcgs_from_transom_m.iter().find(|&&x| !(x > 0.0 && x < l)) {
        Some(bad) => Err(CaseError::invalid(
            field,
            bad,
            format!("inside the hull: > 0 and < L = {l} m"),
        )),
        None => Ok(()),
    }
}

/// Run the sweep over every (speed, LCG) pair in parallel, speeds inner.
pub fn sweep(
    case: &Case,
    speeds_m_s: &[f64],
    lcgs_from_transom_m: &[f64],
    method: Method,
) -> Result<Vec<StabilityRow>, SweepError> {
    let jobs: Vec<StabilityJob> = lcgs_from_transom_m
        .iter()
        .flat_map(|&l| {
            speeds_m_s.iter().map(move |&u| StabilityJob {
                speed_m_s: u,
                lcg_from_transom_m: l,
            })
        })
        .collect();
    let outcomes = sweep::run(
        &jobs,
        None,
        |j| format!("{:.12e}@{:.12e}", j.speed_m_s, j.lcg_from_transom_m),
        None,
        false,
        "stability",
        |j| Ok(stability_row(case, j, method)),
    )?;
    Ok(outcomes
        .into_iter()
        .zip(&jobs)
        .map(|(o, j)| match o {
            Outcome::Done(r) => r,
            Outcome::Failed(e) => StabilityRow {
                speed_m_s: j.speed_m_s,
                lcg_from_transom_m: j.lcg_from_transom_m,
                error: e,
                ..StabilityRow::default()
            },
        })
        .collect())
}

/// Where porpoising sets in over speed at one LCG.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Onset {
    pub lcg_from_transom_m: f64,
    /// The lowest swept speed judged porpoising or divergent (V/√L).
    pub lowest_porpoising_v_over_sqrt_l: Option<f64>,
    /// The next lower swept speed, judged stable (V/√L).
    pub next_lower_stable_v_over_sqrt_l: Option<f64>,
    /// The speed where the largest real part crosses zero upward, interpolated linearly
    /// between those two (V/√L), with the trim and √(C_Lβ/2) interpolated there.
    pub interpolated_v_over_sqrt_l: Option<f64>,
    pub interpolated_trim_deg: Option<f64>,
    pub interpolated_sqrt_half_c_l_beta: Option<f64>,
}

/// The onset at each LCG of `rows` (in the order the LCGs first appear).
pub fn onsets(rows: &[StabilityRow]) -> Vec<Onset> {
    let mut lcgs: Vec<f64> = Vec::new();
    for r in rows {
        if !lcgs.contains(&r.lcg_from_transom_m) {
            lcgs.push(r.lcg_from_transom_m);
        }
    }
    lcgs.into_iter()
        .map(|l| {
            let mut at: Vec<&StabilityRow> = rows
                .iter()
                .filter(|r| r.lcg_from_transom_m == l && r.verdict.is_some())
                .collect();
            at.sort_by(|a, b| a.speed_m_s.total_cmp(&b.speed_m_s));
            let first = at
                .iter()
                .position(|r| r.verdict != Some(EigenVerdict::Stable));
            let mut o = Onset {
                lcg_from_transom_m: l,
                lowest_porpoising_v_over_sqrt_l: first.map(|i| at[i].v_over_sqrt_l),
                next_lower_stable_v_over_sqrt_l: None,
                interpolated_v_over_sqrt_l: None,
                interpolated_trim_deg: None,
                interpolated_sqrt_half_c_l_beta: None,
            };
            if let Some(i) = first.filter(|&i| i > 0) {
                let (a, b) = (at[i - 1], at[i]);
                o.next_lower_stable_v_over_sqrt_l = Some(a.v_over_sqrt_l);
                if let (Some(ra), Some(rb), Some(ta), Some(tb)) = (
                    a.max_real_part_1_s,
                    b.max_real_part_1_s,
                    a.trim_deg,
                    b.trim_deg,
                ) && ra < 0.0
                    && rb > ra
                {
                    let f = (-ra / (rb - ra)).clamp(0.0, 1.0);
                    let lerp = |x: f64, y: f64| x + f * (y - x);
                    o.interpolated_v_over_sqrt_l = Some(lerp(a.v_over_sqrt_l, b.v_over_sqrt_l));
                    o.interpolated_trim_deg = Some(lerp(ta, tb));
                    o.interpolated_sqrt_half_c_l_beta =
                        Some(lerp(a.sqrt_half_c_l_beta, b.sqrt_half_c_l_beta));
                }
            }
            o
        })
        .collect()
}
