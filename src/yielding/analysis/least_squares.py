"""Weighted nonlinear least squares on the stated error bars, and the spread of bootstrap replicas."""

from dataclasses import dataclass

import numpy as np
from scipy.optimize import curve_fit
from scipy.stats import chi2 as chi2_law

ONE_SIGMA = (15.865525393145708, 84.13447460685429)  # percentiles of a central 68.27 % interval


@dataclass(frozen=True)
class Fit:
    """A weighted least-squares fit: parameters, curvature errors, chi2 and its p-value.

    ``errors`` are ``sqrt(diag(cov))`` for the stated error bars (``absolute_sigma``);
    ``scale = max(1, sqrt(chi2/dof))`` is the Birge factor by which a bad fit's errors grow.
    """

    params: np.ndarray
    errors: np.ndarray
    cov: np.ndarray
    chi2: float
    dof: int
    p_value: float

    @property
    def scale(self) -> float:
        return float(np.sqrt(max(1.0, self.chi2 / self.dof))) if self.dof > 0 else 1.0


def weighted_fit(model, x, y, err, p0, bounds=(-np.inf, np.inf)) -> Fit:
    """Minimise ``chi2 = sum_i ((y_i - model(x_i, *p)) / err_i)^2`` (scipy ``curve_fit``)."""
    popt, pcov = curve_fit(model, x, y, p0=p0, sigma=err, absolute_sigma=True, bounds=bounds, maxfev=20000)
    chi2 = float(np.sum(((model(x, *popt) - y) / err) ** 2))
    dof = len(y) - len(popt)
    p_value = float(chi2_law.sf(chi2, dof)) if dof > 0 else float("nan")
    return Fit(popt, np.sqrt(np.diag(pcov)), pcov, chi2, dof, p_value)


def half_width(samples: np.ndarray) -> np.ndarray:
    """Half the central 68.27 % range of bootstrap samples, column by column: the standard error
    of a normal estimate, robust to the few replicas that run off to a bound."""
    lo, hi = np.nanpercentile(samples, ONE_SIGMA, axis=0)
    return (hi - lo) / 2.0


def grid_guess(grid, design, y, err):
    """A start for a nonlinear fit whose model is linear in its other parameters at each node of
    ``grid``: ``y ~ design(node) @ coef`` by least squares weighted by ``1/err`` at each node,
    kept where the last coefficient is positive. Returns ``(node, coef)`` of the least chi2, or
    None where no node keeps it."""
    best = None
    for node in grid:
        X = design(node)
        coef, *_ = np.linalg.lstsq(X / err[:, None], y / err, rcond=None)
        chi2 = float(np.sum(((X @ coef - y) / err) ** 2))
        if coef[-1] > 0 and (best is None or chi2 < best[0]):
            best = (chi2, node, coef)
    return None if best is None else best[1:]
