//! The long-wave limit (MODEL.md, "Post-processing"): as λ/L → ∞ the hull follows the wave, so
//! heave and pitch RAOs tend to 1; pitch approaches slowly, because the wave's vertical
//! acceleration modulates the effective weight and so the trim.
//!
//! The expectation is computed independently of the time march and its response analysis: the
//! model's own equations linearised about the calm running attitude, `ẏ = A (y − y₀) + a Re(F
//! e^{iω_e t})`, with A and F by central differences of the right-hand side (F at a wave
//! amplitude 10⁻⁴ of the run's, so that it is the small-amplitude forcing), solved in the
//! frequency domain: `(iω_e − A) Y = F`, pitch RAO `|Y_θ|/k`, heave RAO `|Y_z|`. The time march
//! at H/B = 0.111 must give the same RAOs to [`LINEAR_RAO_TOL`].
//!
//! Numerics: the Gauss quadrature (the forces are then smooth in the state, so the differences
//! converge; with uniform strips the force jumps whenever a station's chine wets and a
//! difference quotient means nothing) with 10 nodes per piece, Δt = 2 ms, and the ramp plus
//! 14 encounter periods. Long waves change the immersion slowly (encounter periods of 3–7 s).
//!
//! Result (model A): pitch RAO 1.088, 1.052, 1.034 at λ/L 30, 60, 120 (time march and linear
//! response agree to 1e-4). With 40 uniform strips the march gives 1.071, 1.042, 1.027: the
//! strips' artefact, not the model. An independent implementation's 1.09 at λ/L 30 agrees; its
//! 1.06 and 1.05 at 60 and 120 are not this model's response.
//!
//! The quasi-static part alone does not explain the excess above 1 at these wavelengths: the
//! calm equilibrium at a modulated weight (a slope α tilts the tow force, `W_eff = W + α R_T`;
//! the surface's vertical acceleration a gives `W_eff = W (1 + a/g)`), with `dθ/d ln W` =
//! 0.086 rad by finite differences of the equilibrium solver and R_T/W = 0.129, predicts 1.03,
//! 1.02, 1.02 at λ/L 30, 60, 120; the rest is the frequency-dependent (dynamic) response, which
//! the linearisation carries and the quasi-static estimate does not.

use planing::dynamics::State;
use planing::equilibrium::steady_attitude;
use planing::io::case::QuadratureKind;
use planing::io::presets::{preset, regular_wave};
use planing::run::{Response, model_of, run_case};
use planing::waves::Wave;

/// Time march against the linear response: the march runs at a finite height (H/B 0.111, a
/// pitch amplitude of 0.13°), whose second-order terms move the RAO by O((kH)²), and its steady
/// window is finite; both are far below this.
const LINEAR_RAO_TOL: f64 = 2e-3;
/// MODEL.md: heave follows the surface in long waves.
const HEAVE_BAND: f64 = 0.03;

/// Complex numbers as (re, im), for the 4×4 frequency-domain solve.
type C = (f64, f64);

