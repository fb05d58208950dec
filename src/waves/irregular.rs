//! Long-crested irregular head seas by linear superposition (MODEL.md, "Irregular head seas").
//!
//! N components of amplitude `a_j`, frequency ω_j, deep-water wavenumber `k_j = ω_j²/g` and
//! phase φ_j, all running toward −x like the regular wave (`waves::RegularWave`):
//! `ζ(x,t) = Σ a_j cos(k_j x + ω_j t + φ_j)`, and every kinematic term of the regular wave
//! summed the same way: `ζ_x = −Σ a_j k_j sin ψ_j`, `w_w = Σ a_j ω_j sin ψ_j` (down),
//! `∂w_w/∂x = Σ a_j ω_j k_j cos ψ_j`, `∂w_w/∂t = Σ a_j ω_j² cos ψ_j`, with `ψ_j = k_j x + ω_j t + φ_j`
//! and the ramp r(t) on every amplitude as for the regular wave.
//!
//! From a spectrum ([`IrregularSea::from_spectrum`]): the frequency range is cut into N bands of
//! equal width Δω; component j takes a frequency drawn uniformly within its band and a phase
//! drawn uniformly in [0, 2π), both from a ChaCha8 stream seeded with the case's `seed` (the
//! same numbers on every platform), and `a_j = √(2 S(ω_j) Δω)`. Equally spaced frequencies would
//! repeat the record after 2π/Δω; the random offsets make the frequencies incommensurate, so the
//! record never repeats. From a measured record ([`IrregularSea::from_record`]): the discrete
//! Fourier transform of the elevation at x = 0 (rustfft), one component per positive frequency
//! `2πm/(N Δt)`; that sum reproduces the samples exactly and repeats with the record's own
//! length N Δt (a record cannot say what came after it).

use super::spectrum::Spectrum;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};
use serde::Serialize;
use std::f64::consts::PI;

/// The fewest components a sea may have (fewer do not make a seaway: the record would be a
/// handful of beating sines).
pub const MIN_COMPONENTS: usize = 10;
/// The most components a sea may have (cost grows with components × stations).
pub const MAX_COMPONENTS: usize = 20_000;

/// Where the components came from.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "source", rename_all = "kebab-case")]
pub enum SeaSource {
    /// A spectrum discretised over `[min, max]` rad/s with random frequencies and phases.
    Spectrum {
        #[serde(flatten)]
        spectrum: Spectrum,
        seed: u64,
        min_frequency_rad_s: f64,
        max_frequency_rad_s: f64,
    },
    /// A measured elevation record at a fixed point, `samples` at interval `dt_s`, mean removed.
    Record {
        samples: usize,
        dt_s: f64,
        mean_elevation_m: f64,
    },
}

/// An irregular sea: its components as structure of arrays (the kernel's layout).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IrregularSea {
    #[serde(flatten)]
    pub source: SeaSource,
    pub components: usize,
    /// The nominal significant height 4√m0 of the spectrum (or of the record's components).
    pub significant_height_m: f64,
    /// Peak (modal) frequency ω_p (rad/s).
    pub peak_frequency_rad_s: f64,
    /// a_j (m), ω_j (rad/s), k_j (rad/m), φ_j (rad).
    #[serde(skip)]
    pub amplitude_m: Vec<f64>,
    #[serde(skip)]
    pub frequency_rad_s: Vec<f64>,
    #[serde(skip)]
    pub wavenumber_rad_m: Vec<f64>,
    #[serde(skip)]
    pub phase_rad: Vec<f64>,
}

