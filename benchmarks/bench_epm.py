"""Speed of the elasto-plastic model's integrators, as ratios measured in one run.

1. Fixed-step cost per step while sites are active (finite events at gdot = 1, so every
   step does its FFT pair: column fft_steps), at L = 128, 256, 512, against its floor: the bare pyFFTW forward + inverse
   pair, plus at T > 0 the naive random numbers of a step (N uniforms and N exponentials),
   which the exact thinning sampler avoids.
   Costs per step are those of ``advance`` (the compiled loop a run uses).
2. The event-driven speed-up over fixed-step at equal accuracy (instantaneous events, at
   the scenes' dt): both integrators run the same Markov chain (bit for bit at T = 0), so
   a fixed-step run to the same target takes the event-driven run's steps at the
   fixed-step cost per step, measured from the same state. With the run's activations
   (``steps_per_event``, ``event_us``: its time per activation), the speed-up is
   ``steps_per_event * fixed_step_us / event_us``: an activation costs the event-driven run
   about one fixed step's passes over the lattice, so the speed-up is bounded by the fixed
   steps between activations.
3. With ``--crossover`` only: an avalanche step's update by one source in real space
   against by the FFT pair, at L = 64 to 512, beside the rule the model uses.
4. With ``--parts`` only: the T = 0 fixed step of item 1 against its parts, each the model's
   own function repeated from the step's state in one compiled loop (its arrays then stay in
   the core's cache): the activation pass with its draws, the FFT pair with the kernel's
   multiply, the update with the sum (less the pair) and the renewal. What the parts leave of
   the step is what they cost more inside it, where the pair has evicted their arrays.

    python benchmarks/bench_epm.py [--sizes 128 256 512] [--rates 1e-3 1e-4 1e-5] [--L 128]
                                   [--dt 0.1] [--rel-err 3e-3] [--temperatures 0 0.001 0.01]
    python benchmarks/bench_epm.py --crossover
    python benchmarks/bench_epm.py --parts [--sizes 128 256 512]
"""

import argparse
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from yielding.config import accuracy, model_defaults
from yielding.eshelby import convolve
from yielding.io import write_parquet
from yielding.models import epm
from yielding.models.epm import activation, release
from yielding.sources import njit
from yielding.steady import run_to_steady_state

DEFAULTS = model_defaults("epm")
SCENES = Path(__file__).resolve().parents[1] / "config" / "config.yaml"
SCENE_DT = yaml.safe_load(SCENES.read_text())["scenes"]["epm_inst"]["params"]["dt"]  # instantaneous events


def seconds_per(f, n: int) -> float:
    f()
    t = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t) / n


