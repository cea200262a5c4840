"""A newcomer's mistakes get one line that names the file, key or target, and no traceback:
the CLI exits with status 2, Snakemake with its own status and message."""

import subprocess
import sys

import pytest

from conftest import ROOT, snakemake_call

CLI_CASES = {
    "missing Parquet": (["show", "nonexist.parquet"], "no such file: nonexist.parquet"),
    "missing state": (
        ["simulate", "pt", "gdot=0.01", "--state-in", "nope.npz", "--out", "x.parquet"],
        "no such file: nope.npz",
    ),
    "missing driving value": (["simulate", "pt", "T=0.01", "--out", "x.parquet"], "gdot=VALUE is required"),
    "unknown key": (["simulate", "pt", "gdot=0.01", "Lx=3", "--out", "x.parquet"], "key 'Lx' is unknown"),
    "not Parquet": (["fit-t0", "notes.txt", "--out", "f.parquet"], "not a readable Parquet file"),
    "missing flow curve": (
        ["fit-collapse", "nope.parquet", "--out", "f.parquet", "--landscape", "l.parquet"],
        "no such file: nope.parquet",
    ),
    "missing fit": (
        [
            "fit-master-curve",
            "nope.parquet",
            "nope_t0.parquet",
            "--psi",
            "1",
            "--inv-alpha",
            "0.5",
            "--out",
            "f.parquet",
        ],
        "no such file: nope",
    ),
    "missing config": (["check-config", "nope.yaml"], "nope.yaml"),
}


@pytest.mark.parametrize("case", sorted(CLI_CASES))
def test_cli_mistakes_get_one_line_and_status_2(case, tmp_path):
    args, words = CLI_CASES[case]
    (tmp_path / "notes.txt").write_text("not a table\n")
    proc = subprocess.run([sys.executable, "-m", "yielding", *args], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in proc.stderr, proc.stderr
    assert not any(tmp_path.glob("*.parquet"))  # nothing half-written


def test_the_version_is_one_line():
    proc = subprocess.run([sys.executable, "-m", "yielding", "--version"], capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stdout.startswith("yielding 0.") and len(proc.stdout.splitlines()) == 1


def test_an_unknown_figure_is_a_missing_rule_not_a_traceback(snakemake_exe, tmp_path):
    cmd, env = snakemake_call(snakemake_exe, tmp_path, "-n", "results/figures/fig99_nope.pdf")
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert proc.returncode != 0 and "Traceback" not in proc.stdout + proc.stderr
    assert "No rule to produce results/figures/fig99_nope.pdf" in proc.stdout + proc.stderr


def test_short_targets_are_listed_and_name_their_figure(snakemake_exe, tmp_path):
    cmd, env = snakemake_call(snakemake_exe, tmp_path, "--list-target-rules")
    listed = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True).stdout.split()
    assert {f"fig{n:02d}" for n in range(1, 12)} | {"summary", "all"} <= set(listed)
    cmd, env = snakemake_call(snakemake_exe, tmp_path, "-n", "fig07")
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True).stdout
    assert "results/figures/fig07_1pla2.pdf" in out and "fig06_1pla1" not in out


def test_config_on_the_command_line_overrides_one_key_of_the_default(snakemake_exe, tmp_path):
    """`--config results=DIR` keeps the default config (scenes, figures) and moves its outputs."""
    cmd, env = snakemake_call(snakemake_exe, tmp_path, "-n", "--config", f"results={tmp_path / 'run1'}")
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert f"{tmp_path / 'run1'}/figures/fig06_1pla1.pdf" in proc.stdout
    assert str(ROOT / "config" / "config.yaml") in proc.stdout + proc.stderr
