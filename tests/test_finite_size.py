"""The finite-size study: the extrapolation x(L) = x_inf + c / L recovers a known limit with
errors of the right size, and the `sizes` target plans every size's jobs and nothing else."""

import re
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import ROOT, snakemake_call
from yielding import config as ycfg
from yielding.analysis import finite_size as fs
from yielding.study import with_variants

SIZES = np.array([32.0, 64.0, 96.0, 128.0])
ERRORS = np.array([0.03, 0.02, 0.015, 0.012])
X_INF, C = 1.5, -6.0
REPLICAS = 4000
COVER_1SIGMA = 0.6827  # P(|N(0, 1)| <= 1)
# 4 binomial standard deviations of the 1-sigma coverage over REPLICAS: a false failure about
# once in 16000 runs. An error off by a factor 1.5 either way covers P(|N| <= 1.5) = 0.866 or
# P(|N| <= 1/1.5) = 0.495, both outside the band (asserted below): the test's power is ~1.
TOL = 4 * np.sqrt(COVER_1SIGMA * (1 - COVER_1SIGMA) / REPLICAS)


def _replicas(seed=1):
    rng = np.random.default_rng(seed)
    truth = X_INF + C / SIZES
    return [fs.with_check(SIZES, truth + ERRORS * rng.standard_normal(len(SIZES)), ERRORS) for _ in range(REPLICAS)]


def test_extrapolation_recovers_the_limit_and_its_error():
    """Over synthetic replicas with a known 1/L correction and normal errors: the pulls
    (x_inf - truth) / x_inf_err have mean 0 and 1-sigma coverage 0.683 within TOL, chi2
    averages its dof, and the check without the smallest L passes 95 % of the time."""
    for wrong in (1.5, 1 / 1.5):  # the band excludes an error off by 1.5 either way
        from scipy.stats import norm

        assert abs((2 * norm.cdf(wrong) - 1) - COVER_1SIGMA) > TOL
    fits = _replicas()
    pulls = np.array([(f["x_inf"] - X_INF) / f["x_inf_err"] for f in fits])
    assert abs(np.mean(np.abs(pulls) <= 1) - COVER_1SIGMA) < TOL
    assert abs(pulls.mean()) < 4 / np.sqrt(REPLICAS)
    c_pulls = np.array([(f["c"] - C) / f["c_err"] for f in fits])
    assert abs(np.mean(np.abs(c_pulls) <= 1) - COVER_1SIGMA) < TOL
    chi2 = np.array([f["chi2"] for f in fits])
    assert abs(chi2.mean() - 2) < 4 * np.sqrt(2 * 2 / REPLICAS)  # chi2 with 2 dof: variance 2 dof
    stable = np.mean([f["stable"] for f in fits])
    assert abs(stable - 0.9545) < 4 * np.sqrt(0.9545 * 0.0455 / REPLICAS)


def test_an_exact_curve_is_recovered_exactly_and_a_wrong_form_is_flagged():
    exact = fs.extrapolate(SIZES, X_INF + C / SIZES, ERRORS)
    assert exact["x_inf"] == pytest.approx(X_INF, abs=1e-12) and exact["chi2"] == pytest.approx(0, abs=1e-18)
    curved = fs.extrapolate(SIZES, X_INF + 300.0 / SIZES**2, ERRORS * 0.1)  # a 1/L^2 correction fitted as 1/L
    assert curved["p_value"] < 1e-3
    assert fs.extrapolate(SIZES, X_INF + 300.0 / SIZES**2, ERRORS * 0.1, omega=2.0)["chi2"] < 1e-12
    one = fs.extrapolate([64.0, np.nan], [1.0, 2.0], [0.1, 0.1])
    assert np.isnan(one["x_inf"]) and one["n"] == 1


def test_the_families_of_a_config_and_their_errors():
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "sizes.yaml").read_text()))
    found = fs.families(config)
    assert [L for _, L in found["ham_cuspy"]] == [32, 48, 64, 96]
    assert [L for _, L in found["epm_finite"]] == [32, 48, 64, 96] and set(found) == set(config["study"])
    for families, message in (
        ({"x": ["ham_cuspy", "nope"]}, "no such scene"),
        ({"x": ["ham_cuspy", "epm_finite"]}, "one lattice model"),
        ({"x": ["epm_finite", "epm_finite"]}, "one L"),
    ):
        bad = config | {"finite_size": {"omega": 1.0, "families": families}}
        with pytest.raises(ycfg.ConfigError, match=message):
            fs.families(bad)


