//! Gaussian-mixture benchmark: `cargo bench -p babble --bench gmm`,
//! then `python3 tests/oracles/bench_sklearn.py` for scikit-learn's side and
//! the ratio. Data and initial parameters: `tests/fixtures/gmm_bench.json`
//! (written by `bench_sklearn.py --write`).

use babble::gmm::{EmConfig, Gmm, Init, OnlineEm, OnlineEmConfig, fit_em};
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use serde_json::Value;
use std::hint::black_box;

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn gmm(v: &Value, dim: usize) -> Gmm {
    Gmm::new(
        dim,
        &floats(&v["weights"]),
        &floats(&v["means"]),
        &floats(&v["covariances"]),
    )
    .unwrap()
}

fn fixture() -> Value {
    serde_json::from_str(include_str!("../../tests/fixtures/gmm_bench.json")).unwrap()
}

fn benches(c: &mut Criterion) {
    let f = fixture();
    let mut g = c.benchmark_group("gmm");

    // Batch EM, the interest model's size: K = 12, 4800 points, 4-D.
    let data = floats(&f["em"]["data"]);
    let init = gmm(&f["em"]["init"], 4);
    let config = EmConfig {
        n_components: 12,
        ..EmConfig::default()
    };
    let (fit, report) =
        fit_em(&data, 4, &config, Init::Given(&init), &mut babble::prng(0)).unwrap();
    println!(
        "batch EM K=12 n=4800 d=4: n_iter {}, converged {}, lower bound {:.12}",
        report.n_iter,
        report.converged,
        report.lower_bounds.last().unwrap()
    );
    g.sample_size(20);
    g.bench_function("em_k12_n4800_d4", |b| {
        b.iter(|| {
            fit_em(
                black_box(&data),
                4,
                &config,
                Init::Given(&init),
                &mut babble::prng(0),
            )
            .unwrap()
        })
    });

    // One online update, the sensorimotor model's size: K = 28, lot of 400, 9-D.
    let lot = floats(&f["online"]["lot"]);
    let alpha = f["online"]["alpha"].as_f64().unwrap();
    let sm = gmm(&f["online"]["init"], 9);
    let online = OnlineEm::new(sm.clone(), OnlineEmConfig::default()).unwrap();
    g.sample_size(50);
    g.bench_function("online_update_k28_n400_d9", |b| {
        b.iter_batched_ref(
            || (online.clone(), babble::prng(1)),
            |(on, rng)| on.update(black_box(&lot), alpha, rng).unwrap(),
            BatchSize::SmallInput,
        )
    });

    // One conditional sample from a precomputed conditioner: 2 given, 7 inferred.
    let cg = gmm(&f["condition"]["gmm"], 9);
    let given: Vec<usize> = f["condition"]["given"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    let x = floats(&f["condition"]["x"]);
    let mut cond = cg.conditioner(&given).unwrap();
    let mut rng = babble::prng(2);
    let mut y = [0.0; 7];
    g.sample_size(100);
    g.bench_function("conditional_sample_k28_2to7", |b| {
        b.iter(|| {
            cond.sample(black_box(&x), &mut rng, &mut y);
            black_box(y[0])
        })
    });
    g.bench_function("conditioner_build_k28_2to7", |b| {
        b.iter(|| cg.conditioner(black_box(&given)).unwrap())
    });
    // GMR predictions E[y | x]: one point, and 10⁴ points in one batched call
    // (the same bits; python/benchmarks/bench.py times the same shapes from Python).
    g.bench_function("predict_k28_2to7", |b| {
        b.iter(|| {
            cond.predict(black_box(&x), &mut y);
            black_box(y[0])
        })
    });
    let xs: Vec<f64> = (0..2 * 10_000)
        .map(|i| 1.5 * (i as f64 * 0.618).sin())
        .collect();
    let mut ys = vec![0.0; 7 * 10_000];
    g.sample_size(50);
    g.bench_function("predict_batch_10k_k28_2to7", |b| {
        b.iter(|| {
            cond.predict_batch(black_box(&xs), &mut ys);
            black_box(ys[0])
        })
    });
    g.finish();

    // Kernel: the E-step's quadratic forms ‖L⁻¹(x − μ)‖² for all points and
    // components, through our hand-written forward substitution
    // (`score_samples`) versus nalgebra's `solve_lower_triangular_mut` on the
    // d × n block of centred points.
    let mut k = c.benchmark_group("kernel");
    k.bench_function("score_samples_hand_k12_n4800_d4", |b| {
        b.iter(|| fit.score_samples(black_box(&data)).unwrap())
    });
    k.bench_function("score_samples_nalgebra_k12_n4800_d4", |b| {
        b.iter(|| nalgebra_score(&fit, black_box(&data)))
    });
    k.finish();
}

/// The same log-densities computed with nalgebra's triangular solve.
fn nalgebra_score(g: &Gmm, data: &[f64]) -> Vec<f64> {
    use nalgebra::DMatrix;
    let d = g.dim();
    let n = data.len() / d;
    let kk = g.n_components();
    let mut ll = vec![0.0; kk * n];
    for c in 0..kk {
        let l = DMatrix::from_row_slice(d, d, g.cholesky(c));
        let mut z = DMatrix::from_column_slice(d, n, data);
        for (j, m) in g.mean(c).iter().enumerate() {
            z.row_mut(j).add_scalar_mut(-m);
        }
        l.solve_lower_triangular_mut(&mut z);
        let logdet: f64 = (0..d).map(|i| l[(i, i)].ln()).sum();
        let base =
            g.weights()[c].ln() - 0.5 * d as f64 * (2.0 * std::f64::consts::PI).ln() - logdet;
        for i in 0..n {
            ll[c * n + i] = base - 0.5 * z.column(i).norm_squared();
        }
    }
    (0..n)
        .map(|i| {
            let m = (0..kk)
                .map(|c| ll[c * n + i])
                .fold(f64::NEG_INFINITY, f64::max);
            m + (0..kk).map(|c| (ll[c * n + i] - m).exp()).sum::<f64>().ln()
        })
        .collect()
}

/// The calling thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`): on a machine
/// shared with other jobs, wall time also counts the time spent waiting for
/// a core, CPU time does not. `bench_sklearn.py` measures scikit-learn the
/// same way (`time.thread_time`, one BLAS thread).
struct ThreadCpu(WallTime);

fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

impl Measurement for ThreadCpu {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        thread_cpu_ns()
    }
    fn end(&self, i: u64) -> u64 {
        thread_cpu_ns() - i
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        self.0.formatter()
    }
}

