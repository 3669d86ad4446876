//! The E-step with its log-densities in `f32` lanes: a measurement, on no default path.
//!
//! [`run_f32_4`] and [`run_f32_8`] are [`Estep::run`] with the forward
//! substitution `z = L⁻¹(x − μ)` and `‖z‖²` computed in `f32`, four or eight
//! points at a time (one SSE or wasm `simd128` register, one AVX2 register),
//! on data converted to `f32` once; `ℓ_ik = ln π_k + log N_k − ½‖z‖²` and all
//! that follows (the log-sum-exp, the responsibilities, the mean of
//! `log p(x_i)`) stay in `f64`, through the same pass as the default E-step
//! (`estep.rs::normalise_block`). Only `core/benches/estep_f32.rs` (through
//! `gmm::measure`) calls them; the results and the verdict are in
//! docs/benchmarks.md ("f32 lanes for the E-step's log-densities"). The
//! lanes are plain `[f32; W]` loops, left to LLVM to vectorise.

use super::estep::{BLOCK, Estep, Params, log_density_fixed, normalise_block};
use crate::gmm::linalg::Factor;

/// What a run computes: the whole E-step, or only the log-densities
/// `ℓ_ik` (left in `Estep::resp`; to time the part that f32 changes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Pass {
    Estep,
    Densities,
}

/// The f32 E-step, four points at a time, compiled for the baseline target
/// (SSE2 natively, `simd128` in wasm). The mean of `log p(x_i)` (0 for
/// [`Pass::Densities`]); `None` for `d > 10`.
pub(crate) fn run_f32_4(
    es: &mut Estep,
    g: Params<'_>,
    xt: &[f32],
    n: usize,
    pass: Pass,
) -> Option<f64> {
    blocks(es, g, n, pass, F32Lanes::<4>(xt), normalise_baseline)
}

/// The f32 E-step, eight points at a time, compiled for AVX2 too and chosen
/// at run time like [`Estep::run`]. As [`run_f32_4`] otherwise.
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
pub(crate) fn run_f32_8(
    es: &mut Estep,
    g: &Params,
    xt: &[f32],
    n: usize,
    pass: Pass,
) -> Option<f64> {
    blocks(es, *g, n, pass, F32Lanes::<8>(xt), normalise_dispatched)
}

/// The f64 log-densities alone (the default E-step's kernel,
/// `estep.rs::log_density_fixed`), `dispatched` as [`Estep::run`] or the
/// baseline build. `None` for `d > 10`.
pub(crate) fn densities_f64(
    es: &mut Estep,
    g: Params<'_>,
    xt: &[f64],
    n: usize,
    dispatched: bool,
) -> Option<f64> {
    if dispatched {
        densities_f64_dispatched(es, &g, xt, n)
    } else {
        densities_f64_body(es, g, xt, n)
    }
}

#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
fn densities_f64_dispatched(es: &mut Estep, g: &Params, xt: &[f64], n: usize) -> Option<f64> {
    densities_f64_body(es, *g, xt, n)
}

#[inline(always)]
fn densities_f64_body(es: &mut Estep, g: Params<'_>, xt: &[f64], n: usize) -> Option<f64> {
    blocks(es, g, n, Pass::Densities, F64Lanes(xt), normalise_baseline)
}

/// A log-density kernel on dimension-major data: `out_i = base − ½‖L⁻¹(x_i − μ)‖²`
/// for the block of points from `i0` (a trait, not a closure: a closure was
/// not inlined, and outside the AVX2 build's function it lost AVX2).
trait Density {
    #[allow(clippy::too_many_arguments)]
    fn fill(
        &self,
        d: usize,
        n: usize,
        i0: usize,
        mean: &[f64],
        l: Factor<'_>,
        base: f64,
        out: &mut [f64],
    );
}

/// The default E-step's f64 kernel (`estep.rs::log_density_fixed`, two lanes).
struct F64Lanes<'a>(&'a [f64]);

/// The f32 kernel, `W` lanes.
struct F32Lanes<'a, const W: usize>(&'a [f32]);

impl Density for F64Lanes<'_> {
    #[inline(always)]
    fn fill(
        &self,
        d: usize,
        n: usize,
        i0: usize,
        mean: &[f64],
        l: Factor<'_>,
        base: f64,
        out: &mut [f64],
    ) {
        let done = log_density_fixed(d, self.0, n, i0, mean, l, base, out);
        debug_assert!(done, "d ≤ 10 checked by blocks");
    }
}

impl<const W: usize> Density for F32Lanes<'_, W> {
    #[inline(always)]
    fn fill(
        &self,
        d: usize,
        n: usize,
        i0: usize,
        mean: &[f64],
        l: Factor<'_>,
        base: f64,
        out: &mut [f64],
    ) {
        log_density_f32_fixed::<W>(d, self.0, n, i0, mean, l, base, out);
    }
}

