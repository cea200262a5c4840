"""Hard cases stay numerically stable.

Each test says in its docstring what "stable" means for it. The cases: temperatures from
1e-8 to 10, stresses far above and below sigma_c, strain rates down to activated flow,
the heaviest kicks the PT noise can give, long runs (checked by shifting a run by a large
offset), a non-finite value in the state, and float64 throughout. That T = 0 takes the
athermal path and draws no thermal numbers is tested in the models' own test files.
"""

import math
import re
from pathlib import Path

import numpy as np
import pytest

from conftest import model_defaults
from yielding import errors
from yielding.config import accuracy
from yielding.disorder import widths
from yielding.models import epm, pt
from yielding.models import hamiltonian as hm
from yielding.models.epm import activation, stretch
from yielding.noise import fill_eta_h, fill_stable
from yielding.steady import run_to_steady_state

pytestmark = pytest.mark.filterwarnings("error")  # an overflow/underflow/invalid warning fails the test

TEMPERATURES = (1e-8, 1e-6, 1e-4, 1e-2, 0.1, 1.0, 10.0)
SRC = Path(__file__).resolve().parents[1] / "src" / "yielding"


def strict():
    """NumPy raises on overflow, underflow, division by zero and invalid operations."""
    return np.errstate(all="raise")


def pt_params(**kw):
    return {**model_defaults("pt"), **kw}


def hm_params(**kw):
    return {**model_defaults("hamiltonian"), "L": 8, **kw}


def epm_params(**kw):
    return {**model_defaults("epm"), "L": 8, **kw}


# --- temperatures from 1e-8 to 10 ----------------------------------------------------------


@pytest.mark.parametrize("alpha", [1.5, 2.0])
@pytest.mark.parametrize("dt", [0.05, 1.0])
def test_arrhenius_probability_is_finite_bounded_and_monotone(alpha, dt):
    """Stable: for T in [1e-8, 10] and distances x from 0 to 1e6, ``_p_activate`` is finite and
    in [0, 1 - e^-dt] (the rate is at most 1), exactly that bound at x = 0, non-decreasing in T
    and non-increasing in x; a rate that underflows gives exactly 0, not NaN. The integrator's
    own thresholds (x_cut, p_cut) are finite, positive and computed without a NumPy warning."""
    xs = [0.0, 1e-300, 1e-12, 1e-6, 1e-3, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 1e3, 1e6]
    p = np.array([[activation._p_activate(x, T, alpha, dt) for x in xs] for T in TEMPERATURES])
    top = -math.expm1(-dt)
    assert np.all(np.isfinite(p))
    assert np.all((p >= 0.0) & (p <= top))
    assert np.all(p[:, 0] == top)
    assert np.all(np.diff(p, axis=0) >= 0.0), "not monotone in T"
    assert np.all(np.diff(p, axis=1) <= 0.0), "not monotone in x"
    assert p[0, -1] == 0.0 and p[-1, 1] == top  # underflow to 0 at T = 1e-8; x -> 0 at T = 10
    cuts = []
    with strict():
        for T in TEMPERATURES:
            system = epm.EPMSystem(epm_params(alpha=alpha, dt=dt), T, 1e-3, np.random.default_rng(0))
            assert math.isfinite(system.x_cut) and system.x_cut > 0.0
            assert 0.0 < system.p_cut < 1e-8
            cuts.append(system.x_cut)
    assert np.all(np.diff(cuts) > 0)


