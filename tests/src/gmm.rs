//! `babble::gmm` against scikit-learn and gmr, exact identities, properties and degenerate cases.
//!
//! The fixtures are scikit-learn 1.9.1's and gmr 2.0.3's results, written by
//! `tests/oracles/gen.py` and committed; agreement is required to 1e-12
//! relative (measured ≤ 1e-13). The formulas, the hand values and the ported
//! tests of the reference libraries' suites are listed in `docs/gmm-reference.md`.

use babble::gmm::{Conditioner, EmAccel, EmConfig, Gmm, Init, OnlineEm, OnlineEmConfig, fit_em};
use babble::{Error, prng};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use serde::Deserialize;

// ---------------------------------------------------------------- fixtures

#[derive(Deserialize)]
struct Params {
    weights: Vec<f64>,
    means: Vec<f64>,
    covariances: Vec<f64>,
}

#[derive(Deserialize)]
struct Run {
    max_iter: usize,
    tol: f64,
    n_iter: usize,
    converged: bool,
    lower_bound: f64,
    lower_bounds: Vec<f64>,
    weights: Vec<f64>,
    means: Vec<f64>,
    covariances: Vec<f64>,
}

#[derive(Deserialize)]
struct EmFixture {
    dim: usize,
    data: Vec<f64>,
    init: Params,
    reg_covar: f64,
    runs: Vec<Run>,
    score_samples: Vec<f64>,
    kmeans_lower_bound: f64,
}

#[derive(Deserialize)]
struct CondCase {
    x: Vec<f64>,
    weights: Vec<f64>,
    means: Vec<f64>,
    covariances: Vec<f64>,
    predict: Vec<f64>,
    total_covariance: Vec<f64>,
}

#[derive(Deserialize)]
struct CondMixture {
    name: String,
    dim: usize,
    weights: Vec<f64>,
    means: Vec<f64>,
    covariances: Vec<f64>,
    given: Vec<usize>,
    cases: Vec<CondCase>,
    density_points: Vec<f64>,
    density: Vec<f64>,
}

#[derive(Deserialize)]
struct CondFixture {
    mixtures: Vec<CondMixture>,
}

fn em_fixture(name: &str) -> EmFixture {
    let text = match name {
        "2d" => include_str!("../fixtures/gmm_em_2d.json"),
        "4d" => include_str!("../fixtures/gmm_em_4d.json"),
        _ => unreachable!(),
    };
    serde_json::from_str(text).expect("fixture parses")
}

fn cond_fixture() -> CondFixture {
    serde_json::from_str(include_str!("../fixtures/gmm_condition.json")).expect("fixture parses")
}

#[track_caller]
fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths differ");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let err = (g - w).abs() / w.abs().max(1.0);
        assert!(
            err <= tol,
            "{what}[{i}]: got {g}, want {w} (error {err:e} > {tol:e})"
        );
    }
}

fn all_covariances(g: &Gmm) -> Vec<f64> {
    (0..g.n_components())
        .flat_map(|k| g.covariance(k))
        .collect()
}

fn params_gmm(dim: usize, p: &Params) -> Gmm {
    Gmm::new(dim, &p.weights, &p.means, &p.covariances).unwrap()
}

fn check_gmm(what: &str, g: &Gmm, weights: &[f64], means: &[f64], covs: &[f64], tol: f64) {
    close(&format!("{what} weights"), g.weights(), weights, tol);
    close(&format!("{what} means"), g.means(), means, tol);
    close(
        &format!("{what} covariances"),
        &all_covariances(g),
        covs,
        tol,
    );
}

// ------------------------------------------------------- batch EM oracle

fn em_against_sklearn(name: &str) {
    let f = em_fixture(name);
    let init = params_gmm(f.dim, &f.init);
    let k = init.n_components();
    for run in &f.runs {
        // scikit-learn's tol = 0 ("never stop early") is tol = f64::MIN_POSITIVE here (tol must be > 0).
        let tol = if run.tol == 0.0 {
            f64::MIN_POSITIVE
        } else {
            run.tol
        };
        let config = EmConfig {
            n_components: k,
            tol,
            max_iter: run.max_iter,
            reg_covar: f.reg_covar,
            n_init: 1,
            accel: EmAccel::None,
        };
        let (g, report) =
            fit_em(&f.data, f.dim, &config, Init::Given(&init), &mut prng(0)).unwrap();
        let what = format!("{name} max_iter={} tol={}", run.max_iter, run.tol);
        assert_eq!(report.n_iter, run.n_iter, "{what}: n_iter");
        assert_eq!(report.converged, run.converged, "{what}: converged");
        close(
            &format!("{what} lower bounds"),
            &report.lower_bounds,
            &run.lower_bounds,
            1e-12,
        );
        close(
            &format!("{what} lower bound"),
            &[*report.lower_bounds.last().unwrap()],
            &[run.lower_bound],
            1e-12,
        );
        check_gmm(&what, &g, &run.weights, &run.means, &run.covariances, 1e-12);
        if run.converged {
            let ss = g.score_samples(&f.data).unwrap();
            close(
                &format!("{what} score_samples"),
                &ss,
                &f.score_samples,
                1e-12,
            );
        }
    }
}

#[test]
fn kmeans_init_reaches_sklearns_optimum() {
    // The random streams differ, so only the basin can be compared: the final
    // lower bound of scikit-learn's default (k-means) fit, to EM's tolerance.
    for (name, k) in [("2d", 2), ("4d", 3)] {
        let f = em_fixture(name);
        let config = EmConfig {
            n_components: k,
            ..EmConfig::default()
        };
        for seed in 0..3 {
            let (_, r) = fit_em(&f.data, f.dim, &config, Init::KMeans, &mut prng(seed)).unwrap();
            let lb = *r.lower_bounds.last().unwrap();
            assert!(
                (lb - f.kmeans_lower_bound).abs() < 5e-3,
                "{name} seed {seed}: {lb} vs {}",
                f.kmeans_lower_bound
            );
        }
    }
}

