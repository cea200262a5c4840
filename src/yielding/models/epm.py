"""The strain-rate-controlled 2D elasto-plastic model with Arrhenius activation (SPEC 1b).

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
- instantaneous: in the step it activates, a site releases its whole stress, plastic strain
  ``sigma_i / g0``, so ``sigma += G * (sigma_A / g0)`` over the set A of sites that yield:
  a lone event sets its own stress to 0 and lowers the mean by ``kappa sigma_i / (g0 N)``.

One step of the fixed-step integrator: load every site by ``mu gdot dt`` (a global offset,
``sigma_i = s_i + load``); decide the activations; record the mean stress averaged over the
step (the loading ramp, ``mean(s) + (k - 1/2) mu gdot dt`` in step k); release
(instantaneous) or relax and deactivate (finite) through one FFT pair, none if no site is
active. For instantaneous events dt is physical: one generation of an avalanche takes a
step, so it sets how fast avalanches run against the loading.

Thermal activations are sampled exactly at low cost: a site within ``x_cut = (CUT T)^(1/alpha)``
of its threshold draws its own uniform; the others, whose rates are below ``e^-CUT``, are
sampled by thinning: each is a candidate with probability ``p_cut`` (found by geometric
skips, so a step with none costs one draw), kept with probability ``p_i / p_cut``.

The event-driven integrator (instantaneous events) runs the same Markov chain but skips the
quiet steps between avalanches exactly: the next athermal activation is ``ceil(x_min / (mu
gdot dt))`` steps away, and the first thermal one is found by thinning each site's
Bernoulli sequence under its largest probability in the stretch, processing candidates in
step order. Avalanches proceed step by step as in the fixed-step integrator.
"""

import math

import numpy as np
from numba import njit

from ..errors import NonFiniteState
from ..eshelby import EshelbyFFT, eshelby_kernel, self_term
from ..noise import point_rng

EVENTS = ("instantaneous", "finite")
INTEGRATORS = ("auto", "fixed", "event")
DRIVE = "gdot"
OBSERVABLE = "sigma"
CUT = 20.0  # sites with (sigmaY - sigma)^alpha / T > CUT have rates below e^-CUT: thinned
QUIET, THERMAL, ATHERMAL = 0, 1, 2  # what ends a quiet stretch


@njit(cache=True, inline="always")
def _p_activate(x, T, alpha, dt):
    """1 - exp(-dt exp(-x^alpha / T)): the activation probability in a step at distance x > 0."""
    return -math.expm1(-dt * math.exp(-(x**alpha) / T))


@njit(cache=True)
def _activate(s, sy, active, load, rng, T, alpha, dt, x_cut, p_cut, thermal, marks):
    """Mark the inactive sites that activate in this step (``load`` includes its loading);
    returns how many. At T = 0 (``thermal`` False) nothing is drawn and no exp evaluated."""
    n = s.size
    count = 0
    for i in range(n):
        marks[i] = False
        if active[i]:
            continue
        x = sy[i] - (s[i] + load)
        if x <= 0.0:
            marks[i] = True
            count += 1
        elif thermal and x < x_cut and rng.random() < _p_activate(x, T, alpha, dt):
            marks[i] = True
            count += 1
    if thermal and p_cut > 0.0:
        j = rng.geometric(p_cut) - 1  # far sites: Bernoulli(p_cut) candidates, by geometric skips
        while j < n:
            x = sy[j] - (s[j] + load)
            if not active[j] and not marks[j] and x >= x_cut:
                if rng.random() * p_cut < _p_activate(x, T, alpha, dt):
                    marks[j] = True
                    count += 1
            j += rng.geometric(p_cut)
    return count


@njit(cache=True)
def _release_source(s, load, marks, g0, src):
    """Plastic strain of the yielding sites, ``sigma_i / g0`` (instantaneous events)."""
    for i in range(s.size):
        src[i] = (s[i] + load) / g0 if marks[i] else 0.0


@njit(cache=True)
def _relax_source(s, load, active, marks, src, off, step, rng, q):
    """Activate the marked sites, each for a Geometric(q) number of steps (its last step in
    ``off``); plastic rate ``n_i sigma_i / tau`` (finite events, tau = 1). Returns how many
    sites are active."""
    count = 0
    for i in range(s.size):
        if marks[i]:
            active[i] = True
            off[i] = step + rng.geometric(q) - 1
        if active[i]:
            src[i] = s[i] + load
            count += 1
        else:
            src[i] = 0.0
    return count


