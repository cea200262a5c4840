"""Prandtl-Tomlinson particle with heavy-tailed mechanical noise and thermal noise.

    dx/dt = -V'(x) + k0 (w - x) + sqrt(T) eta_0,    <eta_0(t) eta_0(t')> = 2 delta(t - t')
    dw    = b gdot dt + a (gdot dt)^H X,              X: the driver's jump law (noise_law)
    sigma = k0 <w - x>                                (time average in steady state)

One Euler-Maruyama step of length dt:

    x <- x + dt [-V'(x) + k0 (w - x)] + sqrt(2 T dt) N(0, 1)
    w <- w + b gdot dt + a (gdot dt)^H X

The cuspy potential may instead be stepped exactly inside each parabola (``integrator:
exact``, :func:`_run_exact` and :mod:`.ou_cell`), with a step that may grow with the rate as
``dt gdot^(-dt_rate_exponent)``.

The paper writes the mechanical noise as a rate, dw/dt = b gdot + a gdot^H eta_H with
eta_H = S (1/(R^H + eps) - 1); taken literally its effect over a given strain would depend
on dt. Written as an increment over the strain gdot dt, it is a Levy flight: a sum of n
eta_H tends to n^H times the symmetric stable law of index 1/H with eta_H's tail
(:func:`yielding.noise.fill_stable`), but slowly, with corrections of relative order
n^(1 - 2H) = n^(-1/3) from eta_H's bulk, so results drawn with eta_H each step
(``noise_law: eta_h``) drift with dt, about as dt^(1/3). The default draws X from that
stable law (``noise_law: stable``), whose sums keep their law: the noise felt over a strain
interval is the dt -> 0 limit of the paper's at any dt.

Potentials have period 1 (``c_omega`` makes the generic one zero-mean over a period):

    cuspy   -V'(x) = floor(x) - x          (integer part: the paper's [x])
    smooth  -V'(x) = sin(2 pi x)
    omega   -V'(x) = [1 - cos(2 pi x)]^(omega/2) / c_omega - 1
                   = A_omega |sin(pi x)|^omega - 1,   A_omega = 2^(omega/2) / c_omega

Stress estimator. Summing the x update over a run of length t gives, exactly,

    k0 <w - x> = b gdot + <V'(x)> + (W_t - B_t - [d(t) - d(0)]) / t

with W_t the driver's noise displacement and B_t the thermal one, both of zero mean. The
two estimators have the same expectation, but W_t / t is heavy-tailed and decays only as
t^(H - 1) = t^(-1/3), while V'(x) is bounded. The steady state therefore uses
sigma = b gdot + <V'(x)> (the analogue of the 2D models' gdot = mean(-V') + sigma); the
kernel also returns k0 <w - x>, and a test checks the identity step by step.

The state is kept as x = n + u with an integer period count n and u in [0, 1), and the
spring extension d = w - x, so no precision is lost however far the particle travels.
"""

import functools
import math
from typing import NamedTuple

import numpy as np

from ..errors import NonFiniteState
from ..noise import fill_eta_h, fill_stable, stream
from ..sources import njit
from . import ou_cell
from .contract import STARTUP_SECONDS, SystemBase

POTENTIALS = ("cuspy", "smooth", "omega")
CUSPY, SMOOTH, OMEGA = range(3)
DRIVE = "gdot"
USES_FFT = False  # no FFT: its jobs need no FFTW wisdom
OBSERVABLE = "sigma"
CHUNK_STEPS = 32768  # steps per kernel call when mechanical noise is drawn in bulk


def omega_prefactor(omega: float) -> float:
    """``A_omega = sqrt(pi) Gamma(omega/2 + 1) / Gamma(omega/2 + 1/2)``, so that
    ``A_omega <|sin(pi x)|^omega> = 1`` over a period."""
    return math.exp(0.5 * math.log(math.pi) + math.lgamma(omega / 2 + 1) - math.lgamma(omega / 2 + 0.5))


