//! Savitsky's (1964) stated range of validity (MODEL.md: 2°–15° trim, λ_w ≤ 4,
//! 0.6 ≤ C_v ≤ 13, 10°–30° deadrise), plus wetted chines, which his wetted-length relation
//! `L_k − L_c = B tanβ/(π tanτ)` presumes.

use super::SavitskyResult;

/// Trim range of the fits, degrees (MODEL.md).
pub const TRIM_RANGE_DEG: (f64, f64) = (2.0, 15.0);
/// Largest mean wetted length over beam of the fits (MODEL.md).
pub const LAMBDA_W_MAX: f64 = 4.0;
/// Beam Froude number range of the fits (MODEL.md).
pub const BEAM_FROUDE_RANGE: (f64, f64) = (0.6, 13.0);
/// Deadrise range of the fits, degrees (MODEL.md).
pub const DEADRISE_RANGE_DEG: (f64, f64) = (10.0, 30.0);

/// One note per violated condition, each naming the quantity, its value and the range.
pub fn range_notes(r: &SavitskyResult, deadrise_rad: f64) -> Vec<String> {
    let mut notes = Vec::new();
    let outside = |v: f64, (lo, hi): (f64, f64)| v < lo || v > hi;
    let trim_deg = r.trim_rad.to_degrees();
    if outside(trim_deg, TRIM_RANGE_DEG) {
        let (lo, hi) = TRIM_RANGE_DEG;
        notes.push(format!("trim {trim_deg:.2}° outside {lo}°–{hi}°"));
    }
    if r.lambda_w > LAMBDA_W_MAX {
        notes.push(format!(
            "mean wetted length/beam λ_w {:.3} above {LAMBDA_W_MAX}",
            r.lambda_w
        ));
    }
    if outside(r.beam_froude, BEAM_FROUDE_RANGE) {
        let (lo, hi) = BEAM_FROUDE_RANGE;
        notes.push(format!(
            "beam Froude number C_v {:.3} outside {lo}–{hi}",
            r.beam_froude
        ));
    }
    let deadrise_deg = deadrise_rad.to_degrees();
    if outside(deadrise_deg, DEADRISE_RANGE_DEG) {
        let (lo, hi) = DEADRISE_RANGE_DEG;
        notes.push(format!("deadrise {deadrise_deg:.2}° outside {lo}°–{hi}°"));
    }
    if r.chine_wetted_m < 0.0 {
        notes.push(format!(
            "chine wetted length {:.4} m negative: chines dry, Savitsky's wetted-length relation presumes wetted chines",
            r.chine_wetted_m
        ));
    }
    notes
}
