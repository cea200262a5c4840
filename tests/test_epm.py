"""Physics and bookkeeping of the elasto-plastic model and its two integrators."""

import math

import numpy as np
import pytest
from scipy import stats

from conftest import model_defaults
from yielding.config import accuracy
from yielding.eshelby import eshelby_kernel, self_term
from yielding.models import epm
from yielding.models.epm import activation, release, stretch
from yielding.steady import run_to_steady_state


def params(**kw):
    return {**model_defaults("epm"), **kw}


def quiet_system(L=16, T=0.0, gdot=0.0, **kw):
    """A lattice with every threshold far out of reach, so nothing yields unless told to."""
    system = epm.make_system(params(L=L, **kw), T, gdot, seed=1)
    system.sy[:] = 1e6
    return system


def test_propagator_conventions():
    L = 16
    G = eshelby_kernel(L, q0=-1.0)
    system = quiet_system(L)
    assert G[0, 0] == -1.0
    assert system.g0 == pytest.approx(-self_term(G, L))


def test_self_term_reaches_its_continuum_limit():
    """g0 = -(1/N) sum_q G_q tends to the mean of 4 qx^2 qy^2 / q^4 over the Brillouin zone,
    pi/2 - 1, as a midpoint rule: the gap falls as 1/L^2 (4 times per doubling of L)."""
    limit = math.pi / 2 - 1
    gap = {L: limit - quiet_system(L).g0 for L in (64, 128, 256)}
    assert abs(gap[256]) < 1.2e-5  # 0.570787 at L = 256
    assert 3.5 < gap[64] / gap[128] < 4.5 and 3.5 < gap[128] / gap[256] < 4.5


@pytest.mark.parametrize(
    ("plastic_strain", "kappa"), [("sigma", 1.0), ("sigma", 0.6), ("sigma/g0", 1.0), ("sigma/g0", 0.6)]
)
def test_a_lone_instantaneous_event_moves_its_site_and_the_mean_exactly(plastic_strain, kappa):
    """A lone event of plastic strain sigma_i (the default, the paper's): the site keeps
    (1 - g0) sigma_i, the mean drops by kappa sigma_i / N. Of plastic strain sigma_i / g0 (the
    option): the site's own stress goes to 0, the mean drops by kappa sigma_i / (g0 N)."""
    system = quiet_system(plastic_strain=plastic_strain, kappa=kappa)
    rng = np.random.default_rng(0)
    system.s[:] = rng.uniform(0.0, 0.5, system.N)
    system.s[37] = 1.3
    system.sy[37] = 1.2
    system.sum_s = system.s.sum()
    before = system.mean_stress
    assert system.step() == 1
    if plastic_strain == "sigma":
        assert system.s[37] == pytest.approx((1.0 - system.g0) * 1.3, abs=1e-13)
        assert system.mean_stress - before == pytest.approx(-kappa * 1.3 / system.N, rel=1e-12)
    else:
        assert system.s[37] == pytest.approx(0.0, abs=1e-13)
        assert system.mean_stress - before == pytest.approx(-kappa * 1.3 / (system.g0 * system.N), rel=1e-12)
    assert system.sy[37] != 1.2 and system.sy[37] >= system.y_min  # a new threshold


def test_the_default_instantaneous_event_is_the_papers():
    assert model_defaults("epm")["plastic_strain"] == "sigma"


def test_pure_loading_raises_the_mean_by_mu_gdot_t_exactly():
    system = quiet_system(gdot=1e-3)
    before = system.mean_stress
    out = system.advance(3)
    assert system.events == 0 and system.ffts == 0  # a step with no active site does no FFT
    assert system.mean_stress - before == pytest.approx(1e-3 * system.time, rel=1e-12)
    # a sample is the time average over its steps: its mean is at its middle
    assert out[-1] == pytest.approx(before + 1e-3 * (system.time - system.sample_steps * system.dt / 2), rel=1e-12)


