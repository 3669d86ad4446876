"""The environments: a NumPy re-implementation of the arm agrees to 1e-12, the
vectorised execute is the loop of single ones, the vocal tract's formants, sound and
bounds, and bad inputs are ValueErrors naming the argument."""
import numpy as np
import pytest

import babble


def numpy_arm(m, n_joints=7, ratio=2 / 3, joint_range=np.pi / 3):
    """The paper's planar arm written here: segment lengths r^i normalised to sum 1,
    angles clamped into ±joint_range and summed along the chain."""
    lengths = ratio ** np.arange(n_joints)
    lengths /= lengths.sum()
    angles = np.cumsum(np.clip(np.atleast_2d(m), -joint_range, joint_range), axis=1)
    return np.stack([(lengths * np.cos(angles)).sum(1), (lengths * np.sin(angles)).sum(1)], axis=1)


@pytest.mark.parametrize("n_joints", [7, 3, 50])
def test_the_arm_agrees_with_a_numpy_implementation(n_joints):
    arm = babble.Arm(n_joints=n_joints)
    rng = np.random.default_rng(0)
    m = rng.uniform(-1.5, 1.5, size=(2000, n_joints))  # some beyond the joint range (clamped)
    got = arm.execute(m)
    assert got.shape == (2000, 2)
    assert np.max(np.abs(got - numpy_arm(m, n_joints))) < 1e-12
    assert np.allclose(arm.lengths.sum(), 1.0, atol=1e-15)


def test_vectorised_execute_is_the_loop_of_single_ones():
    for env in (babble.Arm(), babble.VocalTract()):
        m = np.random.default_rng(1).uniform(-1, 1, size=(50, env.motor_bounds.shape[0]))
        rows = np.array([env.execute(row) for row in m])
        assert np.array_equal(env.execute(m), rows)
        assert env.execute(m[0]).shape == (2,)
        assert env.execute(m.tolist()).shape == (50, 2)  # lists too


def test_bounds_are_the_papers():
    arm = babble.Arm()
    assert arm.motor_bounds.shape == (7, 2)
    assert np.allclose(arm.motor_bounds, [[-np.pi / 3, np.pi / 3]] * 7)
    assert arm.sensory_bounds.tolist() == [[-0.5, 1.0], [-1.0, 1.0]]
    vt = babble.VocalTract()
    assert vt.motor_bounds.tolist() == [[-1.0, 1.0]] * 7
    assert vt.sensory_bounds.shape == (2, 2)


def test_the_vocal_tract_formants_and_sound():
    vt = babble.VocalTract()
    f = vt.formants(np.zeros(7))
    assert f.shape == (3,) and 200 < f[0] < f[1] < f[2] < 4000
    s = vt.execute(np.zeros(7))
    assert np.allclose(vt.denormalise(*s), f[:2], rtol=0, atol=1e-9)
    assert vt.formants(np.zeros((4, 7))).shape == (4, 3)
    wave = vt.sound(np.zeros(7), f0=150, seconds=0.25, rate=16000)
    assert wave.dtype == np.float32 and wave.shape == (4000,)
    assert 0 < np.abs(wave).max() <= 1
    with pytest.raises(ValueError, match="f0"):
        vt.sound(np.zeros(7), f0=5)
    with pytest.raises(ValueError, match="seconds"):
        vt.sound(np.zeros(7), seconds=0)


def test_forward_gives_the_joints():
    arm = babble.Arm(n_joints=3)
    j = arm.forward([0, 0, 0])
    assert j.shape == (4, 2) and np.allclose(j[-1], [1, 0])
    with pytest.raises(ValueError, match="angle 1"):
        arm.forward([3, 0, 0])


@pytest.mark.parametrize(
    "m,match",
    [
        (np.zeros(6), r"`m` has shape \[6\]: give 7 numbers"),
        (np.zeros((3, 8)), r"`m` has shape \[3, 8\]"),
        (np.zeros((2, 2, 7)), r"`m` has shape"),
        (np.array([0, 0, np.nan, 0, 0, 0, 0]), r"`m\[2\]` is NaN"),
        (np.array([[0] * 7, [0, 0, 0, np.inf, 0, 0, 0]]), r"`m\[1, 3\]` is inf"),
        ("abc", r"`m` is 'abc'"),
        ([[1, 2], [3]], r"`m` is not an array of numbers"),
        (None, r"`m` is None"),
    ],
)
def test_bad_commands_are_value_errors(m, match):
    for env in (babble.Arm(), babble.VocalTract()):
        with pytest.raises(ValueError, match=match):
            env.execute(m)


