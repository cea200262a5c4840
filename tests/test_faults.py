"""Faults, through Snakemake: a job killed with SIGKILL and started again with
``--rerun-incomplete`` resumes from its checkpoint and ends bit for bit as the uninterrupted
run; a second workflow on the same folder is refused by Snakemake's lock; a crashing figure
rule leaves the simulation results intact and no output of its own behind; a non-finite state
stops its job, which writes nothing."""

import os
import signal
import subprocess
import time

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import model_defaults, snakemake_call
from yielding.cli import main
from yielding.io import save_state
from yielding.models import epm

POINT = "results/points/pt/T=0.01/gdot=0.05.parquet"
CHECKPOINT = "results/checkpoints/pt/T=0.01/gdot=0.05.npz"
# a point of about 10 s, checkpointed every 0.5 s, and a figure of it
CONFIG = {
    "checkpoint_seconds": 0.5,
    "scenes": {
        "pt": {
            "model": "pt",
            "params": {"potential": "cuspy"},
            "temperatures": [0.01],
            "gdot": [0.05],
            "accuracy": {"rel_err": 0.0005, "t_max": 1.0e7},
            "seed": 1,
        }
    },
    "figures": {"fig01_pt": {"kind": "flow_collapse", "scenes": ["pt"], "psi": 0.75, "inv_alpha": 0.5, "sigma_c": 0.5}},
}
RUN_DEPENDENT = ["wall_s", "cpu_s", "created_utc", "host"]


def start(exe, work, *args, **environ):
    cmd, env = snakemake_call(exe, work, "--configfile", str(work / "config.yaml"), "--cores", "1", *args)
    return subprocess.Popen(
        cmd, env=env | environ, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def run(exe, work, *args, **environ):
    proc = start(exe, work, *args, **environ)
    out, err = proc.communicate(timeout=300)
    return proc.returncode, out + err


def wait_for(path, proc, timeout=120.0):
    end = time.monotonic() + timeout
    while not path.exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < end, f"{path} never appeared"
        time.sleep(0.1)


@pytest.fixture
def work(tmp_path_factory):
    def make(name):
        folder = tmp_path_factory.mktemp(name)
        (folder / "config.yaml").write_text(yaml.safe_dump(CONFIG))
        return folder

    return make


@pytest.mark.workflow
def test_a_killed_job_resumes_and_ends_bit_for_bit(snakemake_exe, work):
    whole, cut = work("whole"), work("cut")
    # the uninterrupted run; meanwhile a second workflow on its folder is refused by the lock
    first = start(snakemake_exe, whole, POINT)
    wait_for(whole / CHECKPOINT, first)
    rc, log = run(snakemake_exe, whole, POINT)
    assert rc != 0 and "LockException" in log, log
    assert first.wait(timeout=300) == 0, first.communicate()
    assert not (whole / CHECKPOINT).exists()  # a finished point leaves no checkpoint
    # the same point, killed (Snakemake and the job, SIGKILL) after its first checkpoints
    victim = start(snakemake_exe, cut, POINT)
    wait_for(cut / CHECKPOINT, victim)
    time.sleep(1.5)
    os.killpg(victim.pid, signal.SIGKILL)
    victim.wait()
    assert not (cut / POINT).exists()
    assert run(snakemake_exe, cut, "--unlock")[0] == 0
    rc, log = run(snakemake_exe, cut, "--rerun-incomplete", POINT)
    assert rc == 0, log
    job_log = (cut / "results/logs/simulate/pt/T=0.01/gdot=0.05.log").read_text()
    assert "resumed from checkpoint" in job_log
    a, b = (pd.read_parquet(folder / POINT).drop(columns=RUN_DEPENDENT) for folder in (whole, cut))
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    # a figure rule that crashes (here: matplotlib refuses its backend): the point and the flow
    # curve it read stay as they were, no figure file is left
    rc, log = run(snakemake_exe, cut, "results/flowcurves/pt.parquet")
    assert rc == 0, log
    before = {p: p.read_bytes() for p in (cut / "results").rglob("*.parquet")}
    rc, log = run(snakemake_exe, cut, "results/figures/fig01_pt.pdf", MPLBACKEND="no-such-backend")
    assert rc != 0 and "no-such-backend" in (cut / "results/logs/figure/fig01_pt.log").read_text()
    assert not list((cut / "results").glob("figures/*"))
    assert (cut / "results/flowcurves/pt.parquet").exists()
    assert all(p.read_bytes() == data for p, data in before.items())


def test_a_non_finite_state_stops_the_job_and_writes_nothing(tmp_path, capsys):
    """A point whose stress turns NaN (here: a start state with one NaN site) exits with status 3,
    naming the step, the site and the parameters, and leaves no result or state file."""
    state = epm.make_system({**model_defaults("epm"), "L": 8}, 0.0, 0.01, seed=1).get_state()
    state["sigma"][5] = np.nan
    start = save_state(state, tmp_path / "start.npz")
    out, end = tmp_path / "point.parquet", tmp_path / "end.npz"
    argv = ["simulate", "epm", "L=8", "T=0", "gdot=0.01", "--state-in", str(start), "--state-out", str(end)]
    assert main([*argv, "--out", str(out)]) == 3
    message = capsys.readouterr().err
    assert "non-finite" in message and "step" in message and "site 5" in message and "gdot=0.01" in message
    assert not out.exists() and not end.exists()
