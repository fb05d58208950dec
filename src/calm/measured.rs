//! Fridsma's (1969) measured calm-water running condition of models A and B, one speed each,
//! from `data/fridsma1969_calm_water_A_B.csv` as [`crate::reference::fridsma_calm`] reads it
//! (compiled in; its `#` header gives the source: a third party's transcription of R-1275,
//! medium-to-low trust, and says the datum of the CG rise is not verified).

use crate::reference::{CalmPoint, fridsma_calm};

/// Where the points come from, for legends and tables.
pub const SOURCE: &str = "Fridsma 1969 (R-1275) measured, third-party transcription";

/// The measured points of Fridsma's model `model` (A or B; none for J and M). The file is part
/// of the crate, so a malformed file is a build defect; it gives no points rather than
/// panicking, and `reference`'s tests hold the file to its two rows.
pub fn points_for(model: char) -> Vec<CalmPoint> {
    let letter = model.to_string();
    fridsma_calm()
        .unwrap_or_default()
        .into_iter()
        .filter(|p| p.model == letter)
        .collect()
}

/// The measured point of `model` at speed `v_over_sqrt_l`, if one was measured there (to
/// 0.01 in V/√L, far finer than any sweep step).
pub fn point_at(model: char, v_over_sqrt_l: f64) -> Option<CalmPoint> {
    points_for(model)
        .into_iter()
        .find(|p| (p.v_over_sqrt_l - v_over_sqrt_l).abs() < 0.01)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_model_has_its_one_measured_speed() {
        // The file's header quotes its source: trim "measured 4" for A and B, rise 0.05 b (A)
        // and 0.13 b (B), R/Δ 0.158 (A) and 0.206 (B), at V/√L 4 (A) and 6 (B).
        let a = point_at('A', 4.0).unwrap();
        assert_eq!(
            (a.trim_deg, a.cg_rise_over_beam, a.resistance_over_weight),
            (4.0, 0.05, 0.158)
        );
        let b = point_at('B', 6.0).unwrap();
        assert_eq!(
            (b.trim_deg, b.cg_rise_over_beam, b.resistance_over_weight),
            (4.0, 0.13, 0.206)
        );
        assert_eq!(point_at('A', 6.0), None);
        assert!(points_for('J').is_empty());
    }
}
