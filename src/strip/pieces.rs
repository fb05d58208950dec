//! A quadrature that follows the water line: per instant it finds along the keel where the keel
//! enters the water (h = 0) and where the chine wets (h = h_c), splits the hull's length at those
//! points and integrates each smooth piece by Gauss–Legendre.
//!
//! Why: with uniform strips the sectional integrand jumps where a chine wets (∂m_a/∂x' and ṁ_a
//! fall to zero there, MODEL.md "One section") and has a kink at keel entry, so the midpoint rule
//! is first order and the total force jumps each time one station's chine wets (MODEL.md,
//! "Uniform strips and their artefact"). Between those points every integrand is a smooth
//! function of x' (polynomials in h and V, the wave's sines and Garme's tanh), so Gauss–Legendre
//! converges spectrally on each piece, and because the pieces' ends move smoothly with the
//! state, the integrals are smooth in the state too: fixed-step schemes keep their order and an
//! adaptive step controller sees no jumps.
//!
//! Locating the points: h(x') is sampled at `scan_intervals + 1` equally spaced stations; every
//! sign change of h or of h − h_c between neighbours is refined by the bracketed root finder of
//! [`crate::roots`] (Illinois regula falsi with bisection fallback). In calm water h is linear
//! in x' (straight keel, level surface), so one interval finds both points exactly; in waves the
//! scan resolves [`SCAN_PER_WAVELENGTH`] intervals per wavelength, so a wet or dry patch shorter
//! than that may be missed (its contribution is then integrated as part of its neighbour, as
//! uniform strips would). Zarnick's exit rule (ṁ_a V dropped where ḣ < 0) adds a jump at ḣ = 0
//! that this rule does not locate; with it on, expect the uniform-strip rate near that point.

use super::gauss_legendre;
use super::transom::TransomCorrection;
use crate::roots::{Bracket, find_root};

/// Most scan intervals along the hull.
pub const MAX_SCAN_INTERVALS: usize = 64;
/// Scan intervals per wavelength in waves: a phase step of 22.5°, so a crossing pair is missed
/// only where the surface grazes the level by less than about 2 % of the wave amplitude.
pub const SCAN_PER_WAVELENGTH: f64 = 16.0;
/// Most fixed break points inside the hull: one per station of an offsets table.
pub const MAX_FIXED_BREAKS: usize = crate::hull::MAX_ROWS;
/// Most break points per instant: both ends, the fixed ones, and two crossings per scan
/// interval (each fixed break adds at most one scan interval).
const MAX_BREAKS: usize = 2 + MAX_FIXED_BREAKS + 2 * (MAX_SCAN_INTERVALS + MAX_FIXED_BREAKS + 1);
/// Root tolerance as a fraction of the hull length: far below any force tolerance (the force
/// error of a misplaced point is the integrand's jump times the error).
const ROOT_TOL_FRACTION: f64 = 1e-12;
/// Iteration cap of each root find (Illinois converges superlinearly; bisection would need
/// about 45 halvings for the tolerance above).
const ROOT_MAX_ITER: usize = 100;

/// The piecewise Gauss–Legendre rule over the keel from the transom to the bow.
#[derive(Clone, Debug, PartialEq)]
pub struct GaussPieces {
    unit_nodes: Vec<f64>,
    unit_weights: Vec<f64>,
    transom_x_m: f64,
    bow_x_m: f64,
    chine_height_m: f64,
    transom: TransomCorrection,
    scan_intervals: usize,
    /// Stations inside the hull where the lines' slopes may jump (offsets' stations, the start
    /// of Fridsma's bow), aft to forward; every instant's pieces break there too.
    fixed_breaks_m: Vec<f64>,
}

impl GaussPieces {
    /// `nodes_per_piece` Gauss–Legendre nodes (1..=64, clamped) on each smooth piece between the
    /// transom `transom_x_m` and the bow `bow_x_m`, for a section of chine height
    /// `chine_height_m`, with C_tr from `transom` and `scan_intervals` (1..=64, clamped) scan
    /// intervals for the crossings.
    pub fn new(
        nodes_per_piece: usize,
        transom_x_m: f64,
        bow_x_m: f64,
        chine_height_m: f64,
        transom: TransomCorrection,
        scan_intervals: usize,
    ) -> Self {
        let (unit_nodes, unit_weights) = gauss_legendre::rule(nodes_per_piece);
        Self {
            unit_nodes,
            unit_weights,
            transom_x_m,
            bow_x_m,
            chine_height_m,
            transom,
            scan_intervals: scan_intervals.clamp(1, MAX_SCAN_INTERVALS),
            fixed_breaks_m: Vec::new(),
        }
    }

