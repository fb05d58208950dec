//! The irregular sea along a stretch of keel as a Chebyshev series in x, one series per
//! instant, its coefficients themselves Chebyshev series in time over short windows (MODEL.md,
//! "Irregular head seas"; the speed-up of issue 13).
//!
//! Over an interval `x ∈ [x_c − H, x_c + H]`, with `u = (x − x_c)/H ∈ [−1, 1]` and
//! `c_j = k_j H`, each component's phase is `ψ_j = Ψ_j + c_j u` with `Ψ_j = k_j x_c + ω_j t + φ_j`,
//! and the Jacobi–Anger expansion (Abramowitz & Stegun 1964, 9.1.44–45; with `T_n(cos φ) = cos nφ`)
//! `e^{i c u} = Σ_n ε_n iⁿ J_n(c) T_n(u)` (ε_0 = 1, ε_n = 2) turns every kinematic sum of
//! `waves::irregular` into `Σ_n C_n T_n(u)` with
//! `C_n = Σ_j w_j ε_n J_n(c_j) Re(iⁿ e^{iΨ_j})` for the cosine sums ζ and ∂w_w/∂t and
//! `Im(iⁿ e^{iΨ_j})` for the sine sum w_w; `w_j` the component's weight (a, a ω, a ω²). The
//! slopes ζ_x = ∂ζ/∂x and ∂w_w/∂x are the derivatives of the ζ and w_w series (Chebyshev
//! differentiation, Mason & Handscomb 2003, §2.4.5: `b_{n−1} = b_{n+1} + 2n a_n`, b_0 halved,
//! over H), so each instant costs three sums per term and component, not five. The Bessel table `ε_n J_n(c_j)` depends on the interval only, so it is formed
//! once; the coefficients depend on the instant only (not on the attitude), so evaluations at
//! the same time (an RK4 step's two middle stages, its last stage and the observer) share them.
//!
//! Truncation: `|J_n(c)|` falls faster than geometrically once n > c, and `J_n(c)` grows with c
//! for n > c, so the series is cut after the first N terms for which the tail of the largest
//! c, `Σ_{n≥N} ε_n |J_n(c_max)| max(1, n²/c_max)`, is below [`TAIL_TOLERANCE`]: ζ, w_w and
//! ∂w_w/∂t are then within `TAIL_TOLERANCE · Σ_j |w_j|` of the direct sum and the slopes
//! (`|T_n'| ≤ n²`) within `TAIL_TOLERANCE · k_max Σ_j |w_j|`, plus round-off. For a 1.15 m keel and a
//! Pierson–Moskowitz sea cut at 4 ω_p (T_p 1.4 s), `c_max ≈ 20` and N ≈ 50.
//!
//! Sums: each instant's coefficients are a product of the table `ε_n s_n J_n(c_j)` (terms ×
//! components) with three vectors of weighted factors (`w_j cos Ψ_j` or `w_j sin Ψ_j`, which
//! one by the parity of n). They are formed with the terms in the vector lanes: the rows of one
//! parity in blocks of [`BLOCK`], [`TILE`] blocks to a register tile, and for each component in
//! turn its column of the tile times its three factors added into the tile's accumulators. So
//! every sum runs over the components in order, one fused multiply–add each, with no sums
//! across lanes, and a factor loaded once serves a whole tile.
//!
//! Triangle: a long wave's `J_n(c_j)` is negligible long before the series ends (below 1e-20
//! from n ≈ 25 for c_j ≈ 3, against N ≈ 55 for c_max ≈ 21). Each component's sums in a tile
//! therefore stop after its last row block with an entry of at least `δ = TAIL_TOLERANCE / N³`;
//! the entries left out change ζ, w_w, ∂w_w/∂t by at most `N δ Σ_j |w_j| ≤ TAIL_TOLERANCE
//! Σ_j |w_j| / N²` and the slopes (`|T_n'| ≤ n²`) by at most `δ Σ_n n² Σ_j |w_j| / H ≤
//! TAIL_TOLERANCE Σ_j |w_j| / H`, within the tail's bound above wherever c_max ≥ 1. For a
//! Pierson–Moskowitz sea from ω_p/2 to 4 ω_p this is about three quarters of the full table's
//! multiply–adds (blocks of eight rows, each a multiple of sixteen terms, are kept whole).
//!
//! Windows: along a run the interval's centre advances with the body, `x_c = U t + x_0`, so
//! `Ψ_j(t) = Ψ_j(t_w) + Ω_j (t − t_w)` with the encounter frequency `Ω_j = ω_j + k_j U`, and
//! over a window `|t − t_w| ≤ τ` the same expansion in `s = (t − t_w)/τ`,
//! `e^{iΩ_j (t − t_w)} = Σ_m ε_m iᵐ J_m(Ω_j τ) T_m(s)`, makes every coefficient a Chebyshev
//! series in time: `C_{f,n}(t) = Σ_m D_{f,n,m} T_m(s)`, where `D_{·,·,m}` are the sums above
//! with `e^{iΨ_j}` replaced by `iᵐ ε_m J_m(Ω_j τ) e^{iΨ_j(t_w)}` ([`TimeWindows`]). A window
//! costs M of those sums (fewer in effect: a component's `J_m(Ω_j τ)` is negligible once m
//! passes its encounter phase `Ω_j τ`, and the slow components, first in the sea, are left
//! out of such terms) and one `sin_cos` per component; each instant in it then costs
//! `3 N M` multiply–adds instead of `3 N N_c` and `N_c` `sin_cos`. The windows are fixed in
//! time (window w is `[2wτ, 2(w+1)τ)`), τ = [`WINDOW_PHASE_RAD`]` / Ω_max`, so an instant's
//! coefficients depend on the instant alone, not on which instants came before. M is cut
//! where the tail `Σ_{m≥M} ε_m |J_m(Ω_max τ)|` falls below `δ_t = TAIL_TOLERANCE / (2N)`,
//! and a term's components are left out only before its first amplitude `ε_m |J_m(Ω_j τ)|`
//! of at least `δ_t / M`. Each moves a coefficient `C_n` by at most `δ_t ε_n |J_n(c_j)|` per
//! unit weight, so the N-term series by at most `δ_t Σ_n ε_n |J_n(c_j)| ≤ 2N δ_t`: together at
//! most `2 TAIL_TOLERANCE Σ_j |w_j|`, twice the bound above (the slopes `k_max` times that, by
//! Cauchy–Schwarz with `Σ_n n² J_n(c)² = c²/2`). For preset B at V/√L 6 in a Pierson–Moskowitz sea to 4 ω_p,
//! `Ω_max ≈ 215 rad/s`, τ ≈ 19 ms (a window of 37 RK4 steps of 1 ms, 74 instants) and M = 25.
//!
//! Bessel functions by Miller's backward recurrence `J_{n−1} = (2n/c) J_n − J_{n+1}`, normalised
//! by `J_0 + 2 Σ_k J_{2k} = 1` (A&S 9.1.27, 9.1.46, 9.12; stable for every n below the start).

