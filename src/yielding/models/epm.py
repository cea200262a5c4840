"""The strain-rate-controlled 2D elasto-plastic model with Arrhenius activation.

    dsigma_i/dt = mu gdot + sum_j G_ij n_j sigma_j / tau,    G_0 = -kappa,  g0 = -G_ii

on an L x L periodic lattice (mu = tau = 1), with the Eshelby kernel of :mod:`yielding.eshelby`.
Thresholds ``sigmaY_i = y_min + y_scale Exp(1)`` are drawn anew after each plastic event.
A site activates (n: 0 -> 1) at once when ``sigma_i >= sigmaY_i`` and otherwise with rate
``r_i = exp(-(sigmaY_i - sigma_i)^alpha / T)``, i.e. with probability ``1 - exp(-r_i dt)``
in a step (never evaluated at T = 0). Two kinds of event:

- finite: an active site relaxes, ``sigma += dt G * (n sigma)``, and deactivates with rate
  ``1/tau_off``: probability ``q = 1 - exp(-dt/tau_off)`` a step, i.e. it stays active a
  Geometric(q) number of steps (the exponential law sampled at the steps), drawn once when
  it activates; it then gets a new threshold;
- instantaneous (the paper's Figs. 3, 5, 9c): in the step it activates, a site applies the
  relaxation ``dsigma_i/dt = -g0 sigma_i / tau`` for one tau, plastic strain ``sigma_i``, so
  ``sigma += G * sigma_A`` over the set A of sites that yield: a lone event leaves its site
  ``(1 - g0) sigma_i`` and lowers the mean by ``kappa sigma_i / N``; the site is at once
  inactive with a new threshold. The option ``plastic_strain: sigma/g0`` releases the whole
  stress instead (the site to 0, the mean by ``kappa sigma_i / (g0 N)``): not the paper's
  model (its sigma_c is 0.577, the paper's 0.8095).

One step of the fixed-step integrator: load every site by ``mu gdot dt`` (a global offset,
``sigma_i = s_i + load``); decide the activations; record the mean stress averaged over the
step (the loading ramp, ``mean(s) + (k - 1/2) mu gdot dt`` in step k); release
(instantaneous) or relax and deactivate (finite), none if no site is active: with ``k``
sources, by one FFT pair, or for ``k`` up to a crossover (a few, a function of L) in real
space with the propagator ``G_ij = G[(i - j) mod L]`` at ``O(k N)``; both integrators take
the same choice, so they remain one chain. For instantaneous events dt is physical: one
generation of an avalanche takes a step, so it sets how fast avalanches run against the
loading. The whole loop of steps for a call of ``advance`` runs compiled (the FFTs
included, by FFTW plans called from Numba).

Thermal activations are sampled exactly at low cost: a site within ``x_cut = (CUT T)^(1/alpha)``
of its threshold draws its own uniform; the others, whose rates are below ``e^-CUT``, are
sampled by thinning: each is a candidate with probability ``p_cut`` (found by geometric
skips, so a step with none costs one draw), kept with probability ``p_i / p_cut``.

The event-driven integrator (instantaneous events) runs the same Markov chain but skips the
quiet steps between avalanches exactly: the next athermal activation is ``ceil(x_min / (mu
gdot dt))`` steps away, and the first thermal one is found by thinning: a site's hazard
``-ln(1 - p) = dt r`` is bounded, for the sites in a bin of distance to threshold, by the
bin's nearest edge, steps are candidates under the bins' total bound, and a candidate step
is resolved bin by bin, then site by site, in one pass each (the far sites, past ``x_cut``,
as in a fixed step under ``p_cut``). A quiet step then costs the bins, not the sites.
Avalanches proceed step by step as in the fixed-step integrator. Where quiet runs are short
(at high T activations come almost every step) finding a stretch costs more than stepping
through it: the integrator then takes fixed steps, choosing by a running mean of the quiet
runs it has seen, which depends on the chain's past only and so leaves its law unchanged.
"""

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..errors import NonFiniteState
from ..eshelby import EshelbyFFT, convolve, eshelby_kernel
from ..noise import stream

