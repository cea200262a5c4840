"""How the EPM's flow-curve point with finite events depends on the time step dt.

Finite events integrate an ODE: sigma(dt) should converge as dt -> 0. (For instantaneous
events dt is the time one avalanche generation takes, a physical parameter: its study is
``benchmarks/epm_instantaneous.py --study dt``.)

    python benchmarks/epm_convergence.py [--L 32] [--rel-err 1e-3] [--jobs 2]
"""

import argparse
import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from yielding.config import accuracy, model_defaults
from yielding.models import epm
from yielding.provenance import write_table
from yielding.steady import run_to_steady_state

DEPENDS = ("epm", "steady")  # the sources its table depends on (yielding.provenance)

CASES = [("finite", dt) for dt in (0.1, 0.05, 0.025, 0.0125)]


def run(task):
    (events, dt), L, rel_err, T, gdot = task
    params = model_defaults("epm") | {"L": L, "events": events, "dt": dt}
    system = epm.make_system(params, T, gdot, seed=1)
    cpu = time.process_time()
    res = run_to_steady_state(system, accuracy(rel_err=rel_err, t_max=1e8))
    return {
        "events": events,
        "dt": dt,
        "L": L,
        "T": T,
        "gdot": gdot,
        "sigma": res.mean,
        "sigma_err": res.stderr,
        "stop_reason": res.stop_reason,
        "cpu_s": time.process_time() - cpu,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--L", type=int, default=32)
    ap.add_argument("--rel-err", type=float, default=1e-3)
    ap.add_argument("--T", type=float, default=0.003)
    ap.add_argument("--gdot", type=float, default=0.01)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="results/benchmarks/epm_convergence.parquet")
    args = ap.parse_args()
    tasks = [(case, args.L, args.rel_err, args.T, args.gdot) for case in CASES]
    with ProcessPoolExecutor(args.jobs) as pool:
        table = pd.DataFrame(pool.map(run, tasks))
    print(table.to_markdown(index=False, floatfmt=".5g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
