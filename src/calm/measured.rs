//! Fridsma's (1969) measured calm-water running condition of models A and B, one speed each,
//! from `data/fridsma1969_calm_water_A_B.csv` (compiled in; its `#` header gives the source: a
//! third party's transcription of R-1275, medium-to-low trust, and says the datum of the CG rise
//! is not verified).

use serde::Serialize;

/// The data file, compiled into the binary so the command runs anywhere.
pub const CALM_WATER_CSV: &str = include_str!("../../data/fridsma1969_calm_water_A_B.csv");
/// Where the points come from, for legends and tables.
pub const SOURCE: &str = "Fridsma 1969 (R-1275) measured, third-party transcription";

/// One measured point.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MeasuredPoint {
    /// Fridsma's model letter.
    pub model: char,
    /// Speed V/√L (knots, feet).
    pub v_over_sqrt_l: f64,
    pub deadrise_deg: f64,
    pub trim_deg: f64,
    pub cg_rise_over_beam: f64,
    pub resistance_over_weight: f64,
}

/// Every row of the data file. The file is part of the crate, so a malformed row is a build
/// defect; it is skipped rather than panicking, and the unit test below holds the file to
/// its two rows.
pub fn calm_water_points() -> Vec<MeasuredPoint> {
    CALM_WATER_CSV
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#') && !l.starts_with("model,"))
        .filter_map(parse_row)
        .collect()
}

/// The measured points of Fridsma's model `model` (A or B; none for J and M).
pub fn points_for(model: char) -> Vec<MeasuredPoint> {
    calm_water_points()
        .into_iter()
        .filter(|p| p.model == model)
        .collect()
}

/// The measured point of `model` at speed `v_over_sqrt_l`, if one was measured there (to
/// 0.01 in V/√L, far finer than any sweep step).
pub fn point_at(model: char, v_over_sqrt_l: f64) -> Option<MeasuredPoint> {
    points_for(model)
        .into_iter()
        .find(|p| (p.v_over_sqrt_l - v_over_sqrt_l).abs() < 0.01)
}

/// `model,V_over_sqrtL_kn_ft,beta_deg,L_over_b,C_Delta,trim_deg,cg_rise_over_b,R_over_Delta`.
fn parse_row(line: &str) -> Option<MeasuredPoint> {
    let f: Vec<&str> = line.split(',').map(str::trim).collect();
    if f.len() != 8 {
        return None;
    }
    let num = |i: usize| f[i].parse::<f64>().ok();
    Some(MeasuredPoint {
        model: f[0].chars().next()?,
        v_over_sqrt_l: num(1)?,
        deadrise_deg: num(2)?,
        trim_deg: num(5)?,
        cg_rise_over_beam: num(6)?,
        resistance_over_weight: num(7)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_rows_of_the_data_file_parse() {
        // The file's header quotes its source: trim "measured 4" for A and B, rise 0.05 b (A)
        // and 0.13 b (B), R/Δ 0.158 (A) and 0.206 (B), at V/√L 4 (A) and 6 (B).
        let all = calm_water_points();
        assert_eq!(all.len(), 2);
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
