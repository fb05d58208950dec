//! Errors of the model against the reference data, per quantity: mean absolute and largest
//! absolute error over the λ/L of the data (with where the largest is), and the mean relative
//! error; and the calm-water comparison at Fridsma's test speeds.

use super::{CalmResult, H_OVER_B, WaveStudy};
use crate::rao::RaoRow;
use crate::reference::{ReferenceData, WavePoint};
use serde::Serialize;

/// Two wavelengths are the same data point when they differ by less than this (the data give
/// λ/L to two decimals; the grids use the same literals).
const LAMBDA_MATCH: f64 = 1e-9;

/// Two speeds V/√L are the same when they differ by less than this.
const SPEED_MATCH: f64 = 1e-9;

/// The error of one quantity of one study against one reference.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ErrorStat {
    /// The computed series: a study label, or "Zarnick (1978)" for Zarnick against Fridsma.
    pub study: String,
    /// Fridsma's model letter.
    pub model: &'static str,
    pub quantity: &'static str,
    pub reference: &'static str,
    /// λ/L points compared (data points whose run failed are left out).
    pub points: usize,
    pub mean_abs_error: f64,
    pub max_abs_error: f64,
    pub max_at_lambda_over_l: f64,
    /// Mean of |error| / |reference|, percent.
    pub mean_rel_error_pct: f64,
    /// Mean |reference| over the same points (the fidelity study's normaliser).
    pub mean_abs_reference: f64,
}

/// A quantity: its name, its computed value in a row, its value in a data point.
type WaveQuantity = (
    &'static str,
    fn(&RaoRow) -> f64,
    fn(&WavePoint) -> Option<f64>,
);

const WAVE_QUANTITIES: [WaveQuantity; 4] = [
    ("heave RAO", |r| r.heave_rao, |p| Some(p.heave_rao)),
    ("pitch RAO", |r| r.pitch_rao, |p| Some(p.pitch_rao)),
    ("CG accel (g)", |r| r.cg_accel_g, |p| p.cg_accel_g),
    ("bow accel (g)", |r| r.bow_accel_g, |p| p.bow_accel_g),
];

pub const FRIDSMA: &str = "Fridsma (1969)";
pub const ZARNICK: &str = "Zarnick (1978)";

/// Error statistics of `(λ/L, computed, reference)` triples, `None` if there are none.
fn stat(
    study: &str,
    model: &'static str,
    quantity: &'static str,
    reference: &'static str,
    pairs: &[(f64, f64, f64)],
) -> Option<ErrorStat> {
    let used: Vec<&(f64, f64, f64)> = pairs
        .iter()
        .filter(|(_, c, r)| c.is_finite() && r.is_finite())
        .collect();
    if used.is_empty() {
        return None;
    }
    let n = used.len() as f64;
    let (max_at, max_abs) = used
        .iter()
        .map(|(l, c, r)| (*l, (c - r).abs()))
        .fold((f64::NAN, -1.0), |a, b| if b.1 > a.1 { b } else { a });
    Some(ErrorStat {
        study: study.to_owned(),
        model,
        quantity,
        reference,
        points: used.len(),
        mean_abs_error: used.iter().map(|(_, c, r)| (c - r).abs()).sum::<f64>() / n,
        max_abs_error: max_abs,
        max_at_lambda_over_l: max_at,
        mean_rel_error_pct: 100.0
            * used
                .iter()
                .map(|(_, c, r)| (c - r).abs() / r.abs().max(f64::MIN_POSITIVE))
                .sum::<f64>()
            / n,
        mean_abs_reference: used.iter().map(|(_, _, r)| r.abs()).sum::<f64>() / n,
    })
}

/// The row of `rows` at `lambda_over_l`, if any.
pub fn row_at(rows: &[RaoRow], lambda_over_l: f64) -> Option<&RaoRow> {
    rows.iter()
        .find(|r| (r.lambda_over_l - lambda_over_l).abs() < LAMBDA_MATCH)
}

