"""babble: curiosity-driven exploration (Moulin-Frier & Oudeyer 2013, "Exploration
strategies in developmental robotics: a unified probabilistic framework") from Python.

A thin layer over the Rust core: the environments (`Arm`, `VocalTract`, `Playground`), one run of
the exploration loop (`Session`), the strategies over seeds (`compare`), Gaussian
mixtures (`babble.gmm`), and model babbling on the Arm-Tool-Toy environment of Forestier et
al. (`ModelBabbling`, also `Session("tool-use", …)`). Any object with `motor_bounds`, `sensory_bounds` and
`execute(m) -> s` is an environment (`babble.explauto` adapts Explauto's).
See docs/python.md.
"""
from ._babble import (
    MODEL_BABBLING_ENVS,
    STRATEGIES,
    Arm,
    Environment,
    EnvironmentFailed,
    Playground,
    ModelBabbling,
    VocalTract,
    compare,
    envs,
    fields,
    paired,
    presets,
)
from ._babble import Session as _Session
from . import explauto, gmm


class Session(_Session):
    """One run of the exploration loop (see `babble._babble.Session`).

    `Session("tool-use", strategy, seed, iterations=…, distractors=…, config=…, **fields)`
    is a run of model babbling on the Arm-Tool-Toy environment instead (a `ModelBabbling`,
    the loop of Forestier et al. that `babble model-babbling` runs: docs/tool-use.md); it
    counts executed commands (`iterations`), not updates. `Session("vocal-development",
    strategy, seed, iterations=…, imitation=True)` is the same loop on the vocal tract that
    can be silent and can close, with its caregiver (docs/vocal-development.md).
    """

    def __new__(cls, env=None, strategy=None, seed=0, *args, **kwargs):
        if isinstance(env, str) and env in MODEL_BABBLING_ENVS:
            for key in ("updates", "eval_every"):
                if args or key in kwargs:
                    raise ValueError(
                        f"`{key}`: the {env} run counts executed commands, give iterations=N")
            for key in ("test_samples", "test_bins", "test_goals", "test_seed", "trace"):
                if key in kwargs:
                    raise ValueError(f"`{key}` is not an option of the {env} run (docs/{env}.md)")
            return ModelBabbling(strategy or "modular-riac", seed, env=env, **kwargs)
        return super().__new__(cls, env, strategy, seed, *args, **kwargs)


__all__ = [
    "Environment",
    "Arm",
    "VocalTract",
    "Playground",
    "Session",
    "ModelBabbling",
    "compare",
    "envs",
    "fields",
    "presets",
    "paired",
    "gmm",
    "explauto",
    "EnvironmentFailed",
    "STRATEGIES",
    "MODEL_BABBLING_ENVS",
]
