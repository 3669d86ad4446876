"""Fig. 4 of Moulin-Frier & Oudeyer (2013), the vocal tract's panel: the mean control
error on the test goals against the sensorimotor updates, for the four strategies of
Table I (mean ± one standard deviation over seeds).

    python examples/fig4_vocal.py                      # 10 seeds × 500 updates, fig4_vocal.png
    python examples/fig4_vocal.py --seeds 3 --updates 100 --jobs 2 --out fig4.png
    python examples/fig4_vocal.py --out curves.json    # the curves as JSON (no matplotlib needed)

With matplotlib installed a PNG (or PDF, SVG) is drawn; without it, or with an --out
ending in .json, the summary curves are written as JSON. The runs are `babble.compare`,
the same numbers as `babble compare --env vocal`.
"""
import argparse
import json
import sys

import babble


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--updates", type=int, default=500)
    p.add_argument("--eval-every", type=int, default=10)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--out", default="fig4_vocal.png", help="a .png/.pdf/.svg figure, or .json curves")
    # For quick runs (the tests): smaller lots and test sets than the paper's.
    p.add_argument("--sm-step", type=int, default=None, help="iterations per update (the paper: 400)")
    p.add_argument("--k-sm", type=int, default=None, help="sensorimotor components (the paper: 28)")
    p.add_argument("--test-samples", type=int, default=None)
    a = p.parse_args(argv)

    fields = {k: v for k, v in (("sm_step", a.sm_step), ("k_sm", a.k_sm)) if v is not None}
    record = babble.compare("vocal", seeds=a.seeds, updates=a.updates, eval_every=a.eval_every,
                            jobs=a.jobs, test_samples=a.test_samples, **fields)
    curves = {
        s["strategy"]: {"updates": s["updates"], "error_mean": s["error_mean"], "error_std": s["error_std"]}
        for s in record["summary"]
    }

    plt = None
    if not a.out.endswith(".json"):
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib is not installed: writing the curves as JSON instead", file=sys.stderr)
    if plt is None:
        out = a.out if a.out.endswith(".json") else a.out.rsplit(".", 1)[0] + ".json"
        with open(out, "w") as f:
            json.dump({"env": "vocal", "seeds": a.seeds, "curves": curves}, f, indent=1)
        print(out)
        return out

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for name, c in curves.items():
        lo = [m - s for m, s in zip(c["error_mean"], c["error_std"])]
        hi = [m + s for m, s in zip(c["error_mean"], c["error_std"])]
        ax.plot(c["updates"], c["error_mean"], label=name.upper())
        ax.fill_between(c["updates"], lo, hi, alpha=0.2)
    ax.set_xlabel("sensorimotor updates")
    ax.set_ylabel("mean control error")
    ax.set_title(f"Fig. 4, vocal tract ({a.seeds} seeds)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out)
    print(a.out)
    return a.out


if __name__ == "__main__":
    main()
