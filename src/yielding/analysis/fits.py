"""The T = 0 flow-curve fit ``gdot = A (sigma - sigma_c)^beta`` near sigma_c."""

import numpy as np
import pandas as pd
from scipy.optimize import curve_fit

MIN_POINTS = 4


def sigma_of_gdot(gdot, sigma_c, beta, log_A):
    """sigma = sigma_c + (gdot / A)^(1/beta)"""
    return sigma_c + (gdot / np.exp(log_A)) ** (1.0 / beta)


def gdot_of_sigma(sigma, sigma_c, beta, log_A):
    """gdot = A (sigma - sigma_c)^beta above sigma_c, 0 below"""
    return np.exp(log_A) * np.clip(sigma - sigma_c, 0.0, None) ** beta


def _initial_guess(sigma, gdot, w):
    """Best (sigma_c, beta, log A) over a grid of beta; for fixed beta, sigma = sigma_c + c gdot^(1/beta)
    is linear in (sigma_c, c)."""
    best = None
    for beta in np.linspace(1.0, 4.0, 61):
        X = np.column_stack([np.ones_like(gdot), gdot ** (1.0 / beta)])
        coef, *_ = np.linalg.lstsq(X * w[:, None], sigma * w, rcond=None)
        chi2 = float(np.sum(((X @ coef - sigma) * w) ** 2))
        if coef[1] > 0 and (best is None or chi2 < best[0]):
            best = (chi2, coef[0], beta, -beta * np.log(coef[1]))
    if best is None:
        raise ValueError("T = 0 fit: sigma does not grow with gdot in the fit range")
    return best[1:]


def fit_t0(
    table: pd.DataFrame,
    gdot_min: float = 0.0,
    gdot_max: float = np.inf,
    sigma_min: float = -np.inf,
    sigma_max: float = np.inf,
) -> dict:
    """Weighted least-squares fit of the flowing T = 0 points (gdot > 0) with
    ``gdot_min <= gdot <= gdot_max`` and ``sigma_min <= sigma <= sigma_max``.

    The measured variable (``sigma`` at imposed ``gdot``, or ``gdot`` at imposed ``sigma``)
    carries the error bars. Uncertainties are the square roots of the covariance diagonal
    for the stated error bars (``absolute_sigma``); ``chi2_dof`` says how well they fit.
    """
    g, s = table["gdot"], table["sigma"]
    keep = (table["T"] == 0) & (g > 0) & (g >= gdot_min) & (g <= gdot_max) & (s >= sigma_min) & (s <= sigma_max)
    rows = table[keep]
    if len(rows) < MIN_POINTS:
        raise ValueError(
            f"T = 0 fit: {len(rows)} flowing points with {gdot_min:g} <= gdot <= {gdot_max:g} and "
            f"{sigma_min:g} <= sigma <= {sigma_max:g}; at least {MIN_POINTS} needed"
        )
    measured = rows["observable"].iloc[0]
    sigma, gdot = rows["sigma"].to_numpy(float), rows["gdot"].to_numpy(float)
    value = rows[measured].to_numpy(float)
    err = np.maximum(rows[f"{measured}_err"].to_numpy(float), 1e-12 * np.abs(value))
    p0 = _initial_guess(sigma, gdot, 1.0 / err)
    f, x = (sigma_of_gdot, gdot) if measured == "sigma" else (gdot_of_sigma, sigma)
    bounds = ([-np.inf, 0.2, -np.inf], [float(sigma.min()), 20.0, np.inf])
    p0 = (min(p0[0], float(sigma.min()) - 1e-9), *p0[1:])
    popt, pcov = curve_fit(f, x, value, p0=p0, sigma=err, absolute_sigma=True, bounds=bounds, maxfev=20000)
    perr = np.sqrt(np.diag(pcov))
    chi2 = float(np.sum(((f(x, *popt) - value) / err) ** 2))
    dof = len(rows) - 3
    A = float(np.exp(popt[2]))
    return {
        "sigma_c": float(popt[0]),
        "sigma_c_err": float(perr[0]),
        "beta": float(popt[1]),
        "beta_err": float(perr[1]),
        "A": A,
        "A_err": A * float(perr[2]),
        "chi2": chi2,
        "dof": dof,
        "chi2_dof": chi2 / dof,
        "n_points": len(rows),
        "gdot_min": float(gdot.min()),
        "gdot_max": float(gdot.max()),
        "sigma_min": float(sigma.min()),
        "sigma_max": float(sigma.max()),
        "measured": measured,
    }
