//! The hot loop: the force integrals over uniform strips, evaluated `LANES` stations at a time.
//!
//! The physics is [`section_forces`](super::section::section_forces) and
//! [`ForceIntegrals::add`] (MODEL.md, "One section at body station x'" and the seed's Appendix A,
//! eqs. A5–A19), rearranged for throughput (issue 6) without changing any formula:
//!
//! - **Structure of arrays.** Stations are taken in chunks of [`LANES`]; every quantity is an
//!   array over the chunk and every branch a select, so the compiler turns each line into one
//!   vector instruction. Each integral keeps one partial sum per lane, added in a fixed order at
//!   the end, so the result does not depend on the instruction set.
//! - **Wave phase by rotation.** On uniform strips `x'_i = x'_0 + i Δx'`, so the phase
//!   `k x_k + ω t` with `x_k = x_G + x' cosθ + VCG sinθ` advances by `k Δx' cosθ` per station.
//!   One `sin_cos` anchors the first station and one gives the step (the chunk's step follows
//!   by three angle doublings); the rest are rotations
//!   `(s, c) ← (s cos δ + c sin δ, c cos δ − s sin δ)`. The anchor is renewed every
//!   [`ANCHOR_STATIONS`] stations, which bounds the rotation's round-off at ≈ 1e-14.
//! - **Dry stations skipped.** A chunk whose keel is dry at every station (h ≤ 0) stops after
//!   its immersion.
//! - **Constants hoisted.** Everything that is the same at every station (the wave's amplitude
//!   factors, 1/cosθ, the linear parts of x_k, z_k, ẋ_k and ḋ) is formed once per evaluation
//!   (the prism's section and cosβ once per run, with the strips), and the constant factors of
//!   m_a, f_cfd and f_b (C_m π ρ / 2, C_DC cosβ ρ, a_bf ρ g) multiply the sums once at the end
//!   instead of every station.
//! - **Only what is asked.** `body::<false>` sums just the integrals the equations of motion
//!   use (C_A, C_D, C_N, the forces and moments without the accelerations, the wetted area and length), for an
//!   integrator's stages; `body::<true>` sums all of C_A … C_R for diagnostics. The shared sums
//!   are computed identically, so the accelerations agree bit for bit.
//! - **Warped hulls.** On a hull with lines (`UniformStrips::station_lines`) every station
//!   takes its own section from arrays tabulated once per run (`StationLines`): keel height,
//!   chine half-beam and rise, cotβ, β, cosβ and their slopes (MODEL.md, "Hull geometry from an
//!   offsets table"). The keel point then sits `z'_k = VCG − z_k` below G, so the wave phase at
//!   `x_k` differs from the straight keel's by `δ = −k z_k sinθ`: the rotated phase is turned
//!   by δ through its Taylor series (to δ⁷ and δ⁸, error below 1e-17 for |δ| ≤
//!   [`SMALL_ANGLE`]), exactly by `sin_cos` in the rare lane beyond. C_m varies by station
//!   (`C_m = (p0 + p1 β)²` covers Payne's and a constant) and multiplies per station.
//! - **Irregular seas.** The sea's five kinematic sums at every station come from its
//!   Chebyshev series along the keel (`waves::chebyshev`): the coefficients depend on the
//!   instant only and are kept for the evaluations at the same time (RK4's middle stages, its
//!   last stage and the observer), and along the run's line `x_G = U t` come from the time
//!   window holding the instant (a Chebyshev series in time, formed once per window); each
//!   station then takes one Chebyshev recurrence at its own
//!   keel point, z_k included, so hulls with lines need nothing more. Where the series does not
//!   apply (|sinθ| > 0.5, waves too short for [`MAX_TERMS`](crate::waves::chebyshev::MAX_TERMS))
//!   or costs more, a prism rotates each component's phase from station to station and a hull
//!   with lines sums directly.
//! - **Instruction sets.** `simd.rs` compiles [`body`] for the baseline, AVX2 and AVX-512F and
//!   picks one at run time; no fused multiply–add is used, so every path gives bit-identical
//!   results.

use super::integrals::ForceIntegrals;
use super::quadrature::{PrismSection, StationLines, UniformStrips};
use super::section::Snapshot;
use crate::hull::PrismaticHull;
use crate::model::{AddedMassCoefficient, AfterChineWetting, CrossflowSign, Immersion, SlamForce};
use crate::waves::Wave;
use std::f64::consts::PI;

/// Stations per chunk: one AVX-512 register of f64, two AVX2 registers.
const LANES: usize = 8;
const _: () = assert!(LANES == 8, "the chunk rotation doubles three times");
/// Stations between exact `sin_cos` anchors of the wave phase.
const ANCHOR_STATIONS: usize = 1024;
/// Largest phase correction |δ| (rad) turned by its Taylor series on a warped hull.
const SMALL_ANGLE: f64 = 0.05;

type V = [f64; LANES];

/// Partial sums, one per lane, in the order of [`Sums::finish`].
const N_SUMS: usize = 24;
const C_A: usize = 0; // Σ wc m_a
const C_B: usize = 1; // Σ wc m_a ẇ_w
const C_C: usize = 2; // Σ wc m_a w_w
const C_E: usize = 3; // Σ wc ṁ_a V
const C_F: usize = 4; // Σ wc U V ∂m_a/∂x'
const C_G: usize = 5; // Σ wc U m_a ∂w_w/∂x'
const C_H: usize = 6; // Σ wc U m_a
const F_H: usize = 7; // Σ wc f_h without the accelerations
const F_CFD: usize = 8; // Σ wc f_cfd
const MOMENTS: usize = 9; // the same nine × x', at MOMENTS + j
const C_N: usize = 18; // Σ wc m_a x'²
const F_B: usize = 19; // Σ wb f_b
const M_B: usize = 20; // Σ wb f_b x'
const VOLUME: usize = 21; // Σ w A
const HALF_BEAMS: usize = 22; // Σ w b
const KEEL: usize = 23; // Σ w (wet stations)

/// 64-byte aligned: with only the motion's sums wanted they live in memory (`stations`), and an
/// AVX-512 load or store of a lane row must not straddle two cache lines.
#[repr(align(64))]
struct Sums([V; N_SUMS]);

impl Sums {
    /// Lane sums in a fixed pairwise order, scaled by the constant factors left out per station
    /// (`m_a_factor` on everything built from m_a, `f_cfd_factor` on f_cfd, `f_b_factor` on f_b), then the integrals.
    /// Without `ALL` the coefficients the motion does not need (C_B, C_C, C_E … C_H, C_K,
    /// C_M, C_O … C_R) were not summed and are NaN.
    #[inline(always)]
    fn finish<const ALL: bool>(&self, k: &Consts) -> ForceIntegrals {
        let lanes = |j: usize| {
            let v = &self.0[j];
            ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]))
        };
        let s = |j: usize| {
            let scale = match j {
                F_B | M_B => k.f_b_factor,
                F_CFD => k.f_cfd_factor,
                j if j == MOMENTS + F_CFD => k.f_cfd_factor,
                VOLUME | HALF_BEAMS | KEEL => 1.0,
                _ => k.m_a_factor,
            };
            let needed = ALL
                || !matches!(j, C_B | C_C | C_E | C_F | C_G | C_H)
                    && !matches!(
                        j.checked_sub(MOMENTS),
                        Some(C_B | C_C | C_E | C_F | C_G | C_H)
                    );
            if needed { scale * lanes(j) } else { f64::NAN }
        };
        ForceIntegrals {
            c_a: s(C_A),
            c_b: s(C_B),
            c_c: s(C_C),
            c_d: s(MOMENTS + C_A),
            c_e: s(C_E),
            c_f: s(C_F),
            c_g: s(C_G),
            c_h: s(C_H),
            c_k: s(MOMENTS + C_B),
            c_m: s(MOMENTS + C_C),
            c_n: s(C_N),
            c_o: s(MOMENTS + C_E),
            c_p: s(MOMENTS + C_F),
            c_q: s(MOMENTS + C_G),
            c_r: s(MOMENTS + C_H),
            f_h_no_accel_n: s(F_H),
            m_h_no_accel_n_m: s(MOMENTS + F_H),
            f_cfd_n: s(F_CFD),
            m_cfd_n_m: s(MOMENTS + F_CFD),
            f_b_n: s(F_B),
            m_b_n_m: s(M_B),
            volume_m3: s(VOLUME),
            wetted_area_m2: 2.0 * s(HALF_BEAMS) / k.cos_deadrise,
            wetted_keel_m: s(KEEL),
        }
    }
}

