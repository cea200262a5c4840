"""The strain-rate-controlled 2D elasto-plastic model with Arrhenius activation.

    dsigma_i/dt = mu gdot + sum_j G_ij n_j sigma_j / tau,    G_0 = -kappa,  g0 = -G_ii

on an L x L periodic lattice (mu = tau = 1), with the Eshelby kernel of :mod:`yielding.eshelby`.
Thresholds ``sigmaY_i = y_min + y_scale Exp(1)`` are drawn anew after each plastic event.
A site activates (n: 0 -> 1) at once when ``sigma_i >= sigmaY_i`` and otherwise with rate
``r_i = exp(-(sigmaY_i - sigma_i)^alpha / T)``, i.e. with probability ``1 - exp(-r_i dt)``
in a step (never evaluated at T = 0). Two kinds of event:

- finite: an active site relaxes, ``sigma += dt G * (n sigma)``, and deactivates with rate
  ``1/tau_off``: probability ``q = 1 - exp(-dt/tau_off)`` a step, i.e. it stays active a
  Geometric(q) number of steps (the exponential law sampled at the steps), drawn once when
  it activates; it then gets a new threshold;
- instantaneous (the paper's Figs. 3, 5, 9c): in the step it activates, a site applies the
  relaxation ``dsigma_i/dt = -g0 sigma_i / tau`` for one tau, plastic strain ``sigma_i``, so
  ``sigma += G * sigma_A`` over the set A of sites that yield: a lone event leaves its site
  ``(1 - g0) sigma_i`` and lowers the mean by ``kappa sigma_i / N``; the site is at once
  inactive with a new threshold. The option ``plastic_strain: sigma/g0`` releases the whole
  stress instead (the site to 0, the mean by ``kappa sigma_i / (g0 N)``): not the paper's
  model (its sigma_c is 0.577, the paper's 0.8095).

One step of the fixed-step integrator: load every site by ``mu gdot dt`` (a global offset,
``sigma_i = s_i + load``); decide the activations; record the mean stress averaged over the
step (the loading ramp, ``mean(s) + (k - 1/2) mu gdot dt`` in step k); release
(instantaneous) or relax and deactivate (finite), none if no site is active: with ``k``
sources, by one FFT pair, or for ``k`` up to a crossover (a few, a function of L) in real
space with the propagator ``G_ij = G[(i - j) mod L]`` at ``O(k N)``; both integrators take
the same choice, so they remain one chain. For instantaneous events dt is physical: one
generation of an avalanche takes a step, so it sets how fast avalanches run against the
loading. The whole loop of steps for a call of ``advance`` runs compiled (the FFTs
included, by FFTW plans called from Numba).

Thermal activations are sampled exactly at low cost: a site within ``x_cut = (CUT T)^(1/alpha)``
of its threshold draws its own uniform; the others, whose rates are below ``e^-CUT``, are
sampled by thinning: each is a candidate with probability ``p_cut`` (found by geometric
skips, so a step with none costs one draw), kept with probability ``p_i / p_cut``.

The event-driven integrator (instantaneous events) runs the same Markov chain but skips the
quiet steps between avalanches exactly: the next athermal activation is ``ceil(x_min / (mu
gdot dt))`` steps away, and the first thermal one is found by thinning: a site's hazard
``-ln(1 - p) = dt r`` is bounded, for the sites in a bin of distance to threshold, by the
bin's nearest edge, steps are candidates under the bins' total bound, and a candidate step
is resolved bin by bin, then site by site over the near sites, listed once a stretch (the
far sites, past ``x_cut``, as in a fixed step under ``p_cut``). A quiet step then costs the
bins, not the sites. At T > 0 a stretch looks ahead at most ``AHEAD`` mean quiet runs (or
twice the current one); where that is within ``LOOK x_cut`` of loading, every site that can
cross within it is a near site, so the near sites' least distance gives the athermal
crossing without a pass over all sites, and a stretch that reaches its cap ends quiet, the
next starting where it stopped (each step's law unchanged). Avalanches proceed step by
step as in the fixed-step integrator. Where quiet runs are short (at high T activations come
almost every step) finding a stretch costs more than stepping through it: the integrator
then takes fixed steps, choosing by a running mean of the quiet runs it has seen, which
depends on the chain's past only and so leaves its law unchanged.
"""

import math

import numpy as np

from ...errors import NonFiniteState
from ...eshelby import EshelbyFFT, eshelby_kernel
from ...noise import stream
from ..contract import STARTUP_SECONDS, SystemBase, check_lattice
from .activation import CUT
from .loop import RUN_MIN, Counters, _Arrays, _Model, _run
from .release import WHEEL
from .stretch import stretch_scratch

