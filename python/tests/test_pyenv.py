"""Python-defined environments: an object with motor_bounds, sensory_bounds and
execute(m) drives a Session through the core's Environment trait; `babble.Arm()`
wrapped as one gives the native run; failures are clear and leave the session usable."""
import numpy as np
import pytest

import babble

SMALL = dict(sm_step=50, k_sm=4, test_samples=5000, test_goals=10)


class Wrapped:
    """A native environment seen only through the Python protocol."""

    def __init__(self, env):
        self.inner = env
        self.motor_bounds = env.motor_bounds
        self.sensory_bounds = env.sensory_bounds
        self.calls = 0

    def execute(self, m):
        self.calls += 1
        return self.inner.execute(m)


@pytest.mark.parametrize("strategy", ["sagg-riac", "actuator-random"])
def test_the_arm_as_a_python_environment_gives_the_native_run(strategy):
    # The explorer hands its noise generator only to native environments, so the
    # arm runs noiseless on both sides (its own noise is 0.02 by default).
    native = babble.Session(babble.Arm(noise_sd=0.0), strategy=strategy, seed=4, updates=4, eval_every=2, **SMALL)
    env = Wrapped(babble.Arm(noise_sd=0.0))
    python = babble.Session(env, strategy=strategy, seed=4, updates=4, eval_every=2, **SMALL)
    assert python.env is env and python.env_name == "python"
    native.run()
    python.run()
    for k in ("updates", "mean_error", "coverage", "per_goal"):
        assert np.array_equal(native.curve()[k], python.curve()[k]), k
    assert np.array_equal(native.reached(), python.reached())
    assert env.calls > 200  # the test set, the run and its evaluations all called it


def test_a_noiseless_native_arm_by_name_and_by_object_agree():
    a = babble.Session("vocal", seed=2, updates=2, **SMALL)
    b = babble.Session(babble.VocalTract(), seed=2, updates=2, **SMALL)
    a.run()
    b.run()
    assert np.array_equal(a.curve()["mean_error"], b.curve()["mean_error"])


class Line:
    """s = (mean of m, first of m), with lists for bounds and a list returned."""

    motor_bounds = [[-1, 1], [-1, 1], [-1, 1]]
    sensory_bounds = [[-1, 1], [-1, 1]]

    def execute(self, m):
        return [float(np.mean(m)), float(m[0])]


def test_lists_are_enough_and_a_1d_env_runs():
    s = babble.Session(Line(), seed=0, updates=3, **SMALL)
    s.run()
    assert s.reached().shape == (150, 2)
    assert np.all(np.isfinite(s.curve()["mean_error"]))


class Flaky(Line):
    """Raises, or returns something bad, on the calls listed (counted from the first)."""

    def __init__(self, fail_at, what="raise"):
        self.n = 0
        self.fail_at = set(fail_at)
        self.what = what

    def execute(self, m):
        k = self.n
        self.n += 1
        if k in self.fail_at:
            if self.what == "raise":
                raise ZeroDivisionError(f"call {k}")
            if self.what == "nan":
                return [float("nan"), 0.0]
            if self.what == "short":
                return [0.0]
            if self.what == "text":
                return "s"
            if self.what == "mixed":
                return (0.0, "x")
            if self.what == "matrix":
                return np.zeros((2, 1))
        return super().execute(m)


def test_an_exception_names_the_iteration_and_the_session_goes_on():
    env = Flaky([])
    s = babble.Session(env, seed=0, updates=3, eval_every=1, **SMALL)
    env.fail_at = {env.n + 7}  # the 8th call of the run: iteration 7
    with pytest.raises(babble.EnvironmentFailed, match=r"raised ZeroDivisionError: call \d+ at iteration 7 \(0-based") as e:
        s.step(20)
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    assert isinstance(e.value, RuntimeError)
    assert s.iteration == 7 and s.reached().shape == (7, 2) and s.last_step() is None
    s.run()  # usable afterwards: the run goes on to its end
    assert s.is_finished and s.iteration == 150
    assert np.all(np.isfinite(s.reached()))
    assert s.curve()["updates"].tolist() == [1, 2, 3]


@pytest.mark.parametrize(
    "what,match",
    [
        ("nan", r"returned s\[0\] = NaN: every value of s must be finite at iteration 3"),
        ("short", r"returned 1 values: give the 2 values of s .* at iteration 3"),
        ("text", r"returned 's': give s as 2 numbers"),
        ("mixed", r"returned \(0.0, 'x'\): s\[1\] is not a number"),
        ("matrix", r"returned shape \[2, 1\]: give the 2 values of s"),
    ],
)
def test_a_bad_s_is_a_value_error_and_the_session_goes_on(what, match):
    env = Flaky([], what)
    s = babble.Session(env, seed=0, updates=2, eval_every=1, **SMALL)
    env.fail_at = {env.n + 3}
    with pytest.raises(ValueError, match=match):
        s.run()
    s.run()
    assert s.is_finished and s.iteration == 100


def test_a_failure_in_an_evaluation_says_so():
    env = Flaky([])
    s = babble.Session(env, seed=0, updates=2, eval_every=1, **SMALL)
    env.fail_at = {env.n + 50}  # right after update 1: the evaluation's first command
    with pytest.raises(babble.EnvironmentFailed, match="in the evaluation after update 1"):
        s.run_update()
    assert s.updates == 1 and s.curve()["updates"].tolist() == []
    s.run()
    assert s.curve()["updates"].tolist() == [2]


def test_a_failure_while_making_the_test_set_is_raised():
    with pytest.raises(babble.EnvironmentFailed, match="while sampling the reachable space"):
        babble.Session(Flaky([10]), seed=0, updates=2, **SMALL)


class NoExecute:
    motor_bounds = [[-1, 1]]
    sensory_bounds = [[-1, 1]]


class BadBounds(Line):
    motor_bounds = [[1, -1], [0, 1], [0, 1]]


class FlatBounds(Line):
    sensory_bounds = [-1, 1]


@pytest.mark.parametrize(
    "env,match",
    [
        (NoExecute(), "has no `execute`"),
        (object(), "has no `motor_bounds`"),
        (BadBounds(), r"`motor_bounds\[0\]` is \(1, -1\): give finite low < high"),
        (FlatBounds(), r"`sensory_bounds` has shape \[2\]: give a \(d, 2\) array"),
    ],
)
def test_a_malformed_environment_is_a_value_error(env, match):
    with pytest.raises(ValueError, match=match):
        babble.Session(env, updates=1, **SMALL)


def test_a_choice_space_out_of_the_python_environments_dimensions_is_refused_before_sampling():
    env = Flaky([])
    with pytest.raises(ValueError, match="choice_space"):
        babble.Session(env, updates=1, choice_space=[9], **SMALL)
    assert env.n == 0


def test_the_toy_keys_are_refused_for_a_python_environment_before_sampling():
    env = Flaky([])
    with pytest.raises(ValueError, match=r"`toy_x` is set: the toy keys .* are the playground's"):
        babble.Session(env, updates=1, toy_x=0.1, **SMALL)
    assert env.n == 0


def test_ctrl_c_in_execute_is_passed_on_as_it_is():
    class Interrupted(Line):
        n = 0
        at = -1

        def execute(self, m):
            self.n += 1
            if self.n == self.at:
                raise KeyboardInterrupt
            return super().execute(m)

    env = Interrupted()
    s = babble.Session(env, seed=0, updates=2, **SMALL)
    env.at = env.n + 20
    with pytest.raises(KeyboardInterrupt):
        s.run()
    assert s.iteration == 19
    s.run()
    assert s.is_finished
