//! Gauss–Legendre nodes and weights on [−1, 1]: the n-point rule is exact for polynomials of
//! degree 2n − 1 (Abramowitz & Stegun 1964, 25.4.29). Nodes are the roots of the Legendre
//! polynomial P_n, found by Newton's method from Tricomi's estimate
//! `x_i ≈ cos(π (i − 1/4) / (n + 1/2))`, with P_n and P_n' from the three-term recurrence
//! `k P_k = (2k − 1) x P_{k−1} − (k − 1) P_{k−2}`; the weights are `w_i = 2 / ((1 − x_i²) P_n'(x_i)²)`.

use std::f64::consts::PI;

/// Most nodes a rule may have: far beyond what a smooth strip-theory integrand needs, and where
/// the Newton iteration above is still accurate to round-off.
pub const MAX_NODES: usize = 64;

/// `(P_n(x), P_n'(x))` by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    if n == 0 {
        return (1.0, 0.0);
    }
    // P_n'(x) = n (x P_n − P_{n−1}) / (x² − 1).
    let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, dp)
}

/// The n-point rule as `(nodes, weights)`, nodes ascending; `n` in 1..=[`MAX_NODES`] (clamped).
pub fn rule(n: usize) -> (Vec<f64>, Vec<f64>) {
    let n = n.clamp(1, MAX_NODES);
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        for _ in 0..100 {
            let (p, dp) = legendre(n, x);
            let dx = p / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, dp) = legendre(n, x);
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        nodes[i] = -x;
        weights[i] = w;
        nodes[n - 1 - i] = x;
        weights[n - 1 - i] = w;
    }
    if n % 2 == 1 {
        nodes[n / 2] = 0.0;
    }
    (nodes, weights)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sums of up to 64 terms of order 1: a few hundred ulps.
    const ROUND_OFF: f64 = 1e-13;

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        // ∫_{−1}^{1} x^k dx = 2/(k+1) for even k, 0 for odd k.
        for n in [1, 2, 3, 5, 8, 13, 20, 40, 64] {
            let (x, w) = rule(n);
            assert!(x.windows(2).all(|p| p[0] < p[1]), "n = {n}: nodes ascend");
            for k in 0..2 * n {
                let exact = if k % 2 == 0 {
                    2.0 / (k as f64 + 1.0)
                } else {
                    0.0
                };
                let got: f64 = x
                    .iter()
                    .zip(&w)
                    .map(|(xi, wi)| wi * xi.powi(k as i32))
                    .sum();
                assert!(
                    (got - exact).abs() < ROUND_OFF,
                    "n = {n}, degree {k}: {got} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn two_point_rule_is_the_closed_form() {
        // n = 2: nodes ±1/√3, weights 1 (A&S Table 25.4).
        let (x, w) = rule(2);
        assert!((x[1] - 1.0 / 3f64.sqrt()).abs() < ROUND_OFF);
        assert!((w[0] - 1.0).abs() < ROUND_OFF && (w[1] - 1.0).abs() < ROUND_OFF);
    }
}
