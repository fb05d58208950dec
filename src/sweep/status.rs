//! The status of one point of a sweep, and the error a sweep command returns, after writing
//! every point that succeeded, when some failed (issue 12, item 3).
//!
//! - `ok`: the point ran and its result is what the command reports.
//! - `unsteady`: the point ran to its maximum duration without reaching a periodic state; its
//!   statistics are of an unsteady record (reported, flagged, counted, not a failure).
//! - `failed`: the point has no result (the row's reason says why: a divergence with its time
//!   and state, the physical envelope, no equilibrium).
//!
//! Exit codes of the binary (`src/main.rs`): 0 success, 1 a run that failed, 2 bad input,
//! [`EXIT_POINTS_FAILED`] a sweep (`rao`, `calm`, `validate`, `converge`, `sections`) in which
//! some points failed but every other point was written, 130 interrupted.

use serde::{Deserialize, Serialize};

/// Exit code of a sweep command some of whose points failed (the rest were written).
pub const EXIT_POINTS_FAILED: u8 = 3;

/// Status of one sweep point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    #[default]
    Ok,
    Unsteady,
    Failed,
}

impl PointStatus {
    /// The word in the tables: `ok`, `unsteady`, `failed`.
    pub fn as_str(self) -> &'static str {
        match self {
            PointStatus::Ok => "ok",
            PointStatus::Unsteady => "unsteady",
            PointStatus::Failed => "failed",
        }
    }
}

impl std::fmt::Display for PointStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Some points of a sweep failed; every other point was written.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "{failed} of {total} {what} failed (rows with status \"failed\" give the reason); every other point was written to {written}"
)]
pub struct PointsFailed {
    pub failed: usize,
    pub total: usize,
    /// What the points are ("wave runs", "calm speeds", …).
    pub what: String,
    /// Where the results were written.
    pub written: String,
}

/// `Err(PointsFailed)` when `failed > 0`.
pub fn check_points(
    failed: usize,
    total: usize,
    what: &str,
    written: impl std::fmt::Display,
) -> Result<(), PointsFailed> {
    if failed == 0 {
        Ok(())
    } else {
        Err(PointsFailed {
            failed,
            total,
            what: what.to_owned(),
            written: written.to_string(),
        })
    }
}
