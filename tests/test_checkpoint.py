"""Checkpoints: a run interrupted between chunks and resumed from its last checkpoint ends bit
for bit as the uninterrupted run, for every model and integrator; a checkpoint of another
point is never resumed; a checkpoint holds what a system's ``STATE`` declares, all of it."""

import numpy as np
import pytest

from conftest import model_defaults
from yielding.checkpoint import Checkpoint, restore_system, system_state
from yielding.config import accuracy
from yielding.models import MODELS
from yielding.steady import run_to_steady_state

CASES = {
    "pt": ({"potential": "smooth", "eps": 1e-6}, 0.01, 0.05),
    "pt_exact": ({"integrator": "exact", "dt": 0.5}, 0.01, 0.01),
    "hamiltonian": ({"L": 16, "potential": "cuspy"}, 0.003, 0.6),
    "epm_fixed": ({"L": 16, "events": "finite", "dt": 0.05}, 0.01, 0.01),
    "epm_event": ({"L": 16, "integrator": "event", "dt": 0.1}, 0.01, 1e-3),
    "epm_athermal": ({"L": 16, "integrator": "event", "dt": 0.1}, 0.0, 1e-3),
}
ACCURACY = accuracy(rel_err=0.004, t_max=2e4, min_eff=20)
CHUNK = 32  # samples in the first chunk: small, so that every case runs several


class Killed(Exception):
    pass


def make(case):
    model = case.split("_")[0]
    params, T, drive = CASES[case]
    return MODELS[model].make_system({**model_defaults(model), **params}, T, drive, seed=5)


def interrupted_after(system, chunks: int):
    """Make ``system.advance`` fail on its call number ``chunks + 1``, as a killed job would."""
    advance, calls = system.advance, []

    def failing(n):
        calls.append(n)
        if len(calls) > chunks:
            raise Killed
        return advance(n)

    system.advance = failing


@pytest.mark.parametrize("case", sorted(CASES))
def test_a_resumed_run_ends_as_the_uninterrupted_one(case, tmp_path):
    whole = run_to_steady_state(make(case), ACCURACY, first_chunk=CHUNK)
    assert whole.steps > 0
    path = tmp_path / "point.npz"
    first = make(case)
    interrupted_after(first, 3)
    with pytest.raises(Killed):
        run_to_steady_state(first, ACCURACY, checkpoint=Checkpoint(path, "key", every=0.0), first_chunk=CHUNK)
    assert path.exists()
    with np.load(path) as data:
        assert 0 < int(data["__run__.done"]) and int(data["steps"]) < whole.steps  # the run was cut short
    checkpoint = Checkpoint(path, "key", every=1e9)
    resumed = run_to_steady_state(make(case), ACCURACY, checkpoint=checkpoint, first_chunk=CHUNK)
    assert resumed == whole


def test_a_checkpoint_of_another_point_is_ignored(tmp_path):
    path = tmp_path / "point.npz"
    first = make("pt")
    interrupted_after(first, 2)
    with pytest.raises(Killed):
        run_to_steady_state(first, ACCURACY, checkpoint=Checkpoint(path, "old parameters", every=0.0))
    fresh = make("pt")
    assert Checkpoint(path, "new parameters", every=1e9).load(fresh) is None
    assert fresh.steps == 0


def _plain(system) -> dict:
    """Every array and scalar attribute of ``system`` but its declared scratch (what could carry
    the run's state)."""
    return {
        k: v
        for k, v in vars(system).items()
        if isinstance(v, (np.ndarray, bool, int, float, np.generic)) and k not in system.SCRATCH
    }


@pytest.mark.parametrize("case", sorted(CASES))
def test_the_declared_state_is_all_a_run_changes(case):
    """Restored from a running system's checkpoint state, a fresh system equals it in every array
    and scalar attribute, and both go on alike: an attribute the run changes and ``STATE`` leaves
    out fails this (as dropping a name from ``STATE`` shows)."""
    running = make(case)
    running.advance(7)
    fresh = make(case)
    restore_system(fresh, system_state(running))
    assert set(_plain(fresh)) == set(_plain(running))
    for key, value in _plain(running).items():
        np.testing.assert_array_equal(getattr(fresh, key), value, err_msg=key)
    np.testing.assert_array_equal(fresh.advance(5), running.advance(5))


def test_a_state_the_system_does_not_declare_is_refused():
    system = make("pt")
    state = system_state(system)
    with pytest.raises(ValueError, match="more"):
        restore_system(make("pt"), state | {"velocity": 1.0})
    with pytest.raises(ValueError, match="fewer"):
        restore_system(make("pt"), {k: v for k, v in state.items() if k != "steps"})
    with pytest.raises(ValueError, match="float64"):
        restore_system(make("pt"), state | {"_state": np.zeros(3)})