def geometric_fit_pvalue(k, p, bins=20):
    """Chi-square goodness of fit of integer samples k >= 1 to the geometric law of parameter p,
    on bins of about equal probability."""
    law = stats.geom(p)
    cuts = np.concatenate(([0.0], np.unique(law.ppf(np.linspace(0, 1, bins + 1)[1:-1])), [np.inf]))
    observed = np.histogram(k, bins=cuts + 0.5)[0]  # counts of k in (cuts[i], cuts[i + 1]]
    return stats.chisquare(observed, len(k) * np.diff(law.cdf(cuts))).pvalue


def waiting_steps(sampler, x, T, alpha, dt, n, x_cut, p_cut, seed=0):
    """Steps until a lone site at distance x activates (gdot = 0), n times."""
    rng = np.random.default_rng(seed)
    s, sy, active, marks = np.zeros(1), np.array([x]), np.zeros(1, np.bool_), np.zeros(1, np.bool_)
    out = np.empty(n, dtype=np.int64)
    for r in range(n):
        if sampler == "fixed":
            k = 1
            while not activation._activate(s, sy, active, 0.0, rng, T, alpha, dt, x_cut, p_cut, True, marks):
                k += 1
        else:
            k, kind, _ = stretch._quiet_stretch(
                s, sy, 0, 0.0, rng, T, alpha, dt, x_cut, p_cut, True, 10**12, marks, *stretch.stretch_scratch(1)
            )
            assert kind == stretch.THERMAL
        out[r] = k
    return out


@pytest.mark.parametrize("alpha", [1.5, 2.0])
@pytest.mark.parametrize("sampler", ["fixed", "event"])
@pytest.mark.parametrize("path", ["near", "thinned"])
def test_arrhenius_waiting_times(alpha, sampler, path):
    """A site held at x = sigmaY - sigma activates at rate exp(-x^alpha / T): its waiting steps
    are geometric with p = 1 - exp(-dt rate). Both samplers, on the exact path (x < x_cut)
    and the thinned one (the bound p_cut above the site's probability)."""
    T, dt, x = 0.05, 0.1, 0.3
    rate = math.exp(-(x**alpha) / T)
    p = -math.expm1(-dt * rate)
    x_cut, p_cut = (1.0, 0.0) if path == "near" else (0.0, min(1.0, 3 * p))
    k = waiting_steps(sampler, x, T, alpha, dt, 3000, x_cut, p_cut)
    fitted = -math.log1p(-1.0 / k.mean()) / dt  # maximum likelihood for a geometric law
    assert fitted == pytest.approx(rate, rel=5 / math.sqrt(len(k)))
    assert geometric_fit_pvalue(k, p) > 1e-3  # the whole law, not only its mean


