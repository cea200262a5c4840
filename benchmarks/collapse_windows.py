"""The free collapse fit of a scene in nested windows of temperature, towards T -> 0, the
theory's limit.

For each window, the temperatures T <= T_max for every T_max from the highest down to the
second lowest (two curves at least), the pipeline's free fit
(:func:`yielding.analysis.collapse_fit.fit_collapse`, sigma_c held at the scene's T = 0 fit as
its figure holds it, or fitted too with ``--free-sigma-c``) gives psi and 1/alpha with their
bootstrap errors and correlation, their distance d2 to the theory's (psi, 1/alpha) (the
summary's, :func:`yielding.analysis.summary.d2`; ``consistent``: d2 at most its 95 % bound),
S_min and S at the theory's exponents; ``--gdot-max`` leaves the higher rates out of every
window. Each FLOWCURVE is a run's ``flowcurves/SCENE.parquet``; the T = 0 fit and the theory's
exponents come from the same run (``fits/SCENE/T0.parquet``, ``summary.parquet``), and the
table goes to that run's ``benchmarks/collapse_windows.parquet`` (the first FLOWCURVE's run;
on its results page) unless ``--out`` says otherwise.

    python benchmarks/collapse_windows.py FLOWCURVE.parquet ... [--bootstrap 200] [--free-sigma-c] [--gdot-max G]
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from yielding.analysis.collapse_curves import select
from yielding.analysis.collapse_fit import fit_collapse, held_at
from yielding.analysis.summary import D2_MAX, d2
from yielding.provenance import write_table

DEPENDS = ("epm", "analysis.collapse_fit", "analysis.summary")  # its table's sources (yielding.provenance)


def windows(
    flow: pd.DataFrame, fit_T0: pd.Series | None, theory: tuple[float, float], n_boot: int, gdot_max: float = np.inf
) -> list[dict]:
    """A row per window T <= T_max of the flow curve's T > 0, gdot <= ``gdot_max`` (``fit_T0``
    None: sigma_c fitted)."""
    temperatures = np.unique(flow.loc[flow["T"] > 0, "T"])
    hold = held_at(fit_T0) if fit_T0 is not None else {}
    rows = []
    for T_max in temperatures[:0:-1]:
        curves = select(flow, T_max=T_max, gdot_max=gdot_max)
        fit, _ = fit_collapse(curves, theory=theory, n_boot=n_boot, window_boot=0, **hold)
        distance = d2(pd.Series(fit), *theory)
        rows.append(
            {
                "T_min": temperatures[0],
                "T_max": T_max,
                "n_temperatures": fit["n_temperatures"],
                "n_points": fit["n_points"],
                "sigma_c": fit["sigma_c"],
                "psi": fit["psi"],
                "psi_err": fit["psi_err"],
                "inv_alpha": fit["inv_alpha"],
                "inv_alpha_err": fit["inv_alpha_err"],
                "corr": fit["psi_inv_alpha_corr"],
                "d2": distance,
                "consistent": distance <= D2_MAX,
                "S_min": fit["S_min"],
                "theory_S": fit["theory_S"],
            }
        )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("flowcurves", nargs="+", type=Path)
    ap.add_argument("--bootstrap", type=int, default=200)
    ap.add_argument("--free-sigma-c", action="store_true")
    ap.add_argument("--gdot-max", type=float, default=np.inf)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    rows = []
    for path in args.flowcurves:
        scene, run = path.stem, path.parent.parent
        summary = pd.read_parquet(run / "summary.parquet").query("table == 'exponents' and scene == @scene")
        theory = tuple(summary[["theory_psi", "theory_inv_alpha"]].iloc[0].astype(float))
        fit_T0 = None if args.free_sigma_c else pd.read_parquet(run / "fits" / scene / "T0.parquet").iloc[0]
        rows += [
            {"scene": scene, "theory_psi": theory[0], "theory_inv_alpha": theory[1], **row}
            for row in windows(pd.read_parquet(path), fit_T0, theory, args.bootstrap, args.gdot_max)
        ]
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    out = args.out or args.flowcurves[0].parent.parent / "benchmarks" / "collapse_windows.parquet"
    write_table(table, out, depends=DEPENDS)


if __name__ == "__main__":
    main()
