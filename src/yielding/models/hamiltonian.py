"""The stress-controlled 2D Hamiltonian model with disordered potentials.

    de_i/dt = -V_i'(e_i) + sum_j G_ij e_j + sigma + sqrt(T) xi_i,    <xi xi'> = 2 delta delta
    gdot    = mean_i(-V_i'(e_i)) + sigma                              (time-averaged)

on an L x L periodic lattice, with the Eshelby kernel of :mod:`yielding.eshelby` and
``G_0 = 0``. One Euler-Maruyama step of length dt:

    e <- e + dt [f(e) + (G * e) + sigma] + sqrt(2 T dt) N(0, 1),    f = -V'

Each site's e axis is cut into consecutive intervals whose widths ``Delta ~ U[1, 2)`` are a
pure function of (scene seed, site, interval index) (:mod:`yielding.disorder`). In the
interval [e_l, e_r), with ``e0 = (e_l + e_r)/2`` and ``Delta = e_r - e_l``:

    cuspy    f = A (e0 - e)
    smooth   f = A (Delta / 2 pi) sin(2 pi (e0 - e) / Delta)

with the amplitude ``A`` (1 by default; exposed because the paper's sigma_c cannot come
from the literal smooth form, whose sigma_c is at most A max(Delta)/(2 pi) = A/pi).

A step is: forward FFT of e, multiply by ``G_q / N``, inverse FFT (FFTW plans made once:
:class:`yielding.eshelby.EshelbyFFT`), then one fused Numba pass over the sites for the
force, the Euler update, the thermal noise, the interval bookkeeping (a loop, as a site may
cross several intervals in one step) and the sum of f for the strain rate. With FFTW plans
for more than one thread (a scene's ``threads``) the pass runs over as many Numba threads,
block by block; each site is updated by the same arithmetic, and only the rounding of the
sums differs (added per block, in block order: the result does not depend on the count). The thermal
normals are drawn in bulk, several steps at a time, from the point's
``numpy.random.Generator``. At T = 0 the pass draws nothing and instead records
``sum_i (de_i/dt)^2``: when its root falls below ``ARREST_RATE`` in every step of a sample, the finite system
has stopped (gdot = 0 exactly in the long run) and the point is recorded as arrested.
(The pass sums ``(de/dt)^2`` over sites rather than taking a maximum, which would keep it
from vectorising; the sum bounds the maximum.)

The strains are stored relative to a whole-number ``base`` that the run re-centres now and
then (:meth:`HamiltonianSystem._rebase`), so a lattice that has flowed to a strain of 1e6 or
1e9 keeps the full resolution of its position inside each interval.
"""

import functools
import math

import numpy as np
from numba import prange

from ..disorder import initial_intervals, width
from ..errors import NonFiniteState
from ..eshelby import EshelbyFFT, eshelby_kernel
from ..noise import stream
from ..sources import njit
from ..trig import sin_2pi
from .contract import STARTUP_SECONDS, SystemBase, check_lattice

POTENTIALS = ("cuspy", "smooth")
CUSPY, SMOOTH = range(2)
DRIVE = "sigma"
USES_FFT = True  # its jobs plan FFTs from the workflow's wisdom (rule fftw_wisdom)
OBSERVABLE = "gdot"
ARREST_RATE = 1e-10  # |de/dt| below which a T = 0 system counts as stopped
NOISE_BUFFER = 1 << 16  # normal draws per refill of the thermal-noise buffer (512 KiB: stays in L2)
BLOCK = 64  # sites per vectorised block of the pass
REBASE = 64.0  # the strains are re-centred by a multiple of this once site 0 is REBASE/2 away (_rebase)
REBASE_STEPS = 1024  # steps of a run between two checks for re-centring
MAX_JUMP = 2.0**24  # a step farther than this (or to inf) is a blow-up: the site is set to NaN
FASTMATH = {"contract", "reassoc", "nsz"}  # FMA and reordered sums; NaN and inf keep their meaning
# The pass also uses error_model="numpy": no zero-division test (widths are >= 1), which
# would otherwise keep the loop from vectorising.


def disorder_key(seed: int) -> int:
    """The quenched-disorder key of a scene: one sample per scene, shared by all its points."""
    return int(np.random.SeedSequence(seed, spawn_key=(0x6469736F,)).generate_state(1, dtype=np.uint64)[0])


