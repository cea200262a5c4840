"""Exact steps of the cuspy Prandtl-Tomlinson particle inside one parabola of its potential.

In cell n of the cuspy potential (x = n + u, 0 <= u < 1) and while the driver moves as
W(s) = W0 + v s (W = w - n, v = b gdot, between two jumps of its noise), the particle obeys

    du = [k0 W(s) - kappa u] ds + sqrt(2 T) dB,        kappa = 1 + k0,

an Ornstein-Uhlenbeck process pulled towards the moving centre c(s) = k0 W(s) / kappa. With
the lag L = k0 v / kappa^2 and y0 = u(0) - c(0), for any s

    m(s)     = E u(s)   = c(0) - L + kappa L s + (y0 + L) e^{-kappa s}
    Var u(s)            = T (1 - e^{-2 kappa s}) / kappa
    int_0^s m           = [c(0) - L] s + kappa L s^2 / 2 + (y0 + L) (1 - e^{-kappa s}) / kappa

and, given its end point, the thermal part z(s) = u(s) - m(s) (an OU bridge from 0) has
E[int_0^s z | z(s)] = z(s) tanh(kappa s / 2) / kappa. m has at most one turning point, a minimum
at e^{-kappa s*} = L / (y0 + L), so its extremes over a step lie at the ends or there. At
T = 0 the first time m reaches an edge of the cell is found by bisection on the monotone
piece that holds it.
"""

import math

from ..sources import njit

BISECTIONS = 64  # halvings of the bracket of a crossing time: far below one ulp of the step


@njit(cache=True, inline="always")
def mean(s, u0, W0, k0, v):
    """``m(s)``, the mean position in the cell after a time s."""
    kappa = 1.0 + k0
    c0 = k0 * W0 / kappa
    lag = k0 * v / (kappa * kappa)
    return c0 - lag + kappa * lag * s + (u0 - c0 + lag) * math.exp(-kappa * s)


@njit(cache=True, inline="always")
def mean_integral(s, u0, W0, k0, v):
    """``int_0^s m(r) dr``."""
    kappa = 1.0 + k0
    c0 = k0 * W0 / kappa
    lag = k0 * v / (kappa * kappa)
    return (c0 - lag) * s + 0.5 * kappa * lag * s * s - (u0 - c0 + lag) * math.expm1(-kappa * s) / kappa


@njit(cache=True, inline="always")
def turning_time(u0, W0, k0, v):
    """Where m stops falling: ``s*`` (its minimum), 0 if it rises from the start, inf if it
    falls throughout (a driver at rest, the particle above the centre)."""
    kappa = 1.0 + k0
    lag = k0 * v / (kappa * kappa)
    excess = u0 - k0 * W0 / kappa + lag  # y0 + L
    if excess <= lag:
        return 0.0
    if lag <= 0.0:
        return math.inf
    return math.log(excess / lag) / kappa


@njit(cache=True, inline="always")
def extremes(h, u0, W0, k0, v):
    """``(min, max)`` of m over [0, h]."""
    end = mean(h, u0, W0, k0, v)
    low = mean(min(turning_time(u0, W0, k0, v), h), u0, W0, k0, v)
    return min(u0, end, low), max(u0, end)


@njit(cache=True)
def _bisect(a, b, level, rising, u0, W0, k0, v):
    """The time in [a, b] where m crosses ``level``, m monotone on [a, b]."""
    for _ in range(BISECTIONS):
        mid = 0.5 * (a + b)
        above = mean(mid, u0, W0, k0, v) >= level
        if above == rising:
            b = mid
        else:
            a = mid
    return b


@njit(cache=True)
def first_exit(h, u0, W0, k0, v):
    """The first time in (0, h] at which m leaves [0, 1): ``(s, +1)`` through u = 1,
    ``(s, -1)`` through u = 0, or ``(-1, 0)`` if it stays inside."""
    fall_end = min(turning_time(u0, W0, k0, v), h)
    if fall_end > 0.0 and mean(fall_end, u0, W0, k0, v) < 0.0:
        return _bisect(0.0, fall_end, 0.0, False, u0, W0, k0, v), -1
    if mean(h, u0, W0, k0, v) >= 1.0:
        return _bisect(fall_end, h, 1.0, True, u0, W0, k0, v), 1
    return -1.0, 0


@njit(cache=True, inline="always")
def thermal_std(h, k0, T):
    """The standard deviation of u(h) given u(0): ``sqrt(T (1 - e^{-2 kappa h}) / kappa)``."""
    kappa = 1.0 + k0
    return math.sqrt(-T * math.expm1(-2.0 * kappa * h) / kappa)


@njit(cache=True, inline="always")
def bridge_weight(h, k0):
    """``tanh(kappa h / 2) / kappa``: E[int_0^h z | z(h)] = z(h) times this."""
    kappa = 1.0 + k0
    return math.tanh(0.5 * kappa * h) / kappa
