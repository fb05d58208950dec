//! One case end to end: the hull at rest, the steady calm running attitude and its stability,
//! then (in waves) a time-marched run from that attitude with the amplitude ramped in, its
//! history and its steady response. A wave run stops once its response is steady (see
//! `run::response`) or at its maximum duration. A hull that leaves the water flies and lands
//! (`run::flight`); the flights of the whole run are reported with it.

mod flight;
mod irregular;
pub mod plot;
mod response;
#[cfg(test)]
mod tests;

pub use flight::{FlightStatistics, flight_statistics};
pub use irregular::{IrregularResponse, PeakSummary, analyse_irregular};
pub use response::{
    AccelStatistics, MIN_RESPONSE_CYCLES, MotionStatistics, Normalisation, Response, ResponseError,
    ResponseTracker, Signals, SteadyReport, StopReason, SummaryStats, analyse,
};

use crate::analysis::{AnalysisError, SteadyCriterion};
use crate::dynamics::{DEPTH, DEPTH_RATE, Evaluation, PITCH, PITCH_RATE, PlaningModel, State};
use crate::envelope::{Envelope, OutOfEnvelope};
use crate::equilibrium::{
    Attitude, EquilibriumError, PorpoisingReport, PorpoisingSettings, SteadyAttitude, Verdict,
    steady_attitude,
};
use crate::io::case::Case;
use crate::model::ModelOptions;
use crate::simulate::{MarchError, MarchStats, march_with};
use crate::stability::{
    EigenVerdict, Linearisation, LinearisationError, StabilityError, StabilityOutcome,
    running_condition,
};
use crate::waves::Wave;
use serde::Serialize;
use std::ops::ControlFlow;
use std::time::Instant;

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("steady running attitude: {0}")]
    Equilibrium(#[from] EquilibriumError),
    #[error("stability of the running attitude: {0}")]
    Linearisation(#[from] LinearisationError),
    #[error("hull at rest: {0}")]
    Rest(EquilibriumError),
    #[error(transparent)]
    March(#[from] MarchError),
    #[error(transparent)]
    OutOfEnvelope(#[from] OutOfEnvelope),
    #[error("response analysis: {0}")]
    Analysis(#[from] AnalysisError),
    #[error("wave response after {duration_s:.2} s: {source}")]
    Response {
        duration_s: f64,
        source: ResponseError,
    },
}

/// The calm-water running condition.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct EquilibriumReport {
    pub trim_deg: f64,
    /// z_G, depth of G below the calm surface (m, down).
    pub depth_m: f64,
    /// Rise of G above its position floating at rest (m, up).
    pub cg_rise_m: f64,
    pub cg_rise_over_beam: f64,
    pub resistance_n: f64,
    pub resistance_over_weight: f64,
    /// Pressure (normal-force) part `(F_h + F_cfd) sinθ` and friction part `D cosθ` of R_T/Δ.
    pub pressure_resistance_over_weight: f64,
    pub friction_resistance_over_weight: f64,
    pub wetted_keel_m: f64,
    pub wetted_keel_over_beam: f64,
    /// Hull at rest: depth of G (m) and trim (deg).
    pub rest_depth_m: f64,
    pub rest_trim_deg: f64,
    /// The deciding verdict: true only when the attitude is stable (`verdict` says why not).
    pub stable: bool,
    /// The deciding verdict in the march's terms: the march's own under `stability = "march"`,
    /// the eigenvalues' (stable → settles, porpoising → porpoises, divergent → diverged) under
    /// `eigen` and `both`.
    pub verdict: Verdict,
    /// How stability was judged (`[numerics] stability`).
    pub stability_method: crate::stability::Method,
    /// The eigenvalues' verdict (eigen and both): stable, porpoising or divergent.
    pub eigen_verdict: Option<EigenVerdict>,
    /// Frequency of the growing oscillation when the eigenvalues say porpoising (Hz).
    pub porpoising_frequency_hz: Option<f64>,
    /// The march's own verdict when it ran (march; eigen when the eigenvalues say unstable;
    /// both).
    pub march_verdict: Option<Verdict>,
    /// Both: whether the eigenvalues at the march's starting root and the march agree.
    pub verdicts_agree: Option<bool>,
    /// The linearisation: Jacobian, eigenvalues, modes, stability derivatives (eigen, both).
    pub linearisation: Option<Linearisation>,
    pub pitch_double_amplitude_deg: f64,
    pub heave_double_amplitude_m: f64,
    pub oscillation_period_s: Option<f64>,
    /// Where the calm march settles (mean of its final window).
    pub settled_trim_deg: f64,
    pub settled_depth_m: f64,
    /// When the calm run left the first root of the moment balance for another, that root's
    /// trim (deg); the reported attitude is the one it settled on.
    pub first_root_trim_deg: Option<f64>,
    /// That first root's wetted keel length (m).
    pub first_root_wetted_keel_m: Option<f64>,
}

/// One sample of a run's time history: a row of history.csv. A typed record rather than
/// columns built straight into the [`crate::io::dataset::Dataset`]: [`RunResult::history`] is
/// the Rust API's time history (plots, the non-finite check, tests and library users read
/// `history[i].pitch_deg`); the CSV, netCDF and Python tables are its dataset
/// ([`crate::io::dataset::Dataset::from_rows`]).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct HistoryRow {
    pub t_s: f64,
    /// Rise of G above its calm running position (m, up).
    pub rise_m: f64,
    /// Depth of G below the calm surface, z_G (m, down).
    pub cg_depth_m: f64,
    pub pitch_deg: f64,
    /// Upward velocity of G, −ż_G (m/s, up).
    pub rise_rate_m_s: f64,
    pub pitch_rate_deg_s: f64,
    pub cg_accel_g: f64,
    pub bow_accel_g: f64,
    pub wave_at_cg_m: f64,
    pub f_hydro_n: f64,
    pub f_crossflow_n: f64,
    pub f_buoyancy_n: f64,
    pub friction_n: f64,
    pub resistance_n: f64,
    pub wetted_keel_m: f64,
}

/// Everything a run produced.
#[derive(Clone, Debug)]
pub struct RunResult {
    pub case: Case,
    pub equilibrium: EquilibriumReport,
    pub stability: PorpoisingReport,
    pub history: Vec<HistoryRow>,
    pub signals: Signals,
    pub response: Option<Response>,
    /// In an irregular sea: the record's statistics after the ramp (`response` is `None`).
    pub irregular: Option<IrregularResponse>,
    /// Flights over the whole run (after the start; the ramp included).
    pub flight: FlightStatistics,
    pub march: MarchStats,
    pub wall_time_s: f64,
}

/// The model of a case, with the case's quadrature.
pub fn model_of(case: &Case) -> PlaningModel {
    PlaningModel::of_hull(
        case.hull,
        case.lines.clone(),
        case.water,
        case.speed_m_s,
        case.wave.clone(),
        case.model,
        case.numerics.quadrature,
        case.numerics.ramp_s,
    )
}

/// The model of the hull at rest: zero speed, calm water, hydrostatic options.
pub fn rest_model(case: &Case) -> PlaningModel {
    PlaningModel::of_hull(
        case.hull,
        case.lines.clone(),
        case.water,
        0.0,
        Wave::Calm,
        ModelOptions::hydrostatic(),
        case.numerics.quadrature,
        0.0,
    )
}

/// The hull floating at rest ([`rest_model`]'s steady attitude).
pub fn rest_attitude(case: &Case) -> Result<SteadyAttitude, EquilibriumError> {
    steady_attitude(&rest_model(case))
}

/// The steady calm attitude of a case, its report against the hull at rest, and its stability
/// (the calm march with the default [`PorpoisingSettings`]).
///
/// The hull at rest and the running condition are independent root finds: they run side by
/// side ([`side_by_side`]), each exactly as it would alone, so the result is the same bits.
pub fn calm_condition(case: &Case) -> Result<CalmCondition, RunError> {
    let settings = PorpoisingSettings::default();
    let model = model_of(case);
    let (rest, running) = side_by_side(
        || rest_attitude(case),
        || running_condition_of(case, &model, &settings),
    );
    let rest = rest.map_err(RunError::Rest)?;
    let running = running.map_err(|e| match e {
        StabilityError::Equilibrium(e) => RunError::Equilibrium(e),
        StabilityError::Linearisation(e) => RunError::Linearisation(e),
    })?;
    Ok(calm_report(case, &model, &rest.attitude, running))
}

/// `(a(), b())`, the two run side by side: by `rayon::join` inside a rayon pool (a sweep's
/// cases), else `a` on a scoped thread of its own, so a single run starts no thread pool.
fn side_by_side<A: Send, B>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B)
where
    B: Send,
{
    if rayon::current_thread_index().is_some() {
        rayon::join(a, b)
    } else {
        std::thread::scope(|s| {
            let h = s.spawn(a);
            let b = b();
            (h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)), b)
        })
    }
}

