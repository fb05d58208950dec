//! Waves: calm water, regular linear deep-water head waves (MODEL.md, "Waves") and
//! long-crested irregular head seas (`irregular.rs`, spectra in `spectrum.rs`; MODEL.md,
//! "Irregular head seas"). `sincos.rs` is the branch-free `sin_cos` the irregular sums use;
//! `chebyshev.rs` the sea along the keel as a Chebyshev series per instant (the kernel's fast path).
//!
//! Amplitude a = H/2, wavelength λ, k = 2π/λ, ω = √(g k); the waves run toward −x (head seas), so
//! a craft at speed U0 meets them at `ω_e = ω + k U0`. Elevation, upward:
//! `ζ(x,t) = a cos(kx + ωt)`; vertical orbital velocity at the undisturbed surface, positive
//! **down** (Zarnick): `w_w = a ω sin(kx + ωt)`.
//!
//! A wave run ramps the amplitude in, `a(t) = r(t) a` with `r = ½(1 − cos(π t / T_r))` for
//! `t < T_r` and 1 after, so that the start from the calm running attitude does not excite a
//! transient. `ζ_t` includes the ramp's own rate so that the immersion rate stays the time
//! derivative of the immersion.

pub mod chebyshev;
pub mod irregular;
pub mod sincos;
pub mod spectrum;

pub use irregular::IrregularSea;
pub use spectrum::Spectrum;

use serde::Serialize;
use std::f64::consts::PI;
use std::sync::Arc;

/// A regular linear deep-water wave travelling toward −x.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RegularWave {
    /// Amplitude a = H/2 (m).
    pub amplitude_m: f64,
    /// Wavelength λ (m).
    pub length_m: f64,
    /// Wavenumber k = 2π/λ (rad/m).
    pub wavenumber_rad_m: f64,
    /// Circular frequency ω = √(g k) (rad/s).
    pub frequency_rad_s: f64,
}

impl RegularWave {
    /// The deep-water wave of height `height_m` (crest to trough) and length `length_m`.
    pub fn new(height_m: f64, length_m: f64, gravity_m_s2: f64) -> Self {
        let k = 2.0 * PI / length_m;
        Self {
            amplitude_m: 0.5 * height_m,
            length_m,
            wavenumber_rad_m: k,
            frequency_rad_s: (gravity_m_s2 * k).sqrt(),
        }
    }

    /// Wave height H = 2a (m).
    pub fn height_m(&self) -> f64 {
        2.0 * self.amplitude_m
    }

    /// Steepness H/λ.
    pub fn steepness(&self) -> f64 {
        self.height_m() / self.length_m
    }

    /// Encounter frequency `ω_e = ω + k U0` (rad/s) in head seas at forward speed U0.
    pub fn encounter_frequency_rad_s(&self, speed_m_s: f64) -> f64 {
        self.frequency_rad_s + self.wavenumber_rad_m * speed_m_s
    }

    /// Encounter period `T_e = 2π/ω_e` (s).
    pub fn encounter_period_s(&self, speed_m_s: f64) -> f64 {
        2.0 * PI / self.encounter_frequency_rad_s(speed_m_s)
    }
}

/// The sea a run is in.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Wave {
    /// Calm water, a = 0.
    Calm,
    /// A regular head wave.
    Regular(RegularWave),
    /// A long-crested irregular head sea (shared: its components are read-only).
    Irregular(Arc<IrregularSea>),
}

/// Surface elevation and orbital velocity at one earth point and instant, with the partial
/// derivatives the section kinematics need. Elevation is upward, orbital velocity downward.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WavePoint {
    /// ζ (m), upward.
    pub elevation_m: f64,
    /// ∂ζ/∂x.
    pub elevation_dx: f64,
    /// ∂ζ/∂t (m/s).
    pub elevation_dt_m_s: f64,
    /// w_w (m/s), downward.
    pub orbital_velocity_m_s: f64,
    /// ∂w_w/∂x (1/s).
    pub orbital_velocity_dx: f64,
    /// ∂w_w/∂t (m/s²).
    pub orbital_velocity_dt: f64,
}

/// The amplitude ramp r(t) and its rate: `r = ½(1 − cos(π t/T_r))` for `0 ≤ t < T_r`, else 1.
/// A non-positive `ramp_s` means no ramp.
pub fn ramp(t_s: f64, ramp_s: f64) -> (f64, f64) {
    if ramp_s <= 0.0 || t_s >= ramp_s {
        (1.0, 0.0)
    } else if t_s <= 0.0 {
        (0.0, 0.0)
    } else {
        let w = PI / ramp_s;
        (0.5 * (1.0 - (w * t_s).cos()), 0.5 * w * (w * t_s).sin())
    }
}

