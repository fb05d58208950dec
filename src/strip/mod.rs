//! Strip theory: one section's kinematics and forces ([`section`]), Garme's transom factor
//! ([`transom`]), the quadrature over stations ([`quadrature`]) and the force integrals
//! C_A … C_R ([`integrals`]).

pub mod gauss_legendre;
pub mod integrals;
pub mod pieces;
pub mod quadrature;
pub mod section;
pub mod transom;

pub use integrals::{ForceIntegrals, distribution, integrate};
pub use pieces::GaussPieces;
pub use quadrature::{Quadrature, QuadratureChoice, UniformStrips};
pub use section::{Instant, SectionForces, section_forces};
pub use transom::TransomCorrection;
