//! The seed's Figs 16–19 layout: heave RAO, pitch RAO, CG and bow acceleration against λ/L,
//! one line per computed series, Fridsma's measured and Zarnick's computed points as markers.

use super::RaoRow;
use crate::io::plot::{Chart, Panel};
use crate::reference::WavePoint;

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
                let mut pts: Vec<(f64, f64)> =
                    c.rows.iter().map(|r| (r.lambda_over_l, model(r))).collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                chart = chart.line_markers(c.label.clone(), pts);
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