/// The E-step's loop over blocks of points and components, with `density`
/// filling `ℓ_ik` for a block, then, for [`Pass::Estep`], the default
/// E-step's log-sum-exp pass (`normalise`).
#[inline(always)]
fn blocks(
    es: &mut Estep,
    g: Params<'_>,
    n: usize,
    pass: Pass,
    density: impl Density,
    normalise: fn(&mut Estep, usize, usize, usize, usize, &mut f64),
) -> Option<f64> {
    let d = g.dim;
    let k = g.weights.len();
    if d > 10 {
        return None;
    }
    es.resp.resize(k * n, 0.0);
    es.logp.resize(n, 0.0);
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
            density.fill(d, n, i0, mean, l, base, out);
        }
        if pass == Pass::Estep {
            normalise(es, k, n, i0, b, &mut total);
        }
        i0 += b;
    }
    Some(total / n as f64)
}

/// The default E-step's log-sum-exp pass, compiled for the baseline target
/// on its own: inlined into the f32 kernels' big functions it lost the
/// inlining of its two-lane exponential (`[f64; 2]::map`), and half its speed.
#[inline(never)]
fn normalise_baseline(es: &mut Estep, k: usize, n: usize, i0: usize, b: usize, total: &mut f64) {
    normalise_block(es, k, n, i0, b, total);
}

/// The same, AVX2 where the machine has it, as in [`Estep::run`].
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
fn normalise_dispatched(es: &mut Estep, k: usize, n: usize, i0: usize, b: usize, total: &mut f64) {
    normalise_block(es, k, n, i0, b, total);
}

