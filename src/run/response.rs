//! The steady response of a wave run (issue 4, items 1–2; MODEL.md, "Post-processing that the
//! seed defines"): per-encounter-cycle extrema of the normalised heave and pitch and of the
//! upward CG and bow accelerations, an incremental steady-state test on them so the run can stop
//! once steady, and the statistics of the steady window.
//!
//! Normalisation (the seed's): heave (up, relative to the calm running position) over the wave
//! height H; pitch (bow up, relative to the calm running trim) over the wave slope `kH = 2πH/λ`;
//! accelerations in g. Cycle windows are `[t0 + iT_e, t0 + (i+1)T_e)` from the end of the ramp,
//! so each holds one whole encounter period and its maximum and minimum are the cycle's crest
//! and trough whatever the response's phase.
//!
//! Steadiness (issue 4, item 1): over K consecutive cycles the cycle-to-cycle change of each of
//! heave double amplitude, pitch double amplitude, CG peak and bow peak is below the tolerance
//! (the rule and its floor are [`SteadyDetector`]'s). The statistics are then taken over the
//! K + 1 cycles of that window; a run that reaches its maximum duration first is analysed over
//! the second half of its post-ramp cycles and reported as not converged.
//!
//! A response that repeats only every n encounter cycles (period doubling, issue 12) is steady
//! with period n when K whole n-cycles repeat ([`SteadyDetector`]); its window is K + 1 whole
//! n-cycles, `period_cycles` reports n, and the RAOs (mean maximum less mean minimum, every
//! cycle of the n-cycle weighed once) are joined by the double amplitude over the whole n-cycle
//! (`heave_n_cycle_double_amplitude`: highest maximum less lowest minimum in each n-cycle,
//! averaged). Flights within the window are counted ([`super::flight`]).

use super::flight::{FlightStatistics, flight_statistics};
use crate::analysis::{
    AnalysisError, CycleExtrema, CycleTracker, ExtremaStatistics, PeakStatistics, Series,
    SteadyCriterion, SteadyDetector, Summary, phase_lead,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Fewest whole encounter cycles a response is taken over.
pub const MIN_RESPONSE_CYCLES: usize = 3;

/// The signals a response is computed from, sampled at every step.
#[derive(Clone, Debug, Default)]
pub struct Signals {
    pub t_s: Vec<f64>,
    /// Heave, up, relative to the calm attitude (m).
    pub heave_up_m: Vec<f64>,
    pub pitch_rad: Vec<f64>,
    /// Upward accelerations (g).
    pub cg_accel_g: Vec<f64>,
    pub bow_accel_g: Vec<f64>,
    /// Wave elevation at G (m, up).
    pub wave_at_cg_m: Vec<f64>,
    /// Wetted keel length (m; 0 while the hull flies). May be empty (no flight analysis).
    pub wetted_keel_m: Vec<f64>,
}

/// What a response is normalised by.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Normalisation {
    /// Wave height H (m).
    pub height_m: f64,
    /// Wave slope `kH = 2πH/λ` (rad).
    pub slope_rad: f64,
    /// Calm running trim the pitch is measured from (rad).
    pub calm_trim_rad: f64,
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// K consecutive cycles agreed within the tolerance.
    Steady,
    /// The maximum duration came first.
    MaxDuration,
    /// Steady-state detection was off (`numerics.steady_cycles = 0`): the full duration ran.
    Disabled,
}

/// How the run ended and which cycles the statistics cover.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SteadyReport {
    pub stop: StopReason,
    /// True when the response was steady by the criterion.
    pub converged: bool,
    /// K, consecutive agreeing cycle-to-cycle changes required (0: detection off).
    pub consecutive_cycles: usize,
    /// Relative tolerance on each cycle-to-cycle change.
    pub tolerance: f64,
    /// Whole cycles completed after the ramp.
    pub cycles_run: usize,
    /// First and last analysed cycle (counted from the end of the ramp).
    pub first_cycle: usize,
    pub last_cycle: usize,
    /// n: the steady response repeats every n encounter cycles (1: an ordinary steady state;
    /// 2: period doubling). 1 when not converged.
    pub period_cycles: usize,
    /// Longest period the detector looked for (encounter cycles).
    pub max_period_cycles: usize,
    /// Largest relative change between the last two cycles run.
    pub last_relative_change: Option<f64>,
    /// Time at which the run stopped (s).
    pub stop_time_s: f64,
}