impl IrregularSea {
    /// `components` components of `spectrum` over `[lo, hi]` rad/s, frequencies and phases
    /// from `seed` (module docs).
    pub fn from_spectrum(
        spectrum: Spectrum,
        components: usize,
        seed: u64,
        lo_rad_s: f64,
        hi_rad_s: f64,
        gravity_m_s2: f64,
    ) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut unit = || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let dw = (hi_rad_s - lo_rad_s) / components as f64;
        let (mut a, mut w, mut p) = (vec![], vec![], vec![]);
        for j in 0..components {
            let wj = lo_rad_s + (j as f64 + unit()) * dw;
            let phase = 2.0 * PI * unit();
            a.push((2.0 * spectrum.density(wj) * dw).sqrt());
            w.push(wj);
            p.push(phase);
        }
        let significant_height_m = spectrum.significant_height_m();
        let peak_frequency_rad_s = spectrum.peak_frequency_rad_s();
        Self::new(
            SeaSource::Spectrum {
                spectrum,
                seed,
                min_frequency_rad_s: lo_rad_s,
                max_frequency_rad_s: hi_rad_s,
            },
            a,
            w,
            p,
            gravity_m_s2,
            Some((significant_height_m, peak_frequency_rad_s)),
        )
    }

    /// The sea whose elevation at x = 0 is the record `elevation_m` sampled every `dt_s` from
    /// `t0_s`, up to `max_frequency_rad_s` (module docs). The record must have at least
    /// `2 MIN_COMPONENTS + 1` samples (the caller checks).
    pub fn from_record(
        t0_s: f64,
        dt_s: f64,
        elevation_m: &[f64],
        max_frequency_rad_s: f64,
        gravity_m_s2: f64,
    ) -> Self {
        use rustfft::FftPlanner;
        use rustfft::num_complex::Complex;
        let n = elevation_m.len();
        let mean = elevation_m.iter().sum::<f64>() / n as f64;
        let mut buf: Vec<Complex<f64>> = elevation_m
            .iter()
            .map(|&e| Complex::new(e - mean, 0.0))
            .collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buf);
        let (mut a, mut w, mut p) = (vec![], vec![], vec![]);
        for (m, x) in buf.iter().enumerate().take(n / 2 + 1).skip(1) {
            let wm = 2.0 * PI * m as f64 / (n as f64 * dt_s);
            if wm > max_frequency_rad_s {
                break;
            }
            // η_n = mean + Σ (2|X_m|/N) cos(2π m n/N + arg X_m); the Nyquist line (2m = N)
            // appears once in the transform, so its amplitude is |X_m|/N.
            let scale = if 2 * m == n { 1.0 } else { 2.0 };
            a.push(scale * x.norm() / n as f64);
            w.push(wm);
            // t_n = t0 + n Δt, so 2π m n/N = ω_m (t_n − t0).
            p.push(x.arg() - wm * t0_s);
        }
        Self::new(
            SeaSource::Record {
                samples: n,
                dt_s,
                mean_elevation_m: mean,
            },
            a,
            w,
            p,
            gravity_m_s2,
            None,
        )
    }

    fn new(
        source: SeaSource,
        amplitude_m: Vec<f64>,
        frequency_rad_s: Vec<f64>,
        phase_rad: Vec<f64>,
        g: f64,
        nominal: Option<(f64, f64)>,
    ) -> Self {
        let wavenumber_rad_m = frequency_rad_s.iter().map(|w| w * w / g).collect();
        let m0: f64 = amplitude_m.iter().map(|a| 0.5 * a * a).sum();
        let (hs, wp) = nominal.unwrap_or_else(|| {
            let i = (0..amplitude_m.len())
                .max_by(|&x, &y| amplitude_m[x].total_cmp(&amplitude_m[y]))
                .unwrap_or(0);
            (
                4.0 * m0.sqrt(),
                frequency_rad_s.get(i).copied().unwrap_or(0.0),
            )
        });
        Self {
            source,
            components: amplitude_m.len(),
            significant_height_m: hs,
            peak_frequency_rad_s: wp,
            amplitude_m,
            frequency_rad_s,
            wavenumber_rad_m,
            phase_rad,
        }
    }

    /// The variance of the discretised sea, `Σ a_j²/2` (m²): the m0 it actually carries.
    pub fn discrete_m0_m2(&self) -> f64 {
        self.amplitude_m.iter().map(|a| 0.5 * a * a).sum()
    }

    /// Encounter frequency of the peak, `ω_p + k_p U0` (rad/s).
    pub fn peak_encounter_frequency_rad_s(&self, speed_m_s: f64, gravity_m_s2: f64) -> f64 {
        let wp = self.peak_frequency_rad_s;
        wp + wp * wp / gravity_m_s2 * speed_m_s
    }

    /// The shortest component wavelength (m), for the Gauss quadrature's crossing scan.
    pub fn shortest_wavelength_m(&self) -> f64 {
        let kmax = self.wavenumber_rad_m.iter().copied().fold(0.0, f64::max);
        2.0 * PI / kmax
    }

    /// The unramped sums at `(x, t)`: `[Σ a cos ψ, −Σ a k sin ψ, Σ a ω sin ψ, Σ a ω k cos ψ,
    /// Σ a ω² cos ψ]` (ζ, ζ_x, w_w, ∂w_w/∂x, ∂w_w/∂t), one `sin_cos` per component, added
    /// component by component in order (the direct sum the kernel's fast paths are held to).
    /// The `sin_cos` are formed a block at a time (branch-free, so they vectorise; the same
    /// values as one at a time).
    pub fn sums_at(&self, x_m: f64, t_s: f64) -> [f64; 5] {
        use super::sincos::{REDUCTION_LIMIT, sin_cos_reduced};
        const B: usize = 32;
        let mut s = [0.0; 5];
        let (mut sn, mut cs) = ([0.0; B], [0.0; B]);
        for j0 in (0..self.components).step_by(B) {
            let m = B.min(self.components - j0);
            let arg = |j: usize| {
                self.wavenumber_rad_m[j] * x_m + self.frequency_rad_s[j] * t_s + self.phase_rad[j]
            };
            for i in 0..m {
                (sn[i], cs[i]) = sin_cos_reduced(arg(j0 + i));
            }
            for i in 0..m {
                let x = arg(j0 + i);
                if x.abs() > REDUCTION_LIMIT {
                    (sn[i], cs[i]) = x.sin_cos();
                }
                let j = j0 + i;
                let (a, w, k) = (
                    self.amplitude_m[j],
                    self.frequency_rad_s[j],
                    self.wavenumber_rad_m[j],
                );
                s[0] += a * cs[i];
                s[1] -= a * k * sn[i];
                s[2] += a * w * sn[i];
                s[3] += a * w * k * cs[i];
                s[4] += a * w * w * cs[i];
            }
        }
        s
    }

    /// The unramped elevation alone at `(x, t)`, `Σ a cos ψ` (m): what a run records at G
    /// each step. The components are taken eight at a time into eight partial sums added in a
    /// fixed order at the end (so that it vectorises, on the instruction set
    /// [`crate::simd::simd_path`] chooses: a fifth of [`Self::sums_at`]'s work and no chain of
    /// dependent additions through all components); it equals `sums_at`'s first sum to
    /// round-off (≈ 1e-16 of Σ|a|), not bit for bit, and is the same bits on every path.
    pub fn elevation_at(&self, x_m: f64, t_s: f64) -> f64 {
        elevation_on(crate::simd::simd_path(), self, x_m, t_s)
    }
}