use super::IrregularSea;

/// The series' kinematic sums, in this order: ζ, ζ_x, w_w, ∂w_w/∂x, ∂w_w/∂t (unramped, as
/// [`IrregularSea::sums_at`]).
pub const FIELDS: usize = 5;
/// The most terms a series may have (beyond it the caller sums directly).
pub const MAX_TERMS: usize = 192;
/// Largest tail `Σ_{n≥N} ε_n |J_n(c_max)|` left out.
pub const TAIL_TOLERANCE: f64 = 1e-15;
/// The sums formed per term and component: ζ, w_w, ∂w_w/∂t (rows 0, 2, 4 of [`FIELDS`]); the
/// slopes (rows 1, 3) follow by differentiation.
const SUMMED: usize = 3;

/// Components are taken in blocks of this many (padded with zero weights), so the sums over
/// components vectorise and every instruction set adds them in the same order.
pub const BLOCK: usize = 8;

/// [`BLOCK`] consecutive values on a 64-byte boundary: one AVX-512 register, or two AVX2 ones,
/// loaded without splitting a cache line (a `Vec<f64>` is only 16-byte aligned, and three in
/// four of its 64-byte loads then straddle two lines: a third slower here).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(align(64))]
struct Block([f64; BLOCK]);

/// The values of `blocks`, in order, as one slice (so that loops over them vectorise as loops
/// over values do: LLVM's loop vectoriser handles the kernels below, its SLP pass on eight
/// unrolled lanes does not).
fn flat(blocks: &[Block]) -> &[f64] {
    // SAFETY: as in `flat_mut`.
    unsafe { std::slice::from_raw_parts(blocks.as_ptr().cast::<f64>(), blocks.len() * BLOCK) }
}

/// [`flat`], writable.
fn flat_mut(blocks: &mut [Block]) -> &mut [f64] {
    let len = blocks.len() * BLOCK;
    // SAFETY: `Block` is `repr(align(64))` around `[f64; BLOCK]` with BLOCK = 8, so its size is
    // exactly BLOCK f64s with no padding and the blocks of a slice are contiguous values; the
    // borrow of `blocks` is carried by the result.
    unsafe { std::slice::from_raw_parts_mut(blocks.as_mut_ptr().cast::<f64>(), len) }
}

/// Row blocks of one parity summed together per component (module docs, "Sums"): a tile's
/// `TILE × SUMMED` lane accumulators stay in registers (12 of AVX-512's 32; 24 of AVX2's 16,
/// which then spill some, at no cost to the bits).
const TILE: usize = 4;

/// Components `from .. to` of one register tile whose sums run over its first `blocks` row
/// blocks (the rest of their entries in the tile are below [`dropped_entry`]).
#[derive(Clone, Copy, Debug)]
struct Segment {
    tile: usize,
    from: usize,
    to: usize,
    blocks: usize,
}

/// The Bessel table and weights of one sea over one interval.
#[derive(Clone, Debug)]
pub struct SeaExpansion {
    /// Centre x_c and half-width H of the interval (m, in the caller's x).
    pub centre_m: f64,
    pub half_width_m: f64,
    /// Terms N of every series.
    pub terms: usize,
    /// Blocks of [`BLOCK`] components (the last padded with zero weights) in the weights and
    /// trigonometric factors.
    blocks: usize,
    /// Per parity p of n, `s_n ε_n J_n(c_j)` of term n = p + 2i at block
    /// `(tile · N_c + j) · TILE + r` with `i = BLOCK (TILE · tile + r) + lane` (zero past the
    /// last term); `s_n` = +1 for n mod 4 in {0, 1}, −1 for {2, 3} (the sign of iⁿ's real or
    /// imaginary part).
    bessel: [Vec<Block>; 2],
    /// Per parity, the runs of components each tile sums, tile by tile and in component order
    /// (module docs, "Triangle").
    segments: [Vec<Segment>; 2],
    /// Weights per summed field, block `field · blocks + j / BLOCK`: a, a ω, a ω².
    weights: Vec<Block>,
}

