//! Force integrals along the wetted length: the seed's named coefficients C_A … C_R
//! (Appendix A, eqs. A5–A19) and the cross-flow and buoyancy totals, gathered in one pass over
//! the quadrature's nodes.

use super::quadrature::Quadrature;
use super::section::{SectionForces, Snapshot, section_forces};
use super::simd::integrate_uniform;
use crate::hull::{HullLines, PrismaticHull};
use serde::Serialize;

/// Integrals over the wetted length at one instant. Names follow the seed's Appendix A; every
/// hydrodynamic and cross-flow integrand carries C_tr.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ForceIntegrals {
    /// `C_A = ∫ C_tr m_a` (kg).
    pub c_a: f64,
    /// `C_B = ∫ C_tr m_a ẇ_w` (N).
    pub c_b: f64,
    /// `C_C = ∫ C_tr m_a w_w` (kg m/s).
    pub c_c: f64,
    /// `C_D = ∫ C_tr m_a x'` (kg m).
    pub c_d: f64,
    /// `C_E = ∫ C_tr ṁ_a V` (N).
    pub c_e: f64,
    /// `C_F = ∫ C_tr U V ∂m_a/∂x'` (N).
    pub c_f: f64,
    /// `C_G = ∫ C_tr U m_a ∂w_w/∂x'` (N).
    pub c_g: f64,
    /// `C_H = ∫ C_tr U m_a` (kg m/s).
    pub c_h: f64,
    /// `C_K = ∫ C_tr m_a ẇ_w x'` (N m).
    pub c_k: f64,
    /// `C_M = ∫ C_tr m_a w_w x'` (kg m²/s).
    pub c_m: f64,
    /// `C_N = ∫ C_tr m_a x'²` (kg m²).
    pub c_n: f64,
    /// `C_O = ∫ C_tr ṁ_a V x'` (N m).
    pub c_o: f64,
    /// `C_P = ∫ C_tr U V ∂m_a/∂x' x'` (N m).
    pub c_p: f64,
    /// `C_Q = ∫ C_tr U m_a ∂w_w/∂x' x'` (N m).
    pub c_q: f64,
    /// `C_R = ∫ C_tr U m_a x'` (kg m²/s).
    pub c_r: f64,
    /// Known part of the hydrodynamic force `∫ C_tr f_h` without the acceleration terms (N).
    pub f_h_no_accel_n: f64,
    /// Its moment about G, bow up (N m).
    pub m_h_no_accel_n_m: f64,
    /// Cross-flow force `F_cfd = ∫ C_tr f_cfd` (N) and moment `M_cfd` (N m).
    pub f_cfd_n: f64,
    pub m_cfd_n_m: f64,
    /// Buoyancy `F_b = ∫ f_b` (N) and moment `M_b` (N m) (× C_tr if that option is on).
    pub f_b_n: f64,
    pub m_b_n_m: f64,
    /// Submerged volume `∫ A` (m³).
    pub volume_m3: f64,
    /// Wetted bottom area `S_w = ∫ 2b/cosβ` (m²).
    pub wetted_area_m2: f64,
    /// Wetted keel length L_w: the length over which h > 0 (m).
    pub wetted_keel_m: f64,
}

impl ForceIntegrals {
    /// Add one node's contribution with quadrature weight `w` (m) and transom factor `c_tr`.
    #[inline]
    pub fn add(
        &mut self,
        s: &SectionForces,
        w: f64,
        c_tr: f64,
        c_on_buoyancy: f64,
        cos_deadrise: f64,
    ) {
        if s.immersion_m <= 0.0 {
            return;
        }
        let x = s.x_m;
        let wc = w * c_tr;
        let ma = s.added_mass_kg_m;
        let u_ma = s.u_m_s * ma;
        // U V ∂m_a/∂x' as it enters f_h (times the slam factor, 1 but under the MLM option).
        let uv_slope = s.u_m_s * s.v_m_s * (s.slam_factor * s.added_mass_slope_kg_m2);
        let ma_wdot = ma * s.orbital_rate_m_s2;
        let ma_w = ma * s.orbital_m_s;
        let u_ma_wslope = u_ma * s.orbital_slope_1_s;
        self.c_a += wc * ma;
        self.c_b += wc * ma_wdot;
        self.c_c += wc * ma_w;
        self.c_d += wc * ma * x;
        self.c_e += wc * s.momentum_rate_n_m;
        self.c_f += wc * uv_slope;
        self.c_g += wc * u_ma_wslope;
        self.c_h += wc * u_ma;
        self.c_k += wc * ma_wdot * x;
        self.c_m += wc * ma_w * x;
        self.c_n += wc * ma * x * x;
        self.c_o += wc * s.momentum_rate_n_m * x;
        self.c_p += wc * uv_slope * x;
        self.c_q += wc * u_ma_wslope * x;
        self.c_r += wc * u_ma * x;
        self.f_h_no_accel_n += wc * s.f_h_no_accel_n_m;
        self.m_h_no_accel_n_m += wc * s.f_h_no_accel_n_m * x;
        self.f_cfd_n += wc * s.f_cfd_n_m;
        self.m_cfd_n_m += wc * s.f_cfd_n_m * x;
        let wb = w * c_on_buoyancy;
        self.f_b_n += wb * s.f_b_n_m;
        self.m_b_n_m += wb * s.f_b_n_m * x;
        self.volume_m3 += w * s.area_m2;
        self.wetted_area_m2 += w * 2.0 * s.half_beam_m / cos_deadrise;
        self.wetted_keel_m += w;
    }
}

