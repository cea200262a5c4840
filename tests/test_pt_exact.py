"""The cuspy PT particle's exact stepper (``integrator: exact``) against independent references:
an ODE solver for the mean path and its exits, fine-step Euler-Maruyama for one thermal step
and for the rate of thermal hops over the cusps, and the Euler code's flow-curve point (the
quasi-static limit is in test_pt_physics)."""

import numpy as np
import pytest
from scipy import integrate, stats

from yielding.config import accuracy
from yielding.models import ou_cell, pt
from yielding.steady import run_to_steady_state

# (u0, W0, k0, v): rising towards the cusp, relaxing down to a centre inside the cell, falling
# through u = 0 (a driver thrown back), a driver at rest
CASES = [(0.2, 2.5, 0.5, 0.3), (0.9, 1.0, 0.5, 0.05), (0.4, -1.5, 0.2, 0.01), (0.7, 0.9, 0.5, 0.0)]


def ode(u0, W0, k0, v, s_max, **kw):
    """du/ds = k0 (W0 + v s) - (1 + k0) u, with its integral, by an adaptive Runge-Kutta."""

    def rhs(s, y):
        return [k0 * (W0 + v * s) - (1 + k0) * y[0], y[0]]

    return integrate.solve_ivp(rhs, (0, s_max), [u0, 0.0], rtol=1e-12, atol=1e-14, dense_output=True, **kw)


@pytest.mark.parametrize("case", CASES)
def test_mean_path_and_its_integral_match_the_ode(case):
    sol = ode(*case, 30.0)
    for s in (1e-3, 0.3, 3.0, 30.0):
        u, area = sol.sol(s)
        assert ou_cell.mean(s, *case) == pytest.approx(u, abs=1e-9)
        assert ou_cell.mean_integral(s, *case) == pytest.approx(area, abs=1e-9)


@pytest.mark.parametrize("case", CASES)
def test_first_exit_matches_the_odes_events(case):
    """The first time the mean path leaves [0, 1), and through which edge."""

    def top(s, y):
        return y[0] - 1.0

    def bottom(s, y):
        return y[0]

    top.terminal = bottom.terminal = True
    h = 20.0
    sol = ode(*case, h, events=[top, bottom])
    s, edge = ou_cell.first_exit(h, *case)
    if sol.status == 1:
        expected_edge = 1 if sol.t_events[0].size else -1
        expected = sol.t_events[0][0] if expected_edge == 1 else sol.t_events[1][0]
        assert edge == expected_edge
        assert s == pytest.approx(expected, abs=1e-9)
    else:
        assert (s, edge) == (-1.0, 0)
    lo, hi = ou_cell.extremes(min(h, s) if edge else h, *case)
    grid = sol.sol(np.linspace(0, min(h, s) if edge else h, 20001))[0]
    assert lo == pytest.approx(grid.min(), abs=1e-6) and hi == pytest.approx(grid.max(), abs=1e-6)


def one_step_ends(params, T, gdot, dt, steps, replicas, u0, d0):
    """u after ``steps`` steps of length ``dt`` from (u0, d0), in ``replicas`` independent runs."""
    ends = np.empty(replicas)
    for r in range(replicas):
        system = pt.PTSystem(params | {"dt": dt}, T, gdot, np.random.default_rng(r))
        system._state[:] = (u0, d0)
        ends[r] = system.run(1, steps)["u"][0] + system._period[0]
    return ends


def test_one_exact_thermal_step_matches_fine_euler(pt_params):
    """One exact step of h = 1 inside a parabola with a moving driver (a = 0) has the mean and
    variance of 1000 Euler-Maruyama steps of 1e-3 (2000 replicas each). The variance test
    (two-sided F, 1e-4 false-failure chance) catches a factor 1.5 in the noise's variance."""
    T, gdot, u0, d0 = 0.001, 0.05, 0.45, 1.2  # centre k0 (u0 + d0) / (1 + k0) = 0.55
    base = pt_params | {"a": 0.0}
    exact = one_step_ends(base | {"integrator": "exact"}, T, gdot, 1.0, 1, 2000, u0, d0)
    euler = one_step_ends(base, T, gdot, 1e-3, 1000, 2000, u0, d0)
    se = np.sqrt(exact.var(ddof=1) / exact.size + euler.var(ddof=1) / euler.size)
    assert abs(exact.mean() - euler.mean()) < 4 * se + 2e-4  # 2e-4: Euler's O(dt) bias
    ratio = exact.var(ddof=1) / euler.var(ddof=1)
    lo, hi = stats.f.ppf([5e-5, 1 - 5e-5], exact.size - 1, euler.size - 1)
    assert lo < ratio < hi
    assert not lo < 1.5 * ratio < hi and not lo < ratio / 1.5 < hi, "the test must see a factor 1.5"