#[test]
fn gmr_piecewise_linear_regression() {
    // gmr's test: y = 3x + 1 on [0, 1), −3x + 7 on [1, 2], 2 components, MSE < 0.01.
    let n = 200;
    let mut data = Vec::with_capacity(2 * n);
    for i in 0..n {
        let x = 2.0 * i as f64 / (n - 1) as f64;
        data.extend_from_slice(&[
            x,
            if x < 1.0 {
                3.0 * x + 1.0
            } else {
                -3.0 * x + 7.0
            },
        ]);
    }
    let config = EmConfig {
        n_components: 2,
        n_init: 3,
        ..EmConfig::default()
    };
    let (g, _) = fit_em(&data, 2, &config, Init::KMeans, &mut prng(0)).unwrap();
    let mut c = g.conditioner(&[0]).unwrap();
    let mut y = [0.0];
    let mut mse = 0.0;
    for row in data.chunks(2) {
        c.predict(&row[..1], &mut y);
        mse += (y[0] - row[1]).powi(2) / n as f64;
    }
    assert!(mse < 0.01, "MSE {mse}");
}

#[test]
fn em_matches_sklearn_on_the_reference_data_set() {
    em_against_sklearn("2d");
}

#[test]
fn em_matches_sklearn_in_4d() {
    em_against_sklearn("4d");
}

#[test]
fn reference_hand_values() {
    let f = em_fixture("2d");
    let init = params_gmm(2, &f.init);
    let one = EmConfig {
        n_components: 2,
        tol: 1e-3,
        max_iter: 1,
        ..EmConfig::default()
    };
    let (g, r) = fit_em(&f.data, 2, &one, Init::Given(&init), &mut prng(0)).unwrap();
    close("lb", &r.lower_bounds, &[-5.080_886_500_672_159], 1e-13);
    close(
        "w",
        g.weights(),
        &[0.447_455_713_263, 0.552_544_286_737],
        1e-11,
    );
    close(
        "m",
        g.means(),
        &[
            -0.133_933_166_052,
            1.074_850_680_208,
            2.186_462_191_147,
            -1.029_902_855_424,
        ],
        1e-11,
    );
    let conv = EmConfig {
        n_components: 2,
        ..EmConfig::default()
    };
    let (g, r) = fit_em(&f.data, 2, &conv, Init::Given(&init), &mut prng(0)).unwrap();
    assert_eq!(r.n_iter, 6);
    assert!(r.converged);
    close(
        "lb",
        &[*r.lower_bounds.last().unwrap()],
        &[-3.508_371_300_974_330_7],
        1e-13,
    );
    close(
        "w",
        g.weights(),
        &[0.484_547_148_399, 0.515_452_851_601],
        1e-11,
    );
    close(
        "m",
        g.means(),
        &[
            0.029_936_570_284,
            0.884_642_633_306,
            2.199_390_978_734,
            -1.002_555_179_604,
        ],
        1e-11,
    );
    let ss = g.score_samples(&f.data[..6]).unwrap();
    close(
        "ss",
        &ss,
        &[-4.455_948_468_507, -5.974_776_938_08, -5.045_150_725_499],
        1e-11,
    );
}

// ------------------------------------------------------ conditioning oracle

#[test]
fn conditioning_matches_gmr() {
    for m in cond_fixture().mixtures {
        let g = Gmm::new(m.dim, &m.weights, &m.means, &m.covariances).unwrap();
        let mut cond: Conditioner = g.conditioner(&m.given).unwrap();
        let dy = m.dim - m.given.len();
        let inferred: Vec<usize> = (0..m.dim).filter(|i| !m.given.contains(i)).collect();
        assert_eq!(cond.inferred(), &inferred[..]);
        assert_eq!(cond.given(), &m.given[..]);
        // all the cases at once through the batched prediction
        let xs: Vec<f64> = m.cases.iter().flat_map(|c| c.x.iter().copied()).collect();
        let mut batch = vec![0.0; m.cases.len() * dy];
        cond.predict_batch(&xs, &mut batch);
        for (c, y) in m.cases.iter().zip(batch.chunks_exact(dy)) {
            close(
                &format!("{} at x = {:?} predict_batch", m.name, c.x),
                y,
                &c.predict,
                1e-12,
            );
        }
        for c in &m.cases {
            let what = format!("{} at x = {:?}", m.name, c.x);
            let cg = g.condition(&m.given, &c.x).unwrap();
            check_gmm(&what, &cg, &c.weights, &c.means, &c.covariances, 1e-12);
            close(
                &format!("{what} conditioner weights"),
                cond.weights(&c.x),
                &c.weights,
                1e-12,
            );
            let mut y = vec![0.0; dy];
            cond.predict(&c.x, &mut y);
            close(&format!("{what} predict"), &y, &c.predict, 1e-12);
            close(
                &format!("{what} mixture_mean"),
                &cg.mixture_mean(),
                &c.predict,
                1e-12,
            );
            let mut cov = vec![0.0; dy * dy];
            cond.covariance(&c.x, &mut cov);
            close(
                &format!("{what} total covariance"),
                &cov,
                &c.total_covariance,
                1e-12,
            );
            close(
                &format!("{what} mixture_covariance"),
                &cg.mixture_covariance(),
                &c.total_covariance,
                1e-12,
            );
        }
        let n = m.density.len();
        let dens: Vec<f64> = (0..n)
            .map(|i| g.density(&m.density_points[i * m.dim..(i + 1) * m.dim]))
            .collect();
        close(&format!("{} density", m.name), &dens, &m.density, 1e-12);
    }
}

// ------------------------------------------------------- exact identities

