//! Batch EM for a full-covariance Gaussian mixture, following scikit-learn's
//! `GaussianMixture` exactly (numerics.md, "Batch EM"): the paper's
//! "classical version of EM" (Dempster, Laird & Rubin 1977) used for the
//! interest model `p(T X C | ω_TXC)` of Section IV (`K_I = 12` components on
//! the last `sm_step · im_step = 400 · 12 = 4800` tuples).

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use super::Gmm;
use super::kmeans;
use super::linalg;
use super::mixture::check_data;
use crate::simd::F2;
use crate::{Error, Prng};

/// scikit-learn adds `10 ε` to every `n_k` so that an empty component
/// divides by a tiny positive number instead of 0.
pub(crate) const NK_EPS: f64 = 10.0 * f64::EPSILON;

/// Batch EM settings. [`Default`] is scikit-learn's: `tol = 1e-3`,
/// `max_iter = 100`, `reg_covar = 1e-6`, `n_init = 1` (and 1 component).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EmConfig {
    /// The number of components `K` (≥ 1, ≤ the number of points).
    pub n_components: usize,
    /// Stop when the lower bound changes by less than `tol` (> 0) between
    /// two iterations.
    pub tol: f64,
    /// The maximum number of E/M iterations per initialisation (≥ 1).
    pub max_iter: usize,
    /// Added to the diagonal of every covariance at every M-step (≥ 0).
    pub reg_covar: f64,
    /// The number of initialisations; the one with the highest final lower
    /// bound is kept (≥ 1). With [`Init::Given`] all initialisations would be
    /// the same run, so it runs once.
    pub n_init: usize,
}

impl Default for EmConfig {
    fn default() -> Self {
        EmConfig {
            n_components: 1,
            tol: 1e-3,
            max_iter: 100,
            reg_covar: 1e-6,
            n_init: 1,
        }
    }
}

/// How EM starts.
#[derive(Clone, Copy, Debug)]
pub enum Init<'a> {
    /// scikit-learn's `init_params = "kmeans"`: k-means++ seeding
    /// (`2 + ⌊ln K⌋` local trials, candidates drawn ∝ D², D the distance to
    /// the closest chosen centre), Lloyd's k-means to convergence, then one
    /// M-step from the hard labels (responsibilities 0/1).
    KMeans,
    /// Start from these parameters (scikit-learn's `weights_init`,
    /// `means_init`, `precisions_init` all given): the first E-step uses this
    /// mixture. Also the warm start from a previous fit (unlike
    /// scikit-learn's `warm_start`, the convergence test of the first
    /// iteration starts from `−∞`, so at least two iterations run unless
    /// `max_iter = 1`).
    Given(&'a Gmm),
}

/// What EM did (for the kept initialisation).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EmReport {
    /// The number of E/M iterations run.
    pub n_iter: usize,
    /// Whether the lower bound changed by less than `tol` before `max_iter`.
    pub converged: bool,
    /// The lower bound of each iteration: the mean log-likelihood
    /// `(1/N) Σ_i log p(x_i)` from that iteration's E-step, i.e. of the
    /// parameters *before* its M-step (scikit-learn's convention).
    pub lower_bounds: Vec<f64>,
}

/// Points per block in the E-step (the block's `d × B` scratch stays in L1).
const BLOCK: usize = 256;

/// Transposes row-major `n × d` data into dimension-major `d × n`
/// (`xt[j * n + i] = x_ij`), the layout of the E- and M-step kernels: every
/// inner loop then runs over points, contiguous and vectorisable.
pub(crate) fn transpose(data: &[f64], n: usize, d: usize) -> Vec<f64> {
    let mut xt = vec![0.0; n * d];
    for (i, row) in data.chunks_exact(d).enumerate() {
        for (j, v) in row.iter().enumerate() {
            xt[j * n + i] = *v;
        }
    }
    xt
}

/// `Σ a_i b_i` with four partial sums (so that it vectorises).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        s[0] += x[0] * y[0];
        s[1] += x[1] * y[1];
        s[2] += x[2] * y[2];
        s[3] += x[3] * y[3];
    }
    let mut t = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        t += x * y;
    }
    (s[0] + s[1]) + (s[2] + s[3]) + t
}

