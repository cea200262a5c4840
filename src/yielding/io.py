"""Result files: atomic Parquet writes, and the provenance every result carries."""

import datetime
import os
import platform
import sys
from pathlib import Path

import numba
import numpy as np
import pandas as pd

from . import __version__, sources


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


def write_parquet(df: pd.DataFrame, path) -> Path:
    """Write ``df`` to ``path`` atomically."""
    return atomic_write(path, lambda tmp: df.to_parquet(tmp, index=False))


def save_state(state: dict, path) -> Path:
    """Write a model's physical state (arrays and scalars) to ``path`` (``.npz``), atomically."""
    return atomic_write(path, lambda tmp: np.savez(tmp, **state), ".npz")


def write_bytes(data: bytes, path) -> Path:
    """Write ``data`` to ``path`` atomically."""
    return atomic_write(path, lambda tmp: tmp.write_bytes(data))


def load_state(path) -> dict:
    with np.load(path) as data:
        return {key: data[key] for key in data.files}


def read_parquets(paths) -> pd.DataFrame:
    return pd.concat([pd.read_parquet(p) for p in paths], ignore_index=True)