#[test]
fn online_alpha_one_is_one_batch_iteration() {
    for name in ["2d", "4d"] {
        let f = em_fixture(name);
        let init = params_gmm(f.dim, &f.init);
        let k = init.n_components();
        let config = OnlineEmConfig {
            passes: 1,
            reg_covar: f.reg_covar,
            ..OnlineEmConfig::default()
        };
        let mut on = OnlineEm::new(init.clone(), config).unwrap();
        on.update(&f.data, 1.0, &mut prng(0)).unwrap();
        assert_eq!(on.reseeded(), 0);
        // against our batch EM: rounding level
        let one = EmConfig {
            n_components: k,
            max_iter: 1,
            reg_covar: f.reg_covar,
            ..EmConfig::default()
        };
        let (b, _) = fit_em(&f.data, f.dim, &one, Init::Given(&init), &mut prng(0)).unwrap();
        check_gmm(
            name,
            on.gmm(),
            b.weights(),
            b.means(),
            &all_covariances(&b),
            1e-14,
        );
        // and against scikit-learn's one iteration
        let r = &f.runs[0];
        assert_eq!(r.max_iter, 1);
        check_gmm(name, on.gmm(), &r.weights, &r.means, &r.covariances, 1e-12);
        close(
            "lot log-likelihood",
            &[on.last_log_likelihood()],
            &[r.lower_bound],
            1e-12,
        );
    }
}

fn block_diagonal() -> Gmm {
    // dims {0, 2} and {1, 3} independent
    let s = [
        2.0, 0.0, 0.6, 0.0, 0.0, 1.5, 0.0, -0.4, 0.6, 0.0, 1.0, 0.0, 0.0, -0.4, 0.0, 0.8,
    ];
    Gmm::new(4, &[1.0], &[1.0, -2.0, 0.5, 3.0], &s).unwrap()
}

#[test]
fn conditioning_a_block_diagonal_gaussian_gives_the_marginal() {
    let g = block_diagonal();
    let marg = g.marginal(&[1, 3]).unwrap();
    for x in [[0.0, 0.0], [5.0, -3.0], [1.0, 0.5]] {
        let c = g.condition(&[0, 2], &x).unwrap();
        check_gmm(
            "block",
            &c,
            marg.weights(),
            marg.means(),
            &all_covariances(&marg),
            1e-14,
        );
    }
}

fn mixture_4d() -> Gmm {
    let f = cond_fixture();
    let m = f.mixtures.iter().find(|m| m.dim == 5).unwrap();
    Gmm::new(m.dim, &m.weights, &m.means, &m.covariances).unwrap()
}

#[test]
fn joint_is_marginal_times_conditional() {
    let g = mixture_4d();
    let given = [3, 0];
    let inferred = [1, 2, 4];
    let marg = g.marginal(&given).unwrap();
    let mut rng = prng(11);
    let mut p = vec![0.0; 5];
    for _ in 0..20 {
        g.sample(&mut rng, &mut p);
        let x: Vec<f64> = given.iter().map(|&i| p[i]).collect();
        let y: Vec<f64> = inferred.iter().map(|&i| p[i]).collect();
        let c = g.condition(&given, &x).unwrap();
        let lhs = g.log_density(&p);
        let rhs = marg.log_density(&x) + c.log_density(&y);
        assert!(
            (lhs - rhs).abs() < 1e-11 * lhs.abs().max(1.0),
            "{lhs} vs {rhs}"
        );
    }
}

#[test]
fn log_density_matches_a_naive_computation() {
    let g = mixture_4d();
    let d = g.dim();
    let x = [0.3, -1.0, 2.0, 0.5, 0.0];
    // naive: Σ π_k (2π)^{-d/2} det(Σ)^{-1/2} exp(-½ (x-μ)ᵀ Σ⁻¹ (x-μ)) with Σ⁻¹ via Gauss-Jordan
    let mut p = 0.0;
    for k in 0..g.n_components() {
        let s = g.covariance(k);
        let (inv, det) = invert(d, &s);
        let z: Vec<f64> = (0..d).map(|i| x[i] - g.mean(k)[i]).collect();
        let q: f64 = (0..d)
            .map(|i| (0..d).map(|j| z[i] * inv[i * d + j] * z[j]).sum::<f64>())
            .sum();
        p += g.weights()[k] * (2.0 * std::f64::consts::PI).powf(-(d as f64) / 2.0) / det.sqrt()
            * (-0.5 * q).exp();
    }
    assert!((g.density(&x) / p - 1.0).abs() < 1e-12);
}

fn invert(d: usize, a: &[f64]) -> (Vec<f64>, f64) {
    let mut m = a.to_vec();
    let mut inv: Vec<f64> = (0..d * d)
        .map(|i| if i / d == i % d { 1.0 } else { 0.0 })
        .collect();
    let mut det = 1.0;
    for c in 0..d {
        let piv = (c..d)
            .max_by(|&i, &j| m[i * d + c].abs().total_cmp(&m[j * d + c].abs()))
            .unwrap();
        if piv != c {
            for j in 0..d {
                m.swap(piv * d + j, c * d + j);
                inv.swap(piv * d + j, c * d + j);
            }
            det = -det;
        }
        let v = m[c * d + c];
        det *= v;
        for j in 0..d {
            m[c * d + j] /= v;
            inv[c * d + j] /= v;
        }
        for i in 0..d {
            if i != c {
                let f = m[i * d + c];
                for j in 0..d {
                    m[i * d + j] -= f * m[c * d + j];
                    inv[i * d + j] -= f * inv[c * d + j];
                }
            }
        }
    }
    (inv, det)
}

// ------------------------------------------------------------- properties

fn spd(dim: usize, a: &[f64], ridge: f64) -> Vec<f64> {
    let mut s = vec![0.0; dim * dim];
    for i in 0..dim {
        for j in 0..dim {
            s[i * dim + j] = (0..dim)
                .map(|k| a[i * dim + k] * a[j * dim + k])
                .sum::<f64>()
                / dim as f64;
        }
        s[i * dim + i] += ridge;
    }
    s
}

