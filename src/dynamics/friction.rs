//! Skin friction (seed eq. 19; MODEL.md "Totals, friction"): `D = ½ ρ C_F S_w U0²` with the
//! ITTC-1957 line `C_F = 0.075/(log10 Re − 2)²` on `Re = U0 L_w / ν` (L_w the wetted keel
//! length), plus the roughness allowance ΔC_F. D acts along the keel, aft, at
//! `x_D = VCG − (B/4) tanβ` below G.

/// Below this Reynolds number the ITTC-1957 line is evaluated at this value: the line is a
/// turbulent-flow fit (it diverges at Re = 100), and a hull whose wetted length shrinks to a
/// few millimetres must not get an unbounded friction coefficient. 1e5 caps C_F at 0.0083.
///
/// The one low-Reynolds rule of the crate: the time-domain model and Savitsky's prediction
/// (`savitsky`, on `V_1 λ_w B / ν`) both use [`ittc57`], so at the same Reynolds number they
/// use the same C_F. (Savitsky's prediction used to stop with an error at Re ≤ 100 and to
/// extrapolate the line between 100 and 1e5; at the Fridsma models' Re ≈ 10⁶ nothing changes.)
pub const MIN_REYNOLDS: f64 = 1e5;

/// ITTC-1957 model–ship correlation line C_F(Re), with Re clamped below at [`MIN_REYNOLDS`].
pub fn ittc57(reynolds: f64) -> f64 {
    let l = reynolds.max(MIN_REYNOLDS).log10() - 2.0;
    0.075 / (l * l)
}

/// Friction drag D (N) along the keel for wetted area `s_w_m2`, wetted keel length `l_w_m`.
pub fn friction_drag_n(
    density_kg_m3: f64,
    kinematic_viscosity_m2_s: f64,
    speed_m_s: f64,
    s_w_m2: f64,
    l_w_m: f64,
    roughness_allowance: f64,
) -> f64 {
    if speed_m_s <= 0.0 || l_w_m <= 0.0 || s_w_m2 <= 0.0 {
        return 0.0;
    }
    let re = speed_m_s * l_w_m / kinematic_viscosity_m2_s;
    0.5 * density_kg_m3 * (ittc57(re) + roughness_allowance) * s_w_m2 * speed_m_s * speed_m_s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ittc_line_at_a_known_point() {
        // Re = 1e7: log10 Re − 2 = 5, C_F = 0.075/25 = 0.003 exactly.
        assert!((ittc57(1e7) - 0.003).abs() < 1e-15);
        assert_eq!(ittc57(10.0), ittc57(MIN_REYNOLDS));
    }

    #[test]
    fn no_speed_or_no_wetted_length_no_drag() {
        assert_eq!(friction_drag_n(1000.0, 1e-6, 0.0, 1.0, 1.0, 0.0), 0.0);
        assert_eq!(friction_drag_n(1000.0, 1e-6, 5.0, 0.0, 0.0, 0.0), 0.0);
        // ½ ρ C_F S U²: ρ 1000, Re = 5·2/1e-6 = 1e7 → C_F 0.003, S 1, U 5 → 37.5 N.
        assert!((friction_drag_n(1000.0, 1e-6, 5.0, 1.0, 2.0, 0.0) - 37.5).abs() < 1e-9);
    }
}