def minus_dV(x, potential: str, omega: float = 1.5):
    """The force ``-V'(x)`` of the named potential (NumPy, for analysis and plots)."""
    x = np.asarray(x, dtype=float)
    u = x - np.floor(x)
    if potential == "cuspy":
        return -u
    if potential == "smooth":
        return np.sin(2 * np.pi * u)
    return omega_prefactor(omega) * np.abs(np.sin(np.pi * u)) ** omega - 1.0


def potential_energy(x, potential: str, omega: float = 1.5):
    """``V(x)`` with ``V(0) = 0``: cuspy ``(u^2 + floor(x))/2`` with ``u = x - floor(x)``,
    smooth ``(cos(2 pi x) - 1)/(2 pi)``, omega by quadrature of ``-V'`` over one period."""
    x = np.asarray(x, dtype=float)
    n = np.floor(x)
    u = x - n
    if potential == "cuspy":
        return 0.5 * (u * u + n)
    if potential == "smooth":
        return (np.cos(2 * np.pi * x) - 1.0) / (2 * np.pi)
    grid = np.linspace(0.0, 1.0, 20001)
    f = minus_dV(grid, potential, omega)
    V = -np.concatenate(([0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(grid))))
    return np.interp(u, grid, V)


def curvature_bounds(potential: str, omega: float = 1.5) -> tuple[float, float]:
    """``(max -V'', max |V''|)`` over the smooth parts of the potential.

    A finite sigma_c needs ``k0 < max -V''``; the explicit step is stable for
    ``dt < 2 / (k0 + max |V''|)``. A cusp where -V' jumps up makes ``max -V''`` infinite.
    """
    if potential == "cuspy":
        return math.inf, 1.0
    if potential == "smooth":
        return 2 * math.pi, 2 * math.pi
    u = np.linspace(0.0, 1.0, 200001)[1:-1]
    # d/du of A |sin(pi u)|^omega - 1
    fp = omega_prefactor(omega) * omega * np.pi * np.sin(np.pi * u) ** (omega - 1) * np.cos(np.pi * u)
    return float(fp.max()), float(np.abs(fp).max())


