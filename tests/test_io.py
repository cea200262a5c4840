"""Result files: a point's record, written without pandas, reads back as the table pandas
writes of the same row, type for type and bit for bit; and a simulation job's process never
imports pandas (half a second of its start-up)."""

import subprocess
import sys

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from yielding.io import write_record


def row_of_every_kind() -> dict:
    rng = np.random.default_rng(7)
    doubles = np.concatenate([rng.random(40), rng.standard_normal(40) * 1e-310, np.exp(rng.uniform(-700, 700, 40))])
    row = {f"x{i}": float(v) for i, v in enumerate(doubles)}
    row |= {"nan": float("nan"), "inf": -float("inf"), "zero": -0.0, "big": 2**62, "flag": True, "none": None}
    row |= {"np_float": np.float64(0.1), "np_int": np.int64(-3), "np_bool": np.bool_(False), "text": "σ_c ± 1e-3"}
    return row


def test_a_record_reads_back_as_the_table_pandas_writes(tmp_path):
    row = row_of_every_kind()
    table = pq.read_table(write_record(row, tmp_path / "point.parquet"))
    reference = pa.Table.from_pandas(pd.DataFrame([row]), preserve_index=False)
    assert table.schema.remove_metadata() == reference.schema.remove_metadata()
    for name in table.column_names:
        got, want = (
            table.column(name).to_numpy(zero_copy_only=False),
            reference.column(name).to_numpy(zero_copy_only=False),
        )
        if got.dtype.kind == "f":  # bit for bit: the same NaN, the sign of zero, every subnormal
            assert got.view(np.int64)[0] == want.view(np.int64)[0], name
        else:
            assert got[0] == want[0], name


def test_a_value_a_record_cannot_hold_is_refused_by_its_key(tmp_path):
    with pytest.raises(TypeError, match=r"trace=\[1\.0, 2\.0\]"):
        write_record({"sigma": 0.5, "trace": [1.0, 2.0]}, tmp_path / "point.parquet")
    assert not list(tmp_path.iterdir())


def test_a_simulation_job_imports_no_pandas(tmp_path):
    out = tmp_path / "point.parquet"
    argv = ["yielding", "simulate", "pt", "T=0.01", "gdot=0.01", "t_max=10", "--out", str(out)]
    script = (
        "import runpy, sys\n"
        f"sys.argv = {argv!r}\n"
        "try:\n    runpy.run_module('yielding', run_name='__main__')\n"
        "except SystemExit as exit:\n    assert exit.code == 0, exit.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] == 'pandas'))\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"
    assert pq.read_table(out).num_rows == 1
