"""The free collapse fit: the Houdayer-Hartmann measure, recovery of known exponents from curves
that collapse exactly, bootstrap errors that cover the truth, and refusal of data that cannot
constrain it."""

import numpy as np
import pandas as pd
import pytest
from synthetic import ONE_SIGMA, TWO_SIGMA, collapsing_curves, coverage_band, flow_table

from yielding.analysis.collapse_curves import select
from yielding.analysis.collapse_fit import fit_collapse, measure, window_systematic, window_variants

PT_LIKE = {"psi": 0.75, "inv_alpha": 0.5, "sigma_c": 0.55, "measured": "sigma"}
HAM_LIKE = {"psi": 4 / 3, "inv_alpha": 2 / 3, "sigma_c": 0.1, "measured": "gdot"}
SMALL = {"grid": 7, "n_boot": 20, "boot_grid": 5, "window_boot": 0}


def _truth(case):
    return case["psi"], case["inv_alpha"], case["sigma_c"]


@pytest.mark.parametrize("case", [PT_LIKE, HAM_LIKE], ids=["gdot imposed", "sigma imposed"])
def test_measure_is_near_one_at_the_truth_and_large_away_from_it(case):
    curves = select(collapsing_curves(np.random.default_rng(1), n=40, **case))
    psi, inv_alpha, sigma_c = _truth(case)
    at_truth, n = measure(curves, psi, inv_alpha, sigma_c)
    assert 0.3 < at_truth < 2.0 and n > 0.8 * len(curves.T)
    assert measure(curves, psi * 1.3, inv_alpha, sigma_c)[0] > 10 * at_truth
    assert measure(curves, psi, inv_alpha * 1.3, sigma_c)[0] > 10 * at_truth


@pytest.mark.parametrize("case", [PT_LIKE, HAM_LIKE], ids=["gdot imposed", "sigma imposed"])
def test_fit_recovers_known_exponents_and_sigma_c(case):
    curves = select(collapsing_curves(np.random.default_rng(2), n=24, **case))
    fit, table = fit_collapse(
        curves, grid=9, n_boot=30, boot_grid=7, theory=(case["psi"], case["inv_alpha"]), window_boot=0
    )
    for key, truth in zip(("psi", "inv_alpha", "sigma_c"), _truth(case), strict=True):
        assert abs(fit[key] - truth) < 4 * fit[f"{key}_err"], (key, fit[key], fit[f"{key}_err"])
    assert fit["psi_err"] < 0.1 * case["psi"] and not fit["at_bound"]
    assert fit["beta"] == pytest.approx(fit["psi"] / fit["inv_alpha"])
    assert fit["theory_S"] < 3 * max(fit["S_min"], 1.0)
    assert set(table["part"]) == {"grid", "bootstrap"} and (table["part"] == "grid").sum() == 81


