"""Result files: atomic Parquet writes, and the provenance every result carries.

A simulation job writes one record (:func:`write_record`) through pyarrow alone: pandas, the
largest import of a job's start-up, is imported only by the functions that read or write tables.
"""

import datetime
import io
import json
import os
import platform
import sys
from pathlib import Path

import numba
import numpy as np
import pyarrow as pa
import pyarrow.json
import pyarrow.parquet

from . import __version__, sources

ARROW_TYPES = {bool: pa.bool_(), int: pa.int64(), float: pa.float64(), str: pa.large_string(), type(None): pa.null()}


def provenance() -> dict:
    """Versions and origin of a result."""
    return {
        "yielding_version": __version__,
        "yielding_source": sources.digest()[:16],  # digest of the package's sources: which code made it
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "numba": numba.__version__,
        "host": platform.node(),
        "created_utc": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }


def atomic_write(path, write, suffix: str = "") -> Path:
    """``write(tmp)`` to a temporary file beside ``path`` (its name ending in ``suffix``, for
    writers that choose the format by it), then rename it to ``path``: a reader sees the old
    file, the whole new one, or none, and a failed write leaves no temporary file. The one
    atomic writer of the package."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp{suffix}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_parquet(df, path) -> Path:
    """Write the DataFrame ``df`` to ``path`` atomically."""
    return atomic_write(path, lambda tmp: df.to_parquet(tmp, index=False))


def record_table(row: dict) -> pa.Table:
    """A one-row table of ``row``, whose values are Python scalars (bool, int, float, str,
    None; NumPy scalars by their ``item()``), each column typed by its value. Built by pyarrow's
    JSON reader, whose float parsing round-trips exactly, since ``pa.array`` imports pandas."""
    row = {k: v.item() if isinstance(v, np.generic) else v for k, v in row.items()}
    odd = [f"{k}={v!r}" for k, v in row.items() if type(v) not in ARROW_TYPES]
    if odd:
        raise TypeError(f"record: {', '.join(odd)} is not a bool, int, float, str or None")
    schema = pa.schema([(k, ARROW_TYPES[type(v)]) for k, v in row.items()])
    options = pa.json.ParseOptions(explicit_schema=schema)
    return pa.json.read_json(io.BytesIO(json.dumps(row).encode()), parse_options=options)


def write_record(row: dict, path) -> Path:
    """Write the one-row table of ``row`` (:func:`record_table`) to ``path`` atomically."""
    table = record_table(row)
    return atomic_write(path, lambda tmp: pa.parquet.write_table(table, tmp))


def save_state(state: dict, path) -> Path:
    """Write a model's physical state (arrays and scalars) to ``path`` (``.npz``), atomically."""
    return atomic_write(path, lambda tmp: np.savez(tmp, **state), ".npz")


def write_bytes(data: bytes, path) -> Path:
    """Write ``data`` to ``path`` atomically."""
    return atomic_write(path, lambda tmp: tmp.write_bytes(data))


def load_state(path) -> dict:
    with np.load(path) as data:
        return {key: data[key] for key in data.files}


def read_parquets(paths):
    """The DataFrame of the Parquet files ``paths``, one after another."""
    import pandas as pd

    return pd.concat([pd.read_parquet(p) for p in paths], ignore_index=True)