def seconds_per_step(system, steps: int) -> float:
    """Wall seconds per step of ``system.advance``, over at least ``steps`` steps."""
    n, before = max(1, -(-steps // system.sample_steps)), system.steps
    t = time.perf_counter()
    system.advance(n)
    return (time.perf_counter() - t) / (system.steps - before)


def naive_draws(rng, n: int) -> None:
    """The random numbers a naive step draws: a uniform and an exponential per site."""
    rng.random(n)
    rng.standard_exponential(n)


def fixed_step_row(L: int, T: float) -> dict:
    p = {**DEFAULTS, "L": L, "events": "finite", "dt": 0.05, "integrator": "fixed"}
    system = epm.make_system(p, T, 1.0, seed=1)
    system.advance(4)  # into the flowing state
    n = max(20, 2_000_000 // L**2)
    active_before, ffts, steps = system.active.mean(), system.ffts, system.steps
    step = seconds_per_step(system, n)
    fft_fraction = (system.ffts - ffts) / (system.steps - steps)
    pair = seconds_per(system.fft.fft_pair, n)
    rng = np.random.default_rng(0)
    naive = seconds_per(lambda: naive_draws(rng, L * L), n) if T > 0 else 0.0
    return {"L": L, "T": T, "active_fraction": active_before, "fft_steps": fft_fraction, "step_us": step * 1e6,
            "fft_pair_us": pair * 1e6, "naive_rng_us": naive * 1e6, "step_over_pair": step / pair,
            "step_over_floor": step / (pair + naive)}  # fmt: skip


def crossover_row(L: int) -> dict:
    """An avalanche step's update by one source in real space against by the FFT pair: their
    ratio is how many sources real space can take before the pair is cheaper."""
    system = epm.make_system({**DEFAULTS, "L": L}, 0.0, 1e-3, seed=1)
    c = L * L // 2 + L // 3
    system._idx[0], system._src[c] = c, 1e-3
    fft = system.fft

    def update(k_real):
        release._propagate(system.s, system._src, system._idx, 1, 1.0, fft.real, k_real, fft.plans, fft.spectrum_reals,
                       fft.kernel_reals, system._field, system.sy, system.marks, 0.0, False, 0.0, 0.0)  # fmt: skip

    n = max(20, 2_000_000 // L**2)
    real, pair = seconds_per(lambda: update(1), n), seconds_per(lambda: update(0), n)
    return {"L": L, "one_source_real_us": real * 1e6, "fft_update_us": pair * 1e6, "crossover_sources": pair / real,
            "real_space_sources": epm.real_space_sources(L)}  # fmt: skip


@njit
def _repeat_activation(r, s, sy, active, off, step, rng, m, src, marks, idx):
    """``r`` activation passes (:func:`activation._finite_sources`) from the same flags,
    restored before each as :func:`_restore` does."""
    active0, off0 = active.copy(), off.copy()
    for _ in range(r):
        active[:], off[:] = active0, off0
        activation._finite_sources(s, sy, active, off, step * m.v, step, rng, m.T, m.alpha, m.dt, m.x_cut, m.p_cut,
                                   m.thermal, m.off_rate, src, marks, idx)  # fmt: skip


@njit
def _restore(r, active, off):
    """The restoring of :func:`_repeat_activation` and :func:`_repeat_renewal` alone."""
    active0, off0 = active.copy(), off.copy()
    for _ in range(r):
        active[:], off[:] = active0, off0


@njit
def _repeat_pair(r, plans, spectrum, kernel):
    """``r`` FFT pairs with the kernel's multiply (:func:`convolve`)."""
    for _ in range(r):
        convolve(plans, spectrum, kernel)


@njit
def _repeat_update(r, s, src, idx, k, dt, greal, k_real, plans, spectrum, kernel, field, sy, marks):
    """``r`` updates ``s += dt G * src`` by the FFT pair, with the sum of ``s`` (:func:`release._propagate`)."""
    for _ in range(r):
        release._propagate(s, src, idx, k, dt, greal, k_real, plans, spectrum, kernel, field, sy, marks, 0.0, False,
                           0.0, 0.0)  # fmt: skip


@njit
def _repeat_renewal(r, sy, active, off, src, idx, k, step, rng, m, marks):
    """``r`` renewals of the events that end (:func:`release._renew`), from restored flags."""
    active0, off0 = active.copy(), off.copy()
    for _ in range(r):
        active[:], off[:] = active0, off0
        release._renew(sy, active, off, src, idx, k, False, step, rng, True, m.y_min, m.y_scale, marks)


def parts_row(L: int) -> dict:
    """The T = 0 fixed step of :func:`fixed_step_row` against its parts (us per step)."""
    p = {**DEFAULTS, "L": L, "events": "finite", "dt": 0.05, "integrator": "fixed"}
    system = epm.make_system(p, 0.0, 1.0, seed=1)
    system.advance(4)
    r = max(20, 2_000_000 // L**2)
    step = seconds_per_step(system, r) * 1e6
    m, fft, rng, step_no = system._model, system.fft, system.rng, system.steps + 1
    s, sy, src, marks, idx = system.s.copy(), system.sy.copy(), system._src, system.marks.copy(), system._idx.copy()
    active, off = system.active.copy(), system.off.copy()
    k = int(active.sum())

    def per(f) -> float:  # us per repetition; the first call compiles
        f(1)
        t = time.perf_counter()
        f(r)
        return (time.perf_counter() - t) / r * 1e6

    restore = per(lambda n: _restore(n, active, off))
    pair = per(lambda n: _repeat_pair(n, fft.plans, fft.spectrum_reals, fft.kernel_reals))
    parts = {
        "activation_us": per(lambda n: _repeat_activation(n, s, sy, active, off, step_no, rng, m, src, marks, idx))
        - restore,
        "pair_us": pair,
        "update_us": per(lambda n: _repeat_update(n, s, src, idx, k, m.dt, fft.real, m.k_real, fft.plans,
                                                  fft.spectrum_reals, fft.kernel_reals, system._field, sy, marks))
        - pair,
        "renewal_us": per(lambda n: _repeat_renewal(n, sy, active, off, src, idx, k, step_no, rng, m, marks)) - restore,
    }  # fmt: skip
    total, bare = sum(parts.values()), seconds_per(fft.fft_pair, r) * 1e6
    return {"L": L, "step_us": step, **parts, "parts_us": total, "rest_us": step - total, "fft_pair_us": bare,
            "step_over_pair": step / bare, "parts_over_pair": total / bare}  # fmt: skip


def speedup_rows(L, rates, T_values, rel_err, dt) -> list[dict]:
    rows = []
    for T in T_values:
        for gdot in rates:
            p = {**DEFAULTS, "L": L, "events": "instantaneous", "dt": dt, "integrator": "event"}
            system = epm.make_system(p, T, gdot, seed=1)
            t = time.perf_counter()
            res = run_to_steady_state(system, accuracy(rel_err=rel_err, t_max=1e9))
            event_s = time.perf_counter() - t
            fixed = epm.make_system({**p, "integrator": "fixed"}, T, gdot, seed=2, state=system.get_state())
            per_step = seconds_per_step(fixed, 20_000)
            fixed_s = res.steps * per_step
            rows.append({"L": L, "T": T, "gdot": gdot, "sigma": res.mean, "sigma_err": res.stderr,
                         "steps": res.steps, "steps_per_event": res.steps / system.events, "event_s": event_s,
                         "fixed_step_us": per_step * 1e6, "event_us": event_s / system.events * 1e6,
                         "fixed_s_estimated": fixed_s, "speedup": fixed_s / event_s})  # fmt: skip
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 256, 512])
    ap.add_argument("--rates", type=float, nargs="+", default=[1e-3, 1e-4, 1e-5])
    ap.add_argument("--L", type=int, default=128, help="lattice of the speed-up runs")
    ap.add_argument("--dt", type=float, default=SCENE_DT, help="time step of the speed-up runs (the scenes')")
    ap.add_argument("--rel-err", type=float, default=3e-3, help="steady-state accuracy of the speed-up runs")
    ap.add_argument("--temperatures", type=float, nargs="+", default=[0.0, 0.001, 0.01], help="of the speed-up runs")
    ap.add_argument("--out", default="results/benchmarks/bench_epm")
    ap.add_argument("--crossover", action="store_true", help="only the real-space / FFT crossover, at L = 64 to 512")
    ap.add_argument("--parts", action="store_true", help="only the T = 0 fixed step against its parts")
    args = ap.parse_args()
    if args.parts:
        print(pd.DataFrame([parts_row(L) for L in args.sizes]).to_markdown(index=False, floatfmt=".3g"))
        return
    if args.crossover:
        print(pd.DataFrame([crossover_row(L) for L in (64, 128, 256, 512)]).to_markdown(index=False, floatfmt=".3g"))
        return
    fixed = pd.DataFrame([fixed_step_row(L, T) for L in args.sizes for T in (0.0, 0.01)])
    print(fixed.to_markdown(index=False, floatfmt=".3g"))
    print()
    speed = pd.DataFrame(speedup_rows(args.L, args.rates, args.temperatures, args.rel_err, args.dt))
    print(speed.to_markdown(index=False, floatfmt=".3g"))
    write_parquet(fixed, f"{args.out}_fixed_step.parquet")
    write_parquet(speed, f"{args.out}_speedup.parquet")


if __name__ == "__main__":
    main()