DRIVE = "gdot"
USES_FFT = True  # its jobs plan FFTs from the workflow's wisdom (rule fftw_wisdom)
OBSERVABLE = "sigma"
MIN_STRAIN = 5.0  # a run keeps, after its burn-in, at least this strain: each site yields several times
BURN_IN_STRAIN = 8.0  # the relaxation from the start (zero stress, fresh thresholds): dropped before MSER


class EPMSystem(SystemBase):
    """An L x L elasto-plastic lattice at fixed temperature ``T`` and strain rate ``gdot``.

    Stresses are ``s_i + steps * v`` with ``v = mu gdot dt``: the uniform loading is a global
    offset, computed the same way by both integrators, so that at T = 0 they are one chain.
    """

    STATE = ("s", "sy", "active", "off", "marks", *Counters._fields[:4], "_acc", "_fill", "_quiet", "_run", "_streak")
    SCRATCH = ("_idx", "_near_mask", "_near", "_bins", "_bits", "_wheel")

    def __init__(self, params: dict, T: float, gdot: float, rng: np.random.Generator, state=None):
        self.params = dict(params)
        self.T, self.gdot, self.rng = float(T), float(gdot), rng
        L = int(params["L"])
        self.L, self.N = L, L * L
        self.dt = float(params["dt"])
        self.alpha = float(params["alpha"])
        self.finite = params["events"] == "finite"
        integrator = params["integrator"]
        self.event_driven = integrator == "event" or (integrator == "auto" and not self.finite)
        if self.event_driven and self.finite:
            raise ValueError("epm: the event-driven integrator needs instantaneous events")
        G = eshelby_kernel(L, params["kernel"], q0=-float(params["kappa"]))
        self.fft = EshelbyFFT(G, L)
        self.g0 = -float(self.fft.real[0, 0])  # the self term
        self.strain = 1.0 / self.g0 if params["plastic_strain"] == "sigma/g0" else 1.0  # per unit stress released
        self._src = self.fft.source.reshape(-1)
        self._field = self.fft.field.reshape(-1)
        self.y_min, self.y_scale = float(params["y_min"]), float(params["y_scale"])
        self.thermal = self.T > 0.0
        self.x_cut = (CUT * self.T) ** (1.0 / self.alpha) if self.thermal else 0.0
        self.p_cut = -math.expm1(-self.dt * math.exp(-CUT)) if self.thermal else 0.0
        self.off_rate = self.dt / float(params["tau_off"])  # a finite event ends w.p. 1 - e^-off_rate a step
        self.v = self.gdot * self.dt  # loading per step (mu = 1)
        self.marks = np.zeros(self.N, dtype=np.bool_)
        self._idx = np.zeros(self.N, dtype=np.int64)
        words = -(-self.N // 64) if self.finite else 0  # finite events: a bit per site
        self._bits, self._wheel = np.zeros(words, dtype=np.uint64), np.zeros((words, WHEEL), dtype=np.uint64)
        self._near_mask, self._near, self._bins = stretch_scratch(self.N if self.event_driven else 0)
        if state is None:
            self.s = np.zeros(self.N)
            self.sy = self.y_min + self.y_scale * rng.standard_exponential(self.N)
            self.active = np.zeros(self.N, dtype=np.bool_)
            self.off = np.zeros(self.N, dtype=np.int64)
        else:
            self.set_state(state)
        self.sum_s = float(self.s.sum())
        self.steps = 0
        self.events = 0
        self.ffts = 0
        strain = 0.01  # a sample spans a strain of 0.01, and at least a unit of time
        self.sample_steps = max(1, round(max(1.0, strain / self.gdot if self.gdot > 0 else 1.0) / self.dt))
        self.min_time = MIN_STRAIN / self.gdot if self.gdot > 0 else 0.0
        # from zero stress the mean relaxes over a strain of 2 to 8 (python benchmarks/epm_relaxation.py)
        self.burn_in = BURN_IN_STRAIN / self.gdot if self.gdot > 0 else 0.0
        self._acc, self._fill = 0.0, 0
        self._quiet = False  # no site active after the last step: a quiet stretch may follow
        self._run, self._streak = float(RUN_MIN), 0  # quiet runs: their running mean, the current one
        self._model = _Model(
            self.T,
            self.alpha,
            self.dt,
            self.x_cut,
            self.p_cut,
            self.thermal,
            self.finite,
            self.event_driven,
            self.strain,
            self.y_min,
            self.y_scale,
            self.off_rate,
            self.v,
            real_space_sources(L),
            float(self.fft.real.sum()),
            self.sample_steps,
        )

    @property
    def load(self) -> float:
        return self.steps * self.v

    @property
    def mean_stress(self) -> float:
        return self.sum_s / self.N + self.steps * self.v

    def _arrays(self) -> _Arrays:
        fft = self.fft
        return _Arrays(
            self.s,
            self.sy,
            self.active,
            self.off,
            self.marks,
            self._idx,
            self._near_mask,
            self._near,
            self._bins,
            self._bits,
            self._wheel,
            self._src,
            self._field,
            fft.real,
            fft.plans,
            fft.spectrum_reals,
            fft.kernel_reals,
        )

    def _compiled(self, n_samples: int, out: np.ndarray, max_steps: int) -> tuple[int, int]:
        arrays = self._arrays()
        counters = Counters(
            self.steps, self.sum_s, self.events, self.ffts, self._acc, self._fill, self._quiet, self._run, self._streak
        )
        counters, done, n_new = _run(self._model, arrays, self.rng, counters, n_samples, out, max_steps)
        (
            self.steps,
            self.sum_s,
            self.events,
            self.ffts,
            self._acc,
            self._fill,
            self._quiet,
            self._run,
            self._streak,
        ) = counters
        return done, n_new

    def step(self) -> int:
        """One full fixed step; returns how many sites activated in it. Records the mean
        stress averaged over the step into the current sample (``advance`` completes it)."""
        return self._compiled(0, np.empty(0), 1)[1]

    def advance(self, n_samples: int) -> np.ndarray:
        """``n_samples`` means of the mean stress, each over ``sample_steps`` steps (a sample
        overfilled by single ``step`` calls is the mean over all its steps)."""
        out = np.empty(n_samples)
        self._compiled(n_samples, out, -1)
        if not math.isfinite(self.sum_s):  # any non-finite stress makes the running sum non-finite
            self._non_finite()
        return out

    def _non_finite(self):
        """Raise :class:`NonFiniteState`, naming the step, the first non-finite site and the point."""
        bad = np.flatnonzero(~(np.isfinite(self.s) & np.isfinite(self.sy)))
        site = int(bad[0]) if bad.size else -1
        value = f"s={self.s[site]}, sy={self.sy[site]}" if bad.size else f"sum={self.sum_s}"
        raise NonFiniteState(
            f"epm: non-finite stress by step {self.steps} (t = {self.time:g}, site {site}: {value}) "
            f"at T={self.T:g}, gdot={self.gdot:g}, params={self.params}"
        )

    def get_state(self) -> dict:
        """The physical state: stresses (loading included), thresholds, active sites."""
        return {
            "L": self.L,
            "sigma": self.s + self.load,
            "sy": self.sy.copy(),
            "active": self.active.copy(),
            "steps_left": np.where(self.active, self.off - self.steps, 0),
        }

    def set_state(self, state: dict) -> None:
        check_lattice(self.L, state)
        self.s = np.array(state["sigma"], dtype=float)
        self.sy = np.array(state["sy"], dtype=float)
        self.active = np.array(state["active"], dtype=np.bool_)
        self.off = np.array(state["steps_left"], dtype=np.int64)
        self.steps = 0
        self.sum_s = float(self.s.sum())  # the running sum must describe the new stresses


def real_space_sources(L: int) -> int:
    """The most sources a step updates in real space (``O(k N)``) rather than by an FFT pair:
    about where k sources in real space cost as much as the pair (``python
    benchmarks/bench_epm.py --crossover``). A function of L only, so that a run does not depend
    on the machine."""
    return max(1, 3 * int(math.log2(L)) - 12)


def make_system(params: dict, T: float, drive: float, seed: int, state=None) -> EPMSystem:
    return EPMSystem(params, T, drive, stream(seed, T, drive), state)


def check_params(params: dict) -> list[tuple[str, object, str]]:
    """Physical constraints the schema cannot state: ``(key, value, why)`` for each one broken."""
    if params["integrator"] == "event" and params["events"] == "finite":
        return [("integrator", "event", "the event-driven integrator needs events: instantaneous")]
    if params["events"] == "finite" and not params["dt"] < 0.5 * params["tau_off"]:
        return [("dt", params["dt"], f"must be < tau_off/2 = {0.5 * params['tau_off']:.6g} to resolve event durations")]
    return []


# Nanoseconds per site per step of the fixed-step integrator, rounded up from benchmarks/bench_epm.py.
NS_PER_SITE_STEP = 20.0


def estimated_seconds(params: dict, accuracy: dict) -> float:
    """An upper bound on one point's wall time: ``t_max / dt`` fixed steps of ``L^2`` sites."""
    return STARTUP_SECONDS + accuracy["t_max"] / params["dt"] * params["L"] ** 2 * NS_PER_SITE_STEP * 1e-9
