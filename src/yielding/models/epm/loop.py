"""The compiled loop of the elasto-plastic model: fixed steps and, event-driven, quiet stretches,
with the mean stress recorded sample by sample."""

from typing import NamedTuple

import numpy as np

from ...sources import njit
from .activation import _activate, _activate_listed, _finite_sources
from .release import _fill_wheel, _marked, _propagate, _renew, _renew_finite, _sources
from .stretch import QUIET, THERMAL, _quiet_stretch

RUN_MIN = 4.0  # event-driven: quiet stretches replace fixed steps where quiet runs are this long
RUN_WEIGHT = 0.125  # weight of the latest quiet run in their running mean
AHEAD = 16  # thermal: a quiet stretch is capped at this many mean quiet runs (stretch.LOOK)


@njit(cache=True)
def _record_quiet(sum_s, n, steps0, k, v, acc, fill, sample_steps, out):
    """Record the mean stress of ``k`` quiet steps after ``steps0`` (its time average over each
    step, ``sum_s / n + (step - 1/2) v``), as a fixed step does (same sums, same order);
    completed samples go to ``out``. Returns ``(acc, fill, samples written)``."""
    written = 0
    for j in range(1, k + 1):
        acc += sum_s / n + (steps0 + j - 0.5) * v
        fill += 1
        if fill >= sample_steps:
            out[written] = acc / fill
            written += 1
            acc, fill = 0.0, 0
    return acc, fill, written


class _Model(NamedTuple):
    """The constants of a system, as its compiled loop reads them."""

    T: float
    alpha: float
    dt: float
    x_cut: float
    p_cut: float
    thermal: bool
    finite: bool
    event_driven: bool
    strain: float
    y_min: float
    y_scale: float
    off_rate: float
    v: float
    k_real: int
    g_sum: float  # sum of the real-space propagator (its q = 0 part)
    sample_steps: int


class Counters(NamedTuple):
    """What the compiled loop carries from one call to the next (the system keeps them)."""

    steps: int  # full steps taken (the loading is steps * v)
    sum_s: float  # sum of the stresses without the loading
    events: int  # activations so far
    ffts: int  # steps whose update took an FFT pair
    acc: float  # the sum of the mean stress over the steps of the sample being filled
    fill: int  # steps in that sample
    quiet: bool  # no site active after the last step: a quiet stretch may follow
    run: float  # running mean of the quiet runs (steps from a quiet state to its first activation)
    streak: int  # the current quiet run


class _Arrays(NamedTuple):
    """The arrays of a system (its state, its scratch, its propagator), as its compiled loop
    reads them."""

    s: np.ndarray
    sy: np.ndarray
    active: np.ndarray
    off: np.ndarray
    marks: np.ndarray
    idx: np.ndarray  # scratch: the sources of a step
    near_mask: np.ndarray  # scratch of a quiet stretch (stretch.stretch_scratch)
    near: np.ndarray
    bins: np.ndarray
    bits: np.ndarray  # scratch: a step's finite events that start, a bit per site (activation._finite_sources)
    wheel: np.ndarray  # the finite events by their last step (release._fill_wheel): made at each call
    src: np.ndarray
    field: np.ndarray
    greal: np.ndarray
    plans: np.ndarray
    spectrum: np.ndarray
    kernel: np.ndarray


@njit(cache=True)
def _plastic(m, a, rng, step, sum_s, ffts, k):
    """The plastic part of step ``step``: finite events, whose ``k`` active sites
    :func:`_finite_sources` has set (listed in ``idx`` here only for an update in real space),
    those that end leaving the wheel (:func:`_renew_finite`); instantaneous events, whose
    activations are in ``marks`` (about ``k`` of them, which picks how :func:`_marked` lists
    them).
    Returns ``(sources, sum_s, ffts, ready)``; for instantaneous events the sources are the
    activations. At T = 0 with instantaneous events ``marks`` then hold the next step's
    activations, ``ready`` of them (found in the update's pass, as :func:`_activate` would:
    the full step that follows skips it); otherwise ``ready`` is -1."""
    load = step * m.v
    if not m.finite:
        k = _sources(a.s, load, a.marks, k, m.strain, a.src, a.idx)
    ready = -1
    if k:
        compact = not m.finite or k <= m.k_real  # finite events: the sites in idx only for a real-space update
        if m.finite and compact:
            _marked(a.active, a.idx, k)
        scale = m.dt if m.finite else 1.0
        mark = not (m.thermal or m.finite)  # the next step's activations, found in the update's pass
        nxt = load + m.v
        if m.finite:  # the events that end renew before the update (which reads none of their arrays): still cached
            _renew_finite(a.sy, a.active, a.off, a.wheel, step, rng, m.y_min, m.y_scale)
        sum_s, fft, ready = _propagate(
            a.s,
            a.src,
            a.idx,
            k,
            scale,
            a.greal,
            m.k_real,
            a.plans,
            a.spectrum,
            a.kernel,
            a.field,
            a.sy,
            a.marks,
            nxt,
            mark,
            sum_s,
            m.g_sum,
        )
        ffts += fft
        if not m.finite:
            _renew(a.sy, a.src, a.idx, k, rng, m.y_min, m.y_scale)
        if not mark:
            return k, sum_s, ffts, -1
        for j in range(k):  # the sources have new thresholds
            i = a.idx[j]
            hit = a.sy[i] - (a.s[i] + nxt) <= 0.0
            ready += np.int64(hit) - np.int64(a.marks[i])
            a.marks[i] = hit
    return k, sum_s, ffts, ready


