"""The Euler integrator's own error in the PT flow curve, apart from the driver's noise.

Runs at T = 0 share one path of the driver's stable jumps: the finest step draws them, and a
step m times longer takes m^(-H) times the sum of each m consecutive ones, which has exactly
the stable law at the longer step (``noise_law: stable``). The difference in sigma between a
coarse run and the finest is then the integrator's error on that path, with the noise's
scatter mostly cancelled; its error bar comes from 20 batch means of the difference.

    python benchmarks/pt_integrator_error.py [--potential smooth] [--gdot 1e-2] [--t 4e4]
        [--fine-dt 0.0025] [--dt 0.01 0.02 0.04 0.1]
"""

import argparse

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.models.pt import PTSystem
from yielding.noise import sample_stable
from yielding.provenance import write_table

DEPENDS = ("pt", "noise")  # the sources its table depends on (yielding.provenance)
BATCHES = 20


class Jumps:
    """Stands in for a system's ``draw_jumps``: serves a fixed array of jumps in order."""

    def __init__(self, jumps):
        self.jumps, self.at = jumps, 0

    def __call__(self, out, work):
        out[:] = self.jumps[self.at : self.at + out.size]
        self.at += out.size


def block_sigmas(params, gdot, dt, jumps):
    """sigma per batch of a T = 0 run at step dt driven by ``jumps`` (one per step)."""
    system = PTSystem({**params, "dt": dt}, 0.0, gdot, np.random.default_rng(0))
    system.draw_jumps = Jumps(jumps)
    return system.run(BATCHES, jumps.size // BATCHES)["sigma"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--potential", default="smooth", choices=["cuspy", "smooth", "omega"])
    ap.add_argument("--gdot", type=float, default=1e-2)
    ap.add_argument("--t", type=float, default=4e4, help="simulated time of each run")
    ap.add_argument("--fine-dt", type=float, default=0.0025)
    ap.add_argument("--dt", type=float, nargs="+", default=[0.01, 0.02, 0.04, 0.1])
    ap.add_argument("--out", default="results/benchmarks/pt_integrator_error.parquet")
    args = ap.parse_args()
    params = model_defaults("pt") | {"potential": args.potential, "noise_law": "stable"}
    ms = [round(dt / args.fine_dt) for dt in args.dt]
    n = round(args.t / args.fine_dt) // (BATCHES * int(np.lcm.reduce(ms))) * BATCHES * int(np.lcm.reduce(ms))
    fine_jumps = sample_stable(np.random.default_rng(1), n, params["H"])
    fine = block_sigmas(params, args.gdot, args.fine_dt, fine_jumps)
    rows = []
    for m in ms:
        coarse_jumps = fine_jumps.reshape(-1, m).sum(axis=1) / m ** params["H"]
        diff = block_sigmas(params, args.gdot, m * args.fine_dt, coarse_jumps) - fine
        rows.append(
            {
                "potential": args.potential,
                "gdot": args.gdot,
                "dt": m * args.fine_dt,
                "sigma_fine": fine.mean(),
                "shift": diff.mean(),
                "shift_err": diff.std(ddof=1) / np.sqrt(BATCHES),
            }
        )
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".5g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