    /// The same rule breaking also at `stations_m` (body x', kept only strictly inside the
    /// hull, sorted; at most [`MAX_FIXED_BREAKS`]): where a warped hull's lines change their
    /// slope, so that each piece's integrand stays smooth.
    pub fn with_fixed_breaks(mut self, stations_m: &[f64]) -> Self {
        let mut b: Vec<f64> = stations_m
            .iter()
            .copied()
            .filter(|&x| x > self.transom_x_m && x < self.bow_x_m)
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup();
        b.truncate(MAX_FIXED_BREAKS);
        self.fixed_breaks_m = b;
        self
    }

    /// Scan intervals for a hull of keel length `length_m` in a wave of length `wavelength_m`
    /// (`None`: calm, where one interval finds both points exactly).
    pub fn scan_intervals_for(length_m: f64, wavelength_m: Option<f64>) -> usize {
        match wavelength_m {
            None => 1,
            Some(l) if l > 0.0 && l.is_finite() => {
                ((SCAN_PER_WAVELENGTH * length_m / l).ceil() as usize).clamp(2, MAX_SCAN_INTERVALS)
            }
            Some(_) => MAX_SCAN_INTERVALS,
        }
    }

    /// The same rule with another scan resolution.
    pub fn with_scan_intervals(&self, scan_intervals: usize) -> Self {
        Self {
            scan_intervals: scan_intervals.clamp(1, MAX_SCAN_INTERVALS),
            ..self.clone()
        }
    }

    /// Gauss–Legendre nodes per smooth piece.
    pub fn nodes_per_piece(&self) -> usize {
        self.unit_nodes.len()
    }

    /// Scan intervals along the hull.
    pub fn scan_intervals(&self) -> usize {
        self.scan_intervals
    }

    /// Visit every node of every wetted piece with its weight (m) and C_tr. No allocation: the
    /// break points live in a fixed array on the stack.
    #[inline]
    pub fn for_each_node(&self, immersion_at: impl Fn(f64) -> f64, f: impl FnMut(f64, f64, f64)) {
        let hc = self.chine_height_m;
        self.for_each_node_levels(|x| (immersion_at(x), hc), f);
    }

    /// [`Self::for_each_node`] for a hull whose chine height varies: `levels_at(x')` gives the
    /// immersion h and the local chine height h_c there.
    #[inline]
    pub fn for_each_node_levels(
        &self,
        levels_at: impl Fn(f64) -> (f64, f64),
        mut f: impl FnMut(f64, f64, f64),
    ) {
        let mut breaks = [0.0f64; MAX_BREAKS];
        let nb = self.break_points(&levels_at, &mut breaks);
        for pair in breaks[..nb].windows(2) {
            let (a, b) = (pair[0], pair[1]);
            if b <= a {
                continue;
            }
            let mid = 0.5 * (a + b);
            // One probe per piece decides whether it is wet; crossings lie only at its ends.
            if levels_at(mid).0 <= 0.0 {
                continue;
            }
            let half = 0.5 * (b - a);
            for (&u, &w) in self.unit_nodes.iter().zip(&self.unit_weights) {
                let x = mid + half * u;
                f(x, half * w, self.transom.at(x));
            }
        }
    }

