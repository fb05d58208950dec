//! Closed forms for hulls with lines (MODEL.md, "Hull geometry from an offsets table" and
//! "Fridsma's bow"): the displaced volume of a prism and of a prism with Fridsma's bow at a
//! fixed attitude, and the spatial slope ∂m_a/∂x' with its planform, profile and ∂C_m/∂x'
//! terms against finite differences of m_a on a warped hull.

use planing::dynamics::PlaningModel;
use planing::hull::{HullLines, PrismaticHull};
use planing::io::case::CaseFile;
use planing::model::ModelOptions;
use planing::strip::{QuadratureChoice, section_forces};
use planing::water::Water;
use planing::waves::Wave;
use std::path::Path;

/// The tolerance on the displaced volume: 0.1 %. Uniform strips (400) miss the chine
/// crossing by half a strip (a relative error ≈ 1/(2N) of the chine-dry part's share); Gauss
/// pieces locate it, and miss only the stem's √(1 − s²) of Fridsma's bow by far less.
const VOLUME_REL: f64 = 1e-3;
/// Central differences of m_a with δ = 1e-5 m: truncation O(δ² m_a''') ≈ 1e-9 of the slope's
/// scale, round-off ρ B² ε/δ ≈ 1e-8 of it; 1e-6 of the largest slope leaves room for both.
const SLOPE_FD_REL: f64 = 1e-6;

fn model_b() -> PrismaticHull {
    PrismaticHull {
        length_m: 1.15,
        beam_m: 0.23,
        deadrise_rad: 20f64.to_radians(),
        lcg_from_transom_m: 0.44,
        vcg_m: 0.06,
        mass_kg: 7.39,
        gyradius_m: 0.29235,
    }
}

fn volume(lines: HullLines, choice: QuadratureChoice, y: [f64; 4]) -> f64 {
    let m = PlaningModel::of_hull(
        model_b(),
        lines,
        Water::default(),
        0.0,
        Wave::Calm,
        ModelOptions::hydrostatic(),
        choice,
        0.0,
    );
    m.evaluate(0.0, &y).integrals.volume_m3
}

const CHOICES: [QuadratureChoice; 2] = [
    QuadratureChoice::Uniform { sections: 400 },
    QuadratureChoice::Gauss { nodes_per_piece: 8 },
];

#[test]
fn prism_volume_at_a_fixed_trim_is_the_wedge_and_box_integral() {
    // Trim θ, depth of G z_G: immersion h(x') = (z_G − x' sinθ + VCG cosθ)/cosθ = h0 − x' tanθ
    // (normal to the keel). Chine dry (h < h_c): A = h² cotβ; wet: A = h_c B/2 + B (h − h_c).
    // With the keel entering at x_e and the chine at x_c inside the hull,
    // ∫ A = cotβ h_c³/(3 tanθ) + ∫_{x_tr}^{x_c} (h_c B/2 + B (h − h_c)) dx'.
    let h = model_b();
    let (theta, z) = (4f64.to_radians(), -0.045);
    let (st, ct) = theta.sin_cos();
    let tan = st / ct;
    let h0 = (z + h.vcg_m * ct) / ct;
    let (b, beta) = (h.beam_m, h.deadrise_rad);
    let hc = 0.5 * b * beta.tan();
    let x_tr = h.transom_x_m();
    let (x_e, x_c) = (h0 / tan, (h0 - hc) / tan);
    assert!(
        x_tr < x_c && x_e < h.bow_x_m(),
        "both crossings inside the hull"
    );
    let dry = hc.powi(3) / (3.0 * tan * beta.tan());
    // ∫ (h − h_c) dx' over [x_tr, x_c]: a triangle of base x_c − x_tr, height h(x_tr) − h_c.
    let wet_len = x_c - x_tr;
    let wet = hc * b / 2.0 * wet_len + b * 0.5 * wet_len * (h0 - x_tr * tan - hc);
    let exact = dry + wet;
    for choice in CHOICES {
        let v = volume(HullLines::Prism, choice, [z, theta, 0.0, 0.0]);
        assert!(
            (v - exact).abs() < VOLUME_REL * exact,
            "{choice:?}: {v} m³ vs closed form {exact} m³"
        );
    }
}

