"""Figure functions on synthetic tables: Fig. 4's effective-beta inset, drawn from its fit."""

import numpy as np
import pandas as pd
from synthetic import collapsing_curves, flow_table

from yielding.analysis.collapse_measure import flow_collapse_fits
from yielding.analysis.fits import fit_t0
from yielding.analysis.records import FlowCollapseFit
from yielding.figure_kinds import KINDS
from yielding.io import write_parquet


def test_flow_collapse_draws_the_effective_beta_inset(tmp_path):
    """The inset collapses with beta fitted over [low, high] of sigma - sigma_c, psi = beta / alpha."""
    rng = np.random.default_rng(1)
    ds = np.geomspace(1e-4, 2e-2, 12)
    gdot = 0.5 * ds**1.42
    cold = flow_table(0.0, gdot * np.exp(0.01 * rng.standard_normal(12)), 0.8 + ds, "gdot", 0.01 * gdot)
    hot = collapsing_curves(rng, psi=0.71, inv_alpha=0.5, sigma_c=0.8, temps=(1e-4, 3e-4))
    table = pd.concat([cold, hot], ignore_index=True)
    write_parquet(table, tmp_path / "flow.parquet")
    fit = fit_t0(table, n_boot=10)
    write_parquet(pd.DataFrame([fit]), tmp_path / "fit.parquet")
    rows = flow_collapse_fits(table, fit["sigma_c"], 0.75, 0.5, dsigma=[5e-5, 5e-3])
    write_parquet(pd.DataFrame([FlowCollapseFit(**r).to_row() for r in rows]), tmp_path / "measure.parquet")
    spec = {"kind": "flow_collapse", "scenes": ["s"], "psi": 0.75, "inv_alpha": 0.5, "effective_beta": [5e-5, 5e-3]}
    inputs = [str(tmp_path / name) for name in ("flow.parquet", "measure.parquet", "fit.parquet")]
    KINDS["flow_collapse"].draw("fig04_test", spec, inputs, str(tmp_path / "fig04_test.pdf"))
    numbers = pd.read_parquet(tmp_path / "fig04_test.parquet")
    inset = numbers[numbers["kind"] == "collapse_effective_beta"]
    assert len(inset) == len(hot) and (tmp_path / "fig04_test.png").stat().st_size > 0
    assert abs(inset["beta_eff"].iloc[0] - 1.42) < 0.05
    assert inset["psi"].iloc[0] == inset["beta_eff"].iloc[0] * 0.5
    assert set(numbers["kind"]) == {"log", "collapse", "collapse_effective_beta"}
