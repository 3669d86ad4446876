#!/usr/bin/env python3
"""scikit-learn's side of the Gaussian-mixture benchmark (core/benches/gmm.rs).

    pip install -r tests/oracles/requirements.txt   # scikit-learn 1.9.1, numpy 2.4.6, scipy 1.17.1, threadpoolctl 3.8.0
    python3 tests/oracles/bench_sklearn.py --write   # (re)writes tests/fixtures/gmm_bench.json
    cargo bench -p babble --bench gmm              # the Rust side (criterion)
    python3 tests/oracles/bench_sklearn.py         # times scikit-learn, prints the ratio

Both sides fit the same data from the same initial parameters (weights_init,
means_init, precisions_init), tol 1e-3, max_iter 100, reg_covar 1e-6, so they
run the same number of iterations (checked below against our n_iter, which
the bench prints). scikit-learn runs single-threaded (BLAS/OpenMP limited to
one thread with threadpoolctl); init_params="random" so that the k-means
that scikit-learn would otherwise run before overriding it with the given
parameters is not counted against it.
"""
import json
import os
import sys
import time
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FIX = os.path.join(HERE, "..", "fixtures", "gmm_bench.json")
CRIT = os.path.join(HERE, "..", "..", "target", "criterion")


def flat(a):
    return [float(v) for v in np.asarray(a, dtype=float).ravel()]


def random_mixture(rs, k, d, spread, scale):
    w = rs.dirichlet(2.0 * np.ones(k))
    mu = rs.uniform(-spread, spread, size=(k, d))
    cov = []
    for _ in range(k):
        a = rs.normal(size=(d, d))
        cov.append(scale * (a @ a.T / d + 0.2 * np.eye(d)))
    return w, mu, np.array(cov)


def sample(rs, w, mu, cov, n):
    z = rs.choice(len(w), size=n, p=w)
    return np.array([rs.multivariate_normal(mu[k], cov[k]) for k in z])


def write():
    rs = np.random.RandomState(2013)
    # Interest model: K = 12 in 4-D, 4800 points.
    w, mu, cov = random_mixture(rs, 12, 4, 3.0, 0.3)
    X = sample(rs, w, mu, cov, 4800)
    em_init = dict(weights=flat(np.ones(12) / 12), means=flat(mu + rs.normal(scale=0.5, size=mu.shape)),
                   covariances=flat(np.array([np.eye(4)] * 12)))
    # Sensorimotor model: K = 28 in 9-D (7 motor + 2 sensory), a lot of 400 points.
    w9, mu9, cov9 = random_mixture(rs, 28, 9, 1.0, 0.1)
    lot = sample(rs, w9, mu9, cov9, 400)
    sm = dict(weights=flat(w9), means=flat(mu9), covariances=flat(cov9))
    json.dump(dict(em=dict(dim=4, data=flat(X), init=em_init),
                   online=dict(dim=9, lot=flat(lot), init=sm, alpha=0.05),
                   condition=dict(gmm=sm, given=[7, 8], x=flat(mu9[0, 7:] + 0.05))),
              open(FIX, "w"), separators=(",", ":"))
    print("wrote", os.path.relpath(FIX))


def rust_estimate(name, group="gmm"):
    """(median, fastest sample) of a criterion benchmark, in seconds."""
    p = os.path.join(CRIT, group, name, "new")
    if not os.path.exists(os.path.join(p, "estimates.json")):
        return None
    med = json.load(open(os.path.join(p, "estimates.json")))["median"]["point_estimate"] * 1e-9  # ns → s
    smp = json.load(open(os.path.join(p, "sample.json")))
    fastest = min(t / i for t, i in zip(smp["times"], smp["iters"])) * 1e-9
    return med, fastest


