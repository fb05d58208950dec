//! The 2×2 added-mass system (MODEL.md): the accelerations inside `m_a V̇` moved to the left,
//!
//! ```text
//! [ M + C_A cos²θ    −C_D cosθ ] [ z̈_G ]   [ R_z ]
//! [ −C_D cosθ       I_yy + C_N ] [ θ̈   ] = [ R_θ ]
//! ```
//!
//! symmetric, and positive definite because `C_A C_N ≥ C_D²` (Cauchy–Schwarz on the weight
//! C_tr m_a ≥ 0) and M, I_yy > 0. Solved by Cramer's rule.

/// A symmetric 2×2 matrix `[[a, b], [b, c]]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MassMatrix {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

impl MassMatrix {
    /// The matrix for mass M, inertia I_yy, the integrals C_A, C_D, C_N and cos θ.
    pub fn new(
        mass_kg: f64,
        inertia_kg_m2: f64,
        c_a: f64,
        c_d: f64,
        c_n: f64,
        cos_theta: f64,
    ) -> Self {
        Self {
            a: mass_kg + c_a * cos_theta * cos_theta,
            b: -c_d * cos_theta,
            c: inertia_kg_m2 + c_n,
        }
    }

    /// Determinant `ac − b²`.
    pub fn determinant(&self) -> f64 {
        self.a * self.c - self.b * self.b
    }

    /// Both leading principal minors positive.
    pub fn is_positive_definite(&self) -> bool {
        self.a > 0.0 && self.determinant() > 0.0
    }

    /// Solve `[[a, b], [b, c]] x = r` (Cramer's rule).
    #[inline]
    pub fn solve(&self, r: [f64; 2]) -> [f64; 2] {
        let det = self.determinant();
        [
            (r[0] * self.c - self.b * r[1]) / det,
            (self.a * r[1] - self.b * r[0]) / det,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_reproduces_the_right_hand_side() {
        let m = MassMatrix::new(7.4, 0.63, 3.0, -0.4, 0.2, 0.99);
        let x = m.solve([12.0, -3.0]);
        let r0 = m.a * x[0] + m.b * x[1];
        let r1 = m.b * x[0] + m.c * x[1];
        assert!((r0 - 12.0).abs() < 1e-12 && (r1 + 3.0).abs() < 1e-12);
    }
}