@njit(cache=True, inline="always")
def _force(u, potential, omega, a_omega):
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
def _kernel(potential: int):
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
                f = _force(u, potential, omega, a_omega)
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
def _run_exact(state, period, rng, eta, p, steps_per_block, out_sigma, out_spring, out_u, out_n, out_d):
    """The cuspy potential's exact stepper (:mod:`.ou_cell`), with :func:`_kernel`'s arguments.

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


MIN_PERIODS = 20.0  # a run keeps, after its transient, at least this many periods of strain


def step_length(params: dict, gdot: float) -> float:
    """``dt gdot^(-dt_rate_exponent)`` (``dt`` itself at gdot = 0 or exponent 0)."""
    exponent = float(params["dt_rate_exponent"])
    return float(params["dt"]) * (gdot**-exponent if exponent and gdot > 0 else 1.0)


class PTSystem(SystemBase):
    """One particle at fixed temperature ``T`` and strain rate ``gdot``, starting at x = w = 0."""

    STATE = ("_state", "_period", "steps")

    def __init__(self, params: dict, T: float, gdot: float, rng: np.random.Generator):
        self.params = dict(params)
        self.T = float(T)
        self.gdot = float(gdot)
        self.rng = rng
        k0, a, b, H = (float(params[k]) for k in ("k0", "a", "b", "H"))
        dt = step_length(params, gdot)
        omega = float(params["omega"])
        self.dt = dt
        self._p = Step(dt, k0, b * gdot * dt, a * (gdot * dt) ** H, math.sqrt(2.0 * self.T * dt), omega,
                       omega_prefactor(omega), self.T, float(params["edge_dt"]))  # fmt: skip
        self.H = H
        self.eps = float(params["eps"])
        self.noise_law = params["noise_law"]
        self.thermal = self.T > 0.0
        self.mechanical = a > 0.0 and gdot > 0.0
        exact = params["integrator"] == "exact"
        self._kernel = _run_exact if exact else _kernel(POTENTIALS.index(params["potential"]))
        self._state = np.zeros(2)  # u, d
        self._period = np.zeros(1, dtype=np.int64)  # n
        self.steps = 0
        self.sample_steps = max(1, round(1.0 / dt))
        # the slowest scale: the time between slips, a period of the potential at rate gdot
        self.min_time = MIN_PERIODS / gdot if gdot > 0 else 0.0
        self.burn_in = 0.0  # it forgets x = w = 0 within a period: MSER finds that transient

    def run(self, n_blocks: int, steps_per_block: int) -> dict:
        """Advance ``n_blocks * steps_per_block`` steps; per block, the means of both stress
        estimators and the state at its end (``x = n + u``, ``w = x + d``)."""
        out = {
            "sigma": np.empty(n_blocks),
            "spring": np.empty(n_blocks),
            "u": np.empty(n_blocks),
            "n": np.empty(n_blocks, dtype=np.int64),
            "d": np.empty(n_blocks),
        }
        if n_blocks == 0:
            return out
        per_call = min(max(1, CHUNK_STEPS // steps_per_block), n_blocks) if self.mechanical else n_blocks
        if self.mechanical:
            eta = np.empty(per_call * steps_per_block)
            work = np.empty((2, eta.size))
        for first in range(0, n_blocks, per_call):
            last = min(first + per_call, n_blocks)
            if self.mechanical:
                size = (last - first) * steps_per_block
                self.draw_jumps(eta[:size], work)
            bad = self._kernel(
                self._state,
                self._period,
                self.rng if self.thermal else None,
                eta[:size] if self.mechanical else None,
                self._p,
                steps_per_block,
                *(out[key][first:last] for key in ("sigma", "spring", "u", "n", "d")),
            )
            if bad >= 0:
                step = self.steps + (first + bad + 1) * steps_per_block
                raise NonFiniteState(
                    f"pt: non-finite state (u={out['u'][first + bad]}, d={out['d'][first + bad]}) by step {step} "
                    f"(t = {step * self.dt:g}) at T={self.T:g}, gdot={self.gdot:g}, params={self.params}"
                )
        self.steps += n_blocks * steps_per_block
        return out

    def draw_jumps(self, out: np.ndarray, work: np.ndarray) -> None:
        """The driver's noise for ``out.size`` steps, by ``noise_law`` (``work``: ``(2, >= out.size)``)."""
        if self.noise_law == "stable":
            fill_stable(self.rng, out, self.H, work)
        else:
            fill_eta_h(self.rng, out, self.H, self.eps, work[0, : out.size])

    def advance(self, n_samples: int) -> np.ndarray:
        """``n_samples`` consecutive means of ``b gdot + V'(x)``, each over ``sample_steps`` steps."""
        return self.run(n_samples, self.sample_steps)["sigma"]

    def get_state(self) -> dict:
        """The physical state: position ``x = n + u`` and spring extension ``d = w - x``."""
        return {"u": self._state[0], "d": self._state[1], "n": self._period[0]}

    def set_state(self, state: dict) -> None:
        self._state[:] = (state["u"], state["d"])
        self._period[0] = state["n"]


def make_system(params: dict, T: float, drive: float, seed: int, state=None) -> PTSystem:
    """The system of one point, with its own random stream; from x = w = 0 or ``state``."""
    system = PTSystem(params, T, drive, stream(seed, T, drive))
    if state is not None:
        system.set_state(state)
    return system


