"""How the PT flow curve depends on the time step dt and the tail cut-off eps.

For a few (potential, T, gdot) points, sigma is run to a fixed relative error at several
dt (eps = 1e-9) and several eps (dt = 0.01); each row reports the shift from the reference
(dt = 0.005 or eps = 1e-12) in units of the combined standard error, and the CPU time.

    python benchmarks/pt_convergence.py [--rel-err 2e-3] [--jobs 2] [--out results/benchmarks/pt_convergence.parquet]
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
from yielding.steady import run_to_steady_state

DTS = [0.005, 0.01, 0.02, 0.05]
EPSS = [1e-3, 1e-6, 1e-9, 1e-12]
POINTS = [("cuspy", 0.0, 1e-2), ("cuspy", 3e-3, 1e-2), ("cuspy", 3e-3, 1e-3), ("smooth", 3e-3, 1e-2)]


def run(task):
    potential, T, gdot, dt, eps, rel_err = task
    params = model_defaults("pt") | {"potential": potential, "dt": dt, "eps": eps}
    system = PTSystem(params, T, gdot, point_rng(1, f"{T:g}", f"{gdot:g}", f"{dt:g}", f"{eps:g}"))
    cpu = time.process_time()
    res = run_to_steady_state(system, accuracy(rel_err=rel_err, t_max=5e7, min_eff=50))
    return {"potential": potential, "T": T, "gdot": gdot, "dt": dt, "eps": eps, "sigma": res.mean,
            "sigma_err": res.stderr, "stop_reason": res.stop_reason, "cpu_s": time.process_time() - cpu}  # fmt: skip


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rel-err", type=float, default=2e-3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/benchmarks/pt_convergence.parquet")
    args = ap.parse_args()
    tasks = {(*p, dt, 1e-9, args.rel_err) for p, dt in itertools.product(POINTS, DTS)}
    tasks |= {(*p, 0.01, eps, args.rel_err) for p, eps in itertools.product(POINTS, EPSS)}
    with ProcessPoolExecutor(args.jobs) as pool:
        df = pd.DataFrame(pool.map(run, sorted(tasks)))
    rows = []
    for (pot, T, gdot), g in df.groupby(["potential", "T", "gdot"]):
        for var, ref_value, fixed in (("dt", 0.005, ("eps", 1e-9)), ("eps", 1e-12, ("dt", 0.01))):
            sub = g[g[fixed[0]] == fixed[1]].set_index(var).sort_index()
            ref = sub.loc[ref_value]
            for value, r in sub.iterrows():
                z = (
                    (r["sigma"] - ref["sigma"]) / np.hypot(r["sigma_err"], ref["sigma_err"])
                    if value != ref_value
                    else 0.0
                )
                rows.append({"potential": pot, "T": T, "gdot": gdot, "vary": var, "value": value, "sigma": r["sigma"],
                             "sigma_err": r["sigma_err"], "shift_in_sigmas": z, "cpu_s": r["cpu_s"]})  # fmt: skip
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    from yielding.io import write_parquet

    write_parquet(table, args.out)


if __name__ == "__main__":
    main()
