//! Cross-section geometry of a hard-chine section: the one type through which the strip code
//! sees the hull's shape at a station, prismatic or warped.
//!
//! MODEL.md, "One section": chine height `h_c = (B/2) tanβ`; wetted half-beam (no wave rise-up)
//! `b = 0` for h ≤ 0, `b = h cotβ` while the chine is dry, `b = B/2` once `h ≥ h_c`; submerged
//! area normal to the keel `A = h² cotβ` (chine dry), `A = h_c B/2 + B (h − h_c)` (chine wet).
//!
//! MODEL.md, "Hull geometry from an offsets table": a warped hull's section at ξ is the same V
//! with its own chine half-beam `y_c(ξ)`, chine rise `h_c(ξ) = z_c − z_k` and deadrise
//! `tanβ = h_c/y_c`, its keel point `z_k(ξ)` above the baseline, and the slopes of these along
//! x' that the spatial derivative ∂m_a/∂x' needs (planform, profile and ∂C_m/∂x' terms).

/// Where the section stands relative to the water: the seed's three zones (after Martin 1976).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    /// Zone A: keel dry (h ≤ 0).
    DryKeel,
    /// Zone B: keel wet, chine dry (0 < h < h_c).
    DryChine,
    /// Zone C: chine wet (h ≥ h_c).
    WetChine,
}

/// A hard-chine V section: chine half-beam, deadrise and chine rise, with (for a warped hull)
/// its keel height above the baseline and the slopes of its lines along x'. A prism's section
/// has zero keel height and zero slopes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionShape {
    /// Chine half-beam y_c (B/2 on a prism) (m).
    pub half_beam_m: f64,
    /// Local deadrise β (rad).
    pub deadrise_rad: f64,
    /// cot β.
    pub cot_deadrise: f64,
    /// Chine height above the keel, h_c = y_c tanβ = z_c − z_k (m).
    pub chine_height_m: f64,
    /// Keel height above the baseline z_k(ξ) (m): the keel point sits `VCG − z_k` below G.
    pub keel_height_m: f64,
    /// Profile slope dz_k/dx' (keel rocker and bow rise; dimensionless).
    pub keel_slope: f64,
    /// Planform slope dy_c/dx' (dimensionless).
    pub half_beam_slope: f64,
    /// d(cotβ)/dx' (1/m).
    pub cot_deadrise_slope_1_m: f64,
    /// dβ/dx' (rad/m), for ∂C_m/∂x'.
    pub deadrise_slope_rad_m: f64,
}

impl SectionShape {
    /// The section of chine beam `beam_m` and deadrise `deadrise_rad` (0 < β < π/2), a prism's.
    pub fn new(beam_m: f64, deadrise_rad: f64) -> Self {
        let half_beam_m = 0.5 * beam_m;
        // One `tan` for both (the kernel forms this shape at every evaluation).
        let tan_deadrise = deadrise_rad.tan();
        Self {
            half_beam_m,
            deadrise_rad,
            cot_deadrise: 1.0 / tan_deadrise,
            chine_height_m: half_beam_m * tan_deadrise,
            keel_height_m: 0.0,
            keel_slope: 0.0,
            half_beam_slope: 0.0,
            cot_deadrise_slope_1_m: 0.0,
            deadrise_slope_rad_m: 0.0,
        }
    }

    /// The section of a warped hull from its three lines at one station (MODEL.md): keel height
    /// `z_k`, chine half-beam `y_c` and chine rise `h_c = z_c − z_k`, with their slopes along
    /// x'. Local deadrise `β = atan2(h_c, y_c)`, `cotβ = y_c/h_c` (0 where the section has no
    /// rise: such a section's chine is wet as soon as its keel is, so cotβ is never used), and
    /// by the quotient rule `d(cotβ)/dx' = (y_c' h_c − y_c h_c')/h_c²`,
    /// `dβ/dx' = (y_c h_c' − h_c y_c')/(y_c² + h_c²)`.
    pub fn from_lines(
        keel_height_m: f64,
        half_beam_m: f64,
        chine_rise_m: f64,
        keel_slope: f64,
        half_beam_slope: f64,
        chine_rise_slope: f64,
    ) -> Self {
        let (y, h, dy, dh) = (half_beam_m, chine_rise_m, half_beam_slope, chine_rise_slope);
        let (cot, dcot) = if h > 0.0 {
            (y / h, (dy * h - y * dh) / (h * h))
        } else {
            (0.0, 0.0)
        };
        let r2 = y * y + h * h;
        let dbeta = if r2 > 0.0 {
            (y * dh - h * dy) / r2
        } else {
            0.0
        };
        Self {
            half_beam_m: y,
            deadrise_rad: h.atan2(y),
            cot_deadrise: cot,
            chine_height_m: h,
            keel_height_m,
            keel_slope,
            half_beam_slope: dy,
            cot_deadrise_slope_1_m: dcot,
            deadrise_slope_rad_m: dbeta,
        }
    }