@njit(cache=True)
def _settled(m, a, k):
    """Whether a quiet stretch may follow a step with ``k`` sources. Always, event-driven at
    T > 0, once the sources' marks are cleared: a stretch whose first step has a site at its
    threshold ends there athermally, and it costs less than the full thermal step it saves.
    Otherwise only after a step with no source (at T = 0 the full step is the cheaper check)."""
    if m.event_driven and m.thermal:
        for j in range(k):
            a.marks[a.idx[j]] = False
        return True
    return k == 0


@njit(cache=True)
def _run(m, a, rng, counters, n_samples, out, max_steps):
    """The compiled loop: steps (and, event-driven, quiet stretches) until ``n_samples``
    samples are in ``out``, or with ``max_steps >= 0`` exactly that many full steps, from the
    system's :class:`Counters`; returns ``(Counters, samples written, activations in the last
    full step)``.

    Event-driven, a quiet stretch replaces the fixed steps from a quiet state when the
    quiet run expected there (``run``, a running mean of the steps from a quiet state to its
    first activation, ``streak`` counting the current one) is at least ``RUN_MIN`` steps:
    shorter ones cost more to find than to step through. The choice depends on the chain's
    past only, and both give the next steps' law, so it leaves the chain's law unchanged.

    One function, by design: the counters stay local to the compiled loop over steps (each
    part of a step is its own function above); split further, they would be packed and
    unpacked at every step.
    """
    steps, sum_s, events, ffts, acc, fill, quiet, run, streak = counters
    n = a.s.size
    if m.finite:
        _fill_wheel(a.active, a.off, steps, a.wheel)
    done, full, n_new, ready = 0, 0, 0, -1  # ready: the next full step's activations, if already marked
    listed = -1  # the near sites that hold the next full step's candidates, if a stretch listed them
    while True:
        if fill >= m.sample_steps and done < n_samples:  # >=: single steps may overfill a sample
            out[done] = acc / fill
            done += 1
            acc, fill = 0.0, 0
        if full == max_steps or (max_steps < 0 and done == n_samples):
            break
        was_quiet = quiet
        if m.event_driven and quiet and run >= RUN_MIN and max_steps < 0:
            cap = m.sample_steps * (n_samples - done) - fill
            if m.thermal:  # look ahead AHEAD mean quiet runs, or twice the current one: a short cap is cheaper
                cap = min(cap, max(AHEAD * int(run) + 64, 2 * streak))
            k, kind, listed = _quiet_stretch(
                a.s,
                a.sy,
                steps,
                m.v,
                rng,
                m.T,
                m.alpha,
                m.dt,
                m.x_cut,
                m.p_cut,
                m.thermal,
                cap,
                a.marks,
                a.near_mask,
                a.near,
                a.bins,
            )
            q = k if kind == QUIET else k - 1
            acc, fill, written = _record_quiet(sum_s, n, steps, q, m.v, acc, fill, m.sample_steps, out[done:])
            done += written
            steps += q
            streak += q
            if kind == QUIET:
                continue
            if kind == THERMAL:
                steps += 1
                acc += sum_s / n + (steps - 0.5) * m.v
                fill += 1
                k, sum_s, ffts, ready = _plastic(m, a, rng, steps, sum_s, ffts, 0)
                events += k  # instantaneous events: each marked site is a source
                quiet = _settled(m, a, k)
                streak += 1
                run += (streak - run) * RUN_WEIGHT
                streak = 0
                continue
        steps += 1  # a full fixed step: activations, the mean over the step, the plastic part
        full += 1
        k = 0  # finite events: the active sites
        if m.finite:
            n_new, k = _finite_sources(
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
        elif listed >= 0:  # after a stretch that ends athermally: its near sites are the only candidates
            n_new = _activate_listed(
                a.s, a.sy, a.active, steps * m.v, rng, m.T, m.alpha, m.dt, m.x_cut, m.p_cut, a.near, listed, a.marks
            )
            listed = -1
        elif ready < 0:
            n_new = _activate(
                a.s, a.sy, a.active, steps * m.v, rng, m.T, m.alpha, m.dt, m.x_cut, m.p_cut, m.thermal, a.marks
            )
        else:  # found by the last update (T = 0, instantaneous events)
            n_new = ready
        acc += sum_s / n + (steps - 0.5) * m.v
        fill += 1
        k, sum_s, ffts, ready = _plastic(m, a, rng, steps, sum_s, ffts, k if m.finite else n_new)
        events += n_new
        quiet = _settled(m, a, k)
        if was_quiet:
            streak += 1
            if n_new:
                run += (streak - run) * RUN_WEIGHT
                streak = 0
    return Counters(steps, sum_s, events, ffts, acc, fill, quiet, run, streak), done, n_new
