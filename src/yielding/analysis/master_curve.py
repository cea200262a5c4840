"""Master curves ``y = [sigma(gdot, 0) - sigma(gdot, T)] / T^(1/alpha)`` against ``x = gdot / T^psi``,
and their fit by ``y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha)`` (the paper's Eq. interpolacion_adimensional)."""

import numpy as np
import pandas as pd

from ..errors import Refused
from .fits import sigma_T0
from .least_squares import grid_guess, weighted_fit

BOUNDS = ([-15.0, -15.0, 0.05], [15.0, 15.0, 5.0])  # ln C, ln C', kappa


def master_y(x, C, C_prime, kappa, inv_alpha):
    """y = [C^-1 ln(C' / x^kappa + 1)]^(1/alpha)"""
    return (np.log1p(C_prime * x**-kappa) / C) ** inv_alpha


def master_points(table: pd.DataFrame, fit_T0, psi: float, inv_alpha: float, min_snr: float = 3.0) -> pd.DataFrame:
    """x, y and y_err of the T > 0 points, with sigma(gdot, 0) from the T = 0 fit (:func:`sigma_T0`).

    Points used: 0 < gdot <= the T = 0 fit's largest gdot (no extrapolation above its range; a
    flat fit's range is where the curve stays flat, ``flat_gdot_max``), a measured gdot at least
    ``min_snr`` times its error. ``y_err`` is the point's own error (sigma's,
    or gdot's through ``d sigma(gdot, 0) / d gdot``) over ``T^(1/alpha)``; the T = 0 fit's own
    uncertainty, common to every point, is left out.
    """
    measured = table["observable"].iloc[0]
    g = table["gdot"]
    top = fit_T0["flat_gdot_max"] if fit_T0.get("shape") == "flat" else fit_T0["gdot_max"]
    keep = (table["T"] > 0) & (g > 0) & (g <= top)
    if measured == "gdot":
        keep &= g >= min_snr * table["gdot_err"]
    rows = table[keep]
    T, gdot, sigma = (rows[k].to_numpy(float) for k in ("T", "gdot", "sigma"))
    s0 = sigma_T0(gdot, fit_T0)
    if measured == "sigma":
        err = rows["sigma_err"].to_numpy(float)
    else:
        err = (s0 - fit_T0["sigma_c"]) / (fit_T0["beta"] * gdot) * rows["gdot_err"].to_numpy(float)
    tx = T**inv_alpha
    return pd.DataFrame(
        {
            "T": T,
            "gdot": gdot,
            "sigma": sigma,
            "sigma_T0": s0,
            "x": gdot / T**psi,
            "y": (s0 - sigma) / tx,
            "y_err": err / tx,
        }
    )


def _initial_guess(x, y, err, inv_alpha):
    """Best (ln C, ln C', kappa) on a grid of (kappa, ln C'); for fixed ones y = c z^(1/alpha),
    z = ln(C'/x^kappa + 1), is linear in c = C^(-1/alpha)."""
    grid = [(kappa, log_cp) for kappa in np.linspace(0.1, 2.0, 20) for log_cp in np.linspace(-6.0, 8.0, 29)]
    best = grid_guess(grid, lambda g: (np.log1p(np.exp(g[1]) * x ** -g[0]) ** inv_alpha)[:, None], y, err)
    if best is None:
        raise Refused("master-curve fit: y does not decrease from positive values as x grows")
    (kappa, log_cp), (c,) = best
    return -np.log(c) / inv_alpha, log_cp, kappa


def fit_master_curve(x, y, y_err, inv_alpha: float) -> dict:
    """Weighted fit of :func:`master_y` with 1/alpha fixed: C, C' (fitted as ln C, ln C') and kappa
    inside ``BOUNDS`` (``at_bound`` says a parameter ran to one), with curvature errors times the
    Birge factor ``max(1, sqrt(chi2/dof))``."""
    x, y, y_err = (np.asarray(a, float) for a in (x, y, y_err))
    if len(x) < 4:
        raise Refused(f"master-curve fit: {len(x)} points; at least 4 needed for C, C', kappa")

    def model(x, log_C, log_cp, kappa):
        return master_y(x, np.exp(log_C), np.exp(log_cp), kappa, inv_alpha)

    p0 = _initial_guess(x, y, y_err, inv_alpha)
    fit = weighted_fit(model, x, y, y_err, p0, BOUNDS)
    err = fit.errors * fit.scale
    C, C_prime = np.exp(fit.params[:2])
    return {
        "C": float(C),
        "C_err": float(C * err[0]),
        "C_prime": float(C_prime),
        "C_prime_err": float(C_prime * err[1]),
        "kappa": float(fit.params[2]),
        "kappa_err": float(err[2]),
        "chi2": fit.chi2,
        "dof": fit.dof,
        "p_value": fit.p_value,
        "error_scale": fit.scale,
        "at_bound": bool(np.isclose(fit.params, BOUNDS, rtol=0, atol=1e-6).any()),
        "n_points": len(x),
        "inv_alpha": inv_alpha,
    }
