//! Quadrature over stations: the one seam through which force integrals are taken along the
//! wetted length, so that a better rule can replace the seed's uniform strips without touching
//! the force code. A rule visits nodes `(x', weight, C_tr)`; the integrand is the caller's.

use super::pieces::GaussPieces;
use super::transom::TransomCorrection;
use crate::hull::{HullLines, PrismaticHull, SectionShape};
use serde::{Deserialize, Serialize};

/// A warped hull's sections at the uniform stations, as arrays over the stations (structure of
/// arrays, for the vectorised kernel): what [`HullLines::section`] gives there, computed once
/// per run because it depends on x' only.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct StationLines {
    /// Keel height above the baseline z_k and its slope dz_k/dx'.
    pub keel_height_m: Vec<f64>,
    pub keel_slope: Vec<f64>,
    /// Chine half-beam y_c, its slope, and chine rise h_c = z_c − z_k.
    pub half_beam_m: Vec<f64>,
    pub half_beam_slope: Vec<f64>,
    pub chine_height_m: Vec<f64>,
    /// cotβ and d(cotβ)/dx'.
    pub cot_deadrise: Vec<f64>,
    pub cot_deadrise_slope_1_m: Vec<f64>,
    /// β, dβ/dx', cosβ and 1/cosβ.
    pub deadrise_rad: Vec<f64>,
    pub deadrise_slope_rad_m: Vec<f64>,
    pub cos_deadrise: Vec<f64>,
    pub sec_deadrise: Vec<f64>,
}

impl StationLines {
    fn new(stations_m: &[f64], hull: &PrismaticHull, lines: &HullLines) -> Self {
        let mut g = StationLines::default();
        for &x in stations_m {
            let s = lines.section(hull, x);
            g.keel_height_m.push(s.keel_height_m);
            g.keel_slope.push(s.keel_slope);
            g.half_beam_m.push(s.half_beam_m);
            g.half_beam_slope.push(s.half_beam_slope);
            g.chine_height_m.push(s.chine_height_m);
            g.cot_deadrise.push(s.cot_deadrise);
            g.cot_deadrise_slope_1_m.push(s.cot_deadrise_slope_1_m);
            g.deadrise_rad.push(s.deadrise_rad);
            g.deadrise_slope_rad_m.push(s.deadrise_slope_rad_m);
            g.cos_deadrise.push(s.deadrise_rad.cos());
            g.sec_deadrise.push(1.0 / s.deadrise_rad.cos());
        }
        g
    }
}

/// A prism's section with its cosβ (see [`UniformStrips::prism_section`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct PrismSection {
    pub shape: SectionShape,
    pub cos_deadrise: f64,
}

impl PrismSection {
    fn of(hull: &PrismaticHull) -> Self {
        Self {
            shape: hull.section_at(0.0),
            cos_deadrise: hull.deadrise_rad.cos(),
        }
    }

    /// Formed from a hull of `hull`'s beam and deadrise (bit for bit: the section's half-beam
    /// is `B/2`, exact).
    fn is_of(&self, hull: &PrismaticHull) -> bool {
        self.shape.half_beam_m.to_bits() == (0.5 * hull.beam_m).to_bits()
            && self.shape.deadrise_rad.to_bits() == hull.deadrise_rad.to_bits()
    }
}

/// The seed's method: the keel length cut into N equal strips, each represented by its midpoint
/// (a midpoint rule, first order where the integrand jumps, as it does at chine wetting).
#[derive(Clone, Debug, PartialEq)]
pub struct UniformStrips {
    x_m: Vec<f64>,
    c_tr: Vec<f64>,
    width_m: f64,
    /// The hull's prism section (a hull with lines: its transom section) and cosβ, formed once
    /// here because the kernel needs them at every evaluation (a `tan` and a `cos`).
    prism: PrismSection,
    /// A warped hull's sections at the stations; `None` on a prism.
    lines: Option<Box<StationLines>>,
}

impl UniformStrips {
    /// Visit every strip's midpoint x' with its width (m) and transom factor.
    #[inline]
    fn for_each_node(&self, mut f: impl FnMut(f64, f64, f64)) {
        for (&x, &c) in self.x_m.iter().zip(&self.c_tr) {
            f(x, self.width_m, c);
        }
    }

    /// `sections` strips between the transom and the bow of `hull`, with C_tr precomputed.
    pub fn new(sections: usize, hull: &PrismaticHull, c_tr: &TransomCorrection) -> Self {
        let (transom_x_m, bow_x_m) = (hull.transom_x_m(), hull.bow_x_m());
        let width_m = (bow_x_m - transom_x_m) / sections as f64;
        let x_m: Vec<f64> = (0..sections)
            .map(|i| transom_x_m + (i as f64 + 0.5) * width_m)
            .collect();
        let c_tr = x_m.iter().map(|&x| c_tr.at(x)).collect();
        Self {
            x_m,
            c_tr,
            width_m,
            prism: PrismSection::of(hull),
            lines: None,
        }
    }

    /// The section of `hull` at every station of a prism, with cosβ: the one formed with
    /// these strips when `hull` has their beam and deadrise (as the model's hull does), else
    /// formed now.
    #[inline]
    pub(super) fn prism_section(&self, hull: &PrismaticHull) -> PrismSection {
        if self.prism.is_of(hull) {
            self.prism
        } else {
            PrismSection::of(hull)
        }
    }

    /// The same stations on a hull with `lines` (their sections tabulated unless a prism).
    pub fn with_lines(mut self, hull: &PrismaticHull, lines: &HullLines) -> Self {
        self.lines = if lines.is_prism() {
            None
        } else {
            Some(Box::new(StationLines::new(&self.x_m, hull, lines)))
        };
        self
    }

