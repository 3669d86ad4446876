"""`babble.paired` is the core's paired difference (`babble::experiment::paired`), and the
study scripts of docs/ compute the same interval: the mean of a − b seed by seed over the
seeds both have, with its 95 % t interval."""
import importlib.util
import math
import random

import pytest

import babble
from conftest import ROOT


def load(path, name):
    spec = importlib.util.spec_from_file_location(name, ROOT / path)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def interval_of(path):
    """The script's interval of paired differences, as (mean, low, high)."""
    study = load(path, "study_" + path.split("/")[1].replace("-", "_"))
    if hasattr(study, "interval"):
        return study.interval

    def from_mean_ci(d):
        m, h = study.mean_ci(d)
        return m, m - h, m + h
    return from_mean_ci


@pytest.mark.parametrize("path,n", [("docs/tool-use/study.py", 5), ("docs/tool-use/study.py", 20),
                                    ("docs/modules/study.py", 20), ("docs/curiosity/study.py", 10),
                                    ("docs/curiosity/study.py", 20), ("docs/curiosity/study.py", 40)])
def test_the_study_scripts_interval_is_the_cores(path, n):
    interval = interval_of(path)
    rng = random.Random(n)
    a = {s: rng.gauss(0.05, 0.01) for s in range(20, 20 + n)}
    b = {s: rng.gauss(0.06, 0.01) for s in range(20, 20 + n)}
    core = babble.paired(a, b)
    m, lo, hi = interval([a[s] - b[s] for s in sorted(a)])
    assert core["n"] == n
    assert math.isclose(core["mean"], m, rel_tol=1e-12)
    # The tables print t to 3 decimals (t(39) = 2.023 in docs/curiosity/study.py, 2.0227 here).
    assert math.isclose(core["half"], hi - m, rel_tol=3e-4)
    assert math.isclose(core["half"], m - lo, rel_tol=3e-4)
    assert math.isclose(core["low"], core["mean"] - core["half"], rel_tol=1e-12)


def test_pairs_by_seed_and_says_the_verdict():
    r = babble.paired({1: 1.0, 2: 1.1, 3: 1.3, 9: 100.0}, {3: 0.0, 2: 0.0, 1: 0.0})
    assert r["n"] == 3 and math.isclose(r["mean"], 3.4 / 3)
    assert r["verdict"] == "above"
    assert babble.paired({1: 0.0, 2: 0.0}, {1: 1.0, 2: 1.1})["verdict"] == "below"
    assert babble.paired({1: 1.0, 2: -1.0, 3: 0.5}, {1: 0, 2: 0, 3: 0})["verdict"] == "includes 0"
    assert babble.paired({1: 1.0}, {1: 0.0})["verdict"] == "too few"
    # Beyond the table: t with 39 degrees of freedom is 2.0227.
    r = babble.paired({s: float(s % 3) for s in range(40)}, {s: 0.0 for s in range(40)})
    assert math.isclose(r["half"], 2.0227 * r["sd"] / math.sqrt(40), rel_tol=1e-4)