@functools.cache
def _stepper(potential: int, threaded: bool = False):
    """The compiled per-site pass for one potential (a compile-time constant of the closure),
    serial or over Numba's threads (``threaded``).

    Sites go in blocks of ``BLOCK``. The serial pass carries its sums from block to block; the
    threaded one gives each block its own partial sums and adds them in block order, so its
    result does not depend on how many threads run it (nor on their schedule), only the sums'
    rounding differs from the serial pass's.
    """

    @njit(cache=True, fastmath=FASTMATH, error_model="numpy", inline="always")
    def block(start, size, e, field, el, er, k, key, sigma, dt, amplitude, noise, sum_f, sum_v2):
        """One Euler-Maruyama step of the sites ``start .. start + size - 1``, given the elastic
        ``field`` of ``e``.

        Longer than most functions here, by design: a branch-free (SIMD) update of the block,
        then, only if a site left its interval, the bookkeeping of that block while it is still
        in cache. ``noise`` holds each site's ``sqrt(2 T dt) N(0, 1)``; ``noise=None`` (T = 0)
        compiles a variant that adds none. Returns ``sum_f + sum_i f_i`` and ``sum_v2 + sum_i
        (de_i/dt)^2``, the latter only at T = 0 (unchanged otherwise).
        """
        crossed = 0
        for j in range(size):
            i = np.uint64(start + j)  # unsigned: no wrap-around test, so the loop vectorises
            lo = el[i]
            hi = er[i]
            w = hi - lo
            z = lo + 0.5 * w - e[i]
            if potential == CUSPY:
                f = amplitude * z
            else:
                f = amplitude * w * (0.5 / math.pi) * sin_2pi(z / w)
            sum_f += f
            v = f + field[i] + sigma
            ei = e[i] + dt * v
            if noise is not None:
                ei += noise[i]
            else:
                sum_v2 += v * v
            crossed += (ei >= hi) | (ei < lo)
            e[i] = ei
        if crossed:
            for j in range(size):
                i = np.uint64(start + j)
                ei = e[i]
                lo = el[i]
                hi = er[i]
                if ei >= hi or ei < lo:
                    if not abs(ei - lo) < MAX_JUMP:  # inf or a blow-up: the walk would never end;
                        e[i] = np.nan  # NaN instead, which the run's finiteness check reports
                        continue
                    kk = k[i]
                    while ei >= hi:
                        kk += 1
                        lo = hi
                        hi = lo + width(key, i, kk)
                    while ei < lo:
                        kk -= 1
                        hi = lo
                        lo = hi - width(key, i, kk)
                    k[i] = kk
                    el[i] = lo
                    er[i] = hi
        return sum_f, sum_v2

    if not threaded:

        @njit(cache=True, fastmath=FASTMATH, error_model="numpy")
        def step(e, field, el, er, k, key, sigma, dt, amplitude, noise):
            """One step of every site (:func:`block`, block after block); returns ``(sum_i f_i,
            sum_i (de_i/dt)^2)``, the latter only at T = 0 (0 otherwise)."""
            n = e.size
            sum_f = 0.0
            sum_v2 = 0.0
            for start in range(0, n, BLOCK):
                sum_f, sum_v2 = block(
                    start, min(BLOCK, n - start), e, field, el, er, k, key, sigma, dt, amplitude, noise, sum_f, sum_v2
                )
            return sum_f, sum_v2

        return step

    @njit(cache=True, fastmath=FASTMATH, error_model="numpy", parallel=True)
    def step_threaded(e, field, el, er, k, key, sigma, dt, amplitude, noise):
        """:func:`block` of every block over Numba's threads, its partial sums added in block order."""
        n = e.size
        blocks = (n + BLOCK - 1) // BLOCK
        parts = np.zeros((blocks, 2))
        for b in prange(blocks):
            start = b * BLOCK
            parts[b, 0], parts[b, 1] = block(
                start, min(BLOCK, n - start), e, field, el, er, k, key, sigma, dt, amplitude, noise, 0.0, 0.0
            )
        sum_f = 0.0
        sum_v2 = 0.0
        for b in range(blocks):
            sum_f += parts[b, 0]
            sum_v2 += parts[b, 1]
        return sum_f, sum_v2

    return step_threaded


def _numba_threads(threads: int) -> bool:
    """Give the threaded pass ``threads`` Numba threads, at most the cores Numba found
    (``NUMBA_NUM_THREADS``: more would only wait for each other). Returns whether the system
    takes the threaded pass (``threads > 1``), whose result does not depend on the count."""
    import numba

    n = min(int(threads), numba.config.NUMBA_NUM_THREADS)
    if n > 1:
        numba.set_num_threads(n)
    return threads > 1


