//! The E-step on dimension-major data: `log p(x_i)` and the responsibilities `r_ik`, blocked.
//!
//! [`Estep::run`] computes `ℓ_ik = ln π_k + log N(x_i | k)` for a block of
//! points at a time, one component after another (the forward substitution
//! row by row over the block), then the log-sum-exp over components per point
//! and `r_ik = exp(ℓ_ik − log p(x_i))`. For `d ≤ 10` the log-density loop is
//! specialised to the dimension ([`log_density_fixed`]): for d = 2–9 (the
//! interest mixtures of SAGG-RIAC, d = 4, and ACTUATOR-RIAC, d = 9, among
//! them), and d = 10 natively, as a loop over points with a scalar body that
//! LLVM vectorises (`points.rs`, two lanes in the baseline build and wasm,
//! four with AVX2); for d = 1, and d = 10 in wasm, two points at a time with
//! `z` in registers ([`log_density_const`]) — whichever measured faster
//! (docs/benchmarks.md, "The E-step's log-densities as a loop over points").
//! The log-sum-exp passes run on two lanes. Both forms do the same operations
//! in the same order; the tests below hold every specialised pass to the
//! generic scalar one, bit for bit. Batch EM, online EM and
//! `Gmm::score_samples` all go through here.

use alloc::vec::Vec;

use super::exp::exp_nonpos;
use super::lanes::F2;
#[cfg(any(test, feature = "measure"))]
use super::points::Real;
use super::points::log_density_points;
use crate::gmm::linalg::Factor;

/// Points per block in the E-step (the block's `d × B` scratch stays in L1).
pub(super) const BLOCK: usize = 256;

/// A mixture as the E-step reads it, borrowed from a `Gmm`: `K` weights,
/// means (`K × d`), Cholesky factors (`K × d × d`) and normalisers
/// `−½ d ln 2π − Σ ln diag L_k`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Params<'a> {
    pub(crate) dim: usize,
    pub(crate) weights: &'a [f64],
    pub(crate) means: &'a [f64],
    pub(crate) chol: &'a [f64],
    pub(crate) log_norm: &'a [f64],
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
    pub(super) m: Vec<f64>,
    pub(super) s: Vec<f64>,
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
    pub(crate) fn run(&mut self, g: Params<'_>, xt: &[f64], n: usize) -> f64 {
        run_dispatched(self, &g, xt, n)
    }

    /// The responsibilities `r_ic` of component `c` from the last run (`n` values).
    pub(crate) fn responsibilities(&self, c: usize) -> &[f64] {
        let n = self.logp.len();
        &self.resp[c * n..(c + 1) * n]
    }
}

/// [`Estep::run`] compiled twice natively — for the baseline x86-64 and for
/// AVX2, chosen at run time (`multiversion`, with the `std` feature) — and
/// once elsewhere. The same operations either way (no fused multiply-add:
/// Rust never contracts `a * b + c`), so the same bits; a test below holds
/// the dispatched run to the baseline one.
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
fn run_dispatched(es: &mut Estep, g: &Params, xt: &[f64], n: usize) -> f64 {
    run_body(es, *g, xt, n)
}

/// The body of [`Estep::run`] (called directly: the baseline build, for the
/// tests and the f32 measurement).
#[inline(always)]
pub(crate) fn run_body(es: &mut Estep, g: Params<'_>, xt: &[f64], n: usize) -> f64 {
    {
        let d = g.dim;
        let k = g.weights.len();
        es.resp.resize(k * n, 0.0);
        es.logp.resize(n, 0.0);
        es.z.resize(d * BLOCK, 0.0);
        es.q.resize(BLOCK, 0.0);
        es.m.resize(BLOCK, 0.0);
        es.s.resize(BLOCK, 0.0);
        let mut total = 0.0;
        let mut i0 = 0;
        while i0 < n {
            let b = BLOCK.min(n - i0);
            for c in 0..k {
                let mean = &g.means[c * d..(c + 1) * d];
                let l = Factor::nth(g.chol, d, c);
                let base = libm::log(g.weights[c]) + g.log_norm[c];
                let out = &mut es.resp[c * n + i0..c * n + i0 + b];
                if !log_density_fixed(d, xt, n, i0, mean, l, base, out) {
                    log_density_rows(&mut es.z, &mut es.q, d, xt, n, i0, mean, l, base, out);
                }
            }
            normalise_block(es, k, n, i0, b, &mut total);
            i0 += b;
        }
        total / n as f64
    }
}

