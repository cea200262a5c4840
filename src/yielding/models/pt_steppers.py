"""The compiled steppers of the Prandtl-Tomlinson particle (:mod:`.pt`): Euler-Maruyama for
every potential (:func:`kernel`), and the cuspy potential's exact one (:func:`run_exact`,
:mod:`.ou_cell`). Both take the state as ``(u, d)`` in ``state`` and the period count ``n`` in
``period`` (x = n + u, d = w - x) and the step's constants as a :class:`Step`."""

import functools
import math
from typing import NamedTuple

import numpy as np

from ..sources import njit
from . import ou_cell

CUSPY, SMOOTH, OMEGA = range(3)  # the potentials' numbers, compile-time constants of the kernels


@njit(cache=True, inline="always")
def force(u, potential, omega, a_omega):
    if potential == CUSPY:
        return -u
    if potential == SMOOTH:
        return math.sin(2.0 * math.pi * u)
    return a_omega * math.sin(math.pi * u) ** omega - 1.0


@njit(cache=True, inline="always")
def _into_cell(u, n):
    """``(u, n)`` with u brought back into [0, 1) by whole periods added to n."""
    shift = np.floor(u)
    u -= shift
    n += np.int64(shift)
    if u >= 1.0:  # u was a tiny negative number and u - floor(u) rounded to 1
        u -= 1.0
        n += 1
    return u, n


@njit(cache=True, inline="always")
def _block_end(blk, u, n, d, out_u, out_n, out_d):
    """Record the state at the end of block ``blk``; False if it is not finite."""
    out_u[blk] = u
    out_n[blk] = n
    out_d[blk] = d
    return math.isfinite(u) and math.isfinite(d)


@njit(cache=True, inline="always")
def _save(state, period, u, n, d):
    state[0] = u
    state[1] = d
    period[0] = n


class Step(NamedTuple):
    """The constants of one step, as the compiled stepper reads them."""

    dt: float
    k0: float
    drift: float  # b gdot dt, the driver's advance
    mech_amp: float  # a (gdot dt)^H, the scale of its noise
    therm_amp: float  # sqrt(2 T dt)
    omega: float
    a_omega: float  # A_omega of the generic potential
    T: float
    edge_dt: float  # the exact stepper's Euler step near a cell's edge


@functools.cache
def kernel(potential: int):
    """The compiled stepper for one potential (a compile-time constant of the closure)."""

    @njit(cache=True)
    def run(state, period, rng, eta, p, steps_per_block, out_sigma, out_spring, out_u, out_n, out_d):
        """Advance ``out_sigma.size`` blocks of ``steps_per_block`` Euler-Maruyama steps.

        Per block: ``out_sigma`` the mean of ``b gdot + V'(x)`` and ``out_spring`` the mean
        of ``k0 (w - x)``, both at the start of each step, and the state at its end. Step k
        takes its mechanical noise from ``eta[k]`` and its thermal N(0, 1) from ``rng``.
        Passing ``rng=None`` (T = 0) or ``eta=None`` (a = 0) compiles a variant without
        that effect: it draws nothing for it and has no branch for it. Returns the index of
        the first block that ended with a non-finite state, or -1.
        """
        dt, k0, drift, mech_amp, therm_amp = p.dt, p.k0, p.drift, p.mech_amp, p.therm_amp
        omega, a_omega = p.omega, p.a_omega
        u = state[0]
        d = state[1]
        n = period[0]
        k = 0
        for blk in range(out_sigma.size):
            acc_f = 0.0
            acc_d = 0.0
            for _ in range(steps_per_block):
                f = force(u, potential, omega, a_omega)
                acc_f += f
                acc_d += d
                dx = dt * (f + k0 * d)
                if rng is not None:
                    dx += therm_amp * rng.standard_normal()
                dw = drift
                if eta is not None:
                    dw += mech_amp * eta[k]
                    k += 1
                d += dw - dx
                u += dx
                if u >= 1.0 or u < 0.0:
                    u, n = _into_cell(u, n)
            out_sigma[blk] = drift / dt - acc_f / steps_per_block
            out_spring[blk] = k0 * acc_d / steps_per_block
            if not _block_end(blk, u, n, d, out_u, out_n, out_d):
                return blk
        _save(state, period, u, n, d)
        return -1

    return run


EDGE_SIGMAS = 6.0  # an exact thermal piece keeps its mean path this many thermal lengths inside the cell