/// The running condition of `case` (the equilibrium the calm run settles on,
/// `equilibrium::running_attitude`, judged by `stability::running_condition` as the case says).
fn running_condition_of(
    case: &Case,
    model: &PlaningModel,
    settings: &PorpoisingSettings,
) -> Result<crate::stability::RunningCondition, StabilityError> {
    running_condition(
        model,
        case.numerics.integrator,
        case.numerics.dt_s,
        settings,
        case.numerics.stability,
    )
}

/// The calm running condition of `case` against the hull's attitude floating at rest `rest`,
/// its stability judged as the case says (`[numerics] stability`; the march, when it runs, with
/// `settings`): the one place the report's numbers are formed, for `run` and for the calm sweep
/// (`calm::calm_row`) alike.
pub fn calm_condition_from_rest(
    case: &Case,
    rest: &Attitude,
    settings: &PorpoisingSettings,
) -> Result<CalmCondition, StabilityError> {
    let model = model_of(case);
    let running = running_condition_of(case, &model, settings)?;
    Ok(calm_report(case, &model, rest, running))
}

/// The report of the running condition `rc` of `case` (whose model is `model`) against the
/// hull at rest `rest`.
fn calm_report(
    case: &Case,
    model: &PlaningModel,
    rest: &Attitude,
    rc: crate::stability::RunningCondition,
) -> CalmCondition {
    let (ra, so): (_, StabilityOutcome) = (rc.running, rc.stability);
    let (eq, stab) = (ra.steady, ra.porpoising);
    let weight = model.weight_n();
    let e = &eq.evaluation;
    let (st, ct) = eq.attitude.trim_rad.sin_cos();
    let rise = rest.depth_m - eq.attitude.depth_m;
    let report = EquilibriumReport {
        trim_deg: eq.attitude.trim_rad.to_degrees(),
        depth_m: eq.attitude.depth_m,
        cg_rise_m: rise,
        cg_rise_over_beam: rise / case.hull.beam_m,
        resistance_n: e.resistance_n,
        resistance_over_weight: e.resistance_n / weight,
        // MODEL.md "Totals": R_T = (F_h + F_cfd) sinθ + D cosθ.
        pressure_resistance_over_weight: (e.f_h_n + e.integrals.f_cfd_n) * st / weight,
        friction_resistance_over_weight: e.friction_n * ct / weight,
        wetted_keel_m: e.integrals.wetted_keel_m,
        wetted_keel_over_beam: e.integrals.wetted_keel_m / case.hull.beam_m,
        rest_depth_m: rest.depth_m,
        rest_trim_deg: rest.trim_rad.to_degrees(),
        stable: stab.verdict == Verdict::Settles,
        verdict: stab.verdict,
        pitch_double_amplitude_deg: stab.pitch_double_amplitude_rad.to_degrees(),
        heave_double_amplitude_m: stab.heave_double_amplitude_m,
        // A run that settles has no oscillation to give a period of.
        oscillation_period_s: stab.period_s.filter(|_| stab.verdict != Verdict::Settles),
        settled_trim_deg: stab.mean_pitch_rad.to_degrees(),
        settled_depth_m: stab.mean_depth_m,
        first_root_trim_deg: ra.moved_from.map(|(t, _)| t.to_degrees()),
        first_root_wetted_keel_m: ra.moved_from.map(|(_, wk)| wk),
        stability_method: so.method,
        eigen_verdict: so.eigen_verdict(),
        porpoising_frequency_hz: so.linear.and_then(|l| l.porpoising_frequency_hz),
        march_verdict: match so.method {
            crate::stability::Method::March => Some(stab.verdict),
            _ => so.march_verdict,
        },
        verdicts_agree: so.verdicts_agree,
        linearisation: so.linear,
    };
    (eq, report, stab)
}