@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_event_sampler_bounds_the_site_nearest_its_threshold(alpha):
    """Stable: the event-driven sampler's per-site bound is a valid probability for every site.

    A lone site at sigmaY - sigma = 2 v plus one ulp reaches its threshold athermally in
    step 3; in steps 1 and 2 it may activate thermally with p_k = 1 - exp(-dt r(sigmaY -
    sigma - k v)). Its bound is taken at the stretch's nearest approach less a hair for
    rounding, which lies a rounding below 0: x^alpha was NaN there for non-integer alpha,
    the site was never a candidate, and every stretch ended athermally (fixed in
    ``_quiet_stretch``). The fraction of thermal endings must be the exact one."""
    T, dt, v, n = 10.0, 0.1, 0.1, 3000
    x_cut = (activation.CUT * T) ** (1.0 / alpha)
    s, sy = np.zeros(1), np.array([np.nextafter(2 * v, 1.0)])
    marks = np.zeros(1, dtype=np.bool_)
    rng = np.random.default_rng(4)
    scratch = stretch.stretch_scratch(1)
    kinds = [
        stretch._quiet_stretch(s, sy, 0, v, rng, T, alpha, dt, x_cut, 0.0, True, 100, marks, *scratch)[:2]
        for _ in range(n)
    ]
    assert {k for k, kind in kinds if kind == stretch.ATHERMAL} == {3}
    p1, p2 = (-math.expm1(-dt * math.exp(-((sy[0] - k * v) ** alpha) / T)) for k in (1, 2))
    expected = 1.0 - (1.0 - p1) * (1.0 - p2)
    thermal = sum(kind == stretch.THERMAL for _, kind in kinds) / n
    assert abs(thermal - expected) < 5 * math.sqrt(expected * (1 - expected) / n)


@pytest.mark.parametrize("v", [0.0, 1e-3])
def test_event_sampler_ends_at_once_at_a_site_above_threshold(v):
    """Stable: a stretch that starts with a site past its threshold (an update can leave one)
    ends athermally in its first step, as the fixed step's activation pass would have it, with
    loading and without (gdot = 0, where no loading brings a crossing), and draws nothing."""
    s, sy, marks = np.zeros(3), np.array([0.5, -0.01, 0.2]), np.zeros(3, dtype=np.bool_)
    rng = np.random.default_rng(0)
    before = rng.bit_generator.state
    for cap in (10, 10**6):  # within the look-ahead and beyond it
        k, kind, _ = stretch._quiet_stretch(
            s, sy, 0, v, rng, 0.01, 2.0, 0.1, 0.45, 1e-9, True, cap, marks, *stretch.stretch_scratch(3)
        )
        assert (k, kind) == (1, stretch.ATHERMAL) and not marks.any()
    assert rng.bit_generator.state == before


def test_event_sampler_at_the_lowest_temperature_waits_without_drawing():
    """Stable: at T = 1e-8 a lone site 0.3 below its threshold, at rest, has a rate that
    underflows to exactly 0: the sampler reports a quiet stretch of its full cap (10^12
    steps), draws nothing and returns at once, with no NaN and no endless loop."""
    s, sy, marks = np.zeros(1), np.array([0.3]), np.zeros(1, dtype=np.bool_)
    rng = np.random.default_rng(0)
    before = rng.bit_generator.state
    k, kind, _ = stretch._quiet_stretch(
        s, sy, 0, 0.0, rng, 1e-8, 2.0, 0.05, 1.0, 0.0, True, 10**12, marks, *stretch.stretch_scratch(1)
    )
    assert (k, kind) == (10**12, stretch.QUIET) and not marks.any()
    assert rng.bit_generator.state == before


@pytest.mark.parametrize("integrator", ["fixed", "event"])
def test_epm_runs_at_every_temperature(integrator):
    """Stable: at each T in [1e-8, 10] both integrators give finite mean-stress samples of
    order 1 (|sigma| < 2), finite stresses, and the running sum equal to the recomputed one."""
    for T in TEMPERATURES:
        system = epm.make_system(epm_params(integrator=integrator), T, 1e-2, seed=1)
        with strict():
            out = system.advance(10)
        assert np.all(np.isfinite(out)) and np.all(np.abs(out) < 2.0), (T, out)
        assert np.all(np.isfinite(system.s))
        assert system.sum_s == pytest.approx(math.fsum(system.s), abs=1e-9 * system.N)