/// The log-sum-exp over the `k` components of the block of `b` points from
/// `i0`, whose `ℓ_ik` are in `es.resp`: writes `log p(x_i)` to `es.logp` and
/// `r_ik` over `ℓ_ik`, and adds each `log p(x_i)` to `total` in turn (the
/// running sum over blocks, in the order of the points). Also the second half
/// of the f32 measurement (`estep_f32.rs`).
#[inline(always)]
pub(super) fn normalise_block(
    es: &mut Estep,
    k: usize,
    n: usize,
    i0: usize,
    b: usize,
    total: &mut f64,
) {
    let m = &mut es.m[..b];
    m.fill(f64::NEG_INFINITY);
    for c in 0..k {
        max_into(m, &es.resp[c * n + i0..c * n + i0 + b]);
    }
    let s = &mut es.s[..b];
    s.fill(0.0);
    for c in 0..k {
        exp_shifted_accumulate(&mut es.resp[c * n + i0..c * n + i0 + b], m, s);
    }
    for ((si, mi), lp) in s.iter_mut().zip(m.iter()).zip(&mut es.logp[i0..i0 + b]) {
        *lp = mi + libm::log(*si);
        *total += *lp;
        *si = 1.0 / *si;
    }
    for c in 0..k {
        mul_into(&mut es.resp[c * n + i0..c * n + i0 + b], s);
    }
}

/// `m_i ← ℓ_i` where `ℓ_i > m_i` (not `f64::max`: in wasm that is a call to
/// `fmax`, for its NaN rule; no ℓ is NaN).
#[inline(always)]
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
#[inline(always)]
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
#[inline(always)]
fn exp_shifted_accumulate(l: &mut [f64], m: &[f64], s: &mut [f64]) {
    const W: usize = 8;
    let mut lc = l.chunks_exact_mut(W);
    let mut mc = m.chunks_exact(W);
    let mut sc = s.chunks_exact_mut(W);
    for ((l8, m8), s8) in (&mut lc).zip(&mut mc).zip(&mut sc) {
        // Four independent exponentials, written out: `core::array::from_fn`'s
        // closure was not inlined in the release profile.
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
        let e = exp_nonpos(*li - mi);
        *li = e;
        *si += e;
    }
}

/// `out_i = base − ½‖L⁻¹(x_i − μ)‖²` for a block of points, any `d`: the
/// forward substitution row by row over the block
/// (`z_j = (x_j − μ_j − Σ_{l<j} L_jl z_l) / L_jj` as vector operations).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn log_density_rows(
    zs: &mut [f64],
    qs: &mut [f64],
    d: usize,
    xt: &[f64],
    n: usize,
    i0: usize,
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
        let xj = &xt[j * n + i0..j * n + i0 + b];
        let mu = mean[j];
        for (z, x) in zj.iter_mut().zip(xj) {
            *z = x - mu;
        }
        for t in 0..j {
            let ljt = l.at(j, t);
            for (z, zt) in zj.iter_mut().zip(&done[t * BLOCK..t * BLOCK + b]) {
                *z -= ljt * zt;
            }
        }
        let inv = 1.0 / l.at(j, j);
        for (z, qi) in zj.iter_mut().zip(q.iter_mut()) {
            *z *= inv;
            *qi += *z * *z;
        }
    }
    for (o, qi) in out.iter_mut().zip(q.iter()) {
        *o = base - 0.5 * qi;
    }
}

/// [`log_density_rows`] for a dimension known at compile time: two points at
/// a time with `z` in registers. The same operations in the same order, so
/// the same bits.
#[inline(always)]
fn log_density_const<const D: usize>(
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let xs: [&[f64]; D] = core::array::from_fn(|j| &xt[j * n + i0..j * n + i0 + b]);
    let mu: [f64; D] = core::array::from_fn(|j| mean[j]);
    let inv: [f64; D] = core::array::from_fn(|j| 1.0 / l.at(j, j));
    let lo: [[f64; D]; D] = core::array::from_fn(|j| core::array::from_fn(|t| l.at(j, t)));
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

/// The default E-step's log-density kernel for `d ≤ 10` (the interest and
/// sensorimotor mixtures of both environments; `false` for larger `d`):
/// [`log_density_points`] (the loop over points, LLVM's lanes) where it
/// measured faster than [`log_density_const`] (two lanes written out), the
/// latter elsewhere (docs/benchmarks.md, "The E-step's log-densities as a
/// loop over points"). The same bits either way.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn log_density_fixed(
    d: usize,
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) -> bool {
    macro_rules! fixed {
        (points $($p:literal)*; lanes $($d:literal)*) => {
            match d {
                $($p => log_density_points::<f64, $p>(xt, n, i0, mean, l, base, out),)*
                $($d => log_density_const::<$d>(xt, n, i0, mean, l, base, out),)*
                _ => return false,
            }
        };
    }
    // d = 10: the loop over points is 2–4× faster natively, 2× slower in
    // wasm (V8); d = 1: slower on both.
    #[cfg(not(target_arch = "wasm32"))]
    fixed!(points 2 3 4 5 6 7 8 9 10; lanes 1);
    #[cfg(target_arch = "wasm32")]
    fixed!(points 2 3 4 5 6 7 8 9; lanes 1 10);
    true
}

