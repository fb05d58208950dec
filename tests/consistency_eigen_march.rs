//! The eigenvalue verdict against the time-domain march, and the eigenvalues' independence of
//! the numerics that should not matter (issue 14).
//!
//! The linearised system predicts whether a small disturbance of the running attitude grows:
//! the march after a 0.2° kick must then porpoise exactly where an eigenvalue pair is in the
//! right half-plane. That holds where the forces are smooth in the state, i.e. with the Gauss
//! quadrature (keel entry and chine wetting placed exactly). The seed's uniform strips make the
//! forces a staircase; their march can sustain a small limit cycle near neutral stability or
//! stay on one tread of the staircase — the disagreements the closing note lists — so the
//! verdict test uses the smooth quadrature, and the uniform strips are checked by their
//! eigenvalues converging to the smooth ones as stations are added.

use planing::calm::speeds::{SpeedRange, SpeedUnit};
use planing::calm::{self, PorpoisingSettings, Verdict};
use planing::equilibrium::steady_attitude;
use planing::integrate::Scheme;
use planing::io::case::{Case, QuadratureKind};
use planing::io::presets::preset;
use planing::run::{calm_condition, model_of};
use planing::stability::{Complex, EigenVerdict, Method, linearise};

fn case(name: &str, quadrature: QuadratureKind, sections: usize, method: Method) -> Case {
    let mut f = preset(name).unwrap();
    f.numerics.quadrature = quadrature;
    f.numerics.sections = sections;
    f.numerics.stability = method;
    f.resolve().unwrap()
}

const PRESETS: [&str; 4] = ["fridsma-a", "fridsma-b", "fridsma-j", "fridsma-m"];

/// The least-damped oscillatory eigenvalue (largest real part with Im > 0).
fn least_damped(c: &Case) -> Complex {
    let model = model_of(c);
    let eq = steady_attitude(&model).unwrap();
    let l = linearise(&model, eq.attitude).unwrap();
    l.modes()
        .filter(|m| m.oscillatory)
        .max_by(|a, b| a.eigenvalue.re.total_cmp(&b.eigenvalue.re))
        .unwrap()
        .eigenvalue
}

#[test]
fn eigen_and_march_verdicts_agree_on_the_presets_with_smooth_forces() {
    for name in PRESETS {
        let c = case(name, QuadratureKind::Gauss, 100, Method::Both);
        let (_, eq, _) = calm_condition(&c).unwrap();
        assert_eq!(
            eq.verdicts_agree,
            Some(true),
            "{name}: eigen {:?}, march {:?}",
            eq.eigen_verdict,
            eq.march_verdict
        );
    }
}

#[test]
fn eigen_and_march_verdicts_agree_over_js_calm_sweep_with_smooth_forces() {
    // J (β 10°, LCG 0.37 m) over V/√L 4–7: stable at low speed, porpoising above the onset.
    let c = case("fridsma-j", QuadratureKind::Gauss, 100, Method::Both);
    let range = SpeedRange::parse("4:7:0.25", SpeedUnit::VOverSqrtL).unwrap();
    let sweep = calm::sweep(
        &c,
        &range.speeds_m_s(c.hull.length_m),
        &PorpoisingSettings::default(),
        "seed-table-1",
        None,
        false,
    )
    .unwrap();
    let mut stable = 0;
    let mut porpoising = 0;
    for r in &sweep.rows {
        assert_eq!(
            r.verdicts_agree,
            Some(true),
            "V/√L {}: eigen {:?}, march {:?}",
            r.speed.v_over_sqrt_l,
            r.eigen_verdict,
            r.march_verdict
        );
        match r.eigen_verdict {
            Some(EigenVerdict::Stable) => stable += 1,
            Some(EigenVerdict::Porpoising) => porpoising += 1,
            v => panic!("V/√L {}: {v:?}", r.speed.v_over_sqrt_l),
        }
    }
    // The sweep crosses the boundary: both verdicts occur, so agreement is not vacuous.
    assert!(
        stable > 0 && porpoising > 0,
        "{stable} stable, {porpoising} porpoising"
    );
}

/// Uniform strips converge to the smooth model as O(1/N) in the forces (MODEL.md, "Uniform
/// strips"); the least-damped eigenvalue at 800 stations must be within 2 % of |λ| of the
/// Gauss one and closer than at 200 stations.
const UNIFORM_TO_GAUSS_REL_TOL: f64 = 0.02;

#[test]
fn eigenvalues_converge_with_stations_to_the_gauss_quadratures() {
    for name in PRESETS {
        let gauss = least_damped(&case(name, QuadratureKind::Gauss, 100, Method::Eigen));
        let err = |n: usize| {
            let u = least_damped(&case(name, QuadratureKind::Uniform, n, Method::Eigen));
            (u - gauss).abs() / gauss.abs()
        };
        let (e200, e800) = (err(200), err(800));
        assert!(e800 < UNIFORM_TO_GAUSS_REL_TOL, "{name}: {e800}");
        assert!(
            e800 < e200,
            "{name}: 200 stations {e200}, 800 stations {e800}"
        );
    }
}

