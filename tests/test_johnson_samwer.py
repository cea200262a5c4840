"""The Johnson-Samwer analysis and the master curve: sigma read off the flow curves at fixed gdot
with its errors, and the fits of Eqs. interpolacion, interpolacion_full and interpolacion_adimensional
recover known constants with errors that cover them at the stated rate."""

import numpy as np
import pandas as pd
import pytest
from synthetic import coverage_band, flow_table

from yielding.analysis.johnson_samwer import fit_js_log, fit_js_regularised, js_log, js_regularised, sigma_at_gdot
from yielding.analysis.master_curve import fit_master_curve, master_points, master_y

PSI, INV_ALPHA, BETA = 4 / 3, 2 / 3, 2.0
FIT_T0 = pd.Series({"sigma_c": 0.08, "beta": 1.9, "A": 2.5, "gdot_max": 0.1})
LOG = {"C0": 0.4, "C": 2.0, "C_prime": 30.0}
FULL = {"C": 0.6, "C_prime": 2.0, "kappa": 0.5}
TEMPS = np.array([0.0, 0.001, 0.002, 0.003, 0.005, 0.01])
LEVELS = np.array([0.002, 0.004, 0.008, 0.016, 0.032])


def test_interpolation_in_log_gdot_is_exact_on_a_log_linear_curve_and_carries_the_errors():
    gdot = np.geomspace(1e-3, 1e-1, 6)
    sigma = 0.3 + 0.05 * np.log(gdot)
    table = flow_table(0.0, gdot, sigma, "gdot", 0.02 * gdot)
    points = sigma_at_gdot(table, [2e-3, 1e-2, 0.5])  # 0.5 lies outside the curve: no value
    assert list(points["gdot"]) == [2e-3, 1e-2]
    assert np.allclose(points["sigma"], 0.3 + 0.05 * np.log([2e-3, 1e-2]))
    assert np.allclose(points["interp_err"], 0.0, atol=1e-12)
    rng = np.random.default_rng(1)
    draws = [
        sigma_at_gdot(
            flow_table(0.0, gdot * np.exp(0.02 * rng.standard_normal(6)), sigma, "gdot", 0.02 * gdot), [2e-3]
        )["sigma"].iloc[0]
        for _ in range(500)
    ]
    assert np.std(draws) == pytest.approx(points["stat_err"].iloc[0], rel=0.15)


def test_interpolation_error_measures_the_curvature():
    gdot = np.geomspace(1e-3, 1e-1, 5)
    L = np.log(gdot)
    table = flow_table(0.0, gdot, 0.3 + 0.01 * L**2, "sigma", 1e-4)
    point = sigma_at_gdot(table, [np.sqrt(gdot[1] * gdot[2])]).iloc[0]
    exact = 0.3 + 0.01 * np.log(np.sqrt(gdot[1] * gdot[2])) ** 2
    assert point["interp_err"] == pytest.approx(abs(point["sigma"] - exact), rel=1e-6)
    assert point["sigma_err"] == pytest.approx(np.hypot(point["stat_err"], point["interp_err"]))


def _js_points(rng, model, noise=5e-4):
    T, gdot = (a.ravel() for a in np.meshgrid(TEMPS, LEVELS))
    sigma = model(T, gdot)
    return pd.DataFrame(
        {"T": T, "gdot": gdot, "sigma": sigma + noise * rng.standard_normal(len(T)), "sigma_err": noise}
    )


def _log_model(T, gdot):
    return js_log(T, gdot, FIT_T0["sigma_c"], LOG["C0"], LOG["C"], LOG["C_prime"], PSI, INV_ALPHA, BETA)


def _full_model(T, gdot):
    return js_regularised(T, gdot, FIT_T0, FULL["C"], FULL["C_prime"], FULL["kappa"], PSI, INV_ALPHA)


@pytest.mark.parametrize("form", ["log", "regularised"])
def test_johnson_samwer_fits_recover_known_constants_and_cover_them(form):
    rng = np.random.default_rng(2)
    truth = LOG if form == "log" else FULL
    model = _log_model if form == "log" else _full_model

    def fit(points):
        if form == "log":
            return fit_js_log(points, FIT_T0["sigma_c"], PSI, INV_ALPHA, BETA)
        return fit_js_regularised(points, FIT_T0, PSI, INV_ALPHA)

    one = fit(_js_points(rng, model, noise=1e-4))
    for key, value in truth.items():
        assert abs(one[key] - value) < 4 * one[f"{key}_err"], (key, one[key], one[f"{key}_err"])
    hits = []
    for _ in range(100):
        result = fit(_js_points(rng, model))
        hits += [abs(result[k] - v) <= result[f"{k}_err"] for k, v in truth.items()]
    lo, hi = coverage_band(len(hits) // len(truth))  # the constants of one fit are correlated
    assert lo <= np.mean(hits) <= hi, np.mean(hits)


def test_js_log_has_no_thermal_term_where_its_log_is_negative():
    g = 0.01
    T_star = (g / LOG["C_prime"]) ** (1 / PSI)
    cold = _log_model(np.array([0.0, 0.5 * T_star]), g)
    assert cold[0] == cold[1] == pytest.approx(FIT_T0["sigma_c"] + LOG["C0"] * g ** (1 / BETA))
    assert _log_model(np.array([2 * T_star]), g)[0] < cold[0]


def test_master_curve_fit_recovers_known_constants_and_covers_them():
    rng = np.random.default_rng(3)
    x = np.geomspace(0.05, 300, 25)
    y = master_y(x, FULL["C"], FULL["C_prime"], FULL["kappa"], INV_ALPHA)
    hits = []
    for _ in range(200):
        err = 0.01 * y
        fit = fit_master_curve(x, y + err * rng.standard_normal(len(x)), err, INV_ALPHA)
        hits += [abs(fit[k] - v) <= fit[f"{k}_err"] for k, v in FULL.items()]
    lo, hi = coverage_band(len(hits) // 3)
    assert lo <= np.mean(hits) <= hi, np.mean(hits)
    assert not fit["at_bound"] and fit["n_points"] == 25


def test_master_points_of_the_regularised_form_lie_on_the_master_curve():
    """sigma from Eq. interpolacion_full gives y = master_y(x) exactly: the two are one fit."""
    T, gdot = (a.ravel() for a in np.meshgrid(TEMPS, LEVELS))
    table = flow_table(T, gdot, _full_model(T, gdot), "sigma", 1e-4)
    points = master_points(table, FIT_T0, PSI, INV_ALPHA)
    assert len(points) == (TEMPS > 0).sum() * len(LEVELS)
    assert np.allclose(points["y"], master_y(points["x"], FULL["C"], FULL["C_prime"], FULL["kappa"], INV_ALPHA))
    assert np.allclose(points["y_err"], 1e-4 / points["T"] ** INV_ALPHA)


def test_fits_refuse_too_few_points():
    with pytest.raises(ValueError, match="master-curve fit: 3 points; at least 4"):
        fit_master_curve([1.0, 2.0, 3.0], [1.0, 0.8, 0.6], [0.1] * 3, INV_ALPHA)
    points = pd.DataFrame({"T": [0.0, 0.001], "gdot": [0.01, 0.01], "sigma": [0.1, 0.09], "sigma_err": 0.001})
    with pytest.raises(ValueError, match="Johnson-Samwer fit: 2 points"):
        fit_js_log(points, 0.08, PSI, INV_ALPHA, BETA)