def check_params(params: dict) -> list[tuple[str, object, str]]:
    """Physical constraints the schema cannot state: ``(key, value, why)`` for each one broken."""
    problems = []
    max_neg, max_abs = curvature_bounds(params["potential"], params["omega"])
    if not params["k0"] < max_neg:
        problems.append(
            (
                "k0",
                params["k0"],
                f"must be < max(-V'') = {max_neg:.6g} for {params['potential']}, or no sigma_c > 0 exists",
            )
        )
    if params["noise_law"] == "stable" and params["a"] > 0 and not params["H"] > 0.5:
        problems.append(("H", params["H"], "must be > 1/2 for noise_law stable: no stable law has index 1/H > 2"))
    if params["dt_rate_exponent"] and params["integrator"] != "exact":
        problems.append(
            ("dt_rate_exponent", params["dt_rate_exponent"], "needs integrator: exact (Euler's dt is bounded)")
        )
    if params["integrator"] == "exact":
        if params["potential"] != "cuspy":
            problems.append(("integrator", "exact", "is for the cuspy potential, whose force is linear in each cell"))
        if not params["edge_dt"] <= params["dt"]:
            problems.append(("edge_dt", params["edge_dt"], f"must be <= dt = {params['dt']:g}"))
        return problems
    dt_max = 2.0 / (params["k0"] + max_abs)
    if not params["dt"] < dt_max:
        problems.append(
            ("dt", params["dt"], f"must be < 2/(k0 + max|V''|) = {dt_max:.6g}, the explicit step's stability limit")
        )
    return problems


def trajectory(
    params: dict, gdot: float, strain: float, samples: int, rng: np.random.Generator, T: float = 0.0
) -> dict:
    """About ``samples`` snapshots of x(t), w(t) while the driver advances by ``strain = b gdot t``.

    Recording starts after a warm-up of ``ceil(1/k0) + 2`` units of strain (past the first
    ramp from x = w = 0), with both positions shifted by the whole periods travelled so far.
    """
    system = PTSystem(params, T, gdot, rng)
    per_strain = 1.0 / (params["b"] * gdot * system.dt)  # steps per unit of driver advance
    system.run(1, max(1, round((math.ceil(1.0 / params["k0"]) + 2) * per_strain)))
    n0 = int(system._period[0])
    total = max(1, round(strain * per_strain))
    steps_per_block = max(1, total // samples)
    n_blocks = total // steps_per_block
    out = system.run(n_blocks, steps_per_block)
    t = system.dt * steps_per_block * np.arange(1, n_blocks + 1)
    x = (out["n"] - n0) + out["u"]
    return {"t": t, "strain": params["b"] * gdot * t, "x": x, "w": x + out["d"], "sigma": params["k0"] * out["d"]}


# Nanoseconds per step, rounded up from the slowest case (T > 0, a > 0, the stable jump law)
# of each potential in the speed table of the docs' Measurements (`python
# benchmarks/bench_pt.py`); the exact stepper's (170 ns at T = 0.01, gdot = 1e-3, dt = 0.05,
# measured beside it) with a margin, its Euler steps at a cusp costing about what the Euler
# code's do.
NS_PER_STEP = {"cuspy": 100.0, "smooth": 140.0, "omega": 160.0}
NS_PER_EXACT_STEP = 250.0


def estimated_seconds(params: dict, accuracy: dict) -> float:
    """An upper bound on one point's wall time, for a scheduler's time limit.

    A point stops at its accuracy target or at ``t_max``, so it takes at most ``t_max / dt``
    steps (``dt`` at gdot = 1, the shortest for the rates a scene runs), each costing
    :data:`NS_PER_STEP` of its potential, plus :data:`STARTUP_SECONDS`; the exact stepper
    takes at most ``t_max / min(dt, edge_dt)`` steps of :data:`NS_PER_EXACT_STEP`. The
    temperature and strain rate do not enter: they change when the target is met, not the bound.
    """
    if params["integrator"] == "exact":
        return STARTUP_SECONDS + accuracy["t_max"] / min(params["dt"], params["edge_dt"]) * NS_PER_EXACT_STEP * 1e-9
    return STARTUP_SECONDS + accuracy["t_max"] / params["dt"] * NS_PER_STEP[params["potential"]] * 1e-9
