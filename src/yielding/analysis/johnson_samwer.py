"""The Johnson-Samwer form: sigma at fixed strain rates as a function of T, read off the flow
curves, and its fits by the paper's Eq. (interpolacion) and regularised Eq. (interpolacion_full)."""

import numpy as np
import pandas as pd

from ..errors import Refused
from .least_squares import grid_guess, weighted_fit
from .master_curve import fit_master_curve, master_y, sigma_T0


def sigma_at_gdot(table: pd.DataFrame, levels, min_snr: float = 3.0) -> pd.DataFrame:
    """sigma(gdot, T) at each strain rate of ``levels`` and each T, by linear interpolation in
    ln gdot between the two points of that T's flow curve that bracket it (none outside its range).

    With ``t = (ln gdot - ln g_i) / (ln g_j - ln g_i)``: ``sigma = s_i + t (s_j - s_i)``;
    ``stat_err^2 = (1-t)^2 ds_i^2 + t^2 ds_j^2 + ((s_j - s_i)/(ln g_j - ln g_i))^2 ((1-t)^2 dl_i^2 + t^2 dl_j^2)``,
    ``ds`` the error of a measured sigma, ``dl = gdot_err/gdot`` that of a measured ln gdot;
    ``interp_err = |quadratic - linear|``, the quadratic through the bracket and the next point
    nearer the level (0 on a two-point curve); ``sigma_err`` adds the two in quadrature. Points
    used: gdot > 0, and a measured gdot at least ``min_snr`` times its error.
    """
    measured = table["observable"].iloc[0]
    rows = table[table["gdot"] > 0]
    if measured == "gdot":
        rows = rows[rows["gdot"] >= min_snr * rows["gdot_err"]]
    out = []
    for T, curve in rows.groupby("T"):
        curve = curve.sort_values("gdot")
        L, s = np.log(curve["gdot"].to_numpy(float)), curve["sigma"].to_numpy(float)
        ds = curve["sigma_err"].to_numpy(float) if measured == "sigma" else np.zeros_like(s)
        dl = curve["gdot_err"].to_numpy(float) / curve["gdot"].to_numpy(float) if measured == "gdot" else 0 * s
        for level in levels:
            lv = np.log(level)
            if len(L) < 2 or not L[0] <= lv <= L[-1]:
                continue
            j = int(np.clip(np.searchsorted(L, lv), 1, len(L) - 1))
            i = j - 1
            t = (lv - L[i]) / (L[j] - L[i])
            slope = (s[j] - s[i]) / (L[j] - L[i])
            linear = s[i] + t * (s[j] - s[i])
            stat = np.sqrt(
                (1 - t) ** 2 * ds[i] ** 2
                + t**2 * ds[j] ** 2
                + slope**2 * ((1 - t) ** 2 * dl[i] ** 2 + t**2 * dl[j] ** 2)
            )
            others = [k for k in (i - 1, j + 1) if 0 <= k < len(L)]
            interp = 0.0
            if others:
                k = min(others, key=lambda k: abs(L[k] - lv))
                quadratic = np.polyval(np.polyfit(L[[i, j, k]], s[[i, j, k]], 2), lv)
                interp = abs(quadratic - linear)
            out.append((T, level, linear, np.hypot(stat, interp), stat, interp))
    return pd.DataFrame(out, columns=["T", "gdot", "sigma", "sigma_err", "stat_err", "interp_err"])


def js_log(T, gdot, sigma_c, C0, C, C_prime, psi, inv_alpha, beta):
    """Eq. (interpolacion) with Eq. (sigma_de_T0):
    ``sigma = sigma_c + C0 gdot^(1/beta) - [T/C ln(C' T^psi / gdot)]^(1/alpha)``, the bracket
    taken as 0 where the log is negative (T below (gdot / C')^(1/psi)), where the form has no value."""
    T = np.asarray(T, float)
    with np.errstate(divide="ignore"):
        log = np.log(C_prime * T**psi / gdot)
    bracket = np.where(T > 0, T / C * np.clip(log, 0.0, None), 0.0)
    return sigma_c + C0 * gdot ** (1.0 / beta) - bracket**inv_alpha


