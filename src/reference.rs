//! Reference data from outside the project (`data/`), embedded at compile time so that reports
//! are self-contained: Fridsma's (1969) measured regular-wave responses and calm running
//! condition of models A and B, and Zarnick's (1978) computed responses, each with the `#`
//! provenance header of its file kept verbatim.
//!
//! Normalisation is the files' (and the seed's): heave double amplitude / H, pitch double
//! amplitude / (2πH/λ), accelerations in g (Fridsma's: peak upward, averaged over cycles).

use crate::io::case::Case;
use crate::io::presets;
use serde::Serialize;

/// One embedded file: its name in `data/`, its full text.
struct Embedded {
    name: &'static str,
    text: &'static str,
}

/// The file `data/<name>`, embedded at build time.
macro_rules! embedded {
    ($name:literal) => {
        Embedded {
            name: $name,
            text: include_str!(concat!("../data/", $name)),
        }
    };
}

const FRIDSMA_WAVES: Embedded = embedded!("fridsma1969_regular_waves_A_B_Hb0.111.csv");
const ZARNICK_WAVES: Embedded = embedded!("zarnick1978_computed_A_B_Hb0.111.csv");
const FRIDSMA_CALM: Embedded = embedded!("fridsma1969_calm_water_A_B.csv");
const PARTICULARS: Embedded = embedded!("fridsma1969_model_particulars.csv");
const README: Embedded = embedded!("README.md");

/// Why the embedded data could not be read (a build with a damaged `data/` directory).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    #[error("reference file data/{file}, data row {row}: {message}")]
    Parse {
        file: &'static str,
        row: usize,
        message: String,
    },
}

/// Where a set of numbers came from: the file and its provenance header, verbatim.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Provenance {
    pub file: &'static str,
    /// The file's `#` header lines without the leading `# `.
    pub header: String,
}

/// A regular-wave response point: Fridsma's measurement or Zarnick's computation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WavePoint {
    /// Fridsma/Zarnick configuration letter ("A", "B").
    pub model: String,
    pub v_over_sqrt_l: f64,
    pub h_over_b: f64,
    pub lambda_over_l: f64,
    pub heave_rao: f64,
    pub pitch_rao: f64,
    /// Measured peak upward accelerations (g); none for Zarnick.
    pub cg_accel_g: Option<f64>,
    pub bow_accel_g: Option<f64>,
}

/// Fridsma's calm running condition at one speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CalmPoint {
    /// Fridsma's model letter.
    pub model: String,
    /// Speed V/√L (knots, feet).
    pub v_over_sqrt_l: f64,
    pub deadrise_deg: f64,
    pub trim_deg: f64,
    pub cg_rise_over_beam: f64,
    pub resistance_over_weight: f64,
}

/// All reference data used by `rao` and `validate`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReferenceData {
    pub fridsma_waves: Vec<WavePoint>,
    pub zarnick_waves: Vec<WavePoint>,
    pub fridsma_calm: Vec<CalmPoint>,
    /// Provenance of every file above, the particulars file and the data README.
    pub sources: Vec<Provenance>,
}

impl ReferenceData {
    /// Fridsma's measured points of `model` at wave height `h_over_b` (±[`H_OVER_B_MATCH`]).
    pub fn fridsma(&self, model: &str, h_over_b: f64) -> Vec<&WavePoint> {
        select(&self.fridsma_waves, model, h_over_b)
    }

    /// Zarnick's computed points of `model` at wave height `h_over_b`.
    pub fn zarnick(&self, model: &str, h_over_b: f64) -> Vec<&WavePoint> {
        select(&self.zarnick_waves, model, h_over_b)
    }
}

fn select<'a>(points: &'a [WavePoint], model: &str, h_over_b: f64) -> Vec<&'a WavePoint> {
    points
        .iter()
        .filter(|p| p.model == model && (p.h_over_b - h_over_b).abs() <= H_OVER_B_MATCH)
        .collect()
}

/// Wave heights within this of a data set's H/B count as that data set's (the data give 0.111;
/// the seed's figures label it 0.1).
pub const H_OVER_B_MATCH: f64 = 0.005;

