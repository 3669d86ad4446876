#!/usr/bin/env python3
"""The playground comparison of docs/modules.md, over `babble compare`.

    python3 docs/modules/study.py run      # the four goal strategies, 20 seeds x 40 updates (runs what is missing)
    python3 docs/modules/study.py report   # the tables of docs/modules.md from the stored JSON
    python3 docs/modules/study.py variants # MODULAR-RIAC with each `module_progress`, seeds 0-19
    python3 docs/modules/study.py confirm V # V and split-half, SAGG-RANDOM, MODULAR-RANDOM on seeds 20-39
    python3 docs/modules/study.py round2   # the second round: goals uniform in the module, seeds 0-19
    python3 docs/modules/study.py round3   # the third round: nearest-goal-z, seeds 0-19
    python3 docs/modules/study.py variants-report | round2-report | round3-report   # the tables, the rule applied
    python3 docs/modules/study.py round4   # the fourth round: the hard toy, 100 updates, seeds 0-19
    python3 docs/modules/study.py round4-report   # its tables and the targets applied
    python3 docs/modules/study.py round4-confirm V   # V, SAGG-RANDOM, MODULAR-RANDOM on seeds 20-39 (once)

Two `babble compare` calls write docs/modules/runs/{goal,sagg-riac}.json: SAGG-RANDOM,
MODULAR-RANDOM and MODULAR-RIAC with babble's default interest model, and SAGG-RIAC with the
reach gate off (`--reach-cells 0`: a gate of 100 cells over the 8 sensory dims cannot be
built, and one of fewer cells walks 3^8 neighbours per goal). Every run: `--sm-model nn`,
`--test-bins 100` (the toy's reachable cells at 50 bins are fewer than 30 goals),
`--eval-every 2`. Paired differences over the same seeds (the runs share their bootstrap
lot): mean and 95 % t interval, as docs/curiosity/study.py computes them.

The module-progress study (docs/modules.md, "A module progress that a random outcome cannot
fake"): `babble run` per seed with `--module-progress V`, the run in runs/V/seed<N>.json and
its goals per module and update (counted from the run's `--trace`, which is then deleted) in
runs/V/seed<N>-modules.json; the confirmation's SAGG-RANDOM and MODULAR-RANDOM on seeds 20-39
in runs/confirm-goal.json.
The fourth round (docs/modules.md, "A fourth round: a toy that random commands rarely find"):
the playground with the hard toy (`HARD`: `--toy-radius 0.007 --toy-x 0.2`, its test set from
2,000,000 samples), 100 updates evaluated every 5, in runs/hard/: `babble compare` for
SAGG-RANDOM and MODULAR-RANDOM (goal.json) and SAGG-RIAC (sagg-riac.json), `babble run` per
seed for each MODULAR-RIAC variant (runs/hard/V/, with its goals per module and update); the
confirmation's in runs/hard/confirm-*.json and runs/hard/V/seed2N*.
Standard library only; `BABBLE` names the binary (default target/release/babble).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RUNS = os.path.join(HERE, "runs")
BABBLE = os.environ.get("BABBLE", os.path.join(ROOT, "target", "release", "babble"))
JOBS = os.environ.get("JOBS", "2")
SEEDS, UPDATES = 20, 40
COMMON = ["--env", "playground", "--seeds", str(SEEDS), "--updates", str(UPDATES),
          "--eval-every", "2", "--sm-model", "nn", "--test-bins", "100", "--im-accel", "none"]
# (plain EM in the interest models, the default when these runs were made: see docs/equivalence.md)
CALLS = {
    "goal": ["--strategies", "sagg-random,modular-random,modular-riac"],
    "sagg-riac": ["--strategies", "sagg-riac", "--reach-cells", "0"],
}
T975 = {19: 2.093}
NAMES = ["SAGG-RANDOM", "SAGG-RIAC", "MODULAR-RANDOM", "MODULAR-RIAC"]


def run():
    os.makedirs(RUNS, exist_ok=True)
    for name, opts in CALLS.items():
        out = os.path.join(RUNS, f"{name}.json")
        if os.path.exists(out):
            continue
        cmd = [BABBLE, "compare"] + COMMON + opts + ["--jobs", JOBS, "--out", out]
        print(" ".join(cmd[1:]), file=sys.stderr, flush=True)
        subprocess.run(cmd, check=True)


def runs():
    """{strategy paper name: {seed: run}}."""
    out = {}
    for name in CALLS:
        with open(os.path.join(RUNS, f"{name}.json")) as f:
            for r in json.load(f)["runs"]:
                out.setdefault(r["strategy"].upper(), {})[r["seed"]] = r
    return out


def interval(d):
    n = len(d)
    m = sum(d) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1))
    h = T975[n - 1] * sd / math.sqrt(n)
    return m, m - h, m + h


def toy(r, how):
    mc = r["module_curves"]
    e = mc["mean_error"][mc["names"].index("toy")]
    if isinstance(how, int):
        return e[r["curves"]["updates"].index(how)]
    return {"final": e[-1], "mean": sum(e) / len(e), "u10": e[r["curves"]["updates"].index(10)]}[how]


def hand(r):
    mc = r["module_curves"]
    return mc["mean_error"][mc["names"].index("hand")][-1]


def report():
    rs = runs()
    seeds = sorted(rs["SAGG-RANDOM"])
    print(f"| strategy | toy error, mean over the evaluations | toy error at update 10 | toy error at update {UPDATES} | hand error at update {UPDATES} |")
    print("|---|---|---|---|---|")
    for s in NAMES:
        v = [rs[s][k] for k in seeds]
        mean = lambda f: sum(f(r) for r in v) / len(v)
        print(f"| {s} | {mean(lambda r: toy(r, 'mean')):.4f} | {mean(lambda r: toy(r, 'u10')):.4f} | "
              f"{mean(lambda r: toy(r, 'final')):.4f} | {mean(hand):.4f} |")
    print()
    print("Paired differences, MODULAR-RIAC minus each (mean [95 % interval], 20 seeds):")
    print()
    print(f"| against | toy error, mean over the evaluations | toy error at update 10 | toy error at update {UPDATES} | hand error at update {UPDATES} |")
    print("|---|---|---|---|---|")
    for s in ["SAGG-RANDOM", "SAGG-RIAC", "MODULAR-RANDOM"]:
        cells = []
        for f in (lambda r: toy(r, "mean"), lambda r: toy(r, "u10"), lambda r: toy(r, "final"), hand):
            m, lo, hi = interval([f(rs["MODULAR-RIAC"][k]) - f(rs[s][k]) for k in seeds])
            cells.append(f"{m:+.4f} [{lo:+.4f}, {hi:+.4f}]")
        print(f"| {s} | " + " | ".join(cells) + " |")
    print()
    print("The share of the goals in each module over the run (its one window of 100 updates), all seeds:")
    print()
    for s in ["MODULAR-RANDOM", "MODULAR-RIAC"]:
        names = rs[s][seeds[0]]["modules"]["names"]
        tot = [0] * len(names)
        for k in seeds:
            last = rs[s][k]["modules"]["choices"][-1]
            tot = [a + b for a, b in zip(tot, last)]
        n = sum(tot)
        shares = ", ".join(f"{nm} {t / n:.3f}" for nm, t in zip(names, tot))
        print(f"- {s}: {shares}")


VARIANTS = ["split-half", "split-half-z", "nearest-goal", "nearest-goal-abs"]
# Round 2: every goal uniform in the chosen module (`interest_uniform_mix = 1`).
ROUND2 = ["split-half-u", "split-half-z-u", "nearest-goal-u"]
# Round 3: the per-goal progress over its standard error.
ROUND3 = ["nearest-goal-z", "nearest-goal-z-u"]


def variant_flags(v):
    if v.endswith("-u"):
        return ["--module-progress", v[:-2], "--interest-uniform-mix", "1"]
    return ["--module-progress", v]
CHOICE, CONFIRM = range(0, 20), range(20, 40)
RUN = ["--env", "playground", "--strategy", "modular-riac", "--updates", str(UPDATES),
       "--eval-every", "2", "--sm-model", "nn", "--test-bins", "100", "--im-accel", "none"]


def run_variant(v, seed, runs_dir=RUNS, run=RUN, updates=UPDATES):
    """One MODULAR-RIAC run with `--module-progress v`; its goals per module and update."""
    d = os.path.join(runs_dir, v)
    out, counts = os.path.join(d, f"seed{seed}.json"), os.path.join(d, f"seed{seed}-modules.json")
    if os.path.exists(out) and os.path.exists(counts):
        return
    os.makedirs(d, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "trace.jsonl")
        cmd = [BABBLE, "run"] + run + variant_flags(v) + ["--seed", str(seed),
                                                          "--out", out, "--trace", trace]
        subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
        names = json.load(open(out))["modules"]["names"]
        per = [[0] * len(names) for _ in range(updates)]
        with open(trace) as f:
            for line in f:
                s = json.loads(line)
                if "module" in s:
                    per[s["update"]][names.index(s["module"])] += 1
    with open(counts, "w") as f:
        json.dump({"names": names, "per_update": per}, f)
    print(f"{v} seed {seed}", file=sys.stderr, flush=True)


def run_many(pairs):
    with ThreadPoolExecutor(int(JOBS)) as pool:
        list(pool.map(lambda p: run_variant(*p), pairs))


def variants():
    run_many([(v, s) for v in VARIANTS for s in CHOICE])


def round2():
    run_many([(v, s) for v in ROUND2 for s in CHOICE])


def round3():
    run_many([(v, s) for v in ROUND3 for s in CHOICE])


def confirm(v):
    out = os.path.join(RUNS, "confirm-goal.json")
    if not os.path.exists(out):
        cmd = [BABBLE, "compare"] + COMMON + ["--first-seed", str(CONFIRM[0]),
               "--strategies", "sagg-random,modular-random", "--jobs", JOBS, "--out", out]
        subprocess.run(cmd, check=True)
    run_many([(w, s) for w in dict.fromkeys([v, "split-half"]) for s in CONFIRM])


def variant_runs(v, seeds, runs_dir=RUNS):
    """({seed: run}, {seed: goals per update and module}) of a variant, None if missing."""
    d = os.path.join(runs_dir, v)
    try:
        return ({s: json.load(open(os.path.join(d, f"seed{s}.json"))) for s in seeds},
                {s: json.load(open(os.path.join(d, f"seed{s}-modules.json"))) for s in seeds})
    except FileNotFoundError:
        return None


def shares(counts, first, last):
    """The goals per module in updates first..last (1-based, inclusive), the seeds pooled."""
    names = next(iter(counts.values()))["names"]
    tot = [0] * len(names)
    for c in counts.values():
        for u in range(first - 1, last):
            tot = [a + b for a, b in zip(tot, c["per_update"][u])]
    n = sum(tot)
    return dict(zip(names, (t / n for t in tot)))


def baselines(seeds):
    if seeds == CHOICE:
        return runs()
    out = {}
    with open(os.path.join(RUNS, "confirm-goal.json")) as f:
        for r in json.load(f)["runs"]:
            out.setdefault(r["strategy"].upper(), {})[r["seed"]] = r
    return out


def ci(m, lo, hi):
    return f"{m:+.4f} [{lo:+.4f}, {hi:+.4f}]"


def variant_table(vs, seeds):
    base = baselines(seeds)
    ks = list(seeds)
    print(f"| module_progress | toy error, mean over the evaluations | at update 10 | at update {UPDATES} "
          f"| Δ mean toy error vs SAGG-RANDOM | vs MODULAR-RANDOM | hand, update {UPDATES} |")
    print("|---|---|---|---|---|---|---|")
    for name in ["SAGG-RANDOM", "MODULAR-RANDOM"]:
        v = [base[name][k] for k in ks]
        print(f"| ({name}) | {sum(toy(r, 'mean') for r in v) / len(v):.4f} | "
              f"{sum(toy(r, 'u10') for r in v) / len(v):.4f} | {sum(toy(r, 'final') for r in v) / len(v):.4f} "
              f"| | | {sum(hand(r) for r in v) / len(v):.4f} |")
    got = {}
    for vname in vs:
        vr = variant_runs(vname, seeds)
        if vr is None:
            continue
        rs, counts = vr
        got[vname] = (rs, counts)
        v = [rs[k] for k in ks]
        d = [interval([toy(rs[k], "mean") - toy(base[b][k], "mean") for k in ks])
             for b in ["SAGG-RANDOM", "MODULAR-RANDOM"]]
        print(f"| `{vname}` | {sum(toy(r, 'mean') for r in v) / len(v):.4f} | "
              f"{sum(toy(r, 'u10') for r in v) / len(v):.4f} | {sum(toy(r, 'final') for r in v) / len(v):.4f} "
              f"| {ci(*d[0])} | {ci(*d[1])} | {sum(hand(r) for r in v) / len(v):.4f} |")
    print()
    print("The share of the goals in each module (the seeds pooled):")
    print()
    print("| module_progress | updates | hand | toy | distractor-1 | distractor-2 |")
    print("|---|---|---|---|---|---|")
    for vname, (rs, counts) in got.items():
        for a, b in [(1, 10), (31, 40), (1, 40)]:
            sh = shares(counts, a, b)
            print(f"| `{vname}` | {a}–{b} | " + " | ".join(f"{sh[n]:.3f}" for n in
                  ["hand", "toy", "distractor-1", "distractor-2"]) + " |")
    return got


def variants_report(candidates):
    print("Seeds 0-19:")
    print()
    got = variant_table(["split-half"] + candidates, CHOICE)
    # split-half is the stored MODULAR-RIAC: bit for bit.
    if "split-half" in got:
        stored = runs()["MODULAR-RIAC"]
        same = all(got["split-half"][0][k]["module_curves"] == stored[k]["module_curves"]
                   and got["split-half"][0][k]["modules"] == stored[k]["modules"] for k in CHOICE)
        print()
        print(f"split-half reproduces the stored MODULAR-RIAC runs bit for bit: {same}")
    eligible = [v for v in candidates if v in got and shares(got[v][1], 31, 40)["distractor-1"] < 0.25]
    mean = lambda v: sum(toy(got[v][0][k], "mean") for k in CHOICE) / len(CHOICE)
    chosen = min(eligible, key=mean) if eligible else None
    print(f"eligible (distractor-1 share over updates 31-40 < 1/4): {eligible}; chosen: {chosen}")
    if variant_runs(chosen or "", CONFIRM) and os.path.exists(os.path.join(RUNS, "confirm-goal.json")):
        print()
        print("Seeds 20-39 (the confirmation):")
        print()
        got = variant_table(dict.fromkeys([chosen, "split-half"]), CONFIRM)
        base = baselines(CONFIRM)
        rs, counts = got[chosen]
        ok_err = all(interval([toy(rs[k], "mean") - toy(base[b][k], "mean") for k in CONFIRM])[2] < 0
                     for b in ["SAGG-RANDOM", "MODULAR-RANDOM"])
        sh = shares(counts, 31, 40)
        ok_share = sh["distractor-1"] < 1 / 12 and sh["distractor-2"] < 1 / 12
        print()
        print(f"confirmed: toy error below both, intervals excluding 0: {ok_err}; "
              f"each distractor under 1/12 over updates 31-40: {ok_share}")


# The fourth round: the hard toy (docs/modules.md, "A fourth round").
HARD = ["--toy-radius", "0.007", "--toy-x", "0.2", "--test-samples", "2000000"]
R4_UPDATES, R4_EVERY = 100, 5
R4_RUNS = os.path.join(RUNS, "hard")
# Plain EM in the interest models, the default when the round's rule was written and its runs
# made (SQUAREM became the default just after, docs/equivalence.md): rerunning gives them bit for bit.
R4_COMMON = ["--env", "playground", "--updates", str(R4_UPDATES), "--eval-every", str(R4_EVERY),
             "--sm-model", "nn", "--test-bins", "100", "--im-accel", "none"] + HARD
R4_CALLS = {
    "goal": ["--strategies", "sagg-random,modular-random"],
    "sagg-riac": ["--strategies", "sagg-riac", "--reach-cells", "0"],
}
R4_RUN = ["--strategy", "modular-riac"] + R4_COMMON
ROUND4 = ["split-half", "nearest-goal-z-u"]
# The last tenth of the run, and its first.
R4_LAST, R4_FIRST = (R4_UPDATES - R4_UPDATES // 10 + 1, R4_UPDATES), (1, R4_UPDATES // 10)


def r4_compare(seeds, prefix=""):
    os.makedirs(R4_RUNS, exist_ok=True)
    for name, opts in R4_CALLS.items():
        out = os.path.join(R4_RUNS, f"{prefix}{name}.json")
        if os.path.exists(out):
            continue
        cmd = [BABBLE, "compare"] + R4_COMMON + ["--seeds", str(len(seeds)), "--first-seed",
               str(seeds[0])] + opts + ["--jobs", JOBS, "--out", out]
        print(" ".join(cmd[1:]), file=sys.stderr, flush=True)
        subprocess.run(cmd, check=True)


def r4_variants(vs, seeds):
    with ThreadPoolExecutor(int(JOBS)) as pool:
        list(pool.map(lambda p: run_variant(p[0], p[1], R4_RUNS, R4_RUN, R4_UPDATES),
                      [(v, k) for v in vs for k in seeds]))


def round4():
    r4_compare(CHOICE)
    r4_variants(ROUND4, CHOICE)


def round4_confirm(v):
    r4_compare(CONFIRM, "confirm-")
    r4_variants([v], CONFIRM)


def r4_baselines(seeds, prefix=""):
    """{strategy paper name: {seed: run}} of the round's `babble compare` calls."""
    out = {}
    for name in R4_CALLS:
        path = os.path.join(R4_RUNS, f"{prefix}{name}.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for r in json.load(f)["runs"]:
                if r["seed"] in seeds:
                    out.setdefault(r["strategy"].upper(), {})[r["seed"]] = r
    return out


def r4_shares_compare(rs):
    """Module shares over the whole run of `babble compare` runs (their windows of 100 updates)."""
    names = next(iter(rs.values()))["modules"]["names"]
    tot = [0] * len(names)
    for r in rs.values():
        for w in r["modules"]["choices"]:
            tot = [a + b for a, b in zip(tot, w)]
    n = sum(tot)
    return dict(zip(names, (t / n for t in tot)))


def r4_win(rs, counts, base, seeds):
    """The round's targets: (toy error mean below SAGG-RANDOM's and MODULAR-RANDOM's, both paired
    95 % intervals below 0; each distractor's share over the last tenth, seeds pooled, < 1/12)."""
    ok_err = all(interval([toy(rs[k], "mean") - toy(base[b][k], "mean") for k in seeds])[2] < 0
                 for b in ["SAGG-RANDOM", "MODULAR-RANDOM"])
    sh = shares(counts, *R4_LAST)
    return ok_err, sh["distractor-1"] < 1 / 12 and sh["distractor-2"] < 1 / 12


def round4_report(seeds=CHOICE, prefix=""):
    ks = list(seeds)
    base = r4_baselines(seeds, prefix)
    got = {v: variant_runs(v, seeds, R4_RUNS) for v in ROUND4}
    got = {v: g for v, g in got.items() if g is not None}
    mid = R4_UPDATES // 2
    cols = [("mean", "toy error, mean over the evaluations"), (mid, f"at update {mid}"),
            ("final", f"at update {R4_UPDATES}")]
    print(f"Seeds {ks[0]}-{ks[-1]}, the hard toy, {R4_UPDATES} updates evaluated every {R4_EVERY}:")
    print()
    print("| strategy | " + " | ".join(c[1] for c in cols) + f" | hand, update {R4_UPDATES} | toy coverage, update {R4_UPDATES} |")
    print("|---|" + "---|" * (len(cols) + 2))
    rows = [(n, base[n]) for n in ["SAGG-RANDOM", "SAGG-RIAC", "MODULAR-RANDOM"] if n in base]
    rows += [(f"MODULAR-RIAC `{v}`", g[0]) for v, g in got.items()]
    for name, rs in rows:
        v = [rs[k] for k in ks]
        m = lambda f: sum(f(r) for r in v) / len(v)
        cov = lambda r: r["module_curves"]["coverage"][r["module_curves"]["names"].index("toy")][-1]
        print(f"| {name} | " + " | ".join(f"{m(lambda r: toy(r, c[0])):.4f}" for c in cols)
              + f" | {m(hand):.4f} | {m(cov):.3f} |")
    print()
    print("Paired differences, each MODULAR-RIAC variant minus the strategy (mean [95 % t interval]):")
    print()
    print("| variant | against | " + " | ".join(c[1] for c in cols) + " |")
    print("|---|---|" + "---|" * len(cols))
    for v, (rs, _) in got.items():
        for b in ["SAGG-RANDOM", "MODULAR-RANDOM", "SAGG-RIAC"]:
            if b not in base:
                continue
            cells = [ci(*interval([toy(rs[k], c[0]) - toy(base[b][k], c[0]) for k in ks])) for c in cols]
            print(f"| `{v}` | {b} | " + " | ".join(cells) + " |")
    print()
    print("The share of the goals in each module (the seeds pooled):")
    print()
    print("| strategy | updates | hand | toy | distractor-1 | distractor-2 |")
    print("|---|---|---|---|---|---|")
    names = ["hand", "toy", "distractor-1", "distractor-2"]
    if "MODULAR-RANDOM" in base:
        sh = r4_shares_compare(base["MODULAR-RANDOM"])
        print(f"| MODULAR-RANDOM | 1–{R4_UPDATES} | " + " | ".join(f"{sh[n]:.3f}" for n in names) + " |")
    for v, (rs, counts) in got.items():
        for a, b in [R4_FIRST, R4_LAST, (1, R4_UPDATES)]:
            sh = shares(counts, a, b)
            print(f"| `{v}` | {a}–{b} | " + " | ".join(f"{sh[n]:.3f}" for n in names) + " |")
    print()
    for v, (rs, counts) in got.items():
        if "SAGG-RANDOM" in base and "MODULAR-RANDOM" in base:
            ok_err, ok_share = r4_win(rs, counts, base, ks)
            print(f"- `{v}`: toy error mean below SAGG-RANDOM's and MODULAR-RANDOM's, both intervals "
                  f"below 0: {ok_err}; each distractor under 1/12 over updates {R4_LAST[0]}-{R4_LAST[1]}: "
                  f"{ok_share}; the targets met: {ok_err and ok_share}")


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "confirm":
        confirm(sys.argv[2])
    elif cmd == "round4-confirm":
        assert sys.argv[2] in ROUND4, f"one of {ROUND4}"
        round4_confirm(sys.argv[2])
    elif cmd == "round4-report":
        round4_report(CONFIRM if sys.argv[2:] == ["confirm"] else CHOICE,
                      "confirm-" if sys.argv[2:] == ["confirm"] else "")
    else:
        {"run": run, "report": report, "variants": variants, "round2": round2, "round3": round3,
         "variants-report": lambda: variants_report(VARIANTS[1:]),
         "round2-report": lambda: variants_report(ROUND2),
         "round3-report": lambda: variants_report(ROUND3), "round4": round4}[cmd]()