/// What [`SeaExpansion::coefficients`] works in (from [`SeaExpansion::scratch`]).
#[derive(Clone, Debug, Default)]
pub struct SeriesScratch {
    /// sin Ψ_j and cos Ψ_j, a block per [`BLOCK`] components.
    sin: Vec<Block>,
    cos: Vec<Block>,
    /// The weighted trigonometric factors of even and odd terms, `field · blocks + block`.
    even: Vec<Block>,
    odd: Vec<Block>,
    /// A time window's amplitudes `iᵐ ε_m J_m(d_j) e^{iΨ_j}`, real and imaginary parts.
    re: Vec<Block>,
    im: Vec<Block>,
    /// The three summed rows, `n · SUMMED + f`.
    summed: Vec<f64>,
}

/// Terms n of parity p below `terms`: p, p + 2, …
fn rows_of_parity(terms: usize, p: usize) -> usize {
    (terms + 1).saturating_sub(p) / 2
}

/// Is summed field f a cosine sum (ζ, ∂w_w/∂t) rather than a sine sum (w_w)?
const COSINE: [bool; SUMMED] = [true, false, true];

impl SeaExpansion {
    /// The expansion of `sea` over `[lo_m, hi_m]`, or `None` when it needs more than
    /// [`MAX_TERMS`] terms (the waves are too short for the interval).
    pub fn new(sea: &IrregularSea, lo_m: f64, hi_m: f64) -> Option<Self> {
        let half = 0.5 * (hi_m - lo_m);
        let centre = 0.5 * (hi_m + lo_m);
        if !(half > 0.0 && half.is_finite() && centre.is_finite()) {
            return None;
        }
        let nc = sea.components;
        let c_max = sea.wavenumber_rad_m.iter().copied().fold(0.0, f64::max) * half;
        // The number of terms from the largest c: the tail of Σ ε_n |J_n(c_max)| max(1, n²/c).
        let terms = terms_for_tail(c_max, TAIL_TOLERANCE, |n| ((n * n) as f64 / c_max).max(1.0))?;
        let blocks = nc.div_ceil(BLOCK);
        let drop = dropped_entry(terms);
        let tiles = [0, 1].map(|p| rows_of_parity(terms, p).div_ceil(BLOCK * TILE));
        let mut bessel = tiles.map(|t| vec![Block::default(); t * nc * TILE]);
        for j in 0..nc {
            let jn = bessel_j(sea.wavenumber_rad_m[j] * half, terms);
            for (n, v) in jn.iter().enumerate() {
                let eps = if n == 0 { 1.0 } else { 2.0 };
                let sign = if n % 4 < 2 { 1.0 } else { -1.0 };
                let (p, i) = (n % 2, n / 2);
                let (row_block, lane) = (i / BLOCK, i % BLOCK);
                let (tile, r) = (row_block / TILE, row_block % TILE);
                bessel[p][(tile * nc + j) * TILE + r].0[lane] = sign * eps * v;
            }
        }
        // Each component's row blocks in a tile up to its last with an entry of at least
        // `drop`, in runs of components with the same count.
        let segments = [0, 1].map(|p| {
            let mut runs: Vec<Segment> = Vec::new();
            for tile in 0..tiles[p] {
                for j in 0..nc {
                    let at = &bessel[p][(tile * nc + j) * TILE..(tile * nc + j + 1) * TILE];
                    let blocks = at
                        .iter()
                        .rposition(|b| b.0.iter().any(|v| v.abs() >= drop))
                        .map_or(0, |r| r + 1);
                    match runs.last_mut() {
                        Some(s) if s.tile == tile && s.to == j && s.blocks == blocks => s.to += 1,
                        _ if blocks == 0 => {}
                        _ => runs.push(Segment {
                            tile,
                            from: j,
                            to: j + 1,
                            blocks,
                        }),
                    }
                }
            }
            runs
        });
        let mut weights = vec![Block::default(); SUMMED * blocks];
        for j in 0..nc {
            let (a, w) = (sea.amplitude_m[j], sea.frequency_rad_s[j]);
            for (f, v) in [a, a * w, a * w * w].into_iter().enumerate() {
                weights[f * blocks + j / BLOCK].0[j % BLOCK] = v;
            }
        }
        Some(Self {
            centre_m: centre,
            half_width_m: half,
            terms,
            blocks,
            bessel,
            segments,
            weights,
        })
    }

    /// Table entries each instant's sums run over (module docs, "Triangle"): per summed field,
    /// one multiply–add per entry (the padding past the last term not counted).
    pub fn summed_entries(&self) -> usize {
        (0..2)
            .map(|p| {
                let rows = rows_of_parity(self.terms, p);
                self.segments[p]
                    .iter()
                    .map(|s| {
                        let first = s.tile * TILE * BLOCK;
                        let covered = (first + s.blocks * BLOCK).min(rows) - first;
                        (s.to - s.from) * covered
                    })
                    .sum::<usize>()
            })
            .sum()
    }

