//! Axis ranges, tick-label text and legend placement: pure functions of the data, kept apart
//! from drawing so they can be tested directly.

/// Fraction of the data span added on each side of an automatic range, so that extreme points
/// and markers are not drawn on the frame.
pub(super) const AUTO_MARGIN_FRACTION: f64 = 0.05;

/// Half-width given to a degenerate range (all values equal) relative to the value's magnitude.
pub(super) const DEGENERATE_RELATIVE_HALF_WIDTH: f64 = 0.1;

/// Half-width given to a degenerate range at zero (no magnitude to be relative to).
pub(super) const DEGENERATE_ABSOLUTE_HALF_WIDTH: f64 = 1.0;

/// Spans narrower than this fraction of the values' magnitude are treated as degenerate: tick
/// labels could not tell such values apart in f64 anyway.
const RELATIVE_SPAN_FLOOR: f64 = 1e-9;

/// Range shown when there is no data and no range was given.
pub(super) const EMPTY_RANGE: (f64, f64) = (0.0, 1.0);

/// Min and max of the finite values, or `None` when there are none.
pub(super) fn finite_extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// Widen a range whose span is zero (or below f64 resolution of its magnitude) symmetrically
/// about its centre; other ranges are returned unchanged. The result may be non-finite only for
/// inputs near ±f64::MAX, which callers reject.
pub(super) fn widen_degenerate(lo: f64, hi: f64) -> (f64, f64) {
    let magnitude = lo.abs().max(hi.abs());
    if hi - lo > magnitude * RELATIVE_SPAN_FLOOR {
        return (lo, hi);
    }
    let centre = 0.5 * (lo + hi);
    let half = if magnitude > 0.0 {
        magnitude * DEGENERATE_RELATIVE_HALF_WIDTH
    } else {
        DEGENERATE_ABSOLUTE_HALF_WIDTH
    };
    (centre - half, centre + half)
}

/// Automatic range from the data extent: degenerate extents widened, then
/// [`AUTO_MARGIN_FRACTION`] of the span added on each side.
pub(super) fn auto_range(extent: Option<(f64, f64)>) -> (f64, f64) {
    let Some((lo, hi)) = extent else {
        return EMPTY_RANGE;
    };
    let (lo, hi) = widen_degenerate(lo, hi);
    let pad = AUTO_MARGIN_FRACTION * (hi - lo);
    (lo - pad, hi + pad)
}

/// Tick-label text for `value` on an axis showing `lo..hi`: enough decimals to resolve about a
/// thousandth of the span, trailing zeros trimmed; scientific notation for very large or very
/// small magnitudes; never "-0".
pub(super) fn format_tick(value: f64, lo: f64, hi: f64) -> String {
    let span = (hi - lo).abs();
    let magnitude = lo.abs().max(hi.abs());
    if !value.is_finite() || !span.is_finite() || span <= 0.0 {
        return format!("{value}");
    }
    // Snap to a 1e-6 fraction of the span so accumulated tick arithmetic (0.30000000000000004)
    // and signed zeros print cleanly.
    let snapped = if value.abs() < span * 1e-6 {
        0.0
    } else {
        value
    };
    if !(1e-3..1e6).contains(&magnitude) {
        let digits = ((magnitude / span).log10().ceil() + 2.0).clamp(1.0, 10.0) as usize;
        let text = format!("{snapped:.digits$e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        if snapped == 0.0 {
            return "0".to_owned();
        }
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    let decimals = (3.0 - span.log10().floor()).clamp(0.0, 12.0) as usize;
    trim_zeros(&format!("{snapped:.decimals$}"))
}

fn trim_zeros(text: &str) -> String {
    let trimmed = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    };
    if trimmed == "-0" {
        "0".to_owned()
    } else {
        trimmed.to_owned()
    }
}

/// True when `p` lies in the closed box `x` × `y`.
pub(super) fn inside((px, py): (f64, f64), x: (f64, f64), y: (f64, f64)) -> bool {
    (x.0..=x.1).contains(&px) && (y.0..=y.1).contains(&py)
}