def test_langevin_amplitudes_are_finite_and_grow_as_sqrt_T():
    """Stable: PT's and the Hamiltonian model's thermal amplitude is sqrt(2 T dt) (finite,
    positive, increasing in T) for T in [1e-8, 10] (the lattice's drawn noise has that
    standard deviation within 3 %), and a short run at each T leaves a finite state: PT's
    fraction in [0, 1), every lattice site inside its interval of width in [1, 2)."""
    amps = []
    for T in TEMPERATURES:
        with strict():
            system = pt.PTSystem(pt_params(), T, 0.1, np.random.default_rng(1))
            out = system.run(4, 500)
        assert system._p.therm_amp == math.sqrt(2.0 * T * system.dt)
        amps.append(system._p.therm_amp)
        assert all(np.all(np.isfinite(v)) for v in out.values())
        assert np.all((out["u"] >= 0.0) & (out["u"] < 1.0))
        lattice = hm.make_system(hm_params(), T, 0.8, seed=1)
        with strict():
            row = lattice._noise_row().copy()
            lattice._row -= 1
            gdot = lattice.advance(5)
        noise = lattice._noise.reshape(-1)
        assert np.std(noise) == pytest.approx(math.sqrt(2.0 * T * lattice.dt), rel=0.03)
        assert np.all(np.isfinite(row)) and np.all(np.isfinite(gdot))
        assert np.all((lattice.el <= lattice.e) & (lattice.e < lattice.er))
        assert np.all((lattice.er - lattice.el >= 1.0) & (lattice.er - lattice.el <= 2.0))
    assert np.all(np.diff(amps) > 0)


# --- stresses far above and far below sigma_c, strain rates down to activated flow ------------


def test_hamiltonian_step_across_thousands_of_intervals():
    """Stable: at sigma dt = +-1e4 every site crosses thousands of intervals in one step and
    lands in the right one: its edges are its starting edge plus (minus) the hashed widths
    in between (to 1e-12 relative), its width is the hashed one, and el <= e < er; on the way
    back down it meets the same intervals again."""
    p = hm_params(dt=0.1)
    system = hm.make_system(p, 0.0, 1e5, seed=5)
    start = system.get_state()
    key = np.uint64(system.key)
    for sigma in (1e5, -1e5):
        system.run(1, sigma=sigma)
        for site in range(system.N):
            k = int(system.k[site])
            ks = np.arange(0, k) if k > 0 else np.arange(k, 0)
            between = widths(key, np.full(len(ks), site), ks).sum()
            edge = start["el"][site] + (between if k > 0 else -between)
            assert system.base + system.el[site] == pytest.approx(edge, rel=1e-12, abs=1e-9)
            assert system.er[site] - system.el[site] == pytest.approx(
                widths(key, np.array([site]), np.array([k]))[0], abs=1e-9
            )
        assert (system.k.min() >= 5000) if sigma > 0 else (system.k.max() <= 5)
        assert np.all((system.el <= system.e) & (system.e < system.er))