@njit(cache=True)
def _update(s, field, scale, marks, active, off, step, sy, rng, finite, y_min, y_scale):
    """``s += scale * field``, then new thresholds: for the sites that just released
    (instantaneous) or whose event ends with this step (finite). Returns sum(s)."""
    total = 0.0
    for i in range(s.size):
        s[i] += scale * field[i]
        total += s[i]
        if finite:
            if active[i] and off[i] <= step:
                active[i] = False
                sy[i] = y_min + y_scale * rng.standard_exponential()
        elif marks[i]:
            sy[i] = y_min + y_scale * rng.standard_exponential()
    return total


@njit(cache=True)
def _grown(a):
    return np.concatenate((a, np.empty_like(a)))


@njit(cache=True)
def _heap_push(steps, sites, bounds, size, step, site, bound):
    i = size
    steps[i], sites[i], bounds[i] = step, site, bound
    while i > 0:
        parent = (i - 1) // 2
        if steps[parent] <= steps[i]:
            break
        steps[i], steps[parent] = steps[parent], steps[i]
        sites[i], sites[parent] = sites[parent], sites[i]
        bounds[i], bounds[parent] = bounds[parent], bounds[i]
        i = parent
    return size + 1


@njit(cache=True)
def _heap_pop(steps, sites, bounds, size):
    step, site, bound = steps[0], sites[0], bounds[0]
    size -= 1
    steps[0], sites[0], bounds[0] = steps[size], sites[size], bounds[size]
    i = 0
    while True:
        left, smallest = 2 * i + 1, i
        if left < size and steps[left] < steps[smallest]:
            smallest = left
        if left + 1 < size and steps[left + 1] < steps[smallest]:
            smallest = left + 1
        if smallest == i:
            break
        steps[i], steps[smallest] = steps[smallest], steps[i]
        sites[i], sites[smallest] = sites[smallest], sites[i]
        bounds[i], bounds[smallest] = bounds[smallest], bounds[i]
        i = smallest
    return step, site, bound, size


@njit(cache=True)
def _any_crossing(s, sy, load):
    for i in range(s.size):
        if sy[i] - (s[i] + load) <= 0.0:
            return True
    return False


@njit(cache=True)
def _quiet_stretch(s, sy, steps0, v, rng, T, alpha, dt, x_cut, p_cut, thermal, k_max, marks):
    """The steps until the next activation, from step ``steps0`` with every site below threshold.

    Returns ``(k, kind)``: the first ``k - 1`` steps are quiet (no site activates) and
    step ``k`` is ``THERMAL`` (its activations already in ``marks``), ``ATHERMAL`` (a site
    reaches its threshold: the caller runs that step in full), or ``QUIET`` with ``k = k_max``
    (nothing happens within the cap). Same law as stepping one step at a time; at T = 0 the
    same steps, found with the fixed-step integrator's own arithmetic (``load = steps v``).
    """
    n = s.size
    for i in range(n):
        marks[i] = False
    load = steps0 * v
    x_min = np.inf
    for i in range(n):
        x_min = min(x_min, sy[i] - (s[i] + load))
    k_a = -1
    if v > 0.0 and x_min / v < k_max:
        k_a = max(1, math.ceil(x_min / v))
        while k_a > 1 and _any_crossing(s, sy, (steps0 + k_a - 1) * v):
            k_a -= 1  # rounding: the crossing comes a step earlier
        while not _any_crossing(s, sy, (steps0 + k_a) * v):
            k_a += 1  # or later
        horizon = min(k_a - 1, k_max)
        if k_a > k_max:
            k_a = -1
    else:
        horizon = k_max
    if thermal and horizon >= 1:
        shift = horizon * v  # x_i(k) >= x_i - shift for k <= horizon: each site's largest rate
        shift *= 1.0 + 1e-12  # and a hair more, for rounding
        steps = np.empty(16, dtype=np.int64)  # a binary heap of candidates (step, site, bound)
        sites = np.empty(16, dtype=np.int64)
        bounds = np.empty(16)
        size = 0
        for i in range(n):
            x = sy[i] - (s[i] + load) - shift
            if x < x_cut:
                # max: the hair above can put the nearest site's x a rounding below 0, where
                # x**alpha is NaN for non-integer alpha; its largest probability is at x = 0
                bound = _p_activate(max(x, 0.0), T, alpha, dt)
                if bound > 0.0:
                    c = rng.geometric(bound)
                    if c <= horizon:
                        if size == len(steps):
                            steps, sites, bounds = _grown(steps), _grown(sites), _grown(bounds)
                        size = _heap_push(steps, sites, bounds, size, c, i, bound)
        # The far sites' Bernoulli(p_cut) candidates form one stream: the next step holding any
        # is geometric with P = 1 - (1 - p_cut)^n; it is pushed as site -1.
        far_p = -math.expm1(n * math.log1p(-p_cut)) if p_cut > 0.0 else 0.0
        if far_p > 0.0:
            c = rng.geometric(far_p)
            if c <= horizon:
                size = _heap_push(steps, sites, bounds, size, c, -1, far_p)
        first = -1
        while size > 0:
            c, i, bound, size = _heap_pop(steps, sites, bounds, size)
            if first >= 0 and c > first:
                break
            if i < 0:  # the far stream's step c: its first candidate site from a truncated geometric law
                j = min(n - 1, int(math.log1p(-rng.random() * bound) / math.log1p(-p_cut)))
                while j < n:
                    x = sy[j] - (s[j] + load)
                    xc = sy[j] - (s[j] + (steps0 + c) * v)
                    if x - shift >= x_cut and rng.random() * p_cut < _p_activate(xc, T, alpha, dt):
                        marks[j] = True
                        first = c
                    j += rng.geometric(p_cut)
                nxt = c + rng.geometric(bound)
                if nxt <= horizon:
                    if size == len(steps):
                        steps, sites, bounds = _grown(steps), _grown(sites), _grown(bounds)
                    size = _heap_push(steps, sites, bounds, size, nxt, -1, bound)
                continue
            x = sy[i] - (s[i] + (steps0 + c) * v)
            if rng.random() * bound < _p_activate(x, T, alpha, dt):
                marks[i] = True
                first = c
            else:  # its next candidate step
                nxt = c + rng.geometric(bound)
                if nxt <= horizon:
                    if size == len(steps):
                        steps, sites, bounds = _grown(steps), _grown(sites), _grown(bounds)
                    size = _heap_push(steps, sites, bounds, size, nxt, i, bound)
        if first >= 0:
            return first, THERMAL
    if k_a > 0:
        return k_a, ATHERMAL
    return k_max, QUIET


