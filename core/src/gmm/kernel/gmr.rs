//! Gaussian mixture regression on blocks of points: `E[y | x]` for many `x`, the one-point bits.
//!
//! [`predict_rows`] is [`Conditioner::try_predict`](crate::gmm::Conditioner::try_predict)
//! turned inside out: instead of one point through all `K` components, a
//! block of up to [`BLOCK`] points (transposed to dimension-major, so that
//! every inner loop runs over contiguous points and vectorises) goes through
//! one component after another, in three passes:
//!
//! 1. `ℓ_k = c_k − ½‖L_XX,k⁻¹(x − μ_kX)‖²` per point (the forward
//!    substitution with its divisions, as `Factor::forward_sub`);
//! 2. `w_k = exp(ℓ_k − max_j ℓ_j) · (1 / Σ_j exp(ℓ_j − max ℓ))`, the
//!    exponential sixteen points at a time (`exp_nonpos_n`: four independent
//!    chains of four AVX2 lanes for the polynomial's multiply-adds);
//! 3. `ŷ += w_k (μ_kY + K_k (x − μ_kX))`, the regression row by row.
//!
//! Each point sees the operations of the one-point path in the same order —
//! no fused multiply-add, no reassociation, the same exponential — so the
//! results are the same bits (`condition/batch_tests.rs` holds them to it).
//! The one-point path skips a component whose weight is exactly 0; here its
//! term `0 · m` adds `±0` to a sum that is never `−0`, the same bits, except
//! when `m` is not finite: such a point comes out non-finite here and the
//! caller recomputes it one point at a time (as it does every non-finite
//! result, to give the one-point path's answer or error). For `d_X ≤ 10` the
//! passes are specialised to the dimension (`z` and the regression's sum in
//! registers); the generic form does the same operations row by row.

use alloc::vec::Vec;

use super::exp::{exp_nonpos, exp_nonpos_n};
use crate::gmm::linalg::Factor;

/// Points per block: the block's `K × B` log-weights (`K` ≤ 32: 16 KiB) stay in L1.
pub(crate) const BLOCK: usize = 64;

/// A conditioner as the kernel reads it (`condition.rs` documents each
/// array): `d_X`, `d_Y`, `μ_kX` (`K × d_X`), `μ_kY` (`K × d_Y`), the factors
/// `L_XX,k` (`K × d_X × d_X`), the gains `K_k` (`K × d_Y × d_X`) and `c_k`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gmr<'a> {
    pub(crate) dx: usize,
    pub(crate) dy: usize,
    pub(crate) mean_x: &'a [f64],
    pub(crate) mean_y: &'a [f64],
    pub(crate) chol_x: &'a [f64],
    pub(crate) gain: &'a [f64],
    pub(crate) log_c: &'a [f64],
}

/// Scratch for [`predict_rows`], sized on first use and kept (no allocation per call after).
#[derive(Clone, Debug, Default)]
pub(crate) struct GmrScratch {
    /// The block's `x`, `d_X × B`.
    xt: Vec<f64>,
    /// `x − μ_kX` of the current component (and the generic pass's `z`), `d_X × B`.
    diff: Vec<f64>,
    /// `ℓ_k`, then `w_k`, `K × B`.
    lw: Vec<f64>,
    /// `max ℓ`, then `Σ exp`, then its inverse; the generic pass's sums.
    m: Vec<f64>,
    s: Vec<f64>,
    acc: Vec<f64>,
    /// `ŷ`, `d_Y × B`.
    yt: Vec<f64>,
}

/// `ŷ` for each row of `xs` (`n × d_X` row-major) into `ys` (`n × d_Y`),
/// the bits of the one-point path wherever that path gives a finite
/// result; a row whose result is not finite is left for the caller (see the
/// module's documentation). `xs` finite and of matching length (checked by
/// the caller). Compiled for the baseline target and for AVX2, chosen at run
/// time (`multiversion`, with the `std` feature): the same operations, the
/// same bits.
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
pub(crate) fn predict_rows(g: &Gmr, sc: &mut GmrScratch, xs: &[f64], ys: &mut [f64]) {
    predict_body(*g, sc, xs, ys);
}

/// The body of [`predict_rows`]: block by block, the three passes of the
/// module's documentation.
#[inline(always)]
fn predict_body(g: Gmr<'_>, sc: &mut GmrScratch, xs: &[f64], ys: &mut [f64]) {
    let (dx, dy, k) = (g.dx, g.dy, g.log_c.len());
    sc.xt.resize(dx * BLOCK, 0.0);
    sc.diff.resize(dx * BLOCK, 0.0);
    sc.lw.resize(k * BLOCK, 0.0);
    sc.m.resize(BLOCK, 0.0);
    sc.s.resize(BLOCK, 0.0);
    sc.acc.resize(BLOCK, 0.0);
    sc.yt.resize(dy * BLOCK, 0.0);
    for (xb, yb) in xs.chunks(dx * BLOCK).zip(ys.chunks_mut(dy * BLOCK)) {
        let b = xb.len() / dx;
        for (i, row) in xb.chunks_exact(dx).enumerate() {
            for (j, v) in row.iter().enumerate() {
                sc.xt[j * BLOCK + i] = *v;
            }
        }
        log_weights(g, sc, b);
        normalise_weights(sc, k, b);
        regress(g, sc, b);
        for (i, row) in yb.chunks_exact_mut(dy).enumerate() {
            for (a, v) in row.iter_mut().enumerate() {
                *v = sc.yt[a * BLOCK + i];
            }
        }
    }
}

