"""Explauto-style environments as babble environments.

An Explauto environment has `conf.m_mins`, `conf.m_maxs`, `conf.s_mins`, `conf.s_maxs`
(the bounds of M and S), `compute_motor_command(m)` (the command actually executed,
usually m clipped into the bounds) and `compute_sensori_effect(m) -> s`. `from_explauto`
wraps one in an object with babble's protocol (`motor_bounds`, `sensory_bounds`,
`execute(m) -> s`), which a `babble.Session` runs:

    from explauto.environment import environments
    env_cls, configs, _ = environments["simple_arm"]
    env = babble.explauto.from_explauto(env_cls(**configs["mid_dimensional"]))
    session = babble.Session(env, strategy="sagg-riac", seed=0, updates=100)

Only the environment crosses: babble's own sensorimotor and interest models, its
strategies and its evaluation run on it (Explauto's models and agents are not used).
"""
import numpy as np

__all__ = ["ExplautoEnvironment", "from_explauto"]


class ExplautoEnvironment:
    """babble's environment protocol over an Explauto-style environment `env`."""

    def __init__(self, env):
        conf = getattr(env, "conf", None)
        if conf is None:
            raise ValueError(
                f"{type(env).__name__} has no `conf`: an Explauto environment has conf.m_mins, "
                "conf.m_maxs, conf.s_mins and conf.s_maxs"
            )
        for name in ("m_mins", "m_maxs", "s_mins", "s_maxs"):
            if not hasattr(conf, name):
                raise ValueError(f"the environment's conf has no `{name}`: Explauto's conf has m_mins, m_maxs, s_mins, s_maxs")
        for name in ("compute_motor_command", "compute_sensori_effect"):
            if not callable(getattr(env, name, None)):
                raise ValueError(f"{type(env).__name__} has no `{name}`: an Explauto environment defines it")
        self.env = env
        self.motor_bounds = _bounds(conf.m_mins, conf.m_maxs, "m")
        self.sensory_bounds = _bounds(conf.s_mins, conf.s_maxs, "s")

    def execute(self, m):
        """Explauto's `update` without its history: the motor command it executes,
        then its sensory effect, as a flat float array."""
        m = self.env.compute_motor_command(np.asarray(m, dtype=float))
        return np.asarray(self.env.compute_sensori_effect(m), dtype=float).ravel()

    def __repr__(self):
        return f"ExplautoEnvironment({self.env!r})"


def _bounds(lo, hi, what):
    lo = np.asarray(lo, dtype=float).ravel()
    hi = np.asarray(hi, dtype=float).ravel()
    if lo.shape != hi.shape:
        raise ValueError(f"conf.{what}_mins has {lo.size} values and conf.{what}_maxs {hi.size}: give one per dimension")
    return np.column_stack([lo, hi])


def from_explauto(env):
    """`ExplautoEnvironment(env)`: an Explauto-style environment as a babble environment."""
    return ExplautoEnvironment(env)
