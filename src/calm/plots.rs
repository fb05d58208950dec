//! The calm sweep's plots, as the seed's Figs 13–15: running trim, CG rise over beam and R_T/Δ
//! against V/√L, each with the model, Savitsky (1964) and Fridsma's measured points, and titled
//! with the case and the particulars it used.

use super::CalmRow;
use super::measured::SOURCE;
use crate::io::case::Case;
use crate::io::plot::{Chart, PlotError, write_charts};
use crate::reference::CalmPoint;
use crate::sweep::status::PointStatus;
use std::path::{Path, PathBuf};

/// Image size of each plot, pixels: wide enough for a title naming case and particulars.
pub const PLOT_SIZE_PX: (u32, u32) = (1000, 600);

/// The file stems written, without extension (each gets .svg and .png).
pub const PLOT_STEMS: [&str; 3] = ["trim", "cg_rise", "resistance"];

/// A human label of the particulars set.
pub fn particulars_label(particulars: &str) -> &'static str {
    match particulars {
        "seed-table-1" => "seed's Table 1 particulars",
        "fridsma-r1275" => "Fridsma's R-1275 particulars",
        _ => "case-file particulars",
    }
}

/// The hull's particulars in one line, for the x-axis caption.
pub fn hull_line(case: &Case) -> String {
    let h = &case.hull;
    format!(
        "L {:.3} m, B {:.3} m, β {:.0}°, LCG {:.3} m from transom, VCG {:.3} m, k {:.3} m, M {:.2} kg",
        h.length_m,
        h.beam_m,
        h.deadrise_rad.to_degrees(),
        h.lcg_from_transom_m,
        h.vcg_m,
        h.gyradius_m,
        h.mass_kg
    )
}

/// One plotted quantity: its title, axis label and where each source keeps it.
struct Quantity {
    what: &'static str,
    y_label: &'static str,
    model: fn(&CalmRow) -> Option<f64>,
    savitsky: fn(&CalmRow) -> Option<f64>,
    measured: fn(&CalmPoint) -> f64,
}

const QUANTITIES: [Quantity; 3] = [
    Quantity {
        what: "Running trim",
        y_label: "trim (deg)",
        model: |r| r.trim_deg,
        savitsky: |r| r.savitsky_trim_deg,
        measured: |p| p.trim_deg,
    },
    Quantity {
        what: "CG rise above the hull at rest",
        y_label: "CG rise / B",
        model: |r| r.cg_rise_over_beam,
        savitsky: |r| r.savitsky_cg_rise_over_beam,
        measured: |p| p.cg_rise_over_beam,
    },
    Quantity {
        what: "Resistance",
        y_label: "R_T / Δ",
        model: |r| r.resistance_over_weight,
        savitsky: |r| r.savitsky_resistance_over_weight,
        measured: |p| p.resistance_over_weight,
    },
];

/// One quantity's chart: model line, the model's porpoising speeds and failed speeds marked,
/// Savitsky dashed, measured markers.
fn chart(
    q: &Quantity,
    case: &Case,
    particulars: &str,
    rows: &[CalmRow],
    measured: &[CalmPoint],
) -> Chart {
    let pts = |f: fn(&CalmRow) -> Option<f64>| -> Vec<(f64, f64)> {
        rows.iter()
            .map(|r| (r.speed.v_over_sqrt_l, f(r).unwrap_or(f64::NAN)))
            .collect()
    };
    let porpoising: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.porpoising == Some(true))
        .filter_map(|r| (q.model)(r).map(|y| (r.speed.v_over_sqrt_l, y)))
        .collect();
    let knots = |r: Option<&CalmRow>| {
        r.map_or(f64::NAN, |r| {
            crate::units::knots_from_m_s(r.speed.speed_m_s)
        })
    };
    let mut c = Chart::new(
        format!(
            "{}: {} ({}), {:.1}–{:.1} kn, calm water",
            q.what,
            case.name,
            particulars_label(particulars),
            knots(rows.first()),
            knots(rows.last())
        ),
        format!("V/√L (kn/√ft); {}", hull_line(case)),
        q.y_label,
    )
    .with_size(PLOT_SIZE_PX.0, PLOT_SIZE_PX.1)
    .line_markers("model (steady attitude)", pts(q.model))
    .dashed("Savitsky (1964)", pts(q.savitsky));
    if !porpoising.is_empty() {
        c = c.markers("model: calm run porpoises", porpoising);
    }
    c = mark_failed(
        c,
        "model: failed (at 0)",
        rows.iter().map(|r| (r.speed.v_over_sqrt_l, r.status)),
    );
    if let Some(p) = measured.first() {
        c = c.markers(
            format!("{SOURCE}, model {}", p.model),
            measured
                .iter()
                .map(|p| (p.v_over_sqrt_l, (q.measured)(p)))
                .collect::<Vec<_>>(),
        );
    }
    c
}

/// `chart` with the speeds of `speeds` (V/√L and status) whose status is `failed` marked on
/// the axis (at 0) as series `label`, so that a speed with no model result is shown rather than
/// silently dropped; `chart` unchanged when none failed.
pub fn mark_failed(
    chart: Chart,
    label: &str,
    speeds: impl Iterator<Item = (f64, PointStatus)>,
) -> Chart {
    let failed: Vec<(f64, f64)> = speeds
        .filter(|&(_, status)| status == PointStatus::Failed)
        .map(|(v_over_sqrt_l, _)| (v_over_sqrt_l, 0.0))
        .collect();
    if failed.is_empty() {
        chart
    } else {
        chart.markers(label, failed)
    }
}

/// The three charts (trim, CG rise/B, R_T/Δ) of a sweep of `case`, with `measured` points of
/// one of Fridsma's models (empty for none).
pub fn charts(
    case: &Case,
    particulars: &str,
    rows: &[CalmRow],
    measured: &[CalmPoint],
) -> [Chart; 3] {
    QUANTITIES
        .each_ref()
        .map(|q| chart(q, case, particulars, rows, measured))
}

/// Write the charts as `<dir>/<stem>.svg` and `.png` (atomically, each file); returns the paths.
pub fn write_plots(dir: &Path, charts: &[Chart; 3]) -> Result<Vec<PathBuf>, PlotError> {
    write_charts(dir, charts, &PLOT_STEMS)
}
