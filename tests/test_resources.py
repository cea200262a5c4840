"""What a cluster run asks the scheduler for: each point's time limit from its model's cost
bound, and the batching of points into jobs that workflow/profiles/slurm sets."""

import math
import re

import pandas as pd
import pytest
import yaml
from test_workflow import snakemake

from conftest import ROOT, pt_defaults
from yielding import config as ycfg
from yielding.cli import main
from yielding.models import pt

PROFILE = ROOT / "workflow" / "profiles" / "slurm" / "config.yaml"


def test_the_bound_scales_with_the_steps_and_the_potential():
    params = pt_defaults()
    base = pt.estimated_seconds(params, {"t_max": 1.0e8})
    assert base > pt.STARTUP_SECONDS
    work = base - pt.STARTUP_SECONDS
    assert pt.estimated_seconds(params, {"t_max": 2.0e8}) - pt.STARTUP_SECONDS == pytest.approx(2 * work)
    assert pt.estimated_seconds({**params, "dt": params["dt"] / 2}, {"t_max": 1.0e8}) - pt.STARTUP_SECONDS == (
        pytest.approx(2 * work)
    )
    costs = [pt.estimated_seconds({**params, "potential": p}, {"t_max": 1.0e8}) for p in ("cuspy", "smooth", "omega")]
    assert costs == sorted(costs) and len(set(costs)) == 3


def test_a_point_takes_at_most_t_max_over_dt_steps(tmp_path):
    """The premise of the bound: a point whose target cannot be met stops at t_max, not later."""
    out = tmp_path / "p.parquet"
    args = ["potential=omega", "T=0.01", "gdot=0.01", "dt=0.02", "seed=3", "rel_err=1e-6", "t_max=2003.0"]
    assert main(["simulate", "pt", *args, "--out", str(out)]) == 0
    row = pd.read_parquet(out).iloc[0]
    assert row["stop_reason"] == "t_max"
    assert 0.9 * 2003.0 / 0.02 <= row["steps"] <= 2003.0 / 0.02
    assert row["wall_s"] < pt.estimated_seconds({**pt_defaults(), "potential": "omega", "dt": 0.02}, {"t_max": 2003.0})


def dry_run_jobs(exe, cwd, *args) -> list[dict]:
    """Every job a dry run lists: its rule, wildcards, resources, and batch (group name, number) or None."""
    proc = snakemake(exe, "-n", *args, cwd=cwd)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    jobs, batches = [], 0
    for line in proc.stdout.splitlines():
        if m := re.match(r"\[.*\] Group job (\S+) ", line):
            batch, batches = (m.group(1), batches), batches + 1
        elif m := re.match(r"( *)(?:local)?rule (\w+):", line):
            jobs.append({"rule": m.group(2), "batch": batch if m.group(1) else None})
        elif m := re.match(r" +(wildcards|resources): (.*)", line):
            jobs[-1][m.group(1)] = dict(item.split("=", 1) for item in m.group(2).split(", "))
    return jobs


def drawn_scenes(config) -> set[str]:
    """The scenes whose points the default target needs: those the figures draw (a trajectory
    figure runs no points) and those whose T = 0 fit the summary compares with a theory."""
    figures = {s for fig in config["figures"].values() if fig["kind"] != "trajectory" for s in fig["scenes"]}
    fitted = {s for s, spec in config["scenes"].items() if "theory" in spec and 0 in spec["temperatures"]}
    return figures | fitted


def test_each_point_asks_for_twice_its_models_bound(snakemake_exe, tmp_path):
    config_file = ROOT / "config" / "paper.yaml"
    config = ycfg.validate(yaml.safe_load(config_file.read_text()))
    jobs = [
        j for j in dry_run_jobs(snakemake_exe, tmp_path, "--configfile", str(config_file)) if j["rule"] == "simulate"
    ]
    assert {j["wildcards"]["scene"] for j in jobs} == drawn_scenes(config)
    minutes = set()
    for job in jobs:
        scene = config["scenes"][job["wildcards"]["scene"]]
        bound = ycfg.MODELS[scene["model"]].estimated_seconds(scene["params"], scene["accuracy"])
        runtime = int(job["resources"]["runtime"])
        assert runtime == 1 + int(2 * bound) // 60 and runtime * 60 >= 2 * bound
        assert job["resources"]["cpus_per_task"] == "1" and job["resources"]["mem_mb"] == "1000"
        minutes.add(runtime)
    assert len(minutes) >= 3  # at least the three PT scenes' bounds differ


