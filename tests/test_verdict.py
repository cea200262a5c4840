"""The verdict's criteria on hand-made summary rows, just inside and just outside each boundary,
and a figure's word from its scenes' criteria."""

import numpy as np
import pandas as pd
import pytest

from yielding.analysis.verdict import criteria, figure_verdicts

EPS = 1e-9


def row(**changes) -> pd.Series:
    """A scene that meets every criterion: beta 3/2, (psi, 1/alpha) = (3/4, 1/2) exactly."""
    base = {
        "scene": "s",
        "theory_beta": 1.5,
        "theory_psi": 0.75,
        "theory_inv_alpha": 0.5,
        "paper_sigma_c": np.nan,
        "T0_shape": "power_law",
        "beta_T0": 1.5,
        "sigma_c_T0": 0.5,
        "psi": 0.75,
        "inv_alpha": 0.5,
        "theory_S": 2.0,
        "S_min": 1.5,
        "psi_inv_alpha_consistent_window": True,
        "collapse_at_bound": False,
    }
    return pd.Series(base | changes)


def test_a_scene_on_the_theory_meets_all_three():
    c = criteria(row())
    assert c["T0_ok"] and c["collapse_ok"] and c["free_fit_ok"]


@pytest.mark.parametrize(
    "beta, ok", [(1.65 - EPS, True), (1.65 + 1e-6, False), (1.35 + EPS, True), (1.35 - 1e-6, False)]
)
def test_T0_beta_within_ten_percent(beta, ok):
    assert criteria(row(beta_T0=beta))["T0_ok"] is ok


@pytest.mark.parametrize(
    "sigma_c, ok",
    [
        (0.8095 + 0.005 - EPS, True),
        (0.8095 + 0.005 + 1e-6, False),
        (0.8095 - 0.005 + EPS, True),
        (0.8095 - 0.005 - 1e-6, False),
    ],
)
def test_a_flat_T0_curve_is_judged_by_its_plateau_against_the_papers_sigma_c(sigma_c, ok):
    flat = row(T0_shape="flat", beta_T0=np.nan, sigma_c_T0=sigma_c, paper_sigma_c=0.8095)
    assert criteria(flat)["T0_ok"] is ok


def test_a_flat_T0_curve_without_a_paper_value_holds_and_a_missing_fit_does_not():
    assert criteria(row(T0_shape="flat", beta_T0=np.nan))["T0_ok"]
    assert not criteria(row(T0_shape="flat", beta_T0=np.nan, sigma_c_T0=np.nan))["T0_ok"]
    assert not criteria(row(beta_T0=np.nan))["T0_ok"]


@pytest.mark.parametrize(
    "theory_S, S_min, ok",
    [
        (3.0 - EPS, 1.5, True),
        (3.0 + 1e-6, 1.5, False),
        (39.0, 20.0 - EPS, True),
        (39.0, 20.0 + 1e-6, False),
        (np.nan, 1.5, False),
    ],
)
def test_collapse_at_most_twice_the_best_and_a_collapse_at_all(theory_S, S_min, ok):
    assert criteria(row(theory_S=theory_S, S_min=S_min))["collapse_ok"] is ok


@pytest.mark.parametrize(
    "changes, ok",
    [
        ({"psi": 0.825 - EPS}, True),
        ({"psi": 0.825 + 1e-6}, False),
        ({"psi": 0.675 - 1e-6}, False),
        ({"inv_alpha": 0.55 - EPS}, True),
        ({"inv_alpha": 0.55 + 1e-6}, False),
        ({"inv_alpha": 0.45 - 1e-6}, False),
        ({"psi_inv_alpha_consistent_window": False}, False),
        ({"collapse_at_bound": True}, False),
        ({"psi": np.nan}, False),
    ],
)
def test_free_fit_within_ten_percent_consistent_with_its_window_and_inside_its_box(changes, ok):
    assert criteria(row(**changes))["free_fit_ok"] is ok


def test_a_figures_word_comes_from_all_its_scenes_criteria():
    good, bad_beta, bad_all = (
        row(scene="a"),
        row(scene="b", beta_T0=2.0),
        row(scene="c", beta_T0=2.0, S_min=50.0, psi=2.0),
    )
    exponents = pd.DataFrame([good, bad_beta, bad_all])
    figures = {
        "f1": {"scenes": ["a"], "claim": "x"},
        "f2": {"scenes": ["a", "b"]},
        "f3": {"scenes": ["c"]},
        "f4": {"scenes": ["c"], "cause": "the measurement M shows it"},
        "f5": {"scenes": ["pt_tau"]},
    }
    v = figure_verdicts(exponents, figures).set_index("figure")
    assert list(v["verdict"]) == ["reproduced", "partly", "not reproduced", "not reproduced", "not judged"]
    assert v.loc["f1", "cause"] == "" and v.loc["f2", "held"] == 5 and v.loc["f2", "criteria"] == 6
    assert v.loc["f2", "cause"] == "b: the T = 0 beta lies off the theory's (beta_T0)"
    assert (
        "do not collapse at any exponents" in v.loc["f3", "cause"]
        and v.loc["f4", "cause"] == "the measurement M shows it"
    )


def test_the_forest_plots_ratios_and_errors(tmp_path):
    """Ratios to the theory, the statistical error over it, and the total with the window's error
    in quadrature (3-4-5); a scene without a collapse fit has no psi row value."""
    from yielding.figures.exponents import forest, forest_numbers

    e = pd.DataFrame(
        [
            row(beta_T0=1.65, beta_T0_err=0.15, psi=0.6, psi_err=0.03, psi_window_sys=0.04, inv_alpha_err=0.01),
            row(scene="t", psi=np.nan, inv_alpha=np.nan),
        ]
    )
    n = forest_numbers(e).set_index(["scene", "exponent"])
    assert n.loc[("s", "T = 0 beta"), "ratio"] == pytest.approx(1.1)
    assert n.loc[("s", "T = 0 beta"), "ratio_total_err"] == pytest.approx(0.1)  # no window error: the stat one
    assert n.loc[("s", "psi"), "ratio"] == pytest.approx(0.8)
    assert n.loc[("s", "psi"), "ratio_stat_err"] == pytest.approx(0.04)
    assert n.loc[("s", "psi"), "ratio_total_err"] == pytest.approx(0.05 / 0.75)
    assert np.isnan(n.loc[("t", "psi"), "ratio"])
    forest(e, tmp_path / "exponents.pdf")
    assert pd.read_parquet(tmp_path / "exponents.parquet").equals(forest_numbers(e))
    assert (tmp_path / "exponents.png").stat().st_size > 0


@pytest.mark.parametrize(
    "cause, ok",
    [
        ("the T = 0 pinning force is flat (Measurements: the PT pinning force)", True),
        ("sigma_c is 0.564, not the paper's", False),
        ("beta 1.13 +- 0.09", False),
        ("rates above 1e-3", False),
        ("two\nlines", False),
    ],
)
def test_a_figures_cause_holds_no_typed_measurement(cause, ok):
    import yaml

    from conftest import ROOT
    from yielding.config import validate
    from yielding.errors import ConfigError

    config = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    config["figures"]["fig06_1pla1"]["cause"] = cause
    if ok:
        validate(config)
    else:
        with pytest.raises(ConfigError, match="figures.fig06_1pla1.cause"):
            validate(config)
