"""Where the PT model's T = 0 flow curve follows the theory's power law, as the driver's noise
amplitude a (at b = 1) and the spring k0 vary.

Only a / b^H matters (the rate axis rescales by b), and a larger a moves the drift crossover
to higher rates but shrinks sigma - sigma_c at a given rate. For each (a, k0) the table gives
the T = 0 points at the rates asked for, each also less the driver's drift b gdot (sigma =
b gdot + <V'(x)>: what is left is the mean pinning force), and the T = 0 fit's sigma_c and
beta over them (the pipeline's fit, range rule included), against the theory's beta.

    python benchmarks/pt_scaling_window.py [--potential cuspy] [--a 1 3 10] [--k0 0.5]
        [--gdot 1e-3 3e-3 1e-2 3e-2 1e-1] [--dt 0.01] [--noise-law stable [eta_h]] [--exact]
        [--rel-err 1e-3] [--t-max 1e7] [--jobs 2]

--exact runs the cuspy potential with the default scene's exact steps (dt = 0.05 gdot^(-1/3)).
"""

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from yielding.analysis.fits import fit_t0
from yielding.config import accuracy, model_defaults
from yielding.errors import Refused
from yielding.models import pt
from yielding.provenance import write_table
from yielding.steady import run_to_steady_state

DEPENDS = ("pt", "steady", "analysis.fits")  # the sources its tables depend on (yielding.provenance)
THEORY_BETA = {"cuspy": 1.5, "smooth": 2.0, "omega": 11 / 6}


def run(task):
    potential, a, k0, gdot, rel_err, t_max, dt, law, exact = task
    params = model_defaults("pt") | {
        "potential": potential,
        "a": a,
        "b": 1.0,
        "k0": k0,
        "eps": 1e-9,
        "dt": dt,
        "noise_law": law,
    }
    if exact:
        params |= {"integrator": "exact", "dt": 0.05, "dt_rate_exponent": 1 / 3}
    cpu = time.process_time()
    res = run_to_steady_state(pt.make_system(params, 0.0, gdot, 1), accuracy(rel_err=rel_err, t_max=t_max))
    return {
        "noise_law": law,
        "a": a,
        "k0": k0,
        "T": 0.0,
        "gdot": gdot,
        "sigma": res.mean,
        "sigma_err": res.stderr,
        "sigma_minus_drift": res.mean - params["b"] * gdot,
        "observable": "sigma",
        "stop_reason": res.stop_reason,
        "cpu_s": time.process_time() - cpu,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--potential", default="cuspy", choices=sorted(THEORY_BETA))
    ap.add_argument("--a", type=float, nargs="+", default=[1.0, 3.0, 10.0])
    ap.add_argument("--k0", type=float, nargs="+", default=[0.5])
    ap.add_argument("--gdot", type=float, nargs="+", default=[1e-3, 3e-3, 1e-2, 3e-2, 1e-1])
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--noise-law", nargs="+", default=["stable"], choices=["stable", "eta_h"], help="one or both")
    ap.add_argument("--exact", action="store_true")
    ap.add_argument("--rel-err", type=float, default=1e-3)
    ap.add_argument("--t-max", type=float, default=1e7)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/benchmarks/pt_scaling_window", help="PREFIX_{points,fits}.parquet")
    args = ap.parse_args()
    tasks = [
        (args.potential, a, k0, g, args.rel_err, args.t_max, args.dt, law, args.exact)
        for law in args.noise_law
        for a in args.a
        for k0 in args.k0
        for g in args.gdot
    ]
    with ProcessPoolExecutor(args.jobs) as pool:
        points = pd.DataFrame(pool.map(run, tasks))
    print(points.drop(columns=["T", "observable"]).to_markdown(index=False, floatfmt=".5g"))
    rows = []
    for (law, a, k0), curve in points.groupby(["noise_law", "a", "k0"]):
        try:
            fit = fit_t0(curve, n_boot=100)
            rows.append(
                {
                    "noise_law": law,
                    "a": a,
                    "k0": k0,
                    "sigma_c": fit["sigma_c"],
                    "beta": fit["beta"],
                    "beta_err": fit["beta_boot_err"],
                    "theory_beta": THEORY_BETA[args.potential],
                    "points": f"{fit['n_points']}/{fit['n_candidates']}",
                    "gdot_max": fit["gdot_max"],
                    "cpu_s": curve["cpu_s"].sum(),
                }
            )
        except Refused as err:
            rows.append({"noise_law": law, "a": a, "k0": k0, "refused": str(err)})
    print()
    print(pd.DataFrame(rows).to_markdown(index=False, floatfmt=".4g"))
    setting = {"potential": args.potential, "exact": args.exact}
    write_table(points.assign(**setting), f"{args.out}_points.parquet", depends=DEPENDS)
    write_table(pd.DataFrame(rows).assign(**setting), f"{args.out}_fits.parquet", depends=DEPENDS)


if __name__ == "__main__":
    main()