    /// The warped hull's sections at the stations (`None` on a prism).
    pub fn station_lines(&self) -> Option<&StationLines> {
        self.lines.as_deref()
    }

    /// Number of strips.
    pub fn len(&self) -> usize {
        self.x_m.len()
    }

    /// True when there are no strips.
    pub fn is_empty(&self) -> bool {
        self.x_m.is_empty()
    }

    /// Strip width (m).
    pub fn width_m(&self) -> f64 {
        self.width_m
    }

    /// Station positions x' (m).
    pub fn stations_m(&self) -> &[f64] {
        &self.x_m
    }

    /// Garme's transom factor C_tr at each station, as precomputed for the run.
    pub fn transom_factors(&self) -> &[f64] {
        &self.c_tr
    }
}

/// A quadrature rule over the hull's length.
#[derive(Clone, Debug, PartialEq)]
pub enum Quadrature {
    /// The seed's uniform strips.
    Uniform(UniformStrips),
    /// Keel entry and chine wetting located per instant, Gauss–Legendre on each smooth piece.
    Gauss(GaussPieces),
}

/// Which quadrature a run uses, with its resolution: what a case file selects
/// (`[numerics] quadrature`, `sections`, `nodes_per_piece`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum QuadratureChoice {
    /// The seed's uniform strips, `sections` stations.
    Uniform { sections: usize },
    /// [`GaussPieces`] with `nodes_per_piece` Gauss–Legendre nodes on each smooth piece.
    Gauss { nodes_per_piece: usize },
}

impl QuadratureChoice {
    /// The resolution parameter: stations for uniform strips, nodes per piece for Gauss.
    pub fn sections_or_nodes_per_piece(&self) -> usize {
        match *self {
            QuadratureChoice::Uniform { sections } => sections,
            QuadratureChoice::Gauss { nodes_per_piece } => nodes_per_piece,
        }
    }

    /// `"uniform"` or `"gauss"`.
    pub fn name(&self) -> &'static str {
        match self {
            QuadratureChoice::Uniform { .. } => "uniform",
            QuadratureChoice::Gauss { .. } => "gauss",
        }
    }
}

impl Quadrature {
    /// The rule `choice` between the transom and the bow of the prism `hull`, C_tr from
    /// `transom`; `scan_intervals` is used by the Gauss rule only (see
    /// [`GaussPieces::scan_intervals_for`]).
    pub fn build(
        choice: QuadratureChoice,
        hull: &PrismaticHull,
        transom: &TransomCorrection,
        scan_intervals: usize,
    ) -> Self {
        match choice {
            QuadratureChoice::Uniform { sections } => {
                Quadrature::Uniform(UniformStrips::new(sections, hull, transom))
            }
            QuadratureChoice::Gauss { nodes_per_piece } => Quadrature::Gauss(GaussPieces::new(
                nodes_per_piece,
                hull.transom_x_m(),
                hull.bow_x_m(),
                hull.chine_height_m(),
                *transom,
                scan_intervals,
            )),
        }
    }

    /// The rule `choice` over a hull with `lines`: uniform strips carry the stations'
    /// sections, Gauss pieces also break at the lines' own stations (and h_c is found per
    /// station, see [`GaussPieces::for_each_node_levels`]). On a prism, [`Self::build`].
    pub fn build_for(
        choice: QuadratureChoice,
        hull: &PrismaticHull,
        lines: &HullLines,
        transom: &TransomCorrection,
        scan_intervals: usize,
    ) -> Self {
        let q = Self::build(choice, hull, transom, scan_intervals);
        if lines.is_prism() {
            return q;
        }
        match q {
            Quadrature::Uniform(s) => Quadrature::Uniform(s.with_lines(hull, lines)),
            Quadrature::Gauss(g) => {
                Quadrature::Gauss(g.with_fixed_breaks(&lines.break_stations_m(hull)))
            }
        }
    }

    /// The same rule with another scan resolution (a no-op for uniform strips).
    pub fn with_scan_intervals(&self, scan_intervals: usize) -> Self {
        match self {
            Quadrature::Uniform(_) => self.clone(),
            Quadrature::Gauss(g) => Quadrature::Gauss(g.with_scan_intervals(scan_intervals)),
        }
    }

    /// Visit every node with its weight (m) and transom factor. `immersion_at` gives h(x') at
    /// the current instant, for rules that place nodes at keel entry and chine wetting.
    #[inline]
    pub fn for_each_node(&self, immersion_at: impl Fn(f64) -> f64, f: impl FnMut(f64, f64, f64)) {
        match self {
            Quadrature::Uniform(s) => s.for_each_node(f),
            Quadrature::Gauss(g) => g.for_each_node(immersion_at, f),
        }
    }

    /// [`Self::for_each_node`] on a hull whose chine height varies: `levels_at(x')` gives the
    /// immersion h and the local chine height h_c.
    #[inline]
    pub fn for_each_node_levels(
        &self,
        levels_at: impl Fn(f64) -> (f64, f64),
        f: impl FnMut(f64, f64, f64),
    ) {
        match self {
            Quadrature::Uniform(s) => s.for_each_node(f),
            Quadrature::Gauss(g) => g.for_each_node_levels(levels_at, f),
        }
    }

    /// Number of station evaluations one pass makes (for throughput figures); for the Gauss
    /// rule the common case of two wetted pieces (chine wet aft, chine dry forward).
    pub fn nodes(&self) -> usize {
        match self {
            Quadrature::Uniform(s) => s.len(),
            Quadrature::Gauss(g) => 2 * g.nodes_per_piece(),
        }
    }
}