fn random_gmm(dim: usize, k: usize, seed: u64) -> Gmm {
    use rand::RngExt;
    let mut rng = prng(seed);
    let weights: Vec<f64> = (0..k).map(|_| 0.2 + rng.random::<f64>()).collect();
    let means: Vec<f64> = (0..k * dim)
        .map(|_| 4.0 * (rng.random::<f64>() - 0.5))
        .collect();
    let mut covs = Vec::new();
    for _ in 0..k {
        let a: Vec<f64> = (0..dim * dim)
            .map(|_| 2.0 * rng.random::<f64>() - 1.0)
            .collect();
        covs.extend(spd(dim, &a, 0.1));
    }
    Gmm::new(dim, &weights, &means, &covs).unwrap()
}

fn draw(g: &Gmm, n: usize, seed: u64) -> Vec<f64> {
    let mut rng = prng(seed);
    let mut out = vec![0.0; n * g.dim()];
    for row in out.chunks_mut(g.dim()) {
        g.sample(&mut rng, row);
    }
    out
}

proptest! {
    // A fixed seed: the same cases on every run (CI is deterministic).
    #![proptest_config(ProptestConfig { cases: 16, rng_seed: RngSeed::Fixed(2013), ..ProptestConfig::default() })]

    #[test]
    fn cholesky_reproduces_the_covariance(dim in 1usize..8, a in prop::collection::vec(-2.0f64..2.0, 64), ridge in 1e-3f64..1.0) {
        let s = spd(dim, &a[..dim * dim], ridge);
        let g = Gmm::new(dim, &[1.0], &vec![0.0; dim], &s).unwrap();
        let l = g.cholesky(0);
        for i in 0..dim {
            for j in i + 1..dim {
                prop_assert_eq!(l[i * dim + j], 0.0);
            }
        }
        let back = g.covariance(0);
        let scale = s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (x, y) in back.iter().zip(&s) {
            prop_assert!((x - y).abs() <= 1e-13 * scale);
        }
    }

    #[test]
    fn conditional_weights_sum_to_one(seed in 0u64..1000, split in 0usize..4, x in prop::collection::vec(-5.0f64..5.0, 3)) {
        let g = random_gmm(5, 4, seed);
        let given: &[usize] = [&[0usize][..], &[4, 1], &[2, 0, 3], &[1, 3]][split];
        let mut c = g.conditioner(given).unwrap();
        let w = c.weights(&x[..given.len()]);
        prop_assert!(w.iter().all(|v| v.is_finite() && *v >= 0.0));
        prop_assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn em_lower_bound_never_decreases_without_regularisation(seed in 0u64..1000) {
        let truth = random_gmm(2, 3, seed);
        let data = draw(&truth, 300, seed + 1);
        let config = EmConfig { n_components: 3, reg_covar: 0.0, tol: 1e-9, max_iter: 60, n_init: 1, accel: EmAccel::None };
        let (_, r) = fit_em(&data, 2, &config, Init::KMeans, &mut prng(seed)).unwrap();
        for w in r.lower_bounds.windows(2) {
            prop_assert!(w[1] >= w[0] - 1e-12 * w[0].abs(), "lower bound decreased: {:?}", r.lower_bounds);
        }
    }
}

#[test]
fn two_d_density_integrates_to_one() {
    for seed in [1, 2, 3] {
        let g = random_gmm(2, 3, seed);
        let (lo, hi, n) = (-12.0, 12.0, 600);
        let h = (hi - lo) / n as f64;
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                let x = [lo + (i as f64 + 0.5) * h, lo + (j as f64 + 0.5) * h];
                s += g.density(&x) * h * h;
            }
        }
        assert!((s - 1.0).abs() < 1e-4, "integral {s}");
    }
}

#[test]
fn sample_moments_of_20k_draws() {
    let g = random_gmm(3, 3, 42);
    let n = 20_000;
    let data = draw(&g, n, 43);
    let d = 3;
    let mut m = [0.0; 3];
    for row in data.chunks(d) {
        for i in 0..d {
            m[i] += row[i] / n as f64;
        }
    }
    let mut c = [0.0; 9];
    for row in data.chunks(d) {
        for i in 0..d {
            for j in 0..d {
                c[i * d + j] += (row[i] - m[i]) * (row[j] - m[j]) / n as f64;
            }
        }
    }
    let (tm, tc) = (g.mixture_mean(), g.mixture_covariance());
    for i in 0..d {
        assert!(
            (m[i] - tm[i]).abs() < 0.05,
            "mean {i}: {} vs {}",
            m[i],
            tm[i]
        );
    }
    for i in 0..d * d {
        assert!((c[i] - tc[i]).abs() < 0.1, "cov {i}: {} vs {}", c[i], tc[i]);
    }
    // conditional sampling: moments of p(y | x) from the conditioner
    let mut cond = g.conditioner(&[1]).unwrap();
    let cg = g.condition(&[1], &[0.3]).unwrap();
    let mut rng = prng(44);
    let mut y = [0.0; 2];
    let mut my = [0.0; 2];
    for _ in 0..n {
        cond.sample(&[0.3], &mut rng, &mut y);
        my[0] += y[0] / n as f64;
        my[1] += y[1] / n as f64;
    }
    let want = cg.mixture_mean();
    assert!(
        (my[0] - want[0]).abs() < 0.05 && (my[1] - want[1]).abs() < 0.05,
        "{my:?} vs {want:?}"
    );
}

// ------------------------------------------------------- recovery, online