/// The embedded reference data, parsed.
///
/// Errors: [`ReferenceError::Parse`] if an embedded file is malformed (never for this build's
/// files, which the tests parse).
pub fn reference_data() -> Result<ReferenceData, ReferenceError> {
    let waves = |e: &Embedded, with_accel: bool| -> Result<Vec<WavePoint>, ReferenceError> {
        rows(e)?
            .into_iter()
            .enumerate()
            .map(|(i, r)| {
                let num = |c: &str| field(e, i, &r, c);
                Ok(WavePoint {
                    model: text(e, i, &r, "model")?,
                    v_over_sqrt_l: num("V_over_sqrtL_kn_ft")?,
                    h_over_b: num("H_over_b")?,
                    lambda_over_l: num("lambda_over_L")?,
                    heave_rao: num("heave_h_over_H")?,
                    pitch_rao: num("pitch_ratio")?,
                    cg_accel_g: with_accel.then(|| num("cg_accel_g")).transpose()?,
                    bow_accel_g: with_accel.then(|| num("bow_accel_g")).transpose()?,
                })
            })
            .collect()
    };
    Ok(ReferenceData {
        fridsma_waves: waves(&FRIDSMA_WAVES, true)?,
        zarnick_waves: waves(&ZARNICK_WAVES, false)?,
        fridsma_calm: fridsma_calm()?,
        sources: [&FRIDSMA_WAVES, &ZARNICK_WAVES, &FRIDSMA_CALM, &PARTICULARS]
            .iter()
            .map(|e| Provenance {
                file: e.name,
                header: header(e.text),
            })
            .chain(std::iter::once(Provenance {
                file: README.name,
                header: README.text.to_owned(),
            }))
            .collect(),
    })
}

/// Fridsma's measured calm running condition of models A and B
/// (`data/fridsma1969_calm_water_A_B.csv`), one point per row.
///
/// Errors: [`ReferenceError::Parse`] if the embedded file is malformed (never for this build's
/// file, which the tests parse).
pub fn fridsma_calm() -> Result<Vec<CalmPoint>, ReferenceError> {
    let e = &FRIDSMA_CALM;
    rows(e)?
        .into_iter()
        .enumerate()
        .map(|(i, r)| {
            Ok(CalmPoint {
                model: text(e, i, &r, "model")?,
                v_over_sqrt_l: field(e, i, &r, "V_over_sqrtL_kn_ft")?,
                deadrise_deg: field(e, i, &r, "beta_deg")?,
                trim_deg: field(e, i, &r, "trim_deg")?,
                cg_rise_over_beam: field(e, i, &r, "cg_rise_over_b")?,
                resistance_over_weight: field(e, i, &r, "R_over_Delta")?,
            })
        })
        .collect()
}

/// The `#` lines at the top of a file, without the marker.
fn header(text: &str) -> String {
    text.lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').strip_prefix(' ').unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// One data row: (column name, value) pairs.
type Row = Vec<(String, String)>;

fn rows(e: &Embedded) -> Result<Vec<Row>, ReferenceError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(e.text.as_bytes());
    let names: Vec<String> = reader
        .headers()
        .map_err(|err| parse_err(e, 0, err.to_string()))?
        .iter()
        .map(str::to_owned)
        .collect();
    reader
        .records()
        .enumerate()
        .map(|(i, rec)| {
            let rec = rec.map_err(|err| parse_err(e, i + 1, err.to_string()))?;
            Ok(names
                .iter()
                .cloned()
                .zip(rec.iter().map(str::to_owned))
                .collect())
        })
        .collect()
}

fn parse_err(e: &Embedded, row: usize, message: String) -> ReferenceError {
    ReferenceError::Parse {
        file: e.name,
        row,
        message,
    }
}

fn text(e: &Embedded, i: usize, r: &Row, column: &str) -> Result<String, ReferenceError> {
    r.iter()
        .find(|(n, _)| n == column)
        .map(|(_, v)| v.clone())
        .ok_or_else(|| parse_err(e, i + 1, format!("no column {column}")))
}

fn field(e: &Embedded, i: usize, r: &Row, column: &str) -> Result<f64, ReferenceError> {
    let v = text(e, i, r, column)?;
    v.trim()
        .parse::<f64>()
        .map_err(|_| parse_err(e, i + 1, format!("{column} = {v:?} is not a number")))
}