/// The calm running condition of a case: its attitude, its report and its stability. It depends
/// on the hull, speed, water, model options and numerics but not on the wave, so a sweep over
/// waves can compute it once (see [`run_case_with`]).
pub type CalmCondition = (SteadyAttitude, EquilibriumReport, PorpoisingReport);

/// Run a case: calm condition, then the time march (calm or in waves) and its response.
pub fn run_case(case: &Case) -> Result<RunResult, RunError> {
    let clock = Instant::now();
    let calm = calm_condition(case)?;
    let mut result = run_case_with(case, calm)?;
    result.wall_time_s = clock.elapsed().as_secs_f64();
    Ok(result)
}

/// The steady-state criterion of a case, `None` when detection is off.
pub fn steady_criterion(case: &Case) -> Option<SteadyCriterion> {
    (case.numerics.steady_cycles > 0).then(|| SteadyCriterion {
        consecutive_cycles: case.numerics.steady_cycles,
        rel_tol: case.numerics.steady_tolerance,
        max_period_cycles: case.numerics.steady_max_period,
        ..SteadyCriterion::default()
    })
}

/// Run a case from its already computed calm condition (which must be `calm_condition(case)`
/// or that of a case differing only in its wave). The wall time covers the march and analysis.
pub fn run_case_with(case: &Case, calm: CalmCondition) -> Result<RunResult, RunError> {
    run_case_with_progress(case, calm, &|_| {})
}

