//! The piecewise Gauss–Legendre quadrature (keel entry and chine wetting located per
//! instant) matches a 5000-station uniform-strip reference to 0.01 % of the total force with at
//! most 40 stations, for deadrise 10°, 20° and 30° (Fridsma models J, B, M), in calm water and
//! in steep regular waves, at rest in the body frame and moving.

use planing::dynamics::{PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::hull::HullLines;
use planing::io::case::Case;
use planing::io::presets;
use planing::roots::{Bracket, find_root};
use planing::strip::QuadratureChoice;
use planing::verify::grid::stations_at;
use planing::waves::Wave;

/// The bound: 0.01 % of the total force.
const FORCE_TOL: f64 = 1e-4;
/// The station budget.
const MAX_STATIONS: usize = 40;
/// Stations of the uniform reference.
const REFERENCE_SECTIONS: usize = 5000;
/// Nodes per piece: with up to three wetted pieces (a wave crest can wet the chine in two
/// places) 13 keeps a pass within 40 stations.
const NODES_PER_PIECE: usize = 13;

fn case(name: &str) -> Case {
    let mut f = presets::preset(name).unwrap();
    // λ/L = 4 at the steepest of the seed's heights, H/B = 0.333.
    f.wave = Some(presets::regular_wave(0.333, 4.0));
    f.resolve().unwrap()
}

fn model(case: &Case, wave: Wave, choice: QuadratureChoice) -> PlaningModel {
    // No ramp: the wave at full height at every instant.
    PlaningModel::of_hull(
        case.hull,
        HullLines::Prism,
        case.water,
        case.speed_m_s,
        wave,
        case.model,
        choice,
        0.0,
    )
}

/// Vertical hydrodynamic total `cosθ (F_h + F_cfd) + F_b` (N), what the heave equation uses.
fn total_force(m: &PlaningModel, t: f64, y: &State) -> f64 {
    let e = m.evaluate(t, y);
    y[1].cos() * (e.f_h_n + e.integrals.f_cfd_n) + e.integrals.f_b_n
}

/// Every x' where the chine wets (h crosses h_c), by a fine scan and bracketed refinement.
fn chine_crossings(m: &PlaningModel, t: f64, y: &State) -> Vec<f64> {
    let inst = m.snapshot(t, y);
    let hc = m.hull.chine_height_m();
    let (a, b) = (m.hull.transom_x_m(), m.hull.bow_x_m());
    let g = |x: f64| inst.immersion_at(x) - hc;
    let n = 400;
    let mut out = Vec::new();
    for i in 0..n {
        let (x0, x1) = (
            a + (b - a) * i as f64 / n as f64,
            a + (b - a) * (i + 1) as f64 / n as f64,
        );
        let (g0, g1) = (g(x0), g(x1));
        if (g0 > 0.0) != (g1 > 0.0) {
            let br = Bracket {
                a: x0,
                fa: g0,
                b: x1,
                fb: g1,
            };
            out.push(find_root(g, br, 1e-14, 200).unwrap());
        }
    }
    out
}

/// The state moved in heave so that its one chine crossing lies on a strip boundary of the
/// uniform reference. Midpoint strips are first order where the integrand jumps (at chine
/// wetting ∂m_a/∂x' and ṁ_a drop to zero): a jump inside a strip costs up to |jump|·Δx/2, which
/// at 5000 stations is still 2–4·10⁻⁴ of the total at 10° deadrise, above the bound under test.
/// With the jump on a boundary every strip is smooth and the reference is second order
/// (≈ 10⁻⁷), so the comparison tests the new rule, not the reference's own artefact. A state
/// whose chine is dry (or wet) all along has no jump and is left as it is.
fn aligned(m_ref: &PlaningModel, t: f64, y: State) -> State {
    let xs = chine_crossings(m_ref, t, &y);
    if xs.is_empty() {
        return y;
    }
    assert_eq!(xs.len(), 1, "one chine crossing expected, found {xs:?}");
    let (a, b) = (m_ref.hull.transom_x_m(), m_ref.hull.bow_x_m());
    let dx = (b - a) / REFERENCE_SECTIONS as f64;
    let target = a + ((xs[0] - a) / dx).round() * dx;
    let offset = |z: f64| {
        let mut s = y;
        s[0] = z;
        chine_crossings(m_ref, t, &s)[0] - target
    };
    let (lo, hi) = (y[0] - 2e-3, y[0] + 2e-3);
    let br = Bracket {
        a: lo,
        fa: offset(lo),
        b: hi,
        fb: offset(hi),
    };
    let z = find_root(offset, br, 1e-15, 200).unwrap();
    let mut s = y;
    s[0] = z;
    s
}

#[test]
fn gauss_pieces_match_a_5000_station_reference_to_a_hundredth_of_a_percent() {
    let mut failures = Vec::new();
    for (name, deadrise) in [("fridsma-j", 10), ("fridsma-b", 20), ("fridsma-m", 30)] {
        let c = case(name);
        let gauss = QuadratureChoice::Gauss {
            nodes_per_piece: NODES_PER_PIECE,
        };
        let uniform = QuadratureChoice::Uniform {
            sections: REFERENCE_SECTIONS,
        };
        let eq = steady_attitude(&model(&c, Wave::Calm, gauss))
            .unwrap()
            .attitude;
        let (z, th) = (eq.depth_m, eq.trim_rad);
        let states: [(Wave, f64, State, &str); 4] = [
            (Wave::Calm, 0.0, [z, th, 0.0, 0.0], "calm running attitude"),
            (
                Wave::Calm,
                0.0,
                [z + 0.003, th + 0.01, 0.1, 0.3],
                "calm, heaving and pitching",
            ),
            (
                c.wave.clone(),
                0.37,
                [z, th, 0.05, -0.2],
                "wave, t = 0.37 s",
            ),
            (
                c.wave.clone(),
                1.1,
                [z - 0.004, th - 0.01, -0.1, 0.4],
                "wave, t = 1.1 s",
            ),
        ];
        for (wave, t, y, what) in states {
            let m_ref = model(&c, wave.clone(), uniform);
            let y = aligned(&m_ref, t, y);
            let reference = total_force(&m_ref, t, &y);
            let m = model(&c, wave, gauss);
            let got = total_force(&m, t, &y);
            let stations = stations_at(&m, t, &y);
            let rel = ((got - reference) / reference).abs();
            eprintln!(
                "{deadrise}° {what}: rel {rel:.2e}, {stations} stations, {} chine crossings",
                chine_crossings(&m_ref, t, &y).len()
            );
            if rel > FORCE_TOL || stations > MAX_STATIONS {
                failures.push(format!(
                    "{deadrise}° {what}: gauss {got:.6} N vs uniform-5000 {reference:.6} N \
                     (rel {rel:.2e}), {stations} stations"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_unaligned_uniform_reference_is_itself_off_by_more_than_the_bound_at_10_degrees() {
    // Why the reference above is aligned: at 10° deadrise the plain 5000-station rule is first
    // order in the chine jump. Against the Gauss rule at 32 nodes per piece (converged to
    // round-off, see the sections study) its error exceeds 0.01 % at the calm attitude, and it
    // falls roughly as 1/N: four times the stations cut it at least in half.
    let c = case("fridsma-j");
    let gauss = model(
        &c,
        Wave::Calm,
        QuadratureChoice::Gauss {
            nodes_per_piece: 32,
        },
    );
    let eq = steady_attitude(&gauss).unwrap().attitude;
    let y = [eq.depth_m, eq.trim_rad, 0.0, 0.0];
    let converged = total_force(&gauss, 0.0, &y);
    let rel = |n: usize| {
        let m = model(&c, Wave::Calm, QuadratureChoice::Uniform { sections: n });
        ((total_force(&m, 0.0, &y) - converged) / converged).abs()
    };
    let (e5, e20) = (rel(5000), rel(20000));
    assert!(e5 > FORCE_TOL, "5000 stations: {e5:.2e}");
    assert!(e20 < 0.5 * e5, "20000 stations: {e20:.2e} vs {e5:.2e}");
}
