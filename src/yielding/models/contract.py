"""What a model is, as code: the system the steady-state module runs, and the module that makes it.

A system advances in samples (means of its observable over ``sample_steps`` steps of ``dt``)
and says what the steady-state module cannot know from its series: ``burn_in`` (the model time
of its relaxation from its start, dropped), ``min_time`` (its slowest physical scale, which the
kept part of a run must cover) and ``arrested`` (a finite athermal system that stopped flowing).

Its state is declared once, in ``STATE``: the attributes that hold everything a resumed run
needs (physical state, clock, counters, draws already buffered), which a checkpoint saves and
restores and nothing else; ``SCRATCH`` names its work arrays, which a step writes before it
reads them. ``get_state`` / ``set_state`` give and take the physical part of it,
in the form a chained point starts from (its clock at zero).
"""

from typing import ClassVar, Protocol, runtime_checkable

import numpy as np

MODULE_ATTRIBUTES = ("DRIVE", "OBSERVABLE", "USES_FFT", "make_system", "check_params", "estimated_seconds")
STARTUP_SECONDS = 30.0  # a scheduler's allowance for a job's interpreter, imports, FFT plans and cold JIT compile


@runtime_checkable
class System(Protocol):
    STATE: ClassVar[tuple[str, ...]]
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


class SystemBase:
    """The parts every system shares: ``time = steps dt``, not arrested unless it says so."""

    STATE: ClassVar[tuple[str, ...]] = ()
    SCRATCH: ClassVar[tuple[str, ...]] = ()
    arrested = False
    steps: int
    dt: float

    @property
    def time(self) -> float:
        return self.steps * self.dt


def check_lattice(L: int, state: dict) -> None:
    """Refuse a lattice state of another size: ``ValueError`` naming both."""
    if int(state["L"]) != L:
        raise ValueError(f"state is for L = {int(state['L'])}, the system has L = {L}")


def missing(module) -> list[str]:
    """The names of the model contract that ``module`` lacks (none for a model)."""
    return [name for name in MODULE_ATTRIBUTES if not hasattr(module, name)]
