"""The cost estimate: its scaling laws where they are exact, and its run length against real runs."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import model_defaults
from yielding import config as ycfg
from yielding import layout
from yielding.cli import main
from yielding.cost import load_records, makespan, predict
from yielding.io import write_parquet
from yielding.simulate import simulate_point

PT = {"potential": "cuspy", "integrator": "exact", "dt": 0.05, "dt_rate_exponent": 1 / 3}


def scene(temperatures, gdot, rel_err=0.02, t_max=1e6, model="pt", **params) -> dict:
    return ycfg.validate(
        {
            "scenes": {
                "s": {
                    "model": model,
                    "params": params,
                    "temperatures": temperatures,
                    "gdot": gdot,
                    "seed": 1,
                    "accuracy": {"rel_err": rel_err, "t_max": t_max},
                }
            },
            "figures": {},
        }
    )


def records(rows) -> pd.DataFrame:
    """Records of scene ``s``: (T, gdot, wall_s, t_sim, stop_reason, target_rel_err[, L])."""
    table = pd.DataFrame(
        rows, columns=["T", "gdot", "wall_s", "t_sim", "stop_reason", "target_rel_err", "L"][: len(rows[0])]
    )
    if "L" not in table:
        table["L"] = np.nan
    model = "pt" if table["L"].isna().all() else "epm"
    return table.assign(scene="s", model=model, drive=table["gdot"])


def one(config, recs, **kw) -> pd.Series:
    return predict(config, recs, **kw).iloc[0]


def test_along_a_power_law_the_estimate_is_the_power_law():
    """wall = 1 / gdot is a line in log-log: read exactly between the records and beyond them."""
    recs = records([(0, 1e-2, 100.0, 1e4, "t_max", 0.02), (0, 1e-1, 10.0, 1e3, "t_max", 0.02)])
    for g in (1e-2, 3e-2, 1e-3, 0.3):
        assert one(scene([0], [g]), recs)["seconds"] == pytest.approx(1.0 / g, rel=1e-9)


def test_beyond_the_records_one_slow_point_does_not_tilt_the_extension():
    """wall = 1/gdot at 1e-3 and 1e-1, ten times that at 1e-2 (a cold compile, say): beyond 1e-1
    the least-squares slope (-1 here) gives 1 at gdot = 1; the last segment's (-2) would give 0.1."""
    recs = records(
        [
            (0, 1e-3, 1000.0, 1e4, "t_max", 0.02),
            (0, 1e-2, 1000.0, 1e4, "t_max", 0.02),
            (0, 1e-1, 10.0, 1e3, "t_max", 0.02),
        ]
    )
    assert one(scene([0], [1.0]), recs)["seconds"] == pytest.approx(1.0)


def test_between_temperatures_the_estimate_is_linear_in_log_T_and_T0_reads_only_T0():
    recs = records(
        [
            (0.001, 1e-2, 1.0, 1e3, "t_max", 0.02),
            (0.01, 1e-2, 10.0, 1e3, "t_max", 0.02),
            (0, 1e-2, 77.0, 1e3, "t_max", 0.02),
        ]
    )
    assert one(scene([10**-2.5], [1e-2]), recs)["seconds"] == pytest.approx(10**0.5)
    assert one(scene([0], [1e-2]), recs)["seconds"] == pytest.approx(77.0)


def test_a_tighter_target_costs_its_square_and_a_larger_lattice_its_fft():
    """(0.02 / 0.01)^2 = 4 where the record met its target, 1 where it stopped at t_max; a lattice
    twice as wide costs 4 log(64) / log(32) = 4.8 times as much per step."""
    met = records([(0, 1e-2, 3.0, 1e3, "rel_err", 0.02)])
    capped = records([(0, 1e-2, 3.0, 1e3, "t_max", 0.02)])
    assert one(scene([0], [1e-2], rel_err=0.01), met)["seconds"] == pytest.approx(12.0)
    assert one(scene([0], [1e-2], rel_err=0.01), met)["t_sim"] == pytest.approx(4e3)
    assert one(scene([0], [1e-2], rel_err=0.01), capped)["seconds"] == pytest.approx(3.0)
    lattice = records([(0, 1e-2, 3.0, 1e3, "t_max", 0.02, 32)])
    config = scene([0], [1e-2], model="epm", L=64)
    assert one(config, lattice)["seconds"] == pytest.approx(3.0 * 4.8)


def test_half_the_step_costs_twice_as_much_for_the_same_run():
    recs = records([(0, 1e-2, 3.0, 1e3, "t_max", 0.02)]).assign(dt=0.1)
    assert one(scene([0], [1e-2], dt=0.05), recs)["seconds"] == pytest.approx(6.0)
    assert one(scene([0], [1e-2], dt=0.05), recs.drop(columns="dt"))["seconds"] == pytest.approx(3.0)