def test_with_an_earlier_run_each_point_asks_for_three_times_its_predicted_wall_time(snakemake_exe, tmp_path):
    """An earlier run that recorded 100 s for every pt_cuspy point (at the config's accuracy):
    those points ask for 1 + 300 // 60 = 6 minutes; a scene it lacks, for twice its bound."""
    config_file = ROOT / "config" / "ci.yaml"
    config = ycfg.validate(yaml.safe_load(config_file.read_text()))
    earlier = tmp_path / "earlier"
    for point in ycfg.scene_points(config, "pt_cuspy"):
        row = {
            "scene": "pt_cuspy",
            "model": "pt",
            "T": point.T,
            "gdot": point.value,
            "sigma": 0.5,
            "observable": "sigma",
            "wall_s": 100.0,
            "steps": 1,
            "t_sim": 1.0,
            "stop_reason": "t_max",
            "target_rel_err": 0.02,
        }
        path = earlier / "points" / f"{point.stem}.parquet"
        path.parent.mkdir(parents=True, exist_ok=True)
        pd.DataFrame([row]).to_parquet(path)
    args = ["--configfile", str(config_file), "--config", f"runtime_from={earlier}"]
    jobs = [j for j in dry_run_jobs(snakemake_exe, tmp_path, *args) if j["rule"] == "simulate"]
    smooth = config["scenes"]["pt_smooth"]
    bound = ycfg.MODELS["pt"].estimated_seconds(smooth["params"], smooth["accuracy"])
    asked = {j["wildcards"]["scene"]: int(j["resources"]["runtime"]) for j in jobs}
    assert asked["pt_cuspy"] == 6 and asked["pt_smooth"] == 1 + int(2 * bound) // 60 != 6


def test_the_profile_leaves_site_keys_to_the_users_own():
    profile = yaml.safe_load(PROFILE.read_text())
    assert profile["executor"] == "slurm"
    # a key set in the workflow profile replaces the same key of the user's --profile
    assert not {"default-resources", "set-resources", "slurm-account", "slurm-partition"} & set(profile)


@pytest.mark.parametrize("size", [None, 5])
def test_points_go_to_the_cluster_in_batches_of_one_scene(snakemake_exe, tmp_path, size):
    """Batches of at most group-components independent points, or whole chains (one per temperature),
    of one scene; the profile's size, or one given."""
    config_file = ROOT / "config" / "ci.yaml"
    config = ycfg.validate(yaml.safe_load(config_file.read_text()))
    args = ["--configfile", str(config_file), "--workflow-profile", str(PROFILE)]
    if size is None:
        size = yaml.safe_load(PROFILE.read_text())["group-components"]["points_{scene}"]
    else:
        args += ["--group-components", f"points_{{scene}}={size}"]
    batches = {}
    for job in dry_run_jobs(snakemake_exe, tmp_path, *args):
        assert (job["batch"] is not None) == (job["rule"] == "simulate"), job
        if job["batch"] is not None:
            assert job["batch"][0] == f"points_{job['wildcards']['scene']}"
            batches.setdefault(job["batch"], []).append(job)
    for name in drawn_scenes(config):
        scene = config["scenes"][name]
        points = len(ycfg.scene_points(config, name))
        units = len(scene["temperatures"]) if scene["protocol"] == "chain" else points
        sizes = [len(jobs) for (group, _), jobs in batches.items() if group == f"points_{name}"]
        assert sum(sizes) == points and len(sizes) == math.ceil(units / size), (name, sizes)