def test_the_sizes_target_plans_every_size_and_nothing_else(snakemake_exe, tmp_path):
    """`snakemake -n sizes --configfile config/sizes.yaml`: every point of every family's
    scenes, their wisdom, flow curves and fits, the study's table; no figure, summary or
    accuracy study, and no scene outside the families."""
    path = ROOT / "config" / "sizes.yaml"
    config = ycfg.validate(yaml.safe_load(path.read_text()))
    cmd, env = snakemake_call(snakemake_exe, tmp_path, "-n", "sizes", "--configfile", str(path))
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    outputs = [p for line in re.findall(r"^\s+output: (.+)$", proc.stdout, flags=re.M) for p in line.split(", ")]
    res = config["results"]
    members = [scene for family in fs.families(config).values() for scene, _ in family]
    full = with_variants(config)
    expected = {f"{res}/points/{p.stem}.parquet" for s in members for p in ycfg.scene_points(full, s)}
    assert {o for o in outputs if o.startswith(f"{res}/points/")} == expected
    kinds = {o.removeprefix(f"{res}/").split("/")[0] for o in outputs}
    assert kinds == {"points", "states", "fftw", "flowcurves", "fits", "finite_size"}
    fitted = {o.split("/")[3] for o in outputs if o.startswith(f"{res}/fits/")}
    assert fitted == set(members)
    sizes = {full["scenes"][s]["params"]["L"] for s in members}
    assert {o for o in outputs if o.startswith(f"{res}/fftw/")} == {f"{res}/fftw/L={L}.wisdom" for L in sizes}


def _row(x_inf, err, c, theory, quantity="beta", omega=1.0, stable=True, p_value=0.5):
    return {
        "quantity": quantity,
        "x_inf": x_inf,
        "x_inf_err": err,
        "c": c,
        "omega": omega,
        "theory": theory,
        "stable": stable,
        "p_value": p_value,
    }


def test_the_answer_reads_the_trend_against_the_tolerance():
    """x = 1.5 - 6/L against the theory 1.5 lies within 10 % (0.15) exactly from L = 6 / 0.15 = 40;
    a limit 0.3 away misses by more than 2 errors of 0.05, not by 2 errors of 0.1; sigma_c is held
    to the verdict's absolute 0.005, not to 10 %."""
    near = _row(1.5, 0.01, -6.0, 1.5)
    ahead = fs.answer(near, 32.0, 1.5 - 6 / 32)
    assert ahead["answer"] == "approaches" and ahead["L_within"] == pytest.approx(40.0, rel=0.01)
    assert fs.answer(near, 128.0, 1.5 - 6 / 128)["answer"] == "within"
    assert fs.answer(_row(1.2, 0.05, -6.0, 1.5), 128.0, 1.15)["answer"] == "misses"
    assert fs.answer(_row(1.2, 0.1, -6.0, 1.5), 128.0, 1.15)["answer"] == "undecided"
    assert fs.answer(_row(1.2, 0.1, -6.0, float("nan")), 128.0, 1.15)["answer"] == "unknown"
    sigma_c = _row(0.80, 0.001, 0.5, 0.8095, quantity="sigma_c")
    assert fs.answer(sigma_c, 512.0, 0.801)["answer"] == "misses"  # 1.2 % off: within 10 %, not 0.005
    assert fs.answer(sigma_c | {"x_inf": 0.807}, 64.0, 0.815)["L_within"] == pytest.approx(0.5 / 0.0075, rel=0.01)
    assert not fs.answer(near | {"stable": False}, 128.0, 1.45)["form_ok"]
    assert not fs.answer(near | {"p_value": 0.001}, 128.0, 1.45)["form_ok"]


def test_a_rising_curves_sigma_c_is_not_judged_a_flat_ones_is():
    """The verdict judges sigma_c against the paper only for a flat T = 0 curve; so does the study."""
    L = np.array([32, 64, 128])
    sizes = pd.DataFrame(
        {
            "family": "f",
            "L": L,
            "sigma_c_T0": 0.81 - 0.1 / L,
            "sigma_c_T0_err": 1e-4,
            "paper_sigma_c": 0.8095,
            "T0_shape": "power_law",
        }
    )
    assert fs.extrapolations(sizes)["answer"].tolist() == ["not judged"]
    assert fs.extrapolations(sizes.assign(T0_shape="flat"))["answer"].tolist() == ["within"]