/// Gauss nodes per piece: the rule is exact for polynomials of degree 2n − 1 on each smooth
/// piece, so the eigenvalues settle fast; 4 → 8 → 16 nodes must change the least-damped one
/// by less each time, and by under 1e-6 |λ| from 16 to 32.
#[test]
fn gauss_eigenvalues_converge_with_nodes_per_piece() {
    for name in PRESETS {
        let at = |n: usize| {
            let mut f = preset(name).unwrap();
            f.numerics.quadrature = QuadratureKind::Gauss;
            f.numerics.nodes_per_piece = n;
            least_damped(&f.resolve().unwrap())
        };
        let (l4, l8, l16, l32) = (at(4), at(8), at(16), at(32));
        let d = |a: Complex, b: Complex| (a - b).abs() / l32.abs();
        assert!(d(l8, l32) <= d(l4, l32), "{name}");
        assert!(d(l16, l32) < 1e-6, "{name}: {}", d(l16, l32));
    }
}

/// The linearisation never marches, so the integrator cannot change it; through the whole
/// calm condition (which marches when the eigenvalues say unstable, and may then move to
/// another root) the eigenvalues must still be the same for every integrator.
#[test]
fn eigenvalues_are_independent_of_the_integrator() {
    for name in PRESETS {
        let mut reference: Option<[Complex; 4]> = None;
        for scheme in [
            Scheme::Pce,
            Scheme::Pca,
            Scheme::Rk4,
            Scheme::Rkm,
            Scheme::Rkf,
            Scheme::Dopri,
        ] {
            let mut f = preset(name).unwrap();
            f.numerics.integrator = scheme;
            let (_, eq, _) = calm_condition(&f.resolve().unwrap()).unwrap();
            let ev = eq.linearisation.unwrap().eigenvalues;
            match reference {
                None => reference = Some(ev),
                Some(r) => assert_eq!(r, ev, "{name} {scheme:?}"),
            }
        }
    }
}

/// `stability = "march"` is the calm condition as it was before the eigenvalues: the march's
/// own verdict, no linearisation, and the same attitude and report as `equilibrium`'s
/// `running_attitude`.
#[test]
fn march_method_reproduces_the_running_attitude_and_its_verdict() {
    for name in PRESETS {
        let c = case(name, QuadratureKind::Uniform, 100, Method::March);
        let (eq, report, stab) = calm_condition(&c).unwrap();
        let ra = planing::equilibrium::running_attitude(
            &model_of(&c),
            c.numerics.integrator,
            c.numerics.dt_s,
            &PorpoisingSettings::default(),
        )
        .unwrap();
        assert_eq!(eq.attitude, ra.steady.attitude, "{name}");
        assert_eq!(stab, ra.porpoising, "{name}");
        assert_eq!(report.verdict, ra.porpoising.verdict, "{name}");
        assert_eq!(report.stable, ra.porpoising.verdict == Verdict::Settles);
        assert!(report.linearisation.is_none());
    }
}

/// Preset J at its design speed (V/√L 6) with the preset's 100 uniform strips: the one preset
/// where the two verdicts disagree, and `both` must say so. The linearised J is near neutral
/// there (the staircase of whole stations wetting at once leaves the fast mode's damping
/// within ±0.04 of zero, sign changing from one speed step to the next; docs/stability.md):
/// its least-damped mode must be near neutral for the march, `|ζ| ω_n T < ln 2` (a kick changes
/// by less than a factor 2 over the march's T = 20 s), and the march's sustained oscillation
/// must be a small limit cycle (pitch double amplitude below 1°, about the 0.2° kick), not a
/// growing porpoise. The deciding verdict is the eigenvalues' (stable).
#[test]
fn js_uniform_strip_disagreement_is_reported_and_is_a_near_neutral_limit_cycle() {
    const LIMIT_CYCLE_MAX_DEG: f64 = 1.0;
    let c = case("fridsma-j", QuadratureKind::Uniform, 100, Method::Both);
    let (_, eq, _) = calm_condition(&c).unwrap();
    assert_eq!(eq.verdicts_agree, Some(false), "{eq:?}");
    assert_eq!(eq.eigen_verdict, Some(EigenVerdict::Stable));
    assert_eq!(eq.march_verdict, Some(Verdict::Porpoises));
    assert!(eq.stable, "the eigenvalues decide");
    let l = eq.linearisation.unwrap();
    let least = l
        .modes()
        .filter(|m| m.oscillatory)
        .min_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio))
        .unwrap();
    let march_s = PorpoisingSettings::default().duration_s;
    assert!(
        least.damping_ratio.abs() * least.natural_frequency_rad_s * march_s
            < std::f64::consts::LN_2,
        "ζ {} at ω_n {} rad/s is not near neutral for a {march_s} s march",
        least.damping_ratio,
        least.natural_frequency_rad_s
    );
    assert!(
        eq.pitch_double_amplitude_deg > 0.0 && eq.pitch_double_amplitude_deg < LIMIT_CYCLE_MAX_DEG,
        "pitch double amplitude {}°",
        eq.pitch_double_amplitude_deg
    );
    // With smooth forces (Gauss) the same hull and speed porpoise by both verdicts.
    let g = case("fridsma-j", QuadratureKind::Gauss, 100, Method::Both);
    let (_, eg, _) = calm_condition(&g).unwrap();
    assert_eq!(eg.eigen_verdict, Some(EigenVerdict::Porpoising));
    assert_eq!(eg.verdicts_agree, Some(true));
}
