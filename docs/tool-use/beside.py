#!/usr/bin/env python3
"""babble beside the authors' own simulation (docs/tool-use.md, "Beside the authors'
simulation"): the figures of their runs in docs/tool-use/oracle.json (numbers only: their code
ran outside this repository, the commands are in docs/tool-use.md) against babble's runs of
the same conditions and seeds in docs/tool-use/runs/*-both-0.json.

    python3 docs/tool-use/beside.py        # the table of docs/tool-use.md
    python3 docs/tool-use/beside.py --json

For each condition, object and checkpoint: the authors' 5 seeds (their mean and range) and
babble's 5 seeds (mean and range), and whether babble's mean lies inside the authors' range.
Standard library only.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import study  # noqa: E402

ORACLE = os.path.join(HERE, "oracle.json")
# The authors' names → babble's.
CONDITIONS = {"AMB": "amb", "RMB": "rmb", "FRGB": "frgb", "motor": "motor", "FC": "fc"}
OBJECTS = ["hand", "stick-1", "stick-2", "toy-1", "toy-2", "cat", "dog"]


def load_oracle():
    with open(ORACLE) as f:
        return json.load(f)


def ours(cond, obj, at, seeds):
    """babble's runs of the condition on `seeds`, at `at` executions. A curriculum's phases
    are fifths of its run: beside the authors' 20,000-long runs, ours of 20,000."""
    name = "fc20k-both-0" if cond == "FC" and at <= 20000 else f"{CONDITIONS[cond]}-both-0"
    runs = study.by_seed(study.load(name))
    return [study.coverage(runs[s], obj, at) for s in seeds]


def figures():
    o = load_oracle()
    out = []
    for cond, runs in o["exploration"].items():
        for at, per_obj in runs.items():
            for obj in OBJECTS:
                theirs = per_obj.get(obj)
                if theirs is None:
                    continue
                try:
                    mine = ours(cond, obj, int(at), o["seeds_at"][cond][at])
                except (ValueError, FileNotFoundError):
                    continue
                m = study.mean(mine)
                out.append({"condition": cond, "at": int(at), "object": obj,
                            "seeds": o["seeds_at"][cond][at],
                            "theirs": theirs, "ours": mine,
                            "inside": min(theirs) <= m <= max(theirs)})
    shares = {}
    if "amb_shares" in o:
        amb = study.load("amb-both-0")
        shares = {"theirs": o["amb_shares"],
                  "ours": [[study.shares(r, study.DISTRACTORS, first=w, windows=w + 1)
                            for w in range(len(o["amb_shares"][0]))] for r in amb["runs"]]}
    return {"rows": out, "shares": shares}


def report(f):
    lines = ["| condition | executions | seeds | object | authors: mean [range] | babble: mean [range] | babble's mean inside |",
             "|---|---|---|---|---|---|---|"]
    for r in f["rows"]:
        t, b = r["theirs"], r["ours"]
        seeds = f"{r['seeds'][0]}–{r['seeds'][-1]}"
        lines.append(f"| {r['condition']} | {r['at']:,} | {seeds} | {r['object']} | {study.mean(t):.4f} "
                     f"[{min(t):.4f}, {max(t):.4f}] | {study.mean(b):.4f} [{min(b):.4f}, {max(b):.4f}] "
                     f"| {'yes' if r['inside'] else 'no'} |")
    s = f["shares"]
    if s:
        lines.append("")
        lines.append("AMB's goals on the cat and the dog per 1,000 executions (mean over 5 seeds), "
                     "the authors' / babble's: " + ", ".join(
                         f"{study.mean(a):.3f} / {study.mean(b):.3f}" for a, b in
                         zip(zip(*s["theirs"]), zip(*s["ours"]))))
    return "\n".join(lines)


if __name__ == "__main__":
    f = figures()
    print(json.dumps(f, indent=1) if "--json" in sys.argv else report(f))