/// Matches each true component to the closest fitted mean.
fn check_recovery(truth: &Gmm, fit: &Gmm, rtol: f64) {
    let d = truth.dim();
    for k in 0..truth.n_components() {
        let dist = |j: usize| -> f64 {
            (0..d)
                .map(|i| (truth.mean(k)[i] - fit.mean(j)[i]).powi(2))
                .sum()
        };
        let j = (0..fit.n_components())
            .min_by(|&a, &b| dist(a).total_cmp(&dist(b)))
            .unwrap();
        assert!(
            (fit.weights()[j] - truth.weights()[k]).abs() <= rtol * truth.weights()[k],
            "weight {k}"
        );
        for i in 0..d {
            assert!(
                (fit.mean(j)[i] - truth.mean(k)[i]).abs() <= rtol * truth.mean(k)[i].abs().max(1.0),
                "mean {k}"
            );
        }
    }
}

fn separated() -> Gmm {
    Gmm::new(
        2,
        &[0.2, 0.3, 0.5],
        &[0.0, 0.0, 8.0, 1.0, 2.0, 9.0],
        &[1.0, 0.3, 0.3, 0.5, 0.6, 0.0, 0.0, 1.0, 1.0, -0.5, -0.5, 2.0],
    )
    .unwrap()
}

#[test]
fn em_recovers_known_weights_and_means() {
    let truth = separated();
    let data = draw(&truth, 3000, 5);
    let config = EmConfig {
        n_components: 3,
        n_init: 3,
        ..EmConfig::default()
    };
    let (fit, r) = fit_em(&data, 2, &config, Init::KMeans, &mut prng(6)).unwrap();
    assert!(r.converged);
    check_recovery(&truth, &fit, 0.1);
}

#[test]
fn online_em_tracks_the_data() {
    let truth = separated();
    // start from a poor guess, then lots of 100 points at a decreasing rate
    let start = Gmm::new(
        2,
        &[1.0, 1.0, 1.0],
        &[1.0, 1.0, 6.0, 3.0, 3.0, 6.0],
        &[4.0, 0.0, 0.0, 4.0].repeat(3),
    )
    .unwrap();
    let mut on = OnlineEm::new(start, OnlineEmConfig::default()).unwrap();
    let mut rng = prng(8);
    for t in 0..200 {
        let lot = draw(&truth, 100, 1000 + t);
        let alpha = 0.1 * (0.1f64).powf(t as f64 / 199.0); // 0.1 → 0.01, logarithmic (the paper's schedule)
        on.update(&lot, alpha, &mut rng).unwrap();
    }
    check_recovery(&truth, on.gmm(), 0.15);
    let test = draw(&truth, 2000, 9);
    let ll = |g: &Gmm| g.score_samples(&test).unwrap().iter().sum::<f64>() / 2000.0;
    assert!(
        ll(on.gmm()) > ll(&truth) - 0.05,
        "{} vs {}",
        ll(on.gmm()),
        ll(&truth)
    );
}

// ------------------------------------------------------------- degenerate

#[test]
fn ten_points_five_dims_ten_components() {
    // scikit-learn's test_regularisation: 5 rows of ones, 5 rows of zeros.
    let mut data = vec![1.0; 25];
    data.extend(vec![0.0; 25]);
    let config = EmConfig {
        n_components: 10,
        reg_covar: 0.0,
        ..EmConfig::default()
    };
    let err = fit_em(&data, 5, &config, Init::KMeans, &mut prng(0)).unwrap_err();
    assert!(matches!(err, Error::IllDefinedCovariance { .. }), "{err:?}");
    assert!(err.to_string().contains("increase reg_covar"));
    let config = EmConfig {
        reg_covar: 1e-6,
        ..config
    };
    let (g, _) = fit_em(&data, 5, &config, Init::KMeans, &mut prng(0)).unwrap();
    assert!(
        g.score_samples(&data)
            .unwrap()
            .iter()
            .all(|v| v.is_finite())
    );
}

#[test]
fn one_coordinate_scaled_by_1e4_gives_no_nan() {
    let f = em_fixture("2d");
    let mut data = f.data.clone();
    for row in data.chunks_mut(2) {
        row[1] *= 1e4;
    }
    let config = EmConfig {
        n_components: 2,
        ..EmConfig::default()
    };
    let (g, r) = fit_em(&data, 2, &config, Init::KMeans, &mut prng(3)).unwrap();
    assert!(r.lower_bounds.iter().all(|v| v.is_finite()));
    assert!(
        g.weights()
            .iter()
            .chain(g.means())
            .chain(&all_covariances(&g))
            .all(|v| v.is_finite())
    );
    assert!(
        g.score_samples(&data)
            .unwrap()
            .iter()
            .all(|v| v.is_finite())
    );
    let mut c = g.conditioner(&[1]).unwrap();
    let mut y = [0.0];
    c.predict(&[2e4], &mut y);
    assert!(y[0].is_finite());
    let mut on = OnlineEm::new(g, OnlineEmConfig::default()).unwrap();
    for lot in data.chunks(80) {
        on.update(lot, 0.05, &mut prng(4)).unwrap();
    }
    assert!(
        on.gmm()
            .weights()
            .iter()
            .chain(on.gmm().means())
            .all(|v| v.is_finite())
    );
}

#[test]
fn one_component_on_three_points() {
    let data = [0.0, 1.0, 1.0, 0.0, 2.0, 2.0];
    let config = EmConfig {
        n_components: 1,
        ..EmConfig::default()
    };
    let (g, r) = fit_em(&data, 2, &config, Init::KMeans, &mut prng(0)).unwrap();
    assert!(r.converged);
    close("mean", g.mean(0), &[1.0, 1.0], 1e-14);
}

