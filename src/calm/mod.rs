//! Calm-water performance over a speed range (issue 3; the seed's Figs 13–15): at each speed the
//! model's steady running attitude (trim, CG rise above the hull floating at rest, R_T/Δ with
//! its pressure and friction parts), Savitsky's (1964) prediction beside it, and whether the
//! calm run settles or porpoises ([`porpoising`]).
//!
//! Speeds run in parallel through [`crate::sweep::run`] (progress bar, resumable journal). Each
//! speed's row is self-contained, so a failure at one speed (no steady attitude, Savitsky out of
//! his relations) is a row with its error text, not a failed sweep.
//!
//! | file | concept |
//! |---|---|
//! | `speeds.rs` | `FROM:TO:STEP` ranges, the below-planing warning |
//! | `measured.rs` | Fridsma's measured calm-water points (compiled-in data file) |
//! | `plots.rs` | trim, CG rise/B and R_T/Δ against V/√L |
//! | `summary.rs` | the sweep's summary (settings, lowest porpoising speed, wall time) |
//!
//! Which steady attitude is reported when the model has two (`equilibrium/roots_near.rs`,
//! [`crate::equilibrium::running_attitude`]), the calm march and its settles/porpoises verdict
//! (`equilibrium/porpoising.rs`) and each row's model numbers
//! ([`crate::run::calm_condition_from_rest`], shared with `planing run`) live outside this module.

pub mod measured;
pub mod plots;
pub mod speeds;
pub mod summary;

pub use crate::equilibrium::porpoising::{
    self, PorpoisingReport, PorpoisingSettings, PorpoisingSettingsError, Verdict,
};
use crate::equilibrium::{Attitude, EquilibriumError};
use crate::io::case::Case;
use crate::io::summary::DesignResistance;
use crate::run::{calm_condition_from_rest, rest_attitude};
use crate::savitsky::{SavitskyInput, SavitskyResult, savitsky};
use crate::stability::{EigenVerdict, Method as StabilityMethod};
use crate::sweep::status::PointStatus;
use crate::sweep::{self, Outcome, SweepError};
use crate::waves::Wave;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Why a calm sweep could not run at all.
#[derive(Debug, thiserror::Error)]
pub enum CalmError {
    #[error("hull at rest: {0}")]
    Rest(EquilibriumError),
    #[error("porpoising settings: {0}")]
    Settings(#[from] PorpoisingSettingsError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
}

/// One speed of a calm sweep: a row of calm.csv. A typed record because it is journaled: a
/// resumed calm or design sweep reads finished speeds back (serde round trip through
/// `*.journal.jsonl`); the tables are its dataset. Model columns are empty where the model found
/// no steady attitude (see `error`); Savitsky columns are empty where his relations give no
/// trim (see `savitsky_notes`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalmRow {
    /// The speed (its columns in place).
    #[serde(flatten)]
    pub speed: SweepSpeed,
    /// C_v = U/√(gB).
    pub beam_froude: f64,
    /// `ok`, or `failed` when the model has no result at this speed (`error` says why).
    #[serde(default)]
    pub status: PointStatus,
    /// Model's steady running trim θ (deg, bow up).
    pub trim_deg: Option<f64>,
    /// Rise of G above the hull floating at rest (m, up).
    pub cg_rise_m: Option<f64>,
    pub cg_rise_over_beam: Option<f64>,
    /// R_T/Δ, `R_T = (F_h + F_cfd) sinθ + D cosθ` (MODEL.md, "Totals").
    pub resistance_over_weight: Option<f64>,
    /// R_T in N and kN, and the effective power `P_E = R_T U` in kW and mechanical hp.
    #[serde(default)]
    pub resistance_n: Option<f64>,
    #[serde(default)]
    pub resistance_kn: Option<f64>,
    #[serde(default)]
    pub effective_power_kw: Option<f64>,
    #[serde(default)]
    pub effective_power_hp: Option<f64>,
    /// Pressure part `(F_h + F_cfd) sinθ / Δ`.
    pub pressure_resistance_over_weight: Option<f64>,
    /// Friction part `D cosθ / Δ`.
    pub friction_resistance_over_weight: Option<f64>,
    /// Wetted keel length over beam at the steady attitude.
    pub wetted_keel_over_beam: Option<f64>,
    /// The keel is wet to the bow at the steady attitude: the prismatic model has no bow shape
    /// (Fridsma's models have a curved bow one beam long), so such an attitude is outside what
    /// the model describes (see `model_notes`).
    pub bow_immersed: Option<bool>,
    /// The calm run porpoises (or diverges).
    pub porpoising: Option<bool>,
    /// settles | porpoises | unsettled | diverged.
    pub verdict: Option<Verdict>,
    /// Pitch amplitude (half the double amplitude) of the calm run after the transient (deg).
    pub pitch_amplitude_deg: Option<f64>,
    /// Pitch double amplitude of the calm run after the transient (deg).
    pub pitch_double_amplitude_deg: Option<f64>,
    /// Period of the pitch oscillation (s), when the window holds enough cycles.
    pub porpoising_period_s: Option<f64>,
    /// Heave double amplitude of the calm run after the transient (m).
    pub heave_double_amplitude_m: Option<f64>,
    /// Complete pitch cycles found after the transient.
    pub oscillation_cycles: Option<usize>,
    /// How stability was judged: march, eigen or both (`[numerics] stability`).
    pub stability_method: Option<StabilityMethod>,
    /// The eigenvalues' verdict: stable, porpoising or divergent (eigen, both).
    pub eigen_verdict: Option<EigenVerdict>,
    /// Frequency of the growing oscillation when the eigenvalues say porpoising (Hz).
    pub porpoising_frequency_hz: Option<f64>,
    /// The march's own verdict when it ran.
    pub march_verdict: Option<Verdict>,
    /// Both: whether the eigenvalues and the march agree.
    pub verdicts_agree: Option<bool>,
    /// Mean trim of the calm run after the transient (deg): where it settles or oscillates.
    pub settled_trim_deg: Option<f64>,
    /// Savitsky (1964) running trim (deg).
    pub savitsky_trim_deg: Option<f64>,
    /// Savitsky's CG rise above the model's hull at rest, over beam.
    pub savitsky_cg_rise_over_beam: Option<f64>,
    pub savitsky_resistance_over_weight: Option<f64>,
    /// Savitsky's pressure part `N sinτ / Δ` and friction part `D_f cosτ / Δ`.
    pub savitsky_pressure_resistance_over_weight: Option<f64>,
    pub savitsky_friction_resistance_over_weight: Option<f64>,
    /// Savitsky's mean wetted length over beam λ_w.
    pub savitsky_lambda: Option<f64>,
    /// Savitsky's wetted keel and chine lengths over beam.
    pub savitsky_keel_wetted_over_beam: Option<f64>,
    pub savitsky_chine_wetted_over_beam: Option<f64>,
    /// Inside Savitsky's stated range (2°–15° trim, λ_w ≤ 4, 0.6 ≤ C_v ≤ 13, 10°–30° deadrise).
    pub savitsky_in_range: Option<bool>,
    /// Each violated range condition with its numbers, or why there is no prediction.
    pub savitsky_notes: String,
    /// Which particulars: seed-table-1, fridsma-r1275 or case-file.
    pub particulars: String,
    /// The case's name.
    pub case: String,
    /// Warnings on the model's result (bow immersed).
    pub model_notes: String,
    /// Why the model has no result at this speed, or how its calm march diverged.
    pub error: String,
}