/// What every station shares at one evaluation, formed once.
struct Consts {
    st: f64,
    ct: f64,
    td: f64,
    z_dot: f64,
    /// `z_k = zk0 − x' sinθ`, `zk0 = z_G + VCG cosθ`.
    zk0: f64,
    /// `ẋ_k = xd0 − x' θ̇ sinθ`, `xd0 = U0 + θ̇ VCG cosθ`; `tds = θ̇ sinθ`.
    xd0: f64,
    tds: f64,
    /// `ḋ = dd0 − x' θ̇ cosθ + ζ_t + ζ_x ẋ_k`, `dd0 = ż_G − VCG θ̇ sinθ`; `tdc = θ̇ cosθ`.
    dd0: f64,
    tdc: f64,
    /// The immersion rule (MODEL.md, `h = d / cosθ` or `d cosθ`) as factors:
    /// `h = d · h_per_d`; `ḣ = ḋ · h_per_d + d · h_rate_per_d` (the θ̇ term of ḣ);
    /// `∂h/∂x' = dh_dx_keel + ζ_x · dh_dx_per_zeta_x` (keel slope, wave slope).
    h_per_d: f64,
    h_rate_per_d: f64,
    dh_dx_keel: f64,
    dh_dx_per_zeta_x: f64,
    /// U0 cosθ and U0 sinθ.
    uct: f64,
    ust: f64,
    /// Section: h_c, cotβ, cosβ, B/2, B, and `A = ar0 + B h` with the chine wet.
    hc: f64,
    cot: f64,
    /// Wetted width (MODEL.md, "Wetted width"): the factor k of `c = k h cotβ`, the chine-wetting
    /// immersion `h_c / k`, `k cotβ` and `2 k cotβ` (k = 1 for von Kármán: h_c, cotβ, 2 cotβ).
    kw: f64,
    hcw: f64,
    cotw: f64,
    cot2w: f64,
    cos_deadrise: f64,
    half_beam: f64,
    beam: f64,
    ar0: f64,
    /// `m_a = m_a_factor b²`, `ṁ_a = m_a_factor · 2b ḃ`, `∂m_a/∂x' = m_a_factor · 2b ∂b/∂x'`
    /// (`m_a_factor = C_m π ρ / 2`); `f_cfd = f_cfd_factor b V²` (`f_cfd_factor = C_DC cosβ ρ`);
    /// `f_b = f_b_factor A` (`f_b_factor = a_bf ρ g`). The stations sum without these factors;
    /// [`Sums::finish`] applies them once.
    m_a_factor: f64,
    f_cfd_factor: f64,
    f_b_factor: f64,
    exit_rule: bool,
    signed: bool,
    transom_on_buoyancy: bool,
    /// The lamina after chine wetting continues (MODEL.md, "Added mass after chine wetting").
    continued: bool,
    /// The slam factor on the wetting-rate terms where the lamina grows (MODEL.md, "Slam force
    /// of an entering section"): the prism's (1 for momentum), and whether a warped hull's
    /// stations take their own (the modified Logvinovich model, which depends on β).
    slam: f64,
    mlm: bool,
    /// Wave factors: `ζ = a1 c`, `ζ_x = a2 s`, `ζ_t = a3 s + a4 c`, `w_w = a5 s`,
    /// `∂w_w/∂x = a6 c`, `∂w_w/∂t = a7 c + a8 s` with `(s, c)` of the phase `k x_k + ω t`.
    a: [f64; 8],
    /// Wavenumber k (rad/m), for the optional depth decay `e^{−k d}` and the warped hull's
    /// phase correction.
    k: f64,
    /// Warped hull: `∂h/∂x' = ihx ∂d/∂x'` (the immersion rule), `C_m = (p0 + p1 β)²`, and the
    /// phase correction per metre of keel height, `δ = −k sinθ z_k = dk z_k`.
    ihx: f64,
    p0: f64,
    p1: f64,
    dk: f64,
}

impl Consts {
    #[inline(always)]
    fn new(inst: &Snapshot, prism: PrismSection, warped: bool) -> Self {
        let o = inst.options;
        let (st, ct, td) = (inst.sin_theta, inst.cos_theta, inst.theta_dot_rad_s);
        let shape = prism.shape;
        let (h_per_d, h_rate_per_d, dh_dx_keel, dh_dx_per_zeta_x) = match o.immersion {
            Immersion::Normal => (1.0 / ct, st * td / (ct * ct), -st / ct, 1.0),
            Immersion::Cos => (ct, -st * td, -st * ct, ct * ct),
        };
        let cm = if o.hydrodynamic {
            o.added_mass_coefficient.value(shape.deadrise_rad)
        } else {
            0.0
        };
        let rho = inst.density_kg_m3;
        let (a, k) = match inst.wave {
            Wave::Calm | Wave::Irregular(_) => ([0.0; 8], 0.0),
            Wave::Regular(w) => {
                let (r, r_dot) = inst.ramp;
                let (k, om, a0) = (w.wavenumber_rad_m, w.frequency_rad_s, w.amplitude_m);
                let a = r * a0;
                (
                    [
                        a,
                        -a * k,
                        -a * om,
                        r_dot * a0,
                        a * om,
                        a * om * k,
                        a * om * om,
                        r_dot * a0 * om,
                    ],
                    k,
                )
            }
        };
        let (hc, half_beam) = (shape.chine_height_m, shape.half_beam_m);
        // A warped hull's C_m, cosβ multiply per station: the constant factors leave them out.
        let (cm, cos_deadrise) = if warped {
            (1.0, 1.0)
        } else {
            (cm, prism.cos_deadrise)
        };
        let (p0, p1) = match (o.hydrodynamic, o.added_mass_coefficient) {
            (false, _) => (0.0, 0.0),
            (true, AddedMassCoefficient::Payne) => (1.0, -1.0 / PI),
            (true, AddedMassCoefficient::Constant(c)) => (c.sqrt(), 0.0),
        };
        let beam = 2.0 * half_beam;
        let kw = o.wetting_factor();
        Self {
            st,
            ct,
            td,
            z_dot: inst.z_g_dot_m_s,
            zk0: inst.z_g_m + inst.vcg_m * ct,
            xd0: inst.speed_m_s + td * inst.vcg_m * ct,
            tds: td * st,
            dd0: inst.z_g_dot_m_s - inst.vcg_m * st * td,
            tdc: ct * td,
            h_per_d,
            h_rate_per_d,
            dh_dx_keel,
            dh_dx_per_zeta_x,
            uct: inst.speed_m_s * ct,
            ust: inst.speed_m_s * st,
            hc,
            cot: shape.cot_deadrise,
            kw,
            hcw: shape.chine_wetting_immersion_m(kw),
            cotw: kw * shape.cot_deadrise,
            cot2w: 2.0 * (kw * shape.cot_deadrise),
            cos_deadrise,
            half_beam,
            beam,
            ar0: hc * half_beam - beam * hc,
            m_a_factor: cm * 0.5 * PI * rho,
            f_cfd_factor: o.crossflow_drag_coefficient * cos_deadrise * rho,
            f_b_factor: o.buoyancy_factor * rho * inst.gravity_m_s2,
            exit_rule: o.exit_rule,
            signed: o.crossflow_sign == CrossflowSign::Signed,
            transom_on_buoyancy: o.transom_on_buoyancy,
            continued: o.after_chine_wetting == AfterChineWetting::Continue,
            slam: o.slam_force.factor(shape.deadrise_rad, kw),
            mlm: o.slam_force == SlamForce::Logvinovich,
            a,
            k,
            ihx: match o.immersion {
                Immersion::Normal => 1.0 / ct,
                Immersion::Cos => ct,
            },
            p0,
            p1,
            dk: -k * st,
        }
    }
}

