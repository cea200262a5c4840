import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from yielding.config import model_defaults

ROOT = Path(__file__).resolve().parents[1]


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


def snakemake_call(exe, cwd, *args) -> tuple[list[str], dict]:
    """The command and environment of a Snakemake run of this workflow in ``cwd``: PATH
    without this interpreter's folder, as in a shell where the venv is not activated (the
    jobs must run the interpreter that runs Snakemake, not the first `python` on PATH)."""
    here = str(Path(sys.executable).parent)
    path = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p != here)
    return [exe, "-s", str(ROOT / "Snakefile"), "-d", str(cwd), *args], {**os.environ, "PATH": path}


@pytest.fixture(scope="session")
def ci_run(snakemake_exe, tmp_path_factory):
    """A real run of config/ci.yaml (every scene kind and figure), shared by the tests that read it."""
    work = tmp_path_factory.mktemp("ci_run")
    cmd, env = snakemake_call(snakemake_exe, work, "--configfile", str(ROOT / "config" / "ci.yaml"), "--cores", "2")
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr[-5000:]
    return work / "results"