    /// Scratch for [`Self::coefficients`], sized for this expansion.
    pub fn scratch(&self) -> SeriesScratch {
        let zeros = |n: usize| vec![Block::default(); n];
        SeriesScratch {
            sin: zeros(self.blocks),
            cos: zeros(self.blocks),
            even: zeros(SUMMED * self.blocks),
            odd: zeros(SUMMED * self.blocks),
            re: zeros(self.blocks),
            im: zeros(self.blocks),
            summed: vec![0.0; SUMMED * self.terms],
        }
    }

    /// The coefficients `C_{f,n}` at `out[n · FIELDS + f]` of the five sums at time `t_s`,
    /// with the interval's centre at earth x `x_centre_m`; `scratch` from [`Self::scratch`].
    #[inline(always)]
    pub fn coefficients(
        &self,
        sea: &IrregularSea,
        x_centre_m: f64,
        t_s: f64,
        scratch: &mut SeriesScratch,
        out: &mut [f64],
    ) {
        self.phases(sea, x_centre_m, t_s, scratch);
        let SeriesScratch {
            sin,
            cos,
            even,
            odd,
            summed,
            ..
        } = scratch;
        summed.resize(SUMMED * self.terms, 0.0);
        self.products(sea, flat(cos), flat(sin), 0, even, odd, summed);
        self.finish(summed, out);
    }

    /// `(sin Ψ_j, cos Ψ_j)` into the scratch, `Ψ_j = k_j x_c + ω_j t + φ_j`, branch-free so that
    /// it vectorises (the padding keeps its zeros, against zero weights); arguments past the
    /// reduction's range (records hours long) then take the library's.
    #[inline(always)]
    fn phases(&self, sea: &IrregularSea, x_centre_m: f64, t_s: f64, scratch: &mut SeriesScratch) {
        use super::sincos::{REDUCTION_LIMIT, sin_cos_reduced};
        let (sn, cs) = (flat_mut(&mut scratch.sin), flat_mut(&mut scratch.cos));
        let args = sea
            .wavenumber_rad_m
            .iter()
            .zip(&sea.frequency_rad_s)
            .zip(&sea.phase_rad)
            .map(|((k, w), p)| k * x_centre_m + w * t_s + p);
        for ((s, c), arg) in sn.iter_mut().zip(cs.iter_mut()).zip(args.clone()) {
            (*s, *c) = sin_cos_reduced(arg);
        }
        // Any argument past the reduction's range? (An OR of comparisons, so that it vectorises.)
        if args
            .clone()
            .fold(false, |far, arg| far | (arg.abs() > REDUCTION_LIMIT))
        {
            for (j, arg) in args.enumerate() {
                if arg.abs() > REDUCTION_LIMIT {
                    (sn[j], cs[j]) = arg.sin_cos();
                }
            }
        }
    }

    /// The three summed rows `summed[n · SUMMED + f]` of the series for components whose
    /// `e^{iΨ_j}` is replaced by `re_j + i im_j` (so `cos Ψ_j, sin Ψ_j` give the instant's
    /// coefficients, and a time window's amplitudes give its terms, [`TimeWindows`]);
    /// components before `first` are left out (their entries are negligible, "Windows").
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn products(
        &self,
        sea: &IrregularSea,
        re: &[f64],
        im: &[f64],
        first: usize,
        even: &mut [Block],
        odd: &mut [Block],
        summed: &mut [f64],
    ) {
        let (nb, nt) = (self.blocks, self.terms);
        // Per field the weight times, for even n, Re z (cosine sums: Re iⁿ z = s_n Re z)
        // or Im z (sine sums: s_n Im z), and for odd n −Im z (cosine) or Re z (sine), at
        // block `field · blocks + b` of `even` and `odd`.
        let (even_at, odd_at) = (flat_mut(even), flat_mut(odd));
        let np = nb * BLOCK;
        for (f, &cosine) in COSINE.iter().enumerate() {
            let w = flat(&self.weights[f * nb..(f + 1) * nb]);
            let (at_even, at_odd, odd_sign) = if cosine {
                (re, im, -1.0)
            } else {
                (im, re, 1.0)
            };
            let e = &mut even_at[f * np..(f + 1) * np];
            for ((e, w), x) in e.iter_mut().zip(w).zip(at_even) {
                *e = w * x;
            }
            let d = &mut odd_at[f * np..(f + 1) * np];
            for ((d, w), x) in d.iter_mut().zip(w).zip(at_odd) {
                *d = w * (odd_sign * x);
            }
        }
        let (even, odd): (&[f64], &[f64]) = (even_at, odd_at);
        // Per parity and register tile, every component's factors times its column of the
        // table into the tile's accumulators (module docs, "Sums"), then out to the rows.
        let summed = &mut summed[..nt * SUMMED];
        let nc = sea.components;
        for (p, x) in [even, odd].into_iter().enumerate() {
            let rows = rows_of_parity(nt, p);
            let mut segments = self.segments[p].iter().peekable();
            for tile in 0..rows.div_ceil(BLOCK * TILE) {
                let mut acc = [[[0.0; BLOCK]; SUMMED]; TILE];
                while let Some(s) = segments.next_if(|s| s.tile == tile) {
                    let from = s.from.max(first);
                    if from >= s.to {
                        continue;
                    }
                    let table =
                        &self.bessel[p][(tile * nc + from) * TILE..(tile * nc + s.to) * TILE];
                    let x: [&[f64]; SUMMED] =
                        std::array::from_fn(|f| &x[f * np + from..f * np + s.to]);
                    match s.blocks {
                        1 => tile_sums::<1>(table, x, &mut acc),
                        2 => tile_sums::<2>(table, x, &mut acc),
                        3 => tile_sums::<3>(table, x, &mut acc),
                        _ => tile_sums::<TILE>(table, x, &mut acc),
                    }
                }
                for (r, a) in acc.iter().enumerate() {
                    for lane in 0..BLOCK {
                        let i = (tile * TILE + r) * BLOCK + lane;
                        if i < rows {
                            for (f, a) in a.iter().enumerate() {
                                summed[(p + 2 * i) * SUMMED + f] = a[lane];
                            }
                        }
                    }
                }
            }
        }
    }

