//! `summary.json` of a calm sweep: program version, the case and particulars, the speeds and
//! numerics, the porpoising settings, the hull at rest, the lowest porpoising speed, warnings,
//! failures and the wall time.

use super::porpoising::{PorpoisingSettings, Verdict};
use super::speeds::SpeedRange;
use super::{CalmRow, CalmSweep, SweepSpeed};
use crate::equilibrium::Attitude;
use crate::io::case::{Case, CaseFile, Numerics};
use crate::io::dataset::{Dataset, Records};
use serde::Serialize;

/// The lowest swept speed whose calm run porpoises.
#[derive(Clone, Debug, Serialize)]
pub struct LowestPorpoising {
    /// Its speed (keys in place).
    #[serde(flatten)]
    pub speed: SweepSpeed,
    pub verdict: Verdict,
    pub pitch_double_amplitude_deg: Option<f64>,
    pub period_s: Option<f64>,
    /// The next lower swept speed (V/√L), which does not porpoise; `None` if it is the lowest
    /// swept speed. The onset lies between the two.
    pub next_lower_v_over_sqrt_l: Option<f64>,
}

/// The columns of calm.csv that summary.json repeats per speed: R_T in N and kN, R_T/Δ,
/// effective power R_T U in kW and hp.
pub const RESISTANCE_COLUMNS: [&str; 7] = [
    "v_over_sqrt_l",
    "speed_kn",
    "resistance_n",
    "resistance_kn",
    "resistance_over_weight",
    "effective_power_kw",
    "effective_power_hp",
];

/// Porpoising settings in user units.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct PorpoisingSettingsOut {
    pub threshold_double_amplitude_deg: f64,
    pub cycles: usize,
    pub march_duration_s: f64,
    pub transient_s: f64,
    pub disturbance_deg: f64,
}

impl From<&PorpoisingSettings> for PorpoisingSettingsOut {
    fn from(s: &PorpoisingSettings) -> Self {
        Self {
            threshold_double_amplitude_deg: s.threshold_rad.to_degrees(),
            cycles: s.cycles,
            march_duration_s: s.duration_s,
            transient_s: s.transient_s,
            disturbance_deg: s.disturbance_rad.to_degrees(),
        }
    }
}

/// The summary of a calm sweep.
#[derive(Clone, Debug, Serialize)]
pub struct CalmSummary {
    pub version: &'static str,
    pub command: &'static str,
    /// The case file after command-line overrides (its `[speed]` table is replaced by the sweep).
    pub case: CaseFile,
    /// Which particulars: seed-table-1, fridsma-r1275 or case-file.
    pub particulars: String,
    pub speed_range: SpeedRange,
    pub speeds_m_s: Vec<f64>,
    pub speeds_kn: Vec<f64>,
    /// Per speed: the model's calm resistance in design units (absent where it has none).
    /// (The [`RESISTANCE_COLUMNS`] of calm.csv, one object per speed.)
    pub resistance: Records,
    pub numerics: Numerics,
    pub porpoising: PorpoisingSettingsOut,
    /// The hull floating at rest: the datum of the CG rise (depth of G, m; trim, deg).
    pub rest_cg_depth_m: f64,
    pub rest_trim_deg: f64,
    pub lowest_porpoising: Option<LowestPorpoising>,
    /// Speeds (V/√L) where the model found no steady attitude, with the reason.
    pub failures: Vec<(f64, String)>,
    /// Number of speeds with status `failed` (the command then exits with
    /// [`crate::sweep::status::EXIT_POINTS_FAILED`]).
    pub points_failed: usize,
    /// Speeds (V/√L) where Savitsky's prediction is outside his stated range or missing.
    pub savitsky_out_of_range: Vec<f64>,
    pub warnings: Vec<String>,
    /// Speeds taken from the journal of an earlier, interrupted sweep.
    pub resumed: bool,
    pub wall_time_s: f64,
    pub files: Vec<String>,
}

/// Everything the summary needs beyond the sweep.
pub struct SummaryInputs<'a> {
    pub file: &'a CaseFile,
    pub case: &'a Case,
    pub particulars: &'a str,
    pub range: SpeedRange,
    pub settings: &'a PorpoisingSettings,
    pub warnings: Vec<String>,
    pub resumed: bool,
    pub wall_time_s: f64,
    pub files: Vec<String>,
}

impl CalmSummary {
    pub fn new(sweep: &CalmSweep, i: SummaryInputs) -> Self {
        Self {
            version: env!("CARGO_PKG_VERSION"),
            command: "calm",
            case: i.file.clone(),
            particulars: i.particulars.to_owned(),
            speed_range: i.range,
            speeds_m_s: sweep.rows.iter().map(|r| r.speed.speed_m_s).collect(),
            speeds_kn: sweep.rows.iter().map(|r| r.speed.speed_kn).collect(),
            resistance: Records(
                Dataset::from_rows("v_over_sqrt_l", &sweep.rows)
                    .map(|d| d.select(&RESISTANCE_COLUMNS))
                    .unwrap_or_default(),
            ),
            numerics: i.case.numerics,
            porpoising: i.settings.into(),
            rest_cg_depth_m: sweep.rest.depth_m,
            rest_trim_deg: rest_trim_deg(&sweep.rest),
            lowest_porpoising: lowest(sweep),
            points_failed: sweep
                .rows
                .iter()
                .filter(|r| r.status == crate::sweep::status::PointStatus::Failed)
                .count(),
            failures: sweep
                .rows
                .iter()
                .filter(|r| r.trim_deg.is_none())
                .map(|r| (r.speed.v_over_sqrt_l, r.error.clone()))
                .collect(),
            savitsky_out_of_range: sweep
                .rows
                .iter()
                .filter(|r| r.savitsky_in_range != Some(true))
                .map(|r| r.speed.v_over_sqrt_l)
                .collect(),
            warnings: i.warnings,
            resumed: i.resumed,
            wall_time_s: i.wall_time_s,
            files: i.files,
        }
    }
}

fn rest_trim_deg(a: &Attitude) -> f64 {
    a.trim_rad.to_degrees()
}

fn lowest(sweep: &CalmSweep) -> Option<LowestPorpoising> {
    let i = sweep.lowest_porpoising()?;
    let r: &CalmRow = &sweep.rows[i];
    let below = sweep
        .rows
        .iter()
        .filter(|o| o.speed.speed_m_s < r.speed.speed_m_s)
        .max_by(|a, b| a.speed.speed_m_s.total_cmp(&b.speed.speed_m_s))
        .map(|o| o.speed.v_over_sqrt_l);
    Some(LowestPorpoising {
        speed: r.speed,
        verdict: r.verdict.unwrap_or(Verdict::Diverged),
        pitch_double_amplitude_deg: r.pitch_double_amplitude_deg,
        period_s: r.porpoising_period_s,
        next_lower_v_over_sqrt_l: below,
    })
}
