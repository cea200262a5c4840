"""What the cuspy PT particle's exact stepper buys: CPU seconds per point at equal error
against the Euler code, and what its step does to the flow curve.

--study cost (default): per strain rate and temperature, the exact stepper with the default
scene's step (dt = 0.05 gdot^(-1/3)) runs to the target error; its simulated time t is the
time any integrator needs for that error. The Euler code (dt = 0.01) is timed over a short
stretch of that point (ns per unit of simulated time, in the same run), and its CPU seconds
for the whole point are that cost times t. At gdot = 1e-5 a full Euler run would take hours.

--study dt: sigma at T = 0 as the exact stepper's fixed dt grows (the driver's noise jumps
every dt, so dt is part of the model's discretisation, as in the Euler code), and with the
default rule dt = 0.05 gdot^(-1/3); --euler adds the Euler code and the exact stepper at its
dt = 0.01, which must agree.

    python benchmarks/pt_exact.py [--study cost|dt] [--gdot 1e-3 1e-4 1e-5] [--T 0 0.01]
        [--rel-err 2e-3] [--a 1] [--dt 0.1 0.3 1 3] [--euler]
"""

import argparse
import time

import pandas as pd

from yielding.config import accuracy, model_defaults
from yielding.models import pt
from yielding.provenance import write_table
from yielding.steady import run_to_steady_state

DEPENDS = ("pt", "steady")  # the sources its table depends on (yielding.provenance)
EULER = {"integrator": "euler", "dt": 0.01, "dt_rate_exponent": 0.0}
EXACT = {"integrator": "exact", "dt": 0.05, "dt_rate_exponent": 1 / 3}
EULER_PROBE = 2.0e5  # simulated time over which the Euler code is timed


def params(a: float, rule: dict) -> dict:
    return model_defaults("pt") | {"potential": "cuspy", "a": a, "eps": 1e-9} | rule


def run_point(p: dict, T: float, gdot: float, rel_err: float, seed: int = 1):
    cpu = time.process_time()
    res = run_to_steady_state(pt.make_system(p, T, gdot, seed), accuracy(rel_err=rel_err, t_max=1e12))
    return res, time.process_time() - cpu


def euler_cost_per_time(a: float, T: float, gdot: float) -> float:
    """CPU seconds of the Euler code per unit of simulated time at this point."""
    system = pt.make_system(params(a, EULER), T, gdot, 1)
    system.advance(100)  # compile and load
    n = round(EULER_PROBE / (system.sample_steps * system.dt))
    cpu = time.process_time()
    system.advance(n)
    return (time.process_time() - cpu) / (n * system.sample_steps * system.dt)


def cost_study(args) -> pd.DataFrame:
    rows = []
    for T in args.T:
        for gdot in args.gdot:
            res, cpu = run_point(params(args.a, EXACT), T, gdot, args.rel_err)
            euler = euler_cost_per_time(args.a, T, gdot) * res.t_sim
            rows.append(
                {
                    "T": T,
                    "gdot": gdot,
                    "sigma": res.mean,
                    "sigma_err": res.stderr,
                    "t_sim": res.t_sim,
                    "exact_cpu_s": cpu,
                    "euler_cpu_s": euler,
                    "speedup": euler / cpu,
                }
            )
            print(rows[-1], flush=True)
    return pd.DataFrame(rows)


def dt_study(args) -> pd.DataFrame:
    rows = []
    for gdot in args.gdot:
        fixed = ([0.01] if args.euler else []) + args.dt
        rules = ([EULER] if args.euler else []) + [EXACT | {"dt": dt, "dt_rate_exponent": 0.0} for dt in fixed]
        rules.append(EXACT)
        for rule in rules:
            p = params(args.a, rule)
            res, cpu = run_point(p, 0.0, gdot, args.rel_err)
            rows.append(
                {
                    "gdot": gdot,
                    "integrator": rule["integrator"],
                    "dt": pt.step_length(p, gdot),
                    "sigma": res.mean,
                    "sigma_err": res.stderr,
                    "cpu_s": cpu,
                }
            )
            print(rows[-1], flush=True)
    return pd.DataFrame(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", choices=["cost", "dt"], default="cost")
    ap.add_argument("--gdot", type=float, nargs="+", default=None)
    ap.add_argument("--T", type=float, nargs="+", default=[0.0, 0.01])
    ap.add_argument("--rel-err", type=float, default=2e-3)
    ap.add_argument("--a", type=float, default=1.0)
    ap.add_argument("--dt", type=float, nargs="+", default=[0.1, 0.3, 1.0, 3.0], help="--study dt: fixed steps")
    ap.add_argument("--euler", action="store_true", help="--study dt: also Euler and the exact stepper at 0.01")
    ap.add_argument("--out", default=None, help="default: results/benchmarks/pt_exact_STUDY.parquet")
    args = ap.parse_args()
    if args.study == "cost":
        args.gdot = args.gdot or [1e-3, 1e-4, 1e-5]
        table = cost_study(args)
    else:
        args.gdot = args.gdot or [1e-3]
        table = dt_study(args)
    print(table.to_markdown(index=False, floatfmt=".4g"))
    write_table(table, args.out or f"results/benchmarks/pt_exact_{args.study}.parquet", depends=DEPENDS)


if __name__ == "__main__":
    main()
