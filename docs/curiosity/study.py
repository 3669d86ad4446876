#!/usr/bin/env python3
"""The study of the active strategies (docs/curiosity.md), over `babble compare`.

    python3 docs/curiosity/study.py screen     # every variant, 3 seeds x 300 updates, both environments
    python3 docs/curiosity/study.py screen2    # the second round (combinations of the first's remedies)
    python3 docs/curiosity/study.py confirm V… # the variants V, 10 seeds x 500 updates (seeds 0-9), box x1 and x4
    python3 docs/curiosity/study.py fresh V    # the chosen default on fresh seeds 10-19, box x1 and x4
    python3 docs/curiosity/study.py svg V…     # Fig. 4-style SVGs of the confirmation (random + V)
    python3 docs/curiosity/study.py model [E…] # the model factor: random and default active strategies with nn, 10 seeds x 500 updates, box x1 (env E: default both)
    python3 docs/curiosity/study.py report     # the tables of docs/curiosity.md from the JSON
    python3 docs/curiosity/study.py choose V…  # the protocol's choice: V and random, seeds 0-19 x 500 updates, box x1 and x4
    python3 docs/curiosity/study.py holdout V… # the protocol's confirmation on fresh seeds 20-39, box x1 and x4
    python3 docs/curiosity/study.py choose1 V… # the protocol's choice at box x1 only (the random runs of `choose` reused)
    python3 docs/curiosity/study.py harder [ENV:SCALE…]  # SAGG-RANDOM vs the default SAGG-RIAC on harder tasks (arm15:1 arm:2 vocal:2 arm50:1), seeds 0-19
    python3 docs/curiosity/study.py harder-motor ENV…    # motor babbling on the harder arms (arm15, arm50), seeds 0-19
    python3 docs/curiosity/study.py harder-table         # the harder tasks' table from the stored runs
    python3 docs/curiosity/study.py protocol STAGE V…  # the protocol's table of a stage from the stored runs
    python3 docs/curiosity/study.py equivalence STAGE OLD NEW [MARGIN]  # TOST: NEW within +-MARGIN (default 5 %) of OLD, per measure
    python3 docs/curiosity/study.py equiv V    # a change V of the default, seeds 0-39, box x1, both active strategies (docs/equivalence.md)
    python3 docs/curiosity/study.py equivalence default equiv V  # V against the default's runs of choose + holdout (seeds 0-39)
    python3 docs/curiosity/study.py forget     # Section IV as written with nn against the random strategies with nn (seeds 0-19)

Each `babble compare` call writes docs/curiosity/runs/<stage>-<env>-<variant>-x<scale>.json
(summaries and per-run curves are regenerated bit for bit by the same command). Paired
differences: an active strategy's final error minus its random counterpart's on the same
seeds (they share the bootstrap lot), mean and 95 % t interval.
Standard library only; `BABBLE` names the binary (default target/release/babble).

On a Slurm cluster, `SWEEP=DIR` makes each `babble compare` call a `babble sweep --submit`
into DIR/<stage>-<env>-<variant>-x<scale>/ (one array task per run, at most `SWEEP_SHARDS`
tasks; `SWEEP_ARGS` adds sweep options, e.g. "--partition short --time 1:00:00
--cpus-per-task 2"); run the same command again once the jobs are done and it stores the
merged comparisons in runs/ as a local run would (`babble sweep --status` on a folder
tells what is left).
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RUNS = os.path.join(HERE, "runs")
BABBLE = os.environ.get("BABBLE", os.path.join(ROOT, "target", "release", "babble"))
JOBS = os.environ.get("JOBS", "2")
SWEEP = os.environ.get("SWEEP")
SWEEP_SHARDS = int(os.environ.get("SWEEP_SHARDS", "20"))
SWEEP_ARGS = os.environ.get("SWEEP_ARGS", "").split()

# name -> flags of the active strategies' interest model
VARIANTS = {
    "paper": ["--preset", "paper"],
    "authors-2014": ["--preset", "authors-2014"],
    "abs-cov": ["--preset", "paper", "--progress-weights", "absolute-covariance"],
    "pos-corr": ["--preset", "paper", "--progress-weights", "positive-correlation"],
    "window-end": ["--preset", "paper", "--progress-time", "window-end"],
    "marginal": ["--preset", "paper", "--progress-time", "marginal"],
    "zscore": ["--preset", "paper", "--zscore", "on"],
    "mix30": ["--preset", "paper", "--interest-uniform-mix", "0.3"],
    "tree": ["--interest", "tree"],
    "discretized": ["--interest", "discretized"],
    # second round: the first round's partial remedies combined
    "mix20": ["--preset", "paper", "--interest-uniform-mix", "0.2"],
    "marginal-mix20": ["--preset", "paper", "--progress-time", "marginal", "--interest-uniform-mix", "0.2"],
    "pos-corr-mix20": ["--preset", "paper", "--progress-weights", "positive-correlation", "--interest-uniform-mix", "0.2"],
    "authors-mix20": ["--preset", "authors-2014", "--interest-uniform-mix", "0.2"],
    # the model factor: the random strategies and the default (mix20) with the nearest-neighbour model
    "random-nn": ["--sm-model", "nn"],
    "mix20-nn": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--sm-model", "nn"],
    # the reach gate (docs/explore.md): the competence of a goal far from every reached cell is 0
    "reach25": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "25", "--reach-radius", "1"],
    "reach50": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "50", "--reach-radius", "1"],
    "reach100": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "100", "--reach-radius", "1"],
    "reach50-r0": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "50", "--reach-radius", "0"],
    # the choice space chosen at run time (docs/adaptive.md): ADAPTIVE-RIAC with the default's interest (reach100)
    "adaptive": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "100", "--reach-radius", "1"],
    "reach50-paper": ["--preset", "paper", "--reach-cells", "50", "--reach-radius", "1"],
    # the reach-aware variants of docs/explore.md: the outcome as a reached goal, the competence floor
    "reach100-effect": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "100", "--reach-radius", "1", "--effect-tuples", "on"],
    "effect-mix20": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "0", "--effect-tuples", "on"],
    "floor-mix20": ["--preset", "paper", "--interest-uniform-mix", "0.2", "--reach-cells", "0", "--competence", "nearest-reached"],
    # focusing against forgetting: Section IV as written with a model that forgets nothing
    "paper-nn": ["--preset", "paper", "--sm-model", "nn"],
    "paper-gmm": ["--preset", "paper"],
    # changes that move bits, judged by the equivalence test (docs/equivalence.md): the default plus one flag
    "tol1e-2": ["--im-tol", "0.01"],
    "tol3e-3": ["--im-tol", "0.003"],
    "squarem": ["--im-accel", "squarem"],
    # the sliding-window incremental EM, against the default (SQUAREM): its passes accelerated as the default's
    "sliding": ["--im-accel", "squarem", "--im-refit", "sliding"],
    # the same, its passes also stopped when the choice probabilities move by less than 0.01 (total variation)
    "choice1e-2": ["--im-accel", "squarem", "--im-refit", "sliding", "--im-choice-tol", "0.01"],
}
# The variants that change nothing when X = M (the reach gate gates the sensory part of X):
# their motor runs would be the default's bit for bit, so only SAGG-RIAC is run.
GOAL_ONLY = {"reach25", "reach50", "reach100", "reach50-r0", "reach50-paper",
             "reach100-effect", "effect-mix20", "floor-mix20"}
ROUND1 = ["paper", "authors-2014", "abs-cov", "pos-corr", "window-end", "marginal", "zscore", "mix30", "tree", "discretized"]
ROUND2 = ["mix20", "marginal-mix20", "pos-corr-mix20", "authors-mix20"]
ENVS = ["arm", "vocal"]
# harder tasks (stage `harder`): the arm with more joints, named by their joint count
ENV_ARGS = {"arm15": ["--env", "arm", "--joints", "15"], "arm50": ["--env", "arm", "--joints", "50"]}
# (env, box scale) of the harder tasks, in the order they are run (the cheapest first)
HARDER = [("arm15", 1), ("arm", 2), ("vocal", 2), ("arm50", 1)]
SCALES = [1, 2, 4]
# t quantiles (0.975) for n - 1 degrees of freedom
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
        10: 2.228, 14: 2.145, 19: 2.093, 29: 2.045, 39: 2.023}


def path(stage, env, variant, scale):
    return os.path.join(RUNS, f"{stage}-{env}-{variant}-x{scale}.json")


def variant_flags(variant):
    """A variant's flags. The study's runs were made with plain EM in the interest model (the
    default until SQUAREM passed the equivalence test, docs/equivalence.md), so every variant
    that does not name its EM runs with `--im-accel none`: rerunning the study gives the
    committed runs bit for bit."""
    flags = VARIANTS.get(variant, [])
    return flags if "--im-accel" in flags else flags + ["--im-accel", "none"]


def compare(stage, env, variant, scale, strategies, seeds, first_seed, updates):
    """The stored comparison's path; None while its sweep (SWEEP) is not merged yet."""
    out = path(stage, env, variant, scale)
    if os.path.exists(out):
        return out
    os.makedirs(RUNS, exist_ok=True)
    opts = ENV_ARGS.get(env, ["--env", env]) + ["--seeds", str(seeds), "--first-seed", str(first_seed),
            "--updates", str(updates), "--eval-every", "10",
            "--strategies", ",".join(strategies), "--choice-scale", str(scale)] + variant_flags(variant)
    if SWEEP:
        folder = os.path.join(SWEEP, os.path.basename(out)[:-len(".json")])
        merged = os.path.join(folder, "compare.json")
        if not os.path.exists(merged):
            if os.path.exists(os.path.join(folder, "sweep.json")):
                print(f"{folder}: not merged yet (babble sweep --status {folder})", file=sys.stderr)
            else:
                shards = min(SWEEP_SHARDS, seeds * len(strategies))
                cmd = [BABBLE, "sweep"] + opts + ["--shards", str(shards), "--dir", folder, "--submit"] + SWEEP_ARGS
                print(" ".join(cmd[1:]), file=sys.stderr, flush=True)
                subprocess.run(cmd, check=True)
            return None
        store(merged, out)
        return out
    cmd = [BABBLE, "compare"] + opts + ["--jobs", JOBS, "--out", out + ".tmp"]
    print(" ".join(cmd[1:]), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True)
    store(out + ".tmp", out)
    os.remove(out + ".tmp")
    return out


