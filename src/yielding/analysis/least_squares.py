"""Weighted nonlinear least squares on the stated error bars, and its parametric bootstrap."""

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


def bootstrap(model, x, err, fit: Fit, n: int, rng: np.random.Generator, bounds=(-np.inf, np.inf)) -> np.ndarray:
    """Parameters refitted to ``n`` synthetic data sets ``model(x, *fit.params) + fit.scale * err * N(0, 1)``.

    Returns an ``(n, k)`` array; a refit that fails to converge leaves a row of NaN.
    """
    truth = model(x, *fit.params)
    out = np.full((n, len(fit.params)), np.nan)
    for i in range(n):
        y = truth + fit.scale * err * rng.standard_normal(len(truth))
        try:
            out[i] = weighted_fit(model, x, y, err, fit.params, bounds).params
        except (RuntimeError, ValueError):
            continue
    return out


def half_width(samples: np.ndarray) -> np.ndarray:
    """Half the central 68.27 % range of bootstrap samples, column by column: the standard error
    of a normal estimate, robust to the few replicas that run off to a bound."""
    lo, hi = np.nanpercentile(samples, ONE_SIGMA, axis=0)
    return (hi - lo) / 2.0
