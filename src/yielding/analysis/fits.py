"""The T = 0 flow-curve fit ``gdot = A (sigma - sigma_c)^beta`` near sigma_c: its fit-range rule,
its bootstrap uncertainties, the flat case (a measured sigma that does not rise with gdot has no
such law), and the effective beta over a stated range of sigma - sigma_c."""

import numpy as np
import pandas as pd
from scipy.stats import chi2 as chi2_law

from ..errors import Refused
from .least_squares import grid_guess, half_width, weighted_fit

MIN_POINTS = 4
MIN_FLAT_POINTS = 3  # the low-rate plateau: this many lowest-rate points
SHAPES = ("auto", "flat", "power_law")
P_MIN = 0.05  # a run of points is described by the power law when its chi2 p-value reaches this
N_BOOT = 400
FLAT_Z = 2.0  # a measured sigma rising by less than this many errors of its slope is flat
SEED = 0


def sigma_of_gdot(gdot, sigma_c, beta, log_A):
    """sigma = sigma_c + (gdot / A)^(1/beta)"""
    return sigma_c + (gdot / np.exp(log_A)) ** (1.0 / beta)


def gdot_of_sigma(sigma, sigma_c, beta, log_A):
    """gdot = A (sigma - sigma_c)^beta above sigma_c, 0 below"""
    return np.exp(log_A) * np.clip(sigma - sigma_c, 0.0, None) ** beta


def sigma_T0(gdot, fit_T0) -> np.ndarray:
    """sigma(gdot, 0) of a scene's T = 0 fit: ``sigma_c + (gdot / A)^(1/beta)``, or sigma_c if flat
    (up to the record's ``flat_gdot_max``)."""
    if fit_T0.get("shape") == "flat":
        return np.full(np.shape(gdot), float(fit_T0["sigma_c"]))
    return sigma_of_gdot(gdot, fit_T0["sigma_c"], fit_T0["beta"], np.log(fit_T0["A"]))


def _initial_guess(sigma, gdot, err):
    """Best (sigma_c, beta, log A) over a grid of beta; for fixed beta, sigma = sigma_c + c gdot^(1/beta)
    is linear in (sigma_c, c)."""

    def design(beta):
        return np.column_stack([np.ones_like(gdot), gdot ** (1.0 / beta)])

    best = grid_guess(np.linspace(1.0, 4.0, 61), design, sigma, err)
    if best is None:
        raise Refused("T = 0 fit: sigma does not grow with gdot in the fit range")
    beta, (sigma_c, c) = best
    return sigma_c, beta, -beta * np.log(c)


def _data(rows: pd.DataFrame):
    """(measured name, imposed values, measured values, their errors) of flow-curve rows."""
    measured = rows["observable"].iloc[0]
    imposed = "gdot" if measured == "sigma" else "sigma"
    value = rows[measured].to_numpy(float)
    err = np.maximum(rows[f"{measured}_err"].to_numpy(float), 1e-12 * np.abs(value))
    return measured, rows[imposed].to_numpy(float), value, err


def _fit_power_law(rows: pd.DataFrame):
    """The weighted fit of ``rows``, its model, abscissa, errors and bounds."""
    measured, x, value, err = _data(rows)
    sigma, gdot = rows["sigma"].to_numpy(float), rows["gdot"].to_numpy(float)
    model = sigma_of_gdot if measured == "sigma" else gdot_of_sigma
    # an imposed sigma must stay above sigma_c (gdot_of_sigma is 0 below); a measured one may not
    top = float(sigma.min()) if measured == "gdot" else np.inf
    bounds = ([-np.inf, 0.2, -np.inf], [top, 20.0, np.inf])
    p0 = _initial_guess(sigma, gdot, err)
    p0 = (min(p0[0], float(sigma.min()) - 1e-9), *p0[1:])
    return weighted_fit(model, x, value, err, p0, bounds), model, x, err, bounds