/// The speed of a calm sweep's point in the units it is swept and reported in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepSpeed {
    /// Fridsma's V/√L (knots, feet).
    pub v_over_sqrt_l: f64,
    pub speed_m_s: f64,
    /// Speed in knots.
    #[serde(default)]
    pub speed_kn: f64,
}

impl SweepSpeed {
    /// The speed of `case`.
    pub fn of(case: &Case) -> Self {
        SweepSpeed {
            v_over_sqrt_l: case.v_over_sqrt_l(),
            speed_m_s: case.speed_m_s,
            speed_kn: crate::units::knots_from_m_s(case.speed_m_s),
        }
    }
}

/// Fraction of the hull length within which a wetted keel counts as reaching the bow (the
/// wetted length is clipped at L exactly, so this only absorbs round-off).
pub const BOW_IMMERSED_TOL: f64 = 1e-9;

impl CalmRow {
    /// A row with the speed and labels of `case` and every result empty.
    pub fn blank(case: &Case, particulars: &str) -> Self {
        CalmRow {
            speed: SweepSpeed::of(case),
            beam_froude: case.beam_froude(),
            status: PointStatus::Ok,
            trim_deg: None,
            cg_rise_m: None,
            cg_rise_over_beam: None,
            resistance_over_weight: None,
            resistance_n: None,
            resistance_kn: None,
            effective_power_kw: None,
            effective_power_hp: None,
            pressure_resistance_over_weight: None,
            friction_resistance_over_weight: None,
            wetted_keel_over_beam: None,
            bow_immersed: None,
            porpoising: None,
            verdict: None,
            pitch_amplitude_deg: None,
            pitch_double_amplitude_deg: None,
            porpoising_period_s: None,
            heave_double_amplitude_m: None,
            oscillation_cycles: None,
            stability_method: None,
            eigen_verdict: None,
            porpoising_frequency_hz: None,
            march_verdict: None,
            verdicts_agree: None,
            settled_trim_deg: None,
            savitsky_trim_deg: None,
            savitsky_cg_rise_over_beam: None,
            savitsky_resistance_over_weight: None,
            savitsky_pressure_resistance_over_weight: None,
            savitsky_friction_resistance_over_weight: None,
            savitsky_lambda: None,
            savitsky_keel_wetted_over_beam: None,
            savitsky_chine_wetted_over_beam: None,
            savitsky_in_range: None,
            savitsky_notes: String::new(),
            particulars: particulars.to_owned(),
            case: case.name.clone(),
            model_notes: String::new(),
            error: String::new(),
        }
    }
}

