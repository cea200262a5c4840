"""How far one EPM flow-curve point scatters from seed to seed, against its stated error bar.

Each seed is an independent run of the point from the model's own start (zero stress), to the
given relative error; the table gives each run's mean, error, steps and effective samples, and
the last rows, per integrator, the mean over seeds with its standard error and the scatter of
the runs (their standard deviation) beside the median stated error.

    python benchmarks/epm_seed_scatter.py [--T 0.01] [--gdot 1e-4] [--L 64] [--dt 0.1]
        [--rel-err 1.5e-3] [--event-seeds 1 ... 12] [--fixed-seeds 1 ... 5]
"""

import argparse

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.models import epm
from yielding.steady import Accuracy, run_to_steady_state

DEFAULTS = model_defaults("epm")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--T", type=float, default=0.01)
    ap.add_argument("--gdot", type=float, default=1e-4)
    ap.add_argument("--L", type=int, default=64)
    ap.add_argument("--dt", type=float, default=0.1)
    ap.add_argument("--rel-err", type=float, default=1.5e-3)
    ap.add_argument("--event-seeds", type=int, nargs="*", default=list(range(1, 13)))
    ap.add_argument("--fixed-seeds", type=int, nargs="*", default=list(range(1, 6)))
    args = ap.parse_args()
    rows = []
    for integrator, seeds in (("event", args.event_seeds), ("fixed", args.fixed_seeds)):
        p = {**DEFAULTS, "L": args.L, "events": "instantaneous", "dt": args.dt, "integrator": integrator}
        accuracy = Accuracy(rel_err=args.rel_err, t_max=1e9)
        for seed in seeds:
            r = run_to_steady_state(epm.make_system(p, args.T, args.gdot, seed), accuracy)
            rows.append({"integrator": integrator, "seed": seed, "sigma": r.mean, "sigma_err": r.stderr,
                         "steps": r.steps, "n_eff": r.n_eff})  # fmt: skip
    runs = pd.DataFrame(rows)
    print(runs.to_markdown(index=False, floatfmt=".5g"))
    summary = runs.groupby("integrator").agg(
        seeds=("sigma", "size"), mean=("sigma", "mean"), scatter=("sigma", "std"), median_err=("sigma_err", "median")
    )
    summary["mean_err"] = summary["scatter"] / np.sqrt(summary["seeds"])
    print()
    print(summary.reset_index().to_markdown(index=False, floatfmt=".5g"))


if __name__ == "__main__":
    main()