/// The whole kernel; inlined into each instruction set's entry point in `simd.rs`.
#[inline(always)]
pub(super) fn body<const ALL: bool>(
    inst: &Snapshot,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    let lines = strips.station_lines();
    let k = Consts::new(inst, strips.prism_section(hull), lines.is_some());
    match (inst.wave, inst.options.orbital_depth_decay, lines) {
        (Wave::Calm, _, None) => stations::<false, false, ALL, false, false>(inst, &k, strips, &[]),
        (Wave::Regular(_), false, None) => {
            stations::<true, false, ALL, false, false>(inst, &k, strips, &[])
        }
        (Wave::Regular(_), true, None) => {
            stations::<true, true, ALL, false, false>(inst, &k, strips, &[])
        }
        (Wave::Calm, _, Some(_)) => {
            stations::<false, false, ALL, true, false>(inst, &k, strips, &[])
        }
        (Wave::Regular(_), false, Some(_)) => {
            stations::<true, false, ALL, true, false>(inst, &k, strips, &[])
        }
        (Wave::Regular(_), true, Some(_)) => {
            stations::<true, true, ALL, true, false>(inst, &k, strips, &[])
        }
        // The case file refuses the depth decay in irregular seas (one e^{−k d} per component
        // would not factor out of the sums). The scratch is moved out of the thread-local and
        // back (a box: allocated on a thread's first irregular evaluation, then only the pointer
        // moves) so that the sums are compiled here, inside the instruction set's entry point.
        (Wave::Irregular(sea), _, lines) => {
            let mut scratch = IRREGULAR.with(|c| c.take()).unwrap_or_default();
            if !series_fields(inst, sea, strips, &mut scratch) {
                match lines {
                    None => irregular_fields(inst, sea, strips, &mut scratch.fields),
                    Some(g) => direct_fields(inst, sea, strips, g, &mut scratch.fields),
                }
            }
            let f = &scratch.fields;
            let out = match lines {
                None => stations::<false, false, ALL, false, true>(inst, &k, strips, f),
                Some(_) => stations::<false, false, ALL, true, true>(inst, &k, strips, f),
            };
            IRREGULAR.with(|c| c.replace(Some(scratch)));
            out
        }
    }
}

thread_local! {
    /// The irregular sea's scratch (see [`IrregularScratch`]): grown on a thread's first
    /// evaluation at a station count and sea, then reused (no allocation in later evaluations).
    /// Boxed, so that moving it out and back moves a pointer.
    static IRREGULAR: std::cell::RefCell<Option<Box<IrregularScratch>>> = const { std::cell::RefCell::new(None) };
}

/// Forget the thread's Chebyshev series and its cached instants, so that the next evaluation
/// forms them afresh (tests comparing instruction sets).
#[cfg(test)]
pub(super) fn forget_irregular_series() {
    IRREGULAR.with(|c| *c.borrow_mut() = None);
}

/// Instants whose series coefficients are kept (an RK4 step evaluates at two new instants,
/// twice each; a third slot covers an observer whose time differs in the last bit).
const LEVELS: usize = 3;

/// What identifies a sea and interval: the sea's address and a few of its numbers (so that a
/// new sea at a freed address is not taken for the old one), and the interval's ends.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SeriesKey {
    sea: usize,
    components: usize,
    probe: [u64; 4],
    lo: u64,
    hi: u64,
}

impl SeriesKey {
    fn new(sea: &crate::waves::IrregularSea, lo: f64, hi: f64) -> Self {
        let nc = sea.components;
        Self {
            sea: sea as *const _ as usize,
            components: nc,
            probe: [
                sea.amplitude_m[0].to_bits(),
                sea.phase_rad[0].to_bits(),
                sea.phase_rad[nc - 1].to_bits(),
                sea.wavenumber_rad_m[nc - 1].to_bits(),
            ],
            lo: lo.to_bits(),
            hi: hi.to_bits(),
        }
    }

    /// Is this the key of `sea` over some interval?
    fn of_sea(&self, sea: &crate::waves::IrregularSea) -> bool {
        let any = Self::new(sea, 0.0, 0.0);
        (self.sea, self.components, self.probe) == (any.sea, any.components, any.probe)
    }
}

/// The elevation ζ (m, up) of `wave` at earth `x_m` and `t_s` with the ramp `(r, ṙ)`:
/// [`Wave::elevation_at`]'s, except that for an irregular sea at an instant whose series
/// coefficients this thread holds (the observer's at the CG: its instant is the step's last
/// stage's) it is `r Σ_n C_n T_n(u)`, a few dozen multiply–adds instead of a sum over the
/// components. The two agree to the series' tail and round-off (≈ 1e-15 of Σ|a_j|,
/// `waves::chebyshev`).
pub fn wave_elevation_m(wave: &Wave, x_m: f64, t_s: f64, ramp: (f64, f64)) -> f64 {
    if let Wave::Irregular(sea) = wave
        && let Some(z) = cached_elevation_m(sea, x_m, t_s)
    {
        return ramp.0 * z;
    }
    wave.elevation_at(x_m, t_s, ramp)
}

/// The unramped ζ at `(x_m, t_s)` from this thread's series of `sea`, when it holds that
/// instant's coefficients for an interval centred at `x_m + centre` (the CG's x, as the kernel
/// forms them) and `x_m` lies in it.
pub(super) fn cached_elevation_m(
    sea: &crate::waves::IrregularSea,
    x_m: f64,
    t_s: f64,
) -> Option<f64> {
    IRREGULAR.with(|c| {
        let held = c.try_borrow().ok()?;
        let scratch = held.as_ref()?;
        if !scratch.key?.of_sea(sea) {
            return None;
        }
        let series = scratch.series.as_ref()?;
        let x_centre = x_m + series.centre_m;
        let at = Some((t_s.to_bits(), x_centre.to_bits()));
        let (_, coeffs) = scratch.levels.iter().find(|l| l.0 == at)?;
        let u = (x_m - x_centre) / series.half_width_m;
        if u.is_nan() || u.abs() > 1.0 {
            return None;
        }
        let zeta = coeffs[..series.terms * crate::waves::chebyshev::FIELDS]
            .iter()
            .step_by(crate::waves::chebyshev::FIELDS);
        Some(chebyshev_sum(zeta, u))
    })
}

/// `Σ_n c_n T_n(u)` ([`crate::waves::chebyshev::chebyshev_t`], the same bits as
/// [`chebyshev_chunks`]): compiled with FMA where the CPU has it, since outside the kernel's
/// vector code `f64::mul_add` is a call to the library's `fma` (3 % of an irregular run, perf).
fn chebyshev_sum<'a>(c: impl Iterator<Item = &'a f64>, u: f64) -> f64 {
    #[inline(always)]
    fn body<'a>(c: impl Iterator<Item = &'a f64>, u: f64) -> f64 {
        let mut terms = c.zip(crate::waves::chebyshev::chebyshev_t(u));
        let first = terms.next().map_or(0.0, |(c, _)| *c);
        terms.fold(first, |sum, (c, t)| c.mul_add(t, sum))
    }
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    fn with_fma<'a>(c: impl Iterator<Item = &'a f64>, u: f64) -> f64 {
        body(c, u)
    }
    #[cfg(target_arch = "x86_64")]
    if crate::simd::simd_path() != crate::simd::SimdPath::Portable {
        // SAFETY: the AVX2 and AVX-512 paths are only chosen when the CPU reports FMA
        // (`simd::widest`).
        return unsafe { with_fma(c, u) };
    }
    body(c, u)
}

/// The coefficients at one instant, `(t bits, x_c bits)` (none yet: `None`).
type Level = (Option<(u64, u64)>, Vec<f64>);

