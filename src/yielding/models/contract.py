"""What a model is, as code: the system the steady-state module runs, and the module that makes it.

A system advances in samples (means of its observable over ``sample_steps`` steps of ``dt``)
and says what the steady-state module cannot know from its series: ``burn_in`` (the model time
of its relaxation from its start, dropped), ``min_time`` (its slowest physical scale, which the
kept part of a run must cover) and ``arrested`` (a finite athermal system that stopped flowing).
Its physical state (``get_state``, ``set_state``) is what a chained point hands on.
"""

from typing import Protocol, runtime_checkable

import numpy as np

MODULE_ATTRIBUTES = ("DRIVE", "OBSERVABLE", "USES_FFT", "make_system", "check_params", "estimated_seconds")


@runtime_checkable
class System(Protocol):
    dt: float
    sample_steps: int
    steps: int
    burn_in: float
    min_time: float
    arrested: bool

    @property
    def time(self) -> float: ...

    def advance(self, n_samples: int) -> np.ndarray: ...

    def get_state(self) -> dict: ...

    def set_state(self, state: dict) -> None: ...


def missing(module) -> list[str]:
    """The names of the model contract that ``module`` lacks (none for a model)."""
    return [name for name in MODULE_ATTRIBUTES if not hasattr(module, name)]