/// `Σ a_i` with four partial sums.
#[inline]
fn sum(a: &[f64]) -> f64 {
    let mut s = [0.0f64; 4];
    let c = a.chunks_exact(4);
    let r = c.remainder();
    for x in c {
        s[0] += x[0];
        s[1] += x[1];
        s[2] += x[2];
        s[3] += x[3];
    }
    (s[0] + s[1]) + (s[2] + s[3]) + r.iter().sum::<f64>()
}

/// Scratch for E-steps on `n` points and `k` components.
#[derive(Clone, Debug, Default)]
pub(crate) struct Estep {
    /// Responsibilities, component-major: `r[c * n + i]`.
    pub(crate) resp: Vec<f64>,
    /// `log p(x_i)` of the last run.
    pub(crate) logp: Vec<f64>,
    z: Vec<f64>,
    q: Vec<f64>,
    m: Vec<f64>,
    s: Vec<f64>,
}

impl Estep {
    /// E-step in the log domain on dimension-major data `xt` (`d × n`):
    /// `ℓ_ik = ln π_k + log N(x_i | k)` with
    /// `log N = −½(d ln 2π + ‖L_k⁻¹(x_i − μ_k)‖²) − Σ ln diag L_k`,
    /// `log p(x_i) = logsumexp_k ℓ_ik`, `r_ik = exp(ℓ_ik − log p(x_i))`.
    /// Fills `self.resp` and returns the mean of `log p(x_i)`.
    ///
    /// The forward substitution runs row by row over a block of points at
    /// once (`z_j = (x_j − μ_j − Σ_{l<j} L_jl z_l) / L_jj` as vector
    /// operations), which is what makes it fast for small `d`.
    pub(crate) fn run(&mut self, g: &Gmm, xt: &[f64], n: usize) -> f64 {
        let d = g.dim;
        let d2 = d * d;
        let k = g.n_components();
        self.resp.resize(k * n, 0.0);
        self.logp.resize(n, 0.0);
        self.z.resize(d * BLOCK, 0.0);
        self.q.resize(BLOCK, 0.0);
        self.m.resize(BLOCK, 0.0);
        self.s.resize(BLOCK, 0.0);
        let mut total = 0.0;
        let mut i0 = 0;
        while i0 < n {
            let b = BLOCK.min(n - i0);
            for c in 0..k {
                let mean = &g.means[c * d..(c + 1) * d];
                let l = &g.chol[c * d2..(c + 1) * d2];
                let base = libm::log(g.weights[c]) + g.log_norm[c];
                let out = &mut self.resp[c * n + i0..c * n + i0 + b];
                if !log_density_fixed(d, xt, n, i0, mean, l, base, out) {
                    log_density_rows(&mut self.z, &mut self.q, d, xt, n, i0, mean, l, base, out);
                }
            }
            // log-sum-exp over the components, per point
            let m = &mut self.m[..b];
            m.fill(f64::NEG_INFINITY);
            for c in 0..k {
                max_into(m, &self.resp[c * n + i0..c * n + i0 + b]);
            }
            let s = &mut self.s[..b];
            s.fill(0.0);
            for c in 0..k {
                exp_shifted_accumulate(&mut self.resp[c * n + i0..c * n + i0 + b], m, s);
            }
            for ((si, mi), lp) in s.iter_mut().zip(m.iter()).zip(&mut self.logp[i0..i0 + b]) {
                *lp = mi + libm::log(*si);
                total += *lp;
                *si = 1.0 / *si;
            }
            for c in 0..k {
                mul_into(&mut self.resp[c * n + i0..c * n + i0 + b], s);
            }
            i0 += b;
        }
        total / n as f64
    }
}

/// `m_i ← ℓ_i` where `ℓ_i > m_i` (not `f64::max`: in wasm that is a call to
/// `fmax`, for its NaN rule, measured at 9 % of an interest fit; no ℓ is NaN).
#[inline]
fn max_into(m: &mut [f64], l: &[f64]) {
    let mut mc = m.chunks_exact_mut(2);
    let mut lc = l.chunks_exact(2);
    for (m2, l2) in (&mut mc).zip(&mut lc) {
        F2::load(m2).max_gt(F2::load(l2)).store(m2);
    }
    for (mi, li) in mc.into_remainder().iter_mut().zip(lc.remainder()) {
        if *li > *mi {
            *mi = *li;
        }
    }
}

