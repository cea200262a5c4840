"""The fit records: each fit's result makes its record (a key the record does not declare, or a
declared one the fit lacks, fails), a record round-trips through a Parquet row, and the CI
run's fit tables have exactly their records' columns, then the provenance."""

import math

import numpy as np
import pandas as pd
import pytest
from synthetic import collapsing_curves, power_law_T0

from yielding.analysis.collapse_curves import select
from yielding.analysis.collapse_fit import fit_collapse
from yielding.analysis.collapse_measure import flow_collapse_fits
from yielding.analysis.fits import fit_t0
from yielding.analysis.johnson_samwer import fit_js_log, fit_js_regularised, js_log
from yielding.analysis.master_curve import fit_master_curve, master_y
from yielding.analysis.records import (
    BY_FIT,
    RECORDS,
    CollapseFit,
    FlowCollapseFit,
    JohnsonSamwerFit,
    MasterCurveFit,
    T0Fit,
    record_of,
)
from yielding.io import provenance, write_parquet

PROVENANCE = tuple(provenance())


@pytest.fixture(scope="module")
def records() -> list:
    """A record of each kind, made from its fit's own result on synthetic data."""
    rng = np.random.default_rng(3)
    cold = power_law_T0(rng)
    t0 = fit_t0(cold, n_boot=10)
    hot = collapsing_curves(rng, psi=0.75, inv_alpha=0.5, sigma_c=0.5, measured="sigma", n=10)
    collapse, _ = fit_collapse(select(hot), grid=7, n_boot=20, boot_grid=5, window_boot=3, theory=(0.75, 0.5))
    x = np.geomspace(0.01, 10.0, 12)
    y = master_y(x, 0.6, 2.0, 0.5, 0.5) * (1 + 0.01 * rng.standard_normal(12))
    master = fit_master_curve(x, y, 0.01 * y, 0.5)
    T, gdot = (a.ravel() for a in np.meshgrid([0.0, 0.002, 0.005, 0.01], [0.002, 0.008, 0.032]))
    sigma = js_log(T, gdot, 0.5, 0.4, 2.0, 30.0, 0.75, 0.5, 1.5)
    points = pd.DataFrame(
        {"T": T, "gdot": gdot, "sigma": sigma + 1e-4 * rng.standard_normal(len(T)), "sigma_err": 1e-4}
    )
    fit_T0 = pd.Series({"sigma_c": 0.5, "beta": 1.5, "A": 2.0, "gdot_max": 0.1})
    js = [fit_js_log(points, 0.5, 0.75, 0.5, 1.5), fit_js_regularised(points, fit_T0, 0.75, 0.5)]
    table = pd.concat([cold, hot], ignore_index=True)
    measures = flow_collapse_fits(table, t0["sigma_c"], 0.75, 0.5, [(1.0, 0.6)], [0.01, 0.2])
    return [
        T0Fit(**t0, scene="s"),
        CollapseFit(**collapse, selection="{}", scene="s"),
        MasterCurveFit("master_curve", **master, psi=0.75, sigma_c=0.5, scene="s"),
        *(JohnsonSamwerFit(**fit, gdot_levels="0.002,0.008,0.032", scene="s") for fit in js),
        *(FlowCollapseFit(**row, scene="s") for row in measures),
    ]


def _same(a, b) -> bool:
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_every_fit_makes_its_record_and_it_round_trips_through_parquet(records, tmp_path):
    assert {type(r) for r in records} == set(RECORDS)
    for i, record in enumerate(records):
        path = write_parquet(pd.DataFrame([{**record.to_row(), **provenance()}]), tmp_path / f"{i}.parquet")
        table = pd.read_parquet(path)
        assert tuple(table.columns) == record.columns() + PROVENANCE
        back = record_of(table.iloc[0])
        assert type(back) is type(record)
        assert all(_same(back.to_row()[k], v) for k, v in record.to_row().items()), record
        assert record.fit in type(record).FIT


def test_a_record_refuses_a_row_without_its_columns(records):
    row = records[0].to_row()
    del row["beta_boot_err"]
    with pytest.raises(KeyError):
        T0Fit.from_row(row)
    with pytest.raises(TypeError):
        T0Fit(**{**row, "beta_boot_error": 0.1})


def test_each_fit_name_has_one_record():
    assert len(BY_FIT) == sum(len(r.FIT) for r in RECORDS)


@pytest.mark.workflow
def test_the_ci_runs_fit_tables_have_their_records_columns(ci_run):
    tables = {p: pd.read_parquet(p) for p in sorted((ci_run / "fits").rglob("*.parquet"))}
    seen = set()
    for path, table in tables.items():
        if path.stem.endswith("_landscape"):
            continue
        kinds = {BY_FIT[f] for f in table["fit"]}
        assert len(kinds) == 1, path
        (record,) = kinds
        assert tuple(table.columns) == record.columns() + PROVENANCE, path
        seen.add(record)
    assert seen == set(RECORDS)