@pytest.mark.parametrize("events", ["instantaneous", "finite"])
def test_epm_every_site_above_threshold_at_once(events):
    """Stable: a lattice with every site above its threshold at once resolves its avalanche
    in a few steps, after which no site is above threshold; in every step the running sum of
    the stresses equals the recomputed (compensated) sum, and the mean stress drops by
    exactly the q = 0 part of the release, -kappa sum_A sigma_i / N (instantaneous, plastic
    strain sigma_i) or -kappa dt sum_active sigma_i / N (finite), to 1e-12."""
    p = epm_params(L=16, events=events, integrator="fixed")
    system = epm.make_system(p, 0.0, 0.0, seed=3)
    system.s[:] = system.sy + np.random.default_rng(1).uniform(0.01, 1.0, system.N)
    system.sum_s = math.fsum(system.s)
    for _ in range(2000):
        before, sigma = system.mean_stress, system.s + system.load
        active = system.active.copy()
        yielding = (system.sy - (system.s + system.load) <= 0.0) & ~system.active  # gdot = 0: this step's activations
        n = system.step()
        assert n == yielding.sum()
        assert system.sum_s == pytest.approx(math.fsum(system.s), rel=0, abs=1e-12 * np.abs(system.s).sum())
        if events == "instantaneous":  # the sites that yielded in this step release their stress
            drop = -p["kappa"] * sigma[yielding].sum() / system.N
        else:  # the sites active in this step (before it, or new) relax for dt
            drop = -p["kappa"] * p["dt"] * sigma[active | yielding].sum() / system.N
        assert system.mean_stress - before == pytest.approx(drop, rel=1e-12, abs=1e-13)
        if n == 0 and not active.any():  # nothing happened in this step: the avalanche is over
            break
    else:
        pytest.fail("the avalanche did not end within 2000 steps")
    assert system.events >= system.N
    assert np.all(system.s + system.load < system.sy)
    # step() records into the current sample; advance() from a fresh system, not this one
    # (more than sample_steps manual steps leave it a sample it can never complete)
    resolved = epm.make_system(p, 0.0, 0.0, seed=3, state=system.get_state())
    with strict():
        out = resolved.advance(3)
    assert np.all(np.isfinite(out)) and resolved.events == 0


def test_epm_activated_flow_at_a_tiny_strain_rate():
    """Stable: at gdot = 1e-8 and T = 0.05 (flow by thermal activation only: the mean stress
    is far below its value at gdot = 1e-4) the event-driven run gives a finite mean stress
    with a finite, positive error bar."""
    res = {}
    for gdot in (1e-8, 1e-4):
        system = epm.make_system(epm_params(), 0.05, gdot, seed=1)
        sample_time = system.sample_steps * system.dt
        with strict():
            res[gdot] = run_to_steady_state(system, accuracy(rel_err=0.01, t_max=50 * sample_time, min_eff=10))
    low = res[1e-8]
    assert math.isfinite(low.mean) and math.isfinite(low.stderr) and low.stderr > 0.0
    assert 0.0 < low.mean < res[1e-4].mean - 5 * math.hypot(low.stderr, res[1e-4].stderr)


# --- the heaviest PT kicks ----------------------------------------------------------------


class ScriptedUniforms:
    """Stands in for the generator in the jump samplers: real uniform and exponential
    streams, with chosen values at chosen draws (an index into each whole stream)."""

    def __init__(self, seed: int, fixed: dict[int, float], fixed_exponential: dict[int, float] | None = None):
        self.rng, self.count = np.random.default_rng(seed), {"random": 0, "standard_exponential": 0}
        self.fixed = {"random": fixed, "standard_exponential": fixed_exponential or {}}

    def _draw(self, name, out):
        getattr(self.rng, name)(out=out)
        first = self.count[name]
        for k, value in self.fixed[name].items():
            if first <= k < first + out.size:
                out[k - first] = value
        self.count[name] += out.size

    def random(self, out):
        self._draw("random", out)

    def standard_exponential(self, out):
        self._draw("standard_exponential", out)


TINY = 2.0**-53  # the spacing of NumPy's uniforms
EXTREMES = (0.0, TINY, 0.5 - TINY, 0.5, 0.5 + TINY, 1.0 - TINY)  # R = 1, 1, 2^-52, 0, 2^-52, 1


@pytest.mark.parametrize("eps", [1e-12, 1e-9, 1e-3, 0.1])
def test_eta_h_at_the_extreme_uniforms(eps):
    """Stable: the uniforms at the ends of their range (R = |2v - 1| = 0 or 1) give finite
    eta_H with |eta_H| <= 1/eps - 1, without a NumPy warning; R = 0 gives exactly the cut-off."""
    H = 2 / 3
    out, work = np.empty(len(EXTREMES)), np.empty(len(EXTREMES))
    with strict():
        fill_eta_h(ScriptedUniforms(0, dict(enumerate(EXTREMES))), out, H, eps, work)
    assert np.all(np.isfinite(out))
    assert np.all(np.abs(out) <= (1.0 / eps - 1.0) * (1 + 1e-15))
    assert out[3] == 1.0 / eps - 1.0
    assert out[2] < 0 < out[4] and abs(out[2]) == abs(out[4])