    /// The five rows `out[n · FIELDS + f]` from the three summed ones: ζ, w_w, ∂w_w/∂t as
    /// they are, ζ_x = ∂ζ/∂x (row 1 from row 0) and ∂w_w/∂x (row 3 from row 2) by
    /// differentiation: b_{n−1} = b_{n+1} + 2n a_n from b_N = b_{N+1} = 0, b_0 halved, all
    /// over H. One pass from the last term down, each term's five values written together.
    #[inline(always)]
    fn finish(&self, summed: &[f64], out: &mut [f64]) {
        let nt = self.terms;
        let inv_h = 1.0 / self.half_width_m;
        // (b_{n+1}, b_{n+2}) of ζ and of w_w.
        let (mut z1, mut z2, mut w1, mut w2) = (0.0, 0.0, 0.0, 0.0);
        let rows = out[..nt * FIELDS]
            .chunks_exact_mut(FIELDS)
            .zip(summed[..nt * SUMMED].chunks_exact(SUMMED))
            .enumerate()
            .rev();
        for (n, (o, a)) in rows {
            let (o, a): (&mut [f64; FIELDS], &[f64; SUMMED]) = (
                o.try_into().expect("FIELDS values"),
                a.try_into().expect("SUMMED values"),
            );
            (o[0], o[2], o[4]) = (a[0], a[1], a[2]);
            if n == 0 {
                (o[1], o[3]) = (0.5 * z1 * inv_h, 0.5 * w1 * inv_h);
            } else {
                (o[1], o[3]) = (z1 * inv_h, w1 * inv_h);
                let two_n = 2.0 * n as f64;
                (z2, z1) = (z1, z2 + two_n * a[0]);
                (w2, w1) = (w1, w2 + two_n * a[1]);
            }
        }
    }

    /// The time windows of this expansion for a body advancing at `speed_m_s`, so that the
    /// interval's centre is `x_c = U t + centre` ("Windows"), or `None` when the sea does not
    /// move along the interval (no component) or needs more than [`MAX_TERMS`] terms in time.
    pub fn time_windows(&self, sea: &IrregularSea, speed_m_s: f64) -> Option<TimeWindows> {
        let nc = sea.components;
        // Encounter frequencies Ω_j = ω_j + k_j U: Ψ_j(t) = Ψ_j(t_w) + Ω_j (t − t_w).
        let omega: Vec<f64> = (0..nc)
            .map(|j| sea.frequency_rad_s[j] + sea.wavenumber_rad_m[j] * speed_m_s)
            .collect();
        let omega_max = omega.iter().fold(0.0_f64, |m, w| m.max(w.abs()));
        if !(omega_max > 0.0 && omega_max.is_finite()) {
            return None;
        }
        let half_s = WINDOW_PHASE_RAD / omega_max;
        let tolerance = TAIL_TOLERANCE / (2 * self.terms) as f64;
        let terms = terms_for_tail(WINDOW_PHASE_RAD, tolerance, |_| 1.0)?;
        // ε_m J_m(d_j), d_j = Ω_j τ, at m · (blocks · BLOCK) + j; J_m(−d) = (−1)^m J_m(d).
        let np = self.blocks * BLOCK;
        let mut amplitude = vec![0.0; terms * np];
        for (j, w) in omega.iter().enumerate() {
            let jm = bessel_j(w.abs() * half_s, terms);
            for (m, v) in jm.iter().enumerate() {
                let eps = if m == 0 { 1.0 } else { 2.0 };
                let sign = if w.is_sign_negative() && m % 2 == 1 {
                    -1.0
                } else {
                    1.0
                };
                amplitude[m * np + j] = sign * eps * v;
            }
        }
        // Per term, the components before the first with an amplitude of at least δ_t.
        let drop = tolerance / terms as f64;
        let first = (0..terms)
            .map(|m| {
                amplitude[m * np..m * np + nc]
                    .iter()
                    .position(|a| a.abs() >= drop)
                    .unwrap_or(nc)
            })
            .collect();
        Some(TimeWindows {
            speed_m_s,
            half_s,
            terms,
            amplitude,
            first,
        })
    }

