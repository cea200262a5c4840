"""Checkpoints of a running point: the system's whole state, its random stream and the
steady-state run's own bookkeeping, written atomically every so many seconds of wall time.

A system's state is what its ``STATE`` names (:mod:`yielding.models.contract`; arrays that
are views of FFT buffers are refilled in place, so the views stay views) plus its Generator's
bit-generator state. The checkpoint is taken between chunks of
:func:`yielding.steady.run_to_steady_state`, whose chunk sizes depend only on the samples
done, so a resumed run repeats the uninterrupted one bit for bit. A checkpoint carries the
digest of what the point was asked to compute; one that does not match (the point's
parameters changed) is ignored, never resumed.
"""

import hashlib
import json
import logging
import time
from pathlib import Path

import numpy as np

from .io import atomic_write

log = logging.getLogger(__name__)

RNG = "__rng__"
KEY = "__key__"
RUN = "__run__."  # prefix of the steady-state run's own entries


def point_key(**what) -> str:
    """Digest of a point's definition (JSON of ``what``, keys sorted)."""
    return hashlib.sha256(json.dumps(what, sort_keys=True, default=str).encode()).hexdigest()


def system_state(system) -> dict:
    """The attributes ``system.STATE`` names (arrays copied), and its random stream's state as JSON."""
    state = {}
    for name in system.STATE:
        value = getattr(system, name)
        state[name] = value.copy() if isinstance(value, np.ndarray) else value
    state[RNG] = json.dumps(system.rng.bit_generator.state)
    return state


def restore_system(system, state: dict) -> None:
    """Put ``state`` (from :func:`system_state`) back into ``system``: arrays overwritten in place
    (a view of an FFT buffer stays one), scalars as the type they have. A name the system does
    not declare, a declared one missing, or an array of another shape or dtype is a ValueError."""
    name = type(system).__name__
    unknown = sorted(set(state) - set(system.STATE) - {RNG})
    absent = sorted(set(system.STATE) - set(state))
    if unknown or absent:
        raise ValueError(f"checkpoint: {name}.STATE is {system.STATE}; the file has {unknown} more, {absent} fewer")
    for key in system.STATE:
        current, value = getattr(system, key), state[key]
        if isinstance(current, np.ndarray):
            if current.shape != value.shape or current.dtype != value.dtype:
                raise ValueError(
                    f"checkpoint: {name}.{key} is {current.dtype}{current.shape}, the file's {value.dtype}{value.shape}"
                )
            current[...] = value
        else:
            setattr(system, key, type(current)(value.item() if isinstance(value, np.ndarray) else value))
    system.rng.bit_generator.state = json.loads(str(state[RNG]))


class Checkpoint:
    """A point's checkpoint file at ``path``, written at most every ``every`` wall seconds."""

    def __init__(self, path, key: str, every: float):
        self.path, self.key, self.every = Path(path), key, float(every)
        self._last = time.monotonic()

    def due(self) -> bool:
        return time.monotonic() - self._last >= self.every

    def save(self, system, run: dict) -> None:
        """Write the system's state and the run's entries ``run`` atomically (temporary file, then rename)."""
        entries = system_state(system) | {RUN + k: v for k, v in run.items()} | {KEY: self.key}
        atomic_write(self.path, lambda tmp: np.savez(tmp, **entries), ".npz")
        self._last = time.monotonic()
        log.info("checkpoint: t=%.4g steps=%d -> %s", system.time, system.steps, self.path)

    def load(self, system) -> dict | None:
        """Restore ``system`` from the file and return the run's entries, or None if there is no
        checkpoint of this point."""
        if not self.path.exists():
            return None
        with np.load(self.path) as data:
            entries = {k: data[k] for k in data.files}
        if str(entries.pop(KEY)) != self.key:
            log.warning("checkpoint %s belongs to another point definition: ignored", self.path)
            return None
        run = {k[len(RUN) :]: v for k, v in entries.items() if k.startswith(RUN)}
        restore_system(system, {k: v for k, v in entries.items() if not k.startswith(RUN)})
        log.info("resumed from checkpoint %s at t=%.4g steps=%d", self.path, system.time, system.steps)
        return run

    def remove(self) -> None:
        self.path.unlink(missing_ok=True)
