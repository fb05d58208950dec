//! Placeholder until the integrator branch merges.
pub trait OdeSystem<const N: usize> {
    fn rhs(&mut self, t: f64, y: &[f64; N]) -> [f64; N];
}