def js_regularised(T, gdot, fit_T0, C, C_prime, kappa, psi, inv_alpha):
    """Eq. (interpolacion_full): ``sigma = sigma(gdot, 0) - [T/C ln(C' (T^psi/gdot)^kappa + 1)]^(1/alpha)``
    ``= sigma(gdot, 0) - T^(1/alpha) y(gdot / T^psi)``, y the master curve, sigma(gdot, 0) the T = 0 fit."""
    T = np.asarray(T, float)
    with np.errstate(divide="ignore"):
        excess = np.where(T > 0, T**inv_alpha * master_y(gdot / T**psi, C, C_prime, kappa, inv_alpha), 0.0)
    return sigma_T0(gdot, fit_T0) - excess


def fit_js_log(points: pd.DataFrame, sigma_c: float, psi: float, inv_alpha: float, beta: float) -> dict:
    """Weighted fit of :func:`js_log` to ``points`` (T, gdot, sigma, sigma_err; T = 0 included):
    C0, C, C' free (C, C' fitted as logs), sigma_c and the exponents fixed; curvature errors
    times the Birge factor ``max(1, sqrt(chi2/dof))``."""
    T, gdot, sigma, err = (points[k].to_numpy(float) for k in ("T", "gdot", "sigma", "sigma_err"))
    if len(T) < 4 or not (T > 0).any():
        raise Refused(f"Johnson-Samwer fit: {len(T)} points, {int((T > 0).sum())} at T > 0; at least 4 needed")

    def model(X, C0, log_C, log_cp):
        return js_log(X[0], X[1], sigma_c, C0, np.exp(log_C), np.exp(log_cp), psi, inv_alpha, beta)

    def design(log_cp):  # sigma - sigma_c = c0 gdot^(1/beta) - c z: linear in (c0, c) at fixed C'
        with np.errstate(divide="ignore"):
            z = np.where(T > 0, T * np.clip(np.log(np.exp(log_cp) * T**psi / gdot), 0.0, None), 0.0) ** inv_alpha
        return np.column_stack([gdot ** (1.0 / beta), -z])

    best = grid_guess(np.linspace(-4.0, 10.0, 57), design, sigma - sigma_c, err)
    if best is None:
        raise Refused("Johnson-Samwer fit: sigma does not fall with T at fixed gdot")
    log_cp, (c0, c) = best
    fit = weighted_fit(model, np.vstack([T, gdot]), sigma, err, (c0, -np.log(c) / inv_alpha, log_cp))
    e = fit.errors * fit.scale
    C, C_prime = np.exp(fit.params[1:])
    return {
        "fit": "js_log",
        "C0": float(fit.params[0]),
        "C0_err": float(e[0]),
        "C": float(C),
        "C_err": float(C * e[1]),
        "C_prime": float(C_prime),
        "C_prime_err": float(C_prime * e[2]),
        "chi2": fit.chi2,
        "dof": fit.dof,
        "p_value": fit.p_value,
        "error_scale": fit.scale,
        "n_points": len(T),
        "sigma_c": sigma_c,
        "psi": psi,
        "inv_alpha": inv_alpha,
        "beta": beta,
    }


def fit_js_regularised(points: pd.DataFrame, fit_T0, psi: float, inv_alpha: float) -> dict:
    """Fit of :func:`js_regularised` to the T > 0 ``points``: C, C', kappa free, sigma(gdot, 0) the
    T = 0 fit. At fixed (gdot, T) it is the master-curve fit of ``y = (sigma(gdot, 0) - sigma) / T^(1/alpha)``
    against ``x = gdot / T^psi`` with ``y_err = sigma_err / T^(1/alpha)``, which it calls."""
    hot = points[points["T"] > 0]
    T, gdot = hot["T"].to_numpy(float), hot["gdot"].to_numpy(float)
    tx = T**inv_alpha
    y = (sigma_T0(gdot, fit_T0) - hot["sigma"].to_numpy(float)) / tx
    fit = fit_master_curve(gdot / T**psi, y, hot["sigma_err"].to_numpy(float) / tx, inv_alpha)
    return {"fit": "js_regularised", **fit, "psi": psi, "sigma_c": float(fit_T0["sigma_c"])}
