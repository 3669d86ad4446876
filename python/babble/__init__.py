"""babble: curiosity-driven exploration (Moulin-Frier & Oudeyer 2013, "Exploration
strategies in developmental robotics: a unified probabilistic framework") from Python.

A thin layer over the Rust core: the environments (`Arm`, `VocalTract`, `Playground`), one run of
the exploration loop (`Session`), the strategies over seeds (`compare`) and Gaussian
mixtures (`babble.gmm`). Any object with `motor_bounds`, `sensory_bounds` and
`execute(m) -> s` is an environment (`babble.explauto` adapts Explauto's).
See docs/python.md.
"""
from ._babble import (
    STRATEGIES,
    Arm,
    EnvironmentFailed,
    Playground,
    Session,
    VocalTract,
    compare,
    fields,
)
from . import explauto, gmm

__all__ = [
    "Arm",
    "VocalTract",
    "Playground",
    "Session",
    "compare",
    "fields",
    "gmm",
    "explauto",
    "EnvironmentFailed",
    "STRATEGIES",
]