def test_a_run_predicted_past_t_max_is_cut_there_and_a_scene_without_records_gets_its_bound():
    recs = records([(0, 1e-2, 100.0, 1e4, "t_max", 0.02), (0, 1e-1, 10.0, 1e3, "t_max", 0.02)])
    cut = one(scene([0], [1e-4], t_max=2e4), recs)  # 1e6 predicted: cut at 2e4, wall in proportion
    assert (cut["basis"], cut["t_sim"], cut["seconds"]) == ("t_max", 2e4, pytest.approx(1e4 * 2e4 / 1e6))
    config = scene([0], [1e-2])
    none = one(config, recs.iloc[0:0])
    bound = ycfg.MODELS["pt"].estimated_seconds(config["scenes"]["s"]["params"], config["scenes"]["s"]["accuracy"])
    assert (none["basis"], none["seconds"]) == ("bound", bound)


def test_the_makespan_of_jobs_longest_first():
    """3, 3, 2, 2, 2 on two cores: 3+2+2 and 3+2, so 7 (an optimal schedule is 6: the greedy
    rule's known 4/3 - 1/(3m) bound, reached here)."""
    assert makespan([2, 3, 2, 3, 2], 2) == 7.0
    assert makespan([5.0], 4) == 5.0 and makespan([1.0] * 8, 8) == 1.0


def test_the_run_length_of_a_real_point_is_predicted_within_a_factor_2(tmp_path):
    """Records at rel_err 0.02 (gdot = 0.01, 0.1, T = 0.003) predict the run length of gdot =
    0.0316 at rel_err 0.01. Over seeds 1 to 4 the measured run is 1.33 to 1.49 times the
    prediction (the autocorrelation time a longer run resolves grows); without the (0.02 /
    0.01)^2 law it would be 5 to 6 times, with an exponent of 1, about 3. Seeded: deterministic."""
    params = model_defaults("pt") | PT
    for g in (0.01, 0.1):
        row, _ = simulate_point("pt", params, 0.003, g, 2, ycfg.accuracy(rel_err=0.02, min_eff=20))
        write_parquet(pd.DataFrame([row | {"scene": "s"}]), layout.point(tmp_path, "s", "0.003", "gdot", g))
    config = scene([0.003], [10**-1.5], rel_err=0.01, **PT) | {"figures": {}}
    predicted = one(config, load_records(tmp_path))
    row, _ = simulate_point("pt", params, 0.003, 10**-1.5, 2, ycfg.accuracy(rel_err=0.01, min_eff=20))
    assert predicted["basis"] == "record"
    assert 0.5 <= row["t_sim"] / predicted["t_sim"] <= 2.0
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(config))
    assert main(["estimate", str(tmp_path / "c.yaml"), "--results", str(tmp_path), "--cores", "1"]) == 0


def test_a_config_that_is_not_yaml_is_named(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenes: [unclosed")
    assert main(["estimate", str(bad), "--results", str(tmp_path)]) == 2
    assert f"{bad} is not valid YAML" in capsys.readouterr().err
    assert math.isfinite(makespan([], 2))


def test_another_machine_s_speed_is_the_ratio_of_its_kernels_times(tmp_path, monkeypatch, capsys):
    """Records made on host "there", whose calibration took half the seconds of this machine's for
    the PT exact kernel: this machine's predictions are twice the records' (read exactly off a
    single record); without "there"'s calibration, the speed is 1 and the output says why, as
    it says which points count their model's bound for want of a record."""
    import json
    import platform

    recs = records([(0, 1e-2, 5.0, 1e3, "t_max", 0.02)]).assign(host="there")
    config = scene([0], [1e-2], **PT)
    assert one(config, recs, speed={"s": 2.0})["seconds"] == pytest.approx(10.0)
    cache = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(config))
    row = recs.iloc[0].to_dict() | {"observable": "sigma", "sigma": 0.5, "steps": 1}
    write_parquet(pd.DataFrame([row]), layout.point(tmp_path / "run", "s", "0", "gdot", "0.01"))
    estimate = ["estimate", str(tmp_path / "c.yaml"), "--results", str(tmp_path / "run"), "--cores", "1"]
    (tmp_path / "none").mkdir()
    assert main(["estimate", str(tmp_path / "c.yaml"), "--results", str(tmp_path / "none")]) == 0
    assert capsys.readouterr().out.startswith("no records: upper bounds")  # the bound, said so first
    assert main(estimate) == 0
    out = capsys.readouterr().out
    assert "speed 1: no calibration" in out and "without a record" not in out
    for host, seconds in ((platform.node(), 2.0), ("there", 1.0)):
        path = cache / "yielding" / "kernels" / f"{host}.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"seconds": {"pt_exact": seconds, "pt_euler": 1.0, "hamiltonian": 1.0, "epm": 1.0}}))
    assert main(estimate) == 0
    out = capsys.readouterr().out
    assert "speeds from" in out and "wall time on 1 cores about 0.167 min" in out  # 10 s
