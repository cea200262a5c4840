"""The plastic update of the elasto-plastic model: the sources of a step, ``s += scale G * src``
in real space for a few sources or by one FFT pair, and the new thresholds of the sites whose
events end (finite events: found in a timing wheel, :func:`_fill_wheel`)."""

import numpy as np
from numba.cpython.unsafe.numbers import trailing_zeros

from ...eshelby import convolve
from ...sources import njit

DENSE_MARKS = 32  # more than one mark in DENSE_MARKS sites: listed by one store per site
WHEEL = 64  # slots of the timing wheel of finite events (a power of 2)


@njit(cache=True)
def _marked(marks, idx, expected):
    """The marked sites into ``idx``, increasing; returns how many. ``expected`` (about how
    many are marked; any value gives the same list) picks the faster way: for dense marks, one
    branch-free store per site; for sparse ones, eight marks at a time, a word of none costing
    one test and each mark of the others found by its trailing zeros (marks are 0 or 1 bytes)."""
    k = 0
    if expected * DENSE_MARKS > marks.size:
        for i in range(marks.size):
            idx[k] = i
            k += np.int64(marks[i])
        return k
    words = marks.view(np.uint8)[: marks.size - marks.size % 8].view(np.uint64)
    for w in range(words.size):
        x = words[w]
        while x:
            idx[k] = 8 * w + (trailing_zeros(x) >> 3)
            k += 1
            x &= x - np.uint64(1)
    for i in range(8 * words.size, marks.size):
        idx[k] = i
        k += np.int64(marks[i])
    return k


@njit(cache=True)
def _sources(s, load, marks, expected, strain, src, idx):
    """The plastic sources of a step of instantaneous events, whose activations are in
    ``marks`` (about ``expected`` of them, for :func:`_marked`): their sites in ``idx[:k]``
    (increasing), their plastic strains ``strain sigma_i`` in ``src`` (``strain`` is ``1 /
    g0`` or 1; ``src`` is zero outside them between steps); returns ``k``."""
    k = _marked(marks, idx, expected)
    for j in range(k):
        src[idx[j]] = (s[idx[j]] + load) * strain
    return k


@njit(cache=True, inline="always")
def _add_and_mark(s, i, d, sy, marks, load):
    """``s_i += d``, and mark site i if it is then at its threshold at ``load`` (the next
    step's activation at T = 0, as :func:`_activate` tests it). Returns 1 for a mark, else 0."""
    v = s[i] + d
    s[i] = v
    hit = sy[i] - (v + load) <= 0.0
    marks[i] = hit
    return np.int64(hit)


@njit(cache=True, inline="always")
def _add_one(s, i, d, sy, marks, load, mark):
    """``s_i += d`` (with ``mark`` by :func:`_add_and_mark`); returns ``(s_i, sites marked)``."""
    if mark:
        hit = _add_and_mark(s, i, d, sy, marks, load)
        return s[i], hit
    s[i] += d
    return s[i], np.int64(0)


@njit(cache=True)
def _add_field(s, field, scale, sy, marks, load, mark):
    """``s += scale field`` (with ``mark``, :func:`_add_and_mark`) in one pass that also sums
    the new ``s``, in four interleaved partial sums (no serial dependence, and a fixed order);
    returns ``(sum(s), sites marked)``."""
    t0 = t1 = t2 = t3 = 0.0
    count = 0
    m = s.size - s.size % 4
    for i in range(0, m, 4):
        v0, c0 = _add_one(s, np.uint64(i), scale * field[i], sy, marks, load, mark)
        v1, c1 = _add_one(s, np.uint64(i + 1), scale * field[i + 1], sy, marks, load, mark)
        v2, c2 = _add_one(s, np.uint64(i + 2), scale * field[i + 2], sy, marks, load, mark)
        v3, c3 = _add_one(s, np.uint64(i + 3), scale * field[i + 3], sy, marks, load, mark)
        t0 += v0
        t1 += v1
        t2 += v2
        t3 += v3
        count += (c0 + c1) + (c2 + c3)
    for i in range(m, s.size):
        v0, c0 = _add_one(s, np.uint64(i), scale * field[i], sy, marks, load, mark)
        t0 += v0
        count += c0
    return (t0 + t1) + (t2 + t3), count


@njit(cache=True)
def _propagate(
    s, src, idx, k, scale, greal, k_real, plans, spectrum, kernel, field, sy, marks, load, mark, sum_s, g_sum
):
    """``s += scale G * src`` for the ``k`` sources ``idx[:k]``; returns ``(sum(s), FFT used,
    sites marked)``. Up to ``k_real`` sources in real space, ``O(k N)`` with the propagator
    ``greal``, the sum then ``sum_s + scale g_sum sum_j src_j`` from the one before (``g_sum =
    sum(greal)``, the q = 0 identity: no pass); more by one FFT pair of
    :func:`yielding.eshelby.convolve`, the sum summed anew in the pass that adds the field
    (:func:`_add_field`). With ``mark`` the last pass over ``s`` also marks every site at its
    threshold at ``load`` (:func:`_add_and_mark`; the caller then skips :func:`_activate`).
    Unsigned indices: no negative-index test, so the loops vectorise."""
    count = 0
    if k > k_real:
        convolve(plans, spectrum, kernel)
        sum_s, count = _add_field(s, field, scale, sy, marks, load, mark)
        return sum_s, True, count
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
def _renew(sy, src, idx, k, rng, y_min, y_scale):
    """New thresholds, and their sources back to zero, for the ``k`` sites ``idx[:k]`` that just
    released (instantaneous events)."""
    for j in range(k):
        i = idx[j]
        sy[i] = y_min + y_scale * rng.standard_exponential()
        src[i] = 0.0


@njit(cache=True, inline="always")
def _enter(wheel, i, last):
    """Site i's event, whose last step is ``last``, into the wheel: bit ``i mod 64`` of word
    ``i // 64`` in slot ``last mod WHEEL`` (``wheel[i // 64, slot]``: a word's slots side by
    side, so events that start in site order write near each other)."""
    wheel[i >> 6, last & (wheel.shape[1] - 1)] |= np.uint64(1) << np.uint64(i & 63)


@njit(cache=True)
def _fill_wheel(active, off, steps, wheel):
    """The timing wheel of the finite events after step ``steps``: each active site in the slot
    of its last step ``off_i`` (of the next step, ``steps + 1``, if that is later), a bit per site.
    A function of the state alone, so a resumed run rebuilds it as it was."""
    wheel[:] = 0
    for i in range(active.size):
        if active[i]:
            _enter(wheel, i, max(off[i], steps + 1))


@njit(cache=True)
def _renew_finite(sy, active, off, wheel, step, rng, y_min, y_scale):
    """The finite events that end with ``step``: of the sites in its slot of the wheel (every
    active site whose last step is ``step`` modulo the slots), those whose last step it is
    leave the slot, inactive with new thresholds drawn in site order."""
    slot = step & (wheel.shape[1] - 1)
    for w in range(wheel.shape[0]):
        x = wheel[w, slot]
        kept = x
        while x:
            b = trailing_zeros(x)
            x &= x - np.uint64(1)
            i = (w << 6) + b
            if off[i] <= step:
                active[i] = False
                sy[i] = y_min + y_scale * rng.standard_exponential()
                kept ^= np.uint64(1) << np.uint64(b)
        wheel[w, slot] = kept