def _flat(rows: pd.DataFrame, z: float = FLAT_Z) -> dict | None:
    """The flat case, or None: a measured sigma whose weighted slope ``b`` against ln gdot is
    below ``z`` standard errors, ``b < z err_b``, does not rise with gdot, so no power law with
    beta > 0 describes it; sigma_c is then the weighted mean, its error Birge-scaled."""
    measured, _, sigma, err = _data(rows)
    if measured != "sigma" or len(rows) < 2:
        return None
    log_gdot = np.log(rows["gdot"].to_numpy(float))
    slope = weighted_fit(lambda x, a, b: a + b * x, log_gdot, sigma, err, (sigma.mean(), 0.0))
    if slope.params[1] >= z * slope.errors[1]:
        return None
    w = err**-2.0
    dof = len(sigma) - 1
    chi2 = float(np.sum(w * (sigma - np.sum(w * sigma) / w.sum()) ** 2))
    return {
        "sigma_c": float(np.sum(w * sigma) / w.sum()),
        "sigma_c_err": float(np.sqrt(max(1.0, chi2 / dof) / w.sum())),
        "slope": float(slope.params[1]),
        "slope_err": float(slope.errors[1]),
        "chi2": chi2,
        "dof": dof,
        "rule": f"flat: d sigma / d ln gdot = {slope.params[1]:.3g} +- {slope.errors[1]:.2g} < {z:g} errors; "
        "sigma_c = weighted mean",
    }


def _plateau(rows: pd.DataFrame) -> dict:
    """The low-rate limit of a T = 0 curve that rises too little for a power law: the weighted
    mean of its ``MIN_FLAT_POINTS`` lowest-rate points, with its Birge-scaled error, if they are
    flat (:func:`_flat`). A fixed set: a plateau whose length the data chose (the longest flat
    run) stated errors 1.7 times smaller than its scatter over reproductions (Statistics)."""
    low = rows.iloc[:MIN_FLAT_POINTS]  # fit_t0 has refused fewer than MIN_POINTS candidates
    flat = _flat(low)
    if flat is not None:
        return {**flat, "rows": low, "rule": f"low-rate plateau, {flat['rule']}"}
    raise Refused(
        f"T = 0 fit (shape flat): sigma rises with gdot already over the lowest {MIN_FLAT_POINTS} points; "
        "no plateau to take sigma_c from"
    )


def _flat_gdot_max(rows: pd.DataFrame) -> float:
    """The largest gdot up to which a flat curve stays flat: the end of the longest run from the
    lowest rate that :func:`_flat` takes (the range where sigma(gdot, 0) = sigma_c holds)."""
    for length in range(len(rows), MIN_FLAT_POINTS, -1):
        if _flat(rows.iloc[:length]) is not None:
            return float(rows["gdot"].iloc[length - 1])
    return float(rows["gdot"].iloc[MIN_FLAT_POINTS - 1])


def _choose_run(rows: pd.DataFrame, p_min: float):
    """The fit-range rule: the run of candidates from the lowest (in order of the imposed variable,
    nearest sigma_c, where the power law is asymptotic) up to the highest that keeps the fit's
    chi2 p-value >= p_min, of MIN_POINTS at least; if no run reaches p_min, the one with the
    largest p-value. Returns (fit, run, rule)."""
    best = None
    for length in range(len(rows), MIN_POINTS - 1, -1):
        run = rows.iloc[:length]
        try:
            fitted = _fit_power_law(run)
        except (RuntimeError, ValueError):
            continue
        if fitted[0].p_value >= p_min:
            return fitted, run, f"longest run from the lowest point with p >= {p_min:g}"
        if best is None or fitted[0].p_value > best[0][0].p_value:
            best = (fitted, run)
    if best is None:
        raise Refused(f"T = 0 fit: no run of {MIN_POINTS} or more points could be fitted")
    return (*best, f"largest p (no run from the lowest point reaches p >= {p_min:g})")


