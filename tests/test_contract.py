"""Every model meets the model contract, and the models import nothing of the config (no circle)."""

import subprocess
import sys

import pytest

from conftest import model_defaults
from yielding.models import MODELS
from yielding.models.contract import System, missing

POINTS = {"pt": ({}, 0.01, 0.01), "hamiltonian": ({"L": 8}, 0.01, 0.6), "epm": ({"L": 8}, 0.01, 0.01)}


@pytest.mark.parametrize("model", sorted(MODELS))
def test_every_model_meets_the_contract(model):
    module = MODELS[model]
    assert missing(module) == []
    params, T, drive = POINTS[model]
    system = module.make_system(model_defaults(model) | params, T, drive, seed=1)
    assert isinstance(system, System)
    assert system.advance(2).shape == (2,) and system.steps == 2 * system.sample_steps and not system.arrested
    assert system.burn_in >= 0 and system.min_time >= 0


def test_a_module_without_part_of_the_contract_is_named():
    class Partial:
        DRIVE, OBSERVABLE = "gdot", "sigma"

    assert missing(Partial) == ["USES_FFT", "make_system", "check_params", "estimated_seconds"]


@pytest.mark.parametrize("model", sorted(MODELS))
def test_a_model_imports_nothing_of_the_config(model):
    code = f"import sys, yielding.models.{model}; print('yielding.config' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_a_pt_job_loads_no_fft_library():
    """The models are imported on first use: running the PT model's code path (the CLI, its
    model and the steady-state module) leaves pyFFTW and scipy.fft unloaded."""
    code = (
        "import sys; from yielding.cli import build_parser; from yielding.models import MODELS; "
        "from yielding.simulate import simulate_point; build_parser(); MODELS['pt'].make_system; "
        "print(sorted(m for m in ('pyfftw', 'scipy.fft', 'yielding.eshelby') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