#[test]
fn bad_input_is_an_error_naming_what_to_change() {
    let data = [0.0, 1.0, 2.0, 3.0];
    let cfg = |k| EmConfig {
        n_components: k,
        ..EmConfig::default()
    };
    let field = |r: Result<(Gmm, babble::gmm::EmReport), Error>| match r {
        Err(Error::InvalidParameter { field, .. }) => field.to_string(),
        Err(Error::InvalidData(m)) => format!("data: {m}"),
        other => panic!("expected an error, got {other:?}"),
    };
    let mut rng = prng(0);
    assert!(field(fit_em(&[], 2, &cfg(1), Init::KMeans, &mut rng)).contains("empty"));
    assert!(field(fit_em(&data[..3], 2, &cfg(1), Init::KMeans, &mut rng)).contains("multiple"));
    assert_eq!(
        field(fit_em(&data, 2, &cfg(0), Init::KMeans, &mut rng)),
        "n_components"
    );
    assert_eq!(
        field(fit_em(&data, 2, &cfg(3), Init::KMeans, &mut rng)),
        "n_components"
    );
    assert!(
        field(fit_em(&[0.0, f64::NAN], 1, &cfg(1), Init::KMeans, &mut rng)).contains("non-finite")
    );
    let tol0 = EmConfig { tol: 0.0, ..cfg(1) };
    assert_eq!(
        field(fit_em(&data, 2, &tol0, Init::KMeans, &mut rng)),
        "tol"
    );
    let g3 = random_gmm(2, 3, 0);
    assert_eq!(
        field(fit_em(&data, 2, &cfg(2), Init::Given(&g3), &mut rng)),
        "init"
    );
    let on = OnlineEm::new(
        g3.clone(),
        OnlineEmConfig {
            passes: 0,
            ..OnlineEmConfig::default()
        },
    );
    assert!(matches!(
        on,
        Err(Error::InvalidParameter {
            field: "passes",
            ..
        })
    ));
    let mut on = OnlineEm::new(g3.clone(), OnlineEmConfig::default()).unwrap();
    assert!(matches!(
        on.update(&data, 0.0, &mut rng),
        Err(Error::InvalidParameter { field: "alpha", .. })
    ));
    assert!(matches!(
        on.update(&data[..3], 0.5, &mut rng),
        Err(Error::InvalidData(_))
    ));
    assert!(matches!(
        g3.condition(&[5], &[0.0]),
        Err(Error::InvalidParameter { field: "given", .. })
    ));
    assert!(matches!(
        g3.condition(&[0], &[f64::INFINITY]),
        Err(Error::InvalidData(_))
    ));
}

// ------------------------------------------------- allocation-free inference

/// Counts heap allocations made by the current thread (tests run on several
/// threads; each reads only its own counter).
struct CountingAlloc;

std::thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