EVENTS = ("instantaneous", "finite")
INTEGRATORS = ("auto", "fixed", "event")
DRIVE = "gdot"
USES_FFT = True  # its jobs plan FFTs from the workflow's wisdom (rule fftw_wisdom)
OBSERVABLE = "sigma"
CUT = 20.0  # sites with (sigmaY - sigma)^alpha / T > CUT have rates below e^-CUT: thinned
QUIET, THERMAL, ATHERMAL = 0, 1, 2  # what ends a quiet stretch
RUN_MIN = 4.0  # event-driven: quiet stretches replace fixed steps where quiet runs are this long
RUN_WEIGHT = 0.125  # weight of the latest quiet run in their running mean
MIN_STRAIN = 5.0  # a run keeps, after its burn-in, at least this strain: each site yields several times
BURN_IN_STRAIN = 8.0  # the relaxation from the start (zero stress, fresh thresholds): dropped before MSER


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
    if thermal and p_cut > 0.0:
        j = rng.geometric(p_cut) - 1  # far sites: Bernoulli(p_cut) candidates, by geometric skips
        while j < n:
            x = sy[j] - (s[j] + load)
            if not active[j] and not marks[j] and x >= x_cut:
                if rng.random() * p_cut < _p_activate(x, T, alpha, dt):
                    marks[j] = True
                    count += 1
            j += rng.geometric(p_cut)
    return count


@njit(cache=True)
def _marked(marks, idx):
    """The marked sites into ``idx``, increasing; returns how many. Eight marks at a time:
    marks are rare, and a word of none costs one test."""
    words = marks.view(np.uint8)[: marks.size - marks.size % 8].view(np.uint64)
    k = 0
    for w in range(words.size):
        if words[w]:
            for i in range(8 * w, 8 * w + 8):
                idx[k] = i
                k += np.int64(marks[i])
    for i in range(8 * words.size, marks.size):
        idx[k] = i
        k += np.int64(marks[i])
    return k


@njit(cache=True)
def _sources(s, load, marks, strain, src, idx):
    """The plastic sources of a step of instantaneous events, whose activations are in
    ``marks``: their sites in ``idx[:k]`` (increasing), their plastic strains ``strain
    sigma_i`` in ``src`` (``strain`` is ``1 / g0`` or 1; ``src`` is zero outside them between
    steps); returns ``k``."""
    k = _marked(marks, idx)
    for j in range(k):
        src[idx[j]] = (s[idx[j]] + load) * strain
    return k


@njit(cache=True)
def _finite_sources(s, sy, active, off, load, step, rng, T, alpha, dt, x_cut, p_cut, thermal, rate, src, idx):
    """A step of finite events, in one pass: the inactive sites that activate (as
    :func:`_activate` decides, the far sites' candidates met in the pass), each for a
    Geometric(1 - e^-rate) number of steps, ``ceil(E / rate)`` with E ~ Exp(1), its last step
    in ``off``; then every active site's plastic rate ``n_i sigma_i / tau`` (tau = 1) into
    ``src``, the active sites into ``idx[:k]``. Returns ``(activations, k)``."""
    n = s.size
    far = thermal and p_cut > 0.0
    j = rng.geometric(p_cut) - 1 if far else n  # the next far candidate (geometric skips)
    count, k = 0, 0
    for i in range(n):
        a = active[i]
        if not a:
            x = sy[i] - (s[i] + load)
            if x <= 0.0:
                a = True
            elif thermal:
                if x < x_cut:
                    a = rng.random() < _p_activate(x, T, alpha, dt)
                elif i == j:
                    a = rng.random() * p_cut < _p_activate(x, T, alpha, dt)
            if a:
                active[i] = True
                off[i] = step + max(1, math.ceil(rng.standard_exponential() / rate)) - 1
                count += 1
        if i == j:
            j += rng.geometric(p_cut)
        src[i] = s[i] + load if a else 0.0
        idx[k] = i  # a branch-free compaction of the active sites
        k += np.int64(a)
    return count, k


@njit(cache=True)
def _sum(s):
    """``sum(s)`` in four interleaved partial sums (no serial dependence: 4x faster, and fixed)."""
    t0 = t1 = t2 = t3 = 0.0
    m = s.size - s.size % 4
    for i in range(0, m, 4):
        t0 += s[i]
        t1 += s[i + 1]
        t2 += s[i + 2]
        t3 += s[i + 3]
    for i in range(m, s.size):
        t0 += s[i]
    return (t0 + t1) + (t2 + t3)


