//! Water properties. Defaults: fresh water at 15 °C (ITTC 2011 tables), as in Fridsma's tank.

use serde::{Deserialize, Serialize};

/// Density, kinematic viscosity and gravity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Water {
    /// ρ (kg/m³).
    pub density_kg_m3: f64,
    /// ν (m²/s).
    pub kinematic_viscosity_m2_s: f64,
    /// g (m/s²).
    pub gravity_m_s2: f64,
}

impl Default for Water {
    fn default() -> Self {
        Self {
            density_kg_m3: 999.1,
            kinematic_viscosity_m2_s: 1.1386e-6,
            gravity_m_s2: crate::units::STANDARD_GRAVITY_M_S2,
        }
    }
}