impl Wave {
    /// The wave's kinematics at earth position `x_m` and time `t_s`, with the amplitude scaled
    /// by the ramp `(r, ṙ)`.
    pub fn at(&self, x_m: f64, t_s: f64, ramp: (f64, f64)) -> WavePoint {
        match self {
            Wave::Calm => WavePoint::default(),
            Wave::Regular(w) => {
                let (r, r_dot) = ramp;
                let k = w.wavenumber_rad_m;
                let om = w.frequency_rad_s;
                let (s, c) = (k * x_m + om * t_s).sin_cos();
                let a = r * w.amplitude_m;
                WavePoint {
                    elevation_m: a * c,
                    elevation_dx: -a * k * s,
                    elevation_dt_m_s: -a * om * s + r_dot * w.amplitude_m * c,
                    orbital_velocity_m_s: a * om * s,
                    orbital_velocity_dx: a * om * k * c,
                    orbital_velocity_dt: a * om * om * c + r_dot * w.amplitude_m * om * s,
                }
            }
            Wave::Irregular(sea) => {
                let (r, r_dot) = ramp;
                let [z, zx, ww, wx, wt] = sea.sums_at(x_m, t_s);
                WavePoint {
                    elevation_m: r * z,
                    elevation_dx: r * zx,
                    elevation_dt_m_s: -r * ww + r_dot * z,
                    orbital_velocity_m_s: r * ww,
                    orbital_velocity_dx: r * wx,
                    orbital_velocity_dt: r * wt + r_dot * ww,
                }
            }
        }
    }

    /// The elevation ζ (m, up) at `(x, t)` with the ramp `(r, ṙ)`: [`Self::at`]'s, for an
    /// irregular sea from [`IrregularSea::elevation_at`] (the same to round-off, at a fifth of
    /// the cost: the observer's record at G).
    pub fn elevation_at(&self, x_m: f64, t_s: f64, ramp: (f64, f64)) -> f64 {
        match self {
            Wave::Calm | Wave::Regular(_) => self.at(x_m, t_s, ramp).elevation_m,
            Wave::Irregular(sea) => ramp.0 * sea.elevation_at(x_m, t_s),
        }
    }

    /// The regular wave, if any.
    pub fn regular(&self) -> Option<&RegularWave> {
        match self {
            Wave::Calm | Wave::Irregular(_) => None,
            Wave::Regular(w) => Some(w),
        }
    }

    /// The irregular sea, if any.
    pub fn irregular(&self) -> Option<&IrregularSea> {
        match self {
            Wave::Irregular(s) => Some(s),
            _ => None,
        }
    }

    /// The shortest wavelength in the sea (m), `None` in calm water.
    pub fn shortest_wavelength_m(&self) -> Option<f64> {
        match self {
            Wave::Calm => None,
            Wave::Regular(w) => Some(w.length_m),
            Wave::Irregular(s) => Some(s.shortest_wavelength_m()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Finite differences of a smooth cosine with step 1e-6: truncation ~1e-12, round-off ~1e-10.
    const FD_TOL: f64 = 1e-7;

    #[test]
    fn derivatives_match_finite_differences() {
        let wave = Wave::Regular(RegularWave::new(0.05, 3.0, 9.81));
        let (x, t, dx) = (0.7, 1.3, 1e-6);
        let r = (1.0, 0.0);
        let p = wave.at(x, t, r);
        let fd_x =
            (wave.at(x + dx, t, r).elevation_m - wave.at(x - dx, t, r).elevation_m) / (2.0 * dx);
        let fd_t =
            (wave.at(x, t + dx, r).elevation_m - wave.at(x, t - dx, r).elevation_m) / (2.0 * dx);
        assert!((p.elevation_dx - fd_x).abs() < FD_TOL);
        assert!((p.elevation_dt_m_s - fd_t).abs() < FD_TOL);
        // The orbital velocity (down) is minus the rate of rise of the surface at the surface.
        assert!((p.orbital_velocity_m_s + p.elevation_dt_m_s).abs() < 1e-12);
    }

    #[test]
    fn ramped_elevation_rate_includes_the_ramp() {
        let wave = Wave::Regular(RegularWave::new(0.05, 3.0, 9.81));
        let ramp_s = 2.0;
        let z = |t: f64| wave.at(0.3, t, ramp(t, ramp_s)).elevation_m;
        let t = 0.8;
        let fd = (z(t + 1e-6) - z(t - 1e-6)) / 2e-6;
        assert!((wave.at(0.3, t, ramp(t, ramp_s)).elevation_dt_m_s - fd).abs() < FD_TOL);
    }

    #[test]
    fn deep_water_dispersion_and_encounter() {
        let w = RegularWave::new(0.0255, 3.45, 9.80665);
        let k = 2.0 * PI / 3.45;
        assert!((w.frequency_rad_s.powi(2) - 9.80665 * k).abs() < 1e-12);
        assert!((w.encounter_frequency_rad_s(6.0) - (w.frequency_rad_s + 6.0 * k)).abs() < 1e-12);
        assert_eq!(ramp(5.0, 2.0), (1.0, 0.0));
        assert_eq!(ramp(0.0, 2.0).0, 0.0);
    }
}
