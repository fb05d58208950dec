//! The names of the five fixed-step schemes, and of the adaptive Dormand–Prince pair, as case
//! files and the command line spell them.

use std::fmt;
use std::str::FromStr;

/// A fixed-step integration scheme (MODEL.md "Integrators").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Euler predictor, trapezoidal corrector (Heun's method).
    Pce,
    /// Adams–Bashforth 4 predictor, Adams–Moulton 4 corrector (PECE), started by RK4.
    Pca,
    /// Classical 4th-order Runge–Kutta.
    Rk4,
    /// Runge–Kutta–Merson, 5 stages, 4th-order solution.
    Rkm,
    /// Runge–Kutta–Fehlberg 4(5), 4th-order solution.
    Rkf,
    /// Dormand–Prince 5(4) (not one of the seed's five): a time march runs it with error
    /// control ([`crate::integrate::AdaptiveStepper`]); where a fixed step is required (the
    /// [`crate::integrate::FixedStepper`]) it is the 5th-order formula at that step.
    Dopri,
}

/// The allowed names, in [`Scheme::EVERY`] order, for error messages.
const ALLOWED_NAMES: &str = "pce, pca, rk4, rkm, rkf, dopri";

impl Scheme {
    /// The seed's five fixed-step schemes, in the order it lists them (without Dormand–Prince).
    pub const SEED: [Scheme; 5] = [
        Scheme::Pce,
        Scheme::Pca,
        Scheme::Rk4,
        Scheme::Rkm,
        Scheme::Rkf,
    ];

    /// Every scheme: the seed's five, then the adaptive Dormand–Prince pair.
    pub const EVERY: [Scheme; 6] = [
        Scheme::Pce,
        Scheme::Pca,
        Scheme::Rk4,
        Scheme::Rkm,
        Scheme::Rkf,
        Scheme::Dopri,
    ];

    /// True for the scheme a time march runs with step-size control.
    pub fn is_adaptive(self) -> bool {
        self == Scheme::Dopri
    }

    /// The lowercase name used in case files, on the command line and in output.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Pce => "pce",
            Scheme::Pca => "pca",
            Scheme::Rk4 => "rk4",
            Scheme::Rkm => "rkm",
            Scheme::Rkf => "rkf",
            Scheme::Dopri => "dopri",
        }
    }

    /// Nominal global order of accuracy: the global error falls as `dtᵖ`.
    pub fn order(self) -> u32 {
        match self {
            Scheme::Pce => 2,
            Scheme::Pca | Scheme::Rk4 | Scheme::Rkm | Scheme::Rkf => 4,
            Scheme::Dopri => 5,
        }
    }

    /// Right-hand-side evaluations per step in steady operation (PCA after its RK4 start-up;
    /// see [`crate::integrate::Pca`] for the start-up cost; Dormand–Prince at a fixed step,
    /// reusing its last stage as the next step's first, plus one at the start).
    pub fn rhs_evaluations_per_step(self) -> u32 {
        match self {
            Scheme::Pce | Scheme::Pca => 2,
            Scheme::Rk4 => 4,
            Scheme::Rkm => 5,
            Scheme::Rkf => 6,
            Scheme::Dopri => 6,
        }
    }
}

impl fmt::Display for Scheme {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A scheme name that is not one of [`Scheme::EVERY`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown integrator \"{name}\": allowed {allowed}", allowed = ALLOWED_NAMES)]
pub struct UnknownScheme {
    /// The name as given.
    pub name: String,
}

impl FromStr for Scheme {
    type Err = UnknownScheme;

    /// Parse a scheme name; ASCII case is ignored (`"RK4"` is `rk4`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Scheme::EVERY
            .into_iter()
            .find(|scheme| scheme.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| UnknownScheme { name: s.to_owned() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_round_trips_through_from_str_display_and_serde() {
        for scheme in Scheme::EVERY {
            assert_eq!(scheme.name().parse::<Scheme>().unwrap(), scheme);
            assert_eq!(scheme.to_string(), scheme.name());
            assert_eq!(
                scheme.name().to_uppercase().parse::<Scheme>().unwrap(),
                scheme
            );
            let json = serde_json::to_string(&scheme).unwrap();
            assert_eq!(json, format!("\"{}\"", scheme.name()));
            assert_eq!(serde_json::from_str::<Scheme>(&json).unwrap(), scheme);
        }
    }

    #[test]
    fn unknown_name_error_lists_the_allowed_names() {
        let err = "rk5".parse::<Scheme>().unwrap_err();
        assert_eq!(err.name, "rk5");
        assert_eq!(
            err.to_string(),
            "unknown integrator \"rk5\": allowed pce, pca, rk4, rkm, rkf, dopri"
        );
        let listed: Vec<&str> = Scheme::EVERY.iter().map(|s| s.name()).collect();
        assert_eq!(
            ALLOWED_NAMES,
            listed.join(", "),
            "message stays in step with EVERY"
        );
        assert_eq!(
            Scheme::EVERY[..5],
            Scheme::SEED,
            "EVERY is the seed's five, then dopri"
        );
    }

    #[test]
    fn nominal_orders_and_costs() {
        // MODEL.md: Heun is 2nd order, the other four are 4th order.
        let orders: Vec<u32> = Scheme::SEED.iter().map(|s| s.order()).collect();
        assert_eq!(orders, [2, 4, 4, 4, 4]);
        let costs: Vec<u32> = Scheme::SEED
            .iter()
            .map(|s| s.rhs_evaluations_per_step())
            .collect();
        assert_eq!(costs, [2, 2, 4, 5, 6]);
    }
}
