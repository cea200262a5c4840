"""The summary: fitted values against the theory with pulls and verdicts, and its Markdown."""

import numpy as np
import pandas as pd
import pytest
from synthetic import fit_row

from yielding.analysis.records import CollapseFit, MasterCurveFit, T0Fit
from yielding.analysis.summary import summary_markdown, summary_table
from yielding.analysis.verdict import CRITERIA
from yielding.io import write_parquet

THEORY = {
    "near": {
        "psi": 0.75,
        "inv_alpha": 0.5,
        "paper": {"sigma_c": 0.7142, "beta": 1.5, "master_curve": {"C": 0.61, "kappa": 0.5}},
    },
    "bare": {"psi": 4 / 3, "inv_alpha": 2 / 3},
}
FITS = pd.DataFrame(
    [
        fit_row(
            T0Fit,
            scene="near",
            fit="T0",
            shape="power_law",
            sigma_c=0.54,
            sigma_c_boot_err=0.001,
            beta=1.45,
            beta_boot_err=0.05,
            chi2_dof=1.2,
            n_points=6,
        ),
        fit_row(
            CollapseFit,
            scene="near",
            fit="collapse",
            psi=0.70,
            psi_err=0.01,
            inv_alpha=0.49,
            inv_alpha_err=0.02,
            beta=0.70 / 0.49,
            beta_err=0.1,
            sigma_c=0.545,
            sigma_c_err=0.002,
            psi_inv_alpha_corr=0.0,
            S_min=1.3,
            theory_S=40.0,
            at_bound=False,
            psi_window_sys=0.05,
            inv_alpha_window_sys=0.0,
            psi_inv_alpha_window_corr=0.0,
        ),
        fit_row(
            MasterCurveFit,
            scene="near",
            fit="master_curve",
            C=0.7,
            C_err=0.1,
            C_prime=2.5,
            C_prime_err=0.5,
            kappa=0.45,
            kappa_err=0.05,
            chi2=20.0,
            dof=10,
            n_points=13,
            at_bound=False,
        ),
    ]
)


def test_pulls_and_verdicts():
    e = summary_table(FITS, THEORY)["exponents"].set_index("scene")
    assert e.loc["near", "beta_T0_z"] == pytest.approx(-1.0) and e.loc["near", "beta_T0_consistent"]
    assert e.loc["near", "psi_z"] == pytest.approx(-5.0) and not e.loc["near", "psi_consistent"]
    assert e.loc["near", "inv_alpha_consistent"]
    assert e.loc["near", "theory_d2"] == pytest.approx(25.0 + 0.25) and not e.loc["near", "psi_inv_alpha_consistent"]
    # with the window's systematic error (uncorrelated shifts): 0.05^2 / (0.01^2 + 0.05^2) + 0.25
    assert e.loc["near", "theory_d2_window"] == pytest.approx(0.0025 / 0.0026 + 0.25)
    assert e.loc["near", "psi_inv_alpha_consistent_window"]
    assert e.loc["bare", "theory_beta"] == pytest.approx(2.0) and np.isnan(e.loc["bare", "psi"])
    assert e.loc["near", "paper_sigma_c"] == 0.7142 and np.isnan(e.loc["bare", "paper_beta"])


def test_constants_carry_the_papers_values_where_given():
    c = summary_table(FITS, THEORY)["constants"].iloc[0]
    assert c["C"] == 0.7 and c["paper_C"] == 0.61 and np.isnan(c["paper_C_prime"]) and c["chi2_dof"] == 2.0


def test_markdown_shows_every_scene_with_its_verdicts():
    text = summary_markdown(summary_table(FITS, THEORY))
    row = next(line for line in text.split("## Exponents")[1].splitlines() if line.startswith("| near"))
    assert "1.45 ± 0.05" in row and "yes (z = -1.0)" in row and "no (z = -5.0)" in row and "0.7142, 1.5" in row
    assert "0.7 ± 0.01 (window ± 0.05)" in row and "no (d2 = 25.3); with the window: yes (d2 = 1.21)" in row
    assert any(line.startswith("| bare") for line in text.splitlines())
    assert "C = 0.7 ± 0.1" in text and "C = 0.61, kappa = 0.5" in text and "C' = 2.5 ± 0.5" in text


def test_markdown_of_a_run_whose_scenes_have_no_paper_values(tmp_path):
    """The results page reads the summary back with its all-NaN columns dropped: a run whose
    scenes give no paper values (config/epm_lowT.yaml has no paper beta) shows "-" for them."""
    from yielding.report import results_page

    tables = summary_table(FITS, {"bare": THEORY["bare"]})
    # as `yielding summary` writes it
    table = pd.concat(tables.values(), keys=tables.keys(), names=["table"]).reset_index(level=0)
    write_parquet(table, tmp_path / "summary.parquet")
    page = results_page(tmp_path).split("### Exponents")[1]
    row = next(line for line in page.splitlines() if line.startswith("| bare"))
    assert "| -, -" in row


def test_the_t0_pull_of_a_scene_with_disorder_samples_counts_their_spread():
    """beta 1.45 +- 0.05 and a second sample at 1.55: spread std(1.45, 1.55) = 0.0707, so
    z = (1.45 - 1.5) / sqrt(0.05^2 + 0.0707^2) = -0.577 (without the spread, -1.0)."""
    sample = {**FITS.iloc[0].to_dict(), "scene": "near__disorder_2", "beta": 1.55}
    e = summary_table(pd.concat([FITS, pd.DataFrame([sample])], ignore_index=True), THEORY)["exponents"]
    near = e.set_index("scene").loc["near"]
    assert near["beta_spread"] == pytest.approx(np.sqrt(0.005))
    assert near["beta_T0_z"] == pytest.approx(-0.05 / np.hypot(0.05, np.sqrt(0.005)))


def test_the_joint_bound_has_the_probability_of_the_one_dimensional_one():
    """D2_MAX bounds the region of a 2-dimensional normal law that holds what Z_MAX standard errors
    hold in one dimension (95.45 % at 2): the chi2 (2 dof) quantile at that probability, 6.18."""
    from scipy import stats

    from yielding.analysis.summary import D2_MAX, Z_MAX

    probability = stats.norm.cdf(Z_MAX) - stats.norm.cdf(-Z_MAX)
    assert D2_MAX == pytest.approx(stats.chi2.ppf(probability, 2), rel=1e-12)
    assert stats.chi2.cdf(D2_MAX, 2) == pytest.approx(stats.chi2.cdf(Z_MAX**2, 1), rel=1e-12)
    assert round(D2_MAX, 2) == 6.18


def test_the_summary_judges_each_figure_from_its_scenes_once():
    """summary_table with figures: one verdict row per figure, its criteria counted once per scene."""
    tables = summary_table(FITS, THEORY, {"f": {"scenes": ["near"], "claim": "c"}, "g": {"scenes": ["nowhere"]}})
    e, f = tables["exponents"], tables["figures"].set_index("figure")
    assert list(e.columns).count("T0_ok") == 1
    assert f.loc["f", "criteria"] == 3 and f.loc["f", "held"] == int(
        e.set_index("scene").loc["near", list(CRITERIA)].sum()
    )
    assert f.loc["g", "verdict"] == "not judged"
