"""The package's own sources: their digest (which code made a result, which checkpoint may be
resumed) and the compiled code's cache, one folder per version of them.

Numba notices an edit to the file of a cached function but not to the functions it calls from
other files; a cache folder per digest means no compiled code outlives the source it came from.
Both are set up on first use, never at import: the digest when a result or a checkpoint asks
for it, the cache folder when the first function is compiled (``NUMBA_CACHE_DIR``, if set,
wins).
"""

import functools
import hashlib
import os
from pathlib import Path


@functools.cache
def digest() -> str:
    """SHA-256 of every source file of this package, in path order."""
    sha = hashlib.sha256()
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        sha.update(path.read_bytes())
    return sha.hexdigest()


def cache_home() -> Path:
    """Where this package caches what it measures or compiles: ``$XDG_CACHE_HOME/yielding``
    (``~/.cache/yielding`` if unset)."""
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "yielding"


@functools.cache
def cache_folder() -> Path:
    """``$NUMBA_CACHE_DIR``, else ``cache_home()/numba/DIGEST16``, made numba's cache folder for
    every function compiled from now on."""
    import numba.core.config  # here, so that reading the digest loads no compiler

    folder = os.environ.setdefault("NUMBA_CACHE_DIR", str(cache_home() / "numba" / digest()[:16]))
    numba.core.config.reload_config()
    return Path(folder)


def njit(*args, **kwargs):
    """``numba.njit``, its cache (``cache=True``) in :func:`cache_folder`."""
    import numba

    cache_folder()
    return numba.njit(*args, **kwargs)