    /// Which zone an immersion `h_m` (along the centreline, normal to the keel) falls in.
    pub fn zone(&self, h_m: f64) -> Zone {
        if h_m <= 0.0 {
            Zone::DryKeel
        } else if h_m < self.chine_height_m {
            Zone::DryChine
        } else {
            Zone::WetChine
        }
    }

    /// Wetted half-beam b (m) at immersion h (MODEL.md, no wave rise-up): von Kármán's rule,
    /// [`Self::wetted_width_m`] with k = 1.
    pub fn half_beam_wetted_m(&self, h_m: f64) -> f64 {
        self.wetted_width_m(h_m, 1.0)
    }

    /// The immersion at which the flow reaches the chine under wetting factor k (MODEL.md,
    /// "Wetted width"): `h_c / k` (h_c for von Kármán, `(2/π) h_c` for Wagner).
    #[inline]
    pub fn chine_wetting_immersion_m(&self, wetting_factor: f64) -> f64 {
        self.chine_height_m / wetting_factor
    }

    /// True while the wetted lamina still grows at a fixed station: keel wet and
    /// `h < h_c / k`.
    #[inline]
    pub fn lamina_growing(&self, h_m: f64, wetting_factor: f64) -> bool {
        h_m > 0.0 && h_m < self.chine_wetting_immersion_m(wetting_factor)
    }

    /// Wetted half-width c (m) at immersion h under wetting factor k (MODEL.md, "Wetted width"):
    /// 0 with the keel dry, `c = k h cotβ` until `h = h_c / k`, then the chine half-beam.
    /// k = 1 is von Kármán's `b = h cotβ` (the seed), k = π/2 Wagner's.
    #[inline]
    pub fn wetted_width_m(&self, h_m: f64, wetting_factor: f64) -> f64 {
        if h_m <= 0.0 {
            0.0
        } else if self.lamina_growing(h_m, wetting_factor) {
            wetting_factor * h_m * self.cot_deadrise
        } else {
            self.half_beam_m
        }
    }

    /// `∂c/∂x'` under wetting factor k: `k (cotβ ∂h/∂x' + h ∂(cotβ)/∂x')` while the lamina
    /// grows, `dy_c/dx'` once the flow has reached the chine, 0 where the keel is dry.
    #[inline]
    pub fn wetted_width_slope(&self, h_m: f64, dh_dx: f64, wetting_factor: f64) -> f64 {
        if h_m <= 0.0 {
            0.0
        } else if self.lamina_growing(h_m, wetting_factor) {
            wetting_factor * (dh_dx * self.cot_deadrise + h_m * self.cot_deadrise_slope_1_m)
        } else {
            self.half_beam_slope
        }
    }

    /// Half-width of the lamina whose added mass the section carries (MODEL.md, "Added mass
    /// after chine wetting"): [`Self::wetted_width_m`]; with `continued` the continued wedge's
    /// `k h cotβ` beyond the chine too (the fictitious body continuation).
    #[inline]
    pub fn added_mass_width_m(&self, h_m: f64, wetting_factor: f64, continued: bool) -> f64 {
        if continued && h_m > 0.0 {
            wetting_factor * h_m * self.cot_deadrise
        } else {
            self.wetted_width_m(h_m, wetting_factor)
        }
    }

    /// Whether that lamina grows at a fixed station: [`Self::lamina_growing`]; with `continued`
    /// wherever the keel is wet.
    #[inline]
    pub fn added_mass_growing(&self, h_m: f64, wetting_factor: f64, continued: bool) -> bool {
        if continued {
            h_m > 0.0
        } else {
            self.lamina_growing(h_m, wetting_factor)
        }
    }

    /// `∂c/∂x'` of that lamina: [`Self::wetted_width_slope`]; with `continued`
    /// `k (cotβ ∂h/∂x' + h ∂(cotβ)/∂x')` wherever the keel is wet.
    #[inline]
    pub fn added_mass_width_slope(
        &self,
        h_m: f64,
        dh_dx: f64,
        wetting_factor: f64,
        continued: bool,
    ) -> f64 {
        if continued && h_m > 0.0 {
            wetting_factor * (dh_dx * self.cot_deadrise + h_m * self.cot_deadrise_slope_1_m)
        } else {
            self.wetted_width_slope(h_m, dh_dx, wetting_factor)
        }
    }

