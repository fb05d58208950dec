//! Input and output: case files, presets, result files, plots.

pub mod atomic;
pub mod plot;
