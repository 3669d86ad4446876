"""babble.compare gives the record of `babble compare` with the same arguments: the
same runs, the same summary, number for number."""
import json
import subprocess

import pytest

import babble


def test_compare_is_babble_compares_record(cli, tmp_path):
    out = tmp_path / "compare.json"
    subprocess.run(
        [cli, "compare", "--env", "vocal", "--seeds", "2", "--first-seed", "5", "--updates", "3",
         "--eval-every", "1", "--strategies", "sagg-riac,actuator-random", "--sm-step", "50",
         "--k-sm", "4", "--test-samples", "20000", "--test-goals", "20", "--jobs", "2",
         "--out", str(out)],
        check=True, capture_output=True,
    )
    want = json.loads(out.read_text())
    got = babble.compare("vocal", strategies=["sagg-riac", "actuator-random"], seeds=2, first_seed=5,
                         updates=3, eval_every=1, sm_step=50, k_sm=4, test_samples=20000,
                         test_goals=20, jobs=2)
    assert [(r["strategy"], r["seed"]) for r in got["runs"]] == [
        ("sagg-riac", 5), ("sagg-riac", 6), ("actuator-random", 5), ("actuator-random", 6)]
    assert got == want


def test_compare_on_a_smaller_arm_is_babble_compare_joints(cli, tmp_path):
    out = tmp_path / "compare.json"
    subprocess.run(
        [cli, "compare", "--env", "arm", "--joints", "3", "--seeds", "1", "--updates", "2",
         "--strategies", "sagg-random", "--sm-step", "50", "--k-sm", "4", "--test-samples",
         "20000", "--test-goals", "20", "--out", str(out)],
        check=True, capture_output=True,
    )
    got = babble.compare("arm", joints=3, strategies=["sagg-random"], seeds=1, updates=2,
                         sm_step=50, k_sm=4, test_samples=20000, test_goals=20)
    assert got["joints"] == 3 and got == json.loads(out.read_text())


def test_compare_refuses_bad_arguments():
    with pytest.raises(ValueError, match="`seeds` is 0"):
        babble.compare("arm", seeds=0)
    with pytest.raises(ValueError, match="strategy"):
        babble.compare("arm", strategies=["curious"])
    with pytest.raises(ValueError, match="did you mean `k_sm`"):
        babble.compare("arm", k_smm=2)
    with pytest.raises(ValueError, match="`joints` is for the arm only"):
        babble.compare("vocal", joints=3)
    with pytest.raises(ValueError, match="`joints`.*n_joints"):
        babble.compare("arm", joints=0)


def test_a_model_babbling_environment_is_refused_with_where_it_runs():
    with pytest.raises(ValueError, match=r'`tool-use` is run by model babbling.*Session\("tool-use"'):
        babble.compare("tool-use", seeds=1, updates=1)
