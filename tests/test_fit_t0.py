"""The T = 0 fit gdot = A (sigma - sigma_c)^beta: it recovers known parameters, its bootstrap
errors cover the truth at the stated rate, its range rule drops what is not a power law, and
the effective beta over a stated range of sigma - sigma_c is right."""

import numpy as np
import pandas as pd
import pytest
from synthetic import coverage_band, flow_table, power_law_T0

from yielding.analysis.fits import effective_beta, fit_t0, sigma_T0
from yielding.analysis.master_curve import master_points
from yielding.cli import main
from yielding.errors import Refused

TRUE = {"sigma_c": 0.5, "beta": 1.5, "A": 2.0}


@pytest.mark.parametrize("measured", ["sigma", "gdot"])
def test_fit_recovers_known_parameters(measured):
    table = power_law_T0(np.random.default_rng(1), measured=measured, rel_err=0.003)
    fit = fit_t0(table, n_boot=100)
    for key, truth in TRUE.items():
        assert abs(fit[key] - truth) < 4 * fit[f"{key}_boot_err"], (key, fit[key], fit[f"{key}_boot_err"])
    assert fit["beta_boot_err"] < 0.1
    assert fit["n_points"] == fit["n_candidates"] == 10 and fit["measured"] == measured


def test_bootstrap_errors_cover_the_truth_at_the_stated_rate():
    """68 % of the 1-standard-error intervals of sigma_c and beta hold the truth, over 100 data
    sets (the bootstrap redoes the choice of the fit range in each replica). The band is 3.5
    binomial errors wide (a false failure in 4000); errors 1.5 times too small or too large
    cover 49.5 % or 86.6 %, outside it."""
    rng = np.random.default_rng(2)
    hits = []
    for seed in range(100):
        fit = fit_t0(power_law_T0(rng, rel_err=0.01), n_boot=50, seed=seed)
        hits += [abs(fit[k] - TRUE[k]) <= fit[f"{k}_boot_err"] for k in ("sigma_c", "beta")]
    lo, hi = coverage_band(len(hits) // 2)  # sigma_c and beta of one data set are correlated
    assert lo <= np.mean(hits) <= hi, np.mean(hits)


def test_range_rule_leaves_out_the_points_past_the_power_law():
    """Points bent away from the power law at large gdot fail the chi2 test; the run from the
    lowest gdot up stops before them, and says so."""
    rng = np.random.default_rng(3)
    table = power_law_T0(rng, rel_err=0.002, n=12)
    bend = table["gdot"] > 0.02
    table.loc[bend, "sigma"] += 0.3 * (table.loc[bend, "gdot"] - 0.02)
    fit = fit_t0(table, n_boot=50)
    assert fit["n_candidates"] == 12 and fit["n_points"] < 12
    assert fit["gdot_min"] == table["gdot"].min() and fit["gdot_max"] <= 0.03
    assert "p >= 0.05" in fit["range_rule"] and fit["p_min"] == 0.05
    assert abs(fit["beta"] - TRUE["beta"]) < 4 * fit["beta_boot_err"]


def test_fit_refuses_too_few_points():
    table = power_law_T0(np.random.default_rng(4), n=3)
    with pytest.raises(ValueError, match="3 flowing points .* at least 4 needed"):
        fit_t0(table)


def _effective(rng, beta=1.42, sigma_c=0.8, n=12):
    ds = np.geomspace(1e-4, 1e-2, n)
    gdot = 0.5 * ds**beta
    err = 0.02 * gdot
    return flow_table(0.0, gdot + err * rng.standard_normal(n), sigma_c + ds, "gdot", err)


def test_effective_beta_recovers_the_exponent_over_its_range_and_covers_it():
    """Fig. 4's inset: beta over sigma - sigma_c up to 5e-3 (of 1e-4 to 1e-2) with sigma_c held fixed."""
    rng = np.random.default_rng(5)
    one = effective_beta(_effective(rng), 0.8, 5e-5, 5e-3)
    assert one["n_points"] == 10 and one["dsigma_max"] == 5e-3
    assert abs(one["beta_eff"] - 1.42) < 4 * one["beta_eff_err"] < 0.05
    hits = []
    for _ in range(200):
        eff = effective_beta(_effective(rng), 0.8, 5e-5, 5e-3)
        hits.append(abs(eff["beta_eff"] - 1.42) <= eff["beta_eff_err"])
    lo, hi = coverage_band(len(hits))
    assert lo <= np.mean(hits) <= hi, np.mean(hits)


def test_effective_beta_refuses_a_range_with_too_few_points():
    table = _effective(np.random.default_rng(6))
    with pytest.raises(ValueError, match=r"effective beta: 1 flowing T = 0 points with 0.001 <= sigma - sigma_c"):
        effective_beta(table, 0.8, 1e-3, 1.6e-3)


def test_arrested_and_hot_points_never_enter():
    table = power_law_T0(np.random.default_rng(7), measured="gdot", rel_err=0.003)
    extra = pd.DataFrame(
        {"T": [0.0, 0.01], "gdot": [0.0, 5.0], "sigma": [0.4, 0.6], "observable": "gdot", "gdot_err": [0.0, 0.01]}
    )
    fit = fit_t0(pd.concat([table, extra], ignore_index=True), n_boot=20)
    assert fit["n_candidates"] == 10


def test_a_flat_curve_has_sigma_c_and_no_beta():
    """A measured sigma that does not rise with gdot (the instantaneous EPM's T = 0 curve) is
    recorded as flat: sigma_c the weighted mean, within its error of the truth, beta NaN; the
    T = 0 curve it implies is that constant."""
    rng = np.random.default_rng(7)
    gdot = np.geomspace(1e-5, 1e-1, 9)
    err = np.full(9, 0.001)
    fit = fit_t0(flow_table(0.0, gdot, 0.58 + err * rng.standard_normal(9), "sigma", err))
    assert fit["shape"] == "flat" and np.isnan(fit["beta"]) and fit["A"] == np.inf
    assert abs(fit["sigma_c"] - 0.58) < 3 * fit["sigma_c_err"] < 3 * 0.001
    assert np.all(sigma_T0(gdot, pd.Series(fit)) == fit["sigma_c"])


def test_the_plateau_rule_takes_sigma_c_from_the_low_rates_only():
    """``shape: flat`` (the instantaneous EPM): a curve flat at 0.81 up to gdot = 1e-3 that
    then rises by 10 errors a decade gives sigma_c from its three lowest rates alone, within 3
    errors of 0.81 (the weighted mean of the whole curve lies 10 errors above it), with at
    least the error of a mean of three (2e-4 / sqrt 3); ``auto`` calls it a power law; a curve
    that rises from its lowest rate is refused in one line."""
    rng = np.random.default_rng(11)
    gdot = np.geomspace(1e-5, 1e-1, 9)
    err = np.full(9, 2e-4)
    rise = 2e-3 * np.log10(np.maximum(gdot / 1e-3, 1.0))
    table = flow_table(0.0, gdot, 0.81 + rise + err * rng.standard_normal(9), "sigma", err)
    fit = fit_t0(table, shape="flat")
    assert fit["shape"] == "flat" and np.isnan(fit["beta"]) and fit["n_candidates"] == 9
    assert fit["n_points"] == 3 and fit["gdot_max"] == pytest.approx(gdot[2])
    assert abs(fit["sigma_c"] - 0.81) < 3 * fit["sigma_c_err"]
    assert 2e-4 / np.sqrt(3) * (1 - 1e-12) <= fit["sigma_c_err"] < 2e-4
    assert fit_t0(table, n_boot=10)["shape"] == "power_law"
    with pytest.raises(Refused, match="no plateau"):
        fit_t0(power_law_T0(rng, rel_err=0.003), shape="flat")


def test_a_flat_fit_records_where_the_curve_stays_flat_and_the_master_curve_stops_there():
    """A curve at 0.81 (within its errors) up to gdot = 1e-3 and 50 errors higher from 3.2e-3:
    the plateau takes the three lowest rates, ``flat_gdot_max`` is 1e-3 (the longest flat run,
    where sigma(gdot, 0) = sigma_c holds), and the master curve takes the thermal points up to
    1e-3, not only those up to the plateau's top (1e-4) nor those above 1e-3."""
    gdot = np.geomspace(1e-5, 1e-1, 9)
    err = np.full(9, 2e-4)
    wiggle = err * np.array([0.3, -0.5, 0.2, -0.1, 0.4, -0.3, 0.0, 0.0, 0.0])
    sigma = 0.81 + wiggle + np.where(gdot > 2e-3, 50 * err, 0.0)
    fit = fit_t0(flow_table(0.0, gdot, sigma, "sigma", err), shape="flat")
    assert fit["gdot_max"] == pytest.approx(gdot[2]) and fit["flat_gdot_max"] == pytest.approx(gdot[4])
    thermal = flow_table(0.01, gdot, sigma - 0.05, "sigma", err)
    points = master_points(thermal, pd.Series(fit), 0.75, 0.5)
    assert np.allclose(points["gdot"], gdot[:5])


def test_a_rising_curve_is_never_called_flat():
    """The flat rule leaves every power-law data set of the other tests to the power-law fit."""
    rng = np.random.default_rng(8)
    shapes = {fit_t0(power_law_T0(rng, rel_err=0.01), n_boot=10)["shape"] for _ in range(20)}
    assert shapes == {"power_law"}


def test_the_command_refuses_too_few_points_in_one_line(tmp_path, capsys):
    """`yielding fit-t0` on a curve of 3 points exits with status 2 and a message, no traceback,
    and writes no fit."""
    table = power_law_T0(np.random.default_rng(9), n=3)
    table.to_parquet(tmp_path / "curve.parquet")
    out = tmp_path / "fit.parquet"
    assert main(["fit-t0", str(tmp_path / "curve.parquet"), "--scene", "s", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "yielding fit-t0: T = 0 fit: 3 flowing points" in err and "Traceback" not in err
    assert not out.exists()
