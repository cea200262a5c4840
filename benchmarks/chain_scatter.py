"""Error bars against the scatter of a flow curve's own points about a smooth curve.

The points of one temperature form a chain (each starts from its neighbour's state), so they
share the model's disorder key but not its realisation over the strain each one covers. The
pulls of their order-k divided differences (:func:`yielding.calibration.difference_pulls`)
are N(0, 1) for honest independent errors once k is high enough that the curve's own shape
no longer shows (it raises the ratio, less at each higher order); ``ratio`` is their root
mean square, with the central 95 % interval of the error bars' scale that the law of the same
ratio for honest errors gives (:func:`yielding.calibration.null_ratios`: the windows overlap,
so their pulls are correlated). For a stress-driven model the curve is ``log gdot`` against
``sigma`` (the points with ``gdot`` at least ``--min-snr`` errors), for a rate-driven one
``sigma`` against ``log gdot``. A row per temperature, one pooling each flow curve's T > 0 (a
T = 0 curve ends at sigma_c, where no polynomial fits), and one pooling all the files.

    python benchmarks/chain_scatter.py FLOWCURVE.parquet ... [--orders 3 5 7] [--min-snr 5]
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from yielding.calibration import difference_pulls, null_ratios, pull_ratio
from yielding.models import MODELS
from yielding.provenance import write_table

DEPENDS = ("calibration",)  # the sources its table depends on (yielding.provenance)


def curve(points: pd.DataFrame, min_snr: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(x, y, err)`` of one temperature's points, x increasing."""
    model = MODELS[points["model"].iloc[0]]
    obs, drive = model.OBSERVABLE, model.DRIVE
    p = points[points[obs] > min_snr * points[f"{obs}_err"]] if obs == "gdot" else points
    p = p.sort_values(drive)
    if obs == "gdot":
        return p[drive].to_numpy(), np.log(p[obs].to_numpy()), (p[f"{obs}_err"] / p[obs]).to_numpy()
    return np.log(p[drive].to_numpy()), p[obs].to_numpy(), p[f"{obs}_err"].to_numpy()


def pulls(curves, orders, band: bool = False) -> dict:
    """Pulls and ratio at each order of the ``curves`` (``(x, y, err)`` each), pooled; with
    ``band`` the 95 % interval of the errors' scale (the ratio over the law's quantiles)."""
    out = {}
    for k in orders:
        z = np.concatenate([difference_pulls(x, y, e, k) for x, y, e in curves])
        out |= {f"pulls_{k}": len(z), f"ratio_{k}": pull_ratio(z) if len(z) else np.nan}
        if band and len(z):
            low, high = np.quantile(null_ratios([(x, e) for x, _, e in curves], k), [0.025, 0.975])
            out |= {f"scale_{k}_low": out[f"ratio_{k}"] / high, f"scale_{k}_high": out[f"ratio_{k}"] / low}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("flowcurves", nargs="+", type=Path)
    ap.add_argument("--orders", type=int, nargs="+", default=[3, 5, 7])
    ap.add_argument("--min-snr", type=float, default=5.0)
    ap.add_argument("--out", default="results/benchmarks/chain_scatter.parquet")
    args = ap.parse_args()
    rows, everything = [], []
    for path in args.flowcurves:
        curves = {}
        for T, points in pd.read_parquet(path).groupby("T"):
            curves[T] = curve(points, args.min_snr)
            rows.append(
                {"flowcurve": path.stem, "T": f"{T:g}", "points": len(curves[T][0])} | pulls([curves[T]], args.orders)
            )
        pooled = [c for T, c in curves.items() if T > 0]
        everything += pooled
        if not pooled:
            continue
        row = {"flowcurve": path.stem, "T": "> 0", "points": sum(len(c[0]) for c in pooled)}
        rows.append(row | pulls(pooled, args.orders, band=True))
    if len(args.flowcurves) > 1:
        row = {"flowcurve": "all", "T": "> 0", "points": sum(len(c[0]) for c in everything)}
        rows.append(row | pulls(everything, args.orders, band=True))
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".3g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
