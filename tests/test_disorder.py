"""Quenched disorder: interval widths as a pure function of (key, site, interval)."""

import numpy as np
from scipy import stats

from yielding.disorder import initial_intervals, widths

KEY = np.uint64(12345)


def test_widths_are_uniform_on_one_to_two_and_reproducible():
    sites = np.repeat(np.arange(1000), 50)
    ks = np.tile(np.arange(-25, 25), 1000)
    w = widths(KEY, sites, ks)
    assert np.all((w >= 1.0) & (w < 2.0))
    assert stats.kstest(w - 1.0, "uniform").pvalue > 1e-3
    assert np.array_equal(w, widths(KEY, sites, ks))
    assert not np.array_equal(w, widths(np.uint64(12346), sites, ks))
    # neighbouring intervals and neighbouring sites are uncorrelated
    grid = w.reshape(1000, 50)
    assert abs(np.corrcoef(grid[:, :-1].ravel(), grid[:, 1:].ravel())[0, 1]) < 0.02
    assert abs(np.corrcoef(grid[:-1].ravel(), grid[1:].ravel())[0, 1]) < 0.02


def test_initial_interval_contains_the_origin():
    n = 5000
    el, er = np.empty(n), np.empty(n)
    initial_intervals(KEY, n, el, er)
    assert np.all((el <= 0.0) & (er > 0.0))
    np.testing.assert_allclose(er - el, widths(KEY, np.arange(n), np.zeros(n, np.int64)), rtol=0, atol=1e-15)
    assert stats.kstest(-el / (er - el), "uniform").pvalue > 1e-3
