//! The one error type of the analysis stage. Every variant names the offending input, its value
//! and, where one exists, the allowed range, so that a caller can report it without context.

/// Why an analysis could not be carried out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The time and value slices of a history differ in length.
    #[error("time and value arrays differ in length: t_s has {t_len} samples, x has {x_len}")]
    LengthMismatch {
        /// Length of the time slice.
        t_len: usize,
        /// Length of the value slice.
        x_len: usize,
    },
    /// An input value is NaN or infinite.
    #[error("{field}[{index}] = {value} is not finite")]
    NonFinite {
        /// Name of the input (`"t_s"`, `"x"`, `"metrics"`, `"peaks"` …).
        field: &'static str,
        /// Position of the bad value.
        index: usize,
        /// The value itself.
        value: f64,
    },
    /// Sample times do not increase strictly.
    #[error("t_s must increase strictly: t_s[{index}] = {next} s follows {prev} s")]
    NotIncreasing {
        /// Index of the sample that does not advance time.
        index: usize,
        /// Time of the sample before it, s.
        prev: f64,
        /// Its own time, s.
        next: f64,
    },
    /// The history is too short for the requested operation.
    #[error("{what} needs at least {need} samples, got {got}")]
    TooFewSamples {
        /// The operation.
        what: &'static str,
        /// Samples needed.
        need: usize,
        /// Samples given.
        got: usize,
    },
    /// A scalar parameter lies outside its allowed range.
    #[error("{name} = {value} is outside the allowed range {allowed}")]
    InvalidParameter {
        /// Parameter name as in the function signature.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// A query time lies outside the sampled span (interpolation never extrapolates).
    #[error("time {t_s} s is outside the sampled span [{t_first_s}, {t_last_s}] s")]
    OutsideSpan {
        /// The query time, s.
        t_s: f64,
        /// First sample time, s.
        t_first_s: f64,
        /// Last sample time, s.
        t_last_s: f64,
    },
    /// An analysis window is not contained in a history's sampled span.
    #[error(
        "window [{t_a_s}, {t_b_s}] s is not inside the {which} history's span \
         [{t_first_s}, {t_last_s}] s"
    )]
    WindowOutside {
        /// Which history (`"signal"`, `"reference"`, `"first"`, `"second"`).
        which: &'static str,
        /// Window start, s.
        t_a_s: f64,
        /// Window end, s.
        t_b_s: f64,
        /// First sample time of that history, s.
        t_first_s: f64,
        /// Last sample time of that history, s.
        t_last_s: f64,
    },
    /// Nothing to take statistics of (no maxima, no minima, no peaks, no complete cycle).
    #[error("no {what} to analyse")]
    Empty {
        /// What was missing.
        what: &'static str,
    },
}

/// `Ok(value)` if `value` is finite, else [`AnalysisError::InvalidParameter`].
pub(crate) fn finite_param(name: &'static str, value: f64) -> Result<f64, AnalysisError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AnalysisError::InvalidParameter {
            name,
            value,
            allowed: "a finite number",
        })
    }
}

/// `Ok(value)` if `value` is finite and strictly positive, else
/// [`AnalysisError::InvalidParameter`].
pub(crate) fn positive_param(name: &'static str, value: f64) -> Result<f64, AnalysisError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AnalysisError::InvalidParameter {
            name,
            value,
            allowed: "finite and > 0",
        })
    }
}