/// Count, mean, population variance, standard deviation and RMS of extrema about the mean level.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SummaryStats {
    pub count: usize,
    pub mean: f64,
    pub variance: f64,
    pub std_dev: f64,
    pub rms: f64,
}

impl From<Summary> for SummaryStats {
    fn from(s: Summary) -> Self {
        Self {
            count: s.count,
            mean: s.mean,
            variance: s.variance,
            std_dev: s.std_dev,
            rms: s.rms,
        }
    }
}

/// The seed's statistics of a normalised motion: the mean level halfway between the average
/// maximum and the average minimum, the double amplitude, and the maxima and minima about it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionStatistics {
    pub mean_level: f64,
    pub double_amplitude: f64,
    pub maxima: SummaryStats,
    pub minima: SummaryStats,
}

impl From<ExtremaStatistics> for MotionStatistics {
    fn from(s: ExtremaStatistics) -> Self {
        Self {
            mean_level: s.mean_level,
            double_amplitude: s.double_amplitude,
            maxima: s.maxima.into(),
            minima: s.minima.into(),
        }
    }
}

/// Per-cycle upward peaks of an acceleration (g).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AccelStatistics {
    pub count: usize,
    pub mean_g: f64,
    pub highest_g: f64,
    /// Average of the highest 1/3 (`max(1, ⌊n/3⌋)` peaks).
    pub highest_third_g: f64,
    /// Average of the highest 1/10 (`max(1, ⌊n/10⌋)` peaks).
    pub highest_tenth_g: f64,
}

impl From<PeakStatistics> for AccelStatistics {
    fn from(p: PeakStatistics) -> Self {
        Self {
            count: p.count,
            mean_g: p.mean,
            highest_g: p.highest,
            highest_third_g: p.mean_highest_third,
            highest_tenth_g: p.mean_highest_tenth,
        }
    }
}

/// Steady response to a regular wave (MODEL.md normalisation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Response {
    /// Heave double amplitude / H.
    pub heave_rao: f64,
    /// Pitch double amplitude / (2πH/λ).
    pub pitch_rao: f64,
    /// Mean upward peak per encounter cycle at G and at the bow gauge (g).
    pub cg_accel_g: f64,
    pub bow_accel_g: f64,
    /// Highest upward peak in the window (g).
    pub cg_accel_highest_g: f64,
    pub bow_accel_highest_g: f64,
    /// First-harmonic phase of heave (up) and pitch (bow up) relative to the wave elevation at
    /// G, degrees in (−180, 180], positive = the response leads the crest. Long waves: heave
    /// → 0°, pitch → +90° (the hull follows the slope, which leads the crest by a quarter).
    pub heave_phase_deg: f64,
    pub pitch_phase_deg: f64,
    pub encounter_frequency_rad_s: f64,
    pub encounter_period_s: f64,
    /// The analysed window and its whole encounter cycles.
    pub window_start_s: f64,
    pub window_end_s: f64,
    pub cycles: usize,
    /// Heave / H: mean level and maxima/minima statistics about it.
    pub heave: MotionStatistics,
    /// (Pitch − calm trim) / (2πH/λ): mean level and maxima/minima statistics about it.
    pub pitch: MotionStatistics,
    pub cg_accel: AccelStatistics,
    pub bow_accel: AccelStatistics,
    pub steady: SteadyReport,
    /// Highest maximum less lowest minimum of heave/H and Δpitch/(kH) within each whole
    /// n-cycle of the window (n = `steady.period_cycles`), averaged over the n-cycles; for a
    /// period-1 response the mean per-cycle double amplitude.
    pub heave_n_cycle_double_amplitude: f64,
    pub pitch_n_cycle_double_amplitude: f64,
    /// Flights within the window (`None` when the signals carry no wetted length).
    pub flight: Option<FlightStatistics>,
}

/// Per-cycle tracking of the four responses and the steady-state test, fed one sample at a
/// time during the march. Memory: one `CycleExtrema` per cycle and signal, reserved up front.
#[derive(Clone, Debug)]
pub struct ResponseTracker {
    norm: Normalisation,
    period_s: f64,
    trackers: [CycleTracker; 4],
    /// Completed cycles of heave/H, Δpitch/(kH), CG g, bow g, in order.
    cycles: [Vec<CycleExtrema>; 4],
    detector: Option<SteadyDetector<4>>,
    criterion: SteadyCriterion,
    last_t_s: f64,
}

