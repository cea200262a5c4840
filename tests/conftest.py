import os
import shutil
from pathlib import Path

import pytest

from yielding.config import load_schema

ROOT = Path(__file__).resolve().parents[1]


def pt_defaults() -> dict:
    """The pt model's parameters with the schema's defaults."""
    props = load_schema()["$defs"]["pt_params"]["properties"]
    return {k: v["default"] for k, v in props.items()}


@pytest.fixture
def pt_params():
    return pt_defaults()


@pytest.fixture(scope="session")
def snakemake_exe():
    exe = shutil.which("snakemake", path=os.pathsep.join([str(ROOT / ".venv" / "bin"), os.environ.get("PATH", "")]))
    if exe is None:
        pytest.fail("snakemake is not installed (run `make test`)")
    return exe
