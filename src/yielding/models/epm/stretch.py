"""The quiet stretches of the elasto-plastic model, event-driven: from a step where no site is
marked, the first step in which one activates, at its threshold or thermally (binned thinning of
the near sites' hazards, :mod:`.activation`, and geometric skips over the far ones); the law is
that of one step at a time (see the package's docstring)."""

import math

import numpy as np

from ...sources import njit
from .activation import _bin_hazard, _hazard, _p_activate
from .release import _marked

QUIET, THERMAL, ATHERMAL = 0, 1, 2  # what ends a quiet stretch
LOOK = 0.25  # a stretch capped within LOOK x_cut of loading finds its first crossing among its near sites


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
def _first_crossing(s, sy, steps0, v, k_max, x_min):
    """The first step after ``steps0`` at which a site reaches its threshold with the
    fixed-step arithmetic (``sy_i - (s_i + (steps0 + k) v) <= 0``), or -1 past ``k_max``:
    ``ceil(x_min / v)`` from the least distance ``x_min`` (at ``steps0 v``, of every site that
    may cross within ``k_max``), tested site by site only where ``x_min / v`` lies within
    rounding of a whole step. A site at its threshold already (``x_min <= 0``) crosses in the
    first step, also without loading (v = 0)."""
    load = steps0 * v
    if x_min <= 0.0:
        return 1 if k_max >= 1 else -1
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
def _mark_crossings(s, sy, near, bins, m, b, load, rng, T, alpha, dt, h_max, marks):
    """One candidate step for the sites of bin ``b`` (of the near sites ``near[:m]``, in bins
    ``bins[:m]``), thinned under their bound ``h_max`` and
    resolved in one pass: the first level is exponential truncated to ``[0, h_max)``; the site
    where the running sum of the hazards first exceeds it activates, and the next level lies
    an exponential above. No crossing (probability ``1 - (1 - e^-H) / (1 - e^-h_max)``, ``H``
    their total) rejects the step; given one, the first level is exponential truncated to
    ``[0, H)``, as it must be. Returns whether a site activated."""
    level = -math.log1p(math.expm1(-h_max) * rng.random())
    acc = 0.0
    found = False
    for j in range(m):
        if bins[j] == b:
            i = near[j]
            acc += _hazard(sy[i] - (s[i] + load), T, alpha, dt)
            if acc > level:
                marks[i] = True
                found = True
                level = acc + rng.standard_exponential()
    return found


@njit(cache=True)
def _near_first(s, sy, near, bins, m, counts, edges, steps0, v, rng, T, alpha, dt, horizon, marks):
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
                    if not counts[b]:
                        continue  # adds nothing, and fires nothing: acc <= level after every bin
                    h_b = counts[b] * _hazard(edges[b] - k * v, T, alpha, dt)
                    acc += h_b
                    if acc > level:
                        found |= _mark_crossings(
                            s, sy, near, bins, m, b, (steps0 + k) * v, rng, T, alpha, dt, h_b, marks
                        )
                        level = acc + rng.standard_exponential()
                if found:
                    return k
                c += math.floor(rng.standard_exponential() / h_max) + 1.0
        j0, h0 = j1, h_max
    return -1


DENSE = 0.2  # near sites above this fraction (from a probe of 64 sites): every site is binned


