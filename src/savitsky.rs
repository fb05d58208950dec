//! Savitsky (1964). Filled in by the Savitsky work.
