//! Input and output: case files ([`case`]), presets ([`presets`]), result files ([`output`],
//! [`summary`]; the labelled container [`dataset`] and its [`netcdf`] writer), plots ([`plot`]) and atomic writes ([`atomic`]).

pub mod atomic;
pub mod case;
pub mod dataset;
pub mod netcdf;
pub mod output;
pub mod plot;
pub mod presets;
pub mod summary;
