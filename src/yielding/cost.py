"""What a config's points cost, predicted from points already run.

A point's wall time and run length (``wall_s``, ``t_sim``) are read off the recorded points of
its scene (``results/points``): at one temperature their logs are linear in log gdot (in
sigma, for a stress-driven model) between the recorded driving values, and beyond them follow
the least-squares line through them all; between recorded temperatures they are linear in
log T, and T = 0 is read only from T = 0. Five corrections, each a scaling law:

- accuracy: a run stopped by its relative-error target lasts ``(rel_err_rec / rel_err)^2``
  times as long (the error of a mean falls as 1/sqrt(time));
- size: a lattice step costs ``L^2 log L`` (an FFT pair), for the same run length;
- step: a run of the same length takes ``dt_rec / dt`` times as many steps;
- threads: a lattice step at ``n`` FFTW threads is ``S(L, n)`` times as fast as at one
  (:func:`thread_speedup`), so a run takes ``S(L, n_rec) / S(L, n)`` times the recorded wall
  time, and its job ``n`` cores;
- machine: seconds here per second where the records ran, per kernel: the ratio of the two
  machines' times for a fixed workload (:func:`calibrate_kernels`, cached per host by
  ``yielding calibrate-kernels``).

A predicted run longer than the scene's t_max is cut there (its wall time in proportion); a
scene without records gets its model's bound (``estimated_seconds``), marked ``bound``.
"""

import heapq
import math
import time
from glob import glob
from pathlib import Path

import numpy as np
import pandas as pd

from . import layout
from .models import MODELS
from .scenes import model_defaults, scene_points
from .sources import cache_home

RECORD_COLUMNS = (
    "scene",
    "model",
    "T",
    "gdot",
    "sigma",
    "observable",
    "wall_s",
    "steps",
    "t_sim",
    "stop_reason",
    "target_rel_err",
    "host",
    "dt",
    "threads",
)

# The parallel fraction p of a lattice step with threads (FFTW's, and Numba's for the
# Hamiltonian pass), by model and L: Amdahl's S(n) = 1 / (1 - p + p / n) through the 2-thread
# speed-up S2 of the step measured by benchmarks/bench_threads.py (:func:`thread_fractions`);
# between sizes linear in log L, beyond them the nearest size's. From
# reference/bench_threads.parquet (a test holds them to it). Rerun it where the jobs run.
THREAD_FRACTION = {
    "hamiltonian": {256: 0.0, 512: 0.1, 1024: 0.63, 2048: 0.35},
    "epm": {256: 0.0, 512: 0.03, 1024: 0.31, 2048: 0.36},
}
STEP_COLUMNS = {"hamiltonian": "hamiltonian_step_speedup", "epm": "epm_step_speedup"}  # in bench_threads' table


def thread_fractions(table: pd.DataFrame) -> dict[str, dict[int, float]]:
    """:data:`THREAD_FRACTION` from a table of ``benchmarks/bench_threads.py``: at each L, ``p = 2
    (1 - 1 / S2)`` from the step's 2-thread speed-up ``S2``, at least 0, to two decimals."""
    rows = table[table["threads"] == 2].sort_values("L")
    return {
        model: {int(L): round(max(0.0, 2.0 * (1.0 - 1.0 / s)), 2) for L, s in zip(rows["L"], rows[column], strict=True)}
        for model, column in STEP_COLUMNS.items()
    }


def thread_speedup(model: str, L: float, threads: float) -> float:
    """``S(L, n) = 1 / (1 - p(L) + p(L) / n)``, the step's speed-up at ``n`` threads over one
    (:data:`THREAD_FRACTION`); 1 for a model without FFTs or one thread."""
    if threads == 1 or model not in THREAD_FRACTION or not np.isfinite(L):
        return 1.0
    table = THREAD_FRACTION[model]
    sizes = sorted(table)
    p = float(np.interp(math.log(L), np.log(sizes), [table[k] for k in sizes]))
    return 1.0 / (1.0 - p + p / threads)


def load_records(results) -> pd.DataFrame:
    """Every recorded point of the run in ``results``, with its driving value as ``drive``."""
    files = sorted(Path(p) for p in glob(layout.point(results, "*", "*", "*", "*")))
    if not files:
        return no_records()
    parts = []
    for f in files:
        row = pd.read_parquet(f)
        parts.append(row[[c for c in (*RECORD_COLUMNS, "L") if c in row]].assign(path=str(f)))
    return as_records(pd.concat(parts, ignore_index=True))


def as_records(table: pd.DataFrame) -> pd.DataFrame:
    """Result rows (points, or a flow curve's) as records: with ``L`` and the driving value ``drive``."""
    if "L" not in table:
        table = table.assign(L=np.nan)
    table = table.assign(threads=table["threads"].fillna(1) if "threads" in table else 1)
    return table.assign(drive=table["gdot"].where(table["observable"] == "sigma", table["sigma"]))


def no_records() -> pd.DataFrame:
    """The records of a run that has none."""
    return pd.DataFrame(columns=[*RECORD_COLUMNS, "L", "drive", "path"])


