"""Activations of the elasto-plastic model: which inactive sites yield in a step (at their
threshold, or thermally with rate ``exp(-(sigmaY - sigma)^alpha / T)``), and the hazards that
bound them, which the quiet stretches (:mod:`.stretch`) thin; the law is that of one step at a
time (see the package's docstring)."""

import math

import numpy as np
from numba.cpython.unsafe.numbers import trailing_zeros

from ...sources import njit
from .release import _enter

CUT = 20.0  # sites with (sigmaY - sigma)^alpha / T > CUT have rates below e^-CUT: thinned


@njit(cache=True, inline="always")
def _barrier(x, alpha):
    """``x^alpha`` for x >= 0, by multiplication for the paper's alpha = 2 and 3/2 (pow is slow)."""
    if alpha == 2.0:
        return x * x
    if alpha == 1.5:
        return x * math.sqrt(x)
    return x**alpha


@njit(cache=True, inline="always")
def _p_activate(x, T, alpha, dt):
    """1 - exp(-dt exp(-x^alpha / T)): the activation probability in a step at distance x > 0."""
    return -math.expm1(-dt * math.exp(-_barrier(x, alpha) / T))


@njit(cache=True)
def _activate(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, thermal, marks):
    """Mark the inactive sites that activate in this step (``load`` includes its loading);
    returns how many. At T = 0 (``thermal`` False) nothing is drawn and no exp evaluated."""
    n = s.size
    count = 0
    if not thermal:  # branch-free: a mark is a crossing of an inactive site
        for i in range(n):
            mark = (sy[i] - (s[i] + load) <= 0.0) & (not active[i])
            marks[i] = mark
            count += np.int64(mark)
        return count
    for i in range(n):
        marks[i] = False
        if active[i]:
            continue
        x = sy[i] - (s[i] + load)
        if x <= 0.0:
            marks[i] = True
            count += 1
        elif thermal and x < x_cut and rng.random() < _p_activate(x, T, alpha, dt):
            marks[i] = True
            count += 1
    return count + _activate_far(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, marks)


@njit(cache=True)
def _activate_far(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, marks):
    """The far sites' activations of :func:`_activate` (``x >= x_cut``): Bernoulli(p_cut)
    candidates, found by geometric skips, each kept with ``p / p_cut``; returns how many."""
    count = 0
    if p_cut > 0.0:
        j = rng.geometric(p_cut) - 1
        while j < s.size:
            x = sy[j] - (s[j] + load)
            if not active[j] and not marks[j] and x >= x_cut:
                if rng.random() * p_cut < _p_activate(x, T, alpha, dt):
                    marks[j] = True
                    count += 1
            j += rng.geometric(p_cut)
    return count


@njit(cache=True)
def _activate_listed(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, near, m, marks):
    """:func:`_activate` at T > 0 where every site within ``x_cut`` at ``load`` is among
    ``near[:m]`` (increasing; a quiet stretch's near sites) and no site is marked: the same
    draws in the same order, the pass over the near sites only."""
    count = 0
    for j in range(m):
        i = near[j]
        if active[i]:
            continue
        x = sy[i] - (s[i] + load)
        if x <= 0.0 or (x < x_cut and rng.random() < _p_activate(x, T, alpha, dt)):
            marks[i] = True
            count += 1
    return count + _activate_far(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, marks)


@njit(cache=True)
def _finite_sources(s, sy, active, off, load, step, rng, T, alpha, dt, x_cut, p_cut, thermal, rate, src, bits, wheel):
    """A step of finite events, in one pass: the inactive sites that activate (as
    :func:`_activate` decides, the far sites' candidates met in the pass), each for a
    Geometric(1 - e^-rate) number of steps, ``ceil(E / rate)`` with E ~ Exp(1), its last step
    in ``off`` and its event in the timing wheel (:func:`_enter`); then every active site's
    plastic rate ``n_i sigma_i / tau`` (tau = 1) into ``src``. Returns ``(activations, active
    sites)``. At T = 0 the pass draws nothing, so it vectorises: it sets a bit per crossing in
    ``bits`` (a word of 64 sites), whose durations are drawn after it, in site order as the
    pass would."""
    n = s.size
    count, k = 0, 0
    if not thermal:
        words = (n + 63) >> 6  # bits.size, but as a bound from n it lets the pass vectorise
        for w in range(words):
            base = w << 6
            m = np.uint64(0)
            for j in range(min(64, n - base)):
                i = base + j
                v = s[i] + load
                new = (sy[i] - v <= 0.0) & (not active[i])
                a = active[i] | new
                src[i] = v if a else 0.0
                m |= np.uint64(new) << np.uint64(j)
                k += np.int64(a)
            bits[w] = m
        for w in range(words):
            x = bits[w]
            while x:
                i = (w << 6) + trailing_zeros(x)
                x &= x - np.uint64(1)
                active[i] = True
                off[i] = step + max(1, math.ceil(rng.standard_exponential() / rate)) - 1
                _enter(wheel, i, off[i])
                count += 1
        return count, k
    far = p_cut > 0.0
    j = rng.geometric(p_cut) - 1 if far else n  # the next far candidate (geometric skips)
    for i in range(n):
        a = active[i]
        if not a:
            x = sy[i] - (s[i] + load)
            if x <= 0.0:
                a = True
            elif x < x_cut:
                a = rng.random() < _p_activate(x, T, alpha, dt)
            elif i == j:
                a = rng.random() * p_cut < _p_activate(x, T, alpha, dt)
            if a:
                active[i] = True
                off[i] = step + max(1, math.ceil(rng.standard_exponential() / rate)) - 1
                _enter(wheel, i, off[i])
                count += 1
        if i == j:
            j += rng.geometric(p_cut)
        src[i] = s[i] + load if a else 0.0
        k += np.int64(a)
    return count, k


@njit(cache=True, inline="always")
def _hazard(x, T, alpha, dt):
    """``dt exp(-x^alpha / T)``: minus the log of a site's probability not to activate in a
    step, at distance x (clamped at 0, the athermal threshold)."""
    return dt * math.exp(-_barrier(max(x, 0.0), alpha) / T)


@njit(cache=True)
def _bin_hazard(counts, edges, shift, T, alpha, dt):
    """``sum_b n_b h(edge_b - shift)``: the bins' bound on the near sites' total hazard once
    the load has grown by ``shift``."""
    h = 0.0
    for b in range(edges.size):
        if counts[b]:  # many bins are empty (near the thresholds, thermally depleted): no exp for them
            h += counts[b] * _hazard(edges[b] - shift, T, alpha, dt)
    return h