impl ResponseTracker {
    /// A tracker for cycles of `period_s` from `t0_s` (the end of the ramp). `steady = None`
    /// turns detection off. `expected_cycles` sizes the buffers (they grow if it is short).
    ///
    /// Errors: as [`CycleTracker::new`] and [`SteadyDetector::new`], and
    /// [`AnalysisError::InvalidParameter`] for a non-positive H or slope.
    pub fn new(
        t0_s: f64,
        period_s: f64,
        norm: Normalisation,
        steady: Option<SteadyCriterion>,
        expected_cycles: usize,
    ) -> Result<Self, AnalysisError> {
        for (name, v) in [("height_m", norm.height_m), ("slope_rad", norm.slope_rad)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(AnalysisError::InvalidParameter {
                    name,
                    value: v,
                    allowed: "finite and > 0",
                });
            }
        }
        let tracker = CycleTracker::new(t0_s, period_s)?;
        let detector = steady.map(SteadyDetector::new).transpose()?;
        Ok(Self {
            norm,
            period_s,
            trackers: [tracker; 4],
            cycles: std::array::from_fn(|_| Vec::with_capacity(expected_cycles)),
            criterion: steady.unwrap_or(SteadyCriterion {
                consecutive_cycles: 0,
                ..SteadyCriterion::default()
            }),
            detector,
            last_t_s: f64::NAN,
        })
    }

    /// Feed one sample; returns true once the response is steady (latched).
    ///
    /// Errors: as [`CycleTracker::push`] (non-finite or non-increasing samples).
    pub fn push(
        &mut self,
        t_s: f64,
        heave_up_m: f64,
        pitch_rad: f64,
        cg_up_g: f64,
        bow_up_g: f64,
    ) -> Result<bool, AnalysisError> {
        let values = [
            heave_up_m / self.norm.height_m,
            (pitch_rad - self.norm.calm_trim_rad) / self.norm.slope_rad,
            cg_up_g,
            bow_up_g,
        ];
        let mut done = [None; 4];
        for (k, v) in values.into_iter().enumerate() {
            done[k] = self.trackers[k].push(t_s, v)?;
        }
        self.last_t_s = t_s;
        // The windows depend only on time, so all four close a cycle on the same sample.
        if let [Some(h), Some(p), Some(c), Some(b)] = done {
            for (k, e) in [h, p, c, b].into_iter().enumerate() {
                self.cycles[k].push(e);
            }
            if let Some(d) = self.detector.as_mut() {
                d.push([
                    h.double_amplitude(),
                    p.double_amplitude(),
                    c.max.value,
                    b.max.value,
                ])?;
            }
        }
        Ok(self.is_steady())
    }

    /// Whether the steady criterion has been met.
    pub fn is_steady(&self) -> bool {
        self.detector.as_ref().is_some_and(|d| d.is_steady())
    }

    /// Whole cycles completed so far.
    pub fn cycles_completed(&self) -> usize {
        self.cycles[0].len()
    }

    /// The response over the steady window, or over the second half of the completed cycles
    /// when the run did not become steady. `signals` supplies the histories for the phases.
    ///
    /// Errors: [`ResponseError::TooFewCycles`] if fewer than [`MIN_RESPONSE_CYCLES`] cycles
    /// are available; [`ResponseError::Analysis`] if `signals` do not cover the window.
    pub fn response(&self, signals: &Signals) -> Result<Response, ResponseError> {
        let n = self.cycles_completed();
        let window = self.detector.as_ref().and_then(|d| d.window());
        let (first, last, stop, period) = match window {
            Some(w) => (
                w.first_cycle,
                w.last_cycle,
                StopReason::Steady,
                w.period_cycles,
            ),
            None if n >= MIN_RESPONSE_CYCLES => (
                n / 2,
                n - 1,
                if self.detector.is_some() {
                    StopReason::MaxDuration
                } else {
                    StopReason::Disabled
                },
                1,
            ),
            None => {
                return Err(ResponseError::TooFewCycles {
                    cycles: n,
                    needed: MIN_RESPONSE_CYCLES,
                });
            }
        };
        let cycles = last - first + 1;
        let pick = |k: usize| &self.cycles[k][first..=last];
        let motion = |k: usize| -> Result<MotionStatistics, AnalysisError> {
            let c = pick(k);
            Ok(ExtremaStatistics::from_values(
                c.iter().map(|e| e.max.value),
                c.iter().map(|e| e.min.value),
            )?
            .into())
        };
        let peaks = |k: usize| -> Result<AccelStatistics, AnalysisError> {
            let v: Vec<f64> = pick(k).iter().map(|e| e.max.value).collect();
            Ok(PeakStatistics::from_peaks(&v)?.into())
        };
        let heave = motion(0)?;
        let pitch = motion(1)?;
        let cg = peaks(2)?;
        let bow = peaks(3)?;
        let t_start = self.cycles[0][first].t_start_s;
        let t_end = self.cycles[0][last].t_end_s;
        // Per whole n-cycle: highest maximum less lowest minimum, averaged (a window that is
        // not a whole number of n-cycles, n = 1, uses every cycle).
        let n_cycle = |k: usize| -> f64 {
            let groups = pick(k).chunks_exact(period);
            let count = groups.len().max(1) as f64;
            groups
                .map(|g| {
                    let hi = g
                        .iter()
                        .map(|e| e.max.value)
                        .fold(f64::NEG_INFINITY, f64::max);
                    let lo = g.iter().map(|e| e.min.value).fold(f64::INFINITY, f64::min);
                    hi - lo
                })
                .sum::<f64>()
                / count
        };
        let flight = (signals.wetted_keel_m.len() == signals.t_s.len()).then(|| {
            flight_statistics(
                &signals.t_s,
                &signals.wetted_keel_m,
                &signals.cg_accel_g,
                &signals.bow_accel_g,
                t_start,
                t_end,
            )
        });
        let omega = TAU / self.period_s;
        let wave = Series::new(&signals.t_s, &signals.wave_at_cg_m)?;
        let lead = |x: &[f64]| -> Result<f64, AnalysisError> {
            let s = Series::new(&signals.t_s, x)?;
            Ok(phase_lead(&s, &wave, omega, t_start, cycles)?.to_degrees())
        };
        Ok(Response {
            heave_rao: heave.double_amplitude,
            pitch_rao: pitch.double_amplitude,
            cg_accel_g: cg.mean_g,
            bow_accel_g: bow.mean_g,
            cg_accel_highest_g: cg.highest_g,
            bow_accel_highest_g: bow.highest_g,
            heave_phase_deg: lead(&signals.heave_up_m)?,
            pitch_phase_deg: lead(&signals.pitch_rad)?,
            encounter_frequency_rad_s: omega,
            encounter_period_s: self.period_s,
            window_start_s: t_start,
            window_end_s: t_end,
            cycles,
            heave,
            pitch,
            cg_accel: cg,
            bow_accel: bow,
            steady: SteadyReport {
                stop,
                converged: stop == StopReason::Steady,
                consecutive_cycles: self.criterion.consecutive_cycles,
                tolerance: self.criterion.rel_tol,
                cycles_run: n,
                first_cycle: first,
                last_cycle: last,
                period_cycles: period,
                max_period_cycles: self.criterion.max_period_cycles,
                last_relative_change: self
                    .detector
                    .as_ref()
                    .and_then(|d| d.last_relative_change()),
                stop_time_s: self.last_t_s,
            },
            heave_n_cycle_double_amplitude: n_cycle(0),
            pitch_n_cycle_double_amplitude: n_cycle(1),
            flight,
        })
    }
}