@pytest.mark.parametrize("cap", [1000, 40])
@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_event_sampler_has_the_law_of_fixed_steps_under_loading(alpha, cap):
    """Sites at several distances x_i, loaded by v a step, activate in step k with
    ``p_i(k) = 1 - exp(-dt exp(-(x_i - k v)^alpha / T))``, independently, until the nearest
    reaches its threshold (athermally, in step 75) or the stretch reaches its cap. The stretch
    sampler (binned thinning, a candidate step resolved bin by bin) must give the exact law of
    the step that ends the stretch, its kind, and of which sites activate in it: with a long
    cap (its horizon set by the first crossing) and a short one (within ``LOOK x_cut``: the
    near sites are those of the cap, and the stretch ends quiet at it)."""
    T, dt, v, n = 0.02, 0.1, 2e-3, 4000
    x = np.array([0.15, 0.2, 0.21, 0.3, 0.45])
    x_cut = (activation.CUT * T) ** (1.0 / alpha)
    assert (cap * v <= stretch.LOOK * x_cut) == (cap < 75)  # the short cap takes the look-ahead
    last, kind_last = (74, stretch.ATHERMAL) if cap >= 75 else (cap, stretch.QUIET)
    p_cut = -math.expm1(-dt * math.exp(-activation.CUT))
    s, sy, marks = np.zeros(x.size), x.copy(), np.zeros(x.size, dtype=np.bool_)
    rng = np.random.default_rng(7)
    ends, marked, scratch = np.empty(n, dtype=np.int64), np.zeros(x.size), stretch.stretch_scratch(x.size)
    for r in range(n):
        marks[:] = False
        k, kind, _ = stretch._quiet_stretch(s, sy, 0, v, rng, T, alpha, dt, x_cut, p_cut, True, cap, marks, *scratch)
        thermal = kind == stretch.THERMAL
        assert (thermal and k <= last or (k, kind) == (75 if cap >= 75 else cap, kind_last)) and thermal == marks.any()
        ends[r] = k if thermal else last + 1
        marked += marks
    k = np.arange(1, last + 1)
    p = -np.expm1(-dt * np.exp(-(np.maximum(x[None, :] - k[:, None] * v, 0.0) ** alpha) / T))  # p_i(k)
    alive = np.concatenate(([1.0], np.cumprod(np.prod(1.0 - p, axis=1))))  # no activation before step k
    law = np.append(alive[:-1] * (1.0 - np.prod(1.0 - p, axis=1)), alive[-1])  # ends in step 1..last, or after
    cuts = np.searchsorted(np.cumsum(law), np.linspace(0, 1, 13)[1:-1])  # about equal-probability bins
    edges = np.unique(np.concatenate(([0], cuts + 1, [law.size])))
    observed = np.histogram(ends - 1, bins=edges)[0]
    expected = n * np.add.reduceat(law, edges[:-1])
    assert stats.chisquare(observed, expected).pvalue > 1e-3
    exact = (alive[:-1, None] * p).sum(axis=0)  # P(site i activates in the step that ends the stretch)
    assert np.all(np.abs(marked / n - exact) < 5 * np.sqrt(exact * (1 - exact) / n) + 1e-3)


def test_event_sampler_finds_the_first_crossing_among_its_near_sites():
    """With a short cap (the look-ahead), the first athermal crossing comes from the near
    sites alone: the same step as with a long cap (a pass over all sites) and as the fixed
    steps' arithmetic, ``sy - (s + k v) <= 0``, tried step by step, also where the crossing
    falls on a whole step to the last bit. dt = 1e-12 makes a thermal activation within the
    cap improbable (under 1e-9)."""
    T, alpha, dt, v = 1e-4, 2.0, 1e-12, 1e-4
    x_cut = (activation.CUT * T) ** (1.0 / alpha)
    rng = np.random.default_rng(11)
    for exact in (False, True):
        s = rng.uniform(-0.5, 0.5, 1000)
        sy = s + 0.3 + rng.uniform(0.0, 0.5, s.size)  # far, but for the ones below
        sy[[17, 400]] = s[[17, 400]] + np.array([0.00935, 0.0099])
        if exact:  # site 17 reaches its threshold at step 93 exactly
            sy[17] = s[17] + 93 * v
        first = next(k for k in range(1, 200) if np.any(sy - (s + k * v) <= 0.0))
        for cap in (110, 10**6):
            assert (cap * v <= stretch.LOOK * x_cut) == (cap == 110)
            marks = np.zeros(s.size, dtype=np.bool_)
            k, kind, _ = stretch._quiet_stretch(
                s, sy, 0, v, rng, T, alpha, dt, x_cut, 0.0, True, cap, marks, *stretch.stretch_scratch(s.size)
            )
            assert (k, kind) == (first, stretch.ATHERMAL) and not marks.any()