def test_bootstrap_errors_cover_the_truth_at_the_stated_rate():
    """psi's and 1/alpha's intervals of one and two standard errors hold the truth 68.3 % and
    95.4 % of the time, over 100 data sets. The two exponents are correlated, so each band is
    that of one interval a data set, 3.5 binomial errors wide (a false failure in 4000 each).
    Errors 1.5 times too large put the one-error coverage at 86.6 % for normal pulls (90 % here),
    above its band; 1.5 times too small put the two-error coverage at 81.8 % (85 % here), below
    its band (the one-error band alone would miss that here: 55 %, against 49.5 % for normal
    pulls, lies inside it)."""
    rng = np.random.default_rng(3)
    pulls = []
    for seed in range(100):
        fit, _ = fit_collapse(select(collapsing_curves(rng, n=12, **PT_LIKE)), seed=seed, **SMALL)
        pulls += [abs(fit[k] - PT_LIKE[k]) / fit[f"{k}_err"] for k in ("psi", "inv_alpha")]
    for width, rate in ((1.0, ONE_SIGMA), (2.0, TWO_SIGMA)):
        lo, hi = coverage_band(len(pulls) // 2, rate)
        covered = np.mean(np.array(pulls) <= width)
        assert lo <= covered <= hi, (width, covered)


def test_a_held_sigma_c_carries_its_error_into_the_exponents():
    """sigma_c held at the truth with an error of 0.01: the replicas' sigma_c spread is that error
    (half the central 68 % of 60 normal draws, whose own spread is about 14 %: within 40 % of
    it, under 1 % false failures),
    and psi's error is larger than with sigma_c held exactly (its error drawn into each
    replica; with the draw removed the two are equal and the test fails)."""
    curves = select(collapsing_curves(np.random.default_rng(6), n=12, **PT_LIKE))
    held = {"sigma_c": PT_LIKE["sigma_c"], "grid": 7, "n_boot": 60, "boot_grid": 5, "window_boot": 0}
    exact, _ = fit_collapse(curves, **held)
    spread, _ = fit_collapse(curves, sigma_c_err=0.01, **held)
    assert exact["sigma_c_err"] == 0.0 and 0.6 * 0.01 <= spread["sigma_c_err"] <= 1.4 * 0.01
    assert spread["psi_err"] > 1.2 * exact["psi_err"]


def test_a_box_that_excludes_the_truth_is_flagged():
    curves = select(collapsing_curves(np.random.default_rng(4), n=12, **PT_LIKE))
    fit, _ = fit_collapse(curves, psi_range=(0.25, 0.5), **SMALL)
    assert fit["at_bound"] and fit["psi"] == pytest.approx(0.5)


def test_refuses_a_single_temperature():
    table = collapsing_curves(np.random.default_rng(5), temps=(0.003,), **PT_LIKE)
    with pytest.raises(ValueError, match=r"needs flow curves at 2 or more temperatures T > 0 .* \{0.003: 16\}"):
        select(table)


def test_refuses_too_few_points():
    table = collapsing_curves(np.random.default_rng(6), n=2, **PT_LIKE)
    with pytest.raises(ValueError, match="collapse fit: 4 points selected; at least 6 needed"):
        select(table.iloc[:5])  # 2, 2 and 1 points: the curve of 1 cannot bracket anything


def test_refuses_curves_whose_scaled_ranges_never_overlap():
    """Strain rates 1e-6 at T = 0.01 and 1 at T = 0.02: gdot / T^psi overlap only at psi = 20."""
    parts = [
        flow_table(T, np.geomspace(g, 2 * g, 4), 0.5 + 0.01 * np.arange(4), "sigma", 0.001)
        for T, g in ((0.01, 1e-6), (0.02, 1.0))
    ]
    curves = select(pd.concat(parts, ignore_index=True))
    with pytest.raises(ValueError, match=r"scaled ranges of the curves do not overlap .* psi in \[0.25, 2.5\]"):
        fit_collapse(curves, **SMALL)


def test_noise_level_points_of_a_measured_gdot_are_left_out():
    table = collapsing_curves(np.random.default_rng(7), **HAM_LIKE)
    table.loc[0, "gdot_err"] = table.loc[0, "gdot"]  # signal to noise 1
    assert len(select(table).T) == len(table) - 1
    assert len(select(table, min_snr=0.5).T) == len(table)


def test_window_variants_leave_out_one_edge_each():
    """Three curves of 16 rates: each variant drops the highest or lowest T (32 points left) or
    the top or bottom 4 rates of each curve (36 left); with two curves, dropping a T leaves one
    and those variants are left out."""
    curves = select(collapsing_curves(np.random.default_rng(8), **PT_LIKE))
    rates = np.unique(curves.imposed)
    variants = window_variants(curves)
    assert {k: len(v.T) for k, v in variants.items()} == {
        "without the highest T": 32,
        "without the lowest T": 32,
        "without the top imposed values": 36,
        "without the bottom imposed values": 36,
    }
    assert variants["without the highest T"].T.max() == 0.003 and variants["without the lowest T"].T.min() == 0.003
    assert variants["without the top imposed values"].imposed.max() == rates[-5]
    assert variants["without the bottom imposed values"].imposed.min() == rates[4]
    two = select(collapsing_curves(np.random.default_rng(8), temps=(0.001, 0.01), **PT_LIKE))
    assert set(window_variants(two)) == {"without the top imposed values", "without the bottom imposed values"}


def test_window_systematic_is_the_shift_beyond_what_the_smaller_data_explain():
    """sys^2 = mean of max(0, shift^2 - (err_v^2 - err^2)) over the variants inside the box: a
    variant at the fit counts 0; one shifted by 0.05 with err_v^2 - err^2 = 0.03^2 counts
    0.05^2 - 0.03^2 = 0.04^2; one shifted less than its extra error counts 0; one at the box edge
    is left out. The shifts' correlation is that of (d psi, d 1/alpha) over the variants."""
    fit = {"psi": 0.7, "psi_err": 0.04, "inv_alpha": 0.5, "inv_alpha_err": 0.01}
    e = np.hypot(0.04, 0.03)
    variants = pd.DataFrame(
        {
            "psi": [0.7, 0.75, 0.71, 2.5],
            "psi_err": [0.04, e, e, 0.01],
            "inv_alpha": [0.5, 0.5, 0.5, 1.0],
            "inv_alpha_err": [0.01] * 4,
            "at_bound": [False, False, False, True],
        }
    )
    sys = window_systematic(fit, variants)
    assert sys["n_window_variants"] == 3 and sys["inv_alpha_window_sys"] == 0.0
    assert sys["psi_window_sys"] == pytest.approx(np.sqrt(0.04**2 / 3))
    assert np.isnan(window_systematic(fit, variants.iloc[3:])["psi_window_sys"])
    # shifts along one line: their correlation is -1
    along = variants.assign(inv_alpha=lambda v: 0.5 - 0.1 * (v["psi"] - 0.7))
    assert window_systematic(fit, along)["psi_inv_alpha_window_corr"] == pytest.approx(-1.0)


def test_a_fit_with_window_variants_records_their_fits_and_its_systematic():
    """The variants' rows are the fits of :func:`window_variants` (the same search), and the
    recorded systematic is :func:`window_systematic` of them."""
    curves = select(collapsing_curves(np.random.default_rng(9), n=12, **PT_LIKE))
    fit, table = fit_collapse(curves, **{**SMALL, "window_boot": 10})
    rows = table[table["part"] == "window"].set_index("variant")
    alone, _ = fit_collapse(window_variants(curves)["without the lowest T"], **{**SMALL, "n_boot": 10})
    assert rows.loc["without the lowest T", "psi"] == alone["psi"]
    assert rows.loc["without the lowest T", "psi_err"] == alone["psi_err"]
    assert fit["psi_window_sys"] == window_systematic(fit, rows.reset_index())["psi_window_sys"]
    assert len(rows) == fit["n_window_variants"] == 4