@njit(cache=True, inline="always")
def _add_and_mark(s, i, d, sy, marks, load):
    """``s_i += d``, and mark site i if it is then at its threshold at ``load`` (the next
    step's activation at T = 0, as :func:`_activate` tests it). Returns 1 for a mark, else 0."""
    v = s[i] + d
    s[i] = v
    hit = sy[i] - (v + load) <= 0.0
    marks[i] = hit
    return np.int64(hit)


@njit(cache=True)
def _propagate(s, src, idx, k, scale, greal, k_real, plans, spectrum, kernel, field, sy, marks, load, mark):
    """``s += scale G * src`` for the ``k`` sources ``idx[:k]``; returns ``(sum(s), FFT used,
    sites marked)``. Up to ``k_real`` sources in real space, ``O(k N)`` with the propagator
    ``greal``; more by one FFT pair of :func:`yielding.eshelby.convolve`. With ``mark`` the
    last pass over ``s`` also marks every site at its threshold at ``load``
    (:func:`_add_and_mark`; the caller then skips :func:`_activate`). Unsigned indices: no
    negative-index test, so the loops vectorise."""
    count = 0
    if k > k_real:
        convolve(plans, spectrum, kernel)
        if mark:
            for i in range(s.size):
                count += _add_and_mark(s, np.uint64(i), scale * field[i], sy, marks, load)
        else:
            for i in range(s.size):
                s[i] += scale * field[i]
        return _sum(s), True, count
    L = greal.shape[0]
    for j in range(k):
        c = idx[j]
        a = scale * src[c]
        cy, cx = c // L, c % L
        last = mark and j == k - 1
        for y in range(L):  # row y of s: x < cx gets G[y - cy, L - cx + x], the rest G[y - cy, x - cx]
            row = greal[(y - cy) % L]
            base = y * L
            if last:
                for x in range(cx):
                    count += _add_and_mark(s, np.uint64(base + x), a * row[np.uint64(L - cx + x)], sy, marks, load)
                for x in range(cx, L):
                    count += _add_and_mark(s, np.uint64(base + x), a * row[np.uint64(x - cx)], sy, marks, load)
            else:
                for x in range(cx):
                    s[np.uint64(base + x)] += a * row[np.uint64(L - cx + x)]
                for x in range(cx, L):
                    s[np.uint64(base + x)] += a * row[np.uint64(x - cx)]
    return _sum(s), False, count


@njit(cache=True)
def _renew(sy, active, off, src, idx, k, step, rng, finite, y_min, y_scale):
    """New thresholds after the update: for the sites that just released (instantaneous, and
    their sources back to zero) or whose event ends with this step (finite)."""
    for j in range(k):
        i = idx[j]
        if not finite:
            sy[i] = y_min + y_scale * rng.standard_exponential()
            src[i] = 0.0
        elif off[i] <= step:
            active[i] = False
            sy[i] = y_min + y_scale * rng.standard_exponential()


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
        h += counts[b] * _hazard(edges[b] - shift, T, alpha, dt)
    return h


@njit(cache=True)
def _min_distance(s, sy, load):
    """``min_i sy_i - (s_i + load)``, in eight interleaved minima (no serial dependence: 4x faster)."""
    m = s.size - s.size % 8
    a0 = a1 = a2 = a3 = a4 = a5 = a6 = a7 = np.inf
    for i in range(0, m, 8):
        a0, a1 = min(a0, sy[i] - (s[i] + load)), min(a1, sy[i + 1] - (s[i + 1] + load))
        a2, a3 = min(a2, sy[i + 2] - (s[i + 2] + load)), min(a3, sy[i + 3] - (s[i + 3] + load))
        a4, a5 = min(a4, sy[i + 4] - (s[i + 4] + load)), min(a5, sy[i + 5] - (s[i + 5] + load))
        a6, a7 = min(a6, sy[i + 6] - (s[i + 6] + load)), min(a7, sy[i + 7] - (s[i + 7] + load))
    x_min = min(min(min(a0, a1), min(a2, a3)), min(min(a4, a5), min(a6, a7)))
    for i in range(m, s.size):
        x_min = min(x_min, sy[i] - (s[i] + load))
    return x_min


@njit(cache=True)
def _any_crossing(s, sy, load):
    for i in range(s.size):
        if sy[i] - (s[i] + load) <= 0.0:
            return True
    return False


