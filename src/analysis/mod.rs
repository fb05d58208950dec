//! Analysis of time histories. Filled in by the analysis work.
