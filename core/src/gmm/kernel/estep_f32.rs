//! The E-step with its log-densities in `f32` lanes: a measurement, on no default path.
//!
//! [`run`] with [`Src::F32`] is [`Estep::run`] with the forward substitution
//! `z = L⁻¹(x − μ)` and `‖z‖²` computed in `f32`, on data converted to `f32`
//! once; `ℓ_ik = ln π_k + log N_k − ½‖z‖²` and all that follows (the
//! log-sum-exp, the responsibilities, the mean of `log p(x_i)`) stay in
//! `f64`, through the default E-step's own pass (`estep.rs::normalise_block`).
//! The substitution is the loop over points of `points.rs`, which LLVM
//! vectorises across points: four `f32` lanes in the baseline build (SSE;
//! `simd128` in wasm), eight in the AVX2 one. [`Src::F64Points`] is the same
//! loop in `f64` for every `d` (the same bits as the default kernel; the
//! default E-step runs it for the dimensions where it measured faster),
//! [`Src::F64Lanes`] the two-lane kernel for every `d` (the default before
//! that), [`Src::F64`] the default kernel itself. Only
//! `core/benches/estep_f32.rs` (through `gmm::measure`) calls them; the
//! results and the verdicts are in docs/benchmarks.md ("The E-step's
//! log-densities as a loop over points", "f32 lanes for the E-step's
//! log-densities").

use super::estep::{
    BLOCK, Estep, Params, log_density_fixed, log_density_lanes, log_density_points_any,
    normalise_block,
};
use super::points::Real;
use crate::gmm::linalg::Factor;

/// What a run computes: the whole E-step, or only the log-densities
/// `ℓ_ik` (left in `Estep::resp`; to time the part that f32 changes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Pass {
    Estep,
    Densities,
}

/// The data (dimension-major, `d × n`) and the log-density kernel to run on them.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Src<'a> {
    /// The default E-step's kernel (`estep.rs::log_density_fixed`).
    F64(&'a [f64]),
    /// The two-lane kernel for every `d` (`estep.rs::log_density_lanes`).
    F64Lanes(&'a [f64]),
    /// The loop over points, in `f64`, for every `d`.
    F64Points(&'a [f64]),
    /// The loop over points, in `f32`.
    F32(&'a [f32]),
}

/// The E-step (or its log-densities alone) with the kernel of `src`,
/// compiled for the baseline target or (`dispatched`) for AVX2 where the
/// machine has it, like [`Estep::run`]. The mean of `log p(x_i)` (0 for
/// [`Pass::Densities`]); `None` for `d > 10`.
pub(crate) fn run(
    es: &mut Estep,
    g: Params<'_>,
    n: usize,
    src: Src<'_>,
    pass: Pass,
    dispatched: bool,
) -> Option<f64> {
    if dispatched {
        run_dispatched(es, &g, n, &src, pass)
    } else {
        run_baseline(es, g, n, src, pass)
    }
}

#[inline(never)]
fn run_baseline(es: &mut Estep, g: Params<'_>, n: usize, src: Src<'_>, pass: Pass) -> Option<f64> {
    run_body(es, g, n, src, pass, normalise_baseline)
}

#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
fn run_dispatched(es: &mut Estep, g: &Params, n: usize, src: &Src, pass: Pass) -> Option<f64> {
    run_body(es, *g, n, *src, pass, normalise_dispatched)
}

#[inline(always)]
fn run_body(
    es: &mut Estep,
    g: Params<'_>,
    n: usize,
    src: Src<'_>,
    pass: Pass,
    normalise: fn(&mut Estep, usize, usize, usize, usize, &mut f64),
) -> Option<f64> {
    match src {
        Src::F64(xt) => blocks(es, g, n, pass, Fixed(xt), normalise),
        Src::F64Lanes(xt) => blocks(es, g, n, pass, Lanes(xt), normalise),
        Src::F64Points(xt) => blocks(es, g, n, pass, Points(xt), normalise),
        Src::F32(xt) => blocks(es, g, n, pass, Points(xt), normalise),
    }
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

/// The default E-step's kernel.
struct Fixed<'a>(&'a [f64]);

/// The two-lane kernel.
struct Lanes<'a>(&'a [f64]);

/// The loop over points, in `T`.
struct Points<'a, T>(&'a [T]);

impl Density for Fixed<'_> {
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

impl Density for Lanes<'_> {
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
        let done = log_density_lanes(d, self.0, n, i0, mean, l, base, out);
        debug_assert!(done, "d ≤ 10 checked by blocks");
    }
}