    /// Fill `breaks` with the transom, every fixed break, every crossing of h = 0 and h = h_c
    /// in order, and the bow; returns how many. Each stretch between fixed breaks is scanned
    /// with its share of the scan intervals (at least one).
    fn break_points(
        &self,
        levels_at: &impl Fn(f64) -> (f64, f64),
        breaks: &mut [f64; MAX_BREAKS],
    ) -> usize {
        let (x_tr, x_bow) = (self.transom_x_m, self.bow_x_m);
        let length = x_bow - x_tr;
        let tol = ROOT_TOL_FRACTION * length.abs();
        let mut nb = 0;
        breaks[nb] = x_tr;
        nb += 1;
        let (mut x0, (mut h0, mut c0)) = (x_tr, levels_at(x_tr));
        let ends = self.fixed_breaks_m.iter().copied().chain([x_bow]);
        let mut start = x_tr;
        for end in ends {
            let n = if self.fixed_breaks_m.is_empty() {
                self.scan_intervals
            } else {
                ((self.scan_intervals as f64 * (end - start) / length).ceil() as usize).max(1)
            };
            let dx = (end - start) / n as f64;
            for i in 1..=n {
                let x1 = if i == n { end } else { start + i as f64 * dx };
                let (h1, c1) = levels_at(x1);
                let first = nb;
                for level in 0..2 {
                    let (fa, fb) = if level == 0 {
                        (h0, h1)
                    } else {
                        (h0 - c0, h1 - c1)
                    };
                    if (fa > 0.0) != (fb > 0.0) {
                        let g = |x: f64| {
                            let (h, c) = levels_at(x);
                            if level == 0 { h } else { h - c }
                        };
                        let root = find_root(
                            g,
                            Bracket {
                                a: x0,
                                fa,
                                b: x1,
                                fb,
                            },
                            tol,
                            ROOT_MAX_ITER,
                        )
                        .unwrap_or(0.5 * (x0 + x1));
                        breaks[nb] = root;
                        nb += 1;
                    }
                }
                if nb - first == 2 && breaks[first] > breaks[first + 1] {
                    breaks.swap(first, first + 1);
                }
                if i == n && end < x_bow {
                    breaks[nb] = end;
                    nb += 1;
                }
                (x0, h0, c0) = (x1, h1, c1);
            }
            start = end;
        }
        breaks[nb] = x_bow;
        nb + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round-off of sums of a few dozen terms of order 1 m.
    const ROUND_OFF_M: f64 = 1e-12;

    fn no_transom() -> TransomCorrection {
        TransomCorrection::new(false, -0.5, 0.2, 5.0, 9.81)
    }

    /// Σ w g(x) over the nodes the rule visits.
    fn integral(q: &GaussPieces, h: impl Fn(f64) -> f64, g: impl Fn(f64) -> f64) -> f64 {
        let mut s = 0.0;
        q.for_each_node(h, |x, w, _| s += w * g(x));
        s
    }

    #[test]
    fn linear_immersion_is_split_exactly_at_keel_entry_and_chine() {
        // h = 0.05 − 0.1 x' on [−0.5, 0.7]: keel enters at x' = 0.5; with h_c = 0.02 the chine
        // wets aft of x' = 0.3. Integrand g = h² on the dry-chine piece and h_c² + (h − h_c)
        // on the wet one: piecewise polynomials of degree 2 and 1, integrated exactly by 2 nodes
        // once the pieces are split at the crossings.
        let hc = 0.02;
        let q = GaussPieces::new(2, -0.5, 0.7, hc, no_transom(), 1);
        let h = |x: f64| 0.05 - 0.1 * x;
        let g = |x: f64| {
            let v = h(x);
            if v >= hc { hc * hc + (v - hc) } else { v * v }
        };
        // ∫_{0.3}^{0.5} h² dx = [−h³/0.3]: (0.02³ − 0)/0.3; ∫_{−0.5}^{0.3} (h_c² + h − h_c) dx.
        let dry_chine = hc.powi(3) / 0.3;
        let wet = 0.8 * hc * hc + (0.05 * 0.8 - 0.05 * (0.3f64.powi(2) - 0.25)) - 0.8 * hc;
        let got = integral(&q, h, g);
        assert!((got - (dry_chine + wet)).abs() < ROUND_OFF_M, "{got}");
        // The weights add up to the wetted length exactly.
        assert!((integral(&q, h, |_| 1.0) - 1.0).abs() < ROUND_OFF_M);
    }

    #[test]
    fn wavy_immersion_finds_every_crossing() {
        // h = 0.01 + 0.02 cos(2π x'/0.6) on [0, 1.2]: two wavelengths, h > 0 where
        // cos > −1/2, i.e. on 2/3 of each wavelength; the wetted length is 0.8 m. With h_c =
        // 0.025 the chine is wet where cos > 3/4: 2·acos(3/4)/(2π) of each wavelength.
        let q = GaussPieces::new(
            6,
            0.0,
            1.2,
            0.025,
            no_transom(),
            GaussPieces::scan_intervals_for(1.2, Some(0.6)),
        );
        let h = |x: f64| 0.01 + 0.02 * (std::f64::consts::TAU * x / 0.6).cos();
        let wetted = integral(&q, h, |_| 1.0);
        assert!((wetted - 0.8).abs() < ROUND_OFF_M, "{wetted}");
        let chine_wet = integral(&q, h, |x| if h(x) >= 0.025 { 1.0 } else { 0.0 });
        let expected = 2.0 * 0.6 * 2.0 * 0.75f64.acos() / std::f64::consts::TAU;
        assert!(
            (chine_wet - expected).abs() < ROUND_OFF_M,
            "{chine_wet} vs {expected}"
        );
    }

    #[test]
    fn dry_hull_has_no_nodes_and_transom_factor_is_per_node() {
        let q = GaussPieces::new(4, -0.5, 0.7, 0.02, no_transom(), 3);
        let mut count = 0;
        q.for_each_node(|_| -0.01, |_, _, _| count += 1);
        assert_eq!(count, 0);
        let tr = TransomCorrection::new(true, -0.5, 0.2, 5.0, 9.81);
        let q = GaussPieces::new(4, -0.5, 0.7, 0.02, tr, 1);
        q.for_each_node(|_| 0.1, |x, _, c| assert_eq!(c, tr.at(x)));
    }
}