/// A thread's irregular-sea scratch.
#[derive(Default)]
struct IrregularScratch {
    /// The kinematics at every station, [`N_FIELDS`] rows of the padded station count.
    fields: Vec<f64>,
    /// The Chebyshev series of the current sea over the current interval (`None` when the
    /// waves are too short for it), and what it was formed for.
    key: Option<SeriesKey>,
    series: Option<crate::waves::chebyshev::SeaExpansion>,
    scratch: crate::waves::chebyshev::SeriesScratch,
    /// Coefficients at recent instants: `(t bits, x_c bits)` and terms × FIELDS values.
    levels: [Level; LEVELS],
    next: usize,
    /// The series' time windows for the speed whose bits they hold (`None` inside when the
    /// sea has none), the window whose terms `window_terms` holds.
    windows: Option<(u64, Option<crate::waves::chebyshev::TimeWindows>)>,
    window: Option<i64>,
    window_terms: Vec<f64>,
}

/// Largest |sinθ| the series' interval covers (30°); beyond it the stations are summed
/// directly (a capsize-like attitude the model does not describe anyway).
const SERIES_SIN_THETA: f64 = 0.5;

/// The sea along the keel by its Chebyshev series (`waves::chebyshev`): the stations' earth
/// `x_k − x_G = x' cosθ + (VCG − z_k) sinθ` lie, for every |sinθ| ≤ [`SERIES_SIN_THETA`], in an
/// interval fixed by the hull, so one Bessel table serves the whole run and the coefficients
/// depend on the instant only (shared by the evaluations at the same time). Fills
/// `scratch.fields` (ramped) and returns true; false when the series does not apply or costs
/// more than the station-by-station rotation (prism only: a hull with lines always takes it).
///
/// Cost model, multiply–adds per evaluation: the series `N (5 N_c / 2 + 6 n)` (a bound on the
/// coefficients' share: three sums over at most N_c components per term at each new instant,
/// shared by the two evaluations per instant in RK4, plus the trigonometric factors; then per
/// station and term one Chebyshev recurrence step and five products) against the rotation's
/// `8 n N_c` (a complex rotation and five products per station and component). The bound
/// holds with or without time windows, which only make the coefficients cheaper where
/// instants are dense (`waves::chebyshev`, "Windows").
#[inline(always)]
fn series_fields(
    inst: &Snapshot,
    sea: &crate::waves::IrregularSea,
    strips: &UniformStrips,
    scratch: &mut IrregularScratch,
) -> bool {
    use crate::waves::chebyshev::{FIELDS, SeaExpansion};
    let (st, ct) = (inst.sin_theta, inst.cos_theta);
    if !(st.abs() <= SERIES_SIN_THETA && ct > 0.0) {
        return false;
    }
    let xs = strips.stations_m();
    let n = xs.len();
    let lines = strips.station_lines();
    // The interval: x' cosθ between x' cos30° and x', (VCG − z_k) sinθ within ± its largest
    // magnitude times sin30°.
    let reach = match lines {
        None => inst.vcg_m.abs(),
        Some(g) => g
            .keel_height_m
            .iter()
            .fold(inst.vcg_m.abs(), |m, z| m.max((inst.vcg_m - z).abs())),
    };
    let cos_max = (1.0 - SERIES_SIN_THETA * SERIES_SIN_THETA).sqrt();
    let lo = xs[0].min(xs[0] * cos_max) - reach * SERIES_SIN_THETA;
    let hi = xs[n - 1].max(xs[n - 1] * cos_max) + reach * SERIES_SIN_THETA;
    let nc = sea.components;
    let key = SeriesKey::new(sea, lo, hi);
    if scratch.key != Some(key) {
        scratch.key = Some(key);
        scratch.series = SeaExpansion::new(sea, lo, hi);
        for level in &mut scratch.levels {
            level.0 = None;
        }
        (scratch.windows, scratch.window) = (None, None);
        if let Some(s) = &scratch.series {
            scratch.scratch = s.scratch();
            for level in &mut scratch.levels {
                level.1.resize(FIELDS * s.terms, 0.0);
            }
        }
    }
    let Some(series) = &scratch.series else {
        return false;
    };
    let nt = series.terms;
    if lines.is_none() && nt * (5 * nc / 2 + 6 * n) >= 8 * n * nc {
        return false;
    }
    // The coefficients at this instant: cached, or formed into the oldest slot.
    let x_centre = inst.x_g_m + series.centre_m;
    let at = (inst.t_s.to_bits(), x_centre.to_bits());
    let slot = match scratch.levels.iter().position(|l| l.0 == Some(at)) {
        Some(i) => i,
        None => {
            let i = scratch.next;
            scratch.next = (i + 1) % LEVELS;
            let level = &mut scratch.levels[i];
            // Along the run's line `x_G = U t` the coefficients come from the instant's time
            // window (`waves::chebyshev`, "Windows"), elsewhere from the components directly.
            let speed = inst.speed_m_s;
            let on_line = inst.x_g_m.to_bits() == (speed * inst.t_s).to_bits();
            if on_line && scratch.windows.as_ref().map(|w| w.0) != Some(speed.to_bits()) {
                scratch.windows = Some((speed.to_bits(), series.time_windows(sea, speed)));
                scratch.window = None;
            }
            match scratch.windows.as_ref().and_then(|w| w.1.as_ref()) {
                Some(windows) if on_line => {
                    let index = windows.index(inst.t_s);
                    if scratch.window != Some(index) {
                        let terms = &mut scratch.window_terms;
                        series.window(sea, windows, index, &mut scratch.scratch, terms);
                        scratch.window = Some(index);
                    }
                    let terms = &scratch.window_terms;
                    let (t, work) = (inst.t_s, &mut scratch.scratch);
                    series.from_window(windows, index, terms, t, work, &mut level.1);
                }
                _ => {
                    series.coefficients(sea, x_centre, inst.t_s, &mut scratch.scratch, &mut level.1)
                }
            }
            level.0 = Some(at);
            i
        }
    };
    let coeffs = &scratch.levels[slot].1;
    let n_pad = n.div_ceil(LANES) * LANES;
    // Every value is written below, so the buffer is only sized (not cleared).
    let buf = &mut scratch.fields;
    buf.resize(N_FIELDS * n_pad, 0.0);
    let inv_half = 1.0 / series.half_width_m;
    // The stations' u = (x' cosθ + (VCG − z_k) sinθ − x_c)/H in a pass of their own (it
    // vectorises), parked in the last row (ζ_t), which each chunk's store overwrites only after
    // its u has been read; the padding repeats the last station.
    {
        let u = &mut buf[5 * n_pad..6 * n_pad];
        let u_of = |x: f64, below: f64| ((x * ct + below * st) - series.centre_m) * inv_half;
        match lines {
            None => {
                for (u, x) in u.iter_mut().zip(xs) {
                    *u = u_of(*x, inst.vcg_m);
                }
            }
            Some(g) => {
                for ((u, x), z) in u.iter_mut().zip(xs).zip(&g.keel_height_m) {
                    *u = u_of(*x, inst.vcg_m - z);
                }
            }
        }
        let last = u[n - 1];
        u[n..].fill(last);
    }
    let coeffs = &coeffs[..nt * FIELDS];
    let u_at = |buf: &[f64], j0: usize| -> V {
        buf[5 * n_pad + j0..5 * n_pad + j0 + LANES]
            .try_into()
            .expect("chunk of LANES")
    };
    // Two chunks at a time (`chebyshev_chunks`), a last odd chunk alone; each chunk stored
    // ramped, ζ_t in the last row.
    let paired = n_pad / (2 * LANES) * (2 * LANES);
    for j0 in (0..paired).step_by(2 * LANES) {
        let u: [V; 2] = [u_at(buf, j0), u_at(buf, j0 + LANES)];
        for (h, sums) in chebyshev_chunks(coeffs, u).iter().enumerate() {
            store_ramped(buf, n_pad, j0 + h * LANES, inst.ramp, sums);
        }
    }
    if paired < n_pad {
        let u: [V; 1] = [u_at(buf, paired)];
        store_ramped(
            buf,
            n_pad,
            paired,
            inst.ramp,
            &chebyshev_chunks(coeffs, u)[0],
        );
    }
    true
}

