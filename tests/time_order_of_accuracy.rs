//! With the Gauss quadrature the forces are smooth in the state, so rk4's heave history
//! converges at its 4th order in Δt on a preset-B transient; with uniform strips the force
//! jumps whenever a station's chine wets (MODEL.md, "Uniform strips and their artefact") and
//! the observed order drops: it is reported (printed), and checked to be below the Gauss one.

use planing::dynamics::{DEPTH, PlaningModel, State};
use planing::equilibrium::steady_attitude;
use planing::hull::HullLines;
use planing::integrate::Scheme;
use planing::io::presets;
use planing::simulate::march;
use planing::strip::QuadratureChoice;
use planing::waves::Wave;
use std::ops::ControlFlow;

/// Coarsest step (s) and halvings: steps 4, 2, 1, 0.5 ms give three observed orders.
const DT_COARSE_S: f64 = 0.004;
const HALVINGS: u32 = 3;
/// Transient length (s): about one heave period of model B, long enough for the disturbance
/// to move the chine-wetting point across many uniform stations.
const TRANSIENT_S: f64 = 0.6;

/// Heave z_G at every multiple of the coarse step, marching at `dt`.
fn heave_history(m: &PlaningModel, y0: State, dt: f64) -> Vec<f64> {
    let mut m = m.clone();
    let steps = (TRANSIENT_S / dt).round() as u64;
    let every = (DT_COARSE_S / dt).round() as u64;
    let mut out = Vec::new();
    let mut k = 0u64;
    march(&mut m, Scheme::Rk4, dt, 0.0, y0, steps, |s| {
        if k.is_multiple_of(every) {
            out.push(s.state[DEPTH]);
        }
        k += 1;
        ControlFlow::Continue(())
    })
    .unwrap();
    out
}

/// Observed orders log₂(d_k/d_{k+1}) of the successive max-norm differences d_k between the
/// histories at Δt/2^k and Δt/2^{k+1}.
fn observed_orders(choice: QuadratureChoice) -> Vec<f64> {
    let case = presets::preset("fridsma-b").unwrap().resolve().unwrap();
    let m = PlaningModel::of_hull(
        case.hull,
        HullLines::Prism,
        case.water,
        case.speed_m_s,
        Wave::Calm,
        case.model,
        choice,
        0.0,
    );
    let eq = steady_attitude(&m).unwrap().attitude;
    // Disturbed from the running attitude: 5 mm down, 0.5° bow up.
    let y0 = [
        eq.depth_m + 0.005,
        eq.trim_rad + 0.5f64.to_radians(),
        0.0,
        0.0,
    ];
    let histories: Vec<Vec<f64>> = (0..=HALVINGS)
        .map(|k| heave_history(&m, y0, DT_COARSE_S / 2f64.powi(k as i32)))
        .collect();
    let diffs: Vec<f64> = histories
        .windows(2)
        .map(|w| {
            w[0].iter()
                .zip(&w[1])
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        })
        .collect();
    diffs.windows(2).map(|d| (d[0] / d[1]).log2()).collect()
}

/// Allowed |observed − 4|: with smooth forces the next error term shifts log₂ of the ratio by
/// O(Δt); observed 4.010 and 4.004 here. 0.3 stays far from an order lost (3) or the uniform
/// strips' 1–2.
const ORDER_BAND: f64 = 0.3;
/// Largest order accepted for uniform strips: their force jumps make the error first order in
/// the step while a station's chine wetting moves by less than a step (observed 0.9–1.8 at 40,
/// 100 and 200 stations); below 3 says the 4th order is lost.
const UNIFORM_MAX_ORDER: f64 = 3.0;

#[test]
fn rk4_is_fourth_order_with_gauss_pieces_and_drops_with_uniform_strips() {
    let gauss = observed_orders(QuadratureChoice::Gauss {
        nodes_per_piece: 10,
    });
    let uniform = observed_orders(QuadratureChoice::Uniform { sections: 100 });
    eprintln!(
        "rk4 observed orders on a preset-B transient: gauss (10 per piece) {gauss:.3?}, uniform (100 strips) {uniform:.3?}"
    );
    assert!(
        gauss.iter().all(|p| (p - 4.0).abs() < ORDER_BAND),
        "gauss: observed {gauss:.3?}"
    );
    assert!(
        uniform.iter().all(|&p| p < UNIFORM_MAX_ORDER),
        "uniform: observed {uniform:.3?}"
    );
}
