"""The batch check of `make test-slurm`: it reads a dry run's batches and catches a SLURM job that
asked for the wrong time, CPUs or memory, a missing batch and a point submitted alone."""

import pytest
from check_batches import minutes, planned_batches, problems

PLAN = """
[Sun Dec 13 09:16:08 2026]
rule trajectory:
    wildcards: fig=fig10_pt_tau, value=0.001
    resources: tmpdir=/tmp
[Sun Dec 13 09:16:08 2026] Group job points_pt_omega (jobs in lexicogr. order):

    [Sun Dec 13 09:16:08 2026]
    rule simulate:
        wildcards: scene=pt_omega, T=0.01, drive=gdot, value=0.0215443
        resources: tmpdir=/tmp, runtime=2, cpus_per_task=1, mem_mb=1000, mem=1 GB, mem_mib=954
    [Sun Dec 13 09:16:08 2026]
    rule simulate:
        wildcards: scene=pt_omega, T=0.01, drive=gdot, value=0.0464159
        resources: tmpdir=/tmp, runtime=3, cpus_per_task=1, mem_mb=1000, mem=1 GB, mem_mib=954
[Sun Dec 13 09:16:08 2026]
rule flowcurve:
    wildcards: scene=pt_omega
    resources: tmpdir=/tmp, mem_mb=1000
[Sun Dec 13 09:16:08 2026] Group job points_pt_omega (jobs in lexicogr. order):

    [Sun Dec 13 09:16:08 2026]
    rule simulate:
        wildcards: scene=pt_omega, T=0, drive=gdot, value=0.01
        resources: tmpdir=/tmp, runtime=2, cpus_per_task=1, mem_mb=1000, mem=1 GB, mem_mib=954
"""


def test_a_dry_run_gives_each_batch_its_summed_runtime():
    assert planned_batches(PLAN) == {
        "points_pt_omega": [
            {"points": 2, "runtime": 5, "cpus": 1, "mem_mb": 1000},
            {"points": 1, "runtime": 2, "cpus": 1, "mem_mb": 1000},
        ]
    }


def test_slurm_time_limits_in_minutes():
    assert minutes("00:24:00") == 24
    assert minutes("1-02:03:00") == 1563


@pytest.fixture
def logs(tmp_path):
    for job_id in ("4", "7"):
        path = tmp_path / "group_points_pt_omega_simulate" / f"{job_id}.log"
        path.parent.mkdir(exist_ok=True)
        path.touch()
    return tmp_path


def granted(jobs):
    return lambda job_id: dict(zip(("TimeLimit", "NumCPUs", "MinMemoryNode"), jobs[job_id], strict=True))


def test_batches_that_got_what_was_planned_pass(logs):
    jobs = {"4": ("00:02:00", "1", "1000M"), "7": ("00:05:00", "1", "1000M")}
    assert problems(planned_batches(PLAN), logs, granted(jobs)) == []


@pytest.mark.parametrize("wrong", [("00:02:00", "1", "1000M"), ("00:05:00", "2", "1000M"), ("00:05:00", "1", "2000M")])
def test_a_batch_that_asked_for_the_wrong_resources_fails(logs, wrong):
    jobs = {"4": ("00:02:00", "1", "1000M"), "7": wrong}
    (problem,) = problems(planned_batches(PLAN), logs, granted(jobs))
    assert problem.startswith("points_pt_omega: SLURM jobs ['4', '7']")


def test_a_missing_batch_and_a_lone_point_fail(logs):
    (logs / "group_points_pt_omega_simulate" / "7.log").unlink()
    alone = logs / "rule_simulate" / "pt_omega_0_gdot_0.01" / "9.log"
    alone.parent.mkdir(parents=True)
    alone.touch()
    found = problems(planned_batches(PLAN), logs, granted({"4": ("00:02:00", "1", "1000M")}))
    assert len(found) == 2 and "submitted alone" in found[0]


def test_no_batches_at_all_fail(tmp_path):
    assert problems({}, tmp_path) == ["no batches planned"]


def test_a_job_slurm_no_longer_knows_fails_by_name(logs):
    jobs = {"4": ("00:02:00", "1", "1000M")}
    found = problems(planned_batches(PLAN), logs, lambda i: granted(jobs)(i) if i in jobs else {})
    assert found == ["points_pt_omega: SLURM no longer knows job 7 (purged after MinJobAge?)"]
