"""Physics of the Prandtl-Tomlinson kernel: Boltzmann statistics, the quasi-static limit,
the force balance behind the stress estimator, and which effects draw random numbers."""

import math

import numpy as np
import pytest
from scipy import integrate, special, stats

from yielding.config import accuracy
from yielding.models import pt, pt_steppers
from yielding.noise import fill_eta_h, fill_stable
from yielding.steady import run_to_steady_state


def boltzmann_chi2(x, params, w, T, edges):
    """Chi-square statistic and dof of a histogram of x against exp(-[V(x) + k0 (w - x)^2 / 2] / T)."""

    def density(y):
        return np.exp(-(pt.potential_energy(y, params["potential"]) + 0.5 * params["k0"] * (w - y) ** 2) / T)

    lo, hi = edges[0] - 20.0, edges[-1] + 20.0
    z = integrate.quad(density, lo, hi, points=np.arange(np.ceil(lo), hi), limit=500)[0]
    inner = [integrate.quad(density, a, b)[0] / z for a, b in zip(edges[:-1], edges[1:], strict=True)]
    probs = np.array(
        [integrate.quad(density, lo, edges[0])[0] / z, *inner, integrate.quad(density, edges[-1], hi)[0] / z]
    )
    counts = np.histogram(x, bins=np.concatenate(([-np.inf], edges, [np.inf])))[0]
    expected = probs * len(x)
    keep = expected > 5
    chi2 = float(np.sum((counts[keep] - expected[keep]) ** 2 / expected[keep]))
    return chi2, int(keep.sum()) - 1


@pytest.mark.parametrize("potential", ["cuspy", "smooth", "omega"])
def test_boltzmann_distribution_at_fixed_driver(pt_params, potential):
    """w fixed (a = 0, gdot = 0), T > 0: x samples exp(-U/T) with U = V(x) + k0 (w - x)^2 / 2.

    Samples are 10 time units apart (relaxation time ~1), so they are nearly independent;
    the same samples judged against the density at T/2 (the law a noise amplitude of sqrt(T)
    instead of sqrt(2T) would give) must be rejected, which shows the test has the power.
    """
    T, w = 0.1, 0.3
    params = {**pt_params, "potential": potential, "a": 0.0, "dt": 0.005}
    system = pt.PTSystem(params, T, 0.0, np.random.default_rng(11))
    system._state[1] = w  # d = w - x with x = 0
    system.run(1, 2000)
    out = system.run(20000, 2000)
    x = out["n"] + out["u"]
    assert np.allclose(x + out["d"], w, atol=1e-9), "the driver must not move when gdot = 0"
    edges = np.linspace(np.quantile(x, 0.005), np.quantile(x, 0.995), 41)
    chi2, dof = boltzmann_chi2(x, params, w, T, edges)
    assert stats.chi2.sf(chi2, dof) > 1e-3, f"chi2 = {chi2:.1f} for {dof} dof"
    chi2_wrong, dof_wrong = boltzmann_chi2(x, params, w, T / 2, edges)
    assert stats.chi2.sf(chi2_wrong, dof_wrong) < 1e-10


@pytest.mark.parametrize(("integrator", "dt", "tol"), [("euler", 0.01, 1e-4), ("exact", 5.0, 1e-5)])
def test_quasistatic_stick_slip_stress(pt_params, integrator, dt, tol):
    """T = 0, a = 0, cuspy, gdot -> 0: sigma -> (2 + k0) / (2 (1 + k0)).

    In steady state sigma ramps linearly from 1/(1 + k0) to 1 between slips. At finite gdot
    the particle lags the quasi-static path by O(gdot) (a linear relaxation), so the two
    runs, averaged over whole periods after a warm-up, are extrapolated linearly to gdot = 0.
    The exact stepper holds it with steps of 5 time units (Euler's stability limit is 1.33).
    """
    k0 = pt_params["k0"]
    exact = (2 + k0) / (2 * (1 + k0))
    params = {**pt_params, "a": 0.0, "dt": dt, "integrator": integrator}
    sig = {}
    for gdot in (2e-4, 1e-4):
        period = round(1.0 / (gdot * params["dt"]))
        system = pt.PTSystem(params, 0.0, gdot, np.random.default_rng(0))
        system.run(4, period)
        sig[gdot] = system.run(5, period)["sigma"].mean()
    extrapolated = 2 * sig[1e-4] - sig[2e-4]
    assert abs(sig[1e-4] - exact) < 1e-3
    assert abs(extrapolated - exact) < tol


def test_force_balance_identity_holds_step_by_step(pt_params):
    """At T = 0: k0 <w - x> - (b gdot + <V'(x)>) = (Delta x - N b gdot dt) / (N dt) exactly,
    however far the heavy-tailed jumps throw the particle."""
    params = {**pt_params, "a": 20.0, "eps": 1e-12}
    system = pt.PTSystem(params, 0.0, 1e-2, np.random.default_rng(5))
    x0 = system._period[0] + system._state[0]
    out = system.run(300, 1000)
    x = out["n"] + out["u"]
    dx = np.diff(np.concatenate(([x0], x)))
    drift = params["b"] * 1e-2 * params["dt"]
    predicted = (dx - 1000 * drift) / (1000 * params["dt"])
    assert np.abs(dx).max() > 10, "some block should see a large jump"
    np.testing.assert_allclose(out["spring"] - out["sigma"], predicted, rtol=1e-9, atol=1e-9 * np.abs(x).max())


