"""Do the fits' stated errors cover the scatter between independent reproductions?

    python benchmarks/fit_coverage.py --reproductions 8 --out results/benchmarks/fit_coverage.parquet

Reproduces one cheap scene (PT, cuspy, exact steps; T = 0, 3e-4, 1e-3, 3e-3; gdot 1e-3 to
0.1, 7 rates; rel_err 0.005) with the scene seeds 1, ..., R, and fits each as the workflow does: the
T = 0 power law, then the free collapse with sigma_c held at the T = 0 fit's (each bootstrap
replica at a draw within its error; ``--exact-hold``: at the value itself). For sigma_c,
beta, psi and 1/alpha it prints the scatter ratio std(estimates) / median(stated error) with
its 95 % interval (chi2 law of R - 1 degrees of freedom; 1 for honest errors), and the
leave-one-out coverage: the fraction of reproductions within one combined error of the mean
of the others (68 % for honest errors).
"""

import argparse

import numpy as np
import pandas as pd
from scipy.stats import chi2

from yielding.analysis.collapse_fit import fit_collapse, select
from yielding.analysis.fits import fit_t0
from yielding.analysis.flowcurve import flow_curve
from yielding.config import accuracy, model_defaults
from yielding.io import write_parquet
from yielding.simulate import simulate_point

PARAMS = {"potential": "cuspy", "integrator": "exact", "dt": 0.05, "dt_rate_exponent": 1 / 3}
TEMPERATURES = (0.0, 0.0003, 0.001, 0.003)
RATES = tuple(np.logspace(-3, -1, 7))
ACCURACY = accuracy(rel_err=0.005, t_max=1e9)
ESTIMATES = {"sigma_c": ("T0", "sigma_c", "sigma_c_boot_err"), "beta": ("T0", "beta", "beta_boot_err"),
             "psi": ("collapse", "psi", "psi_err"),
             "inv_alpha": ("collapse", "inv_alpha", "inv_alpha_err")}  # fmt: skip


def reproduce(seed: int, exact_hold: bool = False) -> dict:
    """One reproduction of the scene: its T = 0 fit and its collapse fit, as one row; with
    ``exact_hold`` the collapse holds sigma_c at the T = 0 value without its error."""
    params = model_defaults("pt") | PARAMS
    rows = [simulate_point("pt", params, T, g, seed, ACCURACY)[0] for T in TEMPERATURES for g in RATES]
    curves = flow_curve(pd.DataFrame(rows).assign(scene="s"))
    t0 = fit_t0(curves)
    held_err = 0.0 if exact_hold else t0["sigma_c_boot_err"]
    collapse, _ = fit_collapse(select(curves), sigma_c=t0["sigma_c"], sigma_c_err=held_err, grid=15, n_boot=100,
                               boot_grid=7)  # fmt: skip
    fits = {"T0": t0, "collapse": collapse}
    return {"seed": seed} | {f"{name}{suffix}": fits[fit][key] for name, (fit, *keys) in ESTIMATES.items()
                             for suffix, key in zip(("", "_err"), keys, strict=True)}  # fmt: skip


def coverage(table: pd.DataFrame) -> pd.DataFrame:
    """Per estimate: scatter ratio with its 95 % interval, and leave-one-out coverage."""
    out = []
    R = len(table)
    for name in ESTIMATES:
        x, err = table[name].to_numpy(float), table[f"{name}_err"].to_numpy(float)
        ratio = np.std(x, ddof=1) / np.median(err)
        lo, hi = (np.sqrt((R - 1) / chi2.ppf(q, R - 1)) * ratio for q in (0.975, 0.025))
        others = (x.sum() - x) / (R - 1)
        spread_others = np.array([np.median(np.delete(err, i)) for i in range(R)]) / np.sqrt(R - 1)
        within = np.abs(x - others) <= np.sqrt(err**2 + spread_others**2)
        out.append({"estimate": name, "mean": x.mean(), "std": np.std(x, ddof=1), "median_err": np.median(err),
                    "ratio": ratio, "ratio_lo": lo, "ratio_hi": hi, "coverage": within.mean()})  # fmt: skip
    return pd.DataFrame(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reproductions", type=int, default=8)
    parser.add_argument("--exact-hold", action="store_true", help="hold sigma_c without its error (as before)")
    parser.add_argument("--out", default="")
    args = parser.parse_args()
    table = pd.DataFrame([reproduce(seed, args.exact_hold) for seed in range(1, args.reproductions + 1)])
    print(table.to_markdown(index=False, floatfmt=".4g"))
    summary = coverage(table)
    print(summary.to_markdown(index=False, floatfmt=".3g"))
    if args.out:
        write_parquet(table, args.out)


if __name__ == "__main__":
    main()
