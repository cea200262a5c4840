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
4. With ``--parts`` only: the T = 0 fixed step of item 1 against its parts, timed inside
   the steps (the model's own functions, called in its loop's order on its arrays; a check
   that they leave the model's chain bit for bit): the activation pass with the durations it
   draws, the renewal of the events that end, the update (the pair, adding the field, the
   sum). Beside them the bare pair and the random numbers a step must draw (one Exp(1) per
   activation and per renewal) at their cost drawn alone: medians of 5 rounds. And a floor:
   the pair, the draws, and one pass doing all the rest a step must do to its arrays
   (``_floor_pass``: a bound on any implementation, as memory moves, not the model).

    python benchmarks/bench_epm.py [--sizes 128 256 512] [--rates 1e-3 1e-4 1e-5] [--L 128]
                                   [--dt 0.1] [--rel-err 3e-3] [--temperatures 0 0.001 0.01]
    python benchmarks/bench_epm.py --crossover
    python benchmarks/bench_epm.py --parts [--sizes 128 256 512]
"""

import argparse
import ctypes
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from yielding.config import accuracy, model_defaults
from yielding.models import epm
from yielding.models.epm import activation, release
from yielding.provenance import write_table
from yielding.sources import njit
from yielding.steady import run_to_steady_state

DEPENDS = ("epm",)  # the sources its table depends on (yielding.provenance)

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
    return {
        "L": L,
        "T": T,
        "active_fraction": active_before,
        "fft_steps": fft_fraction,
        "step_us": step * 1e6,
        "fft_pair_us": pair * 1e6,
        "naive_rng_us": naive * 1e6,
        "step_over_pair": step / pair,
        "step_over_floor": step / (pair + naive),
    }


def crossover_row(L: int) -> dict:
    """An avalanche step's update by one source in real space against by the FFT pair: their
    ratio is how many sources real space can take before the pair is cheaper."""
    system = epm.make_system({**DEFAULTS, "L": L}, 0.0, 1e-3, seed=1)
    c = L * L // 2 + L // 3
    system._idx[0], system._src[c] = c, 1e-3
    fft = system.fft

    def update(k_real):
        release._propagate(
            system.s,
            system._src,
            system._idx,
            1,
            1.0,
            fft.real,
            k_real,
            fft.plans,
            fft.spectrum_reals,
            fft.kernel_reals,
            system._field,
            system.sy,
            system.marks,
            0.0,
            False,
            0.0,
            0.0,
        )

    n = max(20, 2_000_000 // L**2)
    real, pair = seconds_per(lambda: update(1), n), seconds_per(lambda: update(0), n)
    return {
        "L": L,
        "one_source_real_us": real * 1e6,
        "fft_update_us": pair * 1e6,
        "crossover_sources": pair / real,
        "real_space_sources": epm.real_space_sources(L),
    }


_libc = ctypes.CDLL(None)
_clock_gettime = _libc.clock_gettime
_clock_gettime.restype, _clock_gettime.argtypes = ctypes.c_int, [ctypes.c_int, ctypes.c_void_p]
CLOCK_MONOTONIC = 1


@njit
def _now(ts):
    """Nanoseconds of the monotonic clock, from compiled code (``ts``: two int64 of scratch)."""
    _clock_gettime(CLOCK_MONOTONIC, ts.ctypes)
    return ts[0] * 1_000_000_000 + ts[1]


@njit
def _exponentials(rng, r):
    """``r`` draws of Exp(1), one by one as the model draws them; returns their sum."""
    t = 0.0
    for _ in range(r):
        t += rng.standard_exponential()
    return t


@njit
def _timed_steps(r, m, a, rng, steps, sum_s, ns, counts):
    """``r`` T = 0 fixed steps of finite events in the order of the model's loop
    (:func:`loop._run`, :func:`loop._plastic`), the time of each part added to ``ns``: the
    activation pass with the durations it draws, the renewal of the events that end (found in
    the timing wheel, their new thresholds), the update (the pair, the pass adding the
    field, the sum). ``counts`` adds the activations and the renewals. Returns ``(steps,
    sum_s)``."""
    ts = np.zeros(2, np.int64)
    release._fill_wheel(a.active, a.off, steps, a.wheel)
    for _ in range(r):
        steps += 1
        t0 = _now(ts)
        n_new, k = activation._finite_sources(
            a.s,
            a.sy,
            a.active,
            a.off,
            steps * m.v,
            steps,
            rng,
            m.T,
            m.alpha,
            m.dt,
            m.x_cut,
            m.p_cut,
            m.thermal,
            m.off_rate,
            a.src,
            a.bits,
            a.wheel,
        )
        compact = k <= m.k_real
        if compact:
            release._marked(a.active, a.idx, k)
        t1 = _now(ts)
        release._renew_finite(a.sy, a.active, a.off, a.wheel, steps, rng, m.y_min, m.y_scale)
        t2 = _now(ts)
        sum_s, _, _ = release._propagate(
            a.s,
            a.src,
            a.idx,
            k,
            m.dt,
            a.greal,
            m.k_real,
            a.plans,
            a.spectrum,
            a.kernel,
            a.field,
            a.sy,
            a.marks,
            0.0,
            False,
            sum_s,
            m.g_sum,
        )
        t3 = _now(ts)
        ns[0] += t1 - t0
        ns[1] += t2 - t1
        ns[2] += t3 - t2
        counts[0] += n_new
        counts[1] += k - a.active.sum()
    return steps, sum_s


@njit(fastmath=True)
def _floor_pass(field, s, sy, active, off, step, load, src, marks):
    """The least a T = 0 step of finite events must do outside the pair and the draws, as one
    pass (a bound, not the model: reordered sums): add the field to ``s`` and sum it, find the
    events that end with ``step`` and the next step's activations, and set its sources.
    Returns the sum and how many sites it marks."""
    t, count = 0.0, 0
    for i in range(s.size):
        v = s[i] + field[i]
        s[i] = v
        t += v
        w = v + load
        on = active[i]
        end = on & (off[i] <= step)
        new = (sy[i] - w <= 0.0) & (on ^ True)
        mark = end | new
        marks[i] = mark
        src[i] = w if (on ^ end) | new else 0.0
        count += np.int64(mark)
    return t, count


def parts_row(L: int, rounds: int = 5) -> dict:
    """The T = 0 fixed step of :func:`fixed_step_row` against its parts timed inside it (us
    per step), and the random numbers it must draw (one Exp(1) per activation, one per
    renewal, at the cost of one drawn alone): medians over ``rounds`` rounds, each timing the
    model's steps, the timed steps and the bare pair in turn."""
    p = {**DEFAULTS, "L": L, "events": "finite", "dt": 0.05, "integrator": "fixed"}
    system = epm.make_system(p, 0.0, 1.0, seed=1)
    system.advance(4)
    r = max(20, 2_000_000 // L**2)
    twin = epm.make_system(p, 0.0, 1.0, seed=1)  # the same chain, to check that the timed steps follow it
    for name in system.STATE:
        value = getattr(system, name)
        setattr(twin, name, value.copy() if isinstance(value, np.ndarray) else value)
    twin.rng.bit_generator.state = system.rng.bit_generator.state
    a, rows = system._arrays(), []
    field = np.zeros(L * L)  # the floor's pass on copies of the model's arrays (a zero field: s stays put)
    scratch = (
        field,
        a.s.copy(),
        a.sy.copy(),
        a.active.copy(),
        a.off.copy(),
        system.steps,
        0.0,
        np.zeros(L * L),
        np.zeros(L * L, np.bool_),
    )
    for i in range(rounds):
        ns, counts = np.zeros(3), np.zeros(2)
        system.steps, system.sum_s = _timed_steps(
            r, system._model, a, system.rng, system.steps, system.sum_s, ns, counts
        )
        if i == 0:
            twin._compiled(0, np.empty(0), r)
            if not np.array_equal(system.s, twin.s):
                raise RuntimeError("bench_epm --parts: the timed steps left the model's chain")
        rows.append(
            {
                "step_us": seconds_per_step(system, r) * 1e6,
                "activation_us": ns[0] / r / 1e3,
                "renewal_us": ns[1] / r / 1e3,
                "update_us": ns[2] / r / 1e3,
                "parts_us": ns.sum() / r / 1e3,
                "fft_pair_us": seconds_per(system.fft.fft_pair, r) * 1e6,
                "draws": counts.sum() / r,
                "floor_pass_us": seconds_per(lambda: _floor_pass(*scratch), r) * 1e6,
            }
        )
    row = pd.DataFrame(rows).median().to_dict()
    rng = np.random.default_rng(0)
    _exponentials(rng, 1)
    t = time.perf_counter()
    _exponentials(rng, 100_000)
    draws_us = row["draws"] * (time.perf_counter() - t) / 100_000 * 1e6
    bare = row["fft_pair_us"]
    return {
        "L": L,
        **row,
        "update_less_pair_us": row["update_us"] - bare,
        "draws_us": draws_us,
        "step_over_pair": row["step_us"] / bare,
        "pair_and_draws_over_pair": 1 + draws_us / bare,
        "floor_over_pair": 1 + (draws_us + row["floor_pass_us"]) / bare,
    }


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
            rows.append(
                {
                    "L": L,
                    "T": T,
                    "gdot": gdot,
                    "sigma": res.mean,
                    "sigma_err": res.stderr,
                    "steps": res.steps,
                    "steps_per_event": res.steps / system.events,
                    "event_s": event_s,
                    "fixed_step_us": per_step * 1e6,
                    "event_us": event_s / system.events * 1e6,
                    "fixed_s_estimated": fixed_s,
                    "speedup": fixed_s / event_s,
                }
            )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[128, 256, 512])
    ap.add_argument("--rates", type=float, nargs="+", default=[1e-3, 1e-4, 1e-5])
    ap.add_argument("--L", type=int, default=128, help="lattice of the speed-up runs")
    ap.add_argument("--dt", type=float, default=SCENE_DT, help="time step of the speed-up runs (the scenes')")
    ap.add_argument("--rel-err", type=float, default=3e-3, help="steady-state accuracy of the speed-up runs")
    ap.add_argument("--temperatures", type=float, nargs="+", default=[0.0, 0.001, 0.01], help="of the speed-up runs")
    ap.add_argument("--out", default="results/benchmarks/bench_epm", help="PREFIX_{fixed_step,speedup,...}.parquet")
    ap.add_argument("--crossover", action="store_true", help="only the real-space / FFT crossover, at L = 64 to 512")
    ap.add_argument("--parts", action="store_true", help="only the T = 0 fixed step against its parts")
    args = ap.parse_args()
    if args.parts or args.crossover:
        rows = [parts_row(L) for L in args.sizes] if args.parts else [crossover_row(L) for L in (64, 128, 256, 512)]
        table = pd.DataFrame(rows)
        print(table.to_markdown(index=False, floatfmt=".3g"))
        write_table(table, f"{args.out}_{'parts' if args.parts else 'crossover'}.parquet", depends=DEPENDS)
        return
    fixed = pd.DataFrame([fixed_step_row(L, T) for L in args.sizes for T in (0.0, 0.01)])
    print(fixed.to_markdown(index=False, floatfmt=".3g"))
    print()
    speed = pd.DataFrame(speedup_rows(args.L, args.rates, args.temperatures, args.rel_err, args.dt))
    print(speed.to_markdown(index=False, floatfmt=".3g"))
    write_table(fixed, f"{args.out}_fixed_step.parquet", depends=DEPENDS)
    write_table(speed, f"{args.out}_speedup.parquet", depends=DEPENDS)


if __name__ == "__main__":
    main()
