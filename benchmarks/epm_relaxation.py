"""How the EPM's mean stress relaxes from its start (zero stress, fresh thresholds): the mean over
independent replicas in windows of strain, with its standard error. The model's burn-in
(``BURN_IN_STRAIN``, dropped before the steady-state module looks for a transient) must cover
the strain by which the windows agree with the last.

    python benchmarks/epm_relaxation.py [--L 16] [--T 0.01] [--gdot 0.01] [--strain 30] [--replicas 16]
"""

import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.models import epm
from yielding.provenance import write_table

DEPENDS = ("epm",)  # the sources its table depends on (yielding.provenance)


def run(task):
    L, T, gdot, strain, seed = task
    system = epm.make_system(model_defaults("epm") | {"L": L}, T, gdot, seed)
    sample_strain = system.sample_steps * system.dt * gdot
    return system.advance(int(round(strain / sample_strain))), sample_strain


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--L", type=int, default=16)
    ap.add_argument("--T", type=float, default=0.01)
    ap.add_argument("--gdot", type=float, default=0.01)
    ap.add_argument("--strain", type=float, default=30.0)
    ap.add_argument("--replicas", type=int, default=16)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/benchmarks/epm_relaxation.parquet")
    args = ap.parse_args()
    tasks = [(args.L, args.T, args.gdot, args.strain, seed) for seed in range(1, args.replicas + 1)]
    with ProcessPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(run, tasks))
    series, sample_strain = np.array([r[0] for r in runs]), runs[0][1]
    edges = [e for e in (0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0) if e < args.strain] + [args.strain]
    rows = []
    for lo, hi in zip(edges, edges[1:], strict=False):
        window = series[:, int(lo / sample_strain) : int(hi / sample_strain)].mean(axis=1)
        rows.append(
            {
                "strain_from": lo,
                "strain_to": hi,
                "sigma": window.mean(),
                "sigma_err": window.std(ddof=1) / np.sqrt(len(window)),
            }
        )
    table = pd.DataFrame(rows)
    last = table.iloc[-1]
    table["z_vs_last"] = (table["sigma"] - last["sigma"]) / np.hypot(table["sigma_err"], last["sigma_err"])
    print(
        f"L = {args.L}, T = {args.T:g}, gdot = {args.gdot:g}, {args.replicas} replicas; burn-in strain "
        f"{epm.BURN_IN_STRAIN:g}"
    )
    print(table.to_markdown(index=False, floatfmt=".5g"))
    write_table(table.assign(L=args.L, T=args.T, gdot=args.gdot, replicas=args.replicas), args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