/// `r_i ← r_i · s_i`.
#[inline]
fn mul_into(r: &mut [f64], s: &[f64]) {
    let mut rc = r.chunks_exact_mut(2);
    let mut sc = s.chunks_exact(2);
    for (r2, s2) in (&mut rc).zip(&mut sc) {
        (F2::load(r2) * F2::load(s2)).store(r2);
    }
    for (ri, si) in rc.into_remainder().iter_mut().zip(sc.remainder()) {
        *ri *= si;
    }
}

/// `l_i ← exp(l_i − m_i)`, `s_i += l_i`, eight points at a time: the
/// exponential's polynomial is a chain of 14 dependent multiply-adds, and four
/// independent two-lane chains keep the pipeline full where one would wait on
/// each step. The same operations per point, so the same bits.
#[inline]
fn exp_shifted_accumulate(l: &mut [f64], m: &[f64], s: &mut [f64]) {
    const W: usize = 8;
    let mut lc = l.chunks_exact_mut(W);
    let mut mc = m.chunks_exact(W);
    let mut sc = s.chunks_exact_mut(W);
    for ((l8, m8), s8) in (&mut lc).zip(&mut mc).zip(&mut sc) {
        // Four independent exponentials, written out: `core::array::from_fn`'s
        // closure was not inlined in the release profile (half the run's time).
        let e = [
            (F2::load(&l8[0..]) - F2::load(&m8[0..])).exp_nonpos(),
            (F2::load(&l8[2..]) - F2::load(&m8[2..])).exp_nonpos(),
            (F2::load(&l8[4..]) - F2::load(&m8[4..])).exp_nonpos(),
            (F2::load(&l8[6..]) - F2::load(&m8[6..])).exp_nonpos(),
        ];
        for (h, e) in e.iter().enumerate() {
            e.store(&mut l8[2 * h..]);
            (F2::load(&s8[2 * h..]) + *e).store(&mut s8[2 * h..]);
        }
    }
    for ((li, mi), si) in lc
        .into_remainder()
        .iter_mut()
        .zip(mc.remainder())
        .zip(sc.into_remainder())
    {
        let e = linalg::exp_nonpos(*li - mi);
        *li = e;
        *si += e;
    }
}

/// `out_i = base − ½‖L⁻¹(x_i − μ)‖²` for a block of points, any `d`: the
/// forward substitution row by row over the block
/// (`z_j = (x_j − μ_j − Σ_{l<j} L_jl z_l) / L_jj` as vector operations).
#[allow(clippy::too_many_arguments)]
fn log_density_rows(
    zs: &mut [f64],
    qs: &mut [f64],
    d: usize,
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: &[f64],
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let q = &mut qs[..b];
    q.fill(0.0);
    for j in 0..d {
        let (done, rest) = zs.split_at_mut(j * BLOCK);
        let zj = &mut rest[..b];
        let xj = &xt[j * n + i0..j * n + i0 + b];
        let mu = mean[j];
        for (z, x) in zj.iter_mut().zip(xj) {
            *z = x - mu;
        }
        for t in 0..j {
            let ljt = l[j * d + t];
            for (z, zt) in zj.iter_mut().zip(&done[t * BLOCK..t * BLOCK + b]) {
                *z -= ljt * zt;
            }
        }
        let inv = 1.0 / l[j * d + j];
        for (z, qi) in zj.iter_mut().zip(q.iter_mut()) {
            *z *= inv;
            *qi += *z * *z;
        }
    }
    for (o, qi) in out.iter_mut().zip(q.iter()) {
        *o = base - 0.5 * qi;
    }
}

