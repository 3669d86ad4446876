#!/usr/bin/env python3
"""babble's nearest-neighbour model beside Explauto's, on the same arm, the same goals.

    make oracle-explauto        # or: python3 tests/oracles/explauto_oracle.py [--write]

Explauto (Moulin-Frier, Rouanet, Forestier et al., GPL-3) is installed from PyPI in its own
virtual environment (target/explauto-venv, Python 3.11), with the pins it still runs under
(tests/oracles/requirements-explauto.txt: setuptools < 58 to build it, numpy 1.23.5 for
`np.float`, scipy 1.10.1, scikit-learn 1.2.2, matplotlib 3.7.5 which it imports). One shim is
needed, set before the import: `collections.MutableMapping` (gone from `collections` in
Python 3.10; its CMA-ES module subclasses it at import). `time.clock` (gone in 3.8) is used
only by that CMA-ES code, which these runs never reach, so it needs no shim. Nothing of
Explauto's code is copied here: the script only calls it.

Both programs run Explauto's `simple_arm` `mid_dimensional` task — 7 joints in [−π/3, π/3],
each segment 2/3 of the previous, total length 1, hand noise σ = 0.02, goals in
[−0.5, 1] × [−1, 1]; the same as babble's `Arm` default — with random motor babbling
(ACTUATOR-RANDOM) and random goal babbling (SAGG-RANDOM) and the nearest-neighbour model
(Explauto's `nearest_neighbor` `default`: exploration noise σ = 0.1 × the motor range on the
inferred m), 5,000 iterations, seeds 0–2. Both are evaluated on babble's 30 test goals (read
from babble's run) at 100, 500, 1,000, 2,000 and 5,000 iterations: the model's m for each goal
without exploration noise, executed without sensory noise (Explauto: its `forward` kinematics;
babble: its evaluator), error = mean distance to the goal. Explauto's error with its own noisy
execution is printed too (its usual figure, ≈ 0.025 higher at the noise floor).

Time per iteration: Explauto's loop (produce, execute, perceive; evaluation excluded) against
babble's from `cargo bench -p babble --bench sensorimotor -- --json`, same machine, same run;
also LWLR (Explauto's `LWLR-BFGS`, 500 iterations) against babble's `lwlr`.

--write stores the result as tests/fixtures/explauto_nn.json, which the native test
`explauto::nn_goal_babbling_agrees_with_explauto` (and, ignored, the motor babbling one) (tests/src/explauto.rs) checks babble's curves against.
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
VENV = os.path.join(ROOT, "target", "explauto-venv")
REQS = os.path.join(HERE, "requirements-explauto.txt")
FIX = os.path.join(ROOT, "tests", "fixtures", "explauto_nn.json")
CHECKPOINTS = [100, 500, 1000, 2000, 5000]
SEEDS = [0, 1, 2]
STRATEGIES = {"actuator-random": "motor", "sagg-random": "goal"}


def in_venv():
    return os.path.abspath(sys.prefix) == os.path.abspath(VENV)


def ensure_venv():
    """Creates the venv and installs the pins (skipped when present), then re-runs in it."""
    py = os.path.join(VENV, "bin", "python")
    stamp = os.path.join(VENV, "installed")
    if not os.path.exists(stamp):
        subprocess.check_call(["python3.11", "-m", "venv", VENV])
        pip = [py, "-m", "pip", "install", "-q"]
        subprocess.check_call(pip + ["setuptools<58", "wheel"])
        # Explauto's sdist builds with the old setuptools, so no build isolation.
        subprocess.check_call(pip + ["--no-build-isolation", "-r", REQS])
        open(stamp, "w").close()
    os.execv(py, [py] + sys.argv)


def babble_runs(babble):
    """babble's curves: `babble run --sm-model nn`, evaluated every 5 updates of 100 iterations."""
    out = {}
    goals = None
    for strat in STRATEGIES:
        curves = []
        for seed in SEEDS:
            path = os.path.join(ROOT, "target", f"explauto-babble-{strat}-{seed}.json")
            subprocess.check_call([babble, "run", "--env", "arm", "--strategy", strat, "--seed", str(seed),
                                   "--sm-model", "nn", "--sm-step", "100", "--updates", "50",
                                   "--eval-every", "5", "--out", path], stderr=subprocess.DEVNULL)
            r = json.load(open(path))
            g = r["test_goals"]
            assert goals is None or goals == g, "babble's test goals are fixed"
            goals = g
            at = dict(zip(r["curves"]["updates"], r["curves"]["mean_error"]))
            curves.append([at[c // 100] for c in CHECKPOINTS])
        out[strat] = curves
    return out, [goals[i:i + 2] for i in range(0, len(goals), 2)]


def explauto_run(strat, seed, goals, model="nearest_neighbor", iterations=5000, evaluate=True):
    import numpy as np
    from explauto import Agent, Environment, InterestModel, SensorimotorModel
    from explauto.environment.simple_arm.simple_arm import forward

    np.random.seed(seed)
    env = Environment.from_configuration("simple_arm", "mid_dimensional")
    sm = SensorimotorModel.from_configuration(env.conf, model, "default")
    dims = env.conf.m_dims if STRATEGIES[strat] == "motor" else env.conf.s_dims
    im = InterestModel.from_configuration(env.conf, dims, "random")
    agent = Agent(env.conf, sm, im)
    noisy = np.random.RandomState(1000 + seed)  # evaluation's own stream: exploration is unchanged
    clean, with_noise, loop = [], [], 0.0
    for t in range(1, iterations + 1):
        t0 = time.perf_counter()
        m = agent.produce()
        s = env.update(m, reset=False)
        agent.perceive(s)
        loop += time.perf_counter() - t0
        if evaluate and t in CHECKPOINTS:
            sm.mode = "exploit"
            e0, e1 = [], []
            for g in goals:
                mg = np.clip(agent.infer(env.conf.s_dims, env.conf.m_dims, np.array(g)),
                             env.conf.m_mins, env.conf.m_maxs)
                hand = np.array(forward(mg, env.lengths))
                e0.append(np.linalg.norm(hand - g))
                e1.append(np.linalg.norm(hand + env.noise * noisy.randn(2) - g))
            sm.mode = "explore"
            clean.append(float(np.mean(e0)))
            with_noise.append(float(np.mean(e1)))
    return clean, with_noise, loop / iterations


def stats(curves):
    import numpy as np
    a = np.array(curves)
    return a.mean(axis=0), a.std(axis=0, ddof=1)


def main():
    if not in_venv():
        ensure_venv()
    import collections
    import collections.abc
    collections.MutableMapping = collections.abc.MutableMapping  # the one shim Explauto needs
    os.environ.setdefault("MPLBACKEND", "Agg")
    import logging
    logging.disable(logging.WARNING)  # "not bootstrapped yet" at the first iterations

    subprocess.check_call(["cargo", "build", "--release", "-q", "-p", "babble-cli"], cwd=ROOT)
    babble = os.path.join(ROOT, "target", "release", "babble")
    ours, goals = babble_runs(babble)

    theirs, theirs_noisy, times = {}, {}, {}
    for strat in STRATEGIES:
        runs = [explauto_run(strat, seed, goals) for seed in SEEDS]
        theirs[strat] = [r[0] for r in runs]
        theirs_noisy[strat] = [r[1] for r in runs]
        times[strat] = [r[2] for r in runs]
    _, _, lwlr_time = explauto_run("sagg-random", 0, goals, model="LWLR-BFGS", iterations=500, evaluate=False)

    bench = subprocess.run(["cargo", "bench", "-q", "-p", "babble", "--bench", "sensorimotor", "--", "--json"],
                           cwd=ROOT, check=True, capture_output=True, text=True).stdout
    ours_time = json.loads([l for l in bench.splitlines() if l.startswith("{")][-1])["us_per_iteration"]

    import explauto
    print(f"Explauto {explauto.__version__} vs babble, arm mid_dimensional, nn, "
          f"{len(goals)} test goals, seeds {SEEDS}: mean ± sd of the control error")
    print(f"{'strategy':<16} {'iteration':>9} {'Explauto':>17} {'babble':>17} {'Explauto (noisy)':>17}")
    for strat in STRATEGIES:
        (me, se), (mb, sb), (mn, sn) = stats(theirs[strat]), stats(ours[strat]), stats(theirs_noisy[strat])
        for i, c in enumerate(CHECKPOINTS):
            print(f"{strat:<16} {c:>9} {me[i]:>9.4f} ± {se[i]:.4f} {mb[i]:>9.4f} ± {sb[i]:.4f} "
                  f"{mn[i]:>9.4f} ± {sn[i]:.4f}")
    print(f"{'time per iteration':<28} {'Explauto':>10} {'babble':>10} {'ratio':>8}")
    rows = []
    for strat in STRATEGIES:
        e = min(times[strat]) * 1e6
        b = ours_time[f"nn/{strat}"]
        rows.append((f"nn {strat}", e, b))
    rows.append(("lwlr sagg-random", lwlr_time * 1e6, ours_time["lwlr/sagg-random"]))
    for name, e, b in rows:
        print(f"{name:<28} {e:>8.1f}µs {b:>8.2f}µs {e / b:>7.1f}×")

    if "--write" in sys.argv:
        obj = dict(explauto=explauto.__version__, task="simple_arm mid_dimensional", model="nearest_neighbor default",
                   checkpoints=CHECKPOINTS, seeds=SEEDS, goals=goals,
                   explauto_error=theirs, explauto_error_noisy=theirs_noisy, babble_error=ours,
                   us_per_iteration={name: dict(explauto=e, babble=b) for name, e, b in rows})
        with open(FIX, "w") as f:
            json.dump(obj, f, indent=None, separators=(",", ":"))
            f.write("\n")
        print("wrote", os.path.relpath(FIX, ROOT))


if __name__ == "__main__":
    main()
