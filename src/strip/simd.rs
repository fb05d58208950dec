//! The uniform-strip kernel (`kernel.rs`) on the instruction set chosen by
//! [`crate::simd::simd_path`]: the same code compiled for the baseline target (SSE2 on x86-64),
//! for AVX2 and for AVX-512F. The section formulas use no fused multiply–add and sum lanes in a
//! fixed order; the irregular sea's Chebyshev series (`waves::chebyshev`, `series_fields`) use
//! `f64::mul_add`, one rounding on every path (the FMA instruction on AVX2+FMA and AVX-512F,
//! the library's `fma` on the baseline); so all three give the same bits and the choice
//! changes speed only.

use super::integrals::ForceIntegrals;
use super::kernel::body;
use super::quadrature::UniformStrips;
use super::section::Snapshot;
use crate::hull::PrismaticHull;
use crate::simd::{SimdPath, simd_path};

/// The integrals of `inst` over `strips` on the chosen path; with `ALL` false only those the
/// motion needs (the others NaN, see `kernel.rs`).
pub(crate) fn integrate_uniform<const ALL: bool>(
    inst: &Snapshot,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    integrate_on::<ALL>(simd_path(), inst, hull, strips)
}

/// The integrals on path `p`, which the CPU must support (as [`simd_path`] guarantees).
fn integrate_on<const ALL: bool>(
    p: SimdPath,
    inst: &Snapshot,
    hull: &PrismaticHull,
    strips: &UniformStrips,
) -> ForceIntegrals {
    match p {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX-512F and FMA (`simd::widest`).
        SimdPath::Avx512 => unsafe { integrate_avx512::<ALL>(inst, hull, strips) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: only chosen when the CPU reports AVX2 and FMA (`simd::widest`).
        SimdPath::Avx2 => unsafe { integrate_avx2::<ALL>(inst, hull, strips) },
        _ => body::<ALL>(inst, hull, strips),
    }
}

/// The kernel compiled once more per instruction set: each `name = "feature"` is [`body`]
/// with that target feature enabled, callable only where the CPU has it.
macro_rules! body_with_target_feature {
    ($($name:ident = $feature:literal),* $(,)?) => {$(
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        fn $name<const ALL: bool>(
            inst: &Snapshot,
            hull: &PrismaticHull,
            strips: &UniformStrips,
        ) -> ForceIntegrals {
            body::<ALL>(inst, hull, strips)
        }
    )*};
}

body_with_target_feature!(
    integrate_avx512 = "avx512f,fma",
    integrate_avx2 = "avx2,fma"
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::PlaningModel;
    use crate::model::ModelOptions;
    use crate::simd::widest;
    use crate::strip::Quadrature;
    use crate::water::Water;
    use crate::waves::{RegularWave, Wave};

    fn preset_b_like(sections: usize, options: ModelOptions) -> PlaningModel {
        let hull = crate::hull::MODEL_B;
        let water = Water::default();
        let wave = Wave::Regular(RegularWave::new(0.0255, 3.45, water.gravity_m_s2));
        PlaningModel::new(hull, water, 6.0, wave, options, sections, 1.2)
    }

    /// A Pierson–Moskowitz sea of 203 components from 2 to 18 rad/s (H_1/3 0.05 m, T_p 1.4 s).
    fn test_sea(model: &PlaningModel) -> crate::waves::IrregularSea {
        crate::waves::IrregularSea::from_spectrum(
            crate::waves::Spectrum::PiersonMoskowitz {
                significant_height_m: 0.05,
                peak_period_s: 1.4,
            },
            203,
            5,
            2.0,
            18.0,
            model.water.gravity_m_s2,
        )
    }

    fn bits(f: &ForceIntegrals) -> Vec<u64> {
        serde_json::to_value(f)
            .unwrap()
            .as_object()
            .unwrap()
            .values()
            .map(|v| v.as_f64().unwrap_or(f64::NAN).to_bits())
            .collect()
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
                let Quadrature::Uniform(strips) = &model.quadrature else {
                    unreachable!("PlaningModel::new builds uniform strips")
                };
                for i in 0..16 {
                    let t = 0.15 * i as f64;
                    let y = [-0.01 + 0.001 * i as f64, 0.07, 0.1, -0.3];
                    let inst = model.snapshot(t, &y);
                    let h = &model.hull;
                    let base = integrate_on::<true>(SimdPath::Portable, &inst, h, strips);
                    let motion = integrate_on::<false>(SimdPath::Portable, &inst, h, strips);
                    assert!(base.wetted_keel_m > 0.0);
                    for &p in &paths {
                        assert_eq!(integrate_on::<true>(p, &inst, h, strips), base, "{p:?}");
                        let m = integrate_on::<false>(p, &inst, h, strips);
                        // NaN ≠ NaN: compare bits, so the skipped coefficients match too.
                        assert_eq!(bits(&m), bits(&motion), "{p:?}");
                    }
                    assert_eq!(integrate_uniform::<true>(&inst, h, strips), base);
                    // What the motion needs is the same with or without the other coefficients.
                    for (a, b) in [
                        (motion.c_a, base.c_a),
                        (motion.c_d, base.c_d),
                        (motion.c_n, base.c_n),
                        (motion.f_h_no_accel_n, base.f_h_no_accel_n),
                        (motion.m_h_no_accel_n_m, base.m_h_no_accel_n_m),
                        (motion.f_cfd_n, base.f_cfd_n),
                        (motion.m_cfd_n_m, base.m_cfd_n_m),
                        (motion.f_b_n, base.f_b_n),
                        (motion.m_b_n_m, base.m_b_n_m),
                        (motion.wetted_area_m2, base.wetted_area_m2),
                        (motion.wetted_keel_m, base.wetted_keel_m),
                    ] {
                        assert_eq!(a.to_bits(), b.to_bits());
                    }
                    assert!(motion.c_b.is_nan() && motion.c_r.is_nan());
                }
            }
        }
    }

    #[test]
    fn an_irregular_sea_gives_the_direct_sum_on_every_instruction_set() {
        // The kernel sums the sea along the keel as a Chebyshev series (`waves::chebyshev`,
        // tail below 1e-15 of Σ|a_j|), or at 100 stations and 203 components rotates each
        // component's phase from station to station when that is cheaper; the node-by-node
        // path calls `Wave::at`, one sin_cos per component and station. They agree to
        // round-off (≈ 1e-14 of the sums; forces are sums of 100 stations: 1e-11 relative),
        // and every instruction set gives the same bits.
        use crate::strip::integrals::integrate_by_node;
        // 100 stations take the series, 12 the rotation (cheaper there by the cost model).
        for sections in [100, 12] {
            let mut model = preset_b_like(sections, ModelOptions::default());
            let sea = test_sea(&model);
            model.wave = Wave::Irregular(std::sync::Arc::new(sea));
            let Quadrature::Uniform(strips) = &model.quadrature else {
                unreachable!("PlaningModel::new builds uniform strips")
            };
            let paths: Vec<SimdPath> = [SimdPath::Portable, SimdPath::Avx2, SimdPath::Avx512]
                .into_iter()
                .filter(|&p| p <= widest())
                .collect();
            let rel = |a: f64, b: f64, scale: f64| (a - b).abs() / scale;
            for i in 0..12 {
                let t = 0.7 + 3.1 * i as f64;
                let y = [-0.02 + 0.003 * (i % 4) as f64, 0.07, 0.1, -0.3];
                let inst = model.snapshot(t, &y);
                let h = &model.hull;
                // Each path forms its own series (the thread's cached coefficients forgotten).
                super::super::kernel::forget_irregular_series();
                let base = integrate_on::<true>(SimdPath::Portable, &inst, h, strips);
                for &p in &paths {
                    super::super::kernel::forget_irregular_series();
                    assert_eq!(integrate_on::<true>(p, &inst, h, strips), base, "{p:?}");
                }
                let direct = integrate_by_node(&inst, h, &model.lines, &model.quadrature);
                let scale = direct.f_b_n.abs() + direct.f_h_no_accel_n.abs() + 1.0;
                assert!(rel(base.f_b_n, direct.f_b_n, scale) < 1e-11, "t {t}");
                assert!(
                    rel(base.f_h_no_accel_n, direct.f_h_no_accel_n, scale) < 1e-11,
                    "t {t}"
                );
                assert!(rel(base.f_cfd_n, direct.f_cfd_n, scale) < 1e-11, "t {t}");
                assert!(rel(base.m_h_no_accel_n_m, direct.m_h_no_accel_n_m, scale) < 1e-11);
                assert!((base.wetted_keel_m - direct.wetted_keel_m).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn the_elevation_from_a_held_series_equals_the_direct_sum() {
        // After an evaluation at t the thread holds that instant's coefficients, and the
        // elevation at the CG comes from the series: equal to the direct sum over the
        // components to the tail and round-off (1e-15 of Σ|a_j| each, taken 10× wider). At an
        // instant not held it is the direct sum itself, bit for bit.
        use crate::strip::wave_elevation_m;
        let mut model = preset_b_like(100, ModelOptions::default());
        let sea = std::sync::Arc::new(test_sea(&model));
        let sum_a: f64 = sea.amplitude_m.iter().sum();
        model.wave = Wave::Irregular(sea.clone());
        let Quadrature::Uniform(strips) = &model.quadrature else {
            unreachable!("PlaningModel::new builds uniform strips")
        };
        let ramp = (0.75, 0.1);
        for i in 0..8 {
            let t = 0.3 + 2.7 * i as f64;
            let inst = model.snapshot(t, &[-0.02, 0.07, 0.1, -0.3]);
            super::super::kernel::forget_irregular_series();
            let x = inst.x_g_m;
            let alone = model.wave.elevation_at(x, t, ramp);
            let cached = || super::super::kernel::cached_elevation_m(&sea, x, t);
            assert!(cached().is_none());
            assert_eq!(
                wave_elevation_m(&model.wave, x, t, ramp).to_bits(),
                alone.to_bits()
            );
            integrate_uniform::<false>(&inst, &model.hull, strips);
            assert!(cached().is_some(), "t {t}: the series holds this instant");
            let held = wave_elevation_m(&model.wave, x, t, ramp);
            assert_eq!(held.to_bits(), (ramp.0 * cached().unwrap()).to_bits());
            assert!(
                (held - alone).abs() < 1e-14 * sum_a,
                "t {t}: {held} vs {alone}"
            );
            let later = t + 0.001;
            assert!(super::super::kernel::cached_elevation_m(&sea, x, later).is_none());
            assert_eq!(
                wave_elevation_m(&model.wave, x, later, ramp).to_bits(),
                model.wave.elevation_at(x, later, ramp).to_bits()
            );
        }
    }
}

#[cfg(test)]
mod warped_tests {
    use crate::dynamics::PlaningModel;
    use crate::hull::HullLines;
    use crate::model::ModelOptions;
    use crate::strip::{Needed, Quadrature, QuadratureChoice, integrate, integrate_by_node};
    use crate::water::Water;
    use crate::waves::{RegularWave, Wave};

    /// The kernel's sums and the plain node-by-node statement of the same formulas differ by
    /// the order of summation and the rotated wave phase only: round-off of sums of ~200 terms
    /// that partly cancel (C_F, C_G change sign along the hull), relative to the larger.
    const SUM_ORDER_REL: f64 = 1e-9;

    #[test]
    fn warped_kernel_equals_the_node_by_node_formulas() {
        let hull = crate::hull::MODEL_B;
        let water = Water::default();
        // An irregular sea takes the kernel's Chebyshev series at each keel point.
        let sea = crate::waves::IrregularSea::from_spectrum(
            crate::waves::Spectrum::PiersonMoskowitz {
                significant_height_m: 0.05,
                peak_period_s: 1.4,
            },
            200,
            2,
            2.2,
            18.0,
            water.gravity_m_s2,
        );
        let waves = [
            Wave::Regular(RegularWave::new(0.0255, 1.2, water.gravity_m_s2)),
            Wave::Calm,
            Wave::Irregular(std::sync::Arc::new(sea)),
        ];
        for (wi, wave) in waves.into_iter().enumerate() {
            let calm = wi == 1;
            let model = PlaningModel::of_hull(
                hull,
                HullLines::FridsmaBow,
                water,
                6.0,
                wave,
                ModelOptions::default(),
                QuadratureChoice::Uniform { sections: 203 },
                1.2,
            );
            assert!(matches!(model.quadrature, Quadrature::Uniform(_)));
            for i in 0..16 {
                let t = 0.15 * i as f64;
                let y = [-0.03 + 0.001 * i as f64, 0.07, 0.1, -0.3];
                let inst = model.snapshot(t, &y);
                let fast = integrate(
                    &inst,
                    &model.hull,
                    &model.lines,
                    &model.quadrature,
                    Needed::All,
                );
                let plain = integrate_by_node(&inst, &model.hull, &model.lines, &model.quadrature);
                assert!(plain.wetted_keel_m > 0.0);
                let a = serde_json::to_value(fast).unwrap();
                let b = serde_json::to_value(plain).unwrap();
                for (k, va) in a.as_object().unwrap() {
                    let (va, vb) = (va.as_f64().unwrap(), b[k].as_f64().unwrap());
                    let scale = va.abs().max(vb.abs()).max(1e-6);
                    assert!(
                        (va - vb).abs() <= SUM_ORDER_REL * scale,
                        "{k} at state {i} (calm {calm}): kernel {va} vs by node {vb}"
                    );
                }
            }
        }
    }
}
