//! Unit conversions used only at the edges (input and output). Inside the crate everything is
//! SI with angles in radians; degrees go through `f64::to_radians`/`to_degrees`; these helpers turn knots, the beam Froude number and Fridsma's
//! speed–length ratio V/√L (V in knots, L in feet) into SI and back.

/// One international knot in m/s.
pub const KNOT_M_S: f64 = 1852.0 / 3600.0;
/// One international foot in metres.
pub const FOOT_M: f64 = 0.3048;
/// Standard gravity, m/s² (the default; a case may set its own).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// Speed in m/s from Fridsma's speed–length ratio V/√L (V in knots, L in feet).
pub fn speed_from_v_over_sqrt_l(v_over_sqrt_l: f64, length_m: f64) -> f64 {
    v_over_sqrt_l * (length_m / FOOT_M).sqrt() * KNOT_M_S
}

/// Fridsma's speed–length ratio V/√L (knots/√feet) from a speed in m/s.
pub fn v_over_sqrt_l_from_speed(speed_m_s: f64, length_m: f64) -> f64 {
    speed_m_s / KNOT_M_S / (length_m / FOOT_M).sqrt()
}

/// Speed in m/s from the beam Froude number C_v = U/√(gB).
pub fn speed_from_beam_froude(beam_froude: f64, beam_m: f64, gravity_m_s2: f64) -> f64 {
    beam_froude * (gravity_m_s2 * beam_m).sqrt()
}

/// Beam Froude number C_v = U/√(gB) (Savitsky's speed coefficient; Garme's C_v in C_tr).
pub fn beam_froude(speed_m_s: f64, beam_m: f64, gravity_m_s2: f64) -> f64 {
    speed_m_s / (gravity_m_s2 * beam_m).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Conversions are exact inverses up to round-off.
    const ROUND_OFF: f64 = 1e-12;

    #[test]
    fn fridsma_speed_length_ratio_round_trips() {
        // MODEL.md: V/√L = 4 is about 4.0 m/s for the 1.15 m model.
        let v = speed_from_v_over_sqrt_l(4.0, 1.15);
        assert!((v - 3.997).abs() < 0.005, "V/√L 4 on 1.15 m is {v} m/s");
        assert!((v_over_sqrt_l_from_speed(v, 1.15) - 4.0).abs() < ROUND_OFF);
    }

    #[test]
    fn beam_froude_round_trips() {
        let u = speed_from_beam_froude(2.5, 0.23, 9.81);
        assert!((beam_froude(u, 0.23, 9.81) - 2.5).abs() < ROUND_OFF);
    }
}
