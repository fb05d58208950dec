//! Time integrators. Filled in by the integrator work.
