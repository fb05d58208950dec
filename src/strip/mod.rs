//! Strip theory: one section's kinematics and forces ([`section`]), Garme's transom factor
//! ([`transom`]), the quadrature over stations ([`quadrature`]) and the force integrals
//! C_A … C_R ([`integrals`]); over uniform strips the integrals take a vectorised kernel
//! (`kernel.rs`, the same formulas station-parallel) on the widest instruction set the CPU has
//! (`simd.rs`, through [`crate::simd`]).

pub mod gauss_legendre;
pub mod integrals;
mod kernel;
pub mod pieces;
pub mod quadrature;
pub mod section;
mod simd;
pub mod transom;

pub use integrals::{ForceIntegrals, Needed, distribution, integrate, integrate_by_node};
pub use kernel::wave_elevation_m;
pub use pieces::GaussPieces;
pub use quadrature::{Quadrature, QuadratureChoice, UniformStrips};
pub use section::{SectionForces, Snapshot, section_forces};
pub use transom::TransomCorrection;
