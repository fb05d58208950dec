//! Quadrature over stations: the one seam through which force integrals are taken along the
//! wetted length, so that a better rule can replace the seed's uniform strips without touching
//! the force code. A rule visits nodes `(x', weight, C_tr)`; the integrand is the caller's.

use super::transom::TransomCorrection;

/// The seed's method: the keel length cut into N equal strips, each represented by its midpoint
/// (a midpoint rule, first order where the integrand jumps, as it does at chine wetting).
#[derive(Clone, Debug, PartialEq)]
pub struct UniformStrips {
    x_m: Vec<f64>,
    c_tr: Vec<f64>,
    width_m: f64,
}

impl UniformStrips {
    /// `sections` strips between the transom `x_tr` and the bow `x_bow`, with C_tr precomputed.
    pub fn new(sections: usize, transom_x_m: f64, bow_x_m: f64, c_tr: &TransomCorrection) -> Self {
        let width_m = (bow_x_m - transom_x_m) / sections as f64;
        let x_m: Vec<f64> = (0..sections)
            .map(|i| transom_x_m + (i as f64 + 0.5) * width_m)
            .collect();
        let c_tr = x_m.iter().map(|&x| c_tr.at(x)).collect();
        Self { x_m, c_tr, width_m }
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
}

impl Quadrature {
    /// Visit every node with its weight (m) and transom factor. `_immersion_at` gives h(x') at
    /// the current instant, for rules that place nodes at keel entry and chine wetting.
    #[inline]
    pub fn for_each_node(
        &self,
        _immersion_at: impl Fn(f64) -> f64,
        mut f: impl FnMut(f64, f64, f64),
    ) {
        match self {
            Quadrature::Uniform(s) => {
                for (&x, &c) in s.x_m.iter().zip(&s.c_tr) {
                    f(x, s.width_m, c);
                }
            }
        }
    }

    /// Number of station evaluations one pass makes (for throughput figures).
    pub fn nodes(&self) -> usize {
        match self {
            Quadrature::Uniform(s) => s.len(),
        }
    }
}
