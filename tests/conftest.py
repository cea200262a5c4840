import os
import shutil
from pathlib import Path

import pytest

from yielding.config import load_schema

ROOT = Path(__file__).resolve().parents[1]


def model_defaults(model: str) -> dict:
    """A model's parameters with the schema's defaults."""
    props = load_schema()["$defs"][f"{model}_params"]["properties"]
    return {k: v["default"] for k, v in props.items()}


def pt_defaults() -> dict:
    return model_defaults("pt")


@pytest.fixture
def pt_params():
    return pt_defaults()


@pytest.fixture(scope="session")
def snakemake_exe():
    exe = shutil.which("snakemake", path=os.pathsep.join([str(ROOT / ".venv" / "bin"), os.environ.get("PATH", "")]))
    if exe is None:
        pytest.fail("snakemake is not installed (run `make test`)")
    return exe
