//! Presets: the Fridsma (1969) prismatic models as the seed simulates them (its Table 1,
//! "identical to that used by Zarnick (1978)"): ∇ = 0.0074 m³, L = 1.15 m, B = 0.23 m,
//! VCG = 0.06 m, with per-model speed, deadrise, LCG and gyradius (MODEL.md's table).

use super::case::{CaseError, CaseFile, HullSpec, NumericsSpec, SpeedSpec, WaveKind, WaveSpec};
use crate::model::ModelOptions;
use crate::water::Water;

/// One row of the seed's Table 1.
struct Row {
    name: &'static str,
    v_over_sqrt_l: f64,
    deadrise_deg: f64,
    lcg_from_transom_m: f64,
    gyradius_m: f64,
}

const TABLE_1: [Row; 4] = [
    Row {
        name: "fridsma-a",
        v_over_sqrt_l: 4.0,
        deadrise_deg: 20.0,
        lcg_from_transom_m: 0.44,
        gyradius_m: 0.29235,
    },
    Row {
        name: "fridsma-b",
        v_over_sqrt_l: 6.0,
        deadrise_deg: 20.0,
        lcg_from_transom_m: 0.44,
        gyradius_m: 0.29235,
    },
    Row {
        name: "fridsma-j",
        v_over_sqrt_l: 6.0,
        deadrise_deg: 10.0,
        lcg_from_transom_m: 0.37,
        gyradius_m: 0.3013,
    },
    Row {
        name: "fridsma-m",
        v_over_sqrt_l: 6.0,
        deadrise_deg: 30.0,
        lcg_from_transom_m: 0.45,
        gyradius_m: 0.2852,
    },
];

/// Names of all presets.
pub fn names() -> Vec<&'static str> {
    TABLE_1.iter().map(|r| r.name).collect()
}

/// The preset case file `name` (calm water, default numerics and model).
pub fn preset(name: &str) -> Result<CaseFile, CaseError> {
    let row = TABLE_1
        .iter()
        .find(|r| r.name == name)
        .ok_or_else(|| CaseError::UnknownPreset {
            name: name.to_owned(),
            allowed: names().join(", "),
        })?;
    Ok(CaseFile {
        name: Some(row.name.to_owned()),
        hull: HullSpec {
            length_m: 1.15,
            beam_m: 0.23,
            deadrise_deg: row.deadrise_deg,
            lcg_from_transom_m: row.lcg_from_transom_m,
            vcg_m: 0.06,
            mass_kg: None,
            displacement_m3: Some(0.0074),
            gyradius_m: row.gyradius_m,
        },
        speed: SpeedSpec {
            v_over_sqrt_l: Some(row.v_over_sqrt_l),
            ..SpeedSpec::default()
        },
        water: Water::default(),
        wave: None,
        numerics: NumericsSpec::default(),
        model: ModelOptions::default(),
    })
}

/// A regular head wave given as H/B and λ/L, as Fridsma's and the seed's tables give it.
pub fn regular_wave(height_over_beam: f64, length_over_hull: f64) -> WaveSpec {
    WaveSpec {
        kind: WaveKind::Regular,
        height_m: None,
        height_over_beam: Some(height_over_beam),
        length_m: None,
        length_over_hull: Some(length_over_hull),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_resolves_with_the_table_1_load() {
        for name in names() {
            let case = preset(name).unwrap().resolve().unwrap();
            // C_Δ = ∇/B³ = 0.0074/0.23³ = 0.608 (MODEL.md), independent of density.
            let c_delta = case.hull.load_coefficient(case.water.density_kg_m3);
            assert!((c_delta - 0.608).abs() < 0.001, "{name}: C_Δ {c_delta}");
        }
        assert!(matches!(
            preset("fridsma-x"),
            Err(CaseError::UnknownPreset { .. })
        ));
    }
}