@njit(cache=True)
def _near_bins(s, sy, load, T, alpha, x_cut, shift, near_mask, near, bins):
    """The sites within ``x_cut`` of their thresholds by the stretch's end, by bins of their
    distance ``x = sy - (s + load)`` now: ``(m, counts, edges, x_min)``, the sites ``near[:m]``
    (increasing) with their bins ``bins[:m]``, the bins' sizes, their lower edges (a hair
    below, for rounding), and the least distance among the listed sites. Bins are
    ``T / (2 alpha x_top^(alpha - 1))`` wide, ``x_top = x_cut + shift``: a bin's bound is
    within about ``e^(1/2)`` of its sites' hazards. The far sites are :func:`_far_first`'s.
    Few near sites (under ``DENSE`` of a probe) are marked by one vectorised pass, listed
    (:func:`_marked`, told the probe's count) and binned; many, and every site is binned in one
    branch-free pass and listed, the far ones in bin ``nb`` past the last, which no candidate
    step resolves. Both give the same bins to the same sites."""
    n = s.size
    x_top = x_cut + shift
    if x_top <= 0.0:  # no site is near
        return 0, np.zeros(0, dtype=np.int64), np.zeros(0), np.inf
    nb = min(4096, max(1, math.ceil(x_top * 2.0 * alpha * x_top ** (alpha - 1.0) / T)))
    inv_width = nb / x_top
    stride, probe = max(1, n // 64), 0
    for i in range(0, n, stride):
        probe += np.int64(not sy[i] - (s[i] + load) - shift >= x_cut)
    if probe > DENSE * -(-n // stride):  # of the sites probed
        m = n
        for i in range(n):  # branch-free
            x = sy[i] - (s[i] + load)
            near[i] = i
            bins[i] = nb if x - shift >= x_cut else np.int64(min(nb - 1.0, max(x, 0.0) * inv_width))
    else:
        for i in range(n):
            near_mask[i] = not sy[i] - (s[i] + load) - shift >= x_cut
        m = _marked(near_mask, near, probe * stride)
        for j in range(m):
            i = near[j]
            bins[j] = np.int64(min(nb - 1.0, max(sy[i] - (s[i] + load), 0.0) * inv_width))
    counts = np.zeros((4, nb + 1), dtype=np.int64)  # four histograms: no store waits on the last
    x_min = np.inf
    for j in range(m):
        counts[j & 3, bins[j]] += 1
        x_min = min(x_min, sy[near[j]] - (s[near[j]] + load))
    edges = np.arange(nb) / inv_width - 1e-12 * (1.0 + abs(load))
    return m, counts.sum(axis=0)[:nb], edges, x_min


def stretch_scratch(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The scratch of :func:`_quiet_stretch` for ``n`` sites: ``(near_mask, near, bins)``."""
    return np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)


@njit(cache=True)
def _quiet_stretch(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, thermal, k_max, marks, near_mask, near, bins):
    """The steps until the next activation, from step ``steps0`` with no site marked (one at its
    threshold ends the stretch athermally at its first step).

    Returns ``(k, kind, listed)``: the first ``k - 1`` steps are quiet (no site activates) and
    step ``k`` is ``THERMAL`` (its activations already in ``marks``), ``ATHERMAL`` (a site
    reaches its threshold: the caller runs that step in full), or ``QUIET`` with ``k = k_max``
    (nothing happens within the cap); ``listed`` is how many near sites ``near`` holds where
    they are every site within ``x_cut`` at step ``k`` (:func:`_activate_listed`), else -1.
    Same law as stepping one step at a time; at T = 0 the same steps, found with the
    fixed-step integrator's own arithmetic (``load = steps v``).
    Thermally, the sites near their thresholds by the stretch's end (within ``x_cut``) go
    through :func:`_near_first`, the others through :func:`_far_first`; the earlier wins.
    ``near_mask``, ``near`` and ``bins`` are scratch of one entry per site (:func:`_near_bins`).

    The near sites are those within ``x_cut + shift``, ``shift`` a bound on the loading over
    the stretch's horizon (to its cap, or to the step before the first crossing). Where the
    cap is short (``k_max v <= LOOK x_cut``: the caller caps a stretch at a look-ahead), the
    shift is the cap's: the near sites then hold every site that can cross within the cap,
    and their least distance gives the first crossing without a pass over all sites.
    """
    n = s.size
    load = steps0 * v
    look = thermal and k_max * v <= LOOK * x_cut
    if look:
        shift = k_max * v * (1.0 + 1e-12)  # x_i(k) >= x_i - shift for k <= k_max, a hair more for rounding
        m, counts, edges, x_min = _near_bins(s, sy, load, T, alpha, x_cut, shift, near_mask, near, bins)
    else:
        x_min = _min_distance(s, sy, load)
    k_a = _first_crossing(s, sy, steps0, v, k_max, x_min)
    horizon = k_max if k_a < 0 else k_a - 1
    if thermal and horizon >= 1:
        if not look:
            shift = horizon * v * (1.0 + 1e-12)
            m, counts, edges, _ = _near_bins(s, sy, load, T, alpha, x_cut, shift, near_mask, near, bins)
        c_far = _far_first(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, shift, horizon, marks)
        c_near = _near_first(
            s, sy, near, bins, m, counts, edges, steps0, v, rng, T, alpha, dt, horizon if c_far < 0 else c_far, marks
        )
        if 0 <= c_near < c_far:  # the far activation comes later: it is not this stretch's
            for i in range(n):
                if marks[i] and sy[i] - (s[i] + load) - shift >= x_cut:
                    marks[i] = False
        first = c_near if c_far < 0 or 0 <= c_near < c_far else c_far
        if first >= 0:
            return first, THERMAL, -1
    listed = m if look else -1  # the look-ahead's shift covers step k_a <= k_max
    if k_a > 0:
        return k_a, ATHERMAL, listed
    return k_max, QUIET, -1