@pytest.mark.parametrize(
    "make,match",
    [
        (lambda: babble.Arm(n_joints=0), "n_joints"),
        (lambda: babble.Arm(length_ratio=2), "length_ratio"),
        (lambda: babble.Arm(noise_sd=-1), "noise_sd"),
        (lambda: babble.VocalTract(n_sections=2), "n_sections"),
        (lambda: babble.VocalTract(acoustic="loud"), "acoustic"),
    ],
)
def test_bad_environment_parameters_are_value_errors(make, match):
    with pytest.raises(ValueError, match=match):
        make()


@pytest.mark.parametrize("cls", [babble.Arm, babble.VocalTract, babble.Playground])
def test_an_environments_defaults_are_the_cores_and_name_its_arguments(cls):
    import inspect

    d = cls.defaults()
    assert set(d) == set(inspect.signature(cls).parameters)
    m = np.full(cls().motor_bounds.shape[0], 0.1)
    np.testing.assert_array_equal(cls().execute(m), cls(**d).execute(m))


def test_the_papers_arm_is_the_default():
    d = babble.Arm.defaults()
    assert d["n_joints"] == 7
    assert d["length_ratio"] == pytest.approx(2 / 3, abs=0)
    assert d["joint_range"] == pytest.approx(np.pi / 3, abs=0)
    assert babble.Arm().motor_bounds.shape == (7, 2)


def test_the_model_babbling_environments_are_the_cores_list():
    assert babble.MODEL_BABBLING_ENVS == ["tool-use", "vocal-development"]
    for name in babble.MODEL_BABBLING_ENVS:
        with pytest.raises(ValueError, match="iterations=N"):
            babble.Session(name, "modular-random", 0, 10)


def test_the_environments_are_the_cores_table_each_run_by_its_loop():
    rows = babble.envs()
    assert [r["name"] for r in rows] == ["arm", "vocal", "playground", "tool-use", "vocal-development"]
    assert [r["experiment"] for r in rows[:2]] == [1, 2]
    loop = [r["name"] for r in rows if r["runner"] == "loop"]
    babbling = [r["name"] for r in rows if r["runner"] == "model-babbling"]
    assert babbling == babble.MODEL_BABBLING_ENVS
    for name in loop:
        s = babble.Session(name, "sagg-random", 0, 2, 1)
        s.run()
        assert s.curve()["updates"][-1] == 2
    for name in babbling:
        r = babble.Session(name, "modular-random", 0, iterations=50)
        r.run()
        assert r.executed >= 50
    # A name of model babbling given to the loop's compare says where it runs.
    with pytest.raises(ValueError, match="babble model-babbling --env tool-use"):
        babble.compare("tool-use", seeds=1, updates=2)


def test_an_environments_options_are_its_rows_keywords():
    t = babble.ModelBabbling("modular-random", 0, 20, distractors="random")
    assert t.options == {"distractors": "random"} and t.distractors == "random"
    assert babble.ModelBabbling(iterations=20).options == {"distractors": "both"}
    assert babble.ModelBabbling(env="vocal-development", iterations=20).options == {}
    with pytest.raises(ValueError, match="vocal-development has no distractors"):
        babble.ModelBabbling(env="vocal-development", distractors="both")
    with pytest.raises(ValueError, match="distractors: give one of none, random, static, both"):
        babble.ModelBabbling(distractors=3)


def test_the_environment_classes_share_one_base_the_cores_environment():
    for cls, name in [(babble.Arm, "arm"), (babble.VocalTract, "vocal"), (babble.Playground, "playground")]:
        e = cls()
        assert isinstance(e, babble.Environment) and e.name == name
        m = e.motor_bounds.mean(axis=1)
        assert e.execute(m).shape == (e.sensory_bounds.shape[0],)
        assert e.execute(np.stack([m, m])).shape == (2, e.sensory_bounds.shape[0])
    with pytest.raises(TypeError):
        babble.Environment()