def store(record, out):
    """Keeps what the tables need: curves' mean error and coverage, the goal stats."""
    rec = json.load(open(record))
    for r in rec["runs"]:
        r["curves"].pop("per_goal", None)
        r.pop("test_goals", None)
    json.dump(rec, open(out, "w"), indent=1, sort_keys=True)


def stage_runs(stage, variants, seeds, first_seed, updates, scales=SCALES):
    for env in ENVS:
        for scale in scales:
            strat = ["sagg-random"] if scale != 1 else ["actuator-random", "sagg-random"]
            compare(stage, env, "random", scale, strat, seeds, first_seed, updates)
            for v in variants:
                strat = ["sagg-riac"] if scale != 1 else ["actuator-riac", "sagg-riac"]
                compare(stage, env, v, scale, strat, seeds, first_seed, updates)


def load(stage, env, variant, scale):
    if stage == "default":
        # the default's runs of the protocol's two stages, seeds 0-39: SAGG-RIAC from `reach100`,
        # ACTUATOR-RIAC from `mix20` (the same bits: the reach gate gates only sensory choices)
        runs = {}
        for st in ("choose", "holdout"):
            runs.update({k: r for k, r in load(st, env, "reach100", scale).items() if k[0] == "sagg-riac"})
            runs.update({k: r for k, r in load(st, env, "mix20", scale).items() if k[0] == "actuator-riac"})
        return runs
    p = path(stage, env, variant, scale)
    if not os.path.exists(p):
        return {}
    return {(r["strategy"], r["seed"]): r for r in json.load(open(p))["runs"]}


