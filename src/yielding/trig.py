"""``sin(2 pi z)`` for ``|z| <= 1/2`` without a library call, for the per-site passes.

``a = min(|z|, 1/2 - |z|)`` (exact, Sterbenz) maps the argument to ``x = 2 pi a`` in
[0, pi/2], where the Taylor series through ``x^21`` is exact to 1.2e-18; the result carries
the sign of ``z``. Straight-line code, so it inlines and pipelines where ``math.sin`` is a
call. Checked against ``numpy.sin`` to a few ulp by ``tests/test_trig.py``.
"""

import math

from .sources import njit

_C = tuple((-1) ** n / math.factorial(2 * n + 1) for n in range(11))  # x, -x^3/3!, ..., x^21/21!


@njit(cache=True, inline="always")
def sin_2pi(z):
    """sin(2 pi z) for |z| <= 1/2."""
    a = abs(z)
    b = 0.5 - a
    a = a if a < b else b  # a select, not min(): min's NaN handling keeps loops from vectorising
    x = 2.0 * math.pi * a
    x2 = x * x
    p = _C[10]
    p = p * x2 + _C[9]
    p = p * x2 + _C[8]
    p = p * x2 + _C[7]
    p = p * x2 + _C[6]
    p = p * x2 + _C[5]
    p = p * x2 + _C[4]
    p = p * x2 + _C[3]
    p = p * x2 + _C[2]
    p = p * x2 + _C[1]
    p = p * x2 + _C[0]
    return math.copysign(x * p, z)
