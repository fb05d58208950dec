//! The irregular sea along a stretch of keel as a Chebyshev series in x, one series per
//! instant (MODEL.md, "Irregular head seas"; the speed-up of issue 13).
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
const SUMMED_ROW: [usize; SUMMED] = [0, 2, 4];

/// Components are taken in blocks of this many (padded with zero weights), so the sums over
/// components vectorise and every instruction set adds them in the same order.
pub const BLOCK: usize = 8;

/// The Bessel table and weights of one sea over one interval.
#[derive(Clone, Debug)]
pub struct SeaExpansion {
    /// Centre x_c and half-width H of the interval (m, in the caller's x).
    pub centre_m: f64,
    pub half_width_m: f64,
    /// Terms N of every series.
    pub terms: usize,
    /// Components rounded up to a whole number of [`BLOCK`]s.
    padded: usize,
    /// `s_n ε_n J_n(c_j)` at `n · padded + j` (zero for the padding), `s_n` = +1 for n mod 4 in
    /// {0, 1}, −1 for {2, 3} (the sign of iⁿ's real or imaginary part).
    bessel: Vec<f64>,
    /// Weights per summed field, `field · padded + j`: a, a ω, a ω².
    weights: Vec<f64>,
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
        let probe = bessel_j(c_max, MAX_TERMS + 1);
        let mut tail = 0.0;
        let mut terms = None;
        for n in (0..=MAX_TERMS).rev() {
            let slope = ((n * n) as f64 / c_max).max(1.0);
            tail += if n == 0 { 1.0 } else { 2.0 } * probe[n].abs() * slope;
            if tail > TAIL_TOLERANCE {
                terms = Some(n + 1);
                break;
            }
        }
        let terms = terms.unwrap_or(1);
        if terms > MAX_TERMS {
            return None;
        }
        let padded = nc.div_ceil(BLOCK) * BLOCK;
        let mut bessel = vec![0.0; terms * padded];
        for j in 0..nc {
            let jn = bessel_j(sea.wavenumber_rad_m[j] * half, terms);
            for (n, v) in jn.iter().enumerate() {
                let eps = if n == 0 { 1.0 } else { 2.0 };
                let sign = if n % 4 < 2 { 1.0 } else { -1.0 };
                bessel[n * padded + j] = sign * eps * v;
            }
        }
        let mut weights = vec![0.0; SUMMED * padded];
        for j in 0..nc {
            let (a, w) = (sea.amplitude_m[j], sea.frequency_rad_s[j]);
            for (f, v) in [a, a * w, a * w * w].into_iter().enumerate() {
                weights[f * padded + j] = v;
            }
        }
        Some(Self {
            centre_m: centre,
            half_width_m: half,
            terms,
            padded,
            bessel,
            weights,
        })
    }

    /// Scratch [`Self::coefficients`] needs (f64s).
    pub fn scratch_len(&self) -> usize {
        (2 * SUMMED + 2) * self.padded + self.terms * SUMMED * BLOCK
    }

    /// The coefficients `C_{f,n}` at `out[n · FIELDS + f]` of the five sums at time `t_s`,
    /// with the interval's centre at earth x `x_centre_m`; `scratch` of [`Self::scratch_len`].
    #[inline(always)]
    pub fn coefficients(
        &self,
        sea: &IrregularSea,
        x_centre_m: f64,
        t_s: f64,
        scratch: &mut [f64],
        out: &mut [f64],
    ) {
        use super::sincos::{REDUCTION_LIMIT, sin_cos_reduced};
        let (np, nt) = (self.padded, self.terms);
        let (scratch, lanes) = scratch[..self.scratch_len()].split_at_mut((2 * SUMMED + 2) * np);
        let (sin_cos, products) = scratch.split_at_mut(2 * np);
        let (sn, cs) = sin_cos.split_at_mut(np);
        // (sin Ψ_j, cos Ψ_j), branch-free so that it vectorises; arguments past the
        // reduction's range (records hours long) then take the library's.
        let args = sea
            .wavenumber_rad_m
            .iter()
            .zip(&sea.frequency_rad_s)
            .zip(&sea.phase_rad)
            .map(|((k, w), p)| k * x_centre_m + w * t_s + p);
        for ((s, c), arg) in sn.iter_mut().zip(cs.iter_mut()).zip(args.clone()) {
            (*s, *c) = sin_cos_reduced(arg);
        }
        for (j, arg) in args.enumerate() {
            if arg.abs() > REDUCTION_LIMIT {
                (sn[j], cs[j]) = arg.sin_cos();
            }
        }
        // Per component and field the weight times, for even n, cos Ψ (cosine sums: Re iⁿe^{iΨ}
        // = s_n cos Ψ) or sin Ψ (sine sums: s_n sin Ψ), and for odd n −sin Ψ (cosine) or cos Ψ
        // (sine); block by block, `((parity · blocks + b) · SUMMED + f) · BLOCK + l`.
        let blocks = np / BLOCK;
        let (even, odd) = products.split_at_mut(SUMMED * np);
        for b in 0..blocks {
            let o = b * BLOCK;
            let s8: &[f64; BLOCK] = sn[o..o + BLOCK].try_into().expect("block");
            let c8: &[f64; BLOCK] = cs[o..o + BLOCK].try_into().expect("block");
            for (f, &cosine) in COSINE.iter().enumerate() {
                let w8: &[f64; BLOCK] = self.weights[f * np + o..f * np + o + BLOCK]
                    .try_into()
                    .expect("block");
                let p = (b * SUMMED + f) * BLOCK;
                let e8: &mut [f64; BLOCK] = (&mut even[p..p + BLOCK]).try_into().expect("block");
                for l in 0..BLOCK {
                    e8[l] = w8[l] * if cosine { c8[l] } else { s8[l] };
                }
                let d8: &mut [f64; BLOCK] = (&mut odd[p..p + BLOCK]).try_into().expect("block");
                for l in 0..BLOCK {
                    d8[l] = w8[l] * if cosine { -s8[l] } else { c8[l] };
                }
            }
        }
        let (even, odd): (&[f64], &[f64]) = (even, odd);
        // The lane sums of every term go to memory first and are added across lanes after:
        // storing each field's eight lanes keeps the compiler vectorising across components
        // (with the five per-term totals stored directly it vectorises across fields instead).
        for (n, lane) in lanes.chunks_exact_mut(SUMMED * BLOCK).enumerate() {
            let row = &self.bessel[n * np..(n + 1) * np];
            let v = if n % 2 == 0 { even } else { odd };
            // Fixed-size blocks, so that the loop over the fields is unrolled and the
            // accumulators stay in registers (with slices of unknown length they went through
            // memory each block: a load–add–store chain per field). Two blocks at a time, each
            // into its own accumulators, so that 2 × SUMMED multiply–add chains run side by
            // side instead of SUMMED (each waits on the previous block's result otherwise); a
            // last odd block goes to the first half, and the halves are added at the end.
            let mut pair = [[0.0; BLOCK]; 2 * SUMMED];
            let rows = row.chunks_exact(2 * BLOCK);
            let r_odd = rows.remainder();
            let products = v.chunks_exact(2 * SUMMED * BLOCK);
            let x_odd = products.remainder();
            for (r, x) in rows.zip(products) {
                let r: &[f64; 2 * BLOCK] = r.try_into().expect("two blocks");
                let x: &[f64; 2 * SUMMED * BLOCK] = x.try_into().expect("two blocks");
                for (f, a) in pair.iter_mut().enumerate() {
                    let h = f / SUMMED;
                    let rh: &[f64; BLOCK] =
                        r[h * BLOCK..(h + 1) * BLOCK].try_into().expect("block");
                    let xf: &[f64; BLOCK] =
                        x[f * BLOCK..(f + 1) * BLOCK].try_into().expect("block");
                    multiply_add(a, rh, xf);
                }
            }
            if let Ok(r) = <&[f64; BLOCK]>::try_from(r_odd) {
                for (f, a) in pair[..SUMMED].iter_mut().enumerate() {
                    let xf: &[f64; BLOCK] =
                        x_odd[f * BLOCK..(f + 1) * BLOCK].try_into().expect("block");
                    multiply_add(a, r, xf);
                }
            }
            let mut acc = [[0.0; BLOCK]; SUMMED];
            for (f, a) in acc.iter_mut().enumerate() {
                for l in 0..BLOCK {
                    a[l] = pair[f][l] + pair[SUMMED + f][l];
                }
            }
            for (dst, a) in lane.chunks_exact_mut(BLOCK).zip(&acc) {
                dst.copy_from_slice(a);
            }
        }
        let out = &mut out[..nt * FIELDS];
        for (n, a) in lanes.chunks_exact(SUMMED * BLOCK).enumerate() {
            for (f, a) in a.chunks_exact(BLOCK).enumerate() {
                out[n * FIELDS + SUMMED_ROW[f]] =
                    ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
            }
        }
        // ζ_x = ∂ζ/∂x (row 1 from row 0) and ∂w_w/∂x (row 3 from row 2): b_{n−1} = b_{n+1} +
        // 2n a_n from b_N = b_{N+1} = 0, b_0 halved, all over H.
        let inv_h = 1.0 / self.half_width_m;
        for (from, to) in [(0, 1), (2, 3)] {
            let (mut b_next, mut b_next2) = (0.0, 0.0);
            for n in (1..nt).rev() {
                let b = b_next2 + 2.0 * n as f64 * out[n * FIELDS + from];
                out[n * FIELDS + to] = b_next * inv_h;
                (b_next2, b_next) = (b_next, b);
            }
            out[to] = 0.5 * b_next * inv_h;
        }
    }
}

/// `a += r x`, lane by lane, fused (one rounding: a vector FMA where the caller is compiled
/// with it, as the kernel's AVX2 and AVX-512 paths are, and the library's `fma` elsewhere, so
/// every path gives the same bits).
#[inline(always)]
fn multiply_add(a: &mut [f64; BLOCK], r: &[f64; BLOCK], x: &[f64; BLOCK]) {
    for l in 0..BLOCK {
        a[l] = r[l].mul_add(x[l], a[l]);
    }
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
        let mut scratch = vec![0.0; e.scratch_len()];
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
        for (xg, t) in [(0.0, 0.0), (12.3, 2.05), (2000.0, 333.3)] {
            e.coefficients(&sea, xg + e.centre_m, t, &mut scratch, &mut c);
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
                    let arg = k_max * (xg + 1.0) + w_max * t;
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
