//! Hulls given by their lines (MODEL.md, "Hull geometry from an offsets table"): the prism given
//! as an offsets table is the prism; Fridsma's bow given as a table is Fridsma's bow; and on a
//! warped hull the Gauss pieces that break at the table's stations agree with very fine uniform
//! strips.

use planing::dynamics::PlaningModel;
use planing::equilibrium::steady_attitude;
use planing::io::case::{Case, CaseFile, QuadratureKind, not_given};
use planing::io::presets;
use planing::run::{model_of, run_case};
use planing::strip::QuadratureChoice;
use std::path::{Path, PathBuf};

const HEADER: &str = "x_from_transom_m,keel_height_m,chine_half_beam_m,chine_height_m\n";

/// The prism's results through the table path differ from the prism path's by round-off in
/// the deadrise (atan2 of the table's rise over its half-beam, then degrees and back) and in
/// the order of a few operations of the section formulas; the runs are periodic and damped,
/// so round-off does not grow: 1e-9 relative, as the issue asks.
const SAME_HULL_REL: f64 = 1e-9;
/// A 30-row table of Fridsma's bow against its closed form: pchip through 29 stations of the
/// bow, clustered towards the stem where √(1 − s²) turns fastest, misses the quarter ellipse
/// by well under 0.1 % of the beam; the issue allows 1 % on the RAOs at λ/L = 3.
const TABLE_VS_CLOSED_FORM_REL: f64 = 0.01;
/// Gauss pieces (8 nodes each, breaking at every station of the table, keel entry and chine
/// wetting) against 5000 uniform strips: the strips' own error is O(1/N) at the chine-wetting
/// jump (≈ 2e-4 of the force), so 0.1 % of the total force, as the issue asks.
const GAUSS_VS_STRIPS_REL: f64 = 1e-3;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `preset` with its hull from `offsets` (length, beam and deadrise left to the table), in
/// Fridsma's wave λ/L = 3, H/B = 0.111, with `quadrature`.
fn from_table(preset: &str, offsets: &Path, quadrature: QuadratureKind) -> Case {
    let mut f = presets::preset(preset).unwrap();
    f.hull.offsets = Some(offsets.to_owned());
    f.hull.bow = None;
    f.hull.length_m = not_given();
    f.hull.beam_m = not_given();
    f.hull.deadrise_deg = not_given();
    in_wave(f, quadrature)
}