def load_variant(stage, env, variant, scale):
    """A variant's runs for a stage's table: `V` is V's runs of that stage; `V@OTHER` is V's runs
    of stage OTHER (e.g. `squarem@equiv`, seeds 0-39), of which the tables keep the seeds the
    stage's random runs have."""
    v, _, other = variant.partition("@")
    return load(other or stage, env, v, scale)


def at(run, updates):
    c = run["curves"]
    for u, e in zip(c["updates"], c["mean_error"]):
        if u == updates:
            return e
    return None


def mean_ci(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, quantile(T975, n - 1) * sd / math.sqrt(n)


def fmt(m, h):
    return f"{m:+.4f} ± {h:.4f}" + (" **" if abs(m) > h else "")


def table(stage, variants, updates):
    lines = []
    for env in ENVS:
        for scale in SCALES:
            base = load(stage, env, "random", scale)
            if not base:
                continue
            lines.append(f"\n#### {env}, goal box ×{scale} ({stage})\n")
            lines.append("| variant | strategy | final error | Δ vs random (95 % CI) | error at 100 | Δ at 100 | coverage | goals reachable | goals x<0 in 1–100 → last 200 |")
            lines.append("|---|---|---|---|---|---|---|---|---|")
            rows = [("random", "actuator-random", None), ("random", "sagg-random", None)]
            for v in variants:
                rows += [(v, "actuator-riac", "actuator-random"), (v, "sagg-riac", "sagg-random")]
            for v, s, ref in rows:
                runs = base if v == "random" else load(stage, env, v, scale)
                mine = {k[1]: r for k, r in runs.items() if k[0] == s}
                if not mine:
                    continue
                seeds = sorted(mine)
                fin = [at(mine[k], updates) for k in seeds]
                e100 = [at(mine[k], 100) for k in seeds]
                cov = [mine[k]["curves"]["coverage"][-1] for k in seeds]
                cells = [v, s.upper(), f"{sum(fin)/len(fin):.4f}"]
                if ref:
                    rb = {k[1]: r for k, r in base.items() if k[0] == ref}
                    d = [at(mine[k], updates) - at(rb[k], updates) for k in seeds if k in rb]
                    d100 = [at(mine[k], 100) - at(rb[k], 100) for k in seeds if k in rb]
                    cells.append(fmt(*mean_ci(d)) if d else "–")
                else:
                    cells.append("–")
                cells.append(f"{sum(e100)/len(e100):.4f}" if None not in e100 else "–")
                cells.append(fmt(*mean_ci(d100)) if ref and d100 and None not in d100 else "–")
                cells.append(f"{sum(cov)/len(cov):.3f}")
                g = [mine[k].get("goals") for k in seeds]
                if all(g):
                    share = sum(sum(x["reachable"]) for x in g) / sum(sum(x["goals"]) for x in g)
                    first = sum(x["first_below_zero"][0] for x in g) / sum(x["goals"][0] for x in g)
                    late = [sum(x["first_below_zero"][-2:]) / max(1, sum(x["goals"][-2:])) for x in g]
                    cells.append(f"{share:.3f}")
                    cells.append(f"{first:.3f} → {sum(late)/len(late):.3f}")
                else:
                    cells += ["–", "–"]
                lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def compact(stage, variants, updates):
    """One row per variant: the paired Δ of the final error against the random counterpart."""
    cols = []
    for env in ENVS:
        cols += [(env, 1, "actuator-riac"), (env, 1, "sagg-riac"), (env, 2, "sagg-riac"), (env, 4, "sagg-riac")]
    head = ["variant"] + [f"{e} ×{sc} {'A' if s.startswith('act') else 'S'}" for e, sc, s in cols]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for v in variants:
        cells = [v]
        for env, scale, s in cols:
            runs, base = load(stage, env, v, scale), load(stage, env, "random", scale)
            ref = s.replace("riac", "random")
            mine = {k[1]: r for k, r in runs.items() if k[0] == s}
            rb = {k[1]: r for k, r in base.items() if k[0] == ref}
            d = [at(mine[k], updates) - at(rb[k], updates) for k in sorted(mine) if k in rb]
            cells.append(fmt(*mean_ci(d)) if d else "–")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def model_table():
    """The model factor: final errors (500 updates, seeds 0-9, box x1) with gmm (the
    confirmation's runs) and nn (stage `model`), and each active strategy's paired difference
    from its random one. Rows whose runs are missing show –."""
    lines = ["| env | box | strategy | gmm error | nn error | gmm: Δ vs random (95 % CI) | nn: Δ vs random (95 % CI) |",
             "|---|---|---|---|---|---|---|"]
    for env in ENVS:
        for scale in (1, 4):
            runs = {"gmm": (load("confirm", env, "random", scale), load("confirm", env, "mix20", scale)),
                    "nn": (load("model", env, "random-nn", scale), load("model", env, "mix20-nn", scale))}
            strats = ["actuator-random", "actuator-riac", "sagg-random", "sagg-riac"] if scale == 1 else ["sagg-random", "sagg-riac"]
            for s in strats:
                cells = [env, f"×{scale}", s.upper()]
                deltas = []
                for m in ("gmm", "nn"):
                    rand, act = runs[m]
                    mine = {k[1]: r for k, r in (act if "riac" in s else rand).items() if k[0] == s}
                    fin = [at(mine[k], 500) for k in sorted(mine)]
                    cells.append(f"{sum(fin)/len(fin):.4f}" if fin else "–")
                    if "riac" in s and mine:
                        ref = s.replace("riac", "random")
                        rb = {k[1]: r for k, r in rand.items() if k[0] == ref}
                        d = [at(mine[k], 500) - at(rb[k], 500) for k in sorted(mine) if k in rb]
                        deltas.append(fmt(*mean_ci(d)) if d else "–")
                    else:
                        deltas.append("–")
                lines.append("| " + " | ".join(cells + deltas) + " |")
    return "\n".join(lines)


# The protocol (docs/curiosity.md, "How claims are tested"): the seed is the unit, a claim is
# a paired difference with its 95 % interval over 20 seeds; variants are chosen on seeds 0-19
# (stage `choose`) and the choice is confirmed once on fresh seeds 20-39 (stage `holdout`).
PROTOCOL = {"choose": (20, 0), "holdout": (20, 20)}
MARGIN = 0.05  # non-inferiority: the interval's upper end below 5 % of the random strategy's error


def protocol_runs(stage, variants, scales):
    seeds, first = PROTOCOL[stage]
    for env in ENVS:
        for scale in scales:
            strat = ["actuator-random", "sagg-random"] if scale == 1 else ["sagg-random"]
            compare(stage, env, "random", scale, strat, seeds, first, 500)
            for v in variants:
                goal_only = v in GOAL_ONLY or scale != 1
                strat = ["sagg-riac"] if goal_only else ["actuator-riac", "sagg-riac"]
                compare(stage, env, v, scale, strat, seeds, first, 500)


def verdict(d, ref):
    """better / worse / not worse / inconclusive, for paired differences d (active - random)
    and the random strategy's mean error ref."""
    m, h = mean_ci(d)
    if m + h < 0:
        return "better"
    if m - h > 0:
        return "worse"
    if m + h < MARGIN * ref:
        return "not worse"
    return "inconclusive"


def pair(runs, base, strategy):
    """The runs of an active `strategy` and of its random counterpart in `base`, by seed."""
    ref = strategy.replace("riac", "random")
    return ({k[1]: r for k, r in runs.items() if k[0] == strategy},
            {k[1]: r for k, r in base.items() if k[0] == ref})


def per_seed(mine, base, f):
    """[f(active run) - f(random run)] over the seeds both have."""
    return [f(mine[k]) - f(base[k]) for k in sorted(mine) if k in base]


def goal_shares(run):
    """(reachable share, x<0 share in updates 1-100, x<0 share in updates 301-500) of a run's goals."""
    g = run.get("goals")
    if not g or not sum(g["goals"]):
        return None
    late_n = sum(g["goals"][3:5])
    return (sum(g["reachable"]) / sum(g["goals"]),
            g["first_below_zero"][0] / max(1, g["goals"][0]),
            sum(g["first_below_zero"][3:5]) / max(1, late_n))


def protocol_table(stage, variants):
    seeds, first = PROTOCOL[stage]
    out = [f"Seeds {first}–{first + seeds - 1}, 500 updates; Δ = active − random on the same seed, "
           f"mean ± 95 % half-interval; verdict: better (interval < 0), worse (> 0), not worse "
           f"(upper end < {MARGIN:.0%} of the random error), else inconclusive.\n",
           "| env | box | variant | strategy | random error | active error | Δ final | verdict | Δ at 100 | verdict at 100 | Δ coverage | goals reachable: active / random (Δ) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for env in ENVS:
        for scale in SCALES:
            base = load(stage, env, "random", scale)
            if not base:
                continue
            for v in variants:
                runs = load_variant(stage, env, v, scale)
                for s in ("actuator-riac", "sagg-riac"):
                    mine, rb = pair(runs, base, s)
                    mine = {k: r for k, r in mine.items() if k in rb}
                    if not mine or not rb:
                        continue
                    e_r = sum(at(rb[k], 500) for k in rb) / len(rb)
                    e_a = sum(at(mine[k], 500) for k in mine) / len(mine)
                    e100 = sum(at(rb[k], 100) for k in rb) / len(rb)
                    d = per_seed(mine, rb, lambda r: at(r, 500))
                    d100 = per_seed(mine, rb, lambda r: at(r, 100))
                    dc = per_seed(mine, rb, lambda r: r["curves"]["coverage"][-1])
                    cells = [env, f"×{scale}", v, s.upper(), f"{e_r:.4f}", f"{e_a:.4f}",
                             fmt(*mean_ci(d)), verdict(d, e_r), fmt(*mean_ci(d100)), verdict(d100, e100),
                             fmt(*mean_ci(dc))]
                    if s == "sagg-riac" and goal_shares(next(iter(mine.values()))):
                        ga = [goal_shares(mine[k])[0] for k in sorted(mine)]
                        gr = [goal_shares(rb[k])[0] for k in sorted(rb)]
                        dg = per_seed(mine, rb, lambda r: goal_shares(r)[0])
                        cells.append(f"{sum(ga)/len(ga):.3f} / {sum(gr)/len(gr):.3f} ({fmt(*mean_ci(dg))})")
                    else:
                        cells.append("–")
                    out.append("| " + " | ".join(cells) + " |")
    # Fig. 2 on the arm: where the goals go, per seed.
    out += ["\nFig. 2 on the arm (box ×1): the share of SAGG-RIAC's goals with x < 0 (behind the base), "
            "per seed: in updates 1–100 minus SAGG-RANDOM's (uniform goals), and its rise from updates "
            "1–100 to 301–500.\n",
            "| variant | x<0 in 1–100: active / random | Δ vs random in 1–100 | x<0 in 301–500 | rise 1–100 → 301–500 | seeds that rise |",
            "|---|---|---|---|---|---|"]
    base = load(stage, "arm", "random", 1)
    rb = {k[1]: r for k, r in base.items() if k[0] == "sagg-random"}
    for v in variants:
        mine = {k[1]: r for k, r in load_variant(stage, "arm", v, 1).items()
                if k[0] == "sagg-riac" and k[1] in rb}
        if not mine or not rb:
            continue
        early = [goal_shares(mine[k])[1] for k in sorted(mine)]
        late = [goal_shares(mine[k])[2] for k in sorted(mine)]
        early_r = [goal_shares(rb[k])[1] for k in sorted(rb)]
        de = per_seed(mine, rb, lambda r: goal_shares(r)[1])
        rise = [b - a for a, b in zip(early, late)]
        out.append(f"| {v} | {sum(early)/len(early):.3f} / {sum(early_r)/len(early_r):.3f} | {fmt(*mean_ci(de))} | "
                   f"{sum(late)/len(late):.3f} | {fmt(*mean_ci(rise))} | {sum(1 for r in rise if r > 0)} of {len(rise)} |")
    return "\n".join(out)


def harder_table(cases=HARDER):
    """SAGG-RIAC (the default) against SAGG-RANDOM on the harder tasks, seeds 0-19, 500 updates."""
    out = ["| task | box | seeds | SAGG-RANDOM error | SAGG-RIAC error | Δ final | verdict | Δ at 100 | verdict at 100 | Δ coverage | goals reachable: active / random (Δ) | ACTUATOR-RANDOM error | SAGG-RIAC − ACTUATOR-RANDOM |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for env, scale in cases:
        mine, rb = pair(load("harder", env, "reach100", scale), load("harder", env, "random", scale), "sagg-riac")
        seeds = sorted(set(mine) & set(rb))
        if not seeds:
            continue
        mine, rb = {k: mine[k] for k in seeds}, {k: rb[k] for k in seeds}
        e_r = sum(at(rb[k], 500) for k in seeds) / len(seeds)
        e_a = sum(at(mine[k], 500) for k in seeds) / len(seeds)
        e100 = sum(at(rb[k], 100) for k in seeds) / len(seeds)
        d = per_seed(mine, rb, lambda r: at(r, 500))
        d100 = per_seed(mine, rb, lambda r: at(r, 100))
        dc = per_seed(mine, rb, lambda r: r["curves"]["coverage"][-1])
        ga = [goal_shares(mine[k])[0] for k in seeds]
        gr = [goal_shares(rb[k])[0] for k in seeds]
        dg = per_seed(mine, rb, lambda r: goal_shares(r)[0])
        task = {"arm15": "arm, 15 joints", "arm50": "arm, 50 joints", "arm": "arm, 7 joints"}.get(env, env)
        # motor babbling beside them: its own runs on the harder arms (`harder-motor`), the
        # choice stage's box x1 runs for the wider boxes (the box is a goal box; motor
        # babbling's M stays the environment's)
        motor = load("harder", env, "motor", 1) or load("choose", env, "random", 1)
        mb = {k[1]: r for k, r in motor.items() if k[0] == "actuator-random"}
        if all(k in mb for k in seeds):
            dm = [at(mine[k], 500) - at(mb[k], 500) for k in seeds]
            motor_cells = f"{sum(at(mb[k], 500) for k in seeds) / len(seeds):.4f} | {fmt(*mean_ci(dm))}"
        else:
            motor_cells = "– | –"
        out.append(f"| {task} | ×{scale} | {seeds[0]}–{seeds[-1]} | {e_r:.4f} | {e_a:.4f} | {fmt(*mean_ci(d))} | {verdict(d, e_r)} | "
                   f"{fmt(*mean_ci(d100))} | {verdict(d100, e100)} | {fmt(*mean_ci(dc))} | "
                   f"{sum(ga)/len(ga):.3f} / {sum(gr)/len(gr):.3f} ({fmt(*mean_ci(dg))}) | {motor_cells} |")
    return "\n".join(out)


def forget_table():
    """Section IV as written, Δ against the random strategies with the same model (seeds 0-19, x1):
    the mixture (stage choose's random runs and confirm+fresh paper runs are not 20 seeds, so the
    mixture's rows come from `paper-gmm` runs when present) and nn."""
    out = ["| env | model | strategy | random error | Section IV error | Δ (95 % CI) | ratio |", "|---|---|---|---|---|---|---|"]
    for env in ENVS:
        for model, rand, act in (("gmm", ("choose", "random"), ("forget", "paper-gmm")), ("nn", ("forget", "random-nn"), ("forget", "paper-nn"))):
            base, runs = load(rand[0], env, rand[1], 1), load(act[0], env, act[1], 1)
            for s in ("actuator-riac", "sagg-riac"):
                mine, rb = pair(runs, base, s)
                if not mine or not rb:
                    continue
                e_r = sum(at(rb[k], 500) for k in mine) / len(mine)
                e_a = sum(at(mine[k], 500) for k in mine) / len(mine)
                d = per_seed(mine, rb, lambda r: at(r, 500))
                out.append(f"| {env} | {model} | {s.upper()} | {e_r:.4f} | {e_a:.4f} | {fmt(*mean_ci(d))} | {e_a / e_r:.2f} |")
    return "\n".join(out)


# t quantiles (0.95, one-sided) for the two one-sided tests of `equivalence`
T95 = {1: 6.314, 2: 2.920, 3: 2.353, 4: 2.132, 5: 2.015, 6: 1.943, 7: 1.895, 8: 1.860, 9: 1.833,
       14: 1.761, 19: 1.729, 29: 1.699, 39: 1.685, 59: 1.671, 79: 1.664}


def quantile(table, df):
    """The t quantile of `table` for df degrees of freedom, or of the nearest smaller df listed
    (a wider interval: the conservative side)."""
    return table[max(k for k in table if k <= df)]


def tost(d, margin):
    """Two one-sided tests on paired differences d (alpha = 0.05 each): (mean, half-width of the
    90 % t interval, whether the interval lies strictly inside +- margin). Needs 2 or more seeds."""
    n = len(d)
    if n < 2:
        raise ValueError("the equivalence test needs at least 2 paired seeds")
    m = sum(d) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1))
    h = quantile(T95, n - 1) * sd / math.sqrt(n)
    return m, h, -margin < m - h and m + h < margin


def equivalence(stage, old, new, margin=0.05, new_stage=None):
    """Two one-sided tests (TOST, alpha = 0.05 each): the change is equivalent on a measure when
    the 90 % interval of the paired difference new - old lies inside +- margin, stated before the
    run: `margin` times old's mean for the errors, absolute 0.01 for coverage and the reachable
    share of goals. Returns the table and whether every measure passed."""
    rows = ["| env | box | strategy | measure | old | new | Δ (90 % CI) | margin | equivalent |", "|---|---|---|---|---|---|---|---|---|"]
    ok = True
    measures = [("final error", lambda r: at(r, 500), None), ("error at 100", lambda r: at(r, 100), None),
                ("coverage", lambda r: r["curves"]["coverage"][-1], 0.01),
                ("goals reachable", lambda r: goal_shares(r)[0] if goal_shares(r) else None, 0.01)]
    for env in ENVS:
        for scale in SCALES:
            a, b = load(stage, env, old, scale), load(new_stage or stage, env, new, scale)
            for s in sorted({k[0] for k in a} & {k[0] for k in b}):
                ra = {k[1]: r for k, r in a.items() if k[0] == s}
                rb = {k[1]: r for k, r in b.items() if k[0] == s}
                seeds = sorted(set(ra) & set(rb))
                for name, f, absolute in measures:
                    if f(ra[seeds[0]]) is None:
                        continue
                    d = [f(rb[k]) - f(ra[k]) for k in seeds]
                    ref = sum(f(ra[k]) for k in seeds) / len(seeds)
                    mg = absolute if absolute is not None else margin * ref
                    m, h, eq = tost(d, mg)
                    ok &= eq
                    rows.append(f"| {env} | ×{scale} | {s.upper()} | {name} | {ref:.4f} | {ref + m:.4f} | {m:+.4f} ± {h:.4f} | ± {mg:.4f} | {'yes' if eq else '**no**'} |")
    return "\n".join(rows), ok


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "report"
    if what == "screen":
        stage_runs("screen", ROUND1, 3, 0, 300)
    elif what == "screen2":
        stage_runs("screen", ROUND2, 3, 0, 300)
    elif what == "confirm":
        stage_runs("confirm", sys.argv[2:], 10, 0, 500, scales=[1, 4])
    elif what == "fresh":
        stage_runs("fresh", sys.argv[2:], 10, 10, 500, scales=[1, 4])
    elif what == "model":
        for env in sys.argv[2:] or ENVS:
            for scale in (1, 4):
                rand = ["sagg-random"] if scale != 1 else ["actuator-random", "sagg-random"]
                act = ["sagg-riac"] if scale != 1 else ["actuator-riac", "sagg-riac"]
                compare("model", env, "random-nn", scale, rand, 10, 0, 500)
                compare("model", env, "mix20-nn", scale, act, 10, 0, 500)
        print(model_table())
    elif what == "harder":
        # harder [ENV:SCALE...]: SAGG-RANDOM against the default SAGG-RIAC on the harder tasks
        # (HARDER, or the ones given), seeds 0-19, 500 updates
        cases = [(a.split(":")[0], int(a.split(":")[1])) for a in sys.argv[2:]] or HARDER
        for env, scale in cases:
            compare("harder", env, "random", scale, ["sagg-random"], 20, 0, 500)
            compare("harder", env, "reach100", scale, ["sagg-riac"], 20, 0, 500)
        print(harder_table(cases))
    elif what == "harder-motor":
        # harder-motor ENV...: motor babbling (ACTUATOR-RANDOM) on the harder arms, seeds 0-19
        for env in sys.argv[2:]:
            compare("harder", env, "motor", 1, ["actuator-random"], 20, 0, 500)
        print(harder_table())
    elif what == "harder-table":
        print(harder_table())
    elif what == "choose1":
        # the protocol's choice with the paper's box only (box x4 left out to save CPU)
        protocol_runs("choose", sys.argv[2:], [1])
        print(protocol_table("choose", sys.argv[2:]))
    elif what in PROTOCOL:
        # choose V... / holdout V...: the protocol's stages (box x1 and x4)
        protocol_runs(what, sys.argv[2:], [1, 4])
        print(protocol_table(what, sys.argv[2:]))
    elif what == "forget":
        # Section IV as written with the mixture and with nn, against the random strategies
        # with the same model, seeds 0-19, box x1 (stage `forget`)
        for env in ENVS:
            compare("forget", env, "random-nn", 1, ["actuator-random", "sagg-random"], 20, 0, 500)
            compare("forget", env, "paper-nn", 1, ["actuator-riac", "sagg-riac"], 20, 0, 500)
        print(forget_table())
    elif what == "equiv":
        # equiv V: the default changed by V, seeds 0-39 x 500 updates, box x1, both active strategies
        for env in ENVS:
            compare("equiv", env, sys.argv[2], 1, ["actuator-riac", "sagg-riac"], 40, 0, 500)
    elif what == "equivalence":
        # equivalence STAGE OLD NEW [MARGIN]: is NEW equivalent to OLD on the stored runs?
        if sys.argv[2] == "default":
            # equivalence default STAGE V [MARGIN]: V's runs of STAGE against the default's seeds 0-39
            table, ok = equivalence("default", "default", sys.argv[4], float(sys.argv[5]) if len(sys.argv) > 5 else 0.10, new_stage=sys.argv[3])
        else:
            table, ok = equivalence(sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5]) if len(sys.argv) > 5 else 0.05)
        print(table)
        print("\nequivalent on every measure" if ok else "\nNOT equivalent on every measure")
        sys.exit(0 if ok else 1)
    elif what == "protocol":
        # protocol STAGE V...: the protocol's table from the stored runs
        print(protocol_table(sys.argv[2], sys.argv[3:]))
    elif what == "svg":
        # Fig. 4-style plots of the confirmation: the random strategies with each variant.
        for env in ENVS:
            for scale in (1, 4):
                for v in sys.argv[2:]:
                    a, b = path("confirm", env, "random", scale), path("confirm", env, v, scale)
                    if os.path.exists(a) and os.path.exists(b):
                        out = os.path.join(HERE, f"fig4-{env}-{v}-x{scale}.svg")
                        subprocess.run([BABBLE, "merge", a, b, "--out", os.devnull, "--svg", out], check=True)
    elif what == "report":
        stages = [("screen", list(VARIANTS), 300)]
        for st in ("confirm", "fresh"):
            vs = sorted({f.split("-", 2)[2].rsplit("-x", 1)[0] for f in os.listdir(RUNS)
                         if f.startswith(st + "-")} - {"random"}) if os.path.isdir(RUNS) else []
            vs = [v for v in VARIANTS if v in vs]
            if vs:
                stages.append((st, vs, 500))
        for st, vs, u in stages:
            print(f"\n### {st}: Δ final error vs the random counterpart (A: ACTUATOR-RIAC − ACTUATOR-RANDOM, S: SAGG-RIAC − SAGG-RANDOM; ** : the 95 % interval excludes 0)\n")
            print(compact(st, vs, u))
        for st, vs, u in stages:
            print(table(st, vs, u))
        if os.path.isdir(RUNS) and any(f.startswith("model-") for f in os.listdir(RUNS)):
            print("\n### the model factor: gmm against nn (box ×1, 10 seeds × 500 updates)\n")
            print(model_table())
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
