//! Dynamics: friction ([`friction`]), the 2×2 added-mass system ([`mass_matrix`]) and the
//! equations of motion as an ODE system ([`system`]).

pub mod friction;
pub mod mass_matrix;
pub mod system;

pub use mass_matrix::MassMatrix;
pub use system::{DEPTH, DEPTH_RATE, Evaluation, PITCH, PITCH_RATE, PlaningModel, State};
