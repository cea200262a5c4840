"""Physics and bookkeeping of the 2D Hamiltonian model."""

import numpy as np
import pytest

from conftest import model_defaults
from yielding.config import accuracy
from yielding.disorder import widths
from yielding.eshelby import eshelby_kernel
from yielding.models import hamiltonian as hm
from yielding.steady import run_to_steady_state


def params(**kw):
    return {**model_defaults("hamiltonian"), **kw}


@pytest.mark.parametrize("potential", ["cuspy", "smooth"])
@pytest.mark.parametrize("T", [0.0, 0.01])
def test_compiled_step_equals_the_numpy_reference(potential, T):
    """Same equations, same order: the fused pass and the plain NumPy step agree to rounding,
    interval indices included, through steps where sites cross intervals."""
    p = params(potential=potential, L=24)
    system = hm.make_system(p, T, 1.2, seed=3)
    system.run(30)
    e, el, er, k = system.e.copy(), system.el.copy(), system.er.copy(), system.k.copy()
    G = eshelby_kernel(24)
    for _ in range(40):
        noise = system._noise_row().copy() if T > 0 else None
        if T > 0:
            system._row -= 1  # the system draws the same row in its own step
        ref = hm.numpy_step(e, el, er, k, system.key, p, 1.2, G, noise)
        mean_f, _ = system.run(1)
        assert mean_f == pytest.approx(ref, rel=1e-12, abs=1e-14)
    assert np.array_equal(system.k, k) and system.k.max() > 0
    np.testing.assert_allclose(system.e, e, rtol=0, atol=1e-12)
    np.testing.assert_allclose(system.el, el, rtol=0, atol=1e-12)


def single_well_system(L, T, dt, amplitude=1.0, seed=0):
    """Every site in one parabolic well f = -A e (an interval too wide to leave), sigma = 0."""
    system = hm.make_system(params(L=L, dt=dt, amplitude=amplitude), T, 0.0, seed=seed)
    system.set_state(
        {
            "L": L,
            "e": np.zeros(L * L),
            "el": np.full(L * L, -1e9),
            "er": np.full(L * L, 1e9),
            "k": np.zeros(L * L, np.int64),
        }
    )
    return system