@njit(cache=True)
def _first_crossing(s, sy, steps0, v, k_max):
    """The first step after ``steps0`` at which a site reaches its threshold with the
    fixed-step arithmetic (``sy_i - (s_i + (steps0 + k) v) <= 0``), or -1 past ``k_max``:
    ``ceil(x_min / v)`` from one pass for ``x_min``, tested site by site only where
    ``x_min / v`` lies within rounding of a whole step."""
    load = steps0 * v
    x_min = _min_distance(s, sy, load)
    if not (v > 0.0 and x_min / v < k_max):
        return -1
    r = x_min / v
    k = max(1, math.ceil(r))
    margin = 1e-10 * (1.0 + abs(load) + abs(x_min)) / v  # in steps: far above any rounding
    if r - math.floor(r) < margin or math.ceil(r) - r < margin:
        while k > 1 and _any_crossing(s, sy, (steps0 + k - 1) * v):
            k -= 1  # rounding: the crossing comes a step earlier
        while not _any_crossing(s, sy, (steps0 + k) * v):
            k += 1  # or later
    return k if k <= k_max else -1


@njit(cache=True)
def _far_first(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, shift, horizon, marks):
    """The far sites (``x - shift >= x_cut`` all stretch long, so every probability is below
    ``p_cut``): their Bernoulli(p_cut) candidates form one stream, whose next step holding any
    is geometric with ``P = 1 - (1 - p_cut)^n``; a candidate step's sites follow from a
    truncated geometric law, each kept with probability ``p / p_cut``. Returns the first step
    with an activation (marked), or -1 past ``horizon``."""
    n = s.size
    far_p = -math.expm1(n * math.log1p(-p_cut)) if p_cut > 0.0 else 0.0
    if far_p <= 0.0:
        return -1
    load = steps0 * v
    c = rng.geometric(far_p)
    while c <= horizon:
        first = -1
        j = min(n - 1, int(math.log1p(-rng.random() * far_p) / math.log1p(-p_cut)))
        while j < n:
            x = sy[j] - (s[j] + load)
            xc = sy[j] - (s[j] + (steps0 + c) * v)
            if x - shift >= x_cut and rng.random() * p_cut < _p_activate(xc, T, alpha, dt):
                marks[j] = True
                first = c
            j += rng.geometric(p_cut)
        if first >= 0:
            return first
        c += rng.geometric(far_p)
    return -1


@njit(cache=True)
def _mark_crossings(s, sy, bins, b, load, rng, T, alpha, dt, h_max, marks):
    """One candidate step for the sites of bin ``b``, thinned under their bound ``h_max`` and
    resolved in one pass: the first level is exponential truncated to ``[0, h_max)``; the site
    where the running sum of the hazards first exceeds it activates, and the next level lies
    an exponential above. No crossing (probability ``1 - (1 - e^-H) / (1 - e^-h_max)``, ``H``
    their total) rejects the step; given one, the first level is exponential truncated to
    ``[0, H)``, as it must be. Returns whether a site activated."""
    level = -math.log1p(math.expm1(-h_max) * rng.random())
    acc = 0.0
    found = False
    for i in range(s.size):
        if bins[i] == b:
            acc += _hazard(sy[i] - (s[i] + load), T, alpha, dt)
            if acc > level:
                marks[i] = True
                found = True
                level = acc + rng.standard_exponential()
    return found