/// Why no response could be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResponseError {
    #[error(
        "only {cycles} whole encounter cycles after the ramp; need at least {needed}: raise numerics.duration_s"
    )]
    TooFewCycles { cycles: usize, needed: usize },
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// The response of whole recorded signals: every sample pushed through a [`ResponseTracker`]
/// that stops at the first steady window (the batch form of what a run does as it marches).
///
/// Errors: as [`ResponseTracker::new`], [`ResponseTracker::push`] and
/// [`ResponseTracker::response`].
pub fn analyse(
    signals: &Signals,
    t0_s: f64,
    period_s: f64,
    norm: Normalisation,
    steady: Option<SteadyCriterion>,
) -> Result<Response, ResponseError> {
    let s = signals;
    for len in [
        s.heave_up_m.len(),
        s.pitch_rad.len(),
        s.cg_accel_g.len(),
        s.bow_accel_g.len(),
        s.wave_at_cg_m.len(),
    ] {
        if len != s.t_s.len() {
            return Err(AnalysisError::LengthMismatch {
                t_len: s.t_s.len(),
                x_len: len,
            }
            .into());
        }
    }
    let mut tracker = ResponseTracker::new(t0_s, period_s, norm, steady, 0)?;
    for i in 0..s.t_s.len() {
        if tracker.push(
            s.t_s[i],
            s.heave_up_m[i],
            s.pitch_rad[i],
            s.cg_accel_g[i],
            s.bow_accel_g[i],
        )? {
            break;
        }
    }
    tracker.response(signals)
}