/// `Σ_n C_{f,n} T_n(u)` for the [`FIELDS`] series at `P` chunks of stations (coefficients
/// n-major in `coeffs`), by `T_{n+1} = 2u T_n − T_{n−1}`; `P` chunks at a time because the
/// recurrence's multiply–add is a dependency chain, and independent chains keep the FP ports
/// busy. Fused multiply–adds (one rounding each, the same bits on every path; see `simd.rs`):
/// half the instructions of a multiply and an add.
#[inline(always)]
fn chebyshev_chunks<const P: usize>(
    coeffs: &[f64],
    u: [V; P],
) -> [[V; crate::waves::chebyshev::FIELDS]; P] {
    use crate::waves::chebyshev::FIELDS;
    let mut acc = [[[0.0; LANES]; FIELDS]; P];
    let mut two_u = [[0.0; LANES]; P];
    for h in 0..P {
        for l in 0..LANES {
            two_u[h][l] = u[h][l] + u[h][l];
        }
    }
    let (mut t_prev, mut t_cur) = ([[1.0; LANES]; P], u);
    let mut terms = coeffs.chunks_exact(FIELDS);
    if let Some(c0) = terms.next() {
        for acc in &mut acc {
            for (a, &c) in acc.iter_mut().zip(c0) {
                *a = [c; LANES];
            }
        }
    }
    if let Some(c1) = terms.next() {
        for h in 0..P {
            for (a, &c) in acc[h].iter_mut().zip(c1) {
                for l in 0..LANES {
                    a[l] = c.mul_add(u[h][l], a[l]);
                }
            }
        }
    }
    for cm in terms {
        for h in 0..P {
            let mut t_next = [0.0; LANES];
            for l in 0..LANES {
                t_next[l] = two_u[h][l].mul_add(t_cur[h][l], -t_prev[h][l]);
            }
            for (a, &c) in acc[h].iter_mut().zip(cm) {
                for l in 0..LANES {
                    a[l] = c.mul_add(t_next[l], a[l]);
                }
            }
            (t_prev[h], t_cur[h]) = (t_cur[h], t_next);
        }
    }
    acc
}

/// The irregular sea summed directly at every station of a hull with lines (one `sin_cos` per
/// component and station, `IrregularSea::sums_at`): the fallback where the series does not
/// apply.
fn direct_fields(
    inst: &Snapshot,
    sea: &crate::waves::IrregularSea,
    strips: &UniformStrips,
    g: &StationLines,
    buf: &mut Vec<f64>,
) {
    let xs = strips.stations_m();
    let n = xs.len();
    let n_pad = n.div_ceil(LANES) * LANES;
    buf.clear();
    buf.resize(N_FIELDS * n_pad, 0.0);
    for j in 0..n_pad {
        let i = j.min(n - 1);
        let xk = inst.x_g_m
            + xs[i] * inst.cos_theta
            + (inst.vcg_m - g.keel_height_m[i]) * inst.sin_theta;
        for (f, v) in sea.sums_at(xk, inst.t_s).into_iter().enumerate() {
            buf[f * n_pad + j] = v;
        }
    }
    apply_ramp(buf, n_pad, inst.ramp);
}

/// Ramp the unramped sums in rows 0–4 of `buf` (Z, Z_x, W, W_x, W_t) into the fields
/// ([`ramped`]); ζ_t goes in the sixth row.
#[inline(always)]
fn apply_ramp(buf: &mut Vec<f64>, n_pad: usize, ramp: (f64, f64)) {
    buf.truncate(5 * n_pad);
    buf.resize(N_FIELDS * n_pad, 0.0);
    let (head, zt) = buf.split_at_mut(5 * n_pad);
    for i in 0..n_pad {
        let sums = std::array::from_fn(|f| head[f * n_pad + i]);
        let fields = ramped(ramp, sums);
        for (f, v) in fields[..5].iter().enumerate() {
            head[f * n_pad + i] = *v;
        }
        zt[i] = fields[5];
    }
}

/// The ramped fields ζ, ζ_x, w_w, w_x, w_t, ζ_t (rows of [`N_FIELDS`]) from the unramped sums
/// Z, Z_x, W, W_x, W_t and the ramp `(r, ṙ)`: ζ = r Z, ζ_x = r Z_x, w_w = r W, w_x = r W_x,
/// w_t = r W_t + ṙ W, ζ_t = −r W + ṙ Z (as `Wave::at`).
#[inline(always)]
fn ramped((r, r_dot): (f64, f64), [z, z_x, w, w_x, w_t]: [f64; 5]) -> [f64; N_FIELDS] {
    [
        r * z,
        z_x * r,
        r * w,
        w_x * r,
        r * w_t + r_dot * w,
        -r * w + r_dot * z,
    ]
}

/// One chunk of the series' unramped sums stored [`ramped`] at stations `j ..` of each of the
/// [`N_FIELDS`] rows (row f at `f · n_pad ..`). A function of its own, inlined, so that it
/// compiles into the caller's vector code: as a closure it stayed out of line and scalar, with
/// a division per chunk for its row iterator (9 % of an irregular run, perf).
#[inline(always)]
fn store_ramped(
    buf: &mut [f64],
    n_pad: usize,
    j: usize,
    ramp: (f64, f64),
    sums: &[V; crate::waves::chebyshev::FIELDS],
) {
    let mut out = [[0.0; LANES]; N_FIELDS];
    for l in 0..LANES {
        let fields = ramped(ramp, std::array::from_fn(|f| sums[f][l]));
        for (o, v) in out.iter_mut().zip(fields) {
            o[l] = v;
        }
    }
    for (f, o) in out.iter().enumerate() {
        buf[f * n_pad + j..][..LANES].copy_from_slice(o);
    }
}

/// Rows of the irregular fields: ζ, ζ_x, ζ_t, w_w, ∂w_w/∂x, ∂w_w/∂t (ramped, as `WavePoint`).
const N_FIELDS: usize = 6;

/// The irregular sea summed at every station into `buf` (row f at `f · n_pad ..`).
///
/// Cost model: per evaluation, two `sin_cos` per component (the phase at the first station and
/// the phase step between stations; `waves::sincos`, vectorised over components) and seven
/// scalar rotations for its phase at the eight lanes of a chunk; then per component and
/// station one complex multiply (the phase from the chunk's anchor) and five multiply–adds,
/// 16 flops, vectorised over the eight stations of a chunk, four components at a time so that
/// their rotation chains overlap and each chunk's sums are loaded and stored once per four.
#[inline(always)]
fn irregular_fields(
    inst: &Snapshot,
    sea: &crate::waves::IrregularSea,
    strips: &UniformStrips,
    buf: &mut Vec<f64>,
) {
    let xs = strips.stations_m();
    let n = xs.len();
    let chunks = n.div_ceil(LANES);
    let n_pad = chunks * LANES;
    let nc = sea.components;
    buf.clear();
    buf.reserve(N_FIELDS * n_pad + 4 * nc);
    buf.resize(5 * n_pad + 4 * nc, 0.0);
    let (acc, pre) = buf.split_at_mut(5 * n_pad);
    let ct = inst.cos_theta;
    // x_k = x_G + x' cosθ + VCG sinθ at the first station, stations `width` apart in x'.
    let xk0 = inst.x_g_m + xs[0] * ct + inst.vcg_m * inst.sin_theta;
    let dx = strips.width_m() * ct;
    let t = inst.t_s;
    // Pass 1, over components: the anchor and step phases (vectorises).
    {
        let (s0, rest) = pre.split_at_mut(nc);
        let (c0, rest) = rest.split_at_mut(nc);
        let (sd, cd) = rest.split_at_mut(nc);
        for j in 0..nc {
            let kj = sea.wavenumber_rad_m[j];
            let arg = kj * xk0 + sea.frequency_rad_s[j] * t + sea.phase_rad[j];
            (s0[j], c0[j]) = crate::waves::sincos::sin_cos_reduced(arg);
            (sd[j], cd[j]) = crate::waves::sincos::sin_cos_reduced(kj * dx);
        }
        // Arguments past the reduction's range (a record hours long) take the library's.
        for j in 0..nc {
            let kj = sea.wavenumber_rad_m[j];
            let arg = kj * xk0 + sea.frequency_rad_s[j] * t + sea.phase_rad[j];
            if arg.abs() > crate::waves::sincos::REDUCTION_LIMIT {
                (s0[j], c0[j]) = arg.sin_cos();
            }
        }
    }
    let pre: &[f64] = pre;
    let mut j = 0;
    while j + 4 <= nc {
        component_group::<4>(sea, pre, j, chunks, n_pad, acc, (xk0, dx, t));
        j += 4;
    }
    while j < nc {
        component_group::<1>(sea, pre, j, chunks, n_pad, acc, (xk0, dx, t));
        j += 1;
    }
    apply_ramp(buf, n_pad, inst.ramp);
}