/// Pass 1 on the block's `b` points: `ℓ_k = c_k − ½‖L_XX,k⁻¹(x − μ_kX)‖²`
/// into `sc.lw`.
#[inline(always)]
fn log_weights(g: Gmr<'_>, sc: &mut GmrScratch, b: usize) {
    let (dx, k) = (g.dx, g.log_c.len());
    for c in 0..k {
        let mean = &g.mean_x[c * dx..(c + 1) * dx];
        let l = Factor::nth(g.chol_x, dx, c);
        let out = &mut sc.lw[c * BLOCK..c * BLOCK + b];
        if !log_weight_fixed(dx, &sc.xt, mean, l, g.log_c[c], out) {
            log_weight_rows(
                &mut sc.diff,
                &mut sc.acc,
                dx,
                &sc.xt,
                mean,
                l,
                g.log_c[c],
                out,
            );
        }
    }
}

/// Pass 2 on the block's `b` points: `w_k = exp(ℓ_k − max ℓ) / Σ exp(ℓ − max ℓ)`
/// in place of `ℓ_k` in `sc.lw`.
#[inline(always)]
fn normalise_weights(sc: &mut GmrScratch, k: usize, b: usize) {
    let m = &mut sc.m[..b];
    m.fill(f64::NEG_INFINITY);
    for c in 0..k {
        for (mi, li) in m.iter_mut().zip(&sc.lw[c * BLOCK..c * BLOCK + b]) {
            // not `f64::max` (a call to `fmax` in wasm, for its NaN rule): a NaN ℓ is skipped either way
            if *li > *mi {
                *mi = *li;
            }
        }
    }
    let s = &mut sc.s[..b];
    s.fill(0.0);
    for c in 0..k {
        exp_accumulate(&mut sc.lw[c * BLOCK..c * BLOCK + b], m, s);
    }
    for si in s.iter_mut() {
        *si = 1.0 / *si;
    }
    for c in 0..k {
        for (w, si) in sc.lw[c * BLOCK..c * BLOCK + b].iter_mut().zip(s.iter()) {
            *w *= si;
        }
    }
}

/// Pass 3 on the block's `b` points: `ŷ = Σ_k w_k (μ_kY + K_k (x − μ_kX))`
/// into `sc.yt`.
#[inline(always)]
fn regress(g: Gmr<'_>, sc: &mut GmrScratch, b: usize) {
    let (dx, dy, k) = (g.dx, g.dy, g.log_c.len());
    sc.yt.fill(0.0);
    for c in 0..k {
        let mx = &g.mean_x[c * dx..(c + 1) * dx];
        for j in 0..dx {
            let (d, x) = (&mut sc.diff[j * BLOCK..j * BLOCK + b], &sc.xt[j * BLOCK..]);
            for (d, x) in d.iter_mut().zip(x) {
                *d = x - mx[j];
            }
        }
        let w = &sc.lw[c * BLOCK..c * BLOCK + b];
        let my = &g.mean_y[c * dy..(c + 1) * dy];
        let gain = &g.gain[c * dy * dx..(c + 1) * dy * dx];
        if !regress_fixed(dx, &sc.diff, w, my, gain, &mut sc.yt) {
            regress_rows(dx, &sc.diff, &mut sc.acc, w, my, gain, &mut sc.yt);
        }
    }
}

/// `l_i ← exp(l_i − m_i)`, `s_i += l_i`, sixteen points at a time
/// ([`exp_nonpos_n`], which LLVM vectorises to the target's width: four
/// chains of four lanes with AVX2), the rest one at a time.
#[inline(always)]
fn exp_accumulate(l: &mut [f64], m: &[f64], s: &mut [f64]) {
    const W: usize = 16;
    let mut lc = l.chunks_exact_mut(W);
    let mut mc = m.chunks_exact(W);
    let mut sc = s.chunks_exact_mut(W);
    for ((lw, mw), sw) in (&mut lc).zip(&mut mc).zip(&mut sc) {
        let e = exp_nonpos_n::<W>(core::array::from_fn(|j| lw[j] - mw[j]));
        lw.copy_from_slice(&e);
        for (si, ei) in sw.iter_mut().zip(&e) {
            *si += ei;
        }
    }
    for ((li, mi), si) in lc
        .into_remainder()
        .iter_mut()
        .zip(mc.remainder())
        .zip(sc.into_remainder())
    {
        let e = exp_nonpos(*li - mi);
        *li = e;
        *si += e;
    }
}

