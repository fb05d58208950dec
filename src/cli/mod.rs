//! Command-line definitions: one struct per subcommand, each with a short function that calls
//! the library.

pub mod case_args;
pub mod converge;
pub mod run;
pub mod sections;
pub mod study_args;

use clap::{Parser, Subcommand};

/// Planing-craft heave and pitch in calm water and head waves (Zarnick 1978 strip theory).
#[derive(Parser, Debug)]
#[command(name = "planing", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run one case: calm running attitude, then a time-marched run; writes history.csv and
    /// summary.json.
    Run(run::RunArgs),
    /// Convergence over integrators × sections × time steps against the finest run (seed
    /// Figs 5, 6, 10–12, Table 2); writes converge.csv, table2.md, converge_summary.json, plots.
    Converge(converge::ConvergeArgs),
    /// Sectional forces and added mass along the length at one instant (seed Figs 1, 9), the
    /// integrals C_A…C_R, and force convergence over sections (Figs 7–8).
    Sections(sections::SectionsArgs),
    /// List the built-in presets, or print one as a case file.
    Presets {
        /// Print this preset as TOML.
        name: Option<String>,
    },
}