@njit(cache=True, inline="always")
def _exact_piece(left, u, d, n, k0, v):
    """At T = 0: follow the mean path for ``left`` or up to the first edge it meets, there
    into the next cell. Returns ``(u, d, n, h, int_u)``: the state, the time taken, int u."""
    W0 = u + d
    h, edge = ou_cell.first_exit(left, u, W0, k0, v)
    if edge == 0:
        h = left
    int_u = ou_cell.mean_integral(h, u, W0, k0, v)
    if edge == 0:
        u = ou_cell.mean(h, u, W0, k0, v)
        return u, W0 + v * h - u, n, h, int_u
    edge_u = 1.0 if edge > 0 else 0.0  # where x stands in the old cell; d = W(h) - that
    return (0.0 if edge > 0 else 1.0 - 1e-16), W0 + v * h - edge_u, n + edge, h, int_u


@njit(cache=True, inline="always")
def _thermal_piece(left, u, d, n, k0, v, T, edge_dt, rng):
    """At T > 0: the longest exact piece (at most ``left``) whose mean path keeps
    :data:`EDGE_SIGMAS` thermal lengths inside the cell, or one Euler-Maruyama step of
    ``edge_dt`` near an edge. Returns ``(u, d, n, h, int_u)`` (int u: its expectation given
    the end point)."""
    kappa = 1.0 + k0
    W0 = u + d
    gap = min(u, 1.0 - u) / EDGE_SIGMAS  # first guess: the margin at the start
    h = left if gap * gap >= 2.0 * T / kappa else min(left, gap * gap / (2.0 * T))
    while h >= edge_dt:
        lo, hi = ou_cell.extremes(h, u, W0, k0, v)
        margin = EDGE_SIGMAS * math.sqrt(2.0 * T * min(h, 1.0 / kappa))
        if lo >= margin and hi + margin < 1.0:
            z = ou_cell.thermal_std(h, k0, T) * rng.standard_normal()
            int_u = ou_cell.mean_integral(h, u, W0, k0, v) + z * ou_cell.bridge_weight(h, k0)
            u = ou_cell.mean(h, u, W0, k0, v) + z
            return u, W0 + v * h - u, n, h, int_u
        h *= 0.25
    h = min(edge_dt, left)
    int_u = u * h
    dx = h * (k0 * d - u) + math.sqrt(2.0 * T * h) * rng.standard_normal()
    u += dx
    if u >= 1.0 or u < 0.0:
        u, n = _into_cell(u, n)
    return u, d + v * h - dx, n, h, int_u


@njit(cache=True)
def run_exact(state, period, rng, eta, p, steps_per_block, out_sigma, out_spring, out_u, out_n, out_d):
    """The cuspy potential's exact stepper (:mod:`.ou_cell`), with :func:`kernel`'s arguments.

    Each step of length dt first adds the driver's jump ``mech_amp * eta[k]`` to w, then moves
    w at speed ``v = b gdot`` while the particle follows exactly inside its parabola, in
    pieces. At T = 0 a crossing of a cell's edge is located and the step goes on in the next
    cell (:func:`_exact_piece`). At T > 0 a piece of length h is exact while its mean path
    stays :data:`EDGE_SIGMAS` thermal lengths ``sqrt(2 T min(h, 1/kappa))`` inside the cell;
    nearer an edge the particle takes Euler-Maruyama steps of ``edge_dt``
    (:func:`_thermal_piece`). The chance to cross unseen is then about 2e-9 a piece: a
    Brownian motion's 2 P(N > 6) for h <= 1/kappa, and less beyond, where the OU's spread
    saturates at sqrt(T/kappa) and its supremum over the piece (mean below 3 sqrt(T/kappa)
    for kappa h up to 100) exceeds the margin 8.5 sqrt(T/kappa) with a chance below e^-15
    (Borell-TIS). The default's slowest thermal points take about 2e5 pieces a period, so
    they miss about one slip in 2500 periods. The block means are time averages: exact
    integrals of the mean path plus the bridge's expected thermal part.
    """
    dt, k0, v, T, edge_dt = p.dt, p.k0, p.drift / p.dt, p.T, p.edge_dt
    u = state[0]
    d = state[1]
    n = period[0]
    k = 0
    for blk in range(out_sigma.size):
        acc_u = 0.0
        acc_d = 0.0
        for _ in range(steps_per_block):
            if eta is not None:
                d += p.mech_amp * eta[k]
                k += 1
            left = dt
            while left > 0.0:
                W0 = u + d
                if rng is None:
                    u, d, n, h, int_u = _exact_piece(left, u, d, n, k0, v)
                else:
                    u, d, n, h, int_u = _thermal_piece(left, u, d, n, k0, v, T, edge_dt, rng)
                acc_u += int_u
                acc_d += W0 * h + 0.5 * v * h * h - int_u  # int of d = W - u, W = W0 + v s
                left -= h
        span = steps_per_block * dt
        out_sigma[blk] = v + acc_u / span
        out_spring[blk] = k0 * acc_d / span
        if not _block_end(blk, u, n, d, out_u, out_n, out_d):
            return blk
    _save(state, period, u, n, d)
    return -1