@njit(cache=True)
def _near_first(s, sy, bins, counts, edges, steps0, v, rng, T, alpha, dt, horizon, marks):
    """The near sites' first step with an activation within ``horizon`` (marked), or -1.

    Site i does not activate in step k with probability ``exp(-h_i(k))``, the hazard
    ``h_i(k) = dt exp(-(sy_i - (s_i + (steps0 + k) v))^alpha / T)``, which grows with k. The
    sites are in bins of distance (:func:`_near_bins`), and bin b's are bounded by ``B_b(k) =
    n_b h(edge_b - k v)``. Steps are thinned window by window under the bins' total bound at
    the window's end, each window the expected wait at its start, halved until it holds at
    most two candidates on average. In a candidate step the bins fire by the same crossings
    of levels, applied to their bounds, and a bin that fires is resolved site by site
    (:func:`_mark_crossings`): each step has the exact law, and a step that holds no
    activation costs the bins, not the sites."""
    j0 = 0
    h0 = _bin_hazard(counts, edges, 0.0, T, alpha, dt)
    while j0 < horizon:
        w = horizon - j0 if h0 * (horizon - j0) <= 1.0 else max(1, int(1.0 / h0))
        while True:  # about one expected candidate under the bound, two at most
            h_max = _bin_hazard(counts, edges, (j0 + w) * v, T, alpha, dt)
            if w == 1 or w * h_max <= 2.0:
                break
            w //= 2
        j1 = j0 + w
        if h_max > 0.0:
            c = j0 + math.floor(rng.standard_exponential() / h_max) + 1.0
            while c <= j1:
                k = int(c)
                level = -math.log1p(math.expm1(-h_max) * rng.random())
                acc = 0.0
                found = False
                for b in range(edges.size):
                    h_b = counts[b] * _hazard(edges[b] - k * v, T, alpha, dt)
                    acc += h_b
                    if acc > level:
                        found |= _mark_crossings(s, sy, bins, b, (steps0 + k) * v, rng, T, alpha, dt, h_b, marks)
                        level = acc + rng.standard_exponential()
                if found:
                    return k
                c += math.floor(rng.standard_exponential() / h_max) + 1.0
        j0, h0 = j1, h_max
    return -1


@njit(cache=True)
def _near_bins(s, sy, load, T, alpha, x_cut, shift):
    """The sites within ``x_cut`` of their thresholds by the stretch's end, by bins of their
    distance ``x = sy - (s + load)`` now: ``(bins, counts, edges)``, each site's bin (``nb``,
    one past the last, for the far ones), the bins' sizes, and their lower edges (a hair
    below, for rounding). Bins are ``T / (2 alpha x_top^(alpha - 1))`` wide, ``x_top =
    x_cut + shift``: a bin's bound is within about ``e^(1/2)`` of its sites' hazards."""
    n = s.size
    x_top = x_cut + shift
    if x_top <= 0.0:  # no site is near
        return np.zeros(n, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0)
    nb = min(4096, max(1, math.ceil(x_top * 2.0 * alpha * x_top ** (alpha - 1.0) / T)))
    inv_width = nb / x_top
    bins = np.empty(n, dtype=np.int64)
    for i in range(n):  # branch-free
        x = sy[i] - (s[i] + load)
        b = np.int64(min(nb - 1.0, max(x, 0.0) * inv_width))
        bins[i] = nb if x - shift >= x_cut else b  # the far sites are :func:`_far_first`'s
    counts = np.zeros((4, nb + 1), dtype=np.int64)  # four histograms: no store waits on the last
    for i in range(n):
        counts[i & 3, bins[i]] += 1
    edges = np.arange(nb) / inv_width - 1e-12 * (1.0 + abs(load))
    return bins, counts.sum(axis=0)[:nb], edges


@njit(cache=True)
def _quiet_stretch(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, thermal, k_max, marks):
    """The steps until the next activation, from step ``steps0`` with no site marked (one at its
    threshold ends the stretch athermally at its first step).

    Returns ``(k, kind)``: the first ``k - 1`` steps are quiet (no site activates) and
    step ``k`` is ``THERMAL`` (its activations already in ``marks``), ``ATHERMAL`` (a site
    reaches its threshold: the caller runs that step in full), or ``QUIET`` with ``k = k_max``
    (nothing happens within the cap). Same law as stepping one step at a time; at T = 0 the
    same steps, found with the fixed-step integrator's own arithmetic (``load = steps v``).
    Thermally, the sites near their thresholds by the stretch's end (within ``x_cut``) go
    through :func:`_near_first`, the others through :func:`_far_first`; the earlier wins.
    """
    k_a = _first_crossing(s, sy, steps0, v, k_max)
    horizon = k_max if k_a < 0 else k_a - 1
    if thermal and horizon >= 1:
        n = s.size
        load = steps0 * v
        shift = horizon * v * (1.0 + 1e-12)  # x_i(k) >= x_i - shift for k <= horizon, a hair more for rounding
        c_far = _far_first(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, shift, horizon, marks)
        bins, counts, edges = _near_bins(s, sy, load, T, alpha, x_cut, shift)
        c_near = _near_first(s, sy, bins, counts, edges, steps0, v, rng, T, alpha, dt, horizon if c_far < 0 else c_far,
                             marks)  # fmt: skip
        if 0 <= c_near < c_far:  # the far activation comes later: it is not this stretch's
            for i in range(n):
                if marks[i] and sy[i] - (s[i] + load) - shift >= x_cut:
                    marks[i] = False
        first = c_near if c_far < 0 or 0 <= c_near < c_far else c_far
        if first >= 0:
            return first, THERMAL
    if k_a > 0:
        return k_a, ATHERMAL
    return k_max, QUIET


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
    sample_steps: int