/// Every study with data against Fridsma (all four quantities) and Zarnick (heave, pitch), then
/// Zarnick against Fridsma for context.
pub fn wave_errors(waves: &[WaveStudy], data: &ReferenceData) -> Vec<ErrorStat> {
    let mut out = Vec::new();
    for w in waves {
        let Some(m) = w.data_model else { continue };
        for (reference, points) in [
            (FRIDSMA, data.fridsma(m, w.h_over_b)),
            (ZARNICK, data.zarnick(m, w.h_over_b)),
        ] {
            for (quantity, model_value, data_value) in WAVE_QUANTITIES {
                let pairs: Vec<(f64, f64, f64)> = points
                    .iter()
                    .filter_map(|p| {
                        let d = data_value(p)?;
                        let c =
                            row_at(&w.sweep.rows, p.lambda_over_l).map_or(f64::NAN, model_value);
                        Some((p.lambda_over_l, c, d))
                    })
                    .collect();
                out.extend(stat(&w.sweep.label, m, quantity, reference, &pairs));
            }
        }
    }
    for m in ["A", "B"] {
        let zarnick = data.zarnick(m, H_OVER_B);
        for (quantity, _, data_value) in WAVE_QUANTITIES {
            let pairs: Vec<(f64, f64, f64)> = data
                .fridsma(m, H_OVER_B)
                .iter()
                .filter_map(|f| {
                    let z = zarnick
                        .iter()
                        .find(|z| (z.lambda_over_l - f.lambda_over_l).abs() < LAMBDA_MATCH)?;
                    Some((f.lambda_over_l, data_value(z)?, data_value(f)?))
                })
                .collect();
            out.extend(stat(ZARNICK, m, quantity, FRIDSMA, &pairs));
        }
    }
    out
}

/// The model and Savitsky against Fridsma's calm running condition at one speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CalmComparison {
    pub study: String,
    pub model: &'static str,
    pub v_over_sqrt_l: f64,
    pub quantity: &'static str,
    pub fridsma: f64,
    pub present: f64,
    pub savitsky: f64,
}

/// Each calm study with Fridsma data at the data's speed: trim, CG rise/B and R/Δ.
pub fn calm_comparisons(calm: &[CalmResult], data: &ReferenceData) -> Vec<CalmComparison> {
    let mut out = Vec::new();
    for c in calm {
        for &m in &c.data_models {
            for p in data.fridsma_calm.iter().filter(|p| p.model == m) {
                let Some(row) = c
                    .rows
                    .iter()
                    .find(|r| (r.v_over_sqrt_l - p.v_over_sqrt_l).abs() < SPEED_MATCH)
                else {
                    continue;
                };
                for (quantity, fridsma, present, savitsky) in [
                    (
                        "trim (deg)",
                        p.trim_deg,
                        row.trim_deg,
                        row.savitsky_trim_deg,
                    ),
                    (
                        "CG rise / B",
                        p.cg_rise_over_beam,
                        row.cg_rise_over_beam,
                        row.savitsky_cg_rise_over_beam,
                    ),
                    (
                        "R_T / Δ",
                        p.resistance_over_weight,
                        row.resistance_over_weight,
                        row.savitsky_resistance_over_weight,
                    ),
                ] {
                    out.push(CalmComparison {
                        study: c.study.label.clone(),
                        model: m,
                        v_over_sqrt_l: p.v_over_sqrt_l,
                        quantity,
                        fridsma,
                        present,
                        savitsky,
                    });
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_known_errors() {
        // Errors −0.1, +0.2, 0 (and a NaN that is skipped): MAE 0.1, max 0.2 at λ/L 2, mean
        // relative (0.1/1 + 0.2/2 + 0)/3 = 6.67 %.
        // Named: sums of three binary-inexact decimals, a few ulps.
        const TOL: f64 = 1e-12;
        let pairs = [
            (1.0, 0.9, 1.0),
            (2.0, 2.2, 2.0),
            (3.0, 0.5, 0.5),
            (4.0, f64::NAN, 1.0),
        ];
        let s = stat("s", "A", "q", FRIDSMA, &pairs).unwrap();
        assert_eq!(s.points, 3);
        assert!((s.mean_abs_error - 0.1).abs() < TOL);
        assert!((s.max_abs_error - 0.2).abs() < TOL);
        assert_eq!(s.max_at_lambda_over_l, 2.0);
        assert!((s.mean_rel_error_pct - 20.0 / 3.0).abs() < 1e-9);
        assert!(stat("s", "A", "q", FRIDSMA, &[(1.0, f64::NAN, 1.0)]).is_none());
    }

    #[test]
    fn zarnick_against_fridsma_uses_the_files_numbers() {
        // From data/: A heave, Zarnick − Fridsma = −0.06, −0.14, −0.10, −0.05, +0.12 → MAE 0.094,
        // largest 0.14 at λ/L 2.
        const TOL: f64 = 1e-12;
        let data = crate::reference::reference_data().unwrap();
        let e = wave_errors(&[], &data);
        let a = e
            .iter()
            .find(|s| s.study == ZARNICK && s.model == "A" && s.quantity == "heave RAO")
            .unwrap();
        assert_eq!(a.points, 5);
        assert!((a.mean_abs_error - 0.094).abs() < TOL);
        assert!((a.max_abs_error - 0.14).abs() < TOL);
        assert_eq!(a.max_at_lambda_over_l, 2.0);
        // Zarnick has no accelerations.
        assert!(
            !e.iter()
                .any(|s| s.study == ZARNICK && s.quantity.contains("accel"))
        );
    }
}