#[test]
fn fridsma_bow_volume_level_and_chine_under_is_prism_plus_quarter_ellipse() {
    // Level (θ = 0), keel draft T above the chine everywhere (T > h_c): a section at ξ holds
    // A = 2 y_c (T − z_k) − y_c² tanβ. Aft of the bow A = B T − (B²/4) tanβ; over the bow
    // (dξ = B ds, y_c = (B/2) r, z_k = (B/16)(1 − r), r = √(1 − s²), ∫r = π/4, ∫r² = 2/3):
    // B [B (T − B/16) π/4 + (B²/16)(2/3) − (B²/4)(2/3) tanβ].
    let h = model_b();
    let (b, t_beta) = (h.beam_m, h.deadrise_rad.tan());
    let hc = 0.5 * b * t_beta;
    let draft = 1.5 * hc;
    let z = draft - h.vcg_m;
    let pi = std::f64::consts::PI;
    let prismatic = (h.length_m - b) * (b * draft - 0.25 * b * b * t_beta);
    let bow = b
        * (b * (draft - b / 16.0) * pi / 4.0 + b * b / 16.0 * (2.0 / 3.0)
            - 0.25 * b * b * (2.0 / 3.0) * t_beta);
    let exact = prismatic + bow;
    for choice in CHOICES {
        let v = volume(HullLines::FridsmaBow, choice, [z, 0.0, 0.0, 0.0]);
        assert!(
            (v - exact).abs() < VOLUME_REL * exact,
            "{choice:?}: {v} m³ vs closed form {exact} m³"
        );
    }
    // The bow takes volume off the prism: what a prism to the stem would hold.
    let prism = volume(HullLines::Prism, CHOICES[1], [z, 0.0, 0.0, 0.0]);
    let prism_exact = h.length_m * (b * draft - 0.25 * b * b * t_beta);
    assert!((prism - prism_exact).abs() < VOLUME_REL * prism_exact);
    assert!(exact < prism_exact);
}

#[test]
fn added_mass_slope_with_planform_and_deadrise_terms_matches_finite_differences() {
    // The warped example (deadrise 14° → 50°, keel rocker, beam closing to the stem) in its
    // wave, at a trimmed, moving state: m_a(x') = C_m(β(x')) (π/2) ρ b(x')² with each station's
    // own section, its keel point at VCG − z_k(ξ) below G and the wave at that point.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/patrol-11m.toml");
    let case = CaseFile::read(&path).unwrap().resolve().unwrap();
    let model = planing::run::model_of(&case);
    let y = [-0.35, 4f64.to_radians(), 0.4, 0.05];
    let inst = model.snapshot(3.7, &y);
    let at = |x: f64| section_forces(&inst, &model.lines.section(&model.hull, x), x);
    let (x0, x1) = (model.hull.transom_x_m(), model.hull.bow_x_m());
    let (mut dry, mut wet) = (0, 0);
    let mut scale = 0.0f64;
    let stations: Vec<f64> = (1..200)
        .map(|i| x0 + (x1 - x0) * i as f64 / 200.0)
        .collect();
    for &x in &stations {
        scale = scale.max(at(x).added_mass_slope_kg_m2.abs());
    }
    let d = 1e-5;
    for &x in &stations {
        let s = at(x);
        let shape = model.lines.section(&model.hull, x);
        // Keep off zone boundaries, where m_a has a kink.
        let margin = (s.immersion_m - shape.chine_height_m)
            .abs()
            .min(s.immersion_m.abs());
        if s.immersion_m <= 0.0 || margin < 1e-3 {
            continue;
        }
        if s.immersion_m < shape.chine_height_m {
            dry += 1;
        } else {
            wet += 1;
        }
        let fd = (at(x + d).added_mass_kg_m - at(x - d).added_mass_kg_m) / (2.0 * d);
        assert!(
            (fd - s.added_mass_slope_kg_m2).abs() < SLOPE_FD_REL * scale,
            "x' = {x:.3}: analytic {} vs finite differences {fd} kg/m²",
            s.added_mass_slope_kg_m2
        );
    }
    assert!(
        dry >= 10 && wet >= 10,
        "both zones checked ({dry} chine-dry, {wet} chine-wet stations)"
    );
}
