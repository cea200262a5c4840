"""Error-bar calibration: the scatter ratio's law, and real models whose stated errors match the
scatter of independent replicas."""

import numpy as np
import pytest

from conftest import model_defaults
from yielding.calibration import calibrate, scatter_ratio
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
