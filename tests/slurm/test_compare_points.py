"""The comparer that `make test-slurm` relies on: it passes identical runs and catches each kind of difference."""

import numpy as np
import pandas as pd
import pytest
from compare_points import differences, main


def write_point(results, stem, value, err, observable="sigma"):
    path = results / "points" / f"{stem}.parquet"
    path.parent.mkdir(parents=True, exist_ok=True)
    drive = "gdot" if observable == "sigma" else "sigma"
    row = {"observable": observable, observable: value, f"{observable}_err": err, drive: 0.5}
    pd.DataFrame([{**row, "wall_s": np.random.default_rng().random()}]).to_parquet(path)


@pytest.fixture
def runs(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for results in (a, b):
        write_point(results, "pt_cuspy/T=0/gdot=0.01", 0.5813, 0.0011)
        write_point(results, "pt_smooth/T=0.01/gdot=0.1", 0.2319, float("nan"))
        write_point(results, "ham_cuspy/T=0/sigma=0.5", 0.0169, 0.0008, observable="gdot")
    return a, b


def test_identical_runs_agree(runs, capsys):
    assert differences(*runs) == []
    assert main([str(r) for r in runs]) == 0
    assert "3 points" in capsys.readouterr().out


def test_one_ulp_is_a_difference(runs):
    a, b = runs
    write_point(b, "pt_cuspy/T=0/gdot=0.01", np.nextafter(0.5813, 1.0), 0.0011)
    (problem,) = differences(a, b)
    assert problem.startswith("points/pt_cuspy/T=0/gdot=0.01.parquet")
    assert main([str(a), str(b)]) == 1


def test_the_error_is_compared(runs):
    a, b = runs
    write_point(b, "pt_smooth/T=0.01/gdot=0.1", 0.2319, 0.0)
    assert len(differences(a, b)) == 1


def test_the_observable_of_each_model_is_compared(runs):
    a, b = runs
    write_point(b, "ham_cuspy/T=0/sigma=0.5", 0.0169, np.nextafter(0.0008, 0.0), observable="gdot")
    (problem,) = differences(a, b)
    assert "gdot, gdot_err" in problem


def test_a_missing_point_is_a_difference(runs):
    a, b = runs
    (b / "points" / "pt_cuspy" / "T=0" / "gdot=0.01.parquet").unlink()
    assert differences(a, b) == [f"points/pt_cuspy/T=0/gdot=0.01.parquet: only under {a}"]


def test_two_empty_runs_do_not_agree(tmp_path):
    assert len(differences(tmp_path / "a", tmp_path / "b")) == 2