/// `out_i = base − ½‖L⁻¹(x_i − μ)‖²` over the block (`xt` is `d × B`), the
/// forward substitution row by row as `Factor::forward_sub` does it:
/// `z_j = ((x_j − μ_j) − Σ_{t<j} L_jt z_t) / L_jj`, `q = Σ_j z_j²` in order.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn log_weight_rows(
    zs: &mut [f64],
    qs: &mut [f64],
    d: usize,
    xt: &[f64],
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let q = &mut qs[..b];
    q.fill(0.0);
    for j in 0..d {
        let (done, rest) = zs.split_at_mut(j * BLOCK);
        let zj = &mut rest[..b];
        let mu = mean[j];
        for (z, x) in zj.iter_mut().zip(&xt[j * BLOCK..]) {
            *z = x - mu;
        }
        for t in 0..j {
            let ljt = l.at(j, t);
            for (z, zt) in zj.iter_mut().zip(&done[t * BLOCK..]) {
                *z -= ljt * zt;
            }
        }
        let ljj = l.at(j, j);
        for (z, qi) in zj.iter_mut().zip(q.iter_mut()) {
            *z /= ljj;
            *qi += *z * *z;
        }
    }
    for (o, qi) in out.iter_mut().zip(q.iter()) {
        *o = base - 0.5 * qi;
    }
}

/// [`log_weight_rows`] for a dimension known at compile time, `z` in
/// registers: the same operations in the same order.
#[inline(always)]
fn log_weight_const<const D: usize>(
    xt: &[f64],
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let xs: [&[f64]; D] = core::array::from_fn(|j| &xt[j * BLOCK..j * BLOCK + b]);
    let mu: [f64; D] = core::array::from_fn(|j| mean[j]);
    let diag: [f64; D] = core::array::from_fn(|j| l.at(j, j));
    let lo: [[f64; D]; D] = core::array::from_fn(|j| core::array::from_fn(|t| l.at(j, t)));
    for (i, o) in out.iter_mut().enumerate() {
        let mut z = [0.0f64; D];
        let mut q = 0.0;
        for j in 0..D {
            let mut v = xs[j][i] - mu[j];
            for t in 0..j {
                v -= lo[j][t] * z[t];
            }
            v /= diag[j];
            z[j] = v;
            q += v * v;
        }
        *o = base - 0.5 * q;
    }
}

/// Dispatches [`log_weight_const`] for `d ≤ 10`; `false` for larger `d`.
#[inline(always)]
fn log_weight_fixed(
    d: usize,
    xt: &[f64],
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) -> bool {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => log_weight_const::<$d>(xt, mean, l, base, out),)*
                _ => return false,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10);
    true
}

/// `ŷ_a += w (μ_a + Σ_t K_at (x_t − μ_Xt))` over the block, for each
/// inferred `a` (`diff` holds `x − μ_X`, `d × B`; `gain` is `d_Y × d`; `yt`
/// is `d_Y × B`), the sum in the order of `Conditioner::component_mean`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn regress_rows(
    d: usize,
    diff: &[f64],
    acc: &mut [f64],
    w: &[f64],
    my: &[f64],
    gain: &[f64],
    yt: &mut [f64],
) {
    let b = w.len();
    let acc = &mut acc[..b];
    for (a, &m0) in my.iter().enumerate() {
        acc.fill(m0);
        for t in 0..d {
            let g = gain[a * d + t];
            for (s, x) in acc.iter_mut().zip(&diff[t * BLOCK..]) {
                *s += g * x;
            }
        }
        for ((y, wi), s) in yt[a * BLOCK..a * BLOCK + b]
            .iter_mut()
            .zip(w)
            .zip(acc.iter())
        {
            *y += wi * s;
        }
    }
}

/// [`regress_rows`] for a dimension known at compile time, the sum in a
/// register: the same operations in the same order.
#[inline(always)]
fn regress_const<const D: usize>(
    diff: &[f64],
    w: &[f64],
    my: &[f64],
    gain: &[f64],
    yt: &mut [f64],
) {
    let b = w.len();
    let ds: [&[f64]; D] = core::array::from_fn(|t| &diff[t * BLOCK..t * BLOCK + b]);
    for (a, &m0) in my.iter().enumerate() {
        let g: [f64; D] = core::array::from_fn(|t| gain[a * D + t]);
        for (i, (y, wi)) in yt[a * BLOCK..a * BLOCK + b].iter_mut().zip(w).enumerate() {
            let mut s = m0;
            for t in 0..D {
                s += g[t] * ds[t][i];
            }
            *y += wi * s;
        }
    }
}

/// Dispatches [`regress_const`] for `d ≤ 10`; `false` for larger `d`.
#[inline(always)]
fn regress_fixed(
    d: usize,
    diff: &[f64],
    w: &[f64],
    my: &[f64],
    gain: &[f64],
    yt: &mut [f64],
) -> bool {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => regress_const::<$d>(diff, w, my, gain, yt),)*
                _ => return false,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10);
    true
}
