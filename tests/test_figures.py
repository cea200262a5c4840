"""Figure functions on synthetic tables: Fig. 4's effective-beta inset."""

import numpy as np
import pandas as pd
from synthetic import collapsing_curves, flow_table

from yielding.analysis.fits import fit_t0
from yielding.figures import FIGURES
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
    write_parquet(pd.DataFrame([fit_t0(table, n_boot=10)]), tmp_path / "fit.parquet")
    spec = {"kind": "flow_collapse", "scenes": ["s"], "psi": 0.75, "inv_alpha": 0.5, "effective_beta": [5e-5, 5e-3]}
    FIGURES["flow_collapse"]("fig04_test", spec, [str(tmp_path / "flow.parquet"), str(tmp_path / "fit.parquet")],
                             str(tmp_path / "fig04_test.pdf"))  # fmt: skip
    numbers = pd.read_parquet(tmp_path / "fig04_test.parquet")
    inset = numbers[numbers["kind"] == "collapse_effective_beta"]
    assert len(inset) == len(hot) and (tmp_path / "fig04_test.png").stat().st_size > 0
    assert abs(inset["beta_eff"].iloc[0] - 1.42) < 0.05
    assert inset["psi"].iloc[0] == inset["beta_eff"].iloc[0] * 0.5
    assert set(numbers["kind"]) == {"log", "collapse", "collapse_effective_beta"}
