"""Prandtl-Tomlinson particle with heavy-tailed mechanical noise and thermal noise.

    dx/dt = -V'(x) + k0 (w - x) + sqrt(T) eta_0,    <eta_0(t) eta_0(t')> = 2 delta(t - t')
    dw    = b gdot dt + a (gdot dt)^H X,              X: the driver's jump law (noise_law)
    sigma = k0 <w - x>                                (time average in steady state)

One Euler-Maruyama step of length dt:

    x <- x + dt [-V'(x) + k0 (w - x)] + sqrt(2 T dt) N(0, 1)
    w <- w + b gdot dt + a (gdot dt)^H X

The cuspy potential may instead be stepped exactly inside each parabola (``integrator:
exact``, :func:`.pt_steppers.run_exact` and :mod:`.ou_cell`), with a step that may grow with the rate as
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

import math

import numpy as np

from ..errors import NonFiniteState
from ..noise import fill_eta_h, fill_stable, stream
from .contract import STARTUP_SECONDS, SystemBase
from .pt_steppers import Step, kernel, run_exact

POTENTIALS = ("cuspy", "smooth", "omega")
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
        self._p = Step(
            dt,
            k0,
            b * gdot * dt,
            a * (gdot * dt) ** H,
            math.sqrt(2.0 * self.T * dt),
            omega,
            omega_prefactor(omega),
            self.T,
            float(params["edge_dt"]),
        )
        self.H = H
        self.eps = float(params["eps"])
        self.noise_law = params["noise_law"]
        self.thermal = self.T > 0.0
        self.mechanical = a > 0.0 and gdot > 0.0
        exact = params["integrator"] == "exact"
        self._kernel = run_exact if exact else kernel(POTENTIALS.index(params["potential"]))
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