    /// The terms `D_m` of window `index` of `windows` into `d`, laid out for
    /// [`Self::from_window`]: the three summed rows' `SUMMED · N` values in groups of
    /// [`GROUP`], each group's M terms one after another (`d[(g · M + m) · GROUP + v]`, value
    /// `g · GROUP + v` at `n · SUMMED + f`); `scratch` from [`Self::scratch`].
    #[inline(always)]
    pub fn window(
        &self,
        sea: &IrregularSea,
        windows: &TimeWindows,
        index: i64,
        scratch: &mut SeriesScratch,
        d: &mut Vec<f64>,
    ) {
        let t_w = windows.centre_s(index);
        self.phases(sea, windows.speed_m_s * t_w + self.centre_m, t_w, scratch);
        let per = SUMMED * self.terms;
        let (groups, mt) = (per.div_ceil(GROUP), windows.terms);
        d.resize(groups * mt * GROUP, 0.0);
        let np = self.blocks * BLOCK;
        let SeriesScratch {
            sin,
            cos,
            even,
            odd,
            re,
            im,
            summed,
        } = scratch;
        summed.resize(per, 0.0);
        let (sn, cs) = (flat(sin), flat(cos));
        for m in 0..mt {
            // iᵐ e^{iΨ} times ε_m J_m(d_j).
            let a = &windows.amplitude[m * np..(m + 1) * np];
            let (r, i) = (flat_mut(re), flat_mut(im));
            let (rs, is, r_from_cos) = match m % 4 {
                0 => (1.0, 1.0, true),
                1 => (-1.0, 1.0, false),
                2 => (-1.0, -1.0, true),
                _ => (1.0, -1.0, false),
            };
            let (r_src, i_src) = if r_from_cos { (cs, sn) } else { (sn, cs) };
            for (((r, i), a), (x, y)) in r
                .iter_mut()
                .zip(i.iter_mut())
                .zip(a)
                .zip(r_src.iter().zip(i_src))
            {
                *r = a * (rs * x);
                *i = a * (is * y);
            }
            let first = windows.first[m];
            self.products(sea, flat(re), flat(im), first, even, odd, summed);
            for (g, values) in summed.chunks(GROUP).enumerate() {
                d[(g * mt + m) * GROUP..][..values.len()].copy_from_slice(values);
            }
        }
    }

    /// The coefficients `C_{f,n}` at `out[n · FIELDS + f]` at time `t_s` in window `index`
    /// from its terms `d` ([`Self::window`]): `Σ_m D_m T_m(s)`, `s = (t − t_w)/τ`, a group of
    /// values at a time in registers, each term loaded once.
    #[inline(always)]
    pub fn from_window(
        &self,
        windows: &TimeWindows,
        index: i64,
        d: &[f64],
        t_s: f64,
        scratch: &mut SeriesScratch,
        out: &mut [f64],
    ) {
        let s = (t_s - windows.centre_s(index)) / windows.half_s;
        let mt = windows.terms;
        let mut t = [0.0; MAX_TERMS];
        for (t, v) in t[..mt].iter_mut().zip(chebyshev_t(s)) {
            *t = v;
        }
        let per = SUMMED * self.terms;
        let summed = &mut scratch.summed;
        summed.resize(per.div_ceil(GROUP) * GROUP, 0.0);
        for (acc_out, d) in summed
            .chunks_exact_mut(GROUP)
            .zip(d.chunks_exact(mt * GROUP))
        {
            let mut terms = d.chunks_exact(GROUP);
            let mut acc: [f64; GROUP] = terms
                .next()
                .expect("at least one term")
                .try_into()
                .expect("a group");
            for (d, &t) in terms.zip(&t[1..mt]) {
                for (a, d) in acc.iter_mut().zip(d) {
                    *a = d.mul_add(t, *a);
                }
            }
            acc_out.copy_from_slice(&acc);
        }
        self.finish(&summed[..per], out);
    }
}

/// Values a time window's evaluation keeps in registers at a time ([`SeaExpansion::from_window`]):
/// four AVX-512 registers.
const GROUP: usize = 32;

/// The largest encounter phase `Ω_max τ` a time window's half-length spans (module docs,
/// "Windows"): the terms in time, and the memory each instant reads, grow with it (M ≈ 25 at
/// 4 rad for the tail), the windows' share of the cost per instant falls with it. 3, 4 and 6
/// rad timed alike at the default step (150-encounter runs of preset B, within the machine's
/// noise). A window pays for itself over about a dozen new instants: at 10 ms steps (ten times
/// the default; 7 instants a window for preset B at V/√L 6) the coefficients cost more than
/// forming each instant directly (benches/README.md, session 10).
pub const WINDOW_PHASE_RAD: f64 = 4.0;

/// A sea's coefficients in time windows (module docs, "Windows"): over window w, of centre
/// `t_w = (2w + 1) τ` and half-length τ, each instant's coefficients are `Σ_m D_m T_m(s)`.
#[derive(Clone, Debug)]
pub struct TimeWindows {
    /// The speed U the interval's centre advances at (m/s).
    pub speed_m_s: f64,
    /// Half-length τ of a window (s).
    pub half_s: f64,
    /// Terms M in time.
    pub terms: usize,
    /// `±ε_m J_m(|Ω_j| τ)` at `m · padded components + j`.
    amplitude: Vec<f64>,
    /// Per term m, the components before the first whose amplitude is not negligible.
    first: Vec<usize>,
}

