//! Garme's (2005) near-transom correction (seed eq. 9):
//! `C_tr(x') = tanh( 2.5 (x' − x'_tr) / (0.34 B C_v) )`, with the beam Froude number
//! `C_v = U0/√(gB)`. It depends only on x' and U0, so a run computes it once per station.

/// The correction for one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransomCorrection {
    transom_x_m: f64,
    /// `0.34 B C_v / 2.5` (m); zero means no correction.
    length_scale_m: f64,
}

impl TransomCorrection {
    /// The correction for a hull of beam `beam_m` with its transom at `transom_x_m`, at speed
    /// `speed_m_s`. Disabled (C_tr ≡ 1) when `enabled` is false or the hull is at rest, where
    /// there is no transom flow to separate.
    pub fn new(
        enabled: bool,
        transom_x_m: f64,
        beam_m: f64,
        speed_m_s: f64,
        gravity_m_s2: f64,
    ) -> Self {
        let cv = crate::units::beam_froude(speed_m_s, beam_m, gravity_m_s2);
        let length_scale_m = if enabled && cv > 0.0 {
            0.34 * beam_m * cv / 2.5
        } else {
            0.0
        };
        Self {
            transom_x_m,
            length_scale_m,
        }
    }

    /// C_tr at body station x'.
    #[inline]
    pub fn at(&self, x_m: f64) -> f64 {
        if self.length_scale_m > 0.0 {
            ((x_m - self.transom_x_m) / self.length_scale_m).tanh()
        } else {
            1.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_at_transom_and_one_far_forward() {
        let c = TransomCorrection::new(true, -0.44, 0.23, 6.0, 9.81);
        assert_eq!(c.at(-0.44), 0.0);
        assert!(c.at(0.7) > 0.999_999);
        let off = TransomCorrection::new(true, -0.44, 0.23, 0.0, 9.81);
        assert_eq!(
            off.at(-0.44),
            1.0,
            "at rest no correction and no division by zero"
        );
    }
}