def _range_bootstrap(candidates: pd.DataFrame, fitted, fit, p_min: float, n: int, rng) -> np.ndarray:
    """(sigma_c, beta, ln A) of ``n`` replicas of the whole fit, the choice of its range
    (:func:`_choose_run`) included, so that their spread holds the range's uncertainty too. A
    replica redraws, within the error bars times the fit's Birge factor, the ``fitted`` points
    about the fit (a parametric bootstrap) and the candidates past them about their measured
    values (which the fit does not describe). A replica no run of which can be fitted leaves a
    row of NaN."""
    measured = candidates["observable"].iloc[0]
    value, err = candidates[measured].to_numpy(float), candidates[f"{measured}_err"].to_numpy(float)
    model, x = fitted
    centre = value.copy()
    centre[: len(x)] = model(x, *fit.params)  # the run is the first points of the candidates
    out = np.full((n, 3), np.nan)
    for i in range(n):
        drawn = centre + fit.scale * err * rng.standard_normal(len(value))
        if measured == "gdot":
            drawn = np.abs(drawn)  # a redrawn strain rate stays a rate
        try:
            out[i] = _choose_run(candidates.assign(**{measured: drawn}), p_min)[0][0].params
        except Refused:
            continue
    return out


def fit_t0(
    table: pd.DataFrame,
    gdot_min: float = 0.0,
    gdot_max: float = np.inf,
    sigma_min: float = -np.inf,
    sigma_max: float = np.inf,
    p_min: float = P_MIN,
    n_boot: int = N_BOOT,
    seed: int = SEED,
    shape: str = "auto",
) -> dict:
    """Weighted least-squares fit of ``gdot = A (sigma - sigma_c)^beta`` to flowing T = 0 points.

    Candidates: gdot > 0, ``gdot_min <= gdot <= gdot_max``, ``sigma_min <= sigma <= sigma_max``;
    the points fitted are the run :func:`_choose_run` picks among them. The measured variable
    (``sigma`` at imposed ``gdot``, or ``gdot`` at imposed ``sigma``) carries the error bars.
    ``*_err``: curvature errors for the stated error bars; ``*_boot_err``: half the central
    68 % range of ``n_boot`` replicas of the whole fit, range choice included
    (:func:`_range_bootstrap`), on data redrawn within the error bars times the Birge factor
    ``max(1, sqrt(chi2/dof))``.

    ``shape``: ``auto`` takes the flat record (sigma_c, no beta) when all candidates are flat
    and the power law otherwise; ``flat`` takes sigma_c as the low-rate plateau
    (:func:`_plateau`), for a model whose curve is known to rise too little for a power law (the
    instantaneous EPM); ``power_law`` never takes the flat record.
    """
    if shape not in SHAPES:
        raise Refused(f"T = 0 fit: shape = {shape!r}; one of {', '.join(SHAPES)}")
    g, s = table["gdot"], table["sigma"]
    keep = (table["T"] == 0) & (g > 0) & (g >= gdot_min) & (g <= gdot_max) & (s >= sigma_min) & (s <= sigma_max)
    candidates = table[keep]
    if len(candidates) < MIN_POINTS:
        raise Refused(
            f"T = 0 fit: {len(candidates)} flowing points with {gdot_min:g} <= gdot <= {gdot_max:g} and "
            f"{sigma_min:g} <= sigma <= {sigma_max:g}; at least {MIN_POINTS} needed"
        )
    measured = candidates["observable"].iloc[0]
    candidates = candidates.sort_values("gdot" if measured == "sigma" else "sigma")
    if shape == "flat":
        plateau = _plateau(candidates)
        record = _flat_record(plateau, plateau["rows"], len(candidates), p_min, n_boot)
        return record | {"flat_gdot_max": _flat_gdot_max(candidates)}
    flat = _flat(candidates) if shape == "auto" else None
    if flat is not None:
        record = _flat_record(flat, candidates, len(candidates), p_min, n_boot)
        return record | {"flat_gdot_max": record["gdot_max"]}
    (fit, model, x, _, _), rows, rule = _choose_run(candidates, p_min)
    samples = _range_bootstrap(candidates, (model, x), fit, p_min, n_boot, np.random.default_rng(seed))
    samples[:, 2] = np.exp(samples[:, 2])
    return _power_law_record(fit, half_width(samples)) | _points_used(
        rows, len(candidates), rule, p_min, n_boot, measured
    )