/// The body of [`IrregularSea::elevation_at`], compiled once per instruction set.
#[inline(always)]
fn elevation_body(sea: &IrregularSea, x_m: f64, t_s: f64) -> f64 {
    use super::sincos::{REDUCTION_LIMIT, sin_cos_reduced};
    const L: usize = 8;
    let mut acc = [0.0; L];
    let n = sea.components;
    let full = n / L * L;
    let block =
        |v: &[f64], j0: usize| -> [f64; L] { v[j0..j0 + L].try_into().expect("a block of L") };
    for j0 in (0..full).step_by(L) {
        let (k, w, p, a) = (
            block(&sea.wavenumber_rad_m, j0),
            block(&sea.frequency_rad_s, j0),
            block(&sea.phase_rad, j0),
            block(&sea.amplitude_m, j0),
        );
        let arg: [f64; L] = std::array::from_fn(|i| k[i] * x_m + w[i] * t_s + p[i]);
        let mut c = [0.0; L];
        for i in 0..L {
            c[i] = sin_cos_reduced(arg[i]).1;
        }
        if arg.iter().any(|x| x.abs() > REDUCTION_LIMIT) {
            for i in 0..L {
                if arg[i].abs() > REDUCTION_LIMIT {
                    c[i] = arg[i].cos();
                }
            }
        }
        for i in 0..L {
            acc[i] += a[i] * c[i];
        }
    }
    for j in full..n {
        let x = sea.wavenumber_rad_m[j] * x_m + sea.frequency_rad_s[j] * t_s + sea.phase_rad[j];
        let c = if x.abs() > REDUCTION_LIMIT {
            x.cos()
        } else {
            sin_cos_reduced(x).1
        };
        acc[j - full] += sea.amplitude_m[j] * c;
    }
    ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]))
}

