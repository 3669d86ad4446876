"""Sessions: the same seed gives the command line's curve bit for bit, a run is the
same however it is cut into calls, and the configuration is read as `babble run`
reads it (unknown keys refused with the core's hint)."""
import json
import subprocess

import numpy as np
import pytest

import babble

# A small run: 6 updates of 50 iterations, 4 components, 20 test goals.
SMALL = dict(sm_step=50, k_sm=4)
TEST = dict(test_samples=20000, test_goals=20)
FLAGS = ["--sm-step", "50", "--k-sm", "4", "--test-samples", "20000", "--test-goals", "20"]


def cli_run(cli, tmp_path, *args):
    out = tmp_path / "run.json"
    subprocess.run([cli, "run", *args, "--out", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())


@pytest.mark.parametrize(
    "env,strategy,seed",
    [("arm", "sagg-riac", 3), ("vocal", "sagg-random", 1), ("arm", "actuator-riac", 0)],
)
def test_same_seed_gives_the_command_lines_curve_bit_for_bit(cli, tmp_path, env, strategy, seed):
    rec = cli_run(cli, tmp_path, "--env", env, "--strategy", strategy, "--seed", str(seed),
                  "--updates", "6", "--eval-every", "2", *FLAGS)
    s = babble.Session(env, strategy=strategy, seed=seed, updates=6, eval_every=2, **SMALL, **TEST)
    s.run()
    c = s.curve()
    assert c["updates"].tolist() == rec["curves"]["updates"] == [1, 2, 4, 6]
    # Exact equality of every float: the same bits (JSON written with float_roundtrip).
    assert c["mean_error"].tolist() == rec["curves"]["mean_error"]
    assert c["coverage"].tolist() == rec["curves"]["coverage"]
    assert c["per_goal"].tolist() == rec["curves"]["per_goal"]
    assert s.config == rec["config"]
    assert s.counters() == rec["counters"]
    assert s.test_goals().ravel().tolist() == rec["test_goals"]


def test_a_config_dict_is_read_as_babble_run_reads_config(cli, tmp_path):
    config = {"sensorimotor": {"sm_step": 50}, "k_sm": 4, "interest_model": "tree"}
    path = tmp_path / "config.json"
    path.write_text(json.dumps(config))
    rec = cli_run(cli, tmp_path, "--env", "arm", "--strategy", "sagg-riac", "--seed", "2",
                  "--updates", "4", "--eval-every", "2", "--config", str(path),
                  "--test-samples", "20000", "--test-goals", "20")
    s = babble.Session("arm", strategy="sagg-riac", seed=2, updates=4, eval_every=2, config=config, **TEST)
    s.run()
    assert s.config == rec["config"]
    assert s.curve()["mean_error"].tolist() == rec["curves"]["mean_error"]


def test_a_run_cut_into_calls_gives_the_same_curve():
    whole = babble.Session("arm", seed=5, updates=4, eval_every=1, **SMALL, **TEST)
    whole.run()
    cut = babble.Session("arm", seed=5, updates=4, eval_every=1, **SMALL, **TEST)
    assert cut.step(7) == 0
    assert cut.run_update()["updates"] == 1
    cut.step(123)
    cut.run()
    assert cut.is_finished and cut.updates == 4 and cut.iteration == 200
    for k in ("updates", "mean_error", "coverage"):
        assert np.array_equal(whole.curve()[k], cut.curve()[k]), k
    assert np.array_equal(whole.reached(), cut.reached())
    assert whole.reached().shape == (200, 2)


def test_evaluate_measures_without_changing_the_run():
    a = babble.Session("arm", seed=1, updates=3, eval_every=1, **SMALL, **TEST)
    b = babble.Session("arm", seed=1, updates=3, eval_every=1, **SMALL, **TEST)
    a.run_update()
    e1, e2 = a.evaluate(), a.evaluate()
    assert e1["updates"] == 1 and e1["mean_error"] == e2["mean_error"]
    assert 0 < e1["mean_error"] < 1 and e1["per_goal"].shape == (20,)
    a.run()
    b.run()
    assert np.array_equal(a.curve()["mean_error"], b.curve()["mean_error"])


def test_run_with_a_count_runs_that_many_more_updates_past_the_schedule():
    s = babble.Session("vocal", seed=0, updates=2, eval_every=2, **SMALL, **TEST)
    s.run()
    assert s.is_finished and s.updates == 2
    s.run(2)
    assert s.updates == 4 and s.curve()["updates"].tolist() == [1, 2, 4]


def test_trace_holds_every_iteration():
    s = babble.Session("arm", seed=0, updates=2, eval_every=1, trace=True, **SMALL, **TEST)
    s.run()
    t = s.trace()
    assert t["iteration"].tolist() == list(range(100))
    assert t["update"].tolist() == [0] * 50 + [1] * 50
    assert t["m"].shape == (100, 7) and t["s"].shape == (100, 2) and t["x"].shape == (100, 2)
    assert np.array_equal(t["s"], s.reached())
    assert np.isnan(t["competence"][:50]).all() and np.isfinite(t["competence"][50:]).all()
    assert (t["module"] == -1).all(), "no modules on a flat strategy"
    last = s.last_step()
    assert last["iteration"] == 99 and np.array_equal(last["m"], t["m"][-1])
    with pytest.raises(ValueError, match="trace=True"):
        babble.Session("arm", updates=1, **SMALL, **TEST).trace()


def test_the_sensorimotor_mixture_is_a_gmm():
    s = babble.Session("arm", seed=0, updates=1, **SMALL, **TEST)
    assert s.sensorimotor() is None
    s.run()
    g = s.sensorimotor()
    assert g.n_components == 4 and g.dim == 9
    assert np.isclose(g.weights.sum(), 1.0)


@pytest.mark.parametrize(
    "kwargs,match",
    [
        (dict(k_smm=3), r"`k_smm` is not a configuration field; did you mean `k_sm`\?"),
        (dict(config={"sensorimotor": {"k_smm": 3}}),
         r"`config.sensorimotor.k_smm` is not a field of `config.sensorimotor`; did you mean `k_sm`\?"),
        (dict(config={"interest": {"tree": {"max_dept": 3}}}), r"did you mean `max_depth`\?"),
        (dict(config={"choice_scal": 2}), r"did you mean `choice_scale`\?"),
        (dict(k_sm=0), r"`k_sm`"),
        (dict(k_sm=2.5), r"`k_sm`.*whole number"),
        (dict(k_sm="four"), r"`k_sm`.*give a number"),
        (dict(interest_model="trees"), r"`interest_model`.*unknown value `trees`"),
        (dict(interest_model="paper"), r"`interest_model`.*`paper` is a preset.*preset=\"paper\""),
        (dict(preset="papers"), r"`preset`.*unknown preset `papers`: use paper, authors-2014"),
        (dict(preset=3), r"`preset` is 3"),
        (dict(strategy="sagg"), r"strategy"),
        (dict(config={"sensorimotor": {"k_sm": "four"}}), r"config.sensorimotor.k_sm"),
        (dict(config={"alpha_start": float("nan")}), r"alpha_start.*finite"),
        (dict(config=[1, 2]), r"`config`.*dictionary"),
        (dict(updates=0), r"`updates`"),
        (dict(updates=-1), r"`updates` is -1"),
        (dict(eval_every=0), r"`eval_every`"),
        (dict(test_goals=0), r"`test_goals`"),
        (dict(env="robot"), r"unknown environment `robot`"),
        (dict(toy_radius=0.01), r"`toy_radius`.*the arm environment has no toy"),
        (dict(config={"playground": {"toy_x": 0.2}}), r"`toy_x`.*has no toy"),
        (dict(choice_space=[0, 99]), r"choice_space.*out of range"),
    ],
)
def test_bad_configurations_are_value_errors_naming_the_field(kwargs, match):
    kwargs = {"env": "arm", **kwargs}
    with pytest.raises(ValueError, match=match):
        babble.Session(**kwargs)


def test_bad_step_counts_are_value_errors():
    s = babble.Session("arm", updates=1, **SMALL, **TEST)
    with pytest.raises(ValueError, match="`n` is -3"):
        s.step(-3)
    with pytest.raises(ValueError, match="`updates` is -1"):
        s.run(-1)


def test_fields_are_the_cores_table():
    keys = [f["key"] for f in babble.fields()]
    assert "k_sm" in keys and "interest_model" in keys and "tree_max_depth" in keys
    k_sm = next(f for f in babble.fields() if f["key"] == "k_sm")
    assert k_sm["kind"] == "count" and k_sm["path"] == "sensorimotor.k_sm" and k_sm["default"] == 28


def test_a_preset_is_applied_over_config_before_the_other_keywords():
    assert [p["name"] for p in babble.presets()] == ["paper", "authors-2014"]
    paper = babble.Session("arm", updates=2, config={"k_i": 5}, preset="paper", **TEST).config
    assert paper["interest"]["uniform_mix"] == 0.0 and paper["interest"]["reach_cells"] == 0
    assert paper["interest"]["k_i"] == 5, "a preset keeps what it does not set"
    later = babble.Session("arm", updates=2, interest_uniform_mix=0.3, preset="paper", **TEST).config
    assert later["interest"]["uniform_mix"] == 0.3, "the other keywords override the preset"
    assert babble.Session("arm", updates=2, **TEST).config["interest"]["uniform_mix"] == 0.2


def test_numpy_values_are_read_as_their_python_numbers():
    config = {"k_sm": np.int64(4), "sensorimotor": {"sm_step": np.int32(50)},
              "alpha_start": np.float64(0.2), "choice_space": np.array([7, 8])}
    s = babble.Session("arm", updates=2, config=config, k_i=np.int64(3), **TEST)
    c = s.config
    assert (c["sensorimotor"]["k_sm"], c["sensorimotor"]["sm_step"], c["sensorimotor"]["alpha_start"]) == (4, 50, 0.2)
    assert c["choice_space"] == [7, 8] and c["interest"]["k_i"] == 3
    with pytest.raises(ValueError, match=r"`config.k_sm` is inf: give a finite number"):
        babble.Session("arm", config={"k_sm": np.float64("inf")})
    with pytest.raises(ValueError, match=r"`config.k_sm` is <object"):
        babble.Session("arm", config={"k_sm": object()})


def test_native_work_runs_without_the_gil():
    # While one thread runs a native session, another keeps running Python: with the GIL
    # held for the whole call it would stand still after its first switch interval (5 ms)
    # until the run ends, counting at most about 0.005 s of its own rate.
    import threading
    import time

    def count_for(seconds):
        n, end = 0, time.perf_counter() + seconds
        while time.perf_counter() < end:
            n += 1
        return n / seconds

    alone = count_for(0.05)
    s = babble.Session("vocal", seed=0, updates=60, sm_step=400, k_sm=8, **TEST)
    t = threading.Thread(target=s.run)
    n = 0
    start = time.perf_counter()
    t.start()
    while t.is_alive():
        time.perf_counter()
        n += 1
    elapsed = time.perf_counter() - start
    t.join()
    assert s.is_finished
    # Measured on the loaded 2-core machine: 0.17 of its rate over 0.8 s (≈ 0.14 s of
    # counting); a C call holding the GIL for 1.3 s gave 0.0026 s.
    assert n > 0.02 * alone, (n, alone, elapsed)


def test_adaptive_riac_chooses_m_or_s_and_is_the_command_lines_run(cli, tmp_path):
    """ADAPTIVE-RIAC (docs/adaptive.md) by its name: its modules are the choice spaces M and S,
    and its curve is `babble run`'s, bit for bit."""
    assert "adaptive-riac" in babble.STRATEGIES
    s = babble.Session("arm", "adaptive-riac", seed=3, updates=3)
    s.run()
    m = s.modules()
    assert m["names"] == ["m", "s"]
    assert m["choices"].sum() > 0 and (m["choices"].sum(axis=0) > 0).all()
    out = tmp_path / "adaptive.json"
    subprocess.run([cli, "run", "--env", "arm", "--strategy", "adaptive-riac", "--seed", "3",
                    "--updates", "3", "--out", str(out)], check=True, capture_output=True)
    want = json.loads(out.read_text())
    assert s.curve()["mean_error"].tolist() == want["curves"]["mean_error"]