/// Clip the segment a→b to the box `x` × `y` (Liang & Barsky 1984, parametric clipping).
/// Returns the visible part; an endpoint inside the box is returned unchanged (bit for bit).
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    // p·t <= q for each boundary: left, right, bottom, top.
    for (p, q) in [
        (-dx, a.0 - x.0),
        (dx, x.1 - a.0),
        (-dy, a.1 - y.0),
        (dy, y.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None; // parallel to and outside this boundary
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 || t0.is_nan() || t1.is_nan() {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    let start = if t0 > 0.0 { at(t0) } else { a };
    let end = if t1 < 1.0 { at(t1) } else { b };
    let finite = |p: (f64, f64)| p.0.is_finite() && p.1.is_finite();
    (finite(start) && finite(end)).then_some((start, end))
}

/// The parts of the polyline `points` (all finite) visible in the box `x` × `y`: plotters maps
/// points outside the shown range onto the frame, so lines are clipped here and a line that
/// leaves and re-enters the box becomes separate runs.
pub(super) fn clip_polyline(
    points: &[(f64, f64)],
    x: (f64, f64),
    y: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    if let [p] = points {
        if inside(*p, x, y) {
            runs.push(vec![*p]);
        }
        return runs;
    }
    for pair in points.windows(2) {
        match clip_segment(pair[0], pair[1], x, y) {
            None => {
                if !run.is_empty() {
                    runs.push(std::mem::take(&mut run));
                }
            }
            Some((start, end)) => {
                if run.last() != Some(&start) {
                    if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                    run.push(start);
                }
                run.push(end);
                if end != pair[1] {
                    runs.push(std::mem::take(&mut run));
                }
            }
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Corners where a legend may sit, in order of preference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

/// Resolution of the occupancy grid used to judge how crowded a corner is.
const OCCUPANCY_GRID: usize = 32;

/// The corner whose region (a `region` = (width, height) fraction of the plotting area, the
/// legend box's size) covers the fewest occupied cells of an occupancy grid of the drawn
/// polylines and points; ties go to the earlier corner in [`Corner`]'s order. Lines count by
/// the cells they pass through, not by how densely they are sampled.
pub(super) fn least_crowded_corner(
    shapes: &[Vec<(f64, f64)>],
    x: (f64, f64),
    y: (f64, f64),
    region: (f64, f64),
) -> Corner {
    const G: usize = OCCUPANCY_GRID;
    let mut occupied = [[false; G]; G];
    let to_unit = |(px, py): (f64, f64)| ((px - x.0) / (x.1 - x.0), (py - y.0) / (y.1 - y.0));
    let mut mark = |(u, v): (f64, f64)| {
        if (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v) {
            let cell = |t: f64| ((t * G as f64) as usize).min(G - 1);
            occupied[cell(u)][cell(v)] = true;
        }
    };
    for shape in shapes {
        if let [p] = shape[..] {
            mark(to_unit(p));
        }
        for pair in shape.windows(2) {
            let (a, b) = (to_unit(pair[0]), to_unit(pair[1]));
            let cells = (b.0 - a.0).abs().max((b.1 - a.1).abs()) * G as f64;
            // two samples per cell crossed; bounded because clipped lines stay in the box
            let steps = (2.0 * cells).ceil().clamp(1.0, 4.0 * G as f64) as usize;
            for k in 0..=steps {
                let t = k as f64 / steps as f64;
                mark((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
            }
        }
    }
    let corners = [
        Corner::UpperRight,
        Corner::UpperLeft,
        Corner::LowerRight,
        Corner::LowerLeft,
    ];
    let crowding = |corner: Corner| {
        let mut count = 0;
        for (i, column) in occupied.iter().enumerate() {
            for (j, &hit) in column.iter().enumerate() {
                let (u, v) = ((i as f64 + 0.5) / G as f64, (j as f64 + 0.5) / G as f64);
                let right = matches!(corner, Corner::UpperRight | Corner::LowerRight);
                let upper = matches!(corner, Corner::UpperRight | Corner::UpperLeft);
                let in_x = if right {
                    u >= 1.0 - region.0
                } else {
                    u <= region.0
                };
                let in_y = if upper {
                    v >= 1.0 - region.1
                } else {
                    v <= region.1
                };
                count += (hit && in_x && in_y) as usize;
            }
        }
        count
    };
    corners
        .into_iter()
        .min_by_key(|&c| crowding(c))
        .unwrap_or(Corner::UpperRight)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative tolerance for range arithmetic on O(1) values.
    const RANGE_TOL: f64 = 1e-12;

    #[test]
    fn extent_ignores_non_finite() {
        let v = [f64::NAN, 3.0, f64::INFINITY, -1.0, f64::NEG_INFINITY];
        assert_eq!(finite_extent(v.into_iter()), Some((-1.0, 3.0)));
        assert_eq!(finite_extent([f64::NAN].into_iter()), None);
    }

    #[test]
    fn auto_range_adds_margin_on_both_sides() {
        let (lo, hi) = auto_range(Some((2.0, 12.0)));
        assert!((lo - (2.0 - AUTO_MARGIN_FRACTION * 10.0)).abs() < RANGE_TOL);
        assert!((hi - (12.0 + AUTO_MARGIN_FRACTION * 10.0)).abs() < RANGE_TOL);
        assert_eq!(auto_range(None), EMPTY_RANGE);
    }

    #[test]
    fn degenerate_ranges_are_widened_about_the_value() {
        let (lo, hi) = widen_degenerate(2.0, 2.0);
        let half = 2.0 * DEGENERATE_RELATIVE_HALF_WIDTH;
        assert!((lo - (2.0 - half)).abs() < RANGE_TOL && (hi - (2.0 + half)).abs() < RANGE_TOL);
        let (lo, hi) = widen_degenerate(0.0, 0.0);
        assert_eq!(
            (lo, hi),
            (
                -DEGENERATE_ABSOLUTE_HALF_WIDTH,
                DEGENERATE_ABSOLUTE_HALF_WIDTH
            )
        );
        // a span at f64 resolution of the value is degenerate too
        let (lo, hi) = widen_degenerate(1.0, 1.0 + f64::EPSILON);
        assert!(hi - lo > 0.1);
        // a genuine range is untouched
        assert_eq!(widen_degenerate(-1.0, 1.0), (-1.0, 1.0));
    }

    #[test]
    fn tick_labels_are_short_and_clean() {
        assert_eq!(format_tick(0.1 + 0.2, 0.0, 1.0), "0.3");
        assert_eq!(format_tick(-1e-17, -1.0, 1.0), "0");
        assert_eq!(format_tick(250.0, 0.0, 1000.0), "250");
        assert_eq!(format_tick(0.25, 0.0, 1.0), "0.25");
        assert_eq!(format_tick(1.5e7, 0.0, 2e7), "1.5e7");
        assert_eq!(format_tick(2.5e-5, 0.0, 1e-4), "2.5e-5");
        assert_eq!(format_tick(0.0, 0.0, 1e-4), "0");
    }

    const UNIT: (f64, f64) = (0.0, 1.0);

    #[test]
    fn polyline_inside_the_box_is_unchanged() {
        let pts = [(0.0, 0.0), (0.5, 0.25), (1.0, 1.0)];
        assert_eq!(clip_polyline(&pts, UNIT, UNIT), vec![pts.to_vec()]);
        assert_eq!(
            clip_polyline(&[(0.5, 0.5)], UNIT, UNIT),
            vec![vec![(0.5, 0.5)]]
        );
        assert!(clip_polyline(&[(2.0, 0.5)], UNIT, UNIT).is_empty());
    }

    #[test]
    fn crossing_segments_are_cut_at_the_boundary() {
        // y = x from (-1,-1) to (2,2) crosses the unit box exactly at (0,0) and (1,1).
        let runs = clip_polyline(&[(-1.0, -1.0), (2.0, 2.0)], UNIT, UNIT);
        assert_eq!(runs.len(), 1);
        let [a, b] = runs[0][..] else {
            panic!("{runs:?}")
        };
        assert!(a.0.abs() < RANGE_TOL && a.1.abs() < RANGE_TOL);
        assert!((b.0 - 1.0).abs() < RANGE_TOL && (b.1 - 1.0).abs() < RANGE_TOL);
        // wholly outside, including parallel to an edge
        assert!(clip_polyline(&[(-1.0, 2.0), (2.0, 2.0)], UNIT, UNIT).is_empty());
        assert!(clip_polyline(&[(1.5, -1.0), (3.0, 0.5)], UNIT, UNIT).is_empty());
    }

    #[test]
    fn leaving_and_reentering_splits_the_run() {
        // up through the top edge at x = 0.25, back down at x = 0.75
        let pts = [(0.0, 0.5), (0.5, 1.5), (1.0, 0.5)];
        let runs = clip_polyline(&pts, UNIT, UNIT);
        assert_eq!(runs.len(), 2, "{runs:?}");
        assert_eq!(runs[0][0], (0.0, 0.5));
        assert!((runs[0][1].0 - 0.25).abs() < RANGE_TOL && (runs[0][1].1 - 1.0).abs() < RANGE_TOL);
        assert!((runs[1][0].0 - 0.75).abs() < RANGE_TOL && (runs[1][0].1 - 1.0).abs() < RANGE_TOL);
        assert_eq!(runs[1][1], (1.0, 0.5));
    }

    #[test]
    fn legend_avoids_the_crowded_corner() {
        const REGION: (f64, f64) = (0.3, 0.3);
        // markers in the upper right push the legend to the upper left
        let markers: Vec<Vec<(f64, f64)>> =
            (0..5).map(|i| vec![(0.8 + 0.04 * i as f64, 0.9)]).collect();
        assert_eq!(
            least_crowded_corner(&markers, UNIT, UNIT, REGION),
            Corner::UpperLeft
        );
        // one long line across the top outweighs many points in the lower right: lines count
        // by the cells they cross
        let mut shapes = vec![vec![(0.0, 0.9), (1.0, 0.9)]];
        shapes.extend((0..3).map(|i| vec![(0.9, 0.1 + 0.01 * i as f64)]));
        shapes.push(vec![(0.1, 0.1), (0.2, 0.2)]);
        assert_eq!(
            least_crowded_corner(&shapes, UNIT, UNIT, REGION),
            Corner::LowerRight
        );
        // empty plot: first preference
        assert_eq!(
            least_crowded_corner(&[], UNIT, UNIT, REGION),
            Corner::UpperRight
        );
    }
}