/// [`Estep::log_density_rows`] for a dimension known at compile time: one
/// point at a time with `z` in registers (LLVM vectorises across points).
/// The same operations in the same order, so the same bits, and 2–3× faster
/// for the interest model's 4-D tuples.
#[inline(always)]
fn log_density_const<const D: usize>(
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: &[f64],
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let xs: [&[f64]; D] = core::array::from_fn(|j| &xt[j * n + i0..j * n + i0 + b]);
    let mu: [f64; D] = core::array::from_fn(|j| mean[j]);
    let inv: [f64; D] = core::array::from_fn(|j| 1.0 / l[j * D + j]);
    let lo: [[f64; D]; D] = core::array::from_fn(|j| core::array::from_fn(|t| l[j * D + t]));
    // Two points at a time …
    let (mu2, inv2) = (mu.map(F2::splat), inv.map(F2::splat));
    let lo2 = lo.map(|row| row.map(F2::splat));
    let (base2, half2) = (F2::splat(base), F2::splat(0.5));
    let pairs = b / 2;
    for p in 0..pairs {
        let i = 2 * p;
        let mut z = [F2::splat(0.0); D];
        let mut q = F2::splat(0.0);
        for j in 0..D {
            let mut v = F2::load(&xs[j][i..]) - mu2[j];
            for t in 0..j {
                v = v - lo2[j][t] * z[t];
            }
            v = v * inv2[j];
            z[j] = v;
            q = q + v * v;
        }
        (base2 - half2 * q).store(&mut out[i..]);
    }
    // … and the odd one.
    for i in 2 * pairs..b {
        let mut z = [0.0f64; D];
        let mut q = 0.0;
        for j in 0..D {
            let mut v = xs[j][i] - mu[j];
            for t in 0..j {
                v -= lo[j][t] * z[t];
            }
            v *= inv[j];
            z[j] = v;
            q += v * v;
        }
        out[i] = base - 0.5 * q;
    }
}

/// Dispatches [`log_density_const`] for `d ≤ 10` (the interest and
/// sensorimotor mixtures of both environments); `false` for larger `d`.
#[allow(clippy::too_many_arguments)]
fn log_density_fixed(
    d: usize,
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: &[f64],
    base: f64,
    out: &mut [f64],
) -> bool {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => log_density_const::<$d>(xt, n, i0, mean, l, base, out),)*
                _ => return false,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10);
    true
}

/// Weighted statistics of one component from responsibilities `r` (length
/// `n`) on dimension-major data `xt`: returns `n_k = Σ r_i + 10ε` and writes
/// `mean = Σ r_i x_i / n_k` and the centred scatter
/// `cov = Σ r_i (x_i − mean)(x_i − mean)ᵀ / n_k` (no regularisation), like
/// scikit-learn's `_estimate_gaussian_covariances_full`. `w` is scratch of
/// length `(d + 1) n`.
pub(crate) fn component_stats(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
    w: &mut Vec<f64>,
) -> f64 {
    match component_stats_fixed(xt, n, d, r, mean, cov) {
        Some(nk) => nk,
        None => component_stats_rows(xt, n, d, r, mean, cov, w),
    }
}

/// [`component_stats`] for any `d`: `d` centred copies of the data, then one
/// pass per sum.
fn component_stats_rows(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
    w: &mut Vec<f64>,
) -> f64 {
    let nk = sum(r) + NK_EPS;
    w.resize((d + 1) * n, 0.0);
    let (centred, rw) = w.split_at_mut(d * n);
    for j in 0..d {
        let xj = &xt[j * n..(j + 1) * n];
        let mu = dot(r, xj) / nk;
        mean[j] = mu;
        for (c, x) in centred[j * n..(j + 1) * n].iter_mut().zip(xj) {
            *c = x - mu;
        }
    }
    for a in 0..d {
        let ca = &centred[a * n..(a + 1) * n];
        for ((o, ri), ci) in rw.iter_mut().zip(r).zip(ca) {
            *o = ri * ci;
        }
        for b in 0..=a {
            let v = dot(rw, &centred[b * n..(b + 1) * n]) / nk;
            cov[a * d + b] = v;
            cov[b * d + a] = v;
        }
    }
    nk
}

