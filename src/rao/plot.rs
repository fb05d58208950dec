//! The seed's Figs 16–19 layout: heave RAO, pitch RAO, CG and bow acceleration against λ/L,
//! one line per computed series, Fridsma's measured and Zarnick's computed points as markers.
//! Points flagged `unsteady` are drawn again with a marker of their own, and points that
//! `failed` (no result) are marked on the λ/L axis (at 0), so none silently drops out.

use super::RaoRow;
use crate::io::plot::{Chart, Panel};
use crate::reference::WavePoint;
use crate::sweep::status::PointStatus;

/// One computed curve: legend label and its rows (any order; drawn sorted by λ/L).
pub struct Curve<'a> {
    pub label: String,
    pub rows: Vec<&'a RaoRow>,
}

/// The four quantities, as (chart title, y label, model value, data value).
type Quantity = (
    &'static str,
    &'static str,
    fn(&RaoRow) -> f64,
    fn(&WavePoint) -> Option<f64>,
);

const QUANTITIES: [Quantity; 4] = [
    (
        "Heave RAO",
        "heave double amplitude / H",
        |r| r.heave_rao,
        |p| Some(p.heave_rao),
    ),
    (
        "Pitch RAO",
        "pitch double amplitude / (2πH/λ)",
        |r| r.pitch_rao,
        |p| Some(p.pitch_rao),
    ),
    (
        "CG acceleration",
        "mean upward peak (g)",
        |r| r.cg_accel_g,
        |p| p.cg_accel_g,
    ),
    (
        "Bow acceleration",
        "mean upward peak (g)",
        |r| r.bow_accel_g,
        |p| p.bow_accel_g,
    ),
];

/// A 2×2 panel of the four responses against λ/L.
pub fn rao_panel(
    title: &str,
    curves: &[Curve],
    fridsma: &[&WavePoint],
    zarnick: &[&WavePoint],
) -> Panel {
    let charts = QUANTITIES
        .iter()
        .map(|&(name, y_label, model, data)| {
            let mut chart = Chart::new(name, "λ/L", y_label);
            for c in curves {
                let points = |keep: &dyn Fn(&RaoRow) -> bool, y: &dyn Fn(&RaoRow) -> f64| {
                    let mut pts: Vec<(f64, f64)> = c
                        .rows
                        .iter()
                        .filter(|r| keep(r))
                        .map(|r| (r.lambda_over_l, y(r)))
                        .filter(|p| p.1.is_finite())
                        .collect();
                    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                    pts
                };
                chart = chart.line_markers(
                    c.label.clone(),
                    points(&|r| r.status != PointStatus::Failed, &model),
                );
                let unsteady = points(&|r| r.status == PointStatus::Unsteady, &model);
                if !unsteady.is_empty() {
                    chart = chart.markers(format!("{}: unsteady record", c.label), unsteady);
                }
                let failed = points(&|r| r.status == PointStatus::Failed, &|_| 0.0);
                if !failed.is_empty() {
                    chart = chart.markers(format!("{}: failed (at 0)", c.label), failed);
                }
            }
            for (label, points) in [
                ("Fridsma (1969), measured", fridsma),
                ("Zarnick (1978), computed", zarnick),
            ] {
                let pts: Vec<(f64, f64)> = points
                    .iter()
                    .filter_map(|p| data(p).map(|v| (p.lambda_over_l, v)))
                    .collect();
                if !pts.is_empty() {
                    chart = chart.markers(label, pts);
                }
            }
            chart
        })
        .collect();
    Panel::new(charts, 2).with_title(title)
}