def _power_law_record(fit, boot_err: np.ndarray) -> dict:
    """A power-law T = 0 fit's parameters with curvature and bootstrap errors, and its chi2."""
    A = float(np.exp(fit.params[2]))
    return {
        "fit": "T0",
        "shape": "power_law",
        "sigma_c": float(fit.params[0]),
        "sigma_c_err": float(fit.errors[0]),
        "sigma_c_boot_err": float(boot_err[0]),
        "beta": float(fit.params[1]),
        "beta_err": float(fit.errors[1]),
        "beta_boot_err": float(boot_err[1]),
        "A": A,
        "A_err": A * float(fit.errors[2]),
        "A_boot_err": float(boot_err[2]),
        "chi2": fit.chi2,
        "dof": fit.dof,
        "chi2_dof": fit.chi2 / fit.dof,
        "p_value": fit.p_value,
        "error_scale": fit.scale,
    }


def _points_used(rows: pd.DataFrame, n_candidates: int, rule: str, p_min: float, n_boot: int, measured: str) -> dict:
    """The part of a T = 0 fit's record that says which points it used, and by which rule."""
    sigma, gdot = rows["sigma"].to_numpy(float), rows["gdot"].to_numpy(float)
    return {
        "n_points": len(rows),
        "n_candidates": n_candidates,
        "range_rule": rule,
        "p_min": p_min,
        "n_boot": n_boot,
        "gdot_min": float(gdot.min()),
        "gdot_max": float(gdot.max()),
        "sigma_min": float(sigma.min()),
        "sigma_max": float(sigma.max()),
        "measured": measured,
    }


def _flat_record(flat: dict, rows: pd.DataFrame, n_candidates: int, p_min: float, n_boot: int) -> dict:
    """The T = 0 fit's record of a flat curve: sigma_c with its error, no beta (NaN), A infinite."""
    nan = float("nan")
    return {
        "fit": "T0",
        "shape": "flat",
        "sigma_c": flat["sigma_c"],
        "sigma_c_err": flat["sigma_c_err"],
        "sigma_c_boot_err": flat["sigma_c_err"],
        "beta": nan,
        "beta_err": nan,
        "beta_boot_err": nan,
        "A": float("inf"),
        "A_err": nan,
        "A_boot_err": nan,
        "chi2": flat["chi2"],
        "dof": flat["dof"],
        "chi2_dof": flat["chi2"] / flat["dof"],
        "p_value": float(chi2_law.sf(flat["chi2"], flat["dof"])),
        "error_scale": float(np.sqrt(max(1.0, flat["chi2"] / flat["dof"]))),
        **_points_used(rows, n_candidates, flat["rule"], p_min, n_boot, "sigma"),
    }


def effective_beta(table: pd.DataFrame, sigma_c: float, dsigma_min: float, dsigma_max: float) -> dict:
    """beta of ``gdot = A (sigma - sigma_c)^beta`` with sigma_c held fixed, fitted to the flowing
    T = 0 points with ``dsigma_min <= sigma - sigma_c <= dsigma_max`` (the effective exponent of
    Fig. 4's inset); errors are Birge-scaled curvature errors."""
    ds = table["sigma"] - sigma_c
    rows = table[(table["T"] == 0) & (table["gdot"] > 0) & (ds >= dsigma_min) & (ds <= dsigma_max)]
    if len(rows) < 3:
        raise Refused(
            f"effective beta: {len(rows)} flowing T = 0 points with {dsigma_min:g} <= sigma - sigma_c <= "
            f"{dsigma_max:g} (sigma_c = {sigma_c:g}); at least 3 needed"
        )
    measured, x, value, err = _data(rows)
    slope, intercept = np.polyfit(np.log(rows["sigma"] - sigma_c), np.log(rows["gdot"]), 1)
    full = sigma_of_gdot if measured == "sigma" else gdot_of_sigma

    def model(x, beta, log_A):
        return full(x, sigma_c, beta, log_A)

    fit = weighted_fit(model, x, value, err, (slope, intercept), ([0.2, -np.inf], [20.0, np.inf]))
    return {
        "beta_eff": float(fit.params[0]),
        "beta_eff_err": float(fit.errors[0] * fit.scale),
        "A": float(np.exp(fit.params[1])),
        "chi2_dof": fit.chi2 / fit.dof if fit.dof else float("nan"),
        "n_points": len(rows),
        "dsigma_min": dsigma_min,
        "dsigma_max": dsigma_max,
        "sigma_c": sigma_c,
    }