def _along(x: np.ndarray, y: np.ndarray, x0: float) -> float:
    """y at x0 on the broken line through (x, y) (x increasing); beyond its ends, from the end
    point with the slope of the least-squares line through all points (one point that took
    long, a cold compile say, does not tilt the extension)."""
    if len(x) == 1:
        return float(y[0])
    if x[0] <= x0 <= x[-1]:
        return float(np.interp(x0, x, y))
    slope = np.polyfit(x, y, 1)[0]
    end = 0 if x0 < x[0] else -1
    return float(y[end] + slope * (x0 - x[end]))


def _at_temperature(rows: pd.DataFrame, value: float, log_drive: bool, column: str) -> float:
    """log of ``column`` at driving ``value`` along one temperature's recorded points."""
    rows = rows.sort_values("drive")
    x = rows["drive"].to_numpy(float)
    y = np.log(rows[column].to_numpy(float))
    if log_drive:
        return _along(np.log(x), y, math.log(value))
    return _along(x, y, value)


def _log_at(rows: pd.DataFrame, T: float, value: float, log_drive: bool, column: str) -> float | None:
    """log of ``column`` at (T, value) from a scene's records; None without a record at T = 0
    for T = 0, or at T > 0 for T > 0."""
    rows = rows[(rows["T"] > 0) == (T > 0)]
    if rows.empty:
        return None
    temps = np.unique(rows["T"].to_numpy(float))
    if T == 0 or len(temps) == 1:
        return _at_temperature(rows[rows["T"] == temps[0]], value, log_drive, column)
    at = [_at_temperature(rows[rows["T"] == t], value, log_drive, column) for t in temps]
    return _along(np.log(temps), np.array(at), math.log(T))


def scaled_records(rows: pd.DataFrame, spec: dict) -> pd.DataFrame:
    """A scene's records brought to its config: ``t_sim`` times ``(rel_err_rec / rel_err)^2`` where
    the record stopped on its relative-error target, ``wall_s`` times that, ``L^2 log L`` per
    step, ``dt_rec / dt`` (where both are known) and ``S(L, n_rec) / S(L, n)`` (threads)."""
    target = float(spec["accuracy"]["rel_err"])
    stopped = (rows["stop_reason"] == "rel_err").to_numpy()
    accuracy = np.where(stopped, (rows["target_rel_err"].to_numpy(float) / target) ** 2, 1.0)
    size = np.ones(len(rows))
    if (L := spec["params"].get("L")) is not None:
        L_rec = rows["L"].to_numpy(float)
        size = (L / L_rec) ** 2 * math.log(L) / np.log(L_rec)
    steps = np.ones(len(rows))
    if (dt := spec["params"].get("dt")) is not None and "dt" in rows:
        steps = np.nan_to_num(rows["dt"].to_numpy(float) / dt, nan=1.0)
    n = spec.get("threads", 1)
    L_new = float(spec["params"].get("L", np.nan))
    n_rec = rows["threads"].to_numpy(float) if "threads" in rows else np.ones(len(rows))
    L_rec = rows["L"].to_numpy(float) if "L" in rows else np.full(len(rows), np.nan)
    rec = [thread_speedup(spec["model"], size_rec, k) for size_rec, k in zip(L_rec, n_rec, strict=True)]
    threads = np.array(rec, dtype=float) / thread_speedup(spec["model"], L_new, n)
    return rows.assign(t_sim=rows["t_sim"] * accuracy, wall_s=rows["wall_s"] * accuracy * size * steps * threads)


def predict(config: dict, records: pd.DataFrame, speed: float | dict = 1.0) -> pd.DataFrame:
    """One row per point of ``config`` (validated): ``scene, model, T, value, seconds, t_sim, basis,
    threads`` (``seconds``: wall time, on ``threads`` cores).
    ``basis``: ``record`` (read off the scene's records), ``t_max`` (that, cut where the run
    length reaches t_max) or ``bound`` (no records: the model's bound, t_sim NaN). ``speed``:
    seconds here per second where the records ran, one number or one per scene."""
    out = []
    for scene, spec in config["scenes"].items():
        module = MODELS[spec["model"]]
        rows = records[(records["scene"] == scene) & (records["model"] == spec["model"])]
        rows = scaled_records(rows, spec)
        t_max = float(spec["accuracy"]["t_max"])
        factor = speed[scene] if isinstance(speed, dict) else speed
        threads = spec.get("threads", 1)
        for p in scene_points(config, scene):
            log_wall = _log_at(rows, p.T, p.value, module.DRIVE == "gdot", "wall_s")
            if log_wall is None:
                seconds, t_sim, basis = module.estimated_seconds(spec["params"], spec["accuracy"]), math.nan, "bound"
                seconds /= thread_speedup(spec["model"], float(spec["params"].get("L", np.nan)), threads)
            else:
                t_sim = math.exp(_log_at(rows, p.T, p.value, module.DRIVE == "gdot", "t_sim"))
                seconds, basis = math.exp(log_wall) * factor, "record"
                if t_sim > t_max:
                    seconds, t_sim, basis = seconds * t_max / t_sim, t_max, "t_max"
            out.append(
                {
                    "scene": scene,
                    "model": spec["model"],
                    "T": p.T,
                    "value": p.value,
                    "seconds": seconds,
                    "t_sim": t_sim,
                    "basis": basis,
                    "threads": threads,
                }
            )
    return pd.DataFrame(out)