fn mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn div(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

fn sub(a: C, b: C) -> C {
    (a.0 - b.0, a.1 - b.1)
}

/// Gaussian elimination with partial pivoting.
fn solve(mut m: [[C; 4]; 4], mut r: [C; 4]) -> [C; 4] {
    let abs = |c: C| c.0.hypot(c.1);
    for c in 0..4 {
        let p = (c..4)
            .max_by(|&i, &j| abs(m[i][c]).total_cmp(&abs(m[j][c])))
            .unwrap();
        m.swap(c, p);
        r.swap(c, p);
        let (pivot_row, pivot_r) = (m[c], r[c]);
        for (row, ri) in m.iter_mut().zip(r.iter_mut()).skip(c + 1) {
            let f = div(row[c], pivot_row[c]);
            for (x, p) in row.iter_mut().zip(pivot_row.iter()).skip(c) {
                *x = sub(*x, mul(f, *p));
            }
            *ri = sub(*ri, mul(f, pivot_r));
        }
    }
    let mut x = [(0.0, 0.0); 4];
    for i in (0..4).rev() {
        let mut s = r[i];
        for j in i + 1..4 {
            s = sub(s, mul(m[i][j], x[j]));
        }
        x[i] = div(s, m[i][i]);
    }
    x
}

/// Model A in regular waves of H/B 0.111 and `lambda_over_l`, Gauss quadrature.
fn case(lambda_over_l: f64) -> planing::io::case::Case {
    let mut f = preset("fridsma-a").unwrap();
    f.wave = Some(regular_wave(0.111, lambda_over_l));
    f.numerics.quadrature = QuadratureKind::Gauss;
    f.numerics.dt_s = 0.002;
    f.numerics.output_interval_s = 0.1;
    let case = f.resolve().unwrap();
    let period = case
        .wave
        .regular()
        .unwrap()
        .encounter_period_s(case.speed_m_s);
    f.numerics.duration_s = Some((3.0 + 14.0) * period);
    f.resolve().unwrap()
}

/// Heave RAO `|Y_z|/a` and pitch RAO `|Y_θ|/(a k)` of the linearised model.
fn linear_raos(case: &planing::io::case::Case) -> (f64, f64) {
    let w = *case.wave.regular().unwrap();
    let mut model = model_of(case);
    model.ramp_s = 0.0;
    let calm = model.with_wave(Wave::Calm);
    let eq = steady_attitude(&calm).unwrap();
    let y0: State = [eq.attitude.depth_m, eq.attitude.trim_rad, 0.0, 0.0];
    // A = ∂f/∂y by central differences (steps far above round-off, far below the motion).
    let mut a = [[0.0; 4]; 4];
    for j in 0..4 {
        let h = if j < 2 { 1e-6 } else { 1e-5 };
        let (mut yp, mut ym) = (y0, y0);
        yp[j] += h;
        ym[j] -= h;
        let (fp, fm) = (calm.derivative(0.0, &yp), calm.derivative(0.0, &ym));
        for i in 0..4 {
            a[i][j] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    // F: the wave's forcing at y₀, at encounter phase 0 (cos) and a quarter period on (sin);
    // x_G = U₀ t moves with t, so the phase k x_G + ω t is ω_e t.
    let omega_e = 2.0 * std::f64::consts::PI / w.encounter_period_s(case.speed_m_s);
    let mut small = w;
    small.amplitude_m *= 1e-4;
    let forced = model.with_wave(Wave::Regular(small));
    let f0 = calm.derivative(0.0, &y0);
    let fc = forced.derivative(0.0, &y0);
    let fs = forced.derivative(0.5 * std::f64::consts::PI / omega_e, &y0);
    // Re[(F_c − i F_s) e^{iω_e t}] = F_c cos ω_e t + F_s sin ω_e t.
    let r: [C; 4] = std::array::from_fn(|i| (fc[i] - f0[i], -(fs[i] - f0[i])));
    let m: [[C; 4]; 4] = std::array::from_fn(|i| {
        std::array::from_fn(|j| (-a[i][j], if i == j { omega_e } else { 0.0 }))
    });
    let y = solve(m, r);
    let amp = small.amplitude_m;
    (
        y[0].0.hypot(y[0].1) / amp,
        y[1].0.hypot(y[1].1) / (amp * w.wavenumber_rad_m),
    )
}

fn marched(case: &planing::io::case::Case) -> Response {
    run_case(case).unwrap().response.unwrap()
}

#[test]
fn long_wave_raos_are_the_models_linear_response_and_tend_to_one() {
    let mut pitch = Vec::new();
    for lambda_over_l in [30.0, 60.0, 120.0] {
        let c = case(lambda_over_l);
        let (heave_lin, pitch_lin) = linear_raos(&c);
        let r = marched(&c);
        eprintln!(
            "λ/L {lambda_over_l}: pitch RAO {:.4} (linear {pitch_lin:.4}), heave RAO {:.4} (linear {heave_lin:.4})",
            r.pitch_rao, r.heave_rao
        );
        assert!(
            (r.pitch_rao - pitch_lin).abs() < LINEAR_RAO_TOL * pitch_lin,
            "λ/L {lambda_over_l}: pitch RAO {} vs linear {pitch_lin}",
            r.pitch_rao
        );
        assert!(
            (r.heave_rao - heave_lin).abs() < LINEAR_RAO_TOL * heave_lin,
            "λ/L {lambda_over_l}: heave RAO {} vs linear {heave_lin}",
            r.heave_rao
        );
        assert!((r.heave_rao - 1.0).abs() < HEAVE_BAND);
        pitch.push(r.pitch_rao);
    }
    // Pitch approaches 1 from above as the encounter frequency falls.
    assert!(
        pitch.windows(2).all(|p| p[0] > p[1] && p[1] > 1.0),
        "pitch RAO must fall toward 1: {pitch:?}"
    );
}
