"""Speed of the lattice models' step with FFTW threads, as ratios measured in one run.

At each L, for 1 and for more threads (FFTW plans made for that count, FFTW_MEASURE): the bare
FFT pair (forward + inverse), the Hamiltonian model's step (cuspy, T > 0: pair, kernel multiply
and the Numba pass, over as many Numba threads) and the finite-event EPM's fixed step (T > 0,
gdot = 0.1, a flowing state, whose relaxation takes a pair most steps: ``epm_fft_share``).
Threads and kinds alternate batch by batch, so that the host's drift falls on all alike; each
measurement is the median over its batches, and the ratio ``1 thread / n threads`` is the
speed-up of the row, as ``yielding estimate`` uses it (:data:`yielding.cost.THREAD_FRACTION`).
``hamiltonian_pass_us`` is the step less the pair; the EPM's passes stay serial (one random
stream, drawn in site order).

    python benchmarks/bench_threads.py [--sizes 256 512 1024 2048] [--threads 1 2] [--seconds 1.0]
"""

import argparse
import os
import time

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.cost import thread_fractions
from yielding.models import MODELS
from yielding.provenance import write_table

DEPENDS = ("hamiltonian", "epm", "eshelby")  # the sources its table depends on (yielding.provenance)
BATCHES = 7


def systems(L: int, threads: int):
    """The timed calls at size ``L`` with plans for ``threads`` threads (name -> callable), and
    the EPM system."""
    from yielding.eshelby import set_threads

    set_threads(threads)
    ham = MODELS["hamiltonian"].make_system({**model_defaults("hamiltonian"), "L": L}, 0.01, 0.7, seed=1)
    epm_params = {**model_defaults("epm"), "L": L, "events": "finite", "dt": 0.1}
    epm = MODELS["epm"].make_system(epm_params, 0.01, 0.1, seed=1)
    set_threads(1)
    for _ in range(200):  # from rest, loaded past the thresholds, to a flowing state with many active sites
        epm.step()
    ham.run(5)
    return {"fft_pair": ham.fft.fft_pair, "hamiltonian_step": lambda: ham.run(1), "epm_step": epm.step}, epm


def reps_for(f, seconds: float) -> int:
    f()
    t = time.perf_counter()
    f()
    return max(1, int(seconds / BATCHES / max(time.perf_counter() - t, 1e-7)))


def measure(L: int, counts: list[int], seconds: float) -> list[dict]:
    """Median microseconds per call of each kind at each thread count, batches interleaved."""
    made = {n: systems(L, n) for n in counts}
    calls = {n: made[n][0] for n in counts}
    epm = made[counts[0]][1]
    steps0, ffts0 = epm.steps, epm.ffts
    reps = {(n, k): reps_for(f, seconds) for n in counts for k, f in calls[n].items()}
    times = {key: [] for key in reps}
    for _ in range(BATCHES):
        for kind in calls[counts[0]]:
            for n in counts:
                f, r = calls[n][kind], reps[n, kind]
                t = time.perf_counter()
                for _ in range(r):
                    f()
                times[n, kind].append((time.perf_counter() - t) / r * 1e6)
    fft_share = (epm.ffts - ffts0) / max(1, epm.steps - steps0)  # of the timed EPM steps, those with a pair
    rows = []
    for n in counts:
        us = {kind: float(np.median(times[n, kind])) for kind in calls[n]}
        base = {kind: float(np.median(times[counts[0], kind])) for kind in calls[n]}
        rows.append(
            {
                "L": L,
                "threads": n,
                **{f"{k}_us": v for k, v in us.items()},
                "hamiltonian_pass_us": us["hamiltonian_step"] - us["fft_pair"],
                "epm_fft_share": fft_share,
                **{f"{k}_speedup": base[k] / us[k] for k in us},
            }
        )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[256, 512, 1024, 2048])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2], help="thread counts; the first is the base")
    ap.add_argument("--seconds", type=float, default=1.0, help="time spent on each measurement")
    ap.add_argument("--out", default="results/benchmarks/bench_threads.parquet")
    args = ap.parse_args()
    rows = [row for L in args.sizes for row in measure(L, args.threads, args.seconds)]
    table = pd.DataFrame(rows).assign(load_1min=os.getloadavg()[0])
    print(table.to_markdown(index=False, floatfmt=".3g"))
    if 2 in args.threads:
        print("yielding.cost.THREAD_FRACTION from this table:", thread_fractions(table))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