def makespan(seconds, cores: int, threads=None) -> float:
    """Wall time of jobs of ``seconds`` on ``cores``, longest first to the least loaded core; a
    job of ``threads`` k (default 1 each) takes the k least loaded cores, from when the last
    of them is free."""
    cores = max(1, int(cores))
    if threads is None:
        loads = [0.0] * cores
        for s in sorted(seconds, reverse=True):
            heapq.heapreplace(loads, loads[0] + s)
        return max(loads)
    loads = np.zeros(cores)
    for s, k in sorted(zip(seconds, threads, strict=True), key=lambda job: -job[0]):
        idle = np.argsort(loads)[: min(cores, int(k))]
        loads[idle] = loads[idle].max() + s
    return float(loads.max())


def job_overhead(results) -> float:
    """Median seconds a recorded simulate job spent outside its point's own ``wall_s`` (process
    start, imports, compiled-code loads, FFT plans): Snakemake's benchmark files against the
    points' records in ``results``; 0 if there are none."""
    extra = []
    for point in map(Path, glob(layout.point(results, "*", "*", "*", "*"))):
        scene, T, value = point.parts[-3], point.parts[-2], point.parts[-1]
        tsv = Path(layout.benchmark(results, "simulate", f"{scene}/{T}/{Path(value).stem}"))
        if tsv.exists():
            job = float(pd.read_csv(tsv, sep="\t")["s"].iloc[0])
            extra.append(job - float(pd.read_parquet(point)["wall_s"].iloc[0]))
    return float(np.median(extra)) if extra else 0.0


RUNTIME_MARGIN = 3.0  # a point's SLURM runtime over its predicted wall time (covers 1.5x scatter on a 2x slower node)
BOUND_MARGIN = 2.0  # without records: over the model's bound (for nodes slower than the one it was measured on)


def runtime_minutes(config: dict) -> dict[str, int]:
    """Each point's scheduler time limit in whole minutes, by its stem (``scene/T=../gdot=..``):
    ``RUNTIME_MARGIN`` times its wall time predicted from the run in ``config["runtime_from"]``
    where that run has records of its scene, else ``BOUND_MARGIN`` times its model's bound."""
    folder = config.get("runtime_from", "")
    records = load_records(folder) if folder else no_records()
    pred = predict(config, records)
    minutes = {}
    for scene in config["scenes"]:
        rows = pred[pred["scene"] == scene]
        for p, (_, r) in zip(scene_points(config, scene), rows.iterrows(), strict=True):
            margin = BOUND_MARGIN if r["basis"] == "bound" else RUNTIME_MARGIN
            minutes[p.stem] = 1 + int(margin * r["seconds"]) // 60
    return minutes


# Fixed workloads, one per kernel a scene may run: (model, params over the schema's defaults, T,
# drive, samples). Their seconds on two machines give the speed of one against the other.
KERNELS = {
    "pt_exact": ("pt", {"potential": "cuspy", "integrator": "exact", "dt": 0.05}, 0.003, 1e-3, 400000),
    "pt_euler": ("pt", {"potential": "smooth", "dt": 0.01}, 0.003, 1e-2, 160000),
    "hamiltonian": ("hamiltonian", {"L": 64}, 0.003, 0.6, 2400),
    "epm": ("epm", {"L": 64}, 0.01, 1e-3, 750),
}


def kernel_of(spec: dict) -> str:
    """Which of :data:`KERNELS` a scene runs."""
    if spec["model"] == "pt":
        return "pt_exact" if spec["params"]["integrator"] == "exact" else "pt_euler"
    return spec["model"]


def calibrate_kernels() -> dict[str, float]:
    """Seconds of each workload of :data:`KERNELS` on this machine (about 2 s each; compiled
    first, then timed)."""
    seconds = {}
    for name, (model, params, T, drive, samples) in KERNELS.items():
        make = MODELS[model].make_system
        system = make(model_defaults(model) | params, T, drive, seed=1)
        system.advance(2)  # compile, or load the compiled code
        start = time.perf_counter()
        system.advance(samples)
        seconds[name] = time.perf_counter() - start
    return seconds


def calibration_path(host: str) -> Path:
    """Where :func:`calibrate_kernels` of ``host`` is cached: ``cache_home()/kernels/HOST.json``."""
    return cache_home() / "kernels" / f"{host}.json"


def speeds(config: dict, here: dict | None, there: dict | None) -> dict[str, float]:
    """Each scene's seconds here per second there: the ratio of its kernel's calibrations, 1
    where either machine's is missing."""
    return {
        scene: (here[kernel_of(spec)] / there[kernel_of(spec)]) if here and there else 1.0
        for scene, spec in config["scenes"].items()
    }
