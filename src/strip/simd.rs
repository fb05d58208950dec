//! Which instruction set runs the uniform-strip kernel (`kernel.rs`): the same code compiled
//! for the baseline target (SSE2 on x86-64), for AVX2 and for AVX-512F, the widest the CPU has
//! chosen once per process. The kernel uses no fused multiply–add and sums lanes in a fixed
//! order, so all three give the same bits; the choice changes speed only. The environment
//! variable `PLANING_SIMD` (`portable`, `avx2`, `avx512`) narrows the choice, for measuring
//! each path (benches/README.md); a path the CPU lacks is never taken.

use super::integrals::ForceIntegrals;
use super::kernel::body;
use super::quadrature::UniformStrips;
use super::section::Instant;
use crate::hull::PrismaticHull;
use std::sync::OnceLock;

/// An instruction-set path of the kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum SimdPath {
    /// The baseline target's (SSE2 on x86-64; whatever the target has elsewhere).
    Portable,
    /// AVX2, 256-bit vectors.
    Avx2,
    /// AVX-512F, 512-bit vectors.
    Avx512,
}

impl SimdPath {
    /// The name `PLANING_SIMD` takes.
    pub fn name(self) -> &'static str {
        match self {
            SimdPath::Portable => "portable",
            SimdPath::Avx2 => "avx2",
            SimdPath::Avx512 => "avx512",
        }
    }
}

/// The widest path this CPU supports.
fn widest() -> SimdPath {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return SimdPath::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            return SimdPath::Avx2;
        }
    }
    SimdPath::Portable
}

/// The path the kernel takes in this process: the widest the CPU has, narrowed by
/// `PLANING_SIMD` if that names a narrower one. Chosen on first use.
pub fn simd_path() -> SimdPath {
    static CHOICE: OnceLock<SimdPath> = OnceLock::new();
    *CHOICE.get_or_init(|| {
        let best = widest();
        let asked = std::env::var("PLANING_SIMD").ok().and_then(|v| {
            [SimdPath::Portable, SimdPath::Avx2, SimdPath::Avx512]
                .into_iter()
                .find(|p| p.name() == v)
        });
        asked.map_or(best, |a| a.min(best))
    })
}

/// The integrals of `inst` over `strips` on the chosen path.
pub(crate) fn integrate_uniform(
    inst: &Instant,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    integrate_on(simd_path(), inst, hull, strips)
}

/// The integrals on path `p`, which the CPU must support (as [`simd_path`] guarantees).
fn integrate_on(
    p: SimdPath,
    inst: &Instant,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    match p {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX-512F (`widest`).
        SimdPath::Avx512 => unsafe { integrate_avx512(inst, hull, strips) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX2 (`widest`).
        SimdPath::Avx2 => unsafe { integrate_avx2(inst, hull, strips) },
        _ => body(inst, hull, strips),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn integrate_avx512(
    inst: &Instant,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    body(inst, hull, strips)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn integrate_avx2(inst: &Instant, hull: &PrismaticHull, strips: &UniformStrips) -> ForceIntegrals {
    body(inst, hull, strips)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::PlaningModel;
    use crate::model::ModelOptions;
    use crate::strip::Quadrature;
    use crate::water::Water;
    use crate::waves::{RegularWave, Wave};

    fn preset_b_like(sections: usize, options: ModelOptions) -> PlaningModel {
        let hull = PrismaticHull {
            length_m: 1.15,
            beam_m: 0.23,
            deadrise_rad: 20f64.to_radians(),
            lcg_from_transom_m: 0.44,
            vcg_m: 0.06,
            mass_kg: 7.39,
            gyradius_m: 0.29235,
        };
        let water = Water::default();
        let wave = Wave::Regular(RegularWave::new(0.0255, 3.45, water.gravity_m_s2));
        PlaningModel::new(hull, water, 6.0, wave, options, sections, 1.2)
    }

    #[test]
    fn every_instruction_set_gives_bit_identical_integrals() {
        // No fused multiply–add and lane sums in a fixed order: every path must reproduce the
        // baseline build bit for bit, so results do not depend on the CPU.
        let decay = ModelOptions {
            orbital_depth_decay: true,
            exit_rule: true,
            ..ModelOptions::default()
        };
        let paths: Vec<SimdPath> = [SimdPath::Portable, SimdPath::Avx2, SimdPath::Avx512]
            .into_iter()
            .filter(|&p| p <= widest())
            .collect();
        for (sections, options) in [(200, ModelOptions::default()), (37, decay)] {
            for calm in [false, true] {
                let mut model = preset_b_like(sections, options);
                if calm {
                    model.wave = Wave::Calm;
                }
                #[allow(irrefutable_let_patterns)] // other rules may join Quadrature
                let Quadrature::Uniform(strips) = &model.quadrature else {
                    unreachable!("PlaningModel::new builds uniform strips")
                };
                for i in 0..16 {
                    let t = 0.15 * i as f64;
                    let y = [-0.01 + 0.001 * i as f64, 0.07, 0.1, -0.3];
                    let inst = model.instant(t, &y);
                    let base = integrate_on(SimdPath::Portable, &inst, &model.hull, strips);
                    assert!(base.wetted_keel_m > 0.0);
                    for &p in &paths {
                        assert_eq!(integrate_on(p, &inst, &model.hull, strips), base, "{p:?}");
                    }
                    assert_eq!(integrate_uniform(&inst, &model.hull, strips), base);
                }
            }
        }
    }
}