/// [`log_density_const`] for every `d ≤ 10` (two lanes; the default kernel
/// before the loop over points, kept for the measurement and the tests);
/// `false` for larger `d`.
#[cfg(any(test, feature = "measure"))]
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn log_density_lanes(
    d: usize,
    xt: &[f64],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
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

/// [`log_density_points`] in `T` for every `d ≤ 10`; `false` for larger `d`.
#[cfg(any(test, feature = "measure"))]
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn log_density_points_any<T: Real>(
    d: usize,
    xt: &[T],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) -> bool {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => log_density_points::<T, $d>(xt, n, i0, mean, l, base, out),)*
                _ => return false,
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10);
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use rand::RngExt;

    /// The log-density kernels for a dimension known at compile time (the
    /// default, and both its forms for every `d`: two lanes with `z` in
    /// registers, the loop over points) compute the same bits as the generic
    /// one, for every `d` they cover and a number of points that is neither
    /// even nor a multiple of 4.
    #[test]
    fn fixed_dimension_log_density_matches_the_generic_one_bit_for_bit() {
        let mut rng = crate::prng(7);
        for d in 1..=10 {
            for n in [1, 2, 3, 5, 37, 258] {
                let xt: Vec<f64> = (0..n * d).map(|_| rng.random_range(-3.0..3.0)).collect();
                let mean: Vec<f64> = (0..d).map(|_| rng.random_range(-1.0..1.0)).collect();
                // A lower-triangular factor with a positive diagonal.
                let mut l = vec![0.0; d * d];
                for a in 0..d {
                    for b in 0..a {
                        l[a * d + b] = rng.random_range(-0.5..0.5);
                    }
                    l[a * d + a] = rng.random_range(0.5..2.0);
                }
                let l = Factor::new(d, &l);
                let b = n.min(BLOCK);
                let (mut fixed, mut rows) = (vec![0.0; b], vec![0.0; b]);
                let (mut lanes, mut points) = (vec![0.0; b], vec![0.0; b]);
                assert!(log_density_fixed(d, &xt, n, 0, &mean, l, -1.25, &mut fixed));
                assert!(log_density_lanes(d, &xt, n, 0, &mean, l, -1.25, &mut lanes));
                assert!(log_density_points_any(
                    d,
                    &xt,
                    n,
                    0,
                    &mean,
                    l,
                    -1.25,
                    &mut points
                ));
                let (mut z, mut q) = (vec![0.0; d * BLOCK], vec![0.0; BLOCK]);
                log_density_rows(&mut z, &mut q, d, &xt, n, 0, &mean, l, -1.25, &mut rows);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&fixed), bits(&rows), "log density, d = {d}, n = {n}");
                assert_eq!(bits(&lanes), bits(&rows), "two lanes, d = {d}, n = {n}");
                assert_eq!(bits(&points), bits(&rows), "points, d = {d}, n = {n}");
            }
        }
        assert!(!log_density_fixed(
            11,
            &[0.0; 11],
            1,
            0,
            &[0.0; 11],
            Factor::new(11, &[1.0; 121]),
            0.0,
            &mut [0.0]
        ));
    }

    /// The E-step as dispatched (AVX2 where the machine has it, with the `std`
    /// feature) gives the bits of its body compiled for the baseline target,
    /// for the dimensions of both environments' mixtures, a generic one, and
    /// a number of points that spans blocks and is odd.
    #[test]
    fn dispatched_e_step_matches_the_baseline_bit_for_bit() {
        let mut rng = crate::prng(9);
        for (d, k) in [(1, 3), (4, 12), (9, 12), (9, 28), (12, 4)] {
            let n = 2 * BLOCK + 37;
            let xt: Vec<f64> = (0..n * d).map(|_| rng.random_range(-2.0..2.0)).collect();
            let raw: Vec<f64> = (0..k).map(|_| rng.random_range(0.1..1.0)).collect();
            let total: f64 = raw.iter().sum();
            let weights: Vec<f64> = raw.iter().map(|w| w / total).collect();
            let means: Vec<f64> = (0..k * d).map(|_| rng.random_range(-1.0..1.0)).collect();
            let mut chol = vec![0.0; k * d * d];
            for c in 0..k {
                for a in 0..d {
                    for b in 0..a {
                        chol[c * d * d + a * d + b] = rng.random_range(-0.3..0.3);
                    }
                    chol[c * d * d + a * d + a] = rng.random_range(0.2..1.5);
                }
            }
            let log_norm: Vec<f64> = (0..k).map(|_| rng.random_range(-3.0..0.0)).collect();
            let g = Params {
                dim: d,
                weights: &weights,
                means: &means,
                chol: &chol,
                log_norm: &log_norm,
            };
            let (mut a, mut b) = (Estep::default(), Estep::default());
            let la = a.run(g, &xt, n);
            let lb = run_body(&mut b, g, &xt, n);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(la.to_bits(), lb.to_bits(), "lower bound, d = {d}, k = {k}");
            assert_eq!(bits(&a.logp), bits(&b.logp), "log p, d = {d}, k = {k}");
            assert_eq!(
                bits(&a.resp),
                bits(&b.resp),
                "responsibilities, d = {d}, k = {k}"
            );
        }
    }

    /// The vector passes of the E-step agree with their scalar forms.
    #[test]
    fn vector_passes_match_the_scalar_forms() {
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
                let want = exp_nonpos(l[i] - m[i]);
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
}