/// [`log_density_f32`] for `d ≤ 10` (checked by the caller).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn log_density_f32_fixed<const W: usize>(
    d: usize,
    xt: &[f32],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    macro_rules! fixed {
        ($($d:literal)*) => {
            match d {
                $($d => log_density_f32::<$d, W>(xt, n, i0, mean, l, base, out),)*
                _ => unreachable!("d ≤ 10"),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8 9 10);
}

/// `out_i = base − ½‖L⁻¹(x_i − μ)‖²` for a block of points, the substitution
/// and the squared norm in `f32`, `W` points at a time (then one at a time
/// for the rest); `base` and the result in `f64`.
#[inline(always)]
fn log_density_f32<const D: usize, const W: usize>(
    xt: &[f32],
    n: usize,
    i0: usize,
    mean: &[f64],
    l: Factor<'_>,
    base: f64,
    out: &mut [f64],
) {
    let b = out.len();
    let xs: [&[f32]; D] = core::array::from_fn(|j| &xt[j * n + i0..j * n + i0 + b]);
    let mu: [f32; D] = core::array::from_fn(|j| mean[j] as f32);
    let inv: [f32; D] = core::array::from_fn(|j| (1.0 / l.at(j, j)) as f32);
    let lo: [[f32; D]; D] = core::array::from_fn(|j| core::array::from_fn(|t| l.at(j, t) as f32));
    let full = b / W * W;
    for (p, o) in out[..full].chunks_exact_mut(W).enumerate() {
        let i = p * W;
        let mut z = [[0.0f32; W]; D];
        let mut q = [0.0f32; W];
        for j in 0..D {
            let x = &xs[j][i..i + W];
            let mut v = [0.0f32; W];
            for w in 0..W {
                v[w] = x[w] - mu[j];
            }
            for t in 0..j {
                for w in 0..W {
                    v[w] -= lo[j][t] * z[t][w];
                }
            }
            for w in 0..W {
                v[w] *= inv[j];
                q[w] += v[w] * v[w];
            }
            z[j] = v;
        }
        for w in 0..W {
            o[w] = base - 0.5 * f64::from(q[w]);
        }
    }
    for i in full..b {
        let mut z = [0.0f32; D];
        let mut q = 0.0f32;
        for j in 0..D {
            let mut v = xs[j][i] - mu[j];
            for t in 0..j {
                v -= lo[j][t] * z[t];
            }
            v *= inv[j];
            z[j] = v;
            q += v * v;
        }
        out[i] = base - 0.5 * f64::from(q);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;
    use rand::RngExt;

    /// The f32 E-step (four and eight lanes) agrees with the f64 one within
    /// the f32 tolerance: `log p(x_i)` within `1e-4`, `r_ik` within `1e-4`
    /// (f32's `ε = 6·10⁻⁸` times `‖z‖²`, which is at most a few hundred for
    /// these points and components), for every dimension it covers, numbers
    /// of points that span blocks and leave a remainder of 1 to 7 points,
    /// data on the interest model's scale (`[−1, 1]`). A wrong index or a
    /// lost term would be off by far more.
    #[test]
    fn f32_e_step_agrees_with_the_f64_one() {
        let mut rng = crate::prng(11);
        for d in 1..=10 {
            for (n, k) in [(1, 1), (7, 3), (2 * BLOCK + 13, 12), (301, 5)] {
                let x: Vec<f64> = (0..n * d).map(|_| rng.random_range(-1.0..1.0)).collect();
                let raw: Vec<f64> = (0..k).map(|_| rng.random_range(0.1..1.0)).collect();
                let sum: f64 = raw.iter().sum();
                let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
                let means: Vec<f64> = (0..k * d).map(|_| rng.random_range(-1.0..1.0)).collect();
                let mut chol = vec![0.0; k * d * d];
                let mut log_norm = vec![0.0; k];
                for c in 0..k {
                    for a in 0..d {
                        for b in 0..a {
                            chol[c * d * d + a * d + b] = rng.random_range(-0.2..0.2);
                        }
                        chol[c * d * d + a * d + a] = rng.random_range(0.2..1.0);
                    }
                    log_norm[c] = -Factor::nth(&chol, d, c).half_log_det() - 0.919 * d as f64;
                }
                let g = Params {
                    dim: d,
                    weights: &weights,
                    means: &means,
                    chol: &chol,
                    log_norm: &log_norm,
                };
                let xt32: Vec<f32> = x.iter().map(|v| *v as f32).collect();
                let mut want = Estep::default();
                let lb = want.run(g, &x, n);
                for (lanes, mut got) in [(4, Estep::default()), (8, Estep::default())] {
                    let lb32 = if lanes == 4 {
                        run_f32_4(&mut got, g, &xt32, n, Pass::Estep)
                    } else {
                        run_f32_8(&mut got, &g, &xt32, n, Pass::Estep)
                    }
                    .unwrap();
                    let dlp = want
                        .logp
                        .iter()
                        .zip(&got.logp)
                        .map(|(a, b)| libm::fabs(a - b))
                        .fold(0.0, f64::max);
                    let dr = want
                        .resp
                        .iter()
                        .zip(&got.resp)
                        .map(|(a, b)| libm::fabs(a - b))
                        .fold(0.0, f64::max);
                    let what = alloc::format!("{lanes} lanes, d = {d}, n = {n}, k = {k}");
                    assert!(dlp < 1e-4, "log p off by {dlp:e}, {what}");
                    assert!(dr < 1e-4, "r off by {dr:e}, {what}");
                    assert!(libm::fabs(lb - lb32) < 1e-4, "lower bound, {what}");
                    // … and not the same bits: the f32 pass is what ran.
                    assert!(dlp > 0.0 || n == 1, "{what}");
                }
            }
        }
        let g = Params {
            dim: 11,
            weights: &[1.0],
            means: &[0.0; 11],
            chol: &[1.0; 121],
            log_norm: &[0.0],
        };
        let mut es = Estep::default();
        assert_eq!(run_f32_4(&mut es, g, &[0.0; 11], 1, Pass::Estep), None);
        assert_eq!(densities_f64(&mut es, g, &[0.0; 11], 1, true), None);
    }

    /// The f64 log-densities alone are the default E-step's `ℓ_ik`, bit for
    /// bit (with one component the E-step's `log p(x_i)` is `ℓ_i` exactly:
    /// `ℓ + ln exp(0)`), dispatched or not; and the f32 ones agree with them
    /// within the f32 tolerance.
    #[test]
    fn densities_alone_are_the_e_step_s() {
        let mut rng = crate::prng(12);
        for d in [4, 9] {
            let n = BLOCK + 37;
            let x: Vec<f64> = (0..n * d).map(|_| rng.random_range(-1.0..1.0)).collect();
            let xt32: Vec<f32> = x.iter().map(|v| *v as f32).collect();
            let means: Vec<f64> = (0..d).map(|_| rng.random_range(-1.0..1.0)).collect();
            let mut chol = vec![0.0; d * d];
            for a in 0..d {
                for b in 0..a {
                    chol[a * d + b] = rng.random_range(-0.2..0.2);
                }
                chol[a * d + a] = rng.random_range(0.2..1.0);
            }
            let g = Params {
                dim: d,
                weights: &[1.0],
                means: &means,
                chol: &chol,
                log_norm: &[-1.5],
            };
            let mut want = Estep::default();
            want.run(g, &x, n);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            for dispatched in [false, true] {
                let mut got = Estep::default();
                densities_f64(&mut got, g, &x, n, dispatched).unwrap();
                assert_eq!(bits(&got.resp), bits(&want.logp), "d = {d}");
            }
            for lanes in [4, 8] {
                let mut got = Estep::default();
                if lanes == 4 {
                    run_f32_4(&mut got, g, &xt32, n, Pass::Densities)
                } else {
                    run_f32_8(&mut got, &g, &xt32, n, Pass::Densities)
                }
                .unwrap();
                let off = got
                    .resp
                    .iter()
                    .zip(&want.logp)
                    .map(|(a, b)| libm::fabs(a - b))
                    .fold(0.0, f64::max);
                assert!(off < 1e-4 && off > 0.0, "{lanes} lanes, d = {d}: {off:e}");
            }
        }
    }
}