@pytest.mark.parametrize("H", [0.51, 2 / 3, 0.99])
def test_stable_jumps_at_the_extreme_draws(H):
    """Stable: V at the ends of [-pi/2, pi/2) and W = 0 or huge give finite jumps without a
    NumPy warning; W = 0 gives exactly 0, V = -pi/2 the largest (cos(-pi/2) = 6e-17 in
    float64): 2e8, 9e10 and 2e16 at H = 0.51, 2/3, 0.99, far beyond what a run meets
    (P(|X| > 1e8) = 1e-12 at H = 2/3) and far inside float64's range."""
    uniforms = (0.0, TINY, 0.5, 1.0 - TINY, 0.3, 0.7)
    exponentials = (1.0, 1.0, 1.0, 1.0, 0.0, 745.0)
    out, work = np.empty(len(uniforms)), np.empty((2, len(uniforms)))
    with strict():
        fill_stable(ScriptedUniforms(0, dict(enumerate(uniforms)), dict(enumerate(exponentials))), out, H, work)
    assert np.all(np.isfinite(out))
    assert out[2] == 0.0 and out[4] == 0.0
    assert out[0] < out[1] < 0 < out[3] and out[1] == -out[3]  # V = -pi/2 has no mirror in [-pi/2, pi/2)
    assert 1e8 < np.abs(out).max() < 1e17


def test_pt_survives_the_largest_kicks_with_exact_bookkeeping():
    """Stable: with eps = 1e-12, uniforms at their extremes throw the driver 2e9 periods ahead
    (R = 0) and 6e7 back (R = 2^-52); the state stays finite, the fraction u stays in [0, 1),
    x + d = n + u + d tracks the driver w (summed independently) to the rounding of the
    largest |d|, and the particle settles back to |d| = O(1) after each kick."""
    params = pt_params(eps=1e-12, a=1.0, noise_law="eta_h")
    gdot, spb, blocks = 1e-2, 500, 40
    fixed = {100: 0.5, 200: 0.0, 300: 1.0 - TINY, 10_000: 0.5 - TINY}
    system = pt.PTSystem(params, 0.0, gdot, ScriptedUniforms(2, fixed))
    with strict():
        out = system.run(blocks, spb)
    eta = np.empty(blocks * spb)
    fill_eta_h(ScriptedUniforms(2, fixed), eta, params["H"], params["eps"], np.empty_like(eta))
    dw = params["b"] * gdot * params["dt"] + params["a"] * (gdot * params["dt"]) ** params["H"] * eta
    w = np.cumsum(dw)[spb - 1 :: spb]
    assert all(np.all(np.isfinite(v)) for v in out.values())
    assert np.all((out["u"] >= 0.0) & (out["u"] < 1.0))
    assert eta.max() == 1.0 / params["eps"] - 1.0 and eta.min() < -2e10
    x = out["n"] + out["u"]
    scale = np.abs(dw).max()  # the largest kick, and so the largest |d|
    assert scale > 2e9
    np.testing.assert_allclose(x + out["d"], w, rtol=0, atol=blocks * spb * np.spacing(scale))
    assert abs(out["d"][19]) < 5 and abs(out["d"][-1]) < 5  # settled after each kick
    assert out["n"][19] > 2e9


