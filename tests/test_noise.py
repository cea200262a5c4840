"""The heavy-tailed sampler and the per-point random streams."""

import numpy as np
import pytest
from scipy import stats

from yielding.noise import eta_h_survival, point_rng, sample_eta_h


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


def test_point_streams_are_reproducible_and_distinct():
    a = point_rng(7, "0.001", "0.01").random(5)
    assert np.array_equal(a, point_rng(7, "0.001", "0.01").random(5))
    assert not np.array_equal(a, point_rng(8, "0.001", "0.01").random(5))
    assert not np.array_equal(a, point_rng(7, "0.001", "0.02").random(5))
    assert not np.array_equal(a, point_rng(7, "0.01", "0.001").random(5))