/// Tolerances within which a case counts as one of Fridsma's models A/B: the data are for
/// β = 20°, L/B = 5, C_Δ = 0.608 at V/√L 4 (A) and 6 (B).
const DEADRISE_MATCH_DEG: f64 = 0.5;
const LENGTH_BEAM_MATCH: f64 = 0.1;
const LOAD_MATCH: f64 = 0.02;
const SPEED_MATCH: f64 = 0.1;

/// The letter of Fridsma's model whose data this case can be compared with ("A" or "B"), by
/// deadrise, length/beam, load coefficient and speed; `None` if neither matches.
pub fn data_model_for(case: &Case) -> Option<&'static str> {
    let h = &case.hull;
    let hull_matches = (h.deadrise_rad.to_degrees() - presets::R1275_DEADRISE_DEG).abs()
        <= DEADRISE_MATCH_DEG
        && (h.length_m / h.beam_m - presets::R1275_LENGTH_M / presets::R1275_BEAM_M).abs()
            <= LENGTH_BEAM_MATCH
        && (h.load_coefficient(case.water.density_kg_m3) - presets::R1275_LOAD_COEFFICIENT).abs()
            <= LOAD_MATCH;
    if !hull_matches {
        return None;
    }
    let v = case.v_over_sqrt_l();
    if (v - 4.0).abs() <= SPEED_MATCH {
        Some("A")
    } else if (v - 6.0).abs() <= SPEED_MATCH {
        Some("B")
    } else {
        None
    }
}

const FRIDSMA_1971: Embedded = Embedded {
    name: "fridsma1971_irregular_waves_mean_peak_accelerations.csv",
    text: include_str!("../data/fridsma1971_irregular_waves_mean_peak_accelerations.csv"),
};

/// One of Fridsma's (1971) irregular head-sea conditions: β 20°, L/b 5, C_Δ 0.600, and the
/// mean of all positive acceleration peaks he measured at the CG and the bow.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fridsma1971Point {
    /// His condition number.
    pub condition: u32,
    pub v_over_sqrt_l: f64,
    pub deadrise_deg: f64,
    pub length_over_beam: f64,
    pub load_coefficient: f64,
    /// Running trim he states (deg).
    pub trim_deg: f64,
    /// LCG aft of the stem over L.
    pub lcg_aft_of_stem_over_l: f64,
    pub significant_height_over_beam: f64,
    pub cg_mean_peak_g: f64,
    pub bow_mean_peak_g: f64,
}

/// Fridsma's (1971) five irregular-sea conditions and their provenance (the file's header; the
/// modal period of his spectrum is not in it).
pub fn fridsma_1971() -> Result<(Vec<Fridsma1971Point>, Provenance), ReferenceError> {
    let e = &FRIDSMA_1971;
    let points = rows(e)?
        .into_iter()
        .enumerate()
        .map(|(i, r)| {
            let num = |c: &str| field(e, i, &r, c);
            Ok(Fridsma1971Point {
                condition: num("condition")? as u32,
                v_over_sqrt_l: num("V_over_sqrtL_kn_ft")?,
                deadrise_deg: num("beta_deg")?,
                length_over_beam: num("L_over_b")?,
                load_coefficient: num("C_Delta")?,
                trim_deg: num("trim_deg")?,
                lcg_aft_of_stem_over_l: num("LCG_pct_L_aft_of_stem")? / 100.0,
                significant_height_over_beam: num("H13_over_b")?,
                cg_mean_peak_g: num("cg_mean_pos_peak_g")?,
                bow_mean_peak_g: num("bow_mean_pos_peak_g")?,
            })
        })
        .collect::<Result<Vec<_>, ReferenceError>>()?;
    Ok((
        points,
        Provenance {
            file: e.name,
            header: header(e.text),
        },
    ))
}

/// Tolerance on H_1/3/b within which a sea state counts as one of Fridsma's (1971).
pub const FRIDSMA_1971_HEIGHT_MATCH: f64 = 0.005;
/// Tolerance on the LCG (fraction of L aft of the stem) for a Fridsma (1971) condition.
const LCG_MATCH: f64 = 0.01;