/// The case at one speed in calm water.
pub fn case_at_speed(case: &Case, speed_m_s: f64) -> Case {
    let mut c = case.clone();
    c.speed_m_s = speed_m_s;
    c.wave = Wave::Calm;
    c.numerics.ramp_s = 0.0;
    c
}

/// Savitsky's input for a case (weight `M g`, the case's water and roughness allowance).
pub fn savitsky_input(case: &Case) -> SavitskyInput {
    let h = &case.hull;
    // A hull with lines is compared through its transom section (MODEL.md): `beam_m` and
    // `deadrise_rad` are that section's, and G's height is taken above its keel point.
    SavitskyInput {
        beam_m: h.beam_m,
        deadrise_rad: h.deadrise_rad,
        lcg_from_transom_m: h.lcg_from_transom_m,
        vcg_m: h.vcg_m - case.lines.transom_section(h).keel_height_m,
        weight_n: h.mass_kg * case.water.gravity_m_s2,
        speed_m_s: case.speed_m_s,
        density_kg_m3: case.water.density_kg_m3,
        kinematic_viscosity_m2_s: case.water.kinematic_viscosity_m2_s,
        gravity_m_s2: case.water.gravity_m_s2,
        roughness_allowance: case.model.roughness_allowance,
    }
}

/// One row: the model and Savitsky at `case`'s speed (calm water). `rest` is the attitude of
/// the hull floating at rest ([`rest_attitude`]), the datum of both CG rises; `particulars`
/// labels the row. The model's numbers are [`calm_condition_from_rest`]'s, the run command's.
pub fn calm_row(
    case: &Case,
    rest: &Attitude,
    settings: &PorpoisingSettings,
    particulars: &str,
) -> CalmRow {
    let b = case.hull.beam_m;
    let finite = |x: f64| x.is_finite().then_some(x);
    let model = calm_condition_from_rest(case, rest, settings);
    let sav = savitsky(&savitsky_input(case));
    let mut row = CalmRow::blank(case, particulars);
    match model {
        Ok((_, r, s)) => {
            let da_deg = finite(s.pitch_double_amplitude_rad.to_degrees());
            row.trim_deg = Some(r.trim_deg);
            row.cg_rise_m = Some(r.cg_rise_m);
            row.cg_rise_over_beam = Some(r.cg_rise_over_beam);
            let d = DesignResistance::new(r.resistance_n, r.resistance_over_weight, case.speed_m_s);
            row.resistance_over_weight = Some(d.resistance_over_weight);
            row.resistance_n = Some(d.resistance_n);
            row.resistance_kn = Some(d.resistance_kn);
            row.effective_power_kw = Some(d.effective_power_kw);
            row.effective_power_hp = Some(d.effective_power_hp);
            row.pressure_resistance_over_weight = Some(r.pressure_resistance_over_weight);
            row.friction_resistance_over_weight = Some(r.friction_resistance_over_weight);
            row.wetted_keel_over_beam = Some(r.wetted_keel_over_beam);
            let l = case.hull.length_m;
            let bow = r.wetted_keel_m >= l * (1.0 - BOW_IMMERSED_TOL);
            row.bow_immersed = Some(bow);
            let mut notes = Vec::new();
            if let (Some(t_deg), Some(wk)) = (r.first_root_trim_deg, r.first_root_wetted_keel_m) {
                notes.push(format!(
                    "the first steady root, trim {t_deg:.3}° (wetted keel {wk:.4} m{}), is left by the calm run, which settles on the equilibrium at {:.3}° reported here",
                    if wk >= l * (1.0 - BOW_IMMERSED_TOL) {
                        ", keel wet to the bow"
                    } else {
                        ""
                    },
                    r.trim_deg
                ));
            }
            if bow {
                notes.push(format!(
                    "keel wet to the bow (wetted keel {:.4} m = L {l} m) at trim {:.3}°: the prismatic model has no bow shape, so this attitude is outside what it describes",
                    r.wetted_keel_m, r.trim_deg
                ));
            }
            row.model_notes = notes.join("; ");
            row.porpoising = Some(s.verdict.is_porpoising());
            row.verdict = Some(s.verdict);
            row.pitch_amplitude_deg = da_deg.map(|d| 0.5 * d);
            row.pitch_double_amplitude_deg = da_deg;
            // A run that settles has no oscillation to give a period of.
            row.porpoising_period_s = s.period_s.filter(|_| s.verdict != Verdict::Settles);
            row.heave_double_amplitude_m = finite(s.heave_double_amplitude_m);
            row.oscillation_cycles = Some(s.cycles_found);
            row.stability_method = Some(r.stability_method);
            row.eigen_verdict = r.eigen_verdict;
            row.porpoising_frequency_hz = r.porpoising_frequency_hz;
            row.march_verdict = r.march_verdict;
            row.verdicts_agree = r.verdicts_agree;
            row.settled_trim_deg =
                (s.verdict != Verdict::Diverged).then(|| s.mean_pitch_rad.to_degrees());
            if let Some(d) = &s.divergence {
                row.error = d.clone();
            }
        }
        Err(e) => row.error = format!("steady running attitude: {e}"),
    }
    match sav {
        Ok(r) => fill_savitsky(&mut row, &r, rest.depth_m, b),
        Err(e) => row.savitsky_notes = format!("no Savitsky prediction: {e}"),
    }
    if row.trim_deg.is_none() {
        row.status = PointStatus::Failed;
    }
    row
}