// SAFETY: forwards every call unchanged to the system allocator; the counter
// is a const-initialised thread-local `Cell`, which does not allocate.
unsafe impl std::alloc::GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { std::alloc::System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

#[test]
fn conditioner_inference_allocates_nothing() {
    let g = random_gmm(9, 28, 5);
    let mut c = g.conditioner(&[7, 8]).unwrap();
    let mut rng = prng(1);
    let (x, mut y, mut cov) = ([0.2, -0.1], [0.0; 7], [0.0; 49]);
    // the batched prediction sizes its scratch on its first call, then keeps it
    let xs: Vec<f64> = (0..2 * 150).map(|i| (i as f64 * 0.37).sin()).collect();
    let mut ys = vec![0.0; 7 * 150];
    c.predict_batch(&xs, &mut ys);
    let before = allocations();
    for _ in 0..100 {
        c.sample(&x, &mut rng, &mut y);
        c.predict(&x, &mut y);
        let _ = c.weights(&x);
        c.covariance(&x, &mut cov);
        c.predict_batch(&xs, &mut ys);
    }
    assert_eq!(allocations() - before, 0, "Conditioner inference allocated");
    // the counter works
    let v = vec![1.0f64; 3];
    assert!(allocations() > before, "{v:?}");
}

#[test]
fn default_sagg_riac_iterations_allocate_almost_nothing() {
    // babble's default interest model on the arm (the reach gate, SQUAREM), once the interest
    // window is full: the iterations between two updates (interest draw, reach gate,
    // conditional sample, execution) allocate only when the store of reached points or of
    // reached cells grows, not once per iteration (the reach gate's walk once allocated 3).
    use babble::env::{AnyEnv, Arm, ArmConfig};
    use babble::explore::{Config, Explorer, Strategy};
    let env = AnyEnv::from(Arm::new(ArmConfig::default()).unwrap());
    let config = Config::for_strategy(Strategy::SaggRiac);
    let sm = config.sensorimotor.sm_step;
    let mut e = Explorer::new(env, config, 3).unwrap();
    e.run(sm * 14).unwrap();
    let (mut allocs, mut iterations) = (0, 0);
    for _ in 0..3 {
        let before = allocations();
        e.run(sm - 1).unwrap();
        allocs += allocations() - before;
        iterations += sm - 1;
        e.step().unwrap();
    }
    let per = allocs as f64 / iterations as f64;
    assert!(
        per < 0.05,
        "{allocs} allocations in {iterations} iterations ({per:.3} each)"
    );
}

// ------------------------------------------------------------------ serde

#[test]
fn serde_round_trip_validates() {
    let g = mixture_4d();
    let json = serde_json::to_string(&g).unwrap();
    assert!(json.contains("\"covariances\""));
    let back: Gmm = serde_json::from_str(&json).unwrap();
    close("weights", back.weights(), g.weights(), 1e-15);
    close("means", back.means(), g.means(), 0.0);
    close(
        "covariances",
        &all_covariances(&back),
        &all_covariances(&g),
        1e-14,
    );
    let bad = r#"{"dim":1,"weights":[1.0],"means":[0.0],"covariances":[-1.0]}"#;
    assert!(serde_json::from_str::<Gmm>(bad).is_err());
}

// ------------------------------------------- the sensorimotor model's use

#[test]
fn online_em_at_the_paper_scale_stays_finite_and_learns() {
    // A 7-joint planar arm (lengths ∝ (2/3)^i, joint range ±π/3): m ∈ R⁷,
    // s = hand position ∈ R²; the model is over (m, s) ∈ R⁹, K = 28, lots of
    // 400, α from 0.1 to 0.01 logarithmically (Section IV).
    use rand::RngExt;
    let mut rng = prng(21);
    let lengths: Vec<f64> = (0..7).map(|i| (2.0f64 / 3.0).powi(i)).collect();
    let total: f64 = lengths.iter().sum();
    let lot = |rng: &mut babble::Prng| -> Vec<f64> {
        let mut out = Vec::with_capacity(400 * 9);
        for _ in 0..400 {
            let m: Vec<f64> = (0..7)
                .map(|_| (rng.random::<f64>() - 0.5) * 2.0 * std::f64::consts::FRAC_PI_3)
                .collect();
            let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
            for (mi, li) in m.iter().zip(&lengths) {
                a += mi;
                x += li * a.cos() / total;
                y += li * a.sin() / total;
            }
            out.extend_from_slice(&m);
            out.extend_from_slice(&[x, y]);
        }
        out
    };
    let first = lot(&mut rng);
    let config = EmConfig {
        n_components: 28,
        ..EmConfig::default()
    };
    let (g0, _) = fit_em(&first, 9, &config, Init::KMeans, &mut rng).unwrap();
    let test = lot(&mut rng);
    let score = |g: &Gmm| g.score_samples(&test).unwrap().iter().sum::<f64>() / 400.0;
    let s0 = score(&g0);
    let g_start = g0.clone();
    let mut on = OnlineEm::new(g0, OnlineEmConfig::default()).unwrap();
    let n = 40;
    for t in 0..n {
        let alpha = 0.1 * 0.1f64.powf(t as f64 / (n - 1) as f64);
        let b = lot(&mut rng);
        on.update(&b, alpha, &mut rng).unwrap();
        let g = on.gmm();
        assert!(
            g.weights().iter().chain(g.means()).all(|v| v.is_finite()),
            "update {t}"
        );
    }
    let s1 = score(on.gmm());
    assert!(
        s1.is_finite() && s1 > s0,
        "held-out log-likelihood {s0} → {s1}"
    );
    // Inverse model: infer m from s with a precomputed conditioner (GMR
    // mean); the arm must land 3× closer to the goal than the constant
    // guess m = 0 (the goal set's spread).
    let hand = |m: &[f64]| {
        let (mut a, mut x, mut y) = (0.0, 0.0, 0.0);
        for (mi, li) in m.iter().zip(&lengths) {
            a += mi;
            x += li * a.cos() / total;
            y += li * a.sin() / total;
        }
        (x, y)
    };
    let reach_error = |g: &Gmm| {
        let mut c = g.conditioner(&[7, 8]).unwrap();
        let mut m = [0.0; 7];
        let mut err = 0.0;
        for row in test.chunks(9) {
            c.predict(&row[7..], &mut m);
            let (x, y) = hand(&m);
            err += ((x - row[7]).powi(2) + (y - row[8]).powi(2)).sqrt() / 400.0;
        }
        err
    };
    let (hx, hy) = hand(&[0.0; 7]);
    let baseline: f64 = test
        .chunks(9)
        .map(|r| ((hx - r[7]).powi(2) + (hy - r[8]).powi(2)).sqrt())
        .sum::<f64>()
        / 400.0;
    let err = reach_error(on.gmm());
    assert!(
        err < 0.3 * baseline,
        "mean reaching error {err} (constant guess {baseline}, batch start {})",
        reach_error(&g_start)
    );
}

/// One textbook stepwise-EM M-step, uncentred (`docs/gmm-reference.md`): the
/// responsibilities come from `resp`, the old statistics from `old`
/// (`s0 = π`, `s1 = π μ`, `S2 = π (Σ + μμᵀ)`), then
/// `s ← (1−α) s + α·(lot statistics)`, `π = s0/Σ s0`, `μ = s1/s0`,
/// `Σ = S2/s0 − μμᵀ`. The lot's covariance part carries `reg·n_k/n` on the
/// diagonal (so that `Σ` carries `reg` when α = 1).
fn textbook_step(resp: &Gmm, old: &Gmm, lot: &[f64], alpha: f64, reg: f64) -> Gmm {
    let (d, k) = (old.dim(), old.n_components());
    let n = lot.len() / d;
    let comps: Vec<Gmm> = (0..k)
        .map(|c| Gmm::new(d, &[1.0], resp.mean(c), &resp.covariance(c)).unwrap())
        .collect();
    let mut s0 = vec![0.0; k];
    let mut s1 = vec![0.0; k * d];
    let mut s2 = vec![0.0; k * d * d];
    for c in 0..k {
        let (w, m, cv) = (old.weights()[c], old.mean(c), old.covariance(c));
        s0[c] = (1.0 - alpha) * w;
        for a in 0..d {
            s1[c * d + a] = (1.0 - alpha) * w * m[a];
            for b in 0..d {
                s2[(c * d + a) * d + b] = (1.0 - alpha) * w * (cv[a * d + b] + m[a] * m[b]);
            }
        }
    }
    let mut nk = vec![10.0 * f64::EPSILON; k];
    let mut sx = vec![0.0; k * d];
    let mut sxx = vec![0.0; k * d * d];
    for x in lot.chunks(d) {
        let l: Vec<f64> = (0..k)
            .map(|c| resp.weights()[c].ln() + comps[c].log_density(x))
            .collect();
        let lp = resp.log_density(x);
        for c in 0..k {
            let r = (l[c] - lp).exp();
            nk[c] += r;
            for a in 0..d {
                sx[c * d + a] += r * x[a];
                for b in 0..d {
                    sxx[(c * d + a) * d + b] += r * x[a] * x[b];
                }
            }
        }
    }
    for c in 0..k {
        s0[c] += alpha * nk[c] / n as f64;
        for a in 0..d {
            s1[c * d + a] += alpha * sx[c * d + a] / n as f64;
            for b in 0..d {
                let regb = if a == b { reg * nk[c] } else { 0.0 };
                s2[(c * d + a) * d + b] += alpha * (sxx[(c * d + a) * d + b] + regb) / n as f64;
            }
        }
    }
    let tot: f64 = s0.iter().sum();
    let weights: Vec<f64> = s0.iter().map(|s| s / tot).collect();
    let mut means = vec![0.0; k * d];
    let mut covs = vec![0.0; k * d * d];
    for c in 0..k {
        for a in 0..d {
            means[c * d + a] = s1[c * d + a] / s0[c];
        }
        for a in 0..d {
            for b in 0..d {
                covs[(c * d + a) * d + b] =
                    s2[(c * d + a) * d + b] / s0[c] - means[c * d + a] * means[c * d + b];
            }
        }
    }
    Gmm::new(d, &weights, &means, &covs).unwrap()
}

fn online_after(start: &Gmm, lot: &[f64], alpha: f64, passes: usize) -> Gmm {
    let config = OnlineEmConfig {
        passes,
        reg_covar: 1e-6,
        weight_floor: 0.0,
        ..OnlineEmConfig::default()
    };
    let mut on = OnlineEm::new(start.clone(), config).unwrap();
    on.update(lot, alpha, &mut prng(0)).unwrap();
    assert_eq!(on.reseeded(), 0);
    on.gmm().clone()
}

fn check_same(what: &str, got: &Gmm, want: &Gmm, tol: f64) {
    check_gmm(
        what,
        got,
        want.weights(),
        want.means(),
        &all_covariances(want),
        tol,
    );
}

fn max_param_diff(a: &Gmm, b: &Gmm) -> f64 {
    a.weights()
        .iter()
        .chain(a.means())
        .chain(&all_covariances(a))
        .zip(
            b.weights()
                .iter()
                .chain(b.means())
                .chain(&all_covariances(b)),
        )
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn online_update_equals_the_textbook_stepwise_formulas() {
    // One pass at α = 0.3 against s ← (1−α) s + α·(lot statistics) in the
    // uncentred textbook form s0, s1 = Σ r x, S2 = Σ r x xᵀ (docs/gmm-reference.md),
    // followed by π = s0/Σ s0, μ = s1/s0, Σ = S2/s0 − μμᵀ.
    let start = random_gmm(3, 3, 9);
    let lot = draw(&random_gmm(3, 3, 10), 150, 11);
    let want = textbook_step(&start, &start, &lot, 0.3, 1e-6);
    check_same(
        "one pass",
        &online_after(&start, &lot, 0.3, 1),
        &want,
        1e-11,
    );
}

#[test]
fn second_pass_reuses_the_original_old_statistics() {
    // passes = 2: the E-step of pass 2 uses the parameters after pass 1,
    // but the old statistics stay those from before the update (frozen at
    // weight 1 − α), not pass 1's result.
    let start = random_gmm(3, 3, 9);
    let lot = draw(&random_gmm(3, 3, 10), 150, 11);
    let alpha = 0.3;
    let after1 = textbook_step(&start, &start, &lot, alpha, 1e-6);
    let want = textbook_step(&after1, &start, &lot, alpha, 1e-6);
    let got = online_after(&start, &lot, alpha, 2);
    check_same("two passes", &got, &want, 1e-10);
    // the test discriminates: pass 2 changes the result, and compounding
    // (old statistics = pass 1's result) would give something else
    assert!(max_param_diff(&want, &after1) > 1e-3);
    let compounded = textbook_step(&after1, &after1, &lot, alpha, 1e-6);
    assert!(max_param_diff(&want, &compounded) > 1e-3);
    // and three passes is pass 3 from the same original statistics
    let want3 = textbook_step(&want, &start, &lot, alpha, 1e-6);
    check_same(
        "three passes",
        &online_after(&start, &lot, alpha, 3),
        &want3,
        1e-9,
    );
}

// ------------------------------------------------------------------ n_init

#[test]
fn n_init_keeps_the_run_with_the_best_lower_bound() {
    // The generator is used only by the k-means initialisations, one after
    // the other, so n_init = 5 sees the same seeds as five successive
    // n_init = 1 fits on one generator.
    let data = draw(&random_gmm(2, 7, 31), 300, 32);
    let single = EmConfig {
        n_components: 5,
        max_iter: 30,
        ..EmConfig::default()
    };
    let mut bests = Vec::new();
    for seed in [1u64, 2, 3] {
        let mut rng = prng(seed);
        let runs: Vec<(Gmm, babble::gmm::EmReport)> = (0..5)
            .map(|_| fit_em(&data, 2, &single, Init::KMeans, &mut rng).unwrap())
            .collect();
        let finals: Vec<f64> = runs
            .iter()
            .map(|(_, r)| *r.lower_bounds.last().unwrap())
            .collect();
        let best = finals
            .iter()
            .enumerate()
            .fold(0, |b, (i, v)| if *v > finals[b] { i } else { b });
        let many = EmConfig {
            n_init: 5,
            ..single.clone()
        };
        let (g, report) = fit_em(&data, 2, &many, Init::KMeans, &mut prng(seed)).unwrap();
        let lb = *report.lower_bounds.last().unwrap();
        assert!(finals.iter().all(|f| lb >= *f), "{lb} vs {finals:?}");
        assert_eq!(
            report, runs[best].1,
            "seed {seed}: not run {best} of {finals:?}"
        );
        assert_eq!(g.weights(), runs[best].0.weights());
        assert_eq!(g.means(), runs[best].0.means());
        assert_eq!(all_covariances(&g), all_covariances(&runs[best].0));
        // the runs really differ
        let spread = finals.iter().fold(f64::NEG_INFINITY, |a, b| a.max(*b))
            - finals.iter().fold(f64::INFINITY, |a, b| a.min(*b));
        assert!(spread > 1e-3, "seed {seed}: all runs alike {finals:?}");
        bests.push(best);
    }
    // neither "keep the first" nor "keep the last" would pass
    assert!(bests.iter().any(|&b| b != 0) && bests.iter().any(|&b| b != 4));
}