    /// Submerged area normal to the keel A (m²) at immersion h.
    pub fn area_m2(&self, h_m: f64) -> f64 {
        match self.zone(h_m) {
            Zone::DryKeel => 0.0,
            Zone::DryChine => h_m * h_m * self.cot_deadrise,
            Zone::WetChine => {
                self.chine_height_m * self.half_beam_m
                    + 2.0 * self.half_beam_m * (h_m - self.chine_height_m)
            }
        }
    }

    /// `∂b/∂x'` at immersion h with immersion slope `dh_dx` (MODEL.md): `cotβ ∂h/∂x' +
    /// h ∂(cotβ)/∂x'` while the chine is dry, `dy_c/dx'` once it is wet, 0 where the keel is dry.
    pub fn half_beam_wetted_slope(&self, h_m: f64, dh_dx: f64) -> f64 {
        self.wetted_width_slope(h_m, dh_dx, 1.0)
    }

    /// True for a prism's section (no keel height, no slopes): the seed's formulas apply as
    /// written.
    pub fn is_prismatic(&self) -> bool {
        self.keel_height_m == 0.0
            && self.keel_slope == 0.0
            && self.half_beam_slope == 0.0
            && self.cot_deadrise_slope_1_m == 0.0
            && self.deadrise_slope_rad_m == 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms are evaluated in a handful of operations: round-off only.
    const ROUND_OFF: f64 = 1e-12;

    #[test]
    fn wedge_area_is_the_triangle_below_the_waterline() {
        // A V of deadrise β immersed to h (chine dry) is a triangle of base 2h cotβ and height h.
        let s = SectionShape::new(0.23, 20f64.to_radians());
        let h = 0.5 * s.chine_height_m;
        let triangle = 0.5 * (2.0 * h / 20f64.to_radians().tan()) * h;
        assert!((s.area_m2(h) - triangle).abs() < ROUND_OFF);
        assert!((s.half_beam_wetted_m(h) - h / 20f64.to_radians().tan()).abs() < ROUND_OFF);
    }

    #[test]
    fn area_is_continuous_at_the_chine_and_grows_by_the_beam_above_it() {
        // Above the chine the section is a rectangle of width B on top of the full triangle.
        let s = SectionShape::new(0.23, 20f64.to_radians());
        let hc = s.chine_height_m;
        let below = s.area_m2(hc * (1.0 - 1e-12));
        let at = s.area_m2(hc);
        assert!(
            (below - at).abs() < 1e-12,
            "area jumps at the chine: {below} vs {at}"
        );
        let dh = 0.01;
        assert!((s.area_m2(hc + dh) - at - 0.23 * dh).abs() < ROUND_OFF);
        assert_eq!(s.half_beam_wetted_m(hc + dh), 0.115);
    }

    #[test]
    fn dry_section_has_nothing() {
        let s = SectionShape::new(0.23, 10f64.to_radians());
        assert_eq!(s.area_m2(-0.01), 0.0);
        assert_eq!(s.half_beam_wetted_m(0.0), 0.0);
        assert_eq!(s.zone(0.0), Zone::DryKeel);
    }

    #[test]
    fn section_from_lines_of_a_prism_is_the_prism() {
        // y_c = B/2, h_c = (B/2) tanβ, no slopes: the same deadrise, cot and chine height.
        let (b, beta) = (0.23, 20f64.to_radians());
        let p = SectionShape::new(b, beta);
        let l = SectionShape::from_lines(0.0, 0.5 * b, p.chine_height_m, 0.0, 0.0, 0.0);
        assert!((l.deadrise_rad - beta).abs() < ROUND_OFF);
        assert!((l.cot_deadrise - p.cot_deadrise).abs() < ROUND_OFF);
        assert!(l.is_prismatic() && p.is_prismatic());
    }

    #[test]
    fn deadrise_slopes_are_the_derivatives_of_the_lines_ratio() {
        // y_c(x) = 0.1 − 0.02 x, h_c(x) = 0.03 + 0.01 x: central differences of cotβ = y_c/h_c
        // and β = atan(h_c/y_c) agree with the quotient-rule slopes to O(δ²) ≈ 1e-10.
        let at = |x: f64| {
            SectionShape::from_lines(0.0, 0.1 - 0.02 * x, 0.03 + 0.01 * x, 0.0, -0.02, 0.01)
        };
        let (x, dx) = (0.4, 1e-5);
        let s = at(x);
        let dcot = (at(x + dx).cot_deadrise - at(x - dx).cot_deadrise) / (2.0 * dx);
        let dbeta = (at(x + dx).deadrise_rad - at(x - dx).deadrise_rad) / (2.0 * dx);
        assert!((dcot - s.cot_deadrise_slope_1_m).abs() < 1e-8, "{dcot}");
        assert!((dbeta - s.deadrise_slope_rad_m).abs() < 1e-8, "{dbeta}");
    }
}