/// Components `j0 .. j0 + G` added into the unramped sums `acc` (rows Z, Z_x, W, W_x, W_t).
#[inline(always)]
fn component_group<const G: usize>(
    sea: &crate::waves::IrregularSea,
    pre: &[f64],
    j0: usize,
    chunks: usize,
    n_pad: usize,
    acc: &mut [f64],
    (xk0, dx, t): (f64, f64, f64),
) {
    let nc = sea.components;
    let mut ps = [[0.0; LANES]; G];
    let mut pc = [[0.0; LANES]; G];
    let mut chunk_step = [(0.0, 0.0); G];
    let mut anchor = [(0.0, 0.0); G];
    let mut wts = [[0.0; 5]; G];
    for g in 0..G {
        let j = j0 + g;
        let (sd, cd) = (pre[2 * nc + j], pre[3 * nc + j]);
        let (mut s, mut c) = (0.0, 1.0);
        for l in 0..LANES {
            ps[g][l] = s;
            pc[g][l] = c;
            (s, c) = (s * cd + c * sd, c * cd - s * sd);
        }
        chunk_step[g] = (s, c);
        anchor[g] = (pre[j], pre[nc + j]);
        let (a, w, k) = (
            sea.amplitude_m[j],
            sea.frequency_rad_s[j],
            sea.wavenumber_rad_m[j],
        );
        wts[g] = [a, a * k, a * w, a * w * k, a * w * w];
    }
    let (zr, rest) = acc.split_at_mut(n_pad);
    let (zxr, rest) = rest.split_at_mut(n_pad);
    let (wr, rest) = rest.split_at_mut(n_pad);
    let (wxr, wtr) = rest.split_at_mut(n_pad);
    for ci in 0..chunks {
        let o = ci * LANES;
        if ci > 0 && o.is_multiple_of(ANCHOR_STATIONS) {
            // Re-anchor exactly (bounds the rotation's round-off, as for the regular wave).
            for (g, an) in anchor.iter_mut().enumerate() {
                let j = j0 + g;
                let arg = sea.wavenumber_rad_m[j] * (xk0 + o as f64 * dx)
                    + sea.frequency_rad_s[j] * t
                    + sea.phase_rad[j];
                *an = crate::waves::sincos::sin_cos(arg);
            }
        }
        let z: &mut V = (&mut zr[o..o + LANES]).try_into().expect("chunk");
        let zx: &mut V = (&mut zxr[o..o + LANES]).try_into().expect("chunk");
        let ww: &mut V = (&mut wr[o..o + LANES]).try_into().expect("chunk");
        let wx: &mut V = (&mut wxr[o..o + LANES]).try_into().expect("chunk");
        let wt: &mut V = (&mut wtr[o..o + LANES]).try_into().expect("chunk");
        let (mut az, mut azx, mut aw, mut awx, mut awt) = (*z, *zx, *ww, *wx, *wt);
        for g in 0..G {
            let (s0, c0) = anchor[g];
            let wg = wts[g];
            for l in 0..LANES {
                let sn = s0 * pc[g][l] + c0 * ps[g][l];
                let cs = c0 * pc[g][l] - s0 * ps[g][l];
                az[l] += wg[0] * cs;
                azx[l] -= wg[1] * sn;
                aw[l] += wg[2] * sn;
                awx[l] += wg[3] * cs;
                awt[l] += wg[4] * cs;
            }
            let (sch, cch) = chunk_step[g];
            anchor[g] = (s0 * cch + c0 * sch, c0 * cch - s0 * sch);
        }
        (*z, *zx, *ww, *wx, *wt) = (az, azx, aw, awx, awt);
    }
}

/// The wave phase `(sin, cos)` of `k x_k + ω t` over one chunk, advanced chunk by chunk by
/// rotation and re-anchored exactly every [`ANCHOR_STATIONS`].
struct Phase {
    s: V,
    c: V,
    /// Wavenumber k (rad/m) and frequency ω (rad/s).
    k: f64,
    om: f64,
    /// sin, cos of the phase step between neighbouring stations and across a whole chunk.
    step: (f64, f64),
    chunk: (f64, f64),
}

impl Phase {
    /// What calm water and irregular seas carry, which never read a phase: the one
    /// `Phase::new` gives for k = ω = 0, without its library `sin_cos`.
    const IDLE: Self = Self {
        s: [0.0; LANES],
        c: [0.0; LANES],
        k: 0.0,
        om: 0.0,
        step: (0.0, 1.0),
        chunk: (0.0, 1.0),
    };

    /// The phase of a wave `(k, ω)` over stations `width_m` apart at trim cosθ.
    fn new(k: f64, om: f64, width_m: f64, cos_theta: f64) -> Self {
        let step = (k * width_m * cos_theta).sin_cos();
        // The chunk's rotation, LANES = 2³ steps, by three angle doublings.
        let mut chunk = step;
        for _ in 0..3 {
            chunk = (
                2.0 * chunk.0 * chunk.1,
                (chunk.1 - chunk.0) * (chunk.1 + chunk.0),
            );
        }
        Self {
            s: [0.0; LANES],
            c: [0.0; LANES],
            k,
            om,
            step,
            chunk,
        }
    }

    /// Move to the chunk that starts at station index `j0`, position `x0`: exact there (the
    /// reference's own argument) every [`ANCHOR_STATIONS`], else one chunk's rotation on.
    #[inline(always)]
    fn move_to_chunk(&mut self, inst: &Snapshot, j0: usize, x0: f64) {
        if j0.is_multiple_of(ANCHOR_STATIONS) {
            let xk = inst.x_g_m + x0 * inst.cos_theta + inst.vcg_m * inst.sin_theta;
            let (mut s0, mut c0) = (self.k * xk + self.om * inst.t_s).sin_cos();
            let (sd, cd) = self.step;
            for l in 0..LANES {
                self.s[l] = s0;
                self.c[l] = c0;
                (s0, c0) = (s0 * cd + c0 * sd, c0 * cd - s0 * sd);
            }
        } else {
            let (sd, cd) = self.chunk;
            for l in 0..LANES {
                let (s, c) = (self.s[l], self.c[l]);
                self.s[l] = s * cd + c * sd;
                self.c[l] = c * cd - s * sd;
            }
        }
    }
}

/// One chunk of a warped hull's sections (see [`StationLines`]), borrowed from its arrays.
#[derive(Clone, Copy)]
struct ChunkLines<'a> {
    zk: &'a V,
    zs: &'a V,
    yc: &'a V,
    ys: &'a V,
    hc: &'a V,
    cot: &'a V,
    dcot: &'a V,
    beta: &'a V,
    dbeta: &'a V,
    cosb: &'a V,
    secb: &'a V,
}

/// The sections of a prism's chunk (never read: the prism's path takes its constants).
const PRISM_CHUNK: V = [0.0; LANES];

impl<'a> ChunkLines<'a> {
    const PRISM: ChunkLines<'static> = ChunkLines {
        zk: &PRISM_CHUNK,
        zs: &PRISM_CHUNK,
        yc: &PRISM_CHUNK,
        ys: &PRISM_CHUNK,
        hc: &PRISM_CHUNK,
        cot: &PRISM_CHUNK,
        dcot: &PRISM_CHUNK,
        beta: &PRISM_CHUNK,
        dbeta: &PRISM_CHUNK,
        cosb: &PRISM_CHUNK,
        secb: &PRISM_CHUNK,
    };

    /// Stations `j0 .. j0 + LANES` of `g` (a full chunk).
    #[inline(always)]
    fn at(g: &'a StationLines, j0: usize) -> Self {
        let pick =
            |v: &'a [f64]| -> &'a V { v[j0..j0 + LANES].try_into().expect("chunk of LANES") };
        ChunkLines {
            zk: pick(&g.keel_height_m),
            zs: pick(&g.keel_slope),
            yc: pick(&g.half_beam_m),
            ys: pick(&g.half_beam_slope),
            hc: pick(&g.chine_height_m),
            cot: pick(&g.cot_deadrise),
            dcot: pick(&g.cot_deadrise_slope_1_m),
            beta: pick(&g.deadrise_rad),
            dbeta: pick(&g.deadrise_slope_rad_m),
            cosb: pick(&g.cos_deadrise),
            secb: pick(&g.sec_deadrise),
        }
    }
}

