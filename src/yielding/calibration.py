"""Error-bar calibration: independent replicas of one point, their scatter against the errors
they state.

For R replicas with means m_r and stated errors e_r, the scatter ratio is

    ratio = std(m_r) / median(e_r)          (1 for honest error bars)

and ``chi2/dof = sum_r (m_r - mbar)^2 / e_r^2 / (R - 1)`` (about 1). With Gaussian replicas,
``(R - 1) std^2 / s^2 ~ chi2(R - 1)`` for the true scatter s, which gives the ratio's central
confidence interval; a ratio whose 95 % interval misses 1 says the error bars are off.

Along a chain (the points of one flow curve, each started from its neighbour's state) the
same question has an answer without replicas: the order-k divided differences of the
curve's points,

    z_i = sum_j c_j y_{i+j} / sqrt(sum_j c_j^2 e_{i+j}^2),    c_j = 1 / prod_{m != j} (x_j - x_m),

vanish for a polynomial of degree < k, so for a smooth curve and honest independent errors
z ~ N(0, 1), and their root mean square is 1 (:func:`difference_pulls`, :func:`pull_ratio`;
a shape of the curve that the differences leave raises it, less at each higher order).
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
    return {
        "replicas": R,
        "ratio": ratio,
        "ratio_low": float(low),
        "ratio_high": float(high),
        "level": level,
        "chi2_dof": chi2 / (R - 1),
        "mean": float(m.mean()),
        "scatter": float(np.std(m, ddof=1)),
        "median_err": float(np.median(e)),
    }


def difference_pulls(x, y, err, order: int) -> np.ndarray:
    """The pulls ``z_i`` of the order-``order`` divided differences of the points ``(x, y +-
    err)``, x increasing: one per window of ``order + 1`` consecutive points (along the last
    axis of ``y``, which may hold several curves on the same x)."""
    x, y, e = (np.asarray(a, float) for a in (x, y, err))
    n = len(x) - order
    if n < 1:
        return np.empty(y.shape[:-1] + (0,))
    win = np.arange(order + 1) + np.arange(n)[:, None]  # the windows' indices
    dx = x[win][:, :, None] - x[win][:, None, :]
    np.einsum("wjj->wj", dx)[:] = 1.0
    c = 1.0 / dx.prod(axis=2)
    return np.sum(c * y[..., win], axis=-1) / np.sqrt(np.sum(c**2 * e[win] ** 2, axis=-1))


def pull_ratio(z) -> float:
    """``sqrt(mean z^2)``: the scale s of pulls whose law is N(0, s^2) (1 for honest error bars)."""
    return float(np.sqrt(np.mean(np.square(z))))


def null_ratios(curves, order: int, draws: int = 2000, seed: int = 0) -> np.ndarray:
    """The law of the pooled :func:`pull_ratio` of ``curves`` (``(x, err)`` pairs) when each
    point is off by its stated error exactly (y ~ N(0, err^2), independent): ``draws`` of it.
    The pulls of overlapping windows are correlated; this law counts that."""
    rng = np.random.default_rng(seed)
    z = [difference_pulls(x, rng.normal(0.0, e, (draws, len(e))), e, order) for x, e in curves]
    return np.sqrt(np.mean(np.square(np.concatenate(z, axis=1)), axis=1))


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
    summary |= {
        "model": model,
        "T": T,
        MODELS[model].DRIVE: drive,
        "median_n_eff": float(runs["n_eff"].median()),
        "median_t_sim": float(runs["t_sim"].median()),
        "cpu_s": float(runs["cpu_s"].sum()),
    }
    return summary, runs