/// Batch EM, the online update and the conditional sample again, timed in
/// thread CPU time.
fn cpu_benches(c: &mut Criterion<ThreadCpu>) {
    let f = fixture();
    let data = floats(&f["em"]["data"]);
    let init = gmm(&f["em"]["init"], 4);
    let config = EmConfig {
        n_components: 12,
        ..EmConfig::default()
    };
    let mut g = c.benchmark_group("gmm_cpu");
    g.sample_size(20);
    g.bench_function("em_k12_n4800_d4", |b| {
        b.iter(|| {
            fit_em(
                black_box(&data),
                4,
                &config,
                Init::Given(&init),
                &mut babble::prng(0),
            )
            .unwrap()
        })
    });
    let lot = floats(&f["online"]["lot"]);
    let alpha = f["online"]["alpha"].as_f64().unwrap();
    let online = OnlineEm::new(gmm(&f["online"]["init"], 9), OnlineEmConfig::default()).unwrap();
    g.sample_size(30);
    g.bench_function("online_update_k28_n400_d9", |b| {
        b.iter_batched_ref(
            || (online.clone(), babble::prng(1)),
            |(on, rng)| on.update(black_box(&lot), alpha, rng).unwrap(),
            BatchSize::SmallInput,
        )
    });
    let cg = gmm(&f["condition"]["gmm"], 9);
    let given: Vec<usize> = f["condition"]["given"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    let x = floats(&f["condition"]["x"]);
    let mut cond = cg.conditioner(&given).unwrap();
    let mut rng = babble::prng(2);
    let mut y = [0.0; 7];
    g.sample_size(50);
    g.bench_function("conditional_sample_k28_2to7", |b| {
        b.iter(|| {
            cond.sample(black_box(&x), &mut rng, &mut y);
            black_box(y[0])
        })
    });
    g.finish();
}

criterion_group!(gmm_benches, benches);
criterion_group! {
    name = gmm_cpu_benches;
    config = Criterion::default().with_measurement(ThreadCpu(WallTime));
    targets = cpu_benches
}
criterion_main!(gmm_benches, gmm_cpu_benches);
