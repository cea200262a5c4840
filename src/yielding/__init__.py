"""Thermal rounding of the yielding transition: models, steady states, fits and figures."""

import hashlib
import os
from pathlib import Path

__version__ = "0.1.0"


def _numba_cache_dir() -> str:
    """A Numba cache folder per version of this package's sources.

    Numba notices an edit to the file of a cached function but not to the functions it
    calls from other files; keying the folder on a digest of every source file means no
    compiled code outlives the source it came from.
    """
    digest = hashlib.sha256()
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        digest.update(path.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    return str(base / "yielding" / "numba" / digest.hexdigest()[:16])


os.environ.setdefault("NUMBA_CACHE_DIR", _numba_cache_dir())
