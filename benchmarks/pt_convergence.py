"""How the PT flow curve depends on the time step dt, the driver's jump law and eps.

For a few (potential, T, gdot) points, sigma is run to a fixed relative error at several
dt for each noise law (eps = 1e-9), and at several eps (noise law eta_h, dt = 0.01); each
row reports the shift from the reference (dt = 0.005 of its law, or eps = 1e-12) in units of
the combined standard error, and the CPU time.

    python benchmarks/pt_convergence.py [--rel-err 2e-3] [--laws stable eta_h] [--potentials cuspy smooth]
        [--dts 0.005 0.01 0.02 0.05] [--no-eps] [--jobs 2] [--out results/benchmarks/pt_convergence.parquet]
"""

import argparse
import itertools
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd

from yielding.config import accuracy, model_defaults
from yielding.models.pt import PTSystem
from yielding.noise import point_rng
from yielding.provenance import write_table
from yielding.steady import run_to_steady_state

DEPENDS = ("pt", "steady")  # the sources its table depends on (yielding.provenance)
DTS = [0.005, 0.01, 0.02, 0.05]
EPSS = [1e-3, 1e-6, 1e-9, 1e-12]
POINTS = [("cuspy", 0.0, 1e-2), ("cuspy", 3e-3, 1e-2), ("cuspy", 3e-3, 1e-3), ("smooth", 3e-3, 1e-2)]


def run(task):
    potential, T, gdot, law, dt, eps, rel_err = task
    params = model_defaults("pt") | {"potential": potential, "dt": dt, "eps": eps, "noise_law": law}
    system = PTSystem(params, T, gdot, point_rng(1, f"{T:g}", f"{gdot:g}", f"{dt:g}", f"{eps:g}", law))
    cpu = time.process_time()
    res = run_to_steady_state(system, accuracy(rel_err=rel_err, t_max=5e7, min_eff=50))
    return {
        "potential": potential,
        "T": T,
        "gdot": gdot,
        "noise_law": law,
        "dt": dt,
        "eps": eps,
        "sigma": res.mean,
        "sigma_err": res.stderr,
        "stop_reason": res.stop_reason,
        "cpu_s": time.process_time() - cpu,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rel-err", type=float, default=2e-3)
    ap.add_argument("--laws", nargs="+", default=["stable", "eta_h"])
    ap.add_argument("--potentials", nargs="+", default=["cuspy", "smooth"])
    ap.add_argument("--dts", nargs="+", type=float, default=DTS, help="the first is the reference")
    ap.add_argument("--no-eps", action="store_true", help="leave out the eps rows")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/benchmarks/pt_convergence.parquet")
    args = ap.parse_args()
    points = [p for p in POINTS if p[0] in args.potentials]
    tasks = {(*p, law, dt, 1e-9, args.rel_err) for p, law, dt in itertools.product(points, args.laws, args.dts)}
    if not args.no_eps:
        tasks |= {(*p, "eta_h", 0.01, eps, args.rel_err) for p, eps in itertools.product(points, EPSS)}
    with ProcessPoolExecutor(args.jobs) as pool:
        df = pd.DataFrame(pool.map(run, sorted(tasks)))
    studies = [(law, "dt", args.dts[0], {"eps": 1e-9}) for law in args.laws]
    if not args.no_eps:
        studies.append(("eta_h", "eps", 1e-12, {"dt": 0.01}))
    rows = []
    for (pot, T, gdot), g in df.groupby(["potential", "T", "gdot"]):
        for law, var, ref_value, fixed in studies:
            sub = g[(g["noise_law"] == law) & (g[next(iter(fixed))] == next(iter(fixed.values())))]
            sub = sub.set_index(var).sort_index()
            ref = sub.loc[ref_value]
            for value, r in sub.iterrows():
                z = (
                    (r["sigma"] - ref["sigma"]) / np.hypot(r["sigma_err"], ref["sigma_err"])
                    if value != ref_value
                    else 0.0
                )
                rows.append(
                    {
                        "potential": pot,
                        "T": T,
                        "gdot": gdot,
                        "noise_law": law,
                        "vary": var,
                        "value": value,
                        "sigma": r["sigma"],
                        "sigma_err": r["sigma_err"],
                        "shift_in_sigmas": z,
                        "cpu_s": r["cpu_s"],
                    }
                )
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