/// Which of the integrals a caller needs (see [`integrate`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Needed {
    /// All of them: the diagnostics' and the sectional reports'.
    All,
    /// Those the equations of motion need, bit for bit as [`Needed::All`] gives them: C_A,
    /// C_D, C_N, the hydrodynamic (without the accelerations), cross-flow and buoyancy forces
    /// and moments, the volume and the wetted area and keel length. On uniform strips the other
    /// coefficients (C_B, C_C, C_E … C_H, C_K, C_M, C_O … C_R, which only report how f_h is
    /// made up) are not summed and are NaN (about three quarters of the cost); other rules give
    /// them all.
    Motion,
}

/// Integrate the sectional forces of `hull` over `quad` at instant `inst`, the integrals
/// `needed`. Uniform strips take the vectorised kernel (`kernel.rs`, the same formulas in
/// structure-of-arrays form); any other rule visits its nodes one at a time through
/// [`integrate_by_node`].
#[inline]
pub fn integrate(
    inst: &Snapshot,
    hull: &PrismaticHull,
    lines: &HullLines,
    quad: &Quadrature,
    needed: Needed,
) -> ForceIntegrals {
    match (quad, needed) {
        (Quadrature::Uniform(strips), Needed::All) => integrate_uniform::<true>(inst, hull, strips),
        (Quadrature::Uniform(strips), Needed::Motion) => {
            integrate_uniform::<false>(inst, hull, strips)
        }
        _ => integrate_by_node(inst, hull, lines, quad),
    }
}

/// The integrals node by node: [`section_forces`] at each node of `quad`, summed by
/// [`ForceIntegrals::add`]. The plain statement of what [`integrate`] computes. On a hull with
/// lines every node takes its own section (and the wetted area its own cosβ).
pub fn integrate_by_node(
    inst: &Snapshot,
    hull: &PrismaticHull,
    lines: &HullLines,
    quad: &Quadrature,
) -> ForceIntegrals {
    let mut acc = ForceIntegrals::default();
    let on_buoyancy = inst.options.transom_on_buoyancy;
    if lines.is_prism() {
        let shape = hull.section_at(0.0);
        let cos_deadrise = hull.deadrise_rad.cos();
        // Pieces break where the flow reaches the chine, h = h_c / k (h_c for von Kármán).
        let hc_w = shape.chine_wetting_immersion_m(inst.options.wetting_factor());
        quad.for_each_node_levels(
            |x| (inst.immersion_at(x), hc_w),
            |x, w, c_tr| {
                let s = section_forces(inst, &shape, x);
                acc.add(
                    &s,
                    w,
                    c_tr,
                    if on_buoyancy { c_tr } else { 1.0 },
                    cos_deadrise,
                );
            },
        );
        return acc;
    }
    quad.for_each_node_levels(
        |x| levels(inst, hull, lines, x),
        |x, w, c_tr| {
            let shape = lines.section(hull, x);
            let s = section_forces(inst, &shape, x);
            acc.add(
                &s,
                w,
                c_tr,
                if on_buoyancy { c_tr } else { 1.0 },
                shape.deadrise_rad.cos(),
            );
        },
    );
    acc
}

/// The immersion h and the local chine-wetting immersion `h_c / k` (MODEL.md, "Wetted width";
/// h_c for von Kármán) at station x' of a hull with lines.
#[inline]
fn levels(inst: &Snapshot, hull: &PrismaticHull, lines: &HullLines, x_m: f64) -> (f64, f64) {
    let shape = lines.section(hull, x_m);
    (
        inst.immersion_of(x_m, shape.keel_height_m),
        shape.chine_wetting_immersion_m(inst.options.wetting_factor()),
    )
}

/// Every node's section forces with its weight and C_tr, for sectional distributions.
pub fn distribution(
    inst: &Snapshot,
    hull: &PrismaticHull,
    lines: &HullLines,
    quad: &Quadrature,
) -> Vec<(SectionForces, f64, f64)> {
    let mut out = Vec::with_capacity(quad.nodes());
    quad.for_each_node_levels(
        |x| levels(inst, hull, lines, x),
        |x, w, c_tr| out.push((section_forces(inst, &lines.section(hull, x), x), w, c_tr)),
    );
    out
}