class _Arrays(NamedTuple):
    """The arrays of a system (its state, its scratch, its propagator), as its compiled loop
    reads them."""

    s: np.ndarray
    sy: np.ndarray
    active: np.ndarray
    off: np.ndarray
    marks: np.ndarray
    idx: np.ndarray
    src: np.ndarray
    field: np.ndarray
    greal: np.ndarray
    plans: np.ndarray
    spectrum: np.ndarray
    kernel: np.ndarray


@njit(cache=True)
def _plastic(m, a, rng, step, sum_s, ffts, k_finite):
    """The plastic part of step ``step``, whose activations are in ``marks`` (finite events:
    whose ``k_finite`` sources :func:`_finite_sources` has set).
    Returns ``(sources, sum_s, ffts, ready)``; for instantaneous events the sources are the
    activations. At T = 0 with instantaneous events ``marks`` then hold the next step's
    activations, ``ready`` of them (found in the update's pass, as :func:`_activate` would:
    the full step that follows skips it); otherwise ``ready`` is -1."""
    load = step * m.v
    k = k_finite if m.finite else _sources(a.s, load, a.marks, m.strain, a.src, a.idx)
    ready = -1
    if k:
        scale = m.dt if m.finite else 1.0
        mark = not (m.thermal or m.finite)  # the next step's activations, found in the update's pass
        nxt = load + m.v
        sum_s, fft, ready = _propagate(a.s, a.src, a.idx, k, scale, a.greal, m.k_real, a.plans, a.spectrum, a.kernel,
                                       a.field, a.sy, a.marks, nxt, mark)  # fmt: skip
        ffts += fft
        _renew(a.sy, a.active, a.off, a.src, a.idx, k, step, rng, m.finite, m.y_min, m.y_scale)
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
    samples are in ``out``, or with ``max_steps >= 0`` exactly that many full steps. ``counters`` are the
    system's ``(steps, sum_s, events, ffts, acc, fill, quiet, run, streak)``; returns
    ``(counters, samples written, activations in the last full step)``.

    Event-driven, a quiet stretch replaces the fixed steps from a quiet state when the
    quiet run expected there (``run``, a running mean of the steps from a quiet state to its
    first activation, ``streak`` counting the current one) is at least ``RUN_MIN`` steps:
    shorter ones cost more to find than to step through. The choice depends on the chain's
    past only, and both give the next steps' law, so it leaves the chain's law unchanged.
    """
    steps, sum_s, events, ffts, acc, fill, quiet, run, streak = counters
    n = a.s.size
    done, full, n_new, ready = 0, 0, 0, -1  # ready: the next full step's activations, if already marked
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
            k, kind = _quiet_stretch(a.s, a.sy, steps, m.v, rng, m.T, m.alpha, m.dt, m.x_cut, m.p_cut, m.thermal,
                                     cap, a.marks)  # fmt: skip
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
        k_finite = 0
        if m.finite:
            n_new, k_finite = _finite_sources(a.s, a.sy, a.active, a.off, steps * m.v, steps, rng, m.T, m.alpha, m.dt,
                                              m.x_cut, m.p_cut, m.thermal, m.off_rate, a.src, a.idx)  # fmt: skip
        elif ready < 0:
            n_new = _activate(a.s, a.sy, a.active, steps * m.v, rng, m.T, m.alpha, m.dt, m.x_cut, m.p_cut,
                              m.thermal, a.marks)  # fmt: skip
        else:  # found by the last update (T = 0, instantaneous events)
            n_new = ready
        acc += sum_s / n + (steps - 0.5) * m.v
        fill += 1
        k, sum_s, ffts, ready = _plastic(m, a, rng, steps, sum_s, ffts, k_finite)
        events += n_new
        quiet = _settled(m, a, k)
        if was_quiet:
            streak += 1
            if n_new:
                run += (streak - run) * RUN_WEIGHT
                streak = 0
    return (steps, sum_s, events, ffts, acc, fill, quiet, run, streak), done, n_new


class EPMSystem:
    """An L x L elasto-plastic lattice at fixed temperature ``T`` and strain rate ``gdot``.

    Stresses are ``s_i + steps * v`` with ``v = mu gdot dt``: the uniform loading is a global
    offset, computed the same way by both integrators, so that at T = 0 they are one chain.
    All mutable state is in attributes (the checkpoint takes every array and scalar).
    """

    arrested = False  # it always flows (driven at a strain rate)

    def __init__(self, params: dict, T: float, gdot: float, rng: np.random.Generator, state=None):
        self.params = dict(params)
        self.T, self.gdot, self.rng = float(T), float(gdot), rng
        L = int(params["L"])
        self.L, self.N = L, L * L
        self.dt = float(params["dt"])
        self.alpha = float(params["alpha"])
        self.finite = params["events"] == "finite"
        integrator = params["integrator"]
        self.event_driven = integrator == "event" or (integrator == "auto" and not self.finite)
        if self.event_driven and self.finite:
            raise ValueError("epm: the event-driven integrator needs instantaneous events")
        G = eshelby_kernel(L, params["kernel"], q0=-float(params["kappa"]))
        self.fft = EshelbyFFT(G, L)
        self.g0 = -float(self.fft.real[0, 0])  # the self term
        self.strain = 1.0 / self.g0 if params["plastic_strain"] == "sigma/g0" else 1.0  # per unit stress released
        self._src = self.fft.source.reshape(-1)
        self._field = self.fft.field.reshape(-1)
        self.y_min, self.y_scale = float(params["y_min"]), float(params["y_scale"])
        self.thermal = self.T > 0.0
        self.x_cut = (CUT * self.T) ** (1.0 / self.alpha) if self.thermal else 0.0
        self.p_cut = -math.expm1(-self.dt * math.exp(-CUT)) if self.thermal else 0.0
        self.off_rate = self.dt / float(params["tau_off"])  # a finite event ends w.p. 1 - e^-off_rate a step
        self.v = self.gdot * self.dt  # loading per step (mu = 1)
        self.marks = np.zeros(self.N, dtype=np.bool_)
        self._idx = np.zeros(self.N, dtype=np.int64)
        if state is None:
            self.s = np.zeros(self.N)
            self.sy = self.y_min + self.y_scale * rng.standard_exponential(self.N)
            self.active = np.zeros(self.N, dtype=np.bool_)
            self.off = np.zeros(self.N, dtype=np.int64)
        else:
            self.set_state(state)
        self.sum_s = float(self.s.sum())
        self.steps = 0
        self.events = 0
        self.ffts = 0
        strain = 0.01  # a sample spans a strain of 0.01, and at least a unit of time
        self.sample_steps = max(1, round(max(1.0, strain / self.gdot if self.gdot > 0 else 1.0) / self.dt))
        self.min_time = MIN_STRAIN / self.gdot if self.gdot > 0 else 0.0
        # from zero stress the mean relaxes over a strain of 2 to 8 (python benchmarks/epm_relaxation.py)
        self.burn_in = BURN_IN_STRAIN / self.gdot if self.gdot > 0 else 0.0
        self._acc, self._fill = 0.0, 0
        self._quiet = False  # no site active after the last step: a quiet stretch may follow
        self._run, self._streak = float(RUN_MIN), 0  # quiet runs: their running mean, the current one
        self._model = _Model(self.T, self.alpha, self.dt, self.x_cut, self.p_cut, self.thermal, self.finite,
                             self.event_driven, self.strain, self.y_min, self.y_scale, self.off_rate, self.v,
                             real_space_sources(L), self.sample_steps)  # fmt: skip

    @property
    def time(self) -> float:
        return self.steps * self.dt

    @property
    def load(self) -> float:
        return self.steps * self.v

    @property
    def mean_stress(self) -> float:
        return self.sum_s / self.N + self.steps * self.v

    def _compiled(self, n_samples: int, out: np.ndarray, max_steps: int) -> tuple[int, int]:
        fft = self.fft
        arrays = _Arrays(self.s, self.sy, self.active, self.off, self.marks, self._idx, self._src, self._field,
                         fft.real, fft.plans, fft.spectrum_reals, fft.kernel_reals)  # fmt: skip
        counters = (self.steps, self.sum_s, self.events, self.ffts, self._acc, self._fill, self._quiet, self._run,
                    self._streak)  # fmt: skip
        counters, done, n_new = _run(self._model, arrays, self.rng, counters, n_samples, out, max_steps)
        (self.steps, self.sum_s, self.events, self.ffts, self._acc, self._fill, self._quiet, self._run,
         self._streak) = counters  # fmt: skip
        return done, n_new

    def step(self) -> int:
        """One full fixed step; returns how many sites activated in it. Records the mean
        stress averaged over the step into the current sample (``advance`` completes it)."""
        return self._compiled(0, np.empty(0), 1)[1]

    def advance(self, n_samples: int) -> np.ndarray:
        """``n_samples`` means of the mean stress, each over ``sample_steps`` steps (a sample
        overfilled by single ``step`` calls is the mean over all its steps)."""
        out = np.empty(n_samples)
        self._compiled(n_samples, out, -1)
        if not math.isfinite(self.sum_s):  # any non-finite stress makes the running sum non-finite
            self._non_finite()
        return out

    def _non_finite(self):
        """Raise :class:`NonFiniteState`, naming the step, the first non-finite site and the point."""
        bad = np.flatnonzero(~(np.isfinite(self.s) & np.isfinite(self.sy)))
        site = int(bad[0]) if bad.size else -1
        value = f"s={self.s[site]}, sy={self.sy[site]}" if bad.size else f"sum={self.sum_s}"
        raise NonFiniteState(
            f"epm: non-finite stress by step {self.steps} (t = {self.time:g}, site {site}: {value}) "
            f"at T={self.T:g}, gdot={self.gdot:g}, params={self.params}"
        )

    def get_state(self) -> dict:
        """The physical state: stresses (loading included), thresholds, active sites."""
        return {"L": self.L, "sigma": self.s + self.load, "sy": self.sy.copy(), "active": self.active.copy(),
                "steps_left": np.where(self.active, self.off - self.steps, 0)}  # fmt: skip

    def set_state(self, state: dict) -> None:
        if int(state["L"]) != self.L:
            raise ValueError(f"state is for L = {int(state['L'])}, the system has L = {self.L}")
        self.s = np.array(state["sigma"], dtype=float)
        self.sy = np.array(state["sy"], dtype=float)
        self.active = np.array(state["active"], dtype=np.bool_)
        self.off = np.array(state["steps_left"], dtype=np.int64)
        self.steps = 0
        self.sum_s = float(self.s.sum())  # the running sum must describe the new stresses


def real_space_sources(L: int) -> int:
    """The most sources a step updates in real space (``O(k N)``) rather than by an FFT pair:
    about where k sources in real space cost as much as the pair (``python
    benchmarks/bench_epm.py --crossover``). A function of L only, so that a run does not depend
    on the machine."""
    return max(1, 2 * int(math.log2(L)) - 7)


def make_system(params: dict, T: float, drive: float, seed: int, state=None) -> EPMSystem:
    return EPMSystem(params, T, drive, stream(seed, T, drive), state)


def check_params(params: dict) -> list[tuple[str, object, str]]:
    """Physical constraints the schema cannot state: ``(key, value, why)`` for each one broken."""
    if params["integrator"] == "event" and params["events"] == "finite":
        return [("integrator", "event", "the event-driven integrator needs events: instantaneous")]
    if params["events"] == "finite" and not params["dt"] < 0.5 * params["tau_off"]:
        return [("dt", params["dt"], f"must be < tau_off/2 = {0.5 * params['tau_off']:.6g} to resolve event durations")]
    return []


# Nanoseconds per site per step of the fixed-step integrator, rounded up from benchmarks/bench_epm.py.
NS_PER_SITE_STEP = 20.0
STARTUP_SECONDS = 30.0


def estimated_seconds(params: dict, accuracy: dict) -> float:
    """An upper bound on one point's wall time: ``t_max / dt`` fixed steps of ``L^2`` sites."""
    return STARTUP_SECONDS + accuracy["t_max"] / params["dt"] * params["L"] ** 2 * NS_PER_SITE_STEP * 1e-9
