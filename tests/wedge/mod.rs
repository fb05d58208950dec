//! The prismatic hull in calm water at rest in the body frame, in closed form (MODEL.md, "One
//! section at body station x'"), for tests that need an expectation independent of the
//! quadratures: with immersion `h = d/cosθ` the keel is straight, so `h(x') = h₀ − x' tanθ`
//! with `h₀ = (z_G + VCG cosθ)/cosθ`. For θ > 0 the chine is wet aft of `x'_c`, where
//! `h = h_c`, and dry between `x'_c` and the keel's entry `x'_0`, where `h = 0`; clipped to the
//! hull `[x'_tr, x'_bow]`. Every sectional quantity is a polynomial in x' on each piece.

use planing::hull::PrismaticHull;

/// The wetted pieces of the keel at depth `z_m` and trim `theta_rad > 0`.
pub struct Wetted {
    /// `h₀` (m) and `tanθ` of `h(x') = h₀ − x' tanθ`.
    pub h0_m: f64,
    pub tan_theta: f64,
    /// `[a, b]` of the wet-chine piece and of the dry-chine piece (empty when `a ≥ b`).
    pub chine_wet: (f64, f64),
    pub chine_dry: (f64, f64),
}

impl Wetted {
    pub fn new(hull: &PrismaticHull, z_m: f64, theta_rad: f64) -> Self {
        assert!(theta_rad > 0.0, "the pieces assume bow-up trim");
        let (s, c) = theta_rad.sin_cos();
        let tan_theta = s / c;
        let h0_m = (z_m + hull.vcg_m * c) / c;
        let (x_tr, x_bow) = (hull.transom_x_m(), hull.bow_x_m());
        let x_chine = (h0_m - hull.chine_height_m()) / tan_theta;
        let x_keel = h0_m / tan_theta;
        let clip = |a: f64, b: f64| (a.max(x_tr), b.min(x_bow));
        Self {
            h0_m,
            tan_theta,
            chine_wet: clip(f64::NEG_INFINITY, x_chine),
            chine_dry: clip(x_chine, x_keel),
        }
    }

    /// `∫ₐᵇ (h₀ − x' tanθ)ᵐ x'ⁿ dx'` for m ≤ 2 over `piece`, 0 if it is empty.
    pub fn moment(&self, piece: (f64, f64), m: u32, n: i32) -> f64 {
        let (a, b) = piece;
        if a >= b {
            return 0.0;
        }
        let mono = |n: i32| (b.powi(n + 1) - a.powi(n + 1)) / f64::from(n + 1);
        let (h0, t) = (self.h0_m, self.tan_theta);
        match m {
            0 => mono(n),
            1 => h0 * mono(n) - t * mono(n + 1),
            2 => h0 * h0 * mono(n) - 2.0 * h0 * t * mono(n + 1) + t * t * mono(n + 2),
            _ => unimplemented!("m ≤ 2"),
        }
    }
}