fn fill_savitsky(row: &mut CalmRow, r: &SavitskyResult, rest_depth_m: f64, b: f64) {
    let w = r.resistance_n / r.resistance_over_weight;
    row.savitsky_trim_deg = Some(r.trim_rad.to_degrees());
    row.savitsky_cg_rise_over_beam = Some(r.cg_rise_m(rest_depth_m) / b);
    row.savitsky_resistance_over_weight = Some(r.resistance_over_weight);
    row.savitsky_pressure_resistance_over_weight = Some(r.pressure_resistance_n / w);
    row.savitsky_friction_resistance_over_weight = Some(r.friction_resistance_n / w);
    row.savitsky_lambda = Some(r.lambda_w);
    row.savitsky_keel_wetted_over_beam = Some(r.keel_wetted_m / b);
    row.savitsky_chine_wetted_over_beam = Some(r.chine_wetted_m / b);
    row.savitsky_in_range = Some(r.in_range);
    row.savitsky_notes = r.range_notes.join("; ");
}

/// A finished calm sweep.
#[derive(Clone, Debug)]
pub struct CalmSweep {
    /// One row per speed, ascending as given.
    pub rows: Vec<CalmRow>,
    /// The hull floating at rest (the datum of the CG rise).
    pub rest: Attitude,
}

impl CalmSweep {
    /// Index of the lowest speed whose calm run porpoises (or diverges).
    pub fn lowest_porpoising(&self) -> Option<usize> {
        self.rows
            .iter()
            .enumerate()
            .filter(|(_, r)| r.porpoising == Some(true))
            .min_by(|a, b| a.1.speed.speed_m_s.total_cmp(&b.1.speed.speed_m_s))
            .map(|(i, _)| i)
    }
}

/// FNV-1a 64-bit hash: a stable fingerprint of the sweep's settings for journal keys, so a
/// resumed sweep with a different case or numerics does not reuse stale results.
fn fingerprint(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Run the calm sweep of `case` over `speeds_m_s` in parallel. With `journal`, each finished
/// speed is appended to it; with `resume`, speeds already there (same case and settings) are
/// not run again.
pub fn sweep(
    case: &Case,
    speeds_m_s: &[f64],
    settings: &PorpoisingSettings,
    particulars: &str,
    journal: Option<&Path>,
    resume: bool,
) -> Result<CalmSweep, CalmError> {
    settings.validate(case.numerics.dt_s)?;
    let rest = rest_attitude(case).map_err(CalmError::Rest)?.attitude;
    let base = case_at_speed(case, case.speed_m_s);
    let print = serde_json::to_string(&(&base, settings, particulars)).unwrap_or_default();
    let tag = fingerprint(&print);
    let outcomes = sweep::run(
        speeds_m_s,
        None,
        |u| format!("calm u={u:.12e} m/s settings={tag:016x}"),
        journal,
        resume,
        "calm sweep",
        |&u| {
            Ok(calm_row(
                &case_at_speed(case, u),
                &rest,
                settings,
                particulars,
            ))
        },
    )?;
    let rows = outcomes
        .into_iter()
        .zip(speeds_m_s)
        .map(|(o, &u)| match o {
            Outcome::Done(r) => r,
            // calm_row never fails; a journal record of a failure still gives a row.
            Outcome::Failed(msg) => {
                let mut r = CalmRow::blank(&case_at_speed(case, u), particulars);
                r.status = PointStatus::Failed;
                r.error = msg;
                r
            }
        })
        .collect();
    Ok(CalmSweep { rows, rest })
}
