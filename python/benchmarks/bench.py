"""The Python package's benchmarks (docs/benchmarks.md, "The Python package"):

1. the cost of a Python-defined environment per `execute`, beyond the Python function:
   a session's reachable-space sample (N noiseless random commands, nothing else but a grid
   lookup per command) on a Python environment whose `execute` returns a constant, minus
   the same sample on the native arm (whose kinematics is subtracted too, ~65 ns), per
   command; beside it the same function called N times from a Python loop;
2. `Arm.execute` on 10⁵ commands in one call against the same kinematics in NumPy;
3. conditioning a mixture (GMR predictions) against gmr, if gmr is installed.

    python python/benchmarks/bench.py            # prints a Markdown table

Single-threaded on both sides: babble's calls run on one thread, and NumPy's BLAS is held
to one thread too (OPENBLAS_NUM_THREADS etc. = 1 unless set already), which on a shared
machine is also the faster setting for gmr (its default of a thread per core mostly waits).
"""
import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import statistics
import sys
import time

import numpy as np

import babble


def best(f, repeat=7):
    """Median and minimum wall time of `f()` over `repeat` runs (seconds)."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times), min(times)


class Constant:
    """The cheapest environment Python can define: the bounds of the arm, s constant."""

    motor_bounds = babble.Arm().motor_bounds
    sensory_bounds = babble.Arm().sensory_bounds

    def __init__(self, as_list=False):
        self.s = [0.25, 0.5] if as_list else np.array([0.25, 0.5])

    def execute(self, m):
        return self.s


def python_env_overhead(n=200_000):
    small = dict(updates=1, sm_step=50, k_sm=4, test_goals=1, test_samples=n)
    native, _ = best(lambda: babble.Session(babble.Arm(noise_sd=0.0), **small), 5)
    rows = []
    for as_list in (False, True):
        env = Constant(as_list)
        py, _ = best(lambda: babble.Session(env, **small), 5)
        m = np.zeros(7)
        f = env.execute
        loop, _ = best(lambda: [f(m) for _ in range(n)], 5)
        # The native sample also runs the arm (65 ns per command, docs/benchmarks.md); add it back.
        per = (py - native) / n + 65e-9
        rows.append(("list" if as_list else "ndarray", per, loop / n))
    return rows


def numpy_arm(m, lengths, r):
    angles = np.cumsum(np.clip(m, -r, r), axis=1)
    return np.stack([np.cos(angles) @ lengths, np.sin(angles) @ lengths], axis=1)


def vectorised(n=100_000):
    arm = babble.Arm()
    m = np.random.default_rng(0).uniform(-1.2, 1.2, size=(n, 7))
    lengths = arm.lengths
    b, _ = best(lambda: arm.execute(m))
    npy, _ = best(lambda: numpy_arm(m, lengths, arm.joint_range))
    assert np.max(np.abs(arm.execute(m) - numpy_arm(m, lengths, arm.joint_range))) < 1e-12
    return b, npy


def conditioning(n=10_000):
    try:
        from gmr import GMM
    except ImportError:
        return None
    rng = np.random.default_rng(1)
    k, d = 28, 9
    means = rng.normal(size=(k, d))
    a = rng.normal(size=(k, d, d))
    covs = a @ a.transpose(0, 2, 1) + 0.5 * np.eye(d)
    w = rng.uniform(0.5, 1.5, k)
    w /= w.sum()
    g = babble.gmm.Gmm(w, means, covs)
    ref = GMM(n_components=k, priors=w, means=means, covariances=covs)
    given = [7, 8]
    x = rng.normal(size=(n, 2))
    ours, _ = best(lambda: g.predict(given, x), 5)
    theirs, _ = best(lambda: ref.predict(np.array(given), x), 5)
    assert np.allclose(g.predict(given, x), ref.predict(np.array(given), x), rtol=1e-9, atol=1e-9)
    import gmr

    return ours, theirs, gmr.__version__


def main():
    print(f"Python {sys.version.split()[0]}, NumPy {np.__version__}, "
          f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}")
    print("| benchmark | babble | beside it |")
    print("|---|---|---|")
    for kind, per, loop in python_env_overhead():
        print(f"| a Python environment returning a constant {kind}, per `execute` through a session "
              f"| {per * 1e6:.2f} µs | the same function from a Python loop: {loop * 1e6:.2f} µs "
              f"(overhead {(per - loop) * 1e6:+.2f} µs) |")
    b, npy = vectorised()
    print(f"| `Arm.execute` on 10⁵ commands, one call | {b * 1e3:.2f} ms | NumPy: {npy * 1e3:.2f} ms ({npy / b:.1f}×) |")
    c = conditioning()
    if c is None:
        print("| GMR, 10⁴ predictions, K = 28, 2 → 7 dimensions | (gmr not installed: not measured) | |")
    else:
        ours, theirs, v = c
        print(f"| GMR, 10⁴ predictions, K = 28, 2 → 7 dimensions | {ours * 1e3:.2f} ms | gmr {v}: {theirs * 1e3:.1f} ms ({theirs / ours:.0f}×) |")


if __name__ == "__main__":
    main()
