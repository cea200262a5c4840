"""Error-bar calibration: the scatter ratio's law, real models whose stated errors match the
scatter of independent replicas, and the pulls of a curve's divided differences."""

import numpy as np
import pytest
from scipy import stats

from conftest import model_defaults
from yielding.calibration import calibrate, difference_pulls, null_ratios, pull_ratio, scatter_ratio
from yielding.cli import main
from yielding.config import accuracy


def test_the_ratios_interval_covers_honest_errors_at_its_level():
    """Replicas drawn with the error they state: the 95 % interval of the scatter ratio holds 1
    in 95 % of 2000 data sets of 16 (binomial standard error 0.5 %; band 93.5 to 96.5 %), the
    ratio's median is 1 within 3 %; errors stated 1.5 times too small put it at 1.5."""
    rng = np.random.default_rng(0)
    err = np.full(16, 0.2)
    hits, ratios, small = [], [], []
    for _ in range(2000):
        r = scatter_ratio(3.0 + err * rng.standard_normal(16), err)
        hits.append(r["ratio_low"] <= 1.0 <= r["ratio_high"])
        ratios.append(r["ratio"])
        small.append(scatter_ratio(3.0 + 1.5 * err * rng.standard_normal(16), err)["ratio"])
    assert 0.935 <= np.mean(hits) <= 0.965
    assert np.median(ratios) == pytest.approx(1.0, abs=0.03)
    assert np.median(small) == pytest.approx(1.5, abs=0.06)


def test_the_chi2_of_honest_replicas_is_one():
    rng = np.random.default_rng(1)
    err = rng.uniform(0.5, 1.5, 4000)
    assert scatter_ratio(err * rng.standard_normal(4000), err)["chi2_dof"] == pytest.approx(1.0, abs=0.07)


# Real models, at points where the calibration finds the errors honest: `yielding
# calibrate-errors pt potential=cuspy T=0.01 gdot=0.03 rel_err=0.01 t_max=1e5 --replicas 32`
# gives 1.0, and `... epm L=32 T=0.01 gdot=0.01 rel_err=0.005 ...` 1.22 [0.98, 1.62]. With 32
# replicas the ratio of honest errors lies in [0.65, 1.45] with probability 99 % (the chi2 law
# of the replicas' variance, 31 degrees of freedom): a false failure rate of 1 % per point (2 %
# where the true ratio is 1.2); errors halved give a ratio of 2 or more, outside in 99.9 %.
POINTS = {
    "pt": ({"potential": "cuspy"}, 0.01, 0.03, accuracy(rel_err=0.01, t_max=1e5)),
    "epm": ({"L": 32}, 0.01, 0.01, accuracy(rel_err=0.005, t_max=1e5)),
}


@pytest.mark.parametrize("model", sorted(POINTS))
def test_stated_errors_match_the_scatter_of_replicas(model):
    params, T, drive, accuracy = POINTS[model]
    summary, runs = calibrate(model, model_defaults(model) | params, T, drive, range(1, 33), accuracy)
    assert runs["stop_reason"].isin(["rel_err", "abs_err"]).all()
    assert 0.65 <= summary["ratio"] <= 1.45, summary


def test_the_command_writes_its_summary(tmp_path, capsys):
    out = tmp_path / "cal.parquet"
    args = ["calibrate-errors", "pt", "T=0.01", "gdot=0.1", "rel_err=0.02", "--replicas", "4", "--out", str(out)]
    assert main(args) == 0
    assert "ratio" in capsys.readouterr().out and out.stat().st_size > 0
    assert main([*args[:-4], "--replicas", "2", "--out", str(out)]) == 2


def test_divided_differences_vanish_on_polynomials_of_lower_degree():
    """The order-k divided difference of x^k is 1 and of any lower power 0, at any spacing."""
    x = np.cumsum(np.random.default_rng(2).uniform(0.1, 1.0, 9))
    err = np.full(9, 1.0)
    for k in (3, 5):
        norm = difference_pulls(x, x**k, err, k)  # 1 / |c| in each window
        for p in range(k):
            assert np.allclose(difference_pulls(x, x**p, err, k) / norm, 0.0, atol=1e-6)
        c = np.array([1.0 / np.prod([x[j] - x[m] for m in range(k + 1) if m != j]) for j in range(k + 1)])
        assert norm[0] == pytest.approx(1.0 / np.sqrt(np.sum(c**2)))
    assert difference_pulls(x[:3], x[:3], err[:3], 3).size == 0


def test_the_null_law_of_one_window_per_curve_is_chi2():
    """Curves of k + 1 points give one pull each, independent: M ratio^2 ~ chi2(M)."""
    rng = np.random.default_rng(3)
    curves = [(np.sort(rng.uniform(0, 1, 6)), rng.uniform(0.5, 2.0, 6)) for _ in range(20)]
    law = null_ratios(curves, 5, draws=4000, seed=4) ** 2 * 20
    assert np.quantile(law, [0.05, 0.5, 0.95]) == pytest.approx(stats.chi2.ppf([0.05, 0.5, 0.95], 20), rel=0.05)


def test_pulls_of_a_smooth_curve_measure_the_scale_of_its_errors():
    """40 curves of 13 points on exp(x) with stated errors e: honest errors lie inside the null
    law's central 99.8 % (a false failure in 1 in 500 data sets); errors stated 1.5 times too
    small or too large fall outside it (the law at 280 overlapping pulls: 0.81 to 1.20)."""
    rng = np.random.default_rng(5)
    x = np.linspace(0.0, 1.0, 13)
    e = np.full(13, 0.01)
    low, high = np.quantile(null_ratios([(x, e)] * 40, 6, draws=2000, seed=6), [0.001, 0.999])

    def ratio(scale):
        return pull_ratio(
            np.concatenate([difference_pulls(x, np.exp(x) + scale * rng.normal(0, e), e, 6) for _ in range(40)])
        )

    assert low <= ratio(1.0) <= high
    assert not low <= ratio(1.5) <= high
    assert not low <= ratio(1 / 1.5) <= high
