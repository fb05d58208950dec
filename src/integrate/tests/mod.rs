//! Tests of the integrators against closed-form reference problems.

mod adaptive;
mod counts;
mod estimates;
mod order;
mod reference_checks;
