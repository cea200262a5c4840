"""The plastic update of the elasto-plastic model: the sources of a step, ``s += scale G * src``
in real space for a few sources or by one FFT pair, and the new thresholds of the sites whose
events end."""

import numpy as np

from ...eshelby import convolve
from ...sources import njit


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
def _propagate(s, src, idx, k, scale, greal, k_real, plans, spectrum, kernel, field, sy, marks, load, mark, sum_s,
               g_sum):  # fmt: skip
    """``s += scale G * src`` for the ``k`` sources ``idx[:k]``; returns ``(sum(s), FFT used,
    sites marked)``. Up to ``k_real`` sources in real space, ``O(k N)`` with the propagator
    ``greal``, the sum then ``sum_s + scale g_sum sum_j src_j`` from the one before (``g_sum =
    sum(greal)``, the q = 0 identity: no pass); more by one FFT pair of
    :func:`yielding.eshelby.convolve`, the sum summed anew. With ``mark`` the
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
        sum_s += a * g_sum
    return sum_s, False, count


@njit(cache=True)
def _renew(sy, active, off, src, idx, k, compact, step, rng, finite, y_min, y_scale, marks):
    """New thresholds after the update: for the sites that just released (instantaneous, and
    their sources back to zero) or whose event ends with this step (finite). The sites are
    ``idx[:k]``; with finite events and not ``compact``, the active sites whose event ends,
    marked by a vectorised pass and listed in site order (the same draws as a pass over all)."""
    if not finite:
        for j in range(k):
            i = idx[j]
            sy[i] = y_min + y_scale * rng.standard_exponential()
            src[i] = 0.0
        return
    if not compact:
        for i in range(sy.size):
            marks[i] = active[i] & (off[i] <= step)
        k = _marked(marks, idx)
    for j in range(k):
        i = idx[j]
        marks[i] = False
        if off[i] <= step:
            active[i] = False
            sy[i] = y_min + y_scale * rng.standard_exponential()
