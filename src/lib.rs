//! # planing
//!
//! Nonlinear time-domain simulation of a high-speed planing craft in the vertical plane
//! (heave and pitch), in calm water and head waves: Zarnick's (1978) strip-theory model as
//! extended by Kanyoo, Taunton & Blake. The physics and its conventions are stated in
//! `docs/model.md` (a copy of the project's MODEL.md) and `docs/conventions.md`.
//!
//! The crate is a pipeline; each stage depends only on the ones before it:
//!
//! ```text
//! hull → waves → strip (sections, quadrature, integrals C_A…C_R) → dynamics (2×2 solve,
//! friction, right-hand side) → integrate (five fixed-step schemes) → equilibrium / simulate
//! → analysis (statistics, RAO, convergence) → io (case files, presets, CSV/JSON, plots)
//! ```
//!
//! | module | concept |
//! |---|---|
//! | [`units`] | unit conversions at the edges (degrees, knots, V/√L) |
//! | [`hull`] | prismatic hard-chine geometry and mass properties |
//! | [`waves`] | calm water and regular linear deep-water head waves |
//! | [`strip`] | one section's kinematics and forces, station quadrature, force integrals |
//! | [`dynamics`] | model options, friction, the added-mass matrix, the state derivative |
//! | [`integrate`] | PCE, PCA, RK4, RKM, RKF behind one stepper |
//! | [`equilibrium`] | steady calm-water running attitude and its stability |
//! | [`simulate`] | a time-marched run: ramp, history, divergence checks |
//! | [`savitsky`] | Savitsky (1964) empirical calm-water prediction |
//! | [`analysis`] | peaks, statistics, steady state, RMSE |
//! | [`calm`] | calm-water speed sweeps: model beside Savitsky, porpoising |
//! | [`io`] | case files, presets, output files, plots |
//! | [`reference`] | embedded reference data (Fridsma 1969, Zarnick 1978) with provenance |
//! | [`rao`] | regular-wave sweeps over λ/L and H/B (RAOs, phases, accelerations) |
//! | [`validate`] | the validation report: calm water and regular waves against data |
//! | [`verify`] | convergence over sections, time step and integrator; sectional distributions |

pub mod analysis;
pub mod calm;
pub mod dynamics;
pub mod equilibrium;
pub mod hull;
pub mod integrate;
pub mod io;
pub mod model;
pub mod rao;
pub mod reference;
pub mod roots;
pub mod run;
pub mod savitsky;
pub mod simulate;
pub mod strip;
pub mod sweep;
pub mod units;
pub mod validate;
pub mod verify;
pub mod water;
pub mod waves;
