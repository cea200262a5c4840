"""The heavy-tailed sampler and the per-point random streams."""

import numpy as np
import pytest
from scipy import stats

from yielding.noise import eta_h_survival, point_rng, sample_eta_h, sample_stable, stable_scale


@pytest.mark.parametrize("eps", [1e-3, 1e-9, 1e-12])
def test_eta_h_follows_its_exact_law(eps):
    """|eta_H| has P(|eta_H| > y) = (1/(1+y) - eps)^(1/H): a KS test against that CDF."""
    H = 2 / 3
    eta = sample_eta_h(np.random.default_rng(1), 200_000, H, eps)
    assert np.all(np.isfinite(eta))
    mag = np.abs(eta)
    mag = mag[mag > 1e-3]  # the law is exact for y > eps
    p_above = eta_h_survival(1e-3, H, eps)
    cdf = lambda y: 1.0 - eta_h_survival(y, H, eps) / p_above  # noqa: E731
    assert stats.kstest(mag, cdf).pvalue > 1e-3


def test_eta_h_tail_exponent_is_one_over_H():
    """Hill estimator of the tail index on the largest 1% of |eta_H|: 1/H within 5 %."""
    H = 2 / 3
    mag = np.sort(np.abs(sample_eta_h(np.random.default_rng(2), 1_000_000, H, 1e-12)))
    k = 10_000
    hill = 1.0 / np.mean(np.log(mag[-k:] / mag[-k - 1]))
    assert hill == pytest.approx(1.0 / H, rel=0.05)


def test_eta_h_cutoff_is_where_eps_puts_it():
    """|eta_H| <= 1/eps - 1, and the fraction within 1 % of the cut-off is the exact one."""
    H, eps = 2 / 3, 1e-2
    n = 1_000_000
    mag = np.abs(sample_eta_h(np.random.default_rng(3), n, H, eps))
    cut = 1.0 / eps - 1.0
    assert mag.max() <= cut
    y = 0.99 * cut
    expected = eta_h_survival(y, H, eps) * n
    observed = np.count_nonzero(mag > y)
    assert abs(observed - expected) < 5 * np.sqrt(expected)


def test_eta_h_is_symmetric():
    eta = sample_eta_h(np.random.default_rng(4), 100_000, 2 / 3, 1e-9)
    assert stats.binomtest(int(np.count_nonzero(eta > 0)), len(eta)).pvalue > 1e-3


def test_stable_draws_follow_scipy_s_stable_law():
    """The jump law (noise_law: stable) against scipy's independent implementation of the
    symmetric stable law of index 1/H at the scale stable_scale(H): the fraction below each
    of seven points within 4 binomial standard errors (false failure about 4e-4); a scale
    off by 5 % moves the fractions at y = +-3 by 18 standard errors."""
    H, n = 2 / 3, 400_000
    x = sample_stable(np.random.default_rng(5), n, H)
    points = np.array([-20.0, -3.0, -1.0, 0.3, 1.0, 3.0, 20.0])
    p = stats.levy_stable.cdf(points, 1.0 / H, 0.0, scale=stable_scale(H))
    observed = (x[:, None] < points).mean(axis=0)
    np.testing.assert_array_less(np.abs(observed - p), 4 * np.sqrt(p * (1 - p) / n))


@pytest.mark.parametrize("H", [0.6, 2 / 3, 0.9])
def test_stable_tail_is_eta_h_s(H):
    """P(|X| > y) y^(1/H) -> 1, eta_H's tail constant at eps -> 0: at y = 200 the count of
    2e6 draws beyond y matches 2e6 y^(-1/H) (the stable law's next term, of order
    y^(-1/H), is below 1 %) within 4 Poisson standard errors; a scale off by a factor
    1.5 changes the count by 1.5^(1/H) >= 1.57."""
    n, y = 2_000_000, 200.0
    mag = np.abs(sample_stable(np.random.default_rng(6), n, H))
    expected = n * y ** (-1.0 / H)
    assert abs(np.count_nonzero(mag > y) - expected) < 4 * np.sqrt(expected) + 0.01 * expected


def test_sums_of_stable_draws_keep_their_law_and_sums_of_eta_h_do_not():
    """What makes the default dt-free: the sum of 8 draws over 8^H has the law of one draw
    (two-sample KS, p > 1e-3: false failure 1e-3). The paper's eta_H drawn per step fails the
    same test (its sums' median is 0.62 times the limit's, and their shape differs): the test
    has the power to see it."""
    H, n, m = 2 / 3, 100_000, 8
    rng = np.random.default_rng(7)
    one = sample_stable(rng, n, H)
    summed = sample_stable(rng, n * m, H).reshape(n, m).sum(axis=1) / m**H
    assert stats.ks_2samp(one, summed).pvalue > 1e-3
    eta = sample_eta_h(rng, n * m, H, 1e-9).reshape(n, m).sum(axis=1) / m**H
    assert stats.ks_2samp(one, eta).pvalue < 1e-10
    unit = lambda v: v / np.median(np.abs(v))  # noqa: E731
    assert stats.ks_2samp(unit(one), unit(eta)).pvalue < 1e-10  # the shape, not only the scale


def test_point_streams_are_reproducible_and_distinct():
    a = point_rng(7, "0.001", "0.01").random(5)
    assert np.array_equal(a, point_rng(7, "0.001", "0.01").random(5))
    assert not np.array_equal(a, point_rng(8, "0.001", "0.01").random(5))
    assert not np.array_equal(a, point_rng(7, "0.001", "0.02").random(5))
    assert not np.array_equal(a, point_rng(7, "0.01", "0.001").random(5))