@njit(cache=True)
def _record_quiet(sum_s, n, steps0, k, v, acc, fill, sample_steps, out):
    """Record the mean stress of ``k`` quiet steps after ``steps0`` (its time average over each
    step, ``sum_s / n + (step - 1/2) v``), as the fixed-step integrator does (same sums, same
    order); completed samples go to ``out``.
    Returns ``(acc, fill, samples written)``."""
    written = 0
    for j in range(1, k + 1):
        acc += sum_s / n + (steps0 + j - 0.5) * v
        fill += 1
        if fill == sample_steps:
            out[written] = acc / sample_steps
            written += 1
            acc, fill = 0.0, 0
    return acc, fill, written


class EPMSystem:
    """An L x L elasto-plastic lattice at fixed temperature ``T`` and strain rate ``gdot``.

    Stresses are ``s_i + steps * v`` with ``v = mu gdot dt``: the uniform loading is a global
    offset, computed the same way by both integrators, so that at T = 0 they are one chain.
    """

    drive = DRIVE
    observable = OBSERVABLE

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
        self.g0 = -self_term(G, L)
        self.fft = EshelbyFFT(G, L)
        self._src = self.fft.source.reshape(-1)
        self._field = self.fft.field.reshape(-1)
        self.y_min, self.y_scale = float(params["y_min"]), float(params["y_scale"])
        self.thermal = self.T > 0.0
        self.x_cut = (CUT * self.T) ** (1.0 / self.alpha) if self.thermal else 0.0
        self.p_cut = -math.expm1(-self.dt * math.exp(-CUT)) if self.thermal else 0.0
        self.q_off = -math.expm1(-self.dt / float(params["tau_off"]))
        self.v = self.gdot * self.dt  # loading per step (mu = 1)
        self.marks = np.zeros(self.N, dtype=np.bool_)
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
        self._acc, self._fill = 0.0, 0
        self._quiet = False  # no site activated in the last step: a quiet stretch may follow

    @property
    def time(self) -> float:
        return self.steps * self.dt

    @property
    def load(self) -> float:
        return self.steps * self.v

    @property
    def mean_stress(self) -> float:
        return self.sum_s / self.N + self.steps * self.v

    def step(self) -> int:
        """One full fixed step; returns how many sites activated in it. Records the mean
        stress averaged over the step: its loading ramp before the plastic update at its end."""
        self.steps += 1
        n = _activate(self.s, self.sy, self.active, self.load, self.rng, self.T, self.alpha, self.dt,
                      self.x_cut, self.p_cut, self.thermal, self.marks)  # fmt: skip
        self._record()
        self._plastic(n)
        return n

    def _record(self) -> None:
        self._acc += self.sum_s / self.N + (self.steps - 0.5) * self.v
        self._fill += 1

    def _plastic(self, n_new: int) -> None:
        """The plastic part of the current step, whose activations are in ``marks``."""
        self.events += n_new
        load = self.load
        if self.finite:
            if not _relax_source(self.s, load, self.active, self.marks, self._src, self.off, self.steps, self.rng,
                                 self.q_off):  # fmt: skip
                return
            scale = self.dt
        elif n_new:
            _release_source(self.s, load, self.marks, self.g0, self._src)
            scale = 1.0
        else:
            return
        self.fft.apply()
        self.ffts += 1
        self.sum_s = _update(self.s, self._field, scale, self.marks, self.active, self.off, self.steps, self.sy,
                             self.rng, self.finite, self.y_min, self.y_scale)  # fmt: skip

    def advance(self, n_samples: int) -> np.ndarray:
        """``n_samples`` means of the mean stress, each over ``sample_steps`` steps."""
        out = np.empty(n_samples)
        done = 0
        while done < n_samples:
            if self.event_driven and self._quiet:
                cap = self.sample_steps * (n_samples - done) - self._fill
                k, kind = _quiet_stretch(self.s, self.sy, self.steps, self.v, self.rng, self.T, self.alpha,
                                         self.dt, self.x_cut, self.p_cut, self.thermal, cap, self.marks)  # fmt: skip
                quiet = k if kind == QUIET else k - 1
                self._acc, self._fill, written = _record_quiet(
                    self.sum_s, self.N, self.steps, quiet, self.v, self._acc, self._fill, self.sample_steps, out[done:]
                )
                done += written
                self.steps += quiet
                if kind == QUIET:
                    continue
                if kind == THERMAL:
                    self.steps += 1
                    self._record()
                    n = int(self.marks.sum())
                    self._plastic(n)
                else:
                    n = self.step()
            else:
                n = self.step()
            self._quiet = n == 0 and not (self.finite and self.active.any())
            if self._fill == self.sample_steps:
                out[done] = self._acc / self.sample_steps
                done += 1
                self._acc, self._fill = 0.0, 0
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
        return {"L": self.L, "sigma": self.s + self.load, "sy": self.sy.copy(), "active": self.active.copy(),
                "steps_left": np.where(self.active, self.off - self.steps, 0)}  # fmt: skip

    def set_state(self, state: dict) -> None:
        if int(state["L"]) != self.L:
            raise ValueError(f"state is for L = {int(state['L'])}, the system has L = {self.L}")
        self.s = np.array(state["sigma"], dtype=float)
        self.sy = np.array(state["sy"], dtype=float)
        self.active = np.array(state["active"], dtype=np.bool_)
        self.off = np.array(state["steps_left"], dtype=np.int64)
        self.steps = 0
        self.sum_s = float(self.s.sum())  # the running sum must describe the new stresses


def make_system(params: dict, T: float, drive: float, seed: int, state=None) -> EPMSystem:
    from ..config import fmt

    return EPMSystem(params, T, drive, point_rng(seed, fmt(T), fmt(drive)), state)


def check_params(params: dict) -> list[tuple[str, object, str]]:
    """Physical constraints the schema cannot state: ``(key, value, why)`` for each one broken."""
    if params["integrator"] == "event" and params["events"] == "finite":
        return [("integrator", "event", "the event-driven integrator needs events: instantaneous")]
    if params["events"] == "finite" and not params["dt"] < 0.5 * params["tau_off"]:
        return [("dt", params["dt"], f"must be < tau_off/2 = {0.5 * params['tau_off']:.6g} to resolve event durations")]
    return []


# Seconds per site per step of the fixed-step integrator, measured by benchmarks/bench_epm.py.
NS_PER_SITE_STEP = 20.0
STARTUP_SECONDS = 30.0


def estimated_seconds(params: dict, accuracy: dict) -> float:
    """An upper bound on one point's wall time: ``t_max / dt`` fixed steps of ``L^2`` sites."""
    return STARTUP_SECONDS + accuracy["t_max"] / params["dt"] * params["L"] ** 2 * NS_PER_SITE_STEP * 1e-9