def main():
    from sklearn.mixture import GaussianMixture
    from threadpoolctl import threadpool_limits
    import sklearn
    from sklearn.exceptions import ConvergenceWarning
    warnings.simplefilter("ignore", ConvergenceWarning)
    f = json.load(open(FIX))
    e = f["em"]
    d = e["dim"]
    X = np.array(e["data"]).reshape(-1, d)
    k = len(e["init"]["weights"])
    prec = np.array([np.linalg.inv(c) for c in np.array(e["init"]["covariances"]).reshape(k, d, d)])
    kw = dict(n_components=k, covariance_type="full", tol=1e-3, max_iter=100, reg_covar=1e-6,
              weights_init=np.array(e["init"]["weights"]), means_init=np.array(e["init"]["means"]).reshape(k, d),
              precisions_init=prec, init_params="random", random_state=0)
    times, cpu = [], []
    with threadpool_limits(limits=1):
        for _ in range(15):
            g = GaussianMixture(**kw)
            t, c = time.perf_counter(), time.thread_time()
            g.fit(X)
            times.append(time.perf_counter() - t)
            cpu.append(time.thread_time() - c)
        # One EM iteration of the sensorimotor model's size, for reference.
        o = f["online"]
        L = np.array(o["lot"]).reshape(-1, 9)
        c9 = np.array(o["init"]["covariances"]).reshape(28, 9, 9)
        kw9 = dict(n_components=28, covariance_type="full", tol=1e-3, max_iter=1, reg_covar=1e-6,
                   weights_init=np.array(o["init"]["weights"]), means_init=np.array(o["init"]["means"]).reshape(28, 9),
                   precisions_init=np.array([np.linalg.inv(c) for c in c9]), init_params="random", random_state=0)
        t9 = []
        for _ in range(15):
            g9 = GaussianMixture(**kw9)
            t = time.perf_counter()
            g9.fit(L)
            t9.append(time.perf_counter() - t)
    sk, sk_min = float(np.median(times)), float(np.min(times))
    print(f"scikit-learn {sklearn.__version__} (1 thread): EM K={k}, n={len(X)}, d={d}: "
          f"median {sk * 1e3:.2f} ms (fastest {sk_min * 1e3:.2f} ms), n_iter {g.n_iter_}, lower bound {g.lower_bound_:.12f}")
    print(f"scikit-learn: one EM iteration K=28, n=400, d=9 (max_iter=1): median {np.median(t9) * 1e3:.2f} ms")
    ours = rust_estimate("em_k12_n4800_d4")
    if ours is None:
        print("no criterion result under target/criterion/gmm/em_k12_n4800_d4: run `cargo bench -p babble --bench gmm` first")
        return
    print(f"babble: median {ours[0] * 1e3:.2f} ms (fastest {ours[1] * 1e3:.2f} ms)  →  babble is "
          f"{sk / ours[0]:.1f}× faster than scikit-learn by medians, {sk_min / ours[1]:.1f}× by fastest runs")
    sk_cpu = float(np.median(cpu))
    ours_cpu = rust_estimate("em_k12_n4800_d4", "gmm_cpu")
    if ours_cpu is not None:
        print(f"thread CPU time: scikit-learn median {sk_cpu * 1e3:.2f} ms, babble median {ours_cpu[0] * 1e3:.2f} ms"
              f"  →  babble is {sk_cpu / ours_cpu[0]:.1f}× faster (CPU time, unaffected by waiting for a core)")
    for name in ["online_update_k28_n400_d9", "conditional_sample_k28_2to7", "conditioner_build_k28_2to7"]:
        v = rust_estimate(name)
        c = rust_estimate(name, "gmm_cpu")
        if v is not None:
            cpu_txt = f", CPU time median {c[0] * 1e6:.3f} µs" if c is not None else ""
            print(f"babble {name}: median {v[0] * 1e6:.3f} µs (fastest {v[1] * 1e6:.3f} µs){cpu_txt}")


if __name__ == "__main__":
    if "--write" in sys.argv:
        write()
    else:
        main()
