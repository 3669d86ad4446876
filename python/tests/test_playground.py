"""The playground (the arm with a toy and two distractors, docs/modules.md) from Python:
the same runs and records as `babble run --env playground` and `babble compare --env
playground`, bit for bit, with the environment's defaults applied as the command line
applies them, and the modules' shares and per-module curves as arrays."""
import json
import subprocess

import numpy as np
import pytest

import babble

SMALL = dict(sm_step=50, test_samples=20000, test_bins=20, test_goals=5)
FLAGS = ["--sm-step", "50", "--test-samples", "20000", "--test-bins", "20", "--test-goals", "5"]


def cli_json(cli, tmp_path, *args):
    out = tmp_path / "out.json"
    subprocess.run([cli, *args, "--out", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())


@pytest.mark.parametrize("strategy,seed", [("modular-riac", 2), ("sagg-riac", 0)])
def test_a_playground_session_is_babble_runs_record(cli, tmp_path, strategy, seed):
    rec = cli_json(cli, tmp_path, "run", "--env", "playground", "--strategy", strategy,
                   "--seed", str(seed), "--updates", "3", "--eval-every", "1", *FLAGS)
    s = babble.Session("playground", strategy=strategy, seed=seed, updates=3, eval_every=1, **SMALL)
    s.run()
    assert s.env_name == "playground"
    assert s.config == rec["config"]
    # The environment's defaults, as the command line applies them.
    assert s.config["sensorimotor"]["model"] == "nn"
    if strategy == "sagg-riac":
        assert s.config["interest"]["reach_cells"] == 0
    c = s.curve()
    assert c["mean_error"].tolist() == rec["curves"]["mean_error"]
    assert c["coverage"].tolist() == rec["curves"]["coverage"]
    assert s.counters() == rec["counters"]
    assert s.test_goals().shape == (5, 2)
    assert s.test_goals().ravel().tolist() == rec["test_goals"]
    mc = s.module_curves()
    assert mc["names"] == rec["module_curves"]["names"] == ["hand", "toy"]
    assert mc["headline"] == "toy"
    assert c["updates"].tolist() == [1, 2, 3]
    assert mc["mean_error"].shape == (2, 3)
    assert mc["mean_error"].tolist() == rec["module_curves"]["mean_error"]
    assert mc["coverage"].tolist() == rec["module_curves"]["coverage"]
    assert mc["mean_error"][1].tolist() == c["mean_error"].tolist(), "the toy's error is the curve"
    m = s.modules()
    if strategy.startswith("modular"):
        assert m["names"] == rec["modules"]["names"]
        assert m["choices"].dtype == np.uint64
        assert m["choices"].tolist() == rec["modules"]["choices"]
        assert m["choices"].sum() > 0
    else:
        assert m is None and "modules" not in rec


def test_what_the_user_gives_is_kept():
    s = babble.Session("playground", strategy="sagg-riac", updates=1, reach_cells=3,
                       sm_model="lwlr", toy_radius=0.05, **SMALL)
    assert s.config["interest"]["reach_cells"] == 3
    assert s.config["sensorimotor"]["model"] == "lwlr"
    assert s.config["playground"]["toy_radius"] == 0.05
    s = babble.Session("playground", strategy="sagg-riac", updates=1,
                       config={"interest": {"reach_cells": 4}}, **SMALL)
    assert s.config["interest"]["reach_cells"] == 4
    assert s.config["sensorimotor"]["model"] == "nn"


def test_the_paper_environments_have_no_modules():
    s = babble.Session("arm", strategy="sagg-riac", updates=1, sm_step=50, k_sm=4,
                       test_samples=20000, test_goals=5)
    s.run()
    assert s.module_curves() is None and s.modules() is None
    with pytest.raises(ValueError, match=r"toy_radius.*no toy"):
        babble.Session("arm", toy_radius=0.05, updates=1)


def test_compare_on_the_playground_is_babble_compares_record(cli, tmp_path):
    want = cli_json(cli, tmp_path, "compare", "--env", "playground", "--seeds", "2",
                    "--updates", "2", "--eval-every", "1", "--strategies",
                    "modular-random,sagg-riac", *FLAGS, "--jobs", "2")
    got = babble.compare("playground", strategies=["modular-random", "sagg-riac"], seeds=2,
                         updates=2, eval_every=1, jobs=2, **SMALL)
    assert [r["strategy"] for r in got["runs"]] == ["modular-random"] * 2 + ["sagg-riac"] * 2
    assert got == want
    assert got["runs"][0]["modules"]["names"][0] == "hand"


def test_the_trace_names_each_goals_module_as_babble_run_trace_does(cli, tmp_path):
    trace = tmp_path / "trace.jsonl"
    cli_json(cli, tmp_path, "run", "--env", "playground", "--strategy", "modular-riac",
             "--seed", "4", "--updates", "2", "--trace", str(trace), *FLAGS)
    lines = [json.loads(l) for l in trace.read_text().splitlines()]
    s = babble.Session("playground", strategy="modular-riac", seed=4, updates=2, trace=True, **SMALL)
    s.run()
    t = s.trace()
    names = s.modules()["names"]
    assert len(lines) == len(t["module"]) == 100
    assert [names[k] if k >= 0 else None for k in t["module"]] == [l.get("module") for l in lines]
    assert (t["module"] >= 0).sum() == s.modules()["choices"].sum() > 0
    # x is in the chosen module's dimensions: a list of one array per iteration.
    assert isinstance(t["x"], list)
    assert [x.tolist() for x in t["x"]] == [l["x"] for l in lines]
    assert [y.tolist() for y in t["y"]] == [l["y"] for l in lines]


def test_the_playground_object_executes_as_the_core_and_drives_a_session():
    p = babble.Playground()
    assert p.motor_bounds.shape == (7, 2) and p.sensory_bounds.shape == (8, 2)
    assert [m["name"] for m in p.modules] == ["hand", "toy", "distractor-1", "distractor-2"]
    assert [m["dims"] for m in p.modules] == [[0, 1], [2, 3], [4, 5], [6, 7]]
    assert [m["controllable"] for m in p.modules] == [True, True, False, False]
    rng = np.random.default_rng(0)
    m = rng.uniform(-np.pi / 3, np.pi / 3, (20000, 7))
    s = p.execute(m)
    assert s.shape == (20000, 8)
    # The hand is the arm's; the toy moves exactly when it is carried, to the hand.
    assert np.array_equal(s[:, :2], babble.Arm(noise_sd=0).execute(m))
    carried = p.carries(m)
    assert carried.dtype == bool and 0 < carried.sum() < 200
    assert np.array_equal(s[carried, 2:4], s[carried, :2])
    assert (s[~carried, 2:4] == [0.0, 0.7]).all()
    assert (s[:, 4:6] == [0.2, -0.5]).all() and (s[:, 6:8] == [-0.3, 0.7]).all()
    one = p.execute(m[0])
    assert one.shape == (8,) and one.tolist() == s[0].tolist()
    assert p.carries(m[0]) is bool(carried[0])
    # As a session's environment it is `env="playground"`, its toy recorded.
    a = babble.Session(p, strategy="sagg-random", seed=1, updates=2, **SMALL)
    b = babble.Session("playground", strategy="sagg-random", seed=1, updates=2, **SMALL)
    a.run()
    b.run()
    assert a.env_name == "playground" and a.config == b.config
    assert a.curve()["mean_error"].tolist() == b.curve()["mean_error"].tolist()
    hard = babble.Playground(toy_radius=0.01, toy_x=0.2)
    assert repr(hard) == "Playground(toy_radius=0.01, toy_x=0.2, toy_y=0.7)"
    s = babble.Session(hard, strategy="sagg-random", updates=1, test_samples=200000,
                       **{k: v for k, v in SMALL.items() if k != "test_samples"})
    assert s.config["playground"] == {"toy_radius": 0.01, "toy_x": 0.2, "toy_y": 0.7}
    with pytest.raises(ValueError, match="toy_radius"):
        babble.Playground(toy_radius=-1)