def test_a_step_after_a_stretch_draws_as_a_full_activation_pass():
    """The step that ends a stretch athermally takes its activations from the stretch's near
    sites (``_activate_listed``): the same marks and the same draws, to the bit, as the pass
    over every site (``_activate``), at each step the near sites' shift covers, and for a
    site past its threshold."""
    rng = np.random.default_rng(5)
    s = rng.uniform(-0.3, 0.3, 4096)
    sy = s + rng.uniform(0.02, 3.0, s.size)  # distances from 0.02 up: about ten activate a step
    sy[100] = s[100] - 0.01  # past its threshold
    T, alpha, dt, v, cap = 0.01, 2.0, 0.1, 1e-3, 40
    x_cut, p_cut = (activation.CUT * T) ** (1.0 / alpha), 1e-4  # p_cut large enough to take far candidates
    near_mask, near, bins = stretch.stretch_scratch(s.size)
    m = stretch._near_bins(s, sy, 0.0, T, alpha, x_cut, cap * v * (1 + 1e-12), near_mask, near, bins)[0]
    assert m < s.size  # few near sites: only they are listed
    active = np.zeros(s.size, dtype=np.bool_)
    for k in (1, 17, cap):
        marks = [np.zeros(s.size, dtype=np.bool_) for _ in range(2)]
        rngs = [np.random.default_rng(k) for _ in range(2)]
        n_all = activation._activate(s, sy, active, k * v, rngs[0], T, alpha, dt, x_cut, p_cut, True, marks[0])
        n_listed = activation._activate_listed(
            s, sy, active, k * v, rngs[1], T, alpha, dt, x_cut, p_cut, near, m, marks[1]
        )
        assert n_all == n_listed == marks[0].sum() > 1 and marks[0][100]
        assert np.array_equal(marks[0], marks[1]) and rngs[0].bit_generator.state == rngs[1].bit_generator.state


def test_event_sampler_bins_bound_their_sites():
    """The bins of distance to threshold that the stretch sampler thins under: every near site
    (within x_cut by the stretch's end) is listed, in order, in a bin whose edge lies at or
    below its distance, within a bin's width, and whose bound is within e^(1/2) of its hazard
    (widths scaled with T); a listed far site is in no bin; the least distance returned is
    the least of all. Few near sites (the cases at T = 0.003) and
    many (the others) take the two listings of ``_near_bins``: both must hold this."""
    rng = np.random.default_rng(3)
    s, sy = rng.uniform(0.0, 0.69, 4096), 1.0 + 0.1 * rng.standard_exponential(4096)  # all below threshold
    listings = set()
    for T, alpha, shift in [(0.01, 2.0, 0.05), (0.003, 1.5, 0.0), (0.003, 1.5, 0.03), (0.1, 2.0, 0.2)]:
        x_cut, load = (activation.CUT * T) ** (1.0 / alpha), 0.3
        near_mask, listed, bins = stretch.stretch_scratch(s.size)
        m, counts, edges, x_min = stretch._near_bins(s, sy, load, T, alpha, x_cut, shift, near_mask, listed, bins)
        listings.add(m == s.size)
        x = sy - (s + load)
        near = x - shift < x_cut
        assert x_min == x[listed[:m]].min() == x.min()  # the nearest site is listed: it gives the first crossing
        binned = bins[:m] < edges.size
        assert np.array_equal(listed[:m][binned], np.flatnonzero(near)) and np.all(bins[:m][~binned] == edges.size)
        assert np.array_equal(np.bincount(bins[:m][binned], minlength=edges.size), counts)
        lo, width = edges[bins[:m][binned]], (x_cut + shift) / edges.size
        assert np.all(lo <= x[near]) and np.all(x[near] - lo <= width * (1 + 1e-9))
        ratio = np.exp(-(np.maximum(lo, 0.0) ** alpha - x[near] ** alpha) / T)  # the bound over the hazard
        assert np.all(ratio >= 1.0) and np.all(ratio <= math.exp(0.5) * (1 + 1e-9))
    assert listings == {True, False}  # both listings were tested


