"""The accuracy study: its variant scenes, its error measures against a known sigma_c, its
Pareto front, and its workflow target (which asks only for the study's jobs)."""

import copy

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import ROOT
from yielding import config as ycfg
from yielding import study
from yielding.analysis.fits import fit_t0
from yielding.analysis.flowcurve import flow_curve
from yielding.simulate import simulate_point

DEFAULT = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def with_study(entry: dict) -> dict:
    config = copy.deepcopy(DEFAULT)
    config["study"] = entry
    return ycfg.validate(config)


def test_each_variant_changes_its_one_knob_and_keeps_the_rest():
    config = with_study({"pt_cuspy": {"knobs": {"dt": [0.02], "rel_err": [0.01], "gdot_min": [1e-3]}}})
    base = config["scenes"]["pt_cuspy"]
    found = study.variants(config)
    assert sorted(found) == ["pt_cuspy__dt_0p02", "pt_cuspy__gdot_min_0p001", "pt_cuspy__rel_err_0p01"]
    dt, low, rel = (found[n]["scene"] for n in sorted(found))
    assert dt == base | {"params": base["params"] | {"dt": 0.02}}
    assert rel == base | {"accuracy": base["accuracy"] | {"rel_err": 0.01}}
    rates = ycfg.grid_values(base["gdot"])
    assert low == base | {"gdot": [g for g in rates if g >= 1e-3]} and len(low["gdot"]) == 5
    assert study.point_scene(found, "pt_cuspy__gdot_min_0p001") == "pt_cuspy"  # the same points
    assert study.point_scene(found, "pt_cuspy__dt_0p02") == "pt_cuspy__dt_0p02"


@pytest.mark.parametrize(
    "entry, words",
    [
        ({"pt_cuspy": {"knobs": {"dtt": [0.1]}}}, ["study.pt_cuspy.knobs.dtt[0] = 0.1", "not a knob", "t_max", "dt"]),
        ({"pt_cuspy": {"knobs": {"dt": [0.1, -1.0]}}}, ["study.pt_cuspy.knobs.dt[1] = -1.0", "(0, 10]"]),
        ({"pt_cuspy": {"knobs": {"gdot_min": [0.05]}}}, ["gdot_min[0] = 0.05", "leaves 1", "needs 4"]),
        ({"nope": {"knobs": {"dt": [0.1]}}}, ["study.nope", "no such scene"]),
        ({"pt_tau": {"knobs": {"dt": [0.1]}}}, ["study.pt_tau", "a theory entry"]),
        ({"pt_cuspy": {"knobs": {"dt": [0.1, 0.1]}}}, ["dt[1] = 0.1", "repeats"]),
        ({"pt_cuspy": {"knobs": {"dt": [0.05]}}}, ["dt[0] = 0.05", "the scene's own"]),
        ({"pt_cuspy": {"knobs": {"gdot_min": [1e-5]}}}, ["gdot_min[0] = 1e-05", "the scene's own"]),
    ],
)
def test_a_bad_study_entry_is_refused_with_its_key(entry, words):
    with pytest.raises(ycfg.ConfigError) as err:
        with_study(entry)
    for word in words:
        assert word in str(err.value)


def test_the_pareto_front_of_a_known_set():
    cost = [1.0, 2.0, 3.0, 4.0, 4.0, 5.0]
    error = [4.0, 1.0, 2.0, 0.5, 0.5, np.nan]
    # 3 is dominated by 2 (cheaper, smaller error); the two equal points dominate neither
    assert study.pareto(cost, error).tolist() == [True, True, False, True, True, False]


def quasi_static_curve(k0: float) -> pd.DataFrame:
    """T = 0, a = 0 cuspy PT points at low rates, with the exact stepper (exact at any dt)."""
    params = ycfg.model_defaults("pt") | {"potential": "cuspy", "k0": k0, "a": 0.0, "integrator": "exact", "dt": 1.0}
    acc = ycfg.accuracy(rel_err=2e-3, t_max=1e8)
    rows = [simulate_point("pt", params, 0.0, g, 1, acc)[0] for g in (2e-4, 4e-4, 8e-4, 1.6e-3)]
    return flow_curve(pd.DataFrame(rows).assign(scene="s"))


def test_sigma_c_error_is_the_distance_from_a_known_quasi_static_limit():
    """The study's sigma_c error where the answer is known: the quasi-static limit
    (2 + k0) / (2 (1 + k0)) of the cuspy potential at T = 0, a = 0. The scene (k0 = 0.5) is
    within 0.3 % of its limit (its rate correction); a variant at k0 = 0.2, measured against
    the scene's limit, is off by the two limits' distance, 0.100 (a relative measure: the
    absolute distance, 0.083, or a reference taken from the data fail)."""
    exact = {k0: (2 + k0) / (2 * (1 + k0)) for k0 in (0.5, 0.2)}
    rows = []
    for k0, knob in ((0.5, "default"), (0.2, "k0")):
        curve = quasi_static_curve(k0)
        rows.append(
            study.variant_row(
                {"base": "s", "knob": knob, "value": k0}, curve, fit_t0(curve), {}, {"psi": 0.75, "inv_alpha": 0.5}
            )
        )
    table = study.table(pd.DataFrame(rows), {"s": exact[0.5]}).set_index("knob")
    assert table.loc["default", "sigma_c_error"] < 3e-3
    expected = abs(exact[0.2] - exact[0.5]) / exact[0.5]
    assert abs(table.loc["k0", "sigma_c_error"] - expected) < 3e-3
    assert not table["reference"].any()  # the exact value is the reference, not a variant


def test_the_study_estimate_borrows_its_scenes_records_for_new_points_only():
    """`yielding estimate --study`: a variant with points of its own is predicted from its
    scene's records by the estimate's laws (here rel_err 0.003 -> 0.006: a quarter of the
    time), a lowest-rate variant (the scene's own points) not at all."""
    from yielding.cost import predict

    config = with_study({"pt_cuspy": {"knobs": {"rel_err": [0.006], "gdot_min": [1e-3]}}})
    rates = ycfg.grid_values(config["scenes"]["pt_cuspy"]["gdot"])
    recs = pd.DataFrame(
        {
            "scene": "pt_cuspy",
            "model": "pt",
            "T": 0.0,
            "gdot": rates,
            "wall_s": 8.0,
            "t_sim": 1e4,
            "stop_reason": "rel_err",
            "target_rel_err": 0.003,
            "observable": "sigma",
            "L": np.nan,
        }
    )
    scenes, borrowed = study.estimate_inputs(config, recs.assign(drive=recs["gdot"]))
    assert list(scenes["scenes"]) == ["pt_cuspy__rel_err_0p006"]
    pred = predict(scenes, borrowed)
    assert np.allclose(pred.loc[pred["T"] == 0, "seconds"], 2.0)