/// The last, partial chunk of a warped hull's sections, padded with its last station (masked
/// out by the caller).
struct TailLines([V; 11]);

impl TailLines {
    fn new(g: &StationLines, j0: usize) -> Self {
        let n = g.half_beam_m.len();
        let pad = |v: &[f64]| -> V { std::array::from_fn(|l| v[(j0 + l).min(n - 1)]) };
        TailLines([
            pad(&g.keel_height_m),
            pad(&g.keel_slope),
            pad(&g.half_beam_m),
            pad(&g.half_beam_slope),
            pad(&g.chine_height_m),
            pad(&g.cot_deadrise),
            pad(&g.cot_deadrise_slope_1_m),
            pad(&g.deadrise_rad),
            pad(&g.deadrise_slope_rad_m),
            pad(&g.cos_deadrise),
            pad(&g.sec_deadrise),
        ])
    }

    fn chunk(&self) -> ChunkLines<'_> {
        let a = &self.0;
        ChunkLines {
            zk: &a[0],
            zs: &a[1],
            yc: &a[2],
            ys: &a[3],
            hc: &a[4],
            cot: &a[5],
            dcot: &a[6],
            beta: &a[7],
            dbeta: &a[8],
            cosb: &a[9],
            secb: &a[10],
        }
    }
}

/// `(sin δ, cos δ)` by Taylor series through δ⁷ and δ⁸, for |δ| ≤ [`SMALL_ANGLE`] (the first
/// terms left out, δ⁹/9! and δ¹⁰/10!, are below 1e-17 there).
#[inline(always)]
fn small_sin_cos(d: f64) -> (f64, f64) {
    let d2 = d * d;
    let s = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
    let c = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
    (s, c)
}

#[inline(always)]
fn stations<
    const REGULAR: bool,
    const DECAY: bool,
    const ALL: bool,
    const WARPED: bool,
    const IRREG: bool,
>(
    inst: &Snapshot,
    k: &Consts,
    strips: &UniformStrips,
    fields: &[f64],
) -> ForceIntegrals {
    let xs = strips.stations_m();
    let ctr = strips.transom_factors();
    let w = strips.width_m();
    let n = xs.len();
    let mut sums = Sums([[0.0; LANES]; N_SUMS]);
    // With only some sums used (`ALL` false) the compiler splits them into scalars and then
    // spends more instructions packing lanes than the unused sums would cost (callgrind: 58
    // instead of 47 per station); an opaque reference keeps them in memory, lane-parallel.
    let sums = if ALL {
        &mut sums
    } else {
        std::hint::black_box(&mut sums)
    };
    let (wk, om) = match inst.wave {
        Wave::Regular(r) => (r.wavenumber_rad_m, r.frequency_rad_s),
        Wave::Calm | Wave::Irregular(_) => (0.0, 0.0),
    };
    let n_pad = n.div_ceil(LANES) * LANES;
    let irr = |j0: usize| -> [V; N_FIELDS] {
        let mut f = [[0.0; LANES]; N_FIELDS];
        if IRREG {
            for (r, row) in f.iter_mut().enumerate() {
                let o = r * n_pad + j0;
                row.copy_from_slice(&fields[o..o + LANES]);
            }
        }
        f
    };
    let mut phase = if REGULAR {
        Phase::new(wk, om, w, inst.cos_theta)
    } else {
        Phase::IDLE
    };
    let full = n / LANES;
    for ci in 0..full {
        let j0 = ci * LANES;
        if REGULAR {
            phase.move_to_chunk(inst, j0, xs[j0]);
        }
        let x: &V = xs[j0..j0 + LANES].try_into().expect("chunk of LANES");
        let c: &V = ctr[j0..j0 + LANES].try_into().expect("chunk of LANES");
        let g = match strips.station_lines() {
            Some(g) if WARPED => ChunkLines::at(g, j0),
            _ => ChunkLines::PRISM,
        };
        chunk_sums::<REGULAR, DECAY, ALL, WARPED, IRREG>(
            k,
            x,
            c,
            w,
            &[true; LANES],
            &phase,
            &g,
            &irr(j0),
            sums,
        );
    }
    let rest = n - full * LANES;
    if rest > 0 {
        let j0 = full * LANES;
        if REGULAR {
            phase.move_to_chunk(inst, j0, xs[j0]);
        }
        // Pad the last chunk with its last station, masked out.
        let (mut x, mut c, mut valid) = ([xs[n - 1]; LANES], [1.0; LANES], [false; LANES]);
        for l in 0..rest {
            x[l] = xs[j0 + l];
            c[l] = ctr[j0 + l];
            valid[l] = true;
        }
        let tail = match strips.station_lines() {
            Some(g) if WARPED => Some(TailLines::new(g, j0)),
            _ => None,
        };
        let g = tail.as_ref().map_or(ChunkLines::PRISM, TailLines::chunk);
        chunk_sums::<REGULAR, DECAY, ALL, WARPED, IRREG>(
            k,
            &x,
            &c,
            w,
            &valid,
            &phase,
            &g,
            &irr(j0),
            sums,
        );
    }
    sums.finish::<ALL>(k)
}

/// One chunk's contributions (MODEL.md's section formulas, lane by lane).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn chunk_sums<
    const REGULAR: bool,
    const DECAY: bool,
    const ALL: bool,
    const WARPED: bool,
    const IRREG: bool,
