"""Error-bar calibration: independent replicas of one point, their scatter against the errors
they state.

For R replicas with means m_r and stated errors e_r, the scatter ratio is

    ratio = std(m_r) / median(e_r)          (1 for honest error bars)

and ``chi2/dof = sum_r (m_r - mbar)^2 / e_r^2 / (R - 1)`` (about 1). With Gaussian replicas,
``(R - 1) std^2 / s^2 ~ chi2(R - 1)`` for the true scatter s, which gives the ratio's central
confidence interval; a ratio whose 95 % interval misses 1 says the error bars are off.
"""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd
from scipy import stats

from .models import MODELS


def scatter_ratio(means, errors, level: float = 0.95) -> dict:
    """The scatter ratio of replicas, its central ``level`` confidence interval, and chi2/dof."""
    m, e = np.asarray(means, float), np.asarray(errors, float)
    R = len(m)
    if R < 3:
        raise ValueError(f"scatter ratio: {R} replicas; at least 3 needed")
    ratio = float(np.std(m, ddof=1) / np.median(e))
    q = stats.chi2.ppf([(1 + level) / 2, (1 - level) / 2], R - 1)
    low, high = ratio * np.sqrt((R - 1) / q)
    w = e**-2.0
    chi2 = float(np.sum(w * (m - np.sum(w * m) / w.sum()) ** 2))
    return {"replicas": R, "ratio": ratio, "ratio_low": float(low), "ratio_high": float(high), "level": level,
            "chi2_dof": chi2 / (R - 1), "mean": float(m.mean()), "scatter": float(np.std(m, ddof=1)),
            "median_err": float(np.median(e))}  # fmt: skip


def _replica(task) -> dict:
    from .simulate import simulate_point

    model, params, T, drive, seed, accuracy = task
    row, _ = simulate_point(model, params, T, drive, seed, accuracy)
    return row


def replicas(model: str, params: dict, T: float, drive: float, seeds, accuracy, jobs: int = 1) -> pd.DataFrame:
    """One result row per seed of the point (each an independent run of
    :func:`yielding.simulate.simulate_point`), ``jobs`` processes at a time."""
    tasks = [(model, params, T, drive, int(s), accuracy) for s in seeds]
    if jobs == 1:
        return pd.DataFrame([_replica(t) for t in tasks])
    with ProcessPoolExecutor(jobs) as pool:
        return pd.DataFrame(list(pool.map(_replica, tasks)))


def calibrate(model: str, params: dict, T: float, drive: float, seeds, accuracy, jobs: int = 1):
    """(:func:`scatter_ratio` of the replicas with the point's description, the replicas)."""
    runs = replicas(model, params, T, drive, seeds, accuracy, jobs)
    obs = MODELS[model].OBSERVABLE
    summary = scatter_ratio(runs[obs], runs[f"{obs}_err"])
    summary |= {"model": model, "T": T, MODELS[model].DRIVE: drive, "median_n_eff": float(runs["n_eff"].median()),
                "median_t_sim": float(runs["t_sim"].median()), "cpu_s": float(runs["cpu_s"].sum())}  # fmt: skip
    return summary, runs
