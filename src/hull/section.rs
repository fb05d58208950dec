//! Cross-section geometry of a hard-chine section: the one type through which the strip code
//! sees the hull's shape (prismatic now; a warped hull would return a different shape per
//! station).
//!
//! MODEL.md, "One section": chine height `h_c = (B/2) tanβ`; wetted half-beam (no wave rise-up)
//! `b = 0` for h ≤ 0, `b = h cotβ` while the chine is dry, `b = B/2` once `h ≥ h_c`; submerged
//! area normal to the keel `A = h² cotβ` (chine dry), `A = h_c B/2 + B (h − h_c)` (chine wet).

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

/// A hard-chine V section of chine beam B and deadrise β.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionShape {
    /// Half the chine beam, B/2 (m).
    pub half_beam_m: f64,
    /// Deadrise β (rad).
    pub deadrise_rad: f64,
    /// cot β.
    pub cot_deadrise: f64,
    /// Chine height above the keel, h_c = (B/2) tanβ (m).
    pub chine_height_m: f64,
}

impl SectionShape {
    /// The section of chine beam `beam_m` and deadrise `deadrise_rad` (0 < β < π/2).
    pub fn new(beam_m: f64, deadrise_rad: f64) -> Self {
        let half_beam_m = 0.5 * beam_m;
        Self {
            half_beam_m,
            deadrise_rad,
            cot_deadrise: 1.0 / deadrise_rad.tan(),
            chine_height_m: half_beam_m * deadrise_rad.tan(),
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

    /// Wetted half-beam b (m) at immersion h (MODEL.md, no wave rise-up).
    pub fn half_beam_wetted_m(&self, h_m: f64) -> f64 {
        match self.zone(h_m) {
            Zone::DryKeel => 0.0,
            Zone::DryChine => h_m * self.cot_deadrise,
            Zone::WetChine => self.half_beam_m,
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
}