@pytest.mark.parametrize("sign", [1, -1])
def test_pt_jump_of_a_million_periods_is_exact(sign):
    """Stable: one step that moves the particle from x = 1/2 by exactly +-(1e6 + 1/4) periods
    leaves the integer period count at exactly +-1e6, the fraction at exactly 0.75 or 0.25,
    and x + d = w unchanged, bit for bit (all these numbers are exact in float64)."""
    params = pt_params(a=0.0, dt=0.5, k0=0.5)
    system = pt.PTSystem(params, 0.0, 0.0, np.random.default_rng(0))
    d0 = 4e6 + 2.0 if sign > 0 else -4e6  # dx = dt (-u + k0 d) with u = 1/2: +-(1e6 + 1/4)
    system.set_state({"u": 0.5, "d": d0, "n": 0})
    out = system.run(1, 1)
    n, u, d = int(out["n"][0]), out["u"][0], out["d"][0]
    assert (n, u) == ((1_000_000, 0.75) if sign > 0 else (-1_000_000, 0.25))
    assert n + u + d == 0.5 + d0


# --- long runs: a run shifted by a large offset is the same run ------------------------------


@pytest.mark.parametrize("shift", [10**6, 10**9])
def test_pt_shift_by_whole_periods_changes_nothing(shift):
    """Stable: the state is an integer period count n plus a fraction u and the spring
    extension d, so a run that starts 1e6 or 1e9 periods further on (T > 0, heavy-tailed
    kicks) gives the same block means and the same u and d, bit for bit, and n shifted by
    exactly that many periods."""
    params = pt_params(eps=1e-12)
    runs = []
    for n0 in (0, shift):
        system = pt.PTSystem(params, 0.01, 0.05, np.random.default_rng(7))
        system.set_state({"u": 0.3, "d": 0.1, "n": n0})
        runs.append(system.run(20, 2000))
    a, b = runs
    for key in ("sigma", "spring", "u", "d"):
        assert np.array_equal(a[key], b[key]), key
    assert np.all(b["n"] - a["n"] == shift)


def on_grid(x, bits=20):
    """``x`` rounded down to a multiple of 2^-bits, so that adding 1e9 to it is exact."""
    return np.floor(x * 2.0**bits) / 2.0**bits


def shifted(state, offset):
    return {**state, "e": state["e"] + offset, "el": state["el"] + offset, "er": state["er"] + offset}


@pytest.mark.parametrize("offset", [1e6, 1e9])
def test_hamiltonian_strain_shift_changes_nothing(offset):
    """Stable: a flowing lattice whose strains are all shifted by 1e6 or 1e9 (a long run's
    accumulated strain) runs exactly as the unshifted one, bit for bit: same strain-rate
    samples, same relative state, ``base`` larger by the offset. And at T = 0 below sigma_c
    the shifted lattice arrests as the unshifted one does (with absolute strains stored in
    float64 the residual rate stayed near ulp(1e6)/dt and it never did: fixed by
    re-centring, ``HamiltonianSystem._rebase``)."""
    p = hm_params(L=16)
    flowing = hm.make_system(p, 0.0, 1.0, seed=2)
    flowing.run(300)
    state = flowing.get_state()
    state = {**state, "base": 0.0, **{key: on_grid(state[key]) for key in ("e", "el", "er")}}
    for T, sigma, samples in ((0.01, 0.8, 30), (0.0, 0.3, 3000)):
        a = hm.make_system(p, T, sigma, seed=3, state=state)
        b = hm.make_system(p, T, sigma, seed=3, state=shifted(state, offset))
        ga, gb = a.advance(samples), b.advance(samples)
        assert np.array_equal(ga, gb)
        assert np.array_equal(a.e, b.e) and np.array_equal(a.el, b.el) and np.array_equal(a.k, b.k)
        assert b.base - a.base == offset
        if T == 0.0:
            assert a.arrested and b.arrested and len(ga) < samples


