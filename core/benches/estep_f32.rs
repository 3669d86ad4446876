//! What `f32` lanes would give the E-step's log-densities (a measurement; no
//! default path uses them): the f64 E-step against the same E-step with the
//! forward substitution and `‖z‖²` in `f32` (4 lanes, baseline target; 8
//! lanes, AVX2 where the machine has it) and the log-sum-exp in `f64`, at the
//! interest model's sizes — N = 4800 points, K = 12 components, d = 4
//! (SAGG-RIAC: τ, x₁, x₂, c) and d = 9 (ACTUATOR-RIAC on the arm: τ, 7
//! joints, c) — on a mixture fitted by `fit_em` to points drawn from a few
//! Gaussians on the interest model's scale; also `F64Lanes`, the two-lane
//! kernel (the default before its log-densities became the loop over points
//! at d = 2–9, and 10 natively; the same bits), so the change is measured
//! side by side.
//! Each timed whole and for its log-densities alone. Then the accuracy (max
//! |Δ log p|, max |Δ r|) and plain EM with each E-step. With `sweep`, only the
//! f64 log-densities alone, two-lane kernel against loop over points, for
//! every d = 1–10 (what chose the dimensions). Results: docs/benchmarks.md,
//! "The E-step's log-densities as a loop over points" and "f32 lanes for the
//! E-step's log-densities".
//!
//! ```text
//! cargo bench -p babble --features measure --bench estep_f32            # 3 alternating rounds
//! cargo bench -p babble --features measure --bench estep_f32 -- 2       # 2 rounds
//! cargo bench -p babble --features measure --bench estep_f32 -- 2 sweep # d = 1–10, 2 rounds
//! ```
//! Also runs in wasm (`wasm32-wasip1`, `simd128`) under Node (`wasi-run.mjs`): see docs/benchmarks.md.
use std::hint::black_box;
use std::time::Instant;

use babble::gmm::measure::{Kernel, Points, Scratch, estep, fit_em_with, log_densities};
use babble::gmm::{EmConfig, Gmm, Init, fit_em};
use rand::RngExt;

const N: usize = 4800;
const K: usize = 12;
/// E-steps per kernel per round.
const REPS: usize = 60;

