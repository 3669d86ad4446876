#!/usr/bin/env python3
"""The study of docs/tool-use.md: model babbling on the Arm-Tool-Toy environment, its rule
applied to the runs that docs/tool-use/runs.sh wrote in docs/tool-use/runs/.

    python3 docs/tool-use/study.py           # the tables of docs/tool-use.md, the rule applied
    python3 docs/tool-use/study.py --json    # the same figures as JSON
    python3 docs/tool-use/beside.py         # babble beside the authors' simulation (docs/tool-use/oracle.json)

Every difference is paired by seed (the runs of two conditions share their seeds), with its
95 % t interval. Standard library only.
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUNS = os.path.join(HERE, "runs")
T975 = {4: 2.776, 19: 2.093}
TOYS = ["toy-1", "toy-2"]
DISTRACTORS = ["cat", "dog"]
# The authors' module choice: ε = 0.2 spread over the 15 modules.
EPS, MODULES = 0.2, 15
MARGIN = 0.05  # rule 2: RMB − AMB's upper end below 5 % of RMB's mean


def load(name):
    path = os.path.join(RUNS, name + ".json")
    with open(path) as f:
        return json.load(f)


def interval(d):
    """Mean and 95 % t interval of the paired differences d."""
    n = len(d)
    m = sum(d) / n
    if n < 2:
        return m, m, m
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1))
    h = T975[n - 1] * sd / math.sqrt(n)
    return m, m - h, m + h


def coverage(run, obj, at=None):
    """The object's exploration at the first checkpoint at or after `at` executions
    (the last checkpoint when `at` is None)."""
    i = run["objects"].index(obj)
    if at is None:
        return run["coverage"][-1][i]
    for c, cov in zip(run["checkpoints"], run["coverage"]):
        if c >= at:
            return cov[i]
    raise ValueError(f"the run stops at {run['checkpoints'][-1]} executions, before {at}")


def by_seed(record):
    return {r["seed"]: r for r in record["runs"]}


def paired(a, b, f):
    """f(b) − f(a) per seed, over the seeds both records ran."""
    ra, rb = by_seed(a), by_seed(b)
    seeds = sorted(set(ra) & set(rb))
    return [f(rb[s]) - f(ra[s]) for s in seeds]


def shares(run, names, windows=10, goals_only=True, first=0):
    """The share of the episodes of windows `first` … `windows` − 1 (of 1,000 executions
    each; the first ten by default) that chose one of `names`: among the episodes with a
    goal, or among every episode."""
    mods = run["modules"]
    pick = [mods.index(n) for n in names]
    rand = mods.index("random")
    num = den = 0
    for w in run["choices"][first:windows]:
        num += sum(w[k] for k in pick)
        den += sum(w) - (w[rand] if goals_only else 0)
    return num / den if den else 0.0


def statics(run):
    return [m for m in run["modules"] if m.startswith("static") or m in
            ("magnet-2", "magnet-3", "scratch-2", "scratch-3")]


def fmt(m, lo, hi, digits=4):
    return f"{m:+.{digits}f} [{lo:+.{digits}f}, {hi:+.{digits}f}]"


def mean(xs):
    return sum(xs) / len(xs)


def figures():
    amb, rmb, motor = load("amb-both-20"), load("rmb-both-20"), load("motor-both-20")
    fc, frgb = load("fc-both-20"), load("frgb-both-20")
    out = {"rules": {}, "coverage": {}, "shares": {}}
    # Rule 1: FRGB − AMB at 20,000 and motor − AMB at 100,000, on each toy: below 0.
    r1 = {}
    for toy in TOYS:
        r1[f"frgb-amb-{toy}@20000"] = interval(paired(amb, frgb, lambda r: coverage(r, toy, 20000)))
        r1[f"motor-amb-{toy}@100000"] = interval(paired(amb, motor, lambda r: coverage(r, toy)))
    out["rules"]["1"] = {"figures": r1, "holds": all(v[2] < 0 for v in r1.values())}
    # Rule 2: RMB − AMB's upper end below 5 % of RMB's mean, on each toy at 100,000.
    r2 = {}
    ok2 = True
    for toy in TOYS:
        d = interval(paired(amb, rmb, lambda r: coverage(r, toy)))
        rmb_mean = mean([coverage(r, toy) for r in rmb["runs"]])
        r2[toy] = {"rmb-amb": d, "rmb_mean": rmb_mean}
        ok2 = ok2 and d[2] < MARGIN * rmb_mean
    out["rules"]["2"] = {"figures": r2, "holds": ok2}
    # Beyond the rule: the same differences on the tools.
    out["tools"] = {}
    for stick in ["stick-1", "stick-2"]:
        out["tools"][f"frgb-amb-{stick}@20000"] = interval(paired(amb, frgb, lambda r: coverage(r, stick, 20000)))
        out["tools"][f"rmb-amb-{stick}@100000"] = interval(paired(amb, rmb, lambda r: coverage(r, stick)))
        out["tools"][f"fc-amb-{stick}@100000"] = interval(paired(amb, fc, lambda r: coverage(r, stick)))
        out["tools"][f"motor-amb-{stick}@100000"] = interval(paired(amb, motor, lambda r: coverage(r, stick)))
    for toy in TOYS:
        out["tools"][f"fc-amb-{toy}@100000"] = interval(paired(amb, fc, lambda r: coverage(r, toy)))
    # Rule 3: AMB's goal episodes in the first 10,000 executions.
    cat_dog = [shares(r, DISTRACTORS) for r in amb["runs"]]
    static = [shares(r, statics(r)) for r in amb["runs"]]
    floor_cd = 1.5 * 2 * EPS / MODULES
    floor_st = 8 * EPS / MODULES + 0.01
    r3 = {"cat+dog": interval(cat_dog), "cat+dog_target": floor_cd,
          "static": interval(static), "static_target": floor_st,
          "cat+dog_all_episodes": interval([shares(r, DISTRACTORS, goals_only=False)
                                            for r in amb["runs"]])}
    # Not in the rule (added after its runs, reported as such): the shares from 10,000 on.
    r3["cat+dog_after_10k"] = interval([shares(r, DISTRACTORS, first=10, windows=None)
                                        for r in amb["runs"]])
    r3["static_after_10k"] = interval([shares(r, statics(r), first=10, windows=None)
                                       for r in amb["runs"]])
    r3["cat+dog_by_window"] = [mean([shares(r, DISTRACTORS, first=w, windows=w + 1)
                                     for r in amb["runs"]]) for w in range(10)]
    out["rules"]["3"] = {"figures": r3,
                         "holds": r3["cat+dog"][0] <= floor_cd and r3["static"][0] <= floor_st}
    # The tables: every object's exploration per condition, means over the seeds.
    conds = {"AMB": amb, "RMB": rmb, "FC": fc, "motor": motor, "FRGB": frgb}
    objects = amb["runs"][0]["objects"]
    for at in (10000, 20000, 100000):
        row = {}
        for name, rec in conds.items():
            if rec["runs"][0]["checkpoints"][-1] < at:
                continue
            row[name] = {o: mean([coverage(r, o, at) for r in rec["runs"]]) for o in objects}
        out["coverage"][str(at)] = row
    # Toy-moving runs: how many seeds moved each toy at all (more than its one start cell).
    out["toy_seeds"] = {name: {toy: sum(coverage(r, toy) > 0.00015 for r in rec["runs"])
                               for toy in TOYS} for name, rec in conds.items()}
    mods = amb["runs"][0]["modules"]
    out["shares"]["AMB first 10k"] = {m: mean([shares(r, [m]) for r in amb["runs"]])
                                      for m in mods if m != "random"}
    out["seeds"] = len(amb["runs"])
    # Without distractors (the same seeds): does AMB explore the toys more when nothing
    # distracts it? (with − without, per seed, at 100,000).
    if os.path.exists(os.path.join(RUNS, "amb-none-20.json")):
        none = {"AMB": load("amb-none-20")}
        if os.path.exists(os.path.join(RUNS, "rmb-none-20.json")):
            none["RMB"] = load("rmb-none-20")
        with_ = {"AMB": amb, "RMB": rmb}
        out["distractors"] = {
            name: {o: {"none": mean([coverage(r, o) for r in rec["runs"]]),
                       "both-none": interval(paired(rec, with_[name], lambda r: coverage(r, o)))}
                   for o in ["stick-1", "stick-2"] + TOYS}
            for name, rec in none.items()}
        if "RMB" in none:
            out["none_rmb_amb"] = {o: interval(paired(none["AMB"], none["RMB"], lambda r: coverage(r, o)))
                                   for o in ["stick-1", "stick-2"] + TOYS}
            # What the distractors cost AMB minus what they cost RMB, per seed (not in the rule).
            def cost(both, without, o):
                b, w = by_seed(both), by_seed(without)
                return {s: coverage(b[s], o) - coverage(w[s], o) for s in b if s in w}
            out["distractor_cost"] = {}
            for o in ["stick-1", "stick-2"] + TOYS:
                ca, cr = cost(amb, none["AMB"], o), cost(rmb, none["RMB"], o)
                out["distractor_cost"][o] = interval([ca[s] - cr[s] for s in sorted(ca) if s in cr])
    return out


def report(out):
    lines = [f"Seeds 20–39 ({out['seeds']} runs per condition), distractors `both`."]
    r = out["rules"]
    lines.append("")
    lines.append("| rule | difference | mean [95 % interval] | holds |")
    lines.append("|---|---|---|---|")
    for k, v in r["1"]["figures"].items():
        lines.append(f"| 1 | {k} | {fmt(*v, digits=5)} | {'yes' if v[2] < 0 else 'no'} |")
    for toy, v in r["2"]["figures"].items():
        lines.append(f"| 2 | RMB − AMB, {toy} @100000 (5 % of RMB: {MARGIN * v['rmb_mean']:.5f}) "
                     f"| {fmt(*v['rmb-amb'], digits=5)} | {'yes' if v['rmb-amb'][2] < MARGIN * v['rmb_mean'] else 'no'} |")
    f3 = r["3"]["figures"]
    lines.append(f"| 3 | AMB's goals on the cat and the dog, first 10,000 (target ≤ {f3['cat+dog_target']:.3f}) "
                 f"| {f3['cat+dog'][0]:.3f} [{f3['cat+dog'][1]:.3f}, {f3['cat+dog'][2]:.3f}] "
                 f"| {'yes' if f3['cat+dog'][0] <= f3['cat+dog_target'] else 'no'} |")
    lines.append(f"| 3 | AMB's goals on the 8 static objects, first 10,000 (target ≤ {f3['static_target']:.3f}) "
                 f"| {f3['static'][0]:.3f} [{f3['static'][1]:.3f}, {f3['static'][2]:.3f}] "
                 f"| {'yes' if f3['static'][0] <= f3['static_target'] else 'no'} |")
    lines.append("")
    lines.append("Beyond the rule, the same paired differences on the tools (and FC on the toys): " + "; ".join(
        f"{k} {fmt(*v)}" for k, v in out["tools"].items()) + ".")
    lines.append("")
    lines.append("Not in the rule (read after the runs): AMB's goals from 10,000 executions to the end: "
                 f"the cat and the dog {f3['cat+dog_after_10k'][0]:.3f} [{f3['cat+dog_after_10k'][1]:.3f}, "
                 f"{f3['cat+dog_after_10k'][2]:.3f}], the static objects {f3['static_after_10k'][0]:.3f} "
                 f"[{f3['static_after_10k'][1]:.3f}, {f3['static_after_10k'][2]:.3f}]; the cat's and the "
                 "dog's share per 1,000 executions over the first 10,000: "
                 + ", ".join(f"{x:.3f}" for x in f3["cat+dog_by_window"]) + ".")
    for at, row in out["coverage"].items():
        lines.append("")
        lines.append(f"Exploration at {int(at):,} executions (share of grid cells, mean over the seeds):")
        lines.append("")
        objs = ["hand", "stick-1", "stick-2", "toy-1", "toy-2", "cat", "dog"]
        lines.append("| condition | " + " | ".join(objs) + " |")
        lines.append("|---|" + "---|" * len(objs))
        for name, cov in row.items():
            lines.append(f"| {name} | " + " | ".join(f"{cov[o]:.4f}" for o in objs) + " |")
    lines.append("")
    lines.append("Seeds on which a toy moved at all (of " + str(out["seeds"]) + "): " + "; ".join(
        f"{n} {v['toy-1']}/{v['toy-2']}" for n, v in out["toy_seeds"].items()))
    for name, objs in out.get("distractors", {}).items():
        lines.append("")
        lines.append(f"{name} without distractors (`none`, seeds 20–39) at 100,000: " + "; ".join(
            f"{o} {v['none']:.4f}, with − without {fmt(*v['both-none'])}" for o, v in objs.items()))
    if "none_rmb_amb" in out:
        lines.append("")
        lines.append("Without distractors, RMB − AMB at 100,000: " + "; ".join(
            f"{o} {fmt(*v)}" for o, v in out["none_rmb_amb"].items()))
    if "distractor_cost" in out:
        lines.append("")
        lines.append("What the distractors cost AMB minus what they cost RMB ((AMB both − none) − (RMB both − none), "
                     "per seed, at 100,000; above 0: AMB loses less): " + "; ".join(
                         f"{o} {fmt(*v)}" for o, v in out["distractor_cost"].items()))
    lines.append("")
    lines.append("AMB's goal episodes per module, first 10,000 executions (mean share): " + ", ".join(
        f"{m} {s:.3f}" for m, s in out["shares"]["AMB first 10k"].items()))
    return "\n".join(lines)


if __name__ == "__main__":
    o = figures()
    print(json.dumps(o, indent=1) if "--json" in sys.argv else report(o))