/// [`component_stats`] for a dimension known at compile time, in two sweeps
/// over the points (means, then the centred scatter) with every sum's four
/// partial sums in registers instead of `d` centred copies of the data and
/// `d (d + 3) / 2` passes over them. Each sum adds the same products in the
/// same order as [`dot`] and [`sum`] (partial sum `i mod 4`, then the
/// remainder), so the results are the same bits.
#[inline(always)]
fn component_stats_const<const D: usize>(
    xt: &[f64],
    n: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
) -> f64 {
    let r = &r[..n];
    let xs: [&[f64]; D] = core::array::from_fn(|j| &xt[j * n..(j + 1) * n]);
    let full = n - n % 4;
    let zero = [F2::splat(0.0); 2];
    // The four partial sums of a sum, lanes 0 1 | 2 3, reduced as `dot` does.
    let reduce = |s: [F2; 2], t: f64| {
        let ([a, b], [c, d]) = (s[0].lanes(), s[1].lanes());
        (a + b) + (c + d) + t
    };
    // Sweep 1: Σ r_i and Σ r_i x_ij.
    let mut sr = zero;
    let mut sx = [zero; D];
    for i in (0..full).step_by(4) {
        let rr = [F2::load(&r[i..]), F2::load(&r[i + 2..])];
        for h in 0..2 {
            sr[h] = sr[h] + rr[h];
        }
        for j in 0..D {
            for h in 0..2 {
                sx[j][h] = sx[j][h] + rr[h] * F2::load(&xs[j][i + 2 * h..]);
            }
        }
    }
    let nk = reduce(sr, r[full..].iter().sum::<f64>()) + NK_EPS;
    let mut mu = [0.0f64; D];
    for j in 0..D {
        let mut t = 0.0;
        for ii in full..n {
            t += r[ii] * xs[j][ii];
        }
        mu[j] = reduce(sx[j], t) / nk;
        mean[j] = mu[j];
    }
    // Sweep 2: Σ (r_i c_ia) c_ib with c = x − μ, for b ≤ a.
    let mu2 = mu.map(F2::splat);
    let mut acc = [[zero; D]; D];
    for i in (0..full).step_by(4) {
        let rr = [F2::load(&r[i..]), F2::load(&r[i + 2..])];
        let mut c = [zero; D];
        for j in 0..D {
            for h in 0..2 {
                c[j][h] = F2::load(&xs[j][i + 2 * h..]) - mu2[j];
            }
        }
        for a in 0..D {
            let rw = [rr[0] * c[a][0], rr[1] * c[a][1]];
            for b in 0..=a {
                for h in 0..2 {
                    acc[a][b][h] = acc[a][b][h] + rw[h] * c[b][h];
                }
            }
        }
    }
    for a in 0..D {
        for b in 0..=a {
            let mut t = 0.0;
            for ii in full..n {
                let rw = r[ii] * (xs[a][ii] - mu[a]);
                t += rw * (xs[b][ii] - mu[b]);
            }
            let v = reduce(acc[a][b], t) / nk;
            cov[a * D + b] = v;
            cov[b * D + a] = v;
        }
    }
    nk
}

/// Dispatches [`component_stats_const`] for `d ≤ 10`; `None` for larger `d`.
fn component_stats_fixed(
    xt: &[f64],
    n: usize,
    d: usize,
    r: &[f64],
    mean: &mut [f64],
    cov: &mut [f64],
) -> Option<f64> {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => Some(component_stats_const::<$d>(xt, n, r, mean, cov)),)*
                _ => None,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10)
}

/// M-step from responsibilities (component-major `k × n`) on dimension-major
/// data `xt`: `n_k = Σ_i r_ik + 10ε`, `μ_k = Σ r_ik x_i / n_k`,
/// `Σ_k = Σ r_ik (x_i − μ_k)(x_i − μ_k)ᵀ / n_k + reg·I`, `π_k = n_k / Σ_j n_j`.
pub(crate) fn m_step(
    xt: &[f64],
    n: usize,
    d: usize,
    k: usize,
    resp: &[f64],
    reg: f64,
) -> Result<Gmm, Error> {
    let d2 = d * d;
    let mut weights = vec![0.0; k];
    let mut means = vec![0.0; k * d];
    let mut chol = vec![0.0; k * d2];
    let mut cov = vec![0.0; d2];
    let mut w = Vec::new();
    for c in 0..k {
        let nk = component_stats(
            xt,
            n,
            d,
            &resp[c * n..(c + 1) * n],
            &mut means[c * d..(c + 1) * d],
            &mut cov,
            &mut w,
        );
        for a in 0..d {
            cov[a * d + a] += reg;
        }
        if !linalg::cholesky(d, &cov, &mut chol[c * d2..(c + 1) * d2]) {
            return Err(Error::IllDefinedCovariance { component: c });
        }
        weights[c] = nk;
    }
    let s: f64 = weights.iter().sum();
    for w in &mut weights {
        *w /= s;
    }
    Ok(Gmm::from_parts(d, weights, means, chol))
}

pub(crate) fn check_reg(reg: f64) -> Result<(), Error> {
    if !(reg.is_finite() && reg >= 0.0) {
        return Err(Error::param(
            "reg_covar",
            format!("is {reg}: use a finite value ≥ 0 (scikit-learn's default is 1e-6)"),
        ));
    }
    Ok(())
}