@njit(cache=True)
def _fill_normals(rng, out, scale):
    for i in range(out.size):
        out[i] = scale * rng.standard_normal()


class HamiltonianSystem(SystemBase):
    """An L x L lattice at fixed temperature ``T`` and stress ``sigma``."""

    STATE = ("e", "el", "er", "k", "base", "steps", "arrested", "_noise", "_row")
    SCRATCH = ("_field",)  # the elastic field, transformed from e at the start of each step

    def __init__(self, params: dict, T: float, sigma: float, rng: np.random.Generator, key: int, state=None):
        self.params = dict(params)
        self.T, self.sigma, self.rng, self.key = float(T), float(sigma), rng, int(key)
        L = int(params["L"])
        self.L, self.N = L, L * L
        self.dt = float(params["dt"])
        self.amplitude = float(params["amplitude"])
        self.fft = EshelbyFFT(eshelby_kernel(L, params["kernel"], q0=0.0), L)
        self.e = self.fft.source.reshape(-1)  # the strain lives in the forward plan's input
        self._field = self.fft.field.reshape(-1)
        self.el = np.empty(self.N)
        self.er = np.empty(self.N)
        self.k = np.zeros(self.N, dtype=np.int64)
        self.base = 0.0  # a whole number: the strain of site i is base + e[i] (see _rebase)
        if state is None:
            self.e[:] = 0.0
            initial_intervals(np.uint64(self.key), self.N, self.el, self.er)
        else:
            self.set_state(state)
        self._step = _stepper(POTENTIALS.index(params["potential"]), _numba_threads(self.fft.threads))
        self.thermal = self.T > 0.0
        self._noise = np.empty((max(1, NOISE_BUFFER // self.N) if self.thermal else 0, self.N))  # drawn ahead
        self._row = len(self._noise)  # empty: refill before the first step
        self.steps = 0
        self.sample_steps = max(1, round(1.0 / self.dt))
        self.min_time = 0.0  # stress-controlled: no strain scale to wait for (t_max and min_eff bound the run)
        self.burn_in = 0.0  # a chain starts from its neighbour's state: MSER finds what transient is left
        self.arrested = False

    def _noise_row(self):
        if self._row == len(self._noise):
            _fill_normals(self.rng, self._noise.reshape(-1), math.sqrt(2.0 * self.T * self.dt))
            self._row = 0
        row = self._noise[self._row]
        self._row += 1
        return row

    def run(self, n_steps: int, sigma: float | None = None) -> tuple[float, float]:
        """Advance ``n_steps`` steps (at ``sigma``, default the system's); returns the mean of
        ``mean_i f_i`` over them and the largest ``sum_i (de_i/dt)^2`` of a step (T = 0 only)."""
        sigma = self.sigma if sigma is None else sigma
        step, fft, e, field, el, er, k = self._step, self.fft, self.e, self._field, self.el, self.er, self.k
        key = np.uint64(self.key)
        dt, amplitude = self.dt, self.amplitude
        total, vmax = 0.0, 0.0
        for first in range(0, n_steps, REBASE_STEPS):
            self._rebase()
            for _ in range(min(REBASE_STEPS, n_steps - first)):
                fft.apply()
                noise = self._noise_row() if self.thermal else None
                sum_f, v = step(e, field, el, er, k, key, sigma, dt, amplitude, noise)
                total += sum_f
                vmax = max(vmax, v)
        if not math.isfinite(total):
            bad = int(np.flatnonzero(~np.isfinite(self.e))[0]) if not np.isfinite(self.e).all() else -1
            raise NonFiniteState(
                f"hamiltonian: non-finite strain by step {self.steps + n_steps} (site {bad}) "
                f"at T={self.T:g}, sigma={sigma:g}, params={self.params}"
            )
        self.steps += n_steps
        return total / (n_steps * self.N), vmax

    def advance(self, n_samples: int) -> np.ndarray:
        """Up to ``n_samples`` means of ``gdot = sigma + mean(f)``, each over ``sample_steps``
        steps; fewer if the system arrests (T = 0), after which ``arrested`` is set."""
        out = np.empty(n_samples)
        for s in range(n_samples):
            mean_f, vmax = self.run(self.sample_steps)
            out[s] = self.sigma + mean_f
            if not self.thermal and vmax < ARREST_RATE**2:
                self.arrested = True
                return out[: s + 1]
        return out

    def get_state(self) -> dict:
        """The physical state (strain and interval bookkeeping), to hand on along a chain; the
        strains and interval edges are relative to ``base`` (absolute strain ``base + e``)."""
        return {
            "L": self.L,
            "e": self.e.copy(),
            "el": self.el.copy(),
            "er": self.er.copy(),
            "k": self.k.copy(),
            "base": self.base,
        }

    def set_state(self, state: dict) -> None:
        check_lattice(self.L, state)
        self.e[:] = state["e"]
        self.el[:] = state["el"]
        self.er[:] = state["er"]
        self.k[:] = state["k"]
        self.base = float(state.get("base", 0.0))
        self._rebase()

    def _rebase(self) -> None:
        """Move ``c = REBASE * round(e_0 / REBASE)`` from ``e``, ``el`` and ``er`` into ``base``.

        The strain grows without bound in a flowing state; stored as it is, an absolute strain
        of 1e6 would leave the position inside an interval (and the force, and the residual
        rate that decides arrest) only ~1e-10 of resolution. Re-centred, the arrays stay
        within a few REBASE of 0. ``c`` is a whole number, so the shift is exact for every
        site within |c|/2 of site 0, and it depends on the state only modulo REBASE: two
        states that differ by a multiple of REBASE are stored alike and run alike.
        """
        e0 = float(self.e[0])
        if abs(e0) < 0.5 * REBASE or not math.isfinite(e0):
            return
        c = REBASE * math.floor(e0 / REBASE + 0.5)
        self.e -= c
        self.el -= c
        self.er -= c
        self.base += c


def make_system(params: dict, T: float, drive: float, seed: int, state=None) -> HamiltonianSystem:
    """The system of one point; an independent start (no ``state``) first flows at
    ``flow_sigma`` for ``flow_time``."""
    rng = stream(seed, T, drive)
    disorder = seed if params["disorder_seed"] < 0 else params["disorder_seed"]
    system = HamiltonianSystem(params, T, drive, rng, disorder_key(disorder), state)
    if state is None and params["flow_time"] > 0:
        system.run(round(params["flow_time"] / system.dt), sigma=params["flow_sigma"])
        system.steps = 0
    return system


# Seconds per site per step, measured by benchmarks/bench_hamiltonian.py at L = 64 to 512
# (step time over N, the larger of T = 0 and T > 0, rounded up), and the start-up of a job.
NS_PER_SITE_STEP = {"cuspy": 12.0, "smooth": 16.0}


def estimated_seconds(params: dict, accuracy: dict) -> float:
    """An upper bound on one point's wall time, for a scheduler's time limit: at most
    ``t_max / dt`` steps of ``L^2`` sites each (plus an independent start's ``flow_time``)."""
    steps = (accuracy["t_max"] + params["flow_time"]) / params["dt"]
    return STARTUP_SECONDS + steps * params["L"] ** 2 * NS_PER_SITE_STEP[params["potential"]] * 1e-9


def check_params(params: dict) -> list[tuple[str, object, str]]:
    """Physical constraints the schema cannot state: ``(key, value, why)`` for each one broken."""
    dt_max = 2.0 / (params["amplitude"] + 1.0)
    if not params["dt"] < dt_max:
        return [
            ("dt", params["dt"], f"must be < 2/(amplitude + 1) = {dt_max:.6g}, the explicit step's stability limit")
        ]
    return []


def numpy_step(e, el, er, k, key, params, sigma, G, noise=None) -> float:
    """One step in plain NumPy (the reference the tests and the benchmark compare with).

    Same equations and order as the compiled pass; returns ``mean_i f_i``.
    """
    from ..disorder import widths

    L = params["L"]
    w = er - el
    z = el + 0.5 * w - e
    if params["potential"] == "cuspy":
        f = params["amplitude"] * z
    else:
        f = params["amplitude"] * w / (2 * np.pi) * np.sin(2 * np.pi * z / w)
    field = np.fft.irfft2(G * np.fft.rfft2(e.reshape(L, L)), s=(L, L)).reshape(-1)
    e += params["dt"] * (f + field + sigma)
    if noise is not None:
        e += noise
    sites = np.arange(e.size)
    while (up := e >= er).any():
        k[up] += 1
        el[up] = er[up]
        er[up] = el[up] + widths(np.uint64(key), sites[up], k[up])
    while (down := e < el).any():
        k[down] -= 1
        er[down] = el[down]
        el[down] = er[down] - widths(np.uint64(key), sites[down], k[down])
    return float(f.mean())
