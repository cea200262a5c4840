"""Thermal rounding of the yielding transition: models, steady states, fits and figures."""

import hashlib
import os
from pathlib import Path

__version__ = "0.1.0"


def _source_digest() -> str:
    """SHA-256 of every source file of this package, in path order."""
    digest = hashlib.sha256()
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        digest.update(path.read_bytes())
    return digest.hexdigest()


# Numba notices an edit to the file of a cached function but not to the functions it calls
# from other files; a cache folder per version of the sources means no compiled code outlives
# the source it came from (and no checkpoint is resumed by other code: yielding.checkpoint).
SOURCE_DIGEST = _source_digest()
os.environ.setdefault(
    "NUMBA_CACHE_DIR",
    str(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "yielding" / "numba" / SOURCE_DIGEST[:16]),
)