/// Fridsma's (1971) condition this case in a sea of H_1/3/b `h13_over_b` can be compared with:
/// the same hull (β 20°, L/b 5, C_Δ 0.600 within the A/B tolerances), speed, LCG and height.
pub fn fridsma_1971_for(case: &Case, h13_over_b: f64) -> Option<Fridsma1971Point> {
    let (points, _) = fridsma_1971().ok()?;
    let h = &case.hull;
    let lcg_aft = 1.0 - h.lcg_from_transom_m / h.length_m;
    points.into_iter().find(|p| {
        (h.deadrise_rad.to_degrees() - p.deadrise_deg).abs() <= DEADRISE_MATCH_DEG
            && (h.length_m / h.beam_m - p.length_over_beam).abs() <= LENGTH_BEAM_MATCH
            && (h.load_coefficient(case.water.density_kg_m3) - p.load_coefficient).abs()
                <= LOAD_MATCH
            && (case.v_over_sqrt_l() - p.v_over_sqrt_l).abs() <= SPEED_MATCH
            && (lcg_aft - p.lcg_aft_of_stem_over_l).abs() <= LCG_MATCH
            && (h13_over_b - p.significant_height_over_beam).abs() <= FRIDSMA_1971_HEIGHT_MATCH
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::presets;

    #[test]
    fn embedded_files_parse_with_their_row_counts_and_provenance() {
        let d = reference_data().unwrap();
        // data/: Fridsma 5 rows for A and 6 for B; Zarnick the same λ/L; calm one row each.
        assert_eq!(d.fridsma("A", 0.111).len(), 5);
        assert_eq!(d.fridsma("B", 0.111).len(), 6);
        assert_eq!(d.zarnick("A", 0.111).len(), 5);
        assert_eq!(d.zarnick("B", 0.111).len(), 6);
        assert!(d.fridsma("A", 0.222).is_empty());
        assert_eq!(d.fridsma_calm.len(), 2);
        // Spot values copied from the files' rows (A λ/L 6; B λ/L 4; B calm).
        let a6 = d
            .fridsma("A", 0.111)
            .into_iter()
            .find(|p| p.lambda_over_l == 6.0);
        assert_eq!(a6.map(|p| (p.heave_rao, p.pitch_rao)), Some((1.04, 1.13)));
        let b4 = d
            .zarnick("B", 0.111)
            .into_iter()
            .find(|p| p.lambda_over_l == 4.0);
        assert_eq!(b4.map(|p| (p.heave_rao, p.cg_accel_g)), Some((1.78, None)));
        assert_eq!(d.fridsma_calm[1].resistance_over_weight, 0.206);
        assert_eq!(d.sources.len(), 5);
        assert!(
            d.sources[0]
                .header
                .contains("SOURCE: GitHub Ryu0523/rowbot_sim")
        );
        assert!(!d.sources[0].header.contains("model,"));
    }

    #[test]
    fn fridsma_1971_has_five_conditions_as_in_the_file() {
        let (p, prov) = fridsma_1971().unwrap();
        assert_eq!(p.len(), 5);
        // Rows copied from the file: condition 22 and condition 30.
        assert_eq!(
            (
                p[0].condition,
                p[0].significant_height_over_beam,
                p[0].cg_mean_peak_g,
                p[0].bow_mean_peak_g
            ),
            (22, 0.222, 0.45, 1.65)
        );
        assert_eq!(
            (p[4].condition, p[4].v_over_sqrt_l, p[4].bow_mean_peak_g),
            (30, 6.0, 5.33)
        );
        assert!((p[3].lcg_aft_of_stem_over_l - 0.64).abs() < 1e-12);
        assert!(prov.header.contains("modal period"));
    }

    #[test]
    fn presets_a_and_b_match_their_data_and_j_m_do_not() {
        let model = |name: &str| {
            let case = presets::preset(name).unwrap().resolve().unwrap();
            data_model_for(&case)
        };
        assert_eq!(model("fridsma-a"), Some("A"));
        assert_eq!(model("fridsma-b"), Some("B"));
        assert_eq!(model("fridsma-j"), None);
        assert_eq!(model("fridsma-m"), None);
    }
}