def test_hamiltonian_long_run_to_a_strain_of_a_million():
    """Stable: after flowing to a strain of 1e6 (sigma = 100) the stored strains are still
    small (|e| < 2 REBASE + a sample's travel), every site is inside its interval, and the
    lattice, brought below sigma_c at T = 0, arrests."""
    p = hm_params()
    system = hm.make_system(p, 0.0, 100.0, seed=1)
    with strict():
        system.advance(10_000)  # 1e5 steps of about sigma dt = 10 each
    assert system.base + system.e.mean() > 9e5
    assert np.abs(system.e).max() < 2 * hm.REBASE + system.sample_steps * 100.0 * system.dt * 1.5
    assert np.all((system.el <= system.e) & (system.e < system.er))
    below = hm.make_system(p, 0.0, 0.3, seed=1, state=system.get_state())
    below.advance(5000)
    assert below.arrested


def test_epm_load_offset_costs_only_rounding():
    """EPM is translation-free in stress: its stresses stay of order 1 however far it is
    sheared, and a point hands on absolute stresses (``get_state``) with the loading offset
    reset. Within a point the stresses are stored as s_i = sigma_i - steps mu gdot dt, so
    that offset grows with the strain; stable here means that a run whose offset already
    stands at a strain of 1e6 is the same run as one without (same events, T = 0) and its
    mean-stress samples differ only by rounding, < 1e-8 (some ulp(1e6)). Not fixed: a
    point's strain is at most gdot t_max, and the loss is ~1e-16 of it."""
    p = epm_params(L=16, integrator="event")
    warm = epm.make_system(p, 0.0, 1e-3, seed=1)
    warm.advance(200)
    state = warm.get_state()
    assert np.abs(state["sigma"]).max() < 2.0
    a = epm.make_system(p, 0.0, 1e-3, seed=2, state=state)
    b = epm.make_system(p, 0.0, 1e-3, seed=2, state=state)
    offset = round(1e6 / b.v)
    b.s -= offset * b.v
    b.steps = offset
    b.sum_s = math.fsum(b.s)
    assert b.mean_stress == pytest.approx(a.mean_stress, abs=1e-9)
    oa, ob = a.advance(300), b.advance(300)
    assert a.events == b.events > 100
    assert np.abs(oa - ob).max() < 1e-8


# --- a non-finite value stops the run, naming the step, the site and the parameters ---------


def test_one_non_finite_state_class():
    """Stable: one exception for all three models (``yielding.errors``), a FloatingPointError,
    so a caller catches a non-finite state the same way whatever the model."""
    assert pt.NonFiniteState is hm.NonFiniteState is epm.NonFiniteState is errors.NonFiniteState
    assert issubclass(errors.NonFiniteState, FloatingPointError)


@pytest.mark.parametrize("value", [np.nan, np.inf])
def test_pt_non_finite_state_stops_the_run(value):
    """Stable: a non-finite position or spring stops the run with NonFiniteState naming the
    step, the state and the parameters; the system's state is left as it was before the
    failing chunk, and no result comes back from the steady-state driver."""
    system = pt.PTSystem(pt_params(), 0.01, 0.05, np.random.default_rng(0))
    system.set_state({"u": 0.2, "d": value, "n": 3})
    with pytest.raises(errors.NonFiniteState) as err:
        system.run(4, 100)
    msg = str(err.value)
    assert re.search(r"by step 100\b", msg) and "gdot=0.05" in msg and "'k0': 0.5" in msg
    assert system.get_state()["n"] == 3 and system.steps == 0
    with pytest.raises(errors.NonFiniteState):
        run_to_steady_state(system, accuracy(t_max=1e3))


@pytest.mark.parametrize("value", [np.nan, np.inf, 1e300])
def test_hamiltonian_non_finite_state_stops_the_run(value):
    """Stable: a non-finite strain (or one so large that walking to its interval would never
    end: inf, 1e300) stops the run with NonFiniteState naming the step, a site and the
    parameters, instead of looping forever. The FFT spreads a NaN to every site within a
    step, so the site named is the first non-finite one when the check fails."""
    p = hm_params()
    system = hm.make_system(p, 0.0, 0.8, seed=1)
    state = system.get_state()
    state["e"][5] = value
    system.set_state(state)
    with pytest.raises(errors.NonFiniteState) as err:
        system.advance(3)
    msg = str(err.value)
    assert re.search(r"by step \d+ \(site \d+\)", msg) and "sigma=0.8" in msg and "'L': 8" in msg
    with pytest.raises(errors.NonFiniteState):
        run_to_steady_state(system, accuracy(t_max=1e3))