impl<T: Real> Density for Points<'_, T> {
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
        let done = log_density_points_any(d, self.0, n, i0, mean, l, base, out);
        debug_assert!(done, "d ≤ 10 checked by blocks");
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
/// on its own: inlined into the big functions here it lost the inlining of
/// its two-lane exponential (`[f64; 2]::map`), and half its speed.
#[inline(never)]
fn normalise_baseline(es: &mut Estep, k: usize, n: usize, i0: usize, b: usize, total: &mut f64) {
    normalise_block(es, k, n, i0, b, total);
}

/// The same, AVX2 where the machine has it, as in [`Estep::run`].
#[cfg_attr(feature = "std", multiversion::multiversion(targets("x86_64+avx2")))]
fn normalise_dispatched(es: &mut Estep, k: usize, n: usize, i0: usize, b: usize, total: &mut f64) {
    normalise_block(es, k, n, i0, b, total);
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec;
    use alloc::vec::Vec;
    use rand::RngExt;

    fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| libm::fabs(x - y))
            .fold(0.0, f64::max)
    }

    /// The f32 E-step (baseline and dispatched) agrees with the f64 one
    /// within the f32 tolerance: `log p(x_i)` and `r_ik` within `1e-4` (f32's
    /// `ε = 6·10⁻⁸` times `‖z‖²`, at most a few hundred for these points and
    /// components), for every dimension it covers, numbers of points that
    /// span blocks or not and are odd, data on the interest model's scale
    /// (`[−1, 1]`); a wrong index or a lost term would be off by far more.
    /// The same loop in f64 and the two-lane kernel, for every `d`, give the
    /// default E-step's bits.
    #[test]
    fn f32_e_step_agrees_with_the_f64_one() {
        let mut rng = crate::prng(11);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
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
                for dispatched in [false, true] {
                    let what = alloc::format!("dispatched {dispatched}, d = {d}, n = {n}, k = {k}");
                    let mut got = Estep::default();
                    let lb32 = run(&mut got, g, n, Src::F32(&xt32), Pass::Estep, dispatched);
                    let dlp = max_abs_diff(&want.logp, &got.logp);
                    let dr = max_abs_diff(&want.resp, &got.resp);
                    assert!(dlp < 1e-4, "log p off by {dlp:e}, {what}");
                    assert!(dr < 1e-4, "r off by {dr:e}, {what}");
                    assert!(libm::fabs(lb - lb32.unwrap()) < 1e-4, "lower bound, {what}");
                    // … and not the same bits: the f32 pass is what ran.
                    assert!(dlp > 0.0 || n == 1, "{what}");
                    for src in [Src::F64Points(&x), Src::F64Lanes(&x)] {
                        let lb64 = run(&mut got, g, n, src, Pass::Estep, dispatched);
                        assert_eq!(lb64.map(f64::to_bits), Some(lb.to_bits()), "{what} {src:?}");
                        assert_eq!(bits(&got.logp), bits(&want.logp), "{what} {src:?}");
                        assert_eq!(bits(&got.resp), bits(&want.resp), "{what} {src:?}");
                    }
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
        for src in [Src::F64(&[0.0; 11]), Src::F32(&[0.0; 11])] {
            assert_eq!(
                run(&mut Estep::default(), g, 1, src, Pass::Estep, true),
                None
            );
        }
    }

    /// The log-densities alone are the default E-step's `ℓ_ik`, bit for bit
    /// in f64 (with one component the E-step's `log p(x_i)` is `ℓ_i` exactly:
    /// `ℓ + ln exp(0)`), dispatched or not; within the f32 tolerance in f32.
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
                for src in [Src::F64(&x), Src::F64Lanes(&x), Src::F64Points(&x)] {
                    run(&mut got, g, n, src, Pass::Densities, dispatched).unwrap();
                    assert_eq!(bits(&got.resp), bits(&want.logp), "d = {d}, {src:?}");
                }
                run(&mut got, g, n, Src::F32(&xt32), Pass::Densities, dispatched).unwrap();
                let off = max_abs_diff(&got.resp, &want.logp);
                assert!(off < 1e-4 && off > 0.0, "f32, d = {d}: {off:e}");
            }
        }
    }
}