def hops(params, T, w, t_total, seed):
    """Cell changes of a particle at a fixed driver (gdot = 0, a = 0) over ``t_total``."""
    system = pt.PTSystem(params, T, 0.0, np.random.default_rng(seed))
    system._state[1] = w
    spb = max(1, round(1.0 / params["dt"]))
    out = system.run(round(t_total), spb)
    return int(np.abs(np.diff(out["n"])).sum())


def test_thermal_hop_rate_matches_fine_euler(pt_params):
    """At a fixed driver between two cells the particle hops over the cusp by activation; the
    exact stepper (dt = 1, Euler only at the cusp) and fine Euler (dt = 2e-3) hop at one rate.
    Counts sampled once per unit time: Poisson-like, compared within 4 sigma (1e-4 false
    failures); a rate off by 1.5 lies about 10 sigma away."""
    T, w, t_total = 0.06, 1.5, 20000.0
    base = pt_params | {"a": 0.0, "edge_dt": 2e-3}
    n_exact = hops(base | {"integrator": "exact", "dt": 1.0}, T, w, t_total, 1)
    n_euler = hops(base | {"dt": 2e-3}, T, w, t_total, 2)
    assert min(n_exact, n_euler) > 400
    assert abs(n_exact - n_euler) < 4 * np.sqrt(n_exact + n_euler)


def test_exact_force_balance_through_many_crossings(pt_params):
    """At T = 0, k0 <w - x> - (b gdot + <V'(x)>) = (Delta x - b gdot t) / t holds to rounding
    with steps of 1 that cross many cells (a = 20 throws the driver by periods)."""
    params = pt_params | {"a": 20.0, "eps": 1e-12, "dt": 1.0, "integrator": "exact"}
    gdot, spb = 1e-2, 10
    system = pt.PTSystem(params, 0.0, gdot, np.random.default_rng(5))
    out = system.run(3000, spb)
    x = np.concatenate(([0.0], out["n"] + out["u"]))
    predicted = (np.diff(x) - spb * params["b"] * gdot) / spb
    assert np.abs(np.diff(x)).max() > 10, "some block should see a large jump"
    np.testing.assert_allclose(out["spring"] - out["sigma"], predicted, atol=1e-9 * np.abs(x).max())


def test_exact_reproduces_euler_flow_point(pt_params):
    """At the Euler code's dt both integrators give one flow-curve point (a = 1, T = 0.01,
    gdot = 1e-2) within 3 combined standard errors."""
    params = pt_params | {"a": 1.0, "dt": 0.01}
    acc = accuracy(rel_err=0.004, t_max=1e8)
    res = {
        integrator: run_to_steady_state(pt.make_system(params | {"integrator": integrator}, 0.01, 1e-2, seed), acc)
        for integrator, seed in (("euler", 4), ("exact", 5))
    }
    diff = res["exact"].mean - res["euler"].mean
    assert abs(diff) < 3 * np.hypot(res["exact"].stderr, res["euler"].stderr)


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"potential": "smooth", "integrator": "exact"}, "integrator"),
        ({"integrator": "exact", "dt": 0.005, "edge_dt": 0.01}, "edge_dt"),
        ({"dt_rate_exponent": 1 / 3}, "dt_rate_exponent"),  # Euler's step is bounded by stability
    ],
)
def test_exact_stepping_refuses_what_it_cannot_do(pt_params, change, key):
    problems = pt.check_params(pt_params | change)
    assert [p[0] for p in problems] == [key]
    assert not pt.check_params(pt_params | {"integrator": "exact", "dt": 2.0, "dt_rate_exponent": 1 / 3})