/// [`run_case_with`], calling `progress` with the simulated time at every step (for a progress
/// bar on a long march).
pub fn run_case_with_progress(
    case: &Case,
    calm: CalmCondition,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<RunResult, RunError> {
    let clock = Instant::now();
    let (eq, report, stability) = calm;
    let mut model = model_of(case);
    let n = &case.numerics;
    let steps = (n.duration_s / n.dt_s).round() as u64;
    let y0: State = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
    let bow_x = case.hull.bow_gauge_x_m();
    let g = case.water.gravity_m_s2;
    let mut signals = Signals::default();
    let cap = steps as usize + 1;
    for v in [
        &mut signals.t_s,
        &mut signals.heave_up_m,
        &mut signals.pitch_rad,
        &mut signals.cg_accel_g,
        &mut signals.bow_accel_g,
        &mut signals.wave_at_cg_m,
        &mut signals.wetted_keel_m,
    ] {
        v.reserve_exact(cap);
    }
    let mut history = Vec::with_capacity(cap / n.output_every_steps as usize + 1);
    let mut step = 0u64;
    let z_eq = eq.attitude.depth_m;
    let wave = &case.wave;
    let ramp_s = n.ramp_s;
    let mut tracker = match &case.wave {
        // An irregular record runs its whole duration (no steady state to wait for).
        Wave::Calm | Wave::Irregular(_) => None,
        Wave::Regular(w) => {
            let period = w.encounter_period_s(case.speed_m_s);
            let norm = Normalisation {
                height_m: w.height_m(),
                slope_rad: w.wavenumber_rad_m * w.height_m(),
                calm_trim_rad: eq.attitude.trim_rad,
            };
            let expected = ((n.duration_s - ramp_s) / period).ceil().max(0.0) as usize + 1;
            Some(ResponseTracker::new(
                ramp_s,
                period,
                norm,
                steady_criterion(case),
                expected,
            )?)
        }
    };
    let mut tracking_error = None;
    let envelope = Envelope::default();
    let mut outside = None;
    let (y_end, stats) = march_with(&mut model, &n.stepping(), 0.0, y0, steps, |s| {
        let e: &Evaluation = s.evaluation;
        let y = s.state;
        let (cg_up, bow_up) = PlaningModel::upward_accelerations_g(bow_x, g, y[PITCH], e);
        let zeta = crate::strip::wave_elevation_m(
            wave,
            case.speed_m_s * s.t_s,
            s.t_s,
            crate::waves::ramp(s.t_s, ramp_s),
        );
        if let Err(e) = envelope.check_sample(s.t_s, y, cg_up, bow_up) {
            outside = Some(e);
            return ControlFlow::Break(());
        }
        progress(s.t_s);
        signals.t_s.push(s.t_s);
        signals.heave_up_m.push(z_eq - y[DEPTH]);
        signals.pitch_rad.push(y[PITCH]);
        signals.cg_accel_g.push(cg_up);
        signals.bow_accel_g.push(bow_up);
        signals.wave_at_cg_m.push(zeta);
        signals.wetted_keel_m.push(e.integrals.wetted_keel_m);
        if step.is_multiple_of(n.output_every_steps) {
            history.push(HistoryRow {
                t_s: s.t_s,
                rise_m: z_eq - y[DEPTH],
                cg_depth_m: y[DEPTH],
                pitch_deg: y[PITCH].to_degrees(),
                rise_rate_m_s: -y[DEPTH_RATE],
                pitch_rate_deg_s: y[PITCH_RATE].to_degrees(),
                cg_accel_g: cg_up,
                bow_accel_g: bow_up,
                wave_at_cg_m: zeta,
                f_hydro_n: e.f_h_n,
                f_crossflow_n: e.integrals.f_cfd_n,
                f_buoyancy_n: e.integrals.f_b_n,
                friction_n: e.friction_n,
                resistance_n: e.resistance_n,
                wetted_keel_m: e.integrals.wetted_keel_m,
            });
        }
        step += 1;
        if let Some(tr) = tracker.as_mut() {
            match tr.push(s.t_s, z_eq - y[DEPTH], y[PITCH], cg_up, bow_up) {
                Ok(true) => return ControlFlow::Break(()),
                Ok(false) => {}
                Err(err) => {
                    tracking_error = Some(err);
                    return ControlFlow::Break(());
                }
            }
        }
        ControlFlow::Continue(())
    })?;
    if let Some(e) = outside {
        return Err(e.into());
    }
    if let Some(err) = tracking_error {
        return Err(err.into());
    }
    let response = tracker
        .map(|tr| tr.response(&signals))
        .transpose()
        .map_err(|source| RunError::Response {
            duration_s: n.duration_s,
            source,
        })?;
    if let Some(r) = &response {
        let t_end = signals.t_s.last().copied().unwrap_or(0.0);
        envelope.check_raos(r.heave_rao, r.pitch_rao, t_end, &y_end)?;
    }
    let irregular = case.wave.irregular().map(|sea| {
        let we = sea.peak_encounter_frequency_rad_s(case.speed_m_s, g);
        analyse_irregular(&signals, ramp_s, std::f64::consts::TAU / we)
    });
    let flight = flight_statistics(
        &signals.t_s,
        &signals.wetted_keel_m,
        &signals.cg_accel_g,
        &signals.bow_accel_g,
        f64::NEG_INFINITY,
        f64::INFINITY,
    );
    Ok(RunResult {
        case: case.clone(),
        equilibrium: report,
        stability,
        history,
        signals,
        response,
        irregular,
        flight,
        march: stats,
        wall_time_s: clock.elapsed().as_secs_f64(),
    })
}
