//! `summary.json` of one run: program version, the case as given and as resolved, the calm
//! running condition, the wave response and the cost.

use super::case::{Case, CaseFile};
use crate::diagnostics::{Diagnostic, check_run};
use crate::run::{EquilibriumReport, FlightStatistics, Response, RunResult};
use serde::Serialize;

/// The summary of one run.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    pub version: &'static str,
    /// The case file after command-line overrides, with every default filled in.
    pub case: CaseFile,
    /// The resolved case in SI units and radians.
    pub resolved: Case,
    pub v_over_sqrt_l: f64,
    pub beam_froude: f64,
    pub equilibrium: EquilibriumReport,
    pub response: Option<Response>,
    /// Flights over the whole run: take-offs, landings, time airborne, re-entry accelerations
    /// (the response's own `flight` covers its analysed window).
    pub flight: FlightStatistics,
    pub wall_time_s: f64,
    pub steps: u64,
    /// Step attempts rejected by the adaptive error test (0 for fixed steps).
    pub rejected_steps: u64,
    /// Right-hand-side evaluations by the integrator.
    pub rhs_evaluations: u64,
    /// Extra evaluations at each step for the history and the analysis.
    pub diagnostic_evaluations: u64,
    /// Station evaluations per second over the whole run.
    pub station_evaluations_per_s: f64,
    /// Numerics or regime that may not give a trustworthy answer ([`crate::diagnostics`]).
    pub warnings: Vec<Diagnostic>,
}

impl RunSummary {
    /// The summary of `result` for case file `file`.
    pub fn new(file: &CaseFile, result: &RunResult) -> Self {
        let evals = result.march.rhs_evaluations + result.march.diagnostic_evaluations;
        Self {
            version: env!("CARGO_PKG_VERSION"),
            case: file.clone(),
            resolved: result.case.clone(),
            v_over_sqrt_l: result.case.v_over_sqrt_l(),
            beam_froude: result.case.beam_froude(),
            equilibrium: result.equilibrium,
            response: result.response,
            flight: result.flight,
            wall_time_s: result.wall_time_s,
            steps: result.march.steps,
            rejected_steps: result.march.rejected_steps,
            rhs_evaluations: result.march.rhs_evaluations,
            diagnostic_evaluations: result.march.diagnostic_evaluations,
            // Stations per pass: the strips, or the Gauss rule's nominal two pieces.
            station_evaluations_per_s: (evals as f64
                * crate::run::model_of(&result.case).quadrature.nodes() as f64)
                / result.wall_time_s.max(1e-9),
            warnings: check_run(result)
                .into_iter()
                .map(Diagnostic::from)
                .collect(),
        }
    }
}