>(
    k: &Consts,
    x: &V,
    c_tr: &V,
    w: f64,
    valid: &[bool; LANES],
    phase: &Phase,
    g: &ChunkLines,
    irr: &[V; N_FIELDS],
    sums: &mut Sums,
) {
    // The wave phase at each keel point: the straight keel's, turned by δ = −k z_k sinθ on a
    // warped hull.
    let (mut ph_s, mut ph_c) = (phase.s, phase.c);
    // Chunks whose keel lies on the baseline (z_k = 0 at every lane: the prismatic part of a
    // warped hull) need no correction.
    let raised = WARPED && g.zk.iter().any(|&z| z != 0.0);
    if REGULAR && raised {
        let mut big = false;
        for l in 0..LANES {
            let delta = k.dk * g.zk[l];
            big |= delta.abs() > SMALL_ANGLE;
            let (sd, cd) = small_sin_cos(delta);
            (ph_s[l], ph_c[l]) = (
                phase.s[l] * cd + phase.c[l] * sd,
                phase.c[l] * cd - phase.s[l] * sd,
            );
        }
        if big {
            for l in 0..LANES {
                let delta = k.dk * g.zk[l];
                if delta.abs() > SMALL_ANGLE {
                    let (sd, cd) = delta.sin_cos();
                    (ph_s[l], ph_c[l]) = (
                        phase.s[l] * cd + phase.c[l] * sd,
                        phase.c[l] * cd - phase.s[l] * sd,
                    );
                }
            }
        }
    }
    // Keel depth below the local surface d = z_k + ζ and immersion h.
    let mut d = [0.0; LANES];
    let mut h = [0.0; LANES];
    let mut any_wet = false;
    for l in 0..LANES {
        let zk = if WARPED {
            k.zk0 - x[l] * k.st - g.zk[l] * k.ct
        } else {
            k.zk0 - x[l] * k.st
        };
        d[l] = if REGULAR {
            zk + k.a[0] * ph_c[l]
        } else if IRREG {
            zk + irr[0][l]
        } else {
            zk
        };
        h[l] = d[l] * k.h_per_d;
        any_wet |= valid[l] & (h[l] > 0.0);
    }
    if !any_wet {
        return;
    }
    // The slam factor per lane: the prism's, or a warped hull's own per station (its β).
    let mut slam_at = [k.slam; LANES];
    if WARPED && k.mlm {
        for (r, &beta) in slam_at.iter_mut().zip(g.beta.iter()) {
            *r = SlamForce::Logvinovich.factor(beta, k.kw);
        }
    }
    let mut decay = [1.0; LANES];
    if DECAY {
        for l in 0..LANES {
            decay[l] = (-k.k * d[l].max(0.0)).exp();
        }
    }
    let s = &mut sums.0;
    for l in 0..LANES {
        let x = x[l];
        let h = h[l];
        let d = d[l];
        let wet = valid[l] & (h > 0.0);
        let hc = if WARPED { g.hc[l] } else { k.hc };
        let chine_dry = h < hc;
        // The lamina grows until the flow reaches the chine at h_c / k (h_c for von Kármán);
        // the added mass's lamina grows on beyond it where it continues.
        let lamina_short = if WARPED { h < hc / k.kw } else { h < k.hcw };
        let grow = lamina_short | k.continued;
        let slam = if grow { slam_at[l] } else { 1.0 };
        // Wave kinematics at x_k (zero in calm water).
        let (sn, cs) = (ph_s[l], ph_c[l]);
        let (zeta_x, zeta_t, ww0, ww_x, ww_t) = if REGULAR {
            (
                k.a[1] * sn,
                k.a[2] * sn + k.a[3] * cs,
                k.a[4] * sn,
                k.a[5] * cs,
                k.a[6] * cs + k.a[7] * sn,
            )
        } else if IRREG {
            (irr[1][l], irr[5][l], irr[2][l], irr[3][l], irr[4][l])
        } else {
            (0.0, 0.0, 0.0, 0.0, 0.0)
        };
        let x_dot = if WARPED {
            k.xd0 - x * k.tds - g.zk[l] * k.tdc
        } else {
            k.xd0 - x * k.tds
        };
        // Orbital velocity w_w, its felt rate ẇ_w and its slope ∂w_w/∂x'.
        let (ww, ww_dot, ww_slope) = if DECAY {
            let e = decay[l];
            (e * ww0, e * (ww_t + x_dot * ww_x), e * k.ct * ww_x)
        } else {
            (ww0, ww_t + x_dot * ww_x, k.ct * ww_x)
        };
        // ḋ, ḣ and ∂h/∂x' (on a warped hull the keel point z'_k = VCG − z_k below G, and
        // `∂d/∂x' = −sinθ − z_k' cosθ + ζ_x (cosθ − z_k' sinθ)`).
        let (b, area, m_a, m_a_dot, m_a_slope, h_dot);
        if WARPED {
            let (zk, zs) = (g.zk[l], g.zs[l]);
            let d_dot = k.dd0 - x * k.tdc + zk * k.tds + zeta_t + zeta_x * x_dot;
            h_dot = d_dot * k.h_per_d + d * k.h_rate_per_d;
            let dh_dx = ((-k.st - zs * k.ct) + zeta_x * (k.ct - zs * k.st)) * k.ihx;
            let (yc, cot) = (g.yc[l], g.cot[l]);
            b = if lamina_short { k.kw * h * cot } else { yc };
            let ca = if k.continued { k.kw * h * cot } else { b };
            area = if chine_dry {
                h * h * cot
            } else {
                hc * yc + 2.0 * yc * (h - hc)
            };
            // 2ċ and 2∂c/∂x' (planform and profile terms, MODEL.md).
            let (b_dot2, b_slope2) = if grow {
                (
                    2.0 * (k.kw * h_dot * cot),
                    2.0 * (k.kw * (dh_dx * cot + h * g.dcot[l])),
                )
            } else {
                (0.0, 2.0 * g.ys[l])
            };
            // C_m = (p0 + p1 β)² and ∂C_m/∂x' = 2 (p0 + p1 β) p1 ∂β/∂x' per station; m_a,
            // ṁ_a, ∂m_a/∂x' (+ ∂C_m/∂x' b²) over m_a_factor = (π/2) ρ.
            let r = k.p0 + k.p1 * g.beta[l];
            let cm = r * r;
            let cm_slope = 2.0 * r * k.p1 * g.dbeta[l];
            m_a = cm * (ca * ca);
            m_a_dot = cm * (ca * b_dot2);
            m_a_slope = cm * (ca * b_slope2) + cm_slope * (ca * ca);
        } else {
            let d_dot = k.dd0 - x * k.tdc + zeta_t + zeta_x * x_dot;
            h_dot = d_dot * k.h_per_d + d * k.h_rate_per_d;
            let dh_dx = k.dh_dx_keel + zeta_x * k.dh_dx_per_zeta_x;
            // Wetted half-width c and area A (geometric zones), ċ and ∂c/∂x' (lamina short of
            // the chine only).
            b = if lamina_short {
                h * k.cotw
            } else {
                k.half_beam
            };
            let ca = if k.continued { h * k.cotw } else { b };
            area = if chine_dry {
                h * h * k.cot
            } else {
                k.ar0 + k.beam * h
            };
            let (b_dot2, b_slope2) = if grow {
                (h_dot * k.cot2w, dh_dx * k.cot2w)
            } else {
                (0.0, 0.0)
            };
            // m_a = C_m (π/2) ρ b², ṁ_a = C_m π ρ b ḃ, ∂m_a/∂x' = C_m π ρ b ∂b/∂x', all over m_a_factor.
            m_a = ca * ca;
            m_a_dot = ca * b_dot2;
            m_a_slope = ca * b_slope2;
        }
        // Relative velocities U, V, the known part of V̇ and ∂V/∂x'.
        let rel = k.z_dot - ww;
        let u = k.uct - rel * k.st;
        let v = k.ust + rel * k.ct - k.td * x;
        let v_dot_no_accel = k.td * u - ww_dot * k.ct;
        // ∂V/∂x' = −θ̇ − cosθ ∂w_w/∂x' (MODEL.md), with ∂w_w/∂x' = cosθ ∂w_w/∂x already.
        let dv_dx = -k.td - k.ct * ww_slope;
        // f_h without the accelerations (over m_a_factor), f_cfd (over f_cfd_factor), f_b (over f_b_factor).
        // The wetting-rate terms ṁ_a V and U V ∂m_a/∂x' carry the slam factor.
        let momentum = if k.exit_rule & (h_dot < 0.0) {
            0.0
        } else {
            slam * m_a_dot * v
        };
        let m_a_slope = slam * m_a_slope;
        let f_h = momentum + m_a * v_dot_no_accel - u * (v * m_a_slope + m_a * dv_dx);
        let v2 = v * if k.signed { v.abs() } else { v };
        let f_cfd = if WARPED { g.cosb[l] * b * v2 } else { b * v2 };
        let f_b = area;
        // Weights: w C_tr for f_h and f_cfd, w (or w C_tr) for buoyancy, zero where dry.
        let wc = if wet { w * c_tr[l] } else { 0.0 };
        let wv = if wet { w } else { 0.0 };
        let wb = if k.transom_on_buoyancy { wc } else { wv };
        let wcx = wc * x;
        if ALL {
            let u_ma = u * m_a;
            let q = [
                m_a,
                m_a * ww_dot,
                m_a * ww,
                momentum,
                u * v * m_a_slope,
                u_ma * ww_slope,
                u_ma,
                f_h,
                f_cfd,
            ];
            for (j, qj) in q.iter().enumerate() {
                s[j][l] += wc * qj;
                s[MOMENTS + j][l] += wcx * qj;
            }
        } else {
            // Only what the motion needs: C_A, C_D (mass matrix), f_h, f_cfd.
            for (j, qj) in [(C_A, m_a), (F_H, f_h), (F_CFD, f_cfd)] {
                s[j][l] += wc * qj;
                s[MOMENTS + j][l] += wcx * qj;
            }
        }
        s[C_N][l] += wcx * x * m_a;
        s[F_B][l] += wb * f_b;
        s[M_B][l] += wb * x * f_b;
        s[VOLUME][l] += wv * area;
        s[HALF_BEAMS][l] += if WARPED { wv * (b * g.secb[l]) } else { wv * b };
        s[KEEL][l] += wv;
    }
}
