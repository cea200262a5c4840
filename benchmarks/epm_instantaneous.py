"""The instantaneous EPM (plastic strain sigma_i, docs: Models): the effect of dt on its thermal
branch, and the finite-size table of its T = 0 sigma_c.

``--study dt``: the flow-curve points at T = 0.003 and 0.01, gdot = 1e-4 to 1e-2 (and T = 0),
at dt = 1, 0.3 and 0.1 (or those given, and another alpha). For instantaneous events dt is
the time one avalanche generation takes, a physical parameter: the table shows what it changes, and the last column each
point's shift from the smallest dt in units of their combined error.

``--study size``: the T = 0 points at gdot = 1e-5 to 1e-3 for L = 16 to 256, and
sigma_c as the pipeline's T = 0 fit takes it (the low-rate plateau, :func:`fit_t0` with
``shape: flat``), against the paper's 0.8095 (L = 2048).

    python benchmarks/epm_instantaneous.py --study dt [--L 64] [--rel-err 1e-3] [--jobs 2] [--alpha 2]
                                           [--gdot 1e-4 1e-3 1e-2] [--temperatures 0 0.003 0.01] [--dts 1 0.3 0.1]
    python benchmarks/epm_instantaneous.py --study size [--sizes 16 32 64 128 256] [--rel-err 3e-4] [--jobs 2]
"""

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd

from yielding.analysis.fits import fit_t0
from yielding.config import accuracy, model_defaults
from yielding.models import epm
from yielding.provenance import write_table
from yielding.steady import run_to_steady_state

DEPENDS = ("epm", "steady", "analysis.fits")  # the sources its table depends on (yielding.provenance)

PAPER_SIGMA_C = 0.8095


def run(task):
    L, dt, T, gdot, rel_err, seed, alpha = task
    params = model_defaults("epm") | {
        "L": L,
        "dt": dt,
        "alpha": alpha,
        "events": "instantaneous",
        "plastic_strain": "sigma",
    }
    cpu = time.process_time()
    res = run_to_steady_state(epm.make_system(params, T, gdot, seed), accuracy(rel_err=rel_err, t_max=1e9))
    return {
        "L": L,
        "alpha": alpha,
        "dt": dt,
        "T": T,
        "gdot": gdot,
        "sigma": res.mean,
        "sigma_err": res.stderr,
        "n_eff": res.n_eff,
        "strain": res.t_sim * gdot,
        "stop_reason": res.stop_reason,
        "cpu_s": time.process_time() - cpu,
    }


def dt_study(args, pool) -> pd.DataFrame:
    tasks = [
        (args.L, dt, T, g, args.rel_err, 1, args.alpha) for dt in args.dts for T in args.temperatures for g in args.gdot
    ]
    table = pd.DataFrame(pool.map(run, tasks))
    ref = table.loc[table["dt"] == table["dt"].min(), ["T", "gdot", "sigma", "sigma_err"]]
    joined = table.merge(ref, on=["T", "gdot"], how="left", suffixes=("", "_ref"))
    table["z_vs_smallest_dt"] = (joined["sigma"] - joined["sigma_ref"]) / np.hypot(
        joined["sigma_err"], joined["sigma_err_ref"]
    )
    return table


def size_study(args, pool) -> pd.DataFrame:
    gdots = [1e-5, 3.16e-5, 1e-4, 3.16e-4, 1e-3]
    tasks = [(L, 0.1, 0.0, g, args.rel_err, 1, args.alpha) for L in args.sizes for g in gdots]
    points = pd.DataFrame(pool.map(run, tasks))
    print(points.to_markdown(index=False, floatfmt=".5g"))
    print()
    rows = []
    for L, curve in points.groupby("L"):
        fit = fit_t0(curve.assign(observable="sigma"), shape="flat")
        rows.append(
            {
                "L": L,
                "sigma_c": fit["sigma_c"],
                "sigma_c_err": fit["sigma_c_err"],
                "points": fit["n_points"],
                "gdot_max": fit["gdot_max"],
                "minus_paper": fit["sigma_c"] - PAPER_SIGMA_C,
                "cpu_s": curve["cpu_s"].sum(),
            }
        )
    return pd.DataFrame(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", choices=["dt", "size"], required=True)
    ap.add_argument("--L", type=int, default=64, help="the dt study's lattice")
    ap.add_argument("--sizes", type=int, nargs="+", default=[16, 32, 64, 128, 256], help="the size study's lattices")
    ap.add_argument("--alpha", type=float, default=model_defaults("epm")["alpha"], help="the barrier's exponent")
    ap.add_argument("--gdot", type=float, nargs="+", default=[1e-4, 1e-3, 1e-2], help="the dt study's rates")
    ap.add_argument("--temperatures", type=float, nargs="+", default=[0.0, 0.003, 0.01], help="the dt study's")
    ap.add_argument("--dts", type=float, nargs="+", default=[1.0, 0.3, 0.1], help="the dt study's time steps")
    ap.add_argument("--rel-err", type=float, default=None, help="default: 1e-3 (dt), 3e-4 (size)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=None, help="default: results/benchmarks/epm_instantaneous_STUDY.parquet")
    args = ap.parse_args()
    args.rel_err = args.rel_err or (1e-3 if args.study == "dt" else 3e-4)
    with ProcessPoolExecutor(args.jobs) as pool:
        table = (dt_study if args.study == "dt" else size_study)(args, pool)
    print(table.to_markdown(index=False, floatfmt=".5g"))
    write_table(table, args.out or f"results/benchmarks/epm_instantaneous_{args.study}.parquet", depends=DEPENDS)


if __name__ == "__main__":
    main()