def test_equipartition_mode_by_mode():
    """Single parabolic well, sigma = 0, T > 0: each Fourier mode is an AR(1) process,
    e_q <- (1 + dt (G_q - A)) e_q + xi_q with E|xi_q|^2 = 2 T dt N, so its stationary
    <|e_q|^2> / N = 2 T dt / (1 - (1 + dt (G_q - A))^2) exactly for the Euler scheme.
    A wrong kernel sign or noise amplitude changes that by far more than the error bars."""
    L, T, dt, A = 12, 0.05, 0.1, 1.0
    system = single_well_system(L, T, dt, A, seed=7)
    system.run(300)
    stride, n = 40, 6000  # (1 + dt (G - A))^40 <= 0.9^40 = 0.015: nearly independent samples
    power = np.zeros((L, L // 2 + 1))
    power2 = np.zeros_like(power)
    for _ in range(n):
        system.run(stride)
        p = np.abs(np.fft.rfft2(system.e.reshape(L, L))) ** 2 / (L * L)
        power += p
        power2 += p * p
    mean = power / n
    err = np.sqrt((power2 / n - mean**2) / n)
    phi = 1 + dt * (eshelby_kernel(L) - A)
    exact = 2 * T * dt / (1 - phi**2)
    z = (mean - exact) / err
    assert np.abs(z).max() < 4.5, (
        f"worst mode {np.unravel_index(np.abs(z).argmax(), z.shape)}: z = {np.abs(z).max():.1f}"
    )
    assert abs(z.mean()) < 4 / np.sqrt(z.size)
    with np.errstate(divide="ignore"):
        wrong_sign = 2 * T * dt / (1 - (1 + dt * (-eshelby_kernel(L) - A)) ** 2)
    wrong_amplitude = exact / 2  # sqrt(T) instead of sqrt(2 T)
    for wrong in (wrong_sign, wrong_amplitude):
        assert np.abs((mean - wrong) / err).max() > 10


@pytest.mark.parametrize("T", [0.0, 0.02])
def test_strain_rate_is_the_drift_of_the_mean_strain(T):
    """gdot = mean(-V') + sigma is d<e>/dt: exactly at T = 0, within the noise's own mean at T > 0."""
    system = hm.make_system(params(L=32), T, 0.8, seed=2)
    system.run(50)
    before = system.e.mean()
    n = 500
    mean_f, _ = system.run(n)
    drift = (system.e.mean() - before) / (n * system.dt)
    gdot = 0.8 + mean_f
    noise = np.sqrt(2 * T * system.dt / system.N) * np.sqrt(n) / (n * system.dt)
    assert abs(drift - gdot) < (1e-12 if T == 0 else 5 * noise)


def edges_from_start(el0, key, site, k):
    """Left edge of interval k of a site whose interval 0 starts at el0: el0 plus (k > 0) or
    minus (k < 0) the hashed widths in between."""
    if k >= 0:
        return el0 + widths(key, np.full(k, site), np.arange(k)).sum()
    return el0 - widths(key, np.full(-k, site), np.arange(k, 0)).sum()


def test_a_site_meets_the_same_intervals_on_the_way_back():
    """Pushed forward across several intervals and then back past its start, every site's
    interval is the one the hashed widths put there: the same widths, the same boundaries."""
    L = 8
    system = hm.make_system(params(L=L), 0.0, 0.0, seed=4)
    start = system.get_state()
    system.run(40, sigma=5.0)
    assert system.k.min() >= 3
    system.run(120, sigma=-5.0)
    assert system.k.max() < 0
    key = np.uint64(system.key)
    for site in range(L * L):
        lo = edges_from_start(start["el"][site], key, site, system.k[site])
        hi = lo + widths(key, np.array([site]), np.array([system.k[site]]))[0]
        assert system.el[site] == pytest.approx(lo, abs=1e-12)
        assert system.er[site] == pytest.approx(hi, abs=1e-12)
        assert lo <= system.e[site] < hi


def test_a_jump_across_many_intervals_lands_in_the_right_one():
    """One step moves every site by 7.3 widths' worth at least: each lands in interval k with
    E_k <= e < E_{k+1}, E_k the cumulative sum of the widths from its starting interval."""
    L = 4
    system = hm.make_system(params(L=L, dt=0.5), 0.0, 30.0, seed=5)
    start = system.get_state()
    system.run(1)
    key = np.uint64(system.key)
    for site in range(L * L):
        ks = np.arange(0, system.k[site])
        edges = start["el"][site] + np.concatenate(
            ([0.0], np.cumsum(widths(key, np.full(len(ks) + 1, site), np.arange(len(ks) + 1))))
        )
        assert system.k[site] >= 7
        assert edges[-2] <= system.e[site] < edges[-1]
        assert system.el[site] == pytest.approx(edges[-2], abs=1e-12)


def test_athermal_point_draws_no_random_numbers_and_repeats_bit_for_bit():
    a = hm.make_system(params(L=16), 0.0, 0.7, seed=9)
    before = a.rng.bit_generator.state
    a.run(200)
    assert a.rng.bit_generator.state == before
    b = hm.make_system(params(L=16), 0.0, 0.7, seed=9)
    b.run(200)
    assert np.array_equal(a.e, b.e)
    c, d = (hm.make_system(params(L=16), 0.01, 0.7, seed=s) for s in (9, 9))
    c.run(100)
    d.run(100)
    assert np.array_equal(c.e, d.e)
    other = hm.make_system(params(L=16), 0.01, 0.7, seed=10)
    other.run(100)
    assert not np.array_equal(c.e, other.e)


def test_flow_stops_below_sigma_c_at_zero_temperature():
    """A finite athermal system below sigma_c comes to rest: a result (arrested, gdot = 0)."""
    system = hm.make_system(params(L=16), 0.0, 0.3, seed=1)
    res = run_to_steady_state(system, accuracy(rel_err=0.01, t_max=1e4))
    assert res.stop_reason == "arrested"
    assert res.mean == 0.0 and res.t_sim < 1e4


def test_state_hand_over_continues_exactly():
    """A chain's point that starts from its predecessor's state continues that trajectory."""
    p = params(L=16)
    a = hm.make_system(p, 0.0, 0.9, seed=1)
    a.run(100)
    b = hm.make_system(p, 0.0, 0.8, seed=1, state=a.get_state())
    a.run(100, sigma=0.8)
    b.run(100)
    assert np.array_equal(a.e, b.e) and np.array_equal(a.k, b.k)


def test_independent_start_flows_first():
    p = params(L=16, flow_time=50.0, flow_sigma=1.0)
    system = hm.make_system(p, 0.0, 0.3, seed=1)
    assert system.steps == 0 and system.e.mean() > 10


def test_the_disorder_seed_is_apart_from_the_noise_seed():
    """``disorder_seed`` fixes the quenched widths whatever the point's seed, which then varies
    only the noise; -1 (the default) takes the point's seed: another seed, another sample."""
    fixed = [hm.make_system(params(L=8, disorder_seed=5), 0.01, 0.6, seed=s) for s in (1, 2)]
    own = [hm.make_system(params(L=8), 0.01, 0.6, seed=s) for s in (1, 2)]
    assert fixed[0].key == fixed[1].key == hm.disorder_key(5)
    assert np.array_equal(fixed[0].er - fixed[0].el, fixed[1].er - fixed[1].el)
    assert not np.array_equal(fixed[0]._noise_row(), fixed[1]._noise_row())
    assert own[0].key == hm.disorder_key(1) != own[1].key == hm.disorder_key(2)