impl EmConfig {
    /// Checks the settings that do not depend on the data: `n_components ≥ 1`,
    /// `tol` finite and `> 0`, `max_iter ≥ 1`, `n_init ≥ 1`, `reg_covar`
    /// finite and `≥ 0`. ([`fit_em`] calls it, then also checks
    /// `n_components ≤` the number of points.)
    ///
    /// # Errors
    /// `InvalidParameter` naming the first offending field.
    pub fn validate(&self) -> Result<(), Error> {
        if self.n_components == 0 {
            return Err(Error::param(
                "n_components",
                "is 0: use at least 1 component",
            ));
        }
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return Err(Error::param(
                "tol",
                format!("is {}: use a finite value > 0 (default 1e-3)", self.tol),
            ));
        }
        if self.max_iter == 0 {
            return Err(Error::param(
                "max_iter",
                "is 0: use at least 1 iteration (default 100)",
            ));
        }
        if self.n_init == 0 {
            return Err(Error::param(
                "n_init",
                "is 0: use at least 1 initialisation (default 1)",
            ));
        }
        check_reg(self.reg_covar)
    }
}

fn check_config(c: &EmConfig, n: usize) -> Result<(), Error> {
    c.validate()?;
    if c.n_components > n {
        return Err(Error::param(
            "n_components",
            format!(
                "is {} but there are only {n} data points: use at most {n} components or give more data",
                c.n_components
            ),
        ));
    }
    Ok(())
}