impl TimeWindows {
    /// The window holding `t_s`.
    pub fn index(&self, t_s: f64) -> i64 {
        (t_s / (2.0 * self.half_s)).floor() as i64
    }

    /// The centre t_w of window `index` (s).
    pub fn centre_s(&self, index: i64) -> f64 {
        (2 * index + 1) as f64 * self.half_s
    }
}

/// The fewest terms N of a Jacobi–Anger series in `c` whose tail `Σ_{n≥N} ε_n |J_n(c)|
/// weight(n)` is at most `tolerance` (module docs, "Truncation" and "Windows"), or `None` past
/// [`MAX_TERMS`].
fn terms_for_tail(c: f64, tolerance: f64, weight: impl Fn(usize) -> f64) -> Option<usize> {
    let probe = bessel_j(c, MAX_TERMS + 1);
    let mut tail = 0.0;
    for n in (0..=MAX_TERMS).rev() {
        tail += if n == 0 { 1.0 } else { 2.0 } * probe[n].abs() * weight(n);
        if tail > tolerance {
            return (n < MAX_TERMS).then_some(n + 1);
        }
    }
    Some(1)
}

/// `T_0(s), T_1(s), …` by `T_{n+1} = 2s T_n − T_{n−1}`, each step one fused multiply–add (the
/// same bits as the kernel's vector recurrence, `strip::kernel::chebyshev_chunks`).
#[inline(always)]
pub(crate) fn chebyshev_t(s: f64) -> impl Iterator<Item = f64> {
    let mut pair = (1.0, s);
    std::iter::from_fn(
        #[inline(always)]
        move || {
            let (t, next) = pair;
            pair = (next, (s + s).mul_add(next, -t));
            Some(t)
        },
    )
}

/// The largest `|s_n ε_n J_n(c_j)|` a row may leave out at the start (module docs,
/// "Triangle"): `TAIL_TOLERANCE / N³` for a series of N terms.
fn dropped_entry(terms: usize) -> f64 {
    TAIL_TOLERANCE / (terms as f64).powi(3)
}

/// The first `R` row blocks of a register tile: for each component in order, `a += b x` with
/// `b` its table entries and `x` its factor of each summed field, lane by lane and fused (one
/// rounding: a vector FMA where the caller is compiled with it, as the kernel's AVX2 and
/// AVX-512 paths are, and the library's `fma` elsewhere, so every path gives the same bits).
#[inline(always)]
fn tile_sums<const R: usize>(
    table: &[Block],
    x: [&[f64]; SUMMED],
    acc: &mut [[[f64; BLOCK]; SUMMED]; TILE],
) {
    let mut a: [[[f64; BLOCK]; SUMMED]; R] = std::array::from_fn(|r| acc[r]);
    let columns = table.chunks_exact(TILE).zip(x[0]).zip(x[1]).zip(x[2]);
    for (((b, &x0), &x1), &x2) in columns {
        for (a, b) in a.iter_mut().zip(b) {
            for (a, x) in a.iter_mut().zip([x0, x1, x2]) {
                for (a, b) in a.iter_mut().zip(&b.0) {
                    *a = b.mul_add(x, *a);
                }
            }
        }
    }
    acc[..R].copy_from_slice(&a);
}

