"""What ``yielding estimate`` prints: a config's cost per scene (points, how many of them
predicted from records, core-hours, the longest job) and its wall time on N cores, from the
records of a run already made (:mod:`yielding.cost`). Upper bounds are said to be bounds,
before the table."""

import json
import platform
from pathlib import Path

from . import samples, study
from .cost import calibration_path, job_overhead, load_records, makespan, predict, speeds


def speed(config: dict, hosts: list[str], given: float | None):
    """(seconds here per second where the records ran, how that was found): ``given``; 1 on the
    records' own machine; else from both machines' ``calibrate-kernels`` (1 where one lacks it)."""
    here = platform.node()
    if given is not None:
        return given, f"speed {given:g} as given"
    if not hosts or hosts == [here]:
        return 1.0, f"recorded on this machine ({here})" if hosts else "no records"
    calibrations = {h: calibration_path(h) for h in (here, hosts[0])}
    found = {h: json.loads(f.read_text())["seconds"] for h, f in calibrations.items() if f.exists()}
    missing = [str(f) for h, f in calibrations.items() if h not in found]
    how = (
        f"speeds from {', '.join(str(f) for f in calibrations.values())}"
        if not missing
        else f"speed 1: no calibration {', '.join(missing)} (`yielding calibrate-kernels` there)"
    )
    if len(hosts) > 1:
        how += f"; the records come from {len(hosts)} hosts, all taken at {hosts[0]}'s speed"
    return speeds(config, found.get(here), found.get(hosts[0])), how


def report(config: dict, results, cores: int, given_speed: float | None = None, of_study: bool = False) -> str:
    """The estimate of the (validated) ``config``, or of its accuracy study's new points, from
    the records in the run folder ``results``."""
    config, records = (study if of_study else samples).estimate_inputs(config, load_records(results))
    factor, how = speed(config, sorted(set(records["host"].dropna())), given_speed)
    overhead = job_overhead(results)
    pred = predict(config, records, speed=factor)
    pred["job_s"] = pred["seconds"] + overhead * (pred["scene"].map(factor) if isinstance(factor, dict) else factor)
    pred["core_s"] = pred["job_s"] * pred["threads"]  # a job of a scene's `threads` holds that many cores
    table = pred.groupby("scene", sort=False).agg(
        points=("job_s", "size"),
        from_records=("basis", lambda b: int((b != "bound").sum())),
        core_hours=("core_s", lambda s: s.sum() / 3600),
        longest_s=("job_s", "max"),
    )
    lines = []
    if bound := int((pred["basis"] == "bound").sum()):  # said first: these are not measurements
        which = "no records: upper bounds" if bound == len(pred) else f"{bound} of {len(pred)} points upper bounds"
        lines += [
            f"{which}: {bound} of them without a record of their scene in {Path(results) / 'points'}, each counts "
            "its model's upper bound (t_max reached), far above a real run; --results RUN reads a run's records",
            "",
        ]
    wall = makespan(pred["job_s"], cores, pred["threads"]) / 60
    at_most = "at most " if bound else ""
    lines += [
        table.to_markdown(floatfmt=".3g"),
        "",
        f"{len(pred)} points: {at_most}{pred['core_s'].sum() / 3600:.3g} core-hours, {overhead:.2g} s of start-up "
        f"a job included (measured in {results}); {how}",
        f"wall time on {cores} cores {at_most or 'about '}{wall:.3g} min",
    ]
    return "\n".join(lines)
