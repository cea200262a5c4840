"""Error bars against the scatter of independent replicas, for an easy and a hard point of each
model (``yielding calibrate-errors`` for each, in one run).

The ratio std(means) / median(stated errors) is 1 for honest error bars; its 95 % interval
comes from the chi2 law of the replicas' variance. The Hamiltonian points run twice: at fixed
disorder (``disorder_seed`` held, the noise seed varied) and over disorder samples (both varied);
only the first measures the error bar of one sample.

    python benchmarks/calibrate_errors.py [--replicas 16] [--jobs 2] [--only NAME ...]
"""

import argparse

import pandas as pd

from yielding.assignments import parse_point
from yielding.calibration import calibrate
from yielding.models import MODELS
from yielding.provenance import write_table

DEPENDS = ("pt", "epm", "hamiltonian", "calibration")  # the sources its table depends on (yielding.provenance)

PT = "potential=cuspy integrator=exact dt=0.05 dt_rate_exponent=0.3333333333333333 t_max=1e10"  # the default scene
POINTS = {
    "pt easy": f"pt {PT} T=0.001 gdot=0.001 rel_err=0.003",
    "pt hard": f"pt {PT} T=0 gdot=0.0003162 rel_err=0.003",
    "epm easy": "epm L=16 T=0.01 gdot=0.01 rel_err=0.003",
    "epm hard": "epm L=64 T=0.01 gdot=0.001 rel_err=0.002",
    "hamiltonian easy (fixed disorder)": "hamiltonian potential=cuspy L=16 T=0.002 sigma=0.7 rel_err=0.02 "
    "t_max=1e4 min_eff=200 disorder_seed=1",
    "hamiltonian hard (fixed disorder)": "hamiltonian potential=cuspy L=64 T=0.001 sigma=0.6 rel_err=0.02 "
    "t_max=1e4 min_eff=200 disorder_seed=1",
    "hamiltonian hard (over disorder)": "hamiltonian potential=cuspy L=64 T=0.001 sigma=0.6 rel_err=0.02 "
    "t_max=1e4 min_eff=200",
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--replicas", type=int, default=16)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None, help="names of the points to run (default: all)")
    ap.add_argument("--out", default="results/benchmarks/calibrate_errors.parquet")
    args = ap.parse_args()
    rows = []
    for name, point in POINTS.items():
        if args.only and name not in args.only:
            continue
        model, *assignments = point.split()
        _, params, rest, accuracy = parse_point(model, assignments)
        summary, _ = calibrate(
            model, params, rest["T"], rest[MODELS[model].DRIVE], range(1, args.replicas + 1), accuracy, args.jobs
        )
        rows.append({"point": name, "arguments": point, **summary})
        print(
            f"{name}: ratio {summary['ratio']:.3g} [{summary['ratio_low']:.3g}, {summary['ratio_high']:.3g}]",
            flush=True,
        )
    table = pd.DataFrame(rows)
    shown = [
        "point",
        "replicas",
        "ratio",
        "ratio_low",
        "ratio_high",
        "chi2_dof",
        "mean",
        "median_err",
        "median_n_eff",
        "median_t_sim",
        "cpu_s",
    ]
    print(table[shown].to_markdown(index=False, floatfmt=".4g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
