"""The playground (docs/modules.md): the arm with a toy and two distractors. Which module
MODULAR-RIAC chooses its goals in, update by update, beside MODULAR-RANDOM, and the toy's
control error of each.

    python examples/playground_modules.py                    # 40 updates, seed 0, playground_modules.png
    python examples/playground_modules.py --seed 3 --updates 100 --out shares.svg
    python examples/playground_modules.py --out shares.json  # the shares and the curves as JSON

With matplotlib installed a figure is drawn (the goals per module as stacked shares, one
panel per strategy, and the toy's error); without it, or with an --out ending in .json,
the numbers are written as JSON. The runs are `babble.Session("playground", ...)`, the same
numbers as `babble run --env playground`.
"""
import argparse
import json
import sys

import numpy as np

import babble

STRATEGIES = ("modular-riac", "modular-random")


def shares_per_update(session):
    """The share of each module among the goals of each lot: an (updates, modules) array, row
    u for the iterations that led to update u + 1 (all zeros for a lot without goals)."""
    t = session.trace()
    names = session.modules()["names"]
    goal = t["module"] >= 0
    counts = np.zeros((session.updates, len(names)))
    np.add.at(counts, (t["update"][goal], t["module"][goal]), 1)
    totals = counts.sum(axis=1, keepdims=True)
    return names, np.divide(counts, totals, out=np.zeros_like(counts), where=totals > 0)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--updates", type=int, default=40)
    p.add_argument("--eval-every", type=int, default=2)
    p.add_argument("--out", default="playground_modules.png", help="a .png/.pdf/.svg figure, or .json")
    # For quick runs (the tests): smaller lots and test sets than the study's.
    p.add_argument("--sm-step", type=int, default=None, help="iterations per update (400)")
    p.add_argument("--test-samples", type=int, default=None)
    a = p.parse_args(argv)

    fields = {"sm_step": a.sm_step} if a.sm_step is not None else {}
    runs = {}
    for strategy in STRATEGIES:
        s = babble.Session("playground", strategy=strategy, seed=a.seed, updates=a.updates,
                           eval_every=a.eval_every, test_samples=a.test_samples, trace=True,
                           **fields)
        s.run()
        names, shares = shares_per_update(s)
        c = s.curve()
        runs[strategy] = {
            "shares": shares.tolist(),
            "updates": c["updates"].tolist(),
            "toy_error": c["mean_error"].tolist(),
        }

    plt = None
    if not a.out.endswith(".json"):
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: writing the numbers as JSON instead", file=sys.stderr)
    if plt is None:
        out = a.out if a.out.endswith(".json") else a.out.rsplit(".", 1)[0] + ".json"
        with open(out, "w") as f:
            json.dump({"env": "playground", "seed": a.seed, "modules": names, "runs": runs}, f,
                      indent=1)
        print(out)
        return out

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, strategy in zip(axes, STRATEGIES):
        shares = np.array(runs[strategy]["shares"])
        ax.stackplot(np.arange(1, len(shares) + 1), shares.T, labels=names)
        ax.set_title(f"{strategy.upper()}: goals per module")
        ax.set_xlabel("sensorimotor update")
        ax.set_ylim(0, 1)
    axes[0].set_ylabel("share of the lot's goals")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(names), fontsize="small")
    for strategy in STRATEGIES:
        axes[2].plot(runs[strategy]["updates"], runs[strategy]["toy_error"], label=strategy.upper())
    axes[2].set_title("the toy's control error")
    axes[2].set_xlabel("sensorimotor update")
    axes[2].legend()
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(a.out)
    print(a.out)
    return a.out


if __name__ == "__main__":
    main()
