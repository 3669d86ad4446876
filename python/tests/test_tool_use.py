"""Model babbling on the Arm-Tool-Toy environment from Python: `babble.ModelBabbling` and
`Session("tool-use", …)` give `babble model-babbling`'s record bit for bit, however the run
is cut, and refuse bad input by name."""
import json
import subprocess

import numpy as np
import pytest

import babble


def cli_run(cli, tmp_path, strategy, seed, iterations, distractors="both"):
    out = tmp_path / f"{strategy}-{seed}.json"
    subprocess.run([cli, "model-babbling", "--condition", strategy, "--seed", str(seed),
                    "--iterations", str(iterations), "--distractors", distractors,
                    "--out", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())


@pytest.mark.parametrize("strategy", ["modular-riac", "modular-random", "fixed-curriculum"])
def test_a_session_of_tool_use_is_babble_model_babbling(cli, tmp_path, strategy):
    s = babble.Session("tool-use", strategy, seed=3, iterations=3000)
    assert isinstance(s, babble.ModelBabbling)
    s.run()
    assert s.is_finished and s.executed >= 3000
    want = cli_run(cli, tmp_path, strategy, 3, 3000)
    assert s.record() == want["runs"][0]
    assert s.config() == want["config"]


def test_episode_by_episode_is_the_same_run():
    a = babble.ModelBabbling("modular-riac", seed=5, iterations=2000, distractors="random")
    a.run()
    b = babble.ModelBabbling("modular-riac", seed=5, iterations=2000, distractors="random")
    executed = 0
    goals = 0
    while not b.is_finished:
        e = b.episode()
        assert e["commands"].shape[1] == 20
        executed += e["commands"].shape[0]
        if e["module"] is not None:
            goals += 1
            assert e["commands"].shape[0] == 5  # 4 noisy tries and the noiseless one
    assert executed == b.executed
    assert a.record() == b.record()
    m = b.modules()
    assert m["names"][-1] == "random"
    assert m["choices"][:, :-1].sum() == goals
    assert m["interests"].shape == (len(m["checkpoints"]), len(m["names"]) - 1)
    assert np.all(m["interests"] >= 0)


def test_module_curves_are_each_objects_exploration():
    s = babble.ModelBabbling("actuator-random", seed=1, iterations=3000)
    s.run()
    c = s.module_curves()
    assert c["names"][:3] == ["hand", "stick-1", "stick-2"]
    assert c["coverage"].shape == (len(c["names"]), len(c["checkpoints"]))
    cat = c["names"].index("cat")
    static = c["names"].index("static-1")
    # The cat walks whatever the arm does; a static object never leaves its cell.
    assert c["coverage"][cat, -1] > 10 * c["coverage"][static, -1]
    assert np.all(np.diff(c["coverage"], axis=1) >= 0)
    r = s.record()
    assert c["coverage"][:, -1].tolist() == r["coverage"][-1]


def test_a_run_can_go_on_past_its_configured_length():
    s = babble.ModelBabbling("modular-random", seed=0, iterations=500)
    s.run(200)
    assert 200 <= s.executed < 210 and not s.is_finished
    s.run()
    assert s.is_finished


def test_bad_input_is_refused_by_name():
    with pytest.raises(ValueError, match="strategy"):
        babble.ModelBabbling("sagg-riac")
    with pytest.raises(ValueError, match="distractors"):
        babble.ModelBabbling(distractors="mice")
    with pytest.raises(ValueError, match="explore_nois"):
        babble.ModelBabbling(explore_noize=0.1)
    with pytest.raises(ValueError, match="iterations"):
        babble.ModelBabbling(iterations=-1)
    with pytest.raises(ValueError, match="iterations"):
        babble.Session("tool-use", "modular-riac", 0, 500)
    with pytest.raises(ValueError, match="test_bins"):
        babble.Session("tool-use", test_bins=10)
    with pytest.raises(ValueError, match="curriculum"):
        babble.ModelBabbling("fixed-curriculum", curriculum=["hand", "kite"])
    # The other environments are unchanged.
    assert type(babble.Session("arm", "sagg-random", updates=1)).__name__ == "Session"
