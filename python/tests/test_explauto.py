"""The Explauto adapter, on an environment written here with Explauto's interface
(conf.m_mins … s_maxs, compute_motor_command, compute_sensori_effect): the same run
as babble's own arm."""
import numpy as np
import pytest

import babble
from babble.explauto import from_explauto


class Conf:
    def __init__(self, m_mins, m_maxs, s_mins, s_maxs):
        self.m_mins, self.m_maxs, self.s_mins, self.s_maxs = m_mins, m_maxs, s_mins, s_maxs


class PlanarArm:
    """A planar arm with Explauto's environment interface; its kinematics is babble's."""

    def __init__(self):
        self.arm = babble.Arm(noise_sd=0.0)
        b = self.arm.motor_bounds
        sb = self.arm.sensory_bounds
        self.conf = Conf(b[:, 0], b[:, 1], sb[:, 0], sb[:, 1])
        self.commands = 0

    def compute_motor_command(self, m):
        self.commands += 1
        return np.clip(m, self.conf.m_mins, self.conf.m_maxs)

    def compute_sensori_effect(self, m):
        return self.arm.execute(m).reshape(1, 2)  # Explauto returns arrays of any shape


def test_an_explauto_environment_gives_the_native_run():
    small = dict(sm_step=50, k_sm=4, test_samples=5000, test_goals=10, updates=3, seed=1)
    env = from_explauto(PlanarArm())
    assert env.motor_bounds.shape == (7, 2) and env.sensory_bounds.shape == (2, 2)
    a = babble.Session(env, **small)
    b = babble.Session(babble.Arm(noise_sd=0.0), **small)
    a.run()
    b.run()
    assert np.array_equal(a.curve()["mean_error"], b.curve()["mean_error"])
    assert env.env.commands > 150


def test_a_non_explauto_object_is_refused():
    with pytest.raises(ValueError, match="has no `conf`"):
        from_explauto(object())

    class Half:
        conf = Conf([0], [1], [0], [1])

    with pytest.raises(ValueError, match="compute_motor_command"):
        from_explauto(Half())
    with pytest.raises(ValueError, match="conf.m_mins has 2 values and conf.m_maxs 1"):
        arm = PlanarArm()
        arm.conf.m_mins = [0, 0]
        arm.conf.m_maxs = [1]
        from_explauto(arm)