/// Fits a full-covariance Gaussian mixture to `data` (`n × dim`, row-major)
/// by EM, exactly as scikit-learn's `GaussianMixture(covariance_type="full")`:
///
/// for each of `n_init` initialisations, iterate (E-step, M-step) at most
/// `max_iter` times; the lower bound of an iteration is the mean
/// log-likelihood from its E-step (parameters before the M-step); stop when
/// it changes by less than `tol`. Keep the initialisation with the highest
/// final lower bound; the returned mixture is the one after its last M-step.
///
/// Batch EM works in the data's own coordinates (no standardisation), so that
/// `reg_covar` means what it means in scikit-learn and the results match it
/// to rounding; scale the data yourself if the dimensions have very
/// different units.
///
/// `rng` is used only by [`Init::KMeans`].
///
/// # Errors
/// `InvalidData` for empty data, a length not a multiple of `dim`, or
/// non-finite values; `InvalidParameter` for `dim = 0`, `K = 0`, `K > n`,
/// `tol ≤ 0`, `max_iter = 0`, `n_init = 0`, a negative `reg_covar`, or a
/// given mixture whose dimension or number of components differs;
/// `IllDefinedCovariance { component }` when a covariance is not positive
/// definite after adding `reg_covar` (decrease `n_components`, increase
/// `reg_covar`, or scale the data).
pub fn fit_em(
    data: &[f64],
    dim: usize,
    config: &EmConfig,
    init: Init<'_>,
    rng: &mut Prng,
) -> Result<(Gmm, EmReport), Error> {
    let n = check_data(data, dim)?;
    check_config(config, n)?;
    let k = config.n_components;
    if let Init::Given(g) = init {
        if g.dim() != dim {
            return Err(Error::param(
                "init",
                format!(
                    "the initial mixture has dim {} but the data has {dim}",
                    g.dim()
                ),
            ));
        }
        if g.n_components() != k {
            return Err(Error::param(
                "init",
                format!(
                    "the initial mixture has {} components but n_components = {k}: make them agree",
                    g.n_components()
                ),
            ));
        }
    }
    let xt = transpose(data, n, dim);
    let mut es = Estep::default();
    let mut best: Option<(Gmm, EmReport, f64)> = None;
    // From given parameters every initialisation is the same deterministic
    // run (scikit-learn repeats it n_init times): run it once.
    let n_init = match init {
        Init::Given(_) => 1,
        Init::KMeans => config.n_init,
    };
    for _ in 0..n_init {
        let mut g = match init {
            Init::Given(g) => g.clone(),
            Init::KMeans => {
                let labels = kmeans::kmeans(data, n, dim, k, rng);
                let mut resp = vec![0.0; k * n];
                for (i, &l) in labels.iter().enumerate() {
                    resp[l * n + i] = 1.0;
                }
                m_step(&xt, n, dim, k, &resp, config.reg_covar)?
            }
        };
        let mut lb = f64::NEG_INFINITY;
        let mut bounds = Vec::with_capacity(config.max_iter.min(1000));
        let mut converged = false;
        for _ in 0..config.max_iter {
            let prev = lb;
            lb = es.run(&g, &xt, n);
            g = m_step(&xt, n, dim, k, &es.resp, config.reg_covar)?;
            bounds.push(lb);
            if libm::fabs(lb - prev) < config.tol {
                converged = true;
                break;
            }
        }
        let better = match &best {
            None => true,
            Some((_, _, b)) => lb > *b,
        };
        if better {
            let report = EmReport {
                n_iter: bounds.len(),
                converged,
                lower_bounds: bounds,
            };
            best = Some((g, report, lb));
        }
    }
    let (g, report, _) = best.expect("n_init ≥ 1");
    Ok((g, report))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kernels for a dimension known at compile time (two lanes, sums in
    /// registers) compute the same bits as the generic ones, for every `d` they
    /// cover and a number of points that is neither even nor a multiple of 4.
    #[test]
    fn fixed_dimension_kernels_match_the_generic_ones_bit_for_bit() {
        use rand::RngExt;
        let mut rng = crate::prng(7);
        for d in 1..=10 {
            for n in [1, 2, 3, 5, 37, 258] {
                let xt: Vec<f64> = (0..n * d).map(|_| rng.random_range(-3.0..3.0)).collect();
                let r: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
                let mean: Vec<f64> = (0..d).map(|_| rng.random_range(-1.0..1.0)).collect();
                // A lower-triangular factor with a positive diagonal.
                let mut l = vec![0.0; d * d];
                for a in 0..d {
                    for b in 0..a {
                        l[a * d + b] = rng.random_range(-0.5..0.5);
                    }
                    l[a * d + a] = rng.random_range(0.5..2.0);
                }
                let b = n.min(BLOCK);
                let (mut fixed, mut rows) = (vec![0.0; b], vec![0.0; b]);
                assert!(log_density_fixed(
                    d, &xt, n, 0, &mean, &l, -1.25, &mut fixed
                ));
                let (mut z, mut q) = (vec![0.0; d * BLOCK], vec![0.0; BLOCK]);
                log_density_rows(&mut z, &mut q, d, &xt, n, 0, &mean, &l, -1.25, &mut rows);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&fixed), bits(&rows), "log density, d = {d}, n = {n}");

                let (mut m1, mut c1) = (vec![0.0; d], vec![0.0; d * d]);
                let (mut m2, mut c2) = (vec![0.0; d], vec![0.0; d * d]);
                let nk1 = component_stats_fixed(&xt, n, d, &r, &mut m1, &mut c1).unwrap();
                let nk2 = component_stats_rows(&xt, n, d, &r, &mut m2, &mut c2, &mut Vec::new());
                assert_eq!(nk1.to_bits(), nk2.to_bits(), "n_k, d = {d}, n = {n}");
                assert_eq!(bits(&m1), bits(&m2), "mean, d = {d}, n = {n}");
                assert_eq!(bits(&c1), bits(&c2), "scatter, d = {d}, n = {n}");
            }
        }
        assert!(!log_density_fixed(
            11,
            &[0.0; 11],
            1,
            0,
            &[0.0; 11],
            &[1.0; 121],
            0.0,
            &mut [0.0]
        ));
    }

    /// The vector passes of the E-step agree with their scalar forms.
    #[test]
    fn vector_passes_match_the_scalar_forms() {
        use rand::RngExt;
        let mut rng = crate::prng(8);
        for n in [1, 2, 7, 8, 9, 33] {
            let l: Vec<f64> = (0..n).map(|_| rng.random_range(-50.0..0.0)).collect();
            let m0: Vec<f64> = (0..n).map(|_| rng.random_range(-50.0..0.0)).collect();
            let mut m = m0.clone();
            max_into(&mut m, &l);
            for i in 0..n {
                assert_eq!(m[i], if l[i] > m0[i] { l[i] } else { m0[i] });
            }
            let (mut e, mut s) = (l.clone(), vec![0.5; n]);
            exp_shifted_accumulate(&mut e, &m, &mut s);
            for i in 0..n {
                let want = linalg::exp_nonpos(l[i] - m[i]);
                assert_eq!(e[i].to_bits(), want.to_bits());
                assert_eq!(s[i].to_bits(), (0.5 + want).to_bits());
            }
            let mut r = l.clone();
            mul_into(&mut r, &m0);
            for i in 0..n {
                assert_eq!(r[i].to_bits(), (l[i] * m0[i]).to_bits());
            }
        }
    }

    #[test]
    fn config_errors() {
        let data = [0.0, 1.0, 2.0];
        let mut rng = crate::prng(1);
        let bad = |c: EmConfig| fit_em(&data, 1, &c, Init::KMeans, &mut crate::prng(1)).is_err();
        assert!(bad(EmConfig {
            n_components: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            n_components: 4,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            tol: 0.0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            tol: f64::NAN,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            max_iter: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            n_init: 0,
            ..EmConfig::default()
        }));
        assert!(bad(EmConfig {
            reg_covar: -1.0,
            ..EmConfig::default()
        }));
        assert!(fit_em(&[], 1, &EmConfig::default(), Init::KMeans, &mut rng).is_err());
        assert!(fit_em(&data, 2, &EmConfig::default(), Init::KMeans, &mut rng).is_err());
        assert!(
            fit_em(
                &[0.0, f64::INFINITY],
                1,
                &EmConfig::default(),
                Init::KMeans,
                &mut rng
            )
            .is_err()
        );
        // one component on 3 points fits
        let (g, r) = fit_em(&data, 1, &EmConfig::default(), Init::KMeans, &mut rng).unwrap();
        assert!(libm::fabs(g.mean(0)[0] - 1.0) < 1e-12);
        assert!(libm::fabs(g.covariance(0)[0] - (2.0 / 3.0 + 1e-6)) < 1e-12);
        assert!(r.converged);
    }

    fn field(r: Result<(), Error>) -> &'static str {
        match r {
            Err(Error::InvalidParameter { field, .. }) => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn validate_names_the_field() {
        assert_eq!(EmConfig::default().validate(), Ok(()));
        let d = EmConfig::default;
        let cases: [(EmConfig, &str); 7] = [
            (
                EmConfig {
                    n_components: 0,
                    ..d()
                },
                "n_components",
            ),
            (EmConfig { tol: 0.0, ..d() }, "tol"),
            (
                EmConfig {
                    tol: f64::INFINITY,
                    ..d()
                },
                "tol",
            ),
            (EmConfig { max_iter: 0, ..d() }, "max_iter"),
            (EmConfig { n_init: 0, ..d() }, "n_init"),
            (
                EmConfig {
                    reg_covar: -1e-9,
                    ..d()
                },
                "reg_covar",
            ),
            (
                EmConfig {
                    reg_covar: f64::NAN,
                    ..d()
                },
                "reg_covar",
            ),
        ];
        for (c, f) in cases {
            assert_eq!(field(c.validate()), f, "{c:?}");
            // fit_em reports the same field
            let r = fit_em(&[0.0, 1.0, 2.0], 1, &c, Init::KMeans, &mut crate::prng(0));
            assert_eq!(field(r.map(|_| ())), f);
        }
        // the data-dependent check stays in fit_em
        let c = EmConfig {
            n_components: 4,
            ..d()
        };
        assert_eq!(c.validate(), Ok(()));
        let r = fit_em(&[0.0, 1.0, 2.0], 1, &c, Init::KMeans, &mut crate::prng(0));
        assert_eq!(field(r.map(|_| ())), "n_components");
    }

    #[test]
    fn all_ones_responsibilities_give_the_empirical_covariance() {
        let data = [0.0, 1.0, 2.0, 0.5, -1.0, 3.0, 4.0, 1.0];
        let g = m_step(&transpose(&data, 4, 2), 4, 2, 1, &[1.0; 4], 0.0).unwrap();
        let m = [1.25, 1.375];
        let mut c = [0.0; 4];
        for i in 0..4 {
            let z = [data[2 * i] - m[0], data[2 * i + 1] - m[1]];
            for a in 0..2 {
                for b in 0..2 {
                    c[a * 2 + b] += z[a] * z[b] / 4.0;
                }
            }
        }
        let s = g.covariance(0);
        for (x, y) in s.iter().zip(&c) {
            assert!(libm::fabs(x - y) < 1e-14);
        }
    }
}