fn in_wave(mut f: CaseFile, quadrature: QuadratureKind) -> Case {
    f.wave = Some(presets::regular_wave(0.111, 3.0));
    f.numerics.quadrature = quadrature;
    f.numerics.nodes_per_piece = 8;
    f.resolve().unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Calm trim (deg), heave and pitch RAO of `case`.
fn trim_and_raos(case: &Case) -> [f64; 3] {
    let r = run_case(case).unwrap();
    let resp = r.response.expect("a wave run has a response");
    [r.equilibrium.trim_deg, resp.heave_rao, resp.pitch_rao]
}

#[test]
fn prism_given_as_offsets_is_the_prism() {
    // Model B's prism: B = 0.23 m, β = 20°, h_c = (B/2) tanβ, keel on the baseline.
    let dir = tempfile::tempdir().unwrap();
    let hc = 0.115 * 20f64.to_radians().tan();
    let table = write(
        dir.path(),
        "prism.csv",
        &format!("{HEADER}0,0,0.115,{hc:.17}\n1.15,0,0.115,{hc:.17}\n"),
    );
    for quadrature in [QuadratureKind::Uniform, QuadratureKind::Gauss] {
        let prism = in_wave(presets::preset("fridsma-b").unwrap(), quadrature);
        let lines = from_table("fridsma-b", &table, quadrature);
        assert_eq!(lines.lines.kind(), "offsets");
        let (a, b) = (trim_and_raos(&prism), trim_and_raos(&lines));
        for (what, (x, y)) in ["calm trim", "heave RAO", "pitch RAO"]
            .iter()
            .zip(a.iter().zip(&b))
        {
            assert!(
                rel(*y, *x) < SAME_HULL_REL,
                "{quadrature:?} {what}: prism {x}, as offsets {y}"
            );
        }
    }
}

/// Fridsma's bow (MODEL.md) as a table of `n_bow` stations from the start of the bow to the
/// stem, plus the transom.
fn fridsma_table(length_m: f64, beam_m: f64, deadrise_deg: f64, n_bow: usize) -> String {
    let t = deadrise_deg.to_radians().tan();
    let mut s = String::from(HEADER);
    let row =
        |xi: f64, zk: f64, yc: f64| format!("{xi:.15},{zk:.15},{yc:.15},{:.15}\n", zk + yc * t);
    s += &row(0.0, 0.0, 0.5 * beam_m);
    for i in 0..n_bow {
        // Stations clustered at the stem: s = sin(π/2 · i/(n − 1)).
        let u = (std::f64::consts::FRAC_PI_2 * i as f64 / (n_bow - 1) as f64).sin();
        let r = (1.0 - u * u).max(0.0).sqrt();
        let xi = if i + 1 == n_bow {
            length_m
        } else {
            length_m - beam_m + u * beam_m
        };
        s += &row(xi, beam_m / 16.0 * (1.0 - r), 0.5 * beam_m * r);
    }
    s
}

#[test]
fn fridsma_bow_as_a_30_row_table_matches_its_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let f = presets::preset("fridsma-b-r1275").unwrap();
    let (l, b) = (f.hull.length_m, f.hull.beam_m);
    let text = fridsma_table(l, b, 20.0, 29);
    assert_eq!(text.lines().count(), 1 + 30, "header and 30 rows");
    let table = write(dir.path(), "fridsma-bow.csv", &text);
    let closed = in_wave(f, QuadratureKind::Uniform);
    assert_eq!(closed.lines.kind(), "fridsma-bow");
    let tabled = from_table("fridsma-b-r1275", &table, QuadratureKind::Uniform);
    let (a, c) = (trim_and_raos(&closed), trim_and_raos(&tabled));
    for (what, (x, y)) in ["calm trim", "heave RAO", "pitch RAO"]
        .iter()
        .zip(a.iter().zip(&c))
    {
        assert!(
            rel(*y, *x) < TABLE_VS_CLOSED_FORM_REL,
            "{what}: closed form {x}, 30-row table {y}"
        );
    }
}

#[test]
fn gauss_pieces_match_5000_strips_on_the_warped_example_in_waves() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/patrol-11m.toml");
    let case = CaseFile::read(&path).unwrap().resolve().unwrap();
    assert_eq!(case.lines.kind(), "offsets");
    let with = |choice: QuadratureChoice| {
        let mut c = case.clone();
        c.numerics.quadrature = choice;
        model_of(&c)
    };
    let gauss = with(QuadratureChoice::Gauss { nodes_per_piece: 8 });
    let strips = with(QuadratureChoice::Uniform { sections: 5000 });
    let eq = steady_attitude(&gauss).unwrap().attitude;
    let period = case
        .wave
        .regular()
        .unwrap()
        .encounter_period_s(case.speed_m_s);
    let total = |m: &PlaningModel, t: f64, y: &[f64; 4]| {
        let e = m.evaluate(t, y);
        let ct = y[1].cos();
        let f = ct * (e.f_h_n + e.integrals.f_cfd_n) + e.integrals.f_b_n;
        let mo = e.m_h_n_m + e.integrals.m_cfd_n_m + e.integrals.m_b_n_m;
        (f, mo)
    };
    for i in 0..12 {
        let phase = std::f64::consts::TAU * i as f64 / 12.0;
        let t = case.numerics.ramp_s + period * i as f64 / 12.0;
        let y = [
            eq.depth_m + 0.05 * phase.sin(),
            eq.trim_rad + 0.01 * phase.cos(),
            0.3 * phase.cos(),
            0.05 * phase.sin(),
        ];
        let (fg, mg) = total(&gauss, t, &y);
        let (fs, ms) = total(&strips, t, &y);
        assert!(
            (fg - fs).abs() <= GAUSS_VS_STRIPS_REL * fs.abs(),
            "force at {i}/12 of the period: Gauss {fg} N, 5000 strips {fs} N"
        );
        // The moment to the same fraction of force × length.
        assert!(
            (mg - ms).abs() <= GAUSS_VS_STRIPS_REL * fs.abs() * case.hull.length_m,
            "moment at {i}/12: Gauss {mg} N m, 5000 strips {ms} N m"
        );
    }
}
