//! Series appearance: the colour palette and marker shapes.

use plotters::prelude::*;

/// Okabe & Ito (2008), "Color Universal Design": a palette distinguishable under the common
/// forms of colour-vision deficiency, reordered for a white background (yellow last).
pub(super) const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
    RGBColor(240, 228, 66),  // yellow
];

/// Number of distinct marker shapes (circle, square, triangle up, diamond, triangle down, plus,
/// cross, star); series `i` uses shape `i % MARKER_SHAPES` and colour `i % PALETTE.len()`.
pub(super) const MARKER_SHAPES: usize = 8;

/// Marker outline as pixel offsets from its centre for a nominal radius `r_px`.
pub(super) fn marker_vertices(shape: usize, r_px: f64) -> Vec<(i32, i32)> {
    let polar = |n: usize, radius: &dyn Fn(usize) -> f64, phase: f64| -> Vec<(i32, i32)> {
        (0..n)
            .map(|k| {
                let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                let r = radius(k) * r_px;
                ((r * a.sin()).round() as i32, (-r * a.cos()).round() as i32)
            })
            .collect()
    };
    // A plus sign of arm half-thickness t, optionally rotated by 45° (a cross).
    let plus = |rotated: bool| -> Vec<(i32, i32)> {
        let (a, t) = (1.2 * r_px, 0.38 * r_px);
        let pts = [
            (t, -a),
            (t, -t),
            (a, -t),
            (a, t),
            (t, t),
            (t, a),
            (-t, a),
            (-t, t),
            (-a, t),
            (-a, -t),
            (-t, -t),
            (-t, -a),
        ];
        let c = std::f64::consts::FRAC_1_SQRT_2;
        pts.iter()
            .map(|&(x, y)| {
                if rotated {
                    (c * (x - y), c * (x + y))
                } else {
                    (x, y)
                }
            })
            .map(|(x, y)| (x.round() as i32, y.round() as i32))
            .collect()
    };
    match shape % MARKER_SHAPES {
        0 => polar(16, &|_| 1.0, 0.0),
        1 => polar(4, &|_| 1.2, std::f64::consts::FRAC_PI_4),
        2 => polar(3, &|_| 1.3, 0.0),
        3 => polar(4, &|k| if k % 2 == 0 { 1.35 } else { 1.0 }, 0.0),
        4 => polar(3, &|_| 1.3, std::f64::consts::PI),
        5 => plus(false),
        6 => plus(true),
        _ => polar(10, &|k| if k % 2 == 0 { 1.4 } else { 0.6 }, 0.0),
    }
}

/// How one series' markers are drawn. A circle is drawn as a true circle (integer polygon
/// vertices would make a small one look like a diamond) and the other shapes as polygons; every
/// marker is the same element type (circle + polygon) with the unused part transparent and
/// empty, so all series can go through one `draw_series` call.
#[derive(Clone, Debug)]
pub(super) struct MarkerSpec {
    pub circle_r_px: i32,
    pub circle_style: ShapeStyle,
    pub polygon: Vec<(i32, i32)>,
    pub polygon_style: ShapeStyle,
}

impl MarkerSpec {
    pub fn new(shape: usize, r_px: f64, colour: RGBColor) -> Self {
        let fill = ShapeStyle::from(colour).filled();
        let none = ShapeStyle::from(TRANSPARENT).filled();
        if shape.is_multiple_of(MARKER_SHAPES) {
            Self {
                circle_r_px: r_px.round() as i32,
                circle_style: fill,
                polygon: Vec::new(),
                polygon_style: none,
            }
        } else {
            Self {
                circle_r_px: 0,
                circle_style: none,
                polygon: marker_vertices(shape, r_px),
                polygon_style: fill,
            }
        }
    }

    /// The same marker moved by `(dx, dy)` pixels.
    pub fn shifted(&self, dx: i32, dy: i32) -> ((i32, i32), Vec<(i32, i32)>) {
        let polygon = self
            .polygon
            .iter()
            .map(|&(x, y)| (x + dx, y + dy))
            .collect();
        ((dx, dy), polygon)
    }
}
