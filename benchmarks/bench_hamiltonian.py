"""Speed of the Hamiltonian model's step, as ratios measured in one run.

Per step, at each L: our step (FFT pair, kernel multiply, fused pass; normals drawn in bulk at
T > 0); its floor, the bare pyFFTW forward + inverse pair on the same lattice plus, at T > 0,
drawing the step's N normals the way the step draws them; and a plain NumPy step (NumPy FFTs,
vectorised force and update, bookkeeping by masks, ``Generator.standard_normal`` at T > 0).
Goals: step / floor <= 1.5 and numpy / step >= 5.

    python benchmarks/bench_hamiltonian.py [--sizes 64 128 256 512] [--seconds 1.0]
"""

import argparse
import time

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.eshelby import eshelby_kernel
from yielding.models import hamiltonian as hm
from yielding.provenance import write_table

DEPENDS = ("hamiltonian",)  # the sources its table depends on (yielding.provenance)


def per_call(f, seconds: float) -> float:
    """Median seconds per call over batches filling about ``seconds``."""
    f()
    t = time.perf_counter()
    f()
    once = max(time.perf_counter() - t, 1e-7)
    reps = max(1, int(seconds / 5 / once))
    batches = []
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(reps):
            f()
        batches.append((time.perf_counter() - t) / reps)
    return float(np.median(batches))


def measure(params: dict, T: float, sigma: float, seconds: float) -> dict:
    system = hm.make_system(params, T, sigma, seed=1)
    system.run(20)
    step = per_call(lambda: system.run(1), seconds)
    pair = per_call(system.fft.fft_pair, seconds)
    normals = np.empty(system.N)
    draws = per_call(lambda: hm._fill_normals(system.rng, normals, 1.0), seconds) if T > 0 else 0.0
    e, el, er, k = system.e.copy(), system.el.copy(), system.er.copy(), system.k.copy()
    G = eshelby_kernel(system.L, params["kernel"])
    rng, amp = np.random.default_rng(2), np.sqrt(2 * T * params["dt"])

    def numpy_step():
        noise = amp * rng.standard_normal(system.N) if T > 0 else None
        hm.numpy_step(e, el, er, k, system.key, params, sigma, G, noise)

    numpy = per_call(numpy_step, seconds)
    floor = pair + draws
    return {
        "step_us": step * 1e6,
        "fft_pair_us": pair * 1e6,
        "normals_us": draws * 1e6,
        "numpy_us": numpy * 1e6,
        "step_over_floor": step / floor,
        "numpy_over_step": numpy / step,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256, 512])
    ap.add_argument("--seconds", type=float, default=1.0, help="time spent on each measurement")
    ap.add_argument("--out", default="results/benchmarks/bench_hamiltonian.parquet")
    args = ap.parse_args()
    defaults = model_defaults("hamiltonian")
    rows = []
    for potential in ("cuspy", "smooth"):
        for L in args.sizes:
            for T in (0.0, 0.01):
                params = {**defaults, "potential": potential, "L": L}
                rows.append({"potential": potential, "L": L, "T": T, **measure(params, T, 0.7, args.seconds)})
    table = pd.DataFrame(rows)
    print(table.to_markdown(index=False, floatfmt=".3g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
