//! Which instruction set the vectorised loops run on (the uniform-strip kernel,
//! `strip/simd.rs`; the irregular sea's elevation, `waves::irregular`): the widest the CPU has,
//! chosen once per process. Each loop is compiled once per path from one body; the bodies use
//! no fused multiply–add except where they say so (`f64::mul_add`, one rounding on every path)
//! and add lanes in a fixed order, so every path gives the same bits and the choice changes
//! speed only. The environment variable `PLANING_SIMD` (`portable`, `avx2`, `avx512`) narrows
//! the choice, for measuring each path (benches/README.md); a path the CPU lacks is never
//! taken.

use std::sync::OnceLock;

/// An instruction-set path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum SimdPath {
    /// The baseline target's (SSE2 on x86-64; whatever the target has elsewhere).
    Portable,
    /// AVX2 with FMA, 256-bit vectors.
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
pub(crate) fn widest() -> SimdPath {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("fma")
        {
            return SimdPath::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            return SimdPath::Avx2;
        }
    }
    SimdPath::Portable
}

/// The path the vectorised loops take in this process: the widest the CPU has, narrowed by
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
