"""Whether the points went to SLURM in the batches Snakemake planned, each asking for what it needs.

    python tests/slurm/check_batches.py PLAN_LOG SLURM_LOGS

PLAN_LOG is a dry run of the SLURM run (its group jobs are the batches) and SLURM_LOGS the
plugin's log folder (``.snakemake/slurm_logs``, one ``group_NAME_simulate/JOBID.log`` per
batch). Each planned batch must be one SLURM job, no point may have gone alone, and as the
plugin runs a batch's points one after another, its job must have asked for the sum of their
runtimes, on the CPUs and with the memory of one point (``scontrol show job``: the test's
cluster sets MinJobAge=65000 s, so that it keeps every finished job: 0, which the manual
says turns purging off, stands for 2 s in SLURM 22.05).
"""

import re
import subprocess
import sys
from pathlib import Path


def planned_batches(dry_run: str) -> dict[str, list[dict]]:
    """Group name -> its batches: each one's points, summed runtime (minutes), largest cpus_per_task and mem_mb."""
    batches, batch = {}, None
    for line in dry_run.splitlines():
        if m := re.match(r"\[.*\] Group job (\S+) ", line):
            batch = {"points": 0, "runtime": 0, "cpus": 0, "mem_mb": 0}
            batches.setdefault(m.group(1), []).append(batch)
        elif line and not line.startswith(" "):  # the group's listing ended
            batch = None
        elif batch is not None and (m := re.match(r" +resources: (.*)", line)):
            res = dict(item.split("=", 1) for item in m.group(1).split(", "))
            batch["points"] += 1
            batch["runtime"] += int(res["runtime"])
            batch["cpus"] = max(batch["cpus"], int(res["cpus_per_task"]))
            batch["mem_mb"] = max(batch["mem_mb"], int(res["mem_mb"]))
    return batches


def minutes(time_limit: str) -> int:
    """SLURM's ``[DAYS-]HH:MM:SS`` in minutes."""
    days, _, hms = time_limit.rpartition("-")
    h, m, _ = (int(x) for x in hms.split(":"))
    return int(days or 0) * 1440 + h * 60 + m


def slurm_job(job_id: str) -> dict[str, str]:
    """What ``scontrol show job`` says of ``job_id``; empty when SLURM no longer knows it."""
    out = subprocess.run(["scontrol", "-o", "show", "job", job_id], capture_output=True, text=True)
    return dict(item.split("=", 1) for item in out.stdout.split() if "=" in item) if out.returncode == 0 else {}


def problems(batches: dict[str, list[dict]], logs: Path, job=slurm_job) -> list[str]:
    """Every way in which the SLURM jobs under ``logs`` differ from the planned ``batches``."""
    submitted = {}
    for path in sorted(logs.glob("group_*_simulate/*.log")):
        submitted.setdefault(path.parent.name.removeprefix("group_").removesuffix("_simulate"), []).append(path.stem)
    out = [f"{p.relative_to(logs)}: a point submitted alone" for p in logs.glob("rule_simulate/**/*.log")]
    if not batches:
        out.append("no batches planned")
    for name in sorted(batches.keys() | submitted.keys()):
        # (minutes, CPUs, memory) of each batch
        expected = sorted((b["runtime"], b["cpus"], f"{b['mem_mb']}M") for b in batches.get(name, []))
        jobs = {i: job(i) for i in submitted.get(name, [])}
        out += [f"{name}: SLURM no longer knows job {i} (purged after MinJobAge?)" for i, j in jobs.items() if not j]
        if not all(jobs.values()):
            continue
        granted = sorted((minutes(j["TimeLimit"]), int(j["NumCPUs"]), j["MinMemoryNode"]) for j in jobs.values())
        if granted != expected:
            out.append(f"{name}: SLURM jobs {submitted.get(name, [])} got {granted}, planned {expected}")
    return out


def main(argv: list[str]) -> int:
    plan, logs = Path(argv[0]), Path(argv[1])
    batches = planned_batches(plan.read_text())
    found = problems(batches, logs)
    for problem in found:
        print(problem)
    if found:
        return 1
    for name, group in sorted(batches.items()):
        for b in group:
            print(
                f"{name}: {b['points']} points in a SLURM job of {b['runtime']} min, {b['cpus']} CPU, {b['mem_mb']} MB"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
