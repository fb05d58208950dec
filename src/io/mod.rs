//! Input and output: case files ([`case`]), presets ([`presets`]), result files ([`output`],
//! [`summary`]), plots ([`plot`]) and atomic writes ([`atomic`]).

pub mod atomic;
pub mod case;
pub mod output;
pub mod plot;
pub mod presets;
pub mod summary;
