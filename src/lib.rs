//! # planing
//!
//! Nonlinear time-domain simulation of a high-speed planing craft in the vertical plane
//! (heave and pitch), in calm water and head waves: Zarnick's (1978) strip-theory model as
//! extended by Kanyoo, Taunton & Blake. The physics and its conventions are stated in
//! `docs/model.md` (a copy of the project's MODEL.md) and `docs/conventions.md`.
//!
//! The crate is a pipeline; the arrows are the flow of data:
//!
//! ```text
//! hull → waves → strip (sections, quadrature, integrals C_A…C_R) → dynamics (2×2 solve,
//! friction, right-hand side) → integrate (fixed-step schemes, Dormand–Prince) → simulate
//! (march) → equilibrium (running attitude, porpoising) → stability (eigenvalues) → run (one
//! case end to end; hydrostatics at rest)
//! → analysis (statistics, spectra, steady state, RMSE) → studies (calm, rao, irregular, verify,
//! validate; sweep)
//! → io (case files, presets, CSV/JSON, plots, report)
//! ```
//!
//! It is not a strict layering. What each module uses of the others (`use crate::…` outside
//! its tests; `tests/consistency_module_uses.rs` holds this list to the tree):
//!
//! ```text
//! units:
//! water: units
//! hull: hermite
//! waves: simd
//! model:
//! strip: units hull waves model roots simd
//! dynamics: water hull waves model strip integrate
//! integrate:
//! roots:
//! hermite:
//! simd:
//! simulate: dynamics integrate hermite envelope
//! envelope: dynamics simulate equilibrium
//! equilibrium: waves dynamics integrate roots simulate envelope
//! stability: units waves strip dynamics integrate equilibrium run sweep calm io
//! run: units waves model strip dynamics simulate envelope equilibrium stability analysis io
//! hydrostatics: hull strip equilibrium run io
//! analysis:
//! savitsky: units hull dynamics io
//! sweep: waves integrate equilibrium run plausibility calm rao io
//! plausibility: units waves io
//! diagnostics: waves strip equilibrium run calm io
//! calm: units waves equilibrium stability run savitsky sweep reference io
//! rao: run sweep reference io
//! irregular: waves model integrate run analysis savitsky sweep rao reference io
//! verify: hull waves strip dynamics integrate simulate envelope equilibrium run analysis sweep io
//! validate: model integrate run savitsky sweep calm rao irregular reference io
//! reference: io
//! io: units water hull waves model strip integrate simulate equilibrium stability run analysis diagnostics
//! ```
//!
//! The uses against the flow, and why: `dynamics` implements `integrate::OdeSystem`, so the
//! integrators know nothing of the model; `envelope`, `simulate` and `equilibrium` share the
//! physical bounds (the march stops on them, the root search is kept inside them); `run` uses
//! `analysis` for its steady-state response; a case's input type is `io::case::Case`, which
//! every stage from `stability` on takes, and `io` writes every stage's results (summaries,
//! plots), so it uses them all; `stability` holds its own sweep (`stability::sweep`, over the
//! calm attitudes of `calm`, through `sweep`); `calm` judges porpoising with `stability` and
//! sets Savitsky and Fridsma's measured points (`reference`) beside the model; `sweep`'s
//! design sweeps run `calm` and `rao` points; `diagnostics` judges `run` results and shares
//! `calm`'s planing-speed limit; `savitsky` uses the one ITTC-57 line of `dynamics`;
//! `reference` and `plausibility` read `io`'s case types.
//!
//! | module | concept |
//! |---|---|
//! | [`units`] | unit conversions at the edges (knots, V/√L, beam Froude number) |
//! | [`water`] | density, viscosity, gravity |
//! | [`hull`] | hard-chine geometry (prism, Fridsma's bow, offsets tables) and mass properties |
//! | [`waves`] | calm water, regular linear deep-water head waves, the amplitude ramp, irregular head seas (spectra, records) |
//! | [`model`] | model options with MODEL.md's defaults |
//! | [`strip`] | one section's kinematics and forces, transom factor, quadratures, C_A…C_R |
//! | [`dynamics`] | friction, the 2×2 added-mass matrix, the equations of motion |
//! | [`integrate`] | PCE, PCA, RK4, RKM, RKF fixed-step; adaptive Dormand–Prince; reference problems |
//! | [`roots`] | bracketed scalar root finding |
//! | [`hermite`] | the cubic Hermite basis (pchip hull lines, the adaptive march's dense output) |
//! | [`simd`] | the instruction set the vectorised loops run on (baseline, AVX2, AVX-512F) |
//! | [`simulate`] | time marching with divergence checks (a hull out of the water flies on) |
//! | [`envelope`] | the physical bounds a run's results must stay inside |
//! | [`equilibrium`] | steady calm running attitude, its stability (porpoising) |
//! | [`stability`] | the linearised system there: eigenvalues, modes, stability derivatives, verdicts |
//! | [`run`] | one case end to end: rest, running attitude, wave run, steady response, flights |
//! | [`hydrostatics`] | the hull at rest (`planing hull`): volume, LCB, attitude, wetted lengths, lines |
//! | [`analysis`] | extrema, statistics, steady-state detection, phase, RMSE |
//! | [`savitsky`] | Savitsky (1964) empirical calm-water prediction; Savitsky & Brown (1976) impact accelerations in irregular seas |
//! | [`sweep`] | parallel runs with progress, a resumable journal, clean interruption, point status; design sweeps over case-file keys, shards, Slurm job arrays |
//! | [`plausibility`] | the case against the ranges of real planing craft; unit slips named |
//! | [`diagnostics`] | warnings for numerics or regimes that cannot work; steadiness required |
//! | [`calm`] | calm-water speed sweeps: model beside Savitsky, porpoising |
//! | [`rao`] | regular-wave sweeps over λ/L and H/B |
//! | [`irregular`] | irregular-sea studies over H_1/3 × T_p and seeds: statistics with standard errors, Savitsky & Brown (1976), Fridsma (1971), transfer functions |
//! | [`verify`] | convergence over sections, time step and integrator; sectional distributions |
//! | [`validate`] | the validation report against Fridsma, Zarnick and Savitsky; the fidelity study over model option sets |
//! | [`reference`](mod@reference) | embedded reference data with provenance |
//! | [`io`] | case files, presets, output files (one labelled `Dataset` behind netCDF and Python), plots |

pub mod analysis;
pub mod calm;
pub mod diagnostics;
pub mod dynamics;
pub mod envelope;
pub mod equilibrium;
pub mod hermite;
pub mod hull;
pub mod hydrostatics;
pub mod integrate;
pub mod io;
pub mod irregular;
pub mod model;
pub mod plausibility;
pub mod rao;
pub mod reference;
pub mod roots;
pub mod run;
pub mod savitsky;
pub mod simd;
pub mod simulate;
pub mod stability;
pub mod strip;
pub mod sweep;
pub mod units;
pub mod validate;
pub mod verify;
pub mod water;
pub mod waves;