@pytest.mark.parametrize("integrator", ["fixed", "event"])
@pytest.mark.parametrize("T", [0.0, 0.05])
def test_epm_non_finite_state_stops_the_run(integrator, T):
    """Stable: a NaN stress stops the run with NonFiniteState naming the step, the site (the
    one that holds it: a NaN site never yields, so the kernel does not spread it) and the
    parameters; an infinite stress that yields and spreads is caught the same way. The
    check costs one scalar test per ``advance`` call (the running sum of the stresses,
    which ``set_state`` now renews: it kept the old sum before)."""
    p = epm_params(integrator=integrator)
    state = epm.make_system(p, T, 1e-2, seed=1).get_state()
    state["sigma"][37] = np.nan
    system = epm.make_system(p, T, 1e-2, seed=1)
    system.set_state(state)  # on a live system: set_state must renew the running sum
    with pytest.raises(errors.NonFiniteState) as err:
        system.advance(2)
    msg = str(err.value)
    assert re.search(r"by step \d+ .*site 37\b", msg) and "gdot=0.01" in msg and "'alpha': 2.0" in msg
    state["sigma"][37] = np.inf
    system = epm.make_system(p, T, 1e-2, seed=1, state=state)
    with pytest.raises(errors.NonFiniteState, match=r"by step \d+ .*site \d+"):
        run_to_steady_state(system, accuracy(t_max=1e3))


# --- float64 throughout -----------------------------------------------------------------------


def test_no_float32_in_the_kernels():
    """Stable: no single (or half) precision anywhere in the models, the noise, the disorder,
    the propagator or the fast sine (a grep of their sources)."""
    files = [
        *sorted((SRC / "models").glob("*.py")),
        *(SRC / f for f in ("noise.py", "disorder.py", "eshelby.py", "trig.py")),
    ]
    pattern = re.compile(r"float32|float16|complex64|np\.single|np\.half|['\"]f[24]['\"]|['\"]c8['\"]")
    hits = [
        f"{f.name}:{i}" for f in files for i, line in enumerate(f.read_text().splitlines(), 1) if pattern.search(line)
    ]
    assert not hits


def test_state_arrays_are_float64():
    """Stable: every floating-point array of every model's state, its FFT buffers and kernel,
    and what its steps produce, is float64 (complex128 for spectra)."""
    system = pt.PTSystem(pt_params(), 0.01, 0.05, np.random.default_rng(0))
    out = system.run(2, 100)
    assert system._state.dtype == np.float64 and system._period.dtype == np.int64
    assert all(type(c) is float for c in system._p)  # the step's constants: Python floats, float64 in Numba
    assert all(out[k].dtype == np.float64 for k in ("sigma", "spring", "u", "d"))
    lattice = hm.make_system(hm_params(), 0.01, 0.8, seed=1)
    lattice.advance(1)
    for arr in (lattice.e, lattice.el, lattice.er, lattice._field, lattice._noise, lattice.fft.kernel_reals):
        assert arr.dtype == np.float64
    assert lattice.fft._spectrum.dtype == np.complex128 and lattice.k.dtype == np.int64
    assert all(v.dtype == np.float64 for k, v in lattice.get_state().items() if k in ("e", "el", "er"))
    elastic = epm.make_system(epm_params(), 0.01, 1e-2, seed=1)
    assert elastic.advance(2).dtype == np.float64
    for arr in (elastic.s, elastic.sy, elastic._src, elastic._field, elastic.fft.kernel_reals):
        assert arr.dtype == np.float64
    assert elastic.fft._spectrum.dtype == np.complex128
    assert elastic.get_state()["sigma"].dtype == np.float64