/// `J_0(c) … J_{n−1}(c)` for c ≥ 0 by Miller's backward recurrence (module docs), started at
/// an even order well above both n and c (Numerical Recipes' rule m ≈ max + √(160 max), plus
/// a margin), rescaled as it grows so that it never overflows.
pub fn bessel_j(c: f64, n: usize) -> Vec<f64> {
    let mut out = vec![0.0; n];
    if n == 0 {
        return out;
    }
    if c == 0.0 {
        out[0] = 1.0;
        return out;
    }
    let top = (n as f64).max(c.ceil());
    let mut m = (top + 40.0 + (160.0 * top).sqrt()) as usize;
    m += m % 2;
    let mut v = vec![0.0; m + 2];
    v[m] = 1.0;
    for k in (1..=m).rev() {
        v[k - 1] = (2.0 * k as f64 / c) * v[k] - v[k + 1];
        if v[k - 1].abs() > 1e250 {
            for x in &mut v[k - 1..] {
                *x *= 1e-250;
            }
        }
    }
    let mut norm = v[0];
    for k in (2..=m).step_by(2) {
        norm += 2.0 * v[k];
    }
    for (o, x) in out.iter_mut().zip(&v) {
        *o = x / norm;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::Spectrum;
    use std::f64::consts::PI;

    #[test]
    fn bessel_values_match_tabulated_ones() {
        // A&S Table 9.1 / 9.2 (10 digits): J_0(1), J_1(1), J_0(10), J_1(10), J_10(10), J_5(2).
        let j1 = bessel_j(1.0, 2);
        let j10 = bessel_j(10.0, 11);
        let j2 = bessel_j(2.0, 6);
        for (got, want) in [
            (j1[0], 0.765_197_686_6),
            (j1[1], 0.440_050_585_7),
            (j10[0], -0.245_935_764_5),
            (j10[1], 0.043_472_746_17),
            (j10[10], 0.207_486_106_6),
            (j2[5], 0.007_039_629_756),
        ] {
            assert!((got - want).abs() < 1e-10, "{got} vs {want}");
        }
    }

    #[test]
    fn the_series_equals_the_direct_sum_over_its_interval() {
        // A PM sea cut at 4 ω_p over a 1.2 m interval (c_max ≈ 21): at 41 points across it
        // and three instants, every sum is within TAIL_TOLERANCE · Σ|w| plus the round-off of
        // sums of ~200 terms (≈ 1e-15 of Σ|w|, taken 10× wider) of the direct sum.
        let g = 9.80665;
        let wp = 2.0 * PI / 1.4;
        let sea = IrregularSea::from_spectrum(
            Spectrum::PiersonMoskowitz {
                significant_height_m: 0.05,
                peak_period_s: 1.4,
            },
            203,
            3,
            0.5 * wp,
            4.0 * wp,
            g,
        );
        let (lo, hi) = (-0.5, 0.7);
        let e = SeaExpansion::new(&sea, lo, hi).expect("c_max ≈ 21 takes about 50 terms");
        assert!(e.terms > 30 && e.terms < 70, "{} terms", e.terms);
        // The long waves' sums end early (module docs, "Triangle": about three quarters of
        // the table for this sea); the sums below still hold to the tail's tolerance.
        let full = e.terms * sea.components;
        let summed = e.summed_entries();
        assert!(
            summed < full * 17 / 20 && summed > full / 3,
            "{summed} of {full} entries"
        );
        let mut scratch = e.scratch();
        let mut c = vec![0.0; FIELDS * e.terms];
        // Σ_j |w_j| of each sum: a, a k, a ω, a ω k, a ω².
        let scale: Vec<f64> = (0..FIELDS)
            .map(|f| {
                (0..sea.components)
                    .map(|j| {
                        let (a, w, k) = (
                            sea.amplitude_m[j],
                            sea.frequency_rad_s[j],
                            sea.wavenumber_rad_m[j],
                        );
                        [a, a * k, a * w, a * w * k, a * w * w][f]
                    })
                    .sum()
            })
            .collect();
        let (k_max, w_max) = (sea.wavenumber_rad_m[202], sea.frequency_rad_s[202]);
        // The instant's coefficients from the components, then (module docs, "Windows") from
        // the time window holding t for a body at U = 6, −3 (some Ω_j < 0) and 0 m/s, at
        // instants inside windows and at their ends.
        let mut cases = vec![];
        for (xg, t) in [(0.0, 0.0), (12.3, 2.05), (2000.0, 333.3)] {
            e.coefficients(&sea, xg + e.centre_m, t, &mut scratch, &mut c);
            cases.push((xg, t, c.clone()));
        }
        let mut windowed = 0;
        for speed in [6.0, -3.0, 0.0] {
            let tw = e
                .time_windows(&sea, speed)
                .expect("a moving sea has windows");
            assert!(tw.terms > 10 && tw.terms < 40, "{} terms in time", tw.terms);
            let edge = 2.0 * tw.half_s * 37.0;
            let mut d = vec![];
            for t in [
                0.0,
                2.05,
                333.3,
                edge,
                edge.next_down(),
                edge + 0.3 * tw.half_s,
            ] {
                let index = tw.index(t);
                let s = (t - tw.centre_s(index)) / tw.half_s;
                // Within the window to the round-off of t − t_w (where T_m(s) exceeds 1 by
                // m² δs at most: the series still holds).
                assert!(s.abs() <= 1.0 + 1e-12, "t {t} at s {s} of window {index}");
                e.window(&sea, &tw, index, &mut scratch, &mut d);
                e.from_window(&tw, index, &d, t, &mut scratch, &mut c);
                cases.push((speed * t, t, c.clone()));
                windowed += 1;
            }
        }
        assert_eq!(windowed, 18);
        for (xg, t, c) in cases {
            for i in 0..=40 {
                let u = -1.0 + i as f64 / 20.0;
                let direct = sea.sums_at(xg + e.centre_m + u * e.half_width_m, t);
                let (mut t0, mut t1) = (1.0, u);
                let mut s = [0.0; FIELDS];
                for n in 0..e.terms {
                    let tn = if n == 0 {
                        t0
                    } else if n == 1 {
                        t1
                    } else {
                        let t2 = 2.0 * u * t1 - t0;
                        (t0, t1) = (t1, t2);
                        t2
                    };
                    for f in 0..FIELDS {
                        s[f] += c[n * FIELDS + f] * tn;
                    }
                }
                for f in 0..FIELDS {
                    // Far from the origin the phase argument k x + ω t (up to 7·10⁴ rad here)
                    // carries a few ulps of it in round-off, differently in either sum.
                    // The slopes (rows 1, 3, derivatives of rows 0, 2) carry the tail and the
                    // differentiation's round-off times up to k_max (module docs).
                    let arg = k_max * (xg.abs() + 1.0) + w_max * t.abs();
                    let tail = match f {
                        1 => k_max * scale[0],
                        3 => k_max * scale[2],
                        _ => scale[f],
                    };
                    let tol = (TAIL_TOLERANCE + 1e-14) * tail + 4e-16 * arg * scale[f];
                    assert!(
                        (s[f] - direct[f]).abs() < tol,
                        "field {f} at u {u}, t {t}: series {} vs direct {}",
                        s[f],
                        direct[f]
                    );
                }
            }
        }
    }
}