def test_finite_events_last_an_exponential_time():
    """An event lasts a Geometric(q) number of steps, q = 1 - exp(-dt / tau_off): the
    exponential law of mean tau_off sampled at the steps. Every site of a lattice at rest
    is made to yield at once; the steps each stays active are counted."""
    L, dt, tau_off = 64, 0.05, 1.0
    system = quiet_system(L, events="finite", dt=dt, tau_off=tau_off, integrator="fixed")
    system.s[:] = 1.0
    system.sy[:] = 0.5
    system.sum_s = system.s.sum()
    system.step()  # every site yields, and relaxes for its first step
    assert system.events == system.N
    steps = np.ones(system.N, dtype=np.int64)
    while system.active.any():
        was = system.active.copy()
        system.sy[:] = 1e6  # no site yields twice
        system.step()
        steps += was
    q = -math.expm1(-dt / tau_off)
    assert steps.mean() * dt == pytest.approx(dt / q, rel=0.03)  # dt/q = tau_off + dt/2 + O(dt^2)
    assert geometric_fit_pvalue(steps, q) > 1e-3


@pytest.mark.parametrize("n", [144, 4096])
def test_finite_events_end_on_their_last_step_in_site_order(n):
    """The timing wheel (:func:`release._fill_wheel`, :func:`release._renew_finite`) ends, step
    by step, exactly the active sites whose last step it is, their new thresholds drawn in
    site order: against the pass over every site, with the same draws (NumPy's exponentials,
    which Numba's generator reproduces). Events last up to 300 steps, several turns of the
    wheel's slots, and five have a last step already past; ``n`` = 144 has a last word of 16
    sites."""
    rng = np.random.default_rng(n)
    active = rng.random(n) < 0.8
    off = np.where(active, 10 + rng.integers(0, 300, n), 0)
    off[np.flatnonzero(active)[:5]] = 3  # past already (a state set by hand): they end at the next step
    sy = rng.random(n)
    wheel = np.zeros((-(-n // 64), release.WHEEL), dtype=np.uint64)
    release._fill_wheel(active, off, 9, wheel)
    want_active, want_sy = active.copy(), sy.copy()
    draws, reference = np.random.default_rng(1), np.random.default_rng(1)
    for step in range(10, 320):
        release._renew_finite(sy, active, off, wheel, step, draws, 1.0, 0.1)
        ends = np.flatnonzero(want_active & (off <= step))
        want_active[ends] = False
        want_sy[ends] = 1.0 + 0.1 * reference.standard_exponential(len(ends))
        assert np.array_equal(active, want_active) and np.array_equal(sy, want_sy), step
    assert not active.any() and not wheel.any()


@pytest.mark.parametrize("L", [12, 64])
def test_a_zero_temperature_step_of_finite_events_starts_the_crossing_sites_in_site_order(L):
    """:func:`activation._finite_sources` at T = 0: the inactive sites at or past their
    thresholds start, their durations ``ceil(E / rate)`` drawn in site order, each in the
    wheel's slot of its last step; every active site's source is its stress."""
    n, step, load, rate = L * L, 5, 0.3, 0.05
    rng = np.random.default_rng(L)
    s, sy = rng.random(n), 1.0 + 0.1 * rng.standard_exponential(n)
    active = rng.random(n) < 0.5
    off = np.where(active, step + rng.integers(0, 50, n), 0)
    src, bits = np.full(n, np.nan), np.zeros(-(-n // 64), dtype=np.uint64)
    wheel = np.zeros((bits.size, release.WHEEL), dtype=np.uint64)
    new = np.flatnonzero(~active & (sy - (s + load) <= 0.0))
    want_off = off.copy()
    want_off[new] = step + np.maximum(1, np.ceil(np.random.default_rng(2).standard_exponential(len(new)) / rate)) - 1
    started, k = activation._finite_sources(
        s,
        sy,
        active,
        off,
        load,
        step,
        np.random.default_rng(2),
        0.0,
        2.0,
        0.05,
        0.0,
        0.0,
        False,
        rate,
        src,
        bits,
        wheel,
    )
    assert 0 < started == len(new) < n // 2 and k == active.sum()
    assert active[new].all() and np.array_equal(off, want_off)
    assert np.array_equal(src, np.where(active, s + load, 0.0))
    slots = np.zeros_like(wheel)
    for i in new:
        slots[i // 64, want_off[i] % release.WHEEL] |= np.uint64(1) << np.uint64(i % 64)
    assert np.array_equal(wheel, slots)


def run_point(integrator, T, gdot, seed=1, L=16, rel_err=1e-3, **kw):
    system = epm.make_system(params(L=L, integrator=integrator, **kw), T, gdot, seed=seed)
    return system, run_to_steady_state(system, accuracy(rel_err=rel_err, t_max=1e6))


def test_the_integrators_are_one_chain_at_zero_temperature():
    """At T = 0 the event-driven integrator skips the fixed-step one's quiet steps and nothing
    else: the same seed gives the same result bit for bit, with far fewer steps simulated."""
    (a, ra), (b, rb) = run_point("fixed", 0.0, 1e-3, rel_err=5e-3), run_point("event", 0.0, 1e-3, rel_err=5e-3)
    assert (ra.mean, ra.stderr, ra.steps) == (rb.mean, rb.stderr, rb.steps)
    assert a.events == b.events and a.ffts == b.ffts
    assert np.array_equal(a.s, b.s)


def test_the_integrators_agree_at_finite_temperature():
    """At T > 0 their random numbers differ; the flow-curve point agrees within the errors."""
    ra = run_point("fixed", 0.02, 1e-2)[1]
    rb = run_point("event", 0.02, 1e-2)[1]
    assert abs(ra.mean - rb.mean) < 4 * math.hypot(ra.stderr, rb.stderr)


def test_same_seed_same_result_and_no_thermal_draws_at_zero_temperature():
    for integrator in ("fixed", "event"):
        a, b = (run_point(integrator, 0.01, 1e-2, rel_err=5e-3)[1] for _ in range(2))
        assert (a.mean, a.stderr, a.steps) == (b.mean, b.stderr, b.steps)
    system, _ = run_point("fixed", 0.0, 1e-2, rel_err=5e-3)
    ref = np.random.default_rng()
    ref.bit_generator.state = epm.make_system(params(L=16), 0.0, 1e-2, seed=1).rng.bit_generator.state
    ref.standard_exponential(system.events)  # the new thresholds are all a T = 0 run draws
    assert system.rng.bit_generator.state == ref.bit_generator.state


def test_finite_events_need_the_fixed_step_integrator():
    with pytest.raises(ValueError, match="instantaneous"):
        epm.make_system(params(events="finite", integrator="event"), 0.0, 1e-3, seed=1)
    assert epm.check_params(params(events="finite", integrator="event"))
    assert epm.check_params(params(events="finite", dt=0.6)) and not epm.check_params(params(events="finite"))


def test_advance_ends_after_more_single_steps_than_a_sample():
    """Regression: ``step`` called more than ``sample_steps`` times overfilled the current
    sample, and ``advance`` never ended (it waited for the fill to equal sample_steps). The
    overfilled sample is now the mean over all its steps, the next ones are whole, and the
    integrators are still one chain at T = 0."""
    out = {}
    for integrator in ("fixed", "event"):
        system = epm.make_system(params(L=16, integrator=integrator), 0.0, 1e-2, seed=1)
        extra = system.sample_steps + 5
        recorded = []
        for _ in range(extra):
            recorded.append(system.mean_stress + system.v / 2)  # the step's mean, without its plastic part
            system.step()
        out[integrator] = system.advance(3)
        assert system.steps == extra + 2 * system.sample_steps
        assert out[integrator][0] == pytest.approx(np.mean(recorded), rel=1e-12)
    assert np.array_equal(out["fixed"], out["event"])


@pytest.mark.parametrize("n", [13, 64, 1000, 4099])
def test_marked_lists_the_marked_sites_in_order(n):
    """``_marked`` lists the sites ``np.flatnonzero`` gives, by either of its ways (a dense
    and a sparse ``expected`` give the same list), from no site marked to all."""
    rng = np.random.default_rng(n)
    for density in (0.0, 0.003, 0.05, 0.5, 1.0):
        marks = rng.random(n) < density
        for expected in (0, n):
            idx = np.full(n, -1, dtype=np.int64)
            k = release._marked(marks, idx, expected)
            assert np.array_equal(idx[:k], np.flatnonzero(marks))


@pytest.mark.parametrize("mark", [True, False])
def test_real_space_and_fft_updates_agree(mark):
    """A step with a few sources updates in real space (the propagator G_ij = real[(i - j) mod
    L]), one with more by the FFT pair: the two give the same stresses to rounding, and the
    sum of the new stresses; with ``mark``, the sites then at their thresholds are marked."""
    L = 16
    system = quiet_system(L)
    rng = np.random.default_rng(3)
    s0 = rng.uniform(-0.5, 0.5, system.N)
    idx = np.array([3, 40, 77, 200, 255], dtype=np.int64)
    src = np.zeros(system.N)
    src[idx] = rng.uniform(0.5, 1.5, idx.size)
    sy, load, marks = rng.uniform(-0.2, 0.6, system.N), 0.1, np.zeros(system.N, dtype=np.bool_)
    fields = []
    for k_real in (idx.size, 0):
        s = s0.copy()
        system._src[:] = src
        fft = system.fft
        total, used_fft, marked = release._propagate(
            s,
            system._src,
            idx,
            idx.size,
            1.0,
            fft.real,
            k_real,
            fft.plans,
            fft.spectrum_reals,
            fft.kernel_reals,
            system._field,
            sy,
            marks,
            load,
            mark,
            math.fsum(s),
            fft.real.sum(),
        )
        assert used_fft == (k_real == 0) and total == pytest.approx(math.fsum(s), abs=1e-12)
        at_threshold = (sy - (s + load) <= 0.0) & mark  # marked by the pass, as the activation step would
        assert np.array_equal(marks, at_threshold) and marked == at_threshold.sum() and (marked > 0 or not mark)
        fields.append(s)
    np.testing.assert_allclose(fields[0], fields[1], rtol=0, atol=1e-13)
    G = eshelby_kernel(L, q0=-1.0)
    np.testing.assert_allclose(
        fields[0] - s0, np.fft.irfft2(G * np.fft.rfft2(src.reshape(L, L)), s=(L, L)).reshape(-1), rtol=0, atol=1e-13
    )


def test_fixed_step_relaxation_converges_as_dt_goes_to_zero():
    """A lone finite event relaxes its site as ``dsigma/dt = -g0 sigma``: the fixed-step
    integrator's Euler steps give ``(1 - g0 dt)^n``, whose error against ``exp(-g0 t)`` at
    t = 1 is first order in dt (it halves as dt halves) and below 1 % at dt = 0.0125."""
    errors = []
    for dt in (0.1, 0.05, 0.025, 0.0125):
        system = quiet_system(16, events="finite", dt=dt, tau_off=1e9, integrator="fixed")
        system.active[37], system.off[37], system.s[37] = True, 1 << 60, 1.0
        system.sum_s = system.s.sum()
        for _ in range(round(1.0 / dt)):
            system.step()
        errors.append(abs(system.s[37] - math.exp(-system.g0)))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 1.8) & (ratios < 2.2)), ratios
    assert errors[-1] < 0.01 * math.exp(-system.g0)
