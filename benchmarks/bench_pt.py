"""Speed of the Prandtl-Tomlinson kernel, as ratios measured in one run.

For each potential and each combination of the two noises, per step:
- ``kernel``: our compiled stepper (``PTSystem.run``), mechanical noise drawn in bulk;
- ``rng_only``: drawing the same random numbers and nothing else (the driver's jumps by
  NumPy's SIMD transforms, the same Numba normal draws the kernel makes);
- ``numpy_loop``: a plain Python loop of the same model on NumPy scalars.
``kernel / rng_only`` near 1 means the step costs little beyond its random numbers; the T = 0
and a = 0 rows show what a disabled effect costs (compare them with the row that has it), and
the a = 1 rows of both noise laws what the stable law's draws cost against eta_H's.

    python benchmarks/bench_pt.py [--steps 4000000] [--out results/benchmarks/bench_pt.parquet]
"""

import argparse
import math
import time

import numpy as np
import pandas as pd

from yielding.config import model_defaults
from yielding.models.pt import PTSystem, minus_dV
from yielding.noise import sample_stable
from yielding.provenance import write_table
from yielding.sources import njit

DEPENDS = ("pt",)  # the sources its table depends on (yielding.provenance)


@njit(cache=True)
def _normals(rng, n):
    s = 0.0
    for _ in range(n):
        s += rng.standard_normal()
    return s


def best_of(f, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def numpy_loop(params, T, gdot, n, rng):
    """The same Euler-Maruyama step, one Python iteration per step."""
    dt, k0, b, a, H, eps = (params[k] for k in ("dt", "k0", "b", "a", "H", "eps"))
    x, w, acc = 0.0, 0.0, 0.0
    amp_t, amp_m = math.sqrt(2 * T * dt), a * (gdot * dt) ** H
    for _ in range(n):
        f = float(minus_dV(x, params["potential"], params["omega"]))
        acc -= f
        x += dt * (f + k0 * (w - x)) + (amp_t * rng.standard_normal() if T > 0 else 0.0)
        if a > 0 and params["noise_law"] == "stable":
            w += sample_stable(rng, 1, H)[0] * amp_m
        elif a > 0:
            r = 2.0 * rng.random() - 1.0
            w += math.copysign(1.0, r) * (1.0 / (abs(r) ** H + eps) - 1.0) * amp_m
        w += b * gdot * dt
    return acc


def draw_only(rng, params, T, n):
    """The random numbers of n steps, drawn as the kernel draws them, and nothing else."""
    if params["a"] > 0:
        system = PTSystem(params, T, 1e-3, rng)
        buf, work = np.empty(32768), np.empty((2, 32768))
        for _ in range(n // 32768):
            system.draw_jumps(buf, work)
    if T > 0:
        _normals(rng, n)


def measure(params, T, gdot, n, spb, loop_steps) -> dict:
    """Nanoseconds per step of the kernel, of its random numbers alone, and of a NumPy loop."""
    system = PTSystem(params, T, gdot, np.random.default_rng(0))
    system.run(10, spb)  # compile, or load from the cache
    kernel = best_of(lambda: system.run(n // spb, spb)) / n
    noisy = T > 0 or params["a"] > 0
    rng_only = best_of(lambda: draw_only(np.random.default_rng(1), params, T, n)) / n if noisy else math.nan
    loop = best_of(lambda: numpy_loop(params, T, gdot, loop_steps, np.random.default_rng(3)), repeat=2) / loop_steps
    return {
        "kernel_ns": kernel * 1e9,
        "rng_only_ns": rng_only * 1e9,
        "numpy_loop_ns": loop * 1e9,
        "kernel_over_rng": kernel / rng_only,
        "numpy_loop_over_kernel": loop / kernel,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=4_000_000)
    ap.add_argument("--loop-steps", type=int, default=20_000)
    ap.add_argument("--out", default="results/benchmarks/bench_pt.parquet")
    args = ap.parse_args()
    defaults = model_defaults("pt")
    gdot, spb = 1e-3, 100
    n = args.steps // spb * spb
    _normals(np.random.default_rng(2), 10)  # compile
    rows = []
    for potential in ("cuspy", "smooth", "omega"):
        for T, a, law in (
            (0.0, 0.0, "stable"),
            (0.01, 0.0, "stable"),
            (0.0, 1.0, "stable"),
            (0.01, 1.0, "stable"),
            (0.01, 1.0, "eta_h"),
        ):
            params = {**defaults, "potential": potential, "a": a, "noise_law": law}
            rows.append(
                {
                    "potential": potential,
                    "T": T,
                    "a": a,
                    "noise_law": law if a > 0 else "",
                    **measure(params, T, gdot, n, spb, args.loop_steps),
                }
            )
    table = pd.DataFrame(rows)
    base = table[(table["T"] == 0) & (table["a"] == 0)].set_index("potential")["kernel_ns"]
    table["kernel_over_deterministic"] = table["kernel_ns"] / table["potential"].map(base)
    print(table.to_markdown(index=False, floatfmt=".3g"))
    write_table(table, args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