def test_both_stress_estimators_agree(pt_params):
    """With finite-variance noise only (a = 0, T > 0) both estimators converge to the same mean."""
    params = {**pt_params, "a": 0.0}
    system = pt.PTSystem(params, 0.02, 0.05, np.random.default_rng(2))
    system.run(10, 10000)
    out = system.run(400, 10000)
    diff = out["spring"] - out["sigma"]
    assert abs(diff.mean()) < 4 * diff.std() / np.sqrt(len(diff)) + 1e-4


@pytest.mark.parametrize(
    ("T", "a", "law"),
    [(0.0, 0.0, "stable"), (0.0, 1.0, "stable"), (0.01, 0.0, "stable"), (0.01, 1.0, "stable"), (0.01, 1.0, "eta_h")],
)
def test_disabled_effects_draw_nothing(pt_params, T, a, law):
    """The stream advances by exactly the draws the enabled effects need, nothing more."""
    params = {**pt_params, "a": a, "noise_law": law}
    n_blocks, spb = 7, 5000  # 35000 steps: more than one chunk of mechanical noise
    rng = np.random.default_rng(3)
    pt.PTSystem(params, T, 1e-2, rng).run(n_blocks, spb)
    ref = np.random.default_rng(3)
    steps = n_blocks * spb
    per_call = min(max(1, pt.CHUNK_STEPS // spb), n_blocks) * spb
    for first in range(0, steps, per_call):
        size = min(per_call, steps - first)
        if a > 0 and law == "stable":
            fill_stable(ref, np.empty(size), params["H"], np.empty((2, size)))
        elif a > 0:
            fill_eta_h(ref, np.empty(size), params["H"], params["eps"], np.empty(size))
        if T > 0:
            ref.standard_normal(size)
    assert rng.bit_generator.state == ref.bit_generator.state


def test_long_run_keeps_position_exact(pt_params):
    """Positions are an integer period count plus a fraction: after 1e6 periods of travel the
    fraction is still in [0, 1) and x = n + u moves by whole periods."""
    params = {**pt_params, "a": 0.0, "dt": 0.05}
    system = pt.PTSystem(params, 0.0, 10.0, np.random.default_rng(0))
    system._state[1] = 2.0e6  # a driver 1e6 periods ahead pulls the particle along
    out = system.run(100, 1000)
    assert out["n"][-1] > 1_000_000
    assert np.all((out["u"] >= 0) & (out["u"] < 1))


@pytest.mark.parametrize("omega", [1.0, 1.5, 2.0, 3.0])
def test_generic_force_has_zero_mean_and_its_exponent(omega):
    """The compiled force of ``potential: omega`` (what the kernel steps with) has zero mean
    over a period, with c_omega from its closed form (Gamma functions), not from the
    code's prefactor; and near its yield point x = 0 it rises from -1 as |x|^omega."""
    c_omega = 2 ** (omega / 2) * special.gamma(omega / 2 + 0.5) / (math.sqrt(math.pi) * special.gamma(omega / 2 + 1))
    assert pt.omega_prefactor(omega) == pytest.approx(2 ** (omega / 2) / c_omega, rel=1e-12)
    a_omega = pt.omega_prefactor(omega)

    def force(u):
        return pt_steppers.force(u, pt_steppers.OMEGA, omega, a_omega)

    assert integrate.quad(force, 0.0, 1.0, limit=200)[0] == pytest.approx(0.0, abs=1e-10)
    u = np.array([1e-4, 1e-3])
    rise = np.array([force(v) for v in u]) + 1.0
    assert np.log(rise[1] / rise[0]) / np.log(10.0) == pytest.approx(omega, rel=1e-5)
    grid = np.linspace(0.0, 0.999, 1000)
    np.testing.assert_allclose([force(v) for v in grid], pt.minus_dV(grid, "omega", omega), atol=1e-13)


def test_smooth_force_is_the_sine():
    grid = np.linspace(0.0, 1.0, 10001)[:-1]
    np.testing.assert_allclose(
        [pt_steppers.force(v, pt_steppers.SMOOTH, 0.0, 0.0) for v in grid],
        np.sin(2 * np.pi * grid),
        atol=1e-15,
    )


def test_the_stable_jump_law_makes_sigma_independent_of_dt(pt_params):
    """The default jump law keeps its law under sums, so the flow curve does not move with
    dt: smooth potential, T = 0, gdot = 0.1, dt = 0.02 and 0.2 agree within 4 combined
    standard errors (false failure below 1e-4 with honest errors). The paper's eta_H drawn
    each step, run the same way, moves by about 0.05 (15 errors): the test sees a drift of
    that kind. Measured with rel_err 0.008: 0.3282 and 0.3313 (stable), 0.3684 and 0.4161
    (eta_h)."""

    def sigma(law, dt):
        params = {**pt_params, "potential": "smooth", "dt": dt, "noise_law": law}
        res = run_to_steady_state(pt.make_system(params, 0.0, 0.1, 1), accuracy(rel_err=0.01, t_max=1e8))
        return res.mean, res.stderr

    def z(law):
        (m1, e1), (m2, e2) = sigma(law, 0.02), sigma(law, 0.2)
        return (m2 - m1) / math.hypot(e1, e2)

    assert abs(z("stable")) < 4.0
    assert z("eta_h") > 6.0