/// [`IrregularSea::elevation_at`] on path `p`, which the CPU must support (as
/// [`crate::simd::simd_path`] guarantees).
fn elevation_on(p: crate::simd::SimdPath, sea: &IrregularSea, x_m: f64, t_s: f64) -> f64 {
    use crate::simd::SimdPath;
    match p {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX-512F and FMA (`simd::widest`).
        SimdPath::Avx512 => unsafe { elevation_avx512(sea, x_m, t_s) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX2 and FMA (`simd::widest`).
        SimdPath::Avx2 => unsafe { elevation_avx2(sea, x_m, t_s) },
        _ => elevation_body(sea, x_m, t_s),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
fn elevation_avx512(sea: &IrregularSea, x_m: f64, t_s: f64) -> f64 {
    elevation_body(sea, x_m, t_s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn elevation_avx2(sea: &IrregularSea, x_m: f64, t_s: f64) -> f64 {
    elevation_body(sea, x_m, t_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.80665;

    fn pm(hs: f64, tp: f64) -> Spectrum {
        Spectrum::PiersonMoskowitz {
            significant_height_m: hs,
            peak_period_s: tp,
        }
    }

    #[test]
    fn amplitudes_carry_the_spectrum_s_m0() {
        // Σ a²/2 = Σ S(ω_j) Δω, a midpoint-like rule with random nodes: for 400 bands over a
        // smooth spectrum it is within 1 % of ∫ S over the range.
        let s = pm(0.1, 1.2);
        let wp = s.peak_frequency_rad_s();
        let sea = IrregularSea::from_spectrum(s.clone(), 400, 7, 0.5 * wp, 4.0 * wp, G);
        let m0 = s.moment(0, 0.5 * wp, 4.0 * wp);
        assert!((sea.discrete_m0_m2() / m0 - 1.0).abs() < 0.01);
        assert_eq!(sea.components, 400);
        // Frequencies strictly increase, one per band, and obey deep-water dispersion.
        for j in 1..sea.components {
            assert!(sea.frequency_rad_s[j] > sea.frequency_rad_s[j - 1]);
        }
        let (w, k) = (sea.frequency_rad_s[10], sea.wavenumber_rad_m[10]);
        assert!((w * w - G * k).abs() < 1e-12);
    }

    #[test]
    fn the_elevation_alone_equals_the_direct_sums_elevation_to_round_off() {
        // The blocked sum adds the same 203 products (203: a last partial block) in another
        // order: within a few ulps of Σ|a| (taken as 1e-15), at the origin, far along the
        // record (the argument's own round-off then dominates, in both alike) and past the
        // reduction's range, where both take the library's cos.
        let s = pm(0.1, 1.2);
        let sea = IrregularSea::from_spectrum(s, 203, 9, 2.0, 20.0, G);
        let total: f64 = sea.amplitude_m.iter().sum();
        for (x, t) in [
            (0.0, 0.0),
            (0.3, 1.7),
            (-12.0, 40.0),
            (5.0e3, 1.0e4),
            (1.0e9, 0.0),
        ] {
            let (direct, alone) = (sea.sums_at(x, t)[0], sea.elevation_at(x, t));
            assert!(
                (direct - alone).abs() <= 1e-15 * total,
                "at x {x} t {t}: {direct} vs {alone}"
            );
        }
        // Every instruction set gives the same bits.
        use crate::simd::{SimdPath, widest};
        for p in [SimdPath::Portable, SimdPath::Avx2, SimdPath::Avx512] {
            if p <= widest() {
                for (x, t) in [(0.3, 1.7), (5.0e3, 1.0e4)] {
                    assert_eq!(
                        elevation_on(p, &sea, x, t).to_bits(),
                        elevation_on(SimdPath::Portable, &sea, x, t).to_bits(),
                        "{p:?}"
                    );
                }
            }
        }
        // Through `Wave`: the ramp scales it; a regular wave's is `at`'s, bit for bit.
        use crate::waves::Wave;
        let wave = Wave::Irregular(std::sync::Arc::new(sea.clone()));
        assert_eq!(
            wave.elevation_at(0.3, 1.7, (0.5, 0.2)),
            0.5 * sea.elevation_at(0.3, 1.7)
        );
        let regular = Wave::Regular(crate::waves::RegularWave::new(0.02, 1.5, G));
        assert_eq!(
            regular.elevation_at(0.3, 1.7, (0.5, 0.2)).to_bits(),
            regular.at(0.3, 1.7, (0.5, 0.2)).elevation_m.to_bits()
        );
    }

    #[test]
    fn the_same_seed_gives_the_same_sea_and_another_seed_another() {
        let s = pm(0.1, 1.2);
        let a = IrregularSea::from_spectrum(s.clone(), 200, 42, 2.0, 20.0, G);
        let b = IrregularSea::from_spectrum(s.clone(), 200, 42, 2.0, 20.0, G);
        let c = IrregularSea::from_spectrum(s, 200, 43, 2.0, 20.0, G);
        assert_eq!(a, b);
        // Another seed: the elevation differs at most instants (correlation of two independent
        // records of 200 components is O(1/√200)).
        let z = |sea: &IrregularSea, t: f64| sea.sums_at(0.0, t)[0];
        let n = 2000;
        let (mut sab, mut saa, mut scc) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let t = i as f64 * 0.05;
            assert_eq!(z(&a, t), z(&b, t));
            sab += z(&a, t) * z(&c, t);
            saa += z(&a, t).powi(2);
            scc += z(&c, t).powi(2);
        }
        let corr = sab / (saa * scc).sqrt();
        assert!(corr.abs() < 0.2, "correlation of two seeds {corr}");
    }

    #[test]
    fn sums_match_finite_differences_of_the_elevation_and_orbital_velocity() {
        let sea = IrregularSea::from_spectrum(pm(0.1, 1.2), 50, 1, 2.0, 20.0, G);
        let (x, t, h) = (0.4, 3.1, 1e-6);
        let s = sea.sums_at(x, t);
        let fx = |f: usize, dx: f64, dt: f64| sea.sums_at(x + dx, t + dt)[f];
        let zeta_x = (fx(0, h, 0.0) - fx(0, -h, 0.0)) / (2.0 * h);
        let zeta_t = (fx(0, 0.0, h) - fx(0, 0.0, -h)) / (2.0 * h);
        let ww_x = (fx(2, h, 0.0) - fx(2, -h, 0.0)) / (2.0 * h);
        let ww_t = (fx(2, 0.0, h) - fx(2, 0.0, -h)) / (2.0 * h);
        // Central differences, step 1e-6 on sums of size ≤ 10: truncation 1e-10, round-off 1e-9.
        let tol = 1e-6;
        assert!((s[1] - zeta_x).abs() < tol);
        assert!((s[2] + zeta_t).abs() < tol, "w_w = −ζ_t at the surface");
        assert!((s[3] - ww_x).abs() < tol * 10.0);
        assert!((s[4] - ww_t).abs() < tol * 10.0);
    }

    #[test]
    fn a_record_s_components_reproduce_its_samples() {
        // Any sampled record: the DFT's components rebuild every sample (to round-off).
        let n = 257;
        let dt = 0.02;
        let eta: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                0.01 + 0.03 * (3.0 * t).sin()
                    + 0.01 * (11.0 * t + 1.0).cos()
                    + 0.002 * (i % 7) as f64
            })
            .collect();
        let sea = IrregularSea::from_record(1.5, dt, &eta, f64::INFINITY, G);
        let SeaSource::Record {
            mean_elevation_m, ..
        } = sea.source
        else {
            panic!()
        };
        for (i, e) in eta.iter().enumerate() {
            let t = 1.5 + i as f64 * dt;
            let z = mean_elevation_m + sea.sums_at(0.0, t)[0];
            assert!((z - e).abs() < 1e-12, "sample {i}: {z} vs {e}");
        }
    }
}
