"""Quenched disorder as a pure function: the width of interval k at site i.

``width(key, i, k) = 1 + U(key, i, k)``, with ``U`` uniform on [0, 1) from a counter-based
hash (three rounds of the SplitMix64 finaliser over the key, the site and the interval
index). A site that moves back into an interval meets the same width again, and no
realisation is stored: memory is O(N) whatever the strain. ``offset(key, i)`` places the
origin of site i's interval 0, so that e = 0 falls at a uniform position inside it.
"""

import numpy as np
from numba import uint64

from .sources import njit

_GOLDEN = 0x9E3779B97F4A7C15
_M1 = 0xBF58476D1CE4E5B9
_M2 = 0x94D049BB133111EB
_TO_UNIT = 1.0 / 9007199254740992.0  # 2^-53
_OFFSET_STREAM = 0x5DEECE66D


@njit(cache=True, inline="always")
def _mix(z):
    """SplitMix64 finaliser (a bijection of uint64)."""
    z = (z ^ (z >> uint64(30))) * uint64(_M1)
    z = (z ^ (z >> uint64(27))) * uint64(_M2)
    return z ^ (z >> uint64(31))


@njit(cache=True, inline="always")
def uniform(key, i, k):
    """U(key, i, k) in [0, 1): 53 bits of the hash of (key, site i, interval k)."""
    z = _mix(uint64(key) + uint64(_GOLDEN))
    z = _mix(z ^ (uint64(i) * uint64(_GOLDEN)))
    z = _mix(z ^ (uint64(np.int64(k)) * uint64(_M2)))
    return float(z >> uint64(11)) * _TO_UNIT


@njit(cache=True, inline="always")
def width(key, i, k):
    """Width of interval k at site i: uniform on [1, 2)."""
    return 1.0 + uniform(key, i, k)


@njit(cache=True)
def widths(key, sites, ks):
    """``width(key, sites[j], ks[j])`` for arrays (tests and analysis)."""
    out = np.empty(len(sites))
    for j in range(len(sites)):
        out[j] = width(key, sites[j], ks[j])
    return out


@njit(cache=True)
def initial_intervals(key, n_sites, el, er):
    """Interval 0 of every site, placed so that e = 0 is at a uniform point inside it."""
    for i in range(n_sites):
        w = width(key, i, 0)
        el[i] = -w * uniform(uint64(key) ^ uint64(_OFFSET_STREAM), i, 0)
        er[i] = el[i] + w