/// `N` points from 6 Gaussians in `d` dimensions, means in `[−0.7, 0.7]`,
/// standard deviations 0.05–0.25, correlated; then a `K`-component fit.
fn fitted(d: usize, seed: u64) -> (Vec<f64>, Gmm, Gmm) {
    let mut rng = babble::prng(seed);
    let t = 6;
    let weights = vec![1.0 / t as f64; t];
    let means: Vec<f64> = (0..t * d).map(|_| rng.random_range(-0.7..0.7)).collect();
    let mut covs = vec![0.0; t * d * d];
    for c in 0..t {
        // Σ = A Aᵀ with A lower triangular: a valid, correlated covariance.
        let mut a = vec![0.0; d * d];
        for i in 0..d {
            for j in 0..i {
                a[i * d + j] = rng.random_range(-0.08..0.08);
            }
            a[i * d + i] = rng.random_range(0.05..0.25);
        }
        for i in 0..d {
            for j in 0..d {
                covs[c * d * d + i * d + j] = (0..d).map(|l| a[i * d + l] * a[j * d + l]).sum();
            }
        }
    }
    let truth = Gmm::new(d, &weights, &means, &covs).unwrap();
    let mut data = vec![0.0; N * d];
    for row in data.chunks_mut(d) {
        truth.sample(&mut rng, row);
    }
    let config = |max_iter| EmConfig {
        n_components: K,
        max_iter,
        ..EmConfig::default()
    };
    // The start of the EM comparison: k-means and one EM iteration.
    let (start, _) = fit_em(&data, d, &config(1), Init::KMeans, &mut rng).unwrap();
    let (fit, _) = fit_em(&data, d, &config(100), Init::Given(&start), &mut rng).unwrap();
    (data, start, fit)
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Seconds per call, `REPS` calls of the whole E-step (`full`) or of its
/// log-densities alone: (min, median).
fn time(full: bool, kernel: Kernel, g: &Gmm, x: &Points, s: &mut Scratch) -> (f64, f64) {
    let mut t: Vec<f64> = (0..REPS)
        .map(|_| {
            let t0 = Instant::now();
            if full {
                black_box(estep(kernel, black_box(g), x, s).unwrap());
            } else {
                log_densities(kernel, black_box(g), x, s).unwrap();
                black_box(s.resp()[0]);
            }
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[0], t[REPS / 2])
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rounds: usize = args
        .iter()
        .find(|a| !a.starts_with('-') && *a != "sweep")
        .map_or(3, |a| a.parse().expect("the number of rounds"));
    #[cfg(target_arch = "x86_64")]
    println!(
        "AVX2 on this machine: {}",
        std::is_x86_feature_detected!("avx2")
    );
    if args.iter().any(|a| a == "sweep") {
        sweep(rounds);
        return;
    }
    let kernels = [
        Kernel::F64LanesBaseline,
        Kernel::F64Baseline,
        Kernel::F64Lanes,
        Kernel::F64,
        Kernel::F32x4,
        Kernel::F32x8,
    ];
    for (d, seed) in [(4, 4), (9, 9)] {
        let (data, start, fit) = fitted(d, seed);
        let x = Points::new(&data, d).unwrap();

        // Accuracy against the f64 E-step on the fitted mixture.
        let mut want = Scratch::default();
        let lb = estep(Kernel::F64, &fit, &x, &mut want).unwrap();
        println!("\nd = {d}, N = {N}, K = {K}: mean log p(x) = {lb:.9} (f64)");
        for k in [Kernel::F32x4, Kernel::F32x8] {
            let mut got = Scratch::default();
            let lb32 = estep(k, &fit, &x, &mut got).unwrap();
            println!(
                "  {k:?}: max |Δ log p(x_i)| {:.2e}, max |Δ r_ik| {:.2e}, |Δ mean log p| {:.2e}",
                max_abs_diff(want.logp(), got.logp()),
                max_abs_diff(want.resp(), got.resp()),
                (lb - lb32).abs()
            );
        }

        // Plain EM from the same start with each E-step: the interest model's
        // tolerance (1e-3), then to a fixed point (1e-10).
        for (tol, max_iter) in [(1e-3, 100), (1e-10, 5000)] {
            let config = EmConfig {
                n_components: K,
                tol,
                max_iter,
                ..EmConfig::default()
            };
            let (g64, r64) = fit_em_with(Kernel::F64, &x, &config, &start).unwrap();
            let (g32, r32) = fit_em_with(Kernel::F32x8, &x, &config, &start).unwrap();
            // The final mixtures' log-likelihoods, both by the f64 E-step.
            let mut s = Scratch::default();
            let ll64 = estep(Kernel::F64, &g64, &x, &mut s).unwrap();
            let ll32 = estep(Kernel::F64, &g32, &x, &mut s).unwrap();
            let (b64, b32) = (
                *r64.lower_bounds.last().unwrap(),
                *r32.lower_bounds.last().unwrap(),
            );
            println!(
                "  EM tol {tol:e}: f64 {} iterations (converged {}), f32x8 {} ({}); \
                 final log-likelihood (f64 E-step) {ll64:.9} vs {ll32:.9}, relative {:.1e}; \
                 last lower bounds relative {:.1e}; max |Δ mean| {:.1e}",
                r64.n_iter,
                r64.converged,
                r32.n_iter,
                r32.converged,
                ((ll64 - ll32) / ll64).abs(),
                ((b64 - b32) / b64).abs(),
                max_abs_diff(g64.means(), g32.means()),
            );
        }

        // Speed, the kernels and the two passes alternating within each round.
        let mut s = Scratch::default();
        for round in 1..=rounds {
            for full in [true, false] {
                let t: Vec<(f64, f64)> = kernels
                    .iter()
                    .map(|&k| time(full, k, &fit, &x, &mut s))
                    .collect();
                let per = |sec: f64| sec * 1e9 / (N * K) as f64;
                let line: Vec<String> = kernels
                    .iter()
                    .zip(&t)
                    .map(|(k, (mn, med))| format!("{k:?} {:.2}/{:.2}", per(*mn), per(*med)))
                    .collect();
                println!(
                    "  round {round}, {}: ns per point per component (min/median of {REPS}): {}; \
                     two lanes / default (min): baseline {:.2}×, dispatched {:.2}×; \
                     default / f32 (min): baseline {:.2}×, dispatched {:.2}×",
                    if full {
                        "E-step"
                    } else {
                        "log-densities alone"
                    },
                    line.join(", "),
                    t[0].0 / t[1].0,
                    t[2].0 / t[3].0,
                    t[1].0 / t[4].0,
                    t[3].0 / t[5].0,
                );
            }
        }
    }
}

/// The f64 log-densities alone for d = 1–10, the two-lane kernel against
/// the loop over points, baseline and dispatched, alternating in each round.
fn sweep(rounds: usize) {
    let kernels = [
        Kernel::F64LanesBaseline,
        Kernel::F64PointsBaseline,
        Kernel::F64Lanes,
        Kernel::F64Points,
    ];
    let per = |sec: f64| sec * 1e9 / (N * K) as f64;
    for d in 1..=10 {
        let (data, _, fit) = fitted(d, 100 + d as u64);
        let x = Points::new(&data, d).unwrap();
        let mut s = Scratch::default();
        for round in 1..=rounds {
            let t: Vec<f64> = kernels
                .iter()
                .map(|&k| time(false, k, &fit, &x, &mut s).0)
                .collect();
            println!(
                "d = {d:2}, round {round}: log-densities alone, ns per point per component (min of {REPS}): \
                 baseline two lanes {:.2}, points {:.2} ({:.2}×); dispatched two lanes {:.2}, points {:.2} ({:.2}×)",
                per(t[0]),
                per(t[1]),
                t[0] / t[1],
                per(t[2]),
                per(t[3]),
                t[2] / t[3],
            );
        }
    }
}
