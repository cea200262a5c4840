"""Where a measured table comes from: the provenance a benchmark or study writes beside it.

A table written by :func:`write_table` carries, besides :func:`yielding.io.provenance` (the
package's version, its whole-source digest, host, date), the git commit (``-dirty`` when the
work tree has changes), the command line, the load average and the source digest of each model
the table depends on (``depends``), both as they were when this module was imported (a script
imports it at its start; the host is shared and noisy). It is stored as Parquet key-value
metadata, not as columns: pandas keeps ``DataFrame.attrs`` under the key ``PANDAS_ATTRS``, so the
table's columns stay what the script computed and ``pd.read_parquet(path).attrs["provenance"]``
(or :func:`read_provenance`, without reading the table) gives it back.

A model's sources are derived from the package layout in one place, :func:`source_files`: its
module or package under ``models/`` (or any module of the package, ``steady`` or
``analysis.fits``), and every module of the package these import, transitively.
"""

import functools
import hashlib
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

from . import io, sources
from .imports import import_graph, module_path

PACKAGE = Path(__file__).resolve().parent
# At import, which a benchmark does at its start: the load, and the sources as its modules were loaded.
LOAD_AT_START = os.getloadavg()
_SOURCES = {path: path.read_bytes() for path in PACKAGE.rglob("*.py")}


@functools.cache
def _graph() -> dict[str, set[str]]:
    return import_graph(PACKAGE)


@functools.cache
def source_files(name: str) -> tuple[Path, ...]:
    """The source files a model (``"epm"``: ``models/epm/``) or a module of the package
    (``"steady"``, ``"analysis.fits"``) depends on: its own files (every module of a package) and
    those of the package's modules they import (:func:`yielding.imports.import_graph`),
    transitively; sorted."""
    if (PACKAGE / "models" / name).is_dir() or (PACKAGE / "models" / f"{name}.py").is_file():
        name = f"models.{name}"
    full, graph = f"{PACKAGE.name}.{name}", _graph()
    if full not in graph:
        raise KeyError(f"{name}: no such model or module of {PACKAGE.name}")
    package = module_path(full, PACKAGE).name == "__init__.py"
    todo = [m for m in graph if m == full or (package and m.startswith(f"{full}."))]
    seen: set[str] = set()
    while todo:
        module = todo.pop()
        if module not in seen:
            seen.add(module)
            todo += graph[module]
    return tuple(sorted(module_path(m, PACKAGE) for m in seen))


def source_digest(name: str) -> str:
    """SHA-256 (16 hex digits) of the files :func:`source_files` gives for ``name``, each by its
    path in the package and its bytes as they were when this module was imported."""
    sha = hashlib.sha256()
    for path in source_files(name):
        source = _SOURCES.setdefault(path, path.read_bytes())
        sha.update(str(path.relative_to(PACKAGE)).encode() + b"\0" + source)
    return sha.hexdigest()[:16]


@functools.cache
def commit() -> str:
    """The git HEAD of the package's work tree, ``-dirty`` appended when it has changes
    (untracked files included); ``unknown`` outside a git work tree."""

    def git(*args):
        return subprocess.run(["git", "-C", str(PACKAGE), *args], capture_output=True, text=True, check=True).stdout

    try:
        head = git("rev-parse", "HEAD").strip()
        return head + ("-dirty" if git("status", "--porcelain").strip() else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


commit()  # cached, as the package's digest: both as of the import
sources.digest()


def provenance(depends=()) -> dict:
    """The provenance of a table: :func:`yielding.io.provenance`, ``commit``, ``command``
    (``sys.argv``, shell-quoted), ``load_average`` (1, 5, 15 min, at this module's import) and
    ``sources``, the digest of each model or module in ``depends``."""
    return io.provenance() | {
        "commit": commit(),
        "command": shlex.join(sys.argv),
        "load_average": [round(x, 2) for x in LOAD_AT_START],
        "sources": {name: source_digest(name) for name in depends},
    }


def write_table(df, path, depends=()) -> Path:
    """Write the DataFrame ``df`` to ``path`` atomically (:func:`yielding.io.write_parquet`), its
    :func:`provenance` in the Parquet metadata (``df.attrs["provenance"]``); returns the path."""
    df = df.copy(deep=False)
    df.attrs = {**df.attrs, "provenance": provenance(depends)}
    return io.write_parquet(df, path)


def read_provenance(path) -> dict:
    """The provenance recorded in the Parquet file ``path``; empty if it has none."""
    import pyarrow.parquet as pq

    attrs = (pq.read_schema(path).metadata or {}).get(b"PANDAS_ATTRS")
    return json.loads(attrs).get("provenance", {}) if attrs else {}


def stale(recorded: dict) -> list[str]:
    """The names in a provenance's ``sources`` whose current :func:`source_digest` differs from
    the recorded one (a name no longer in the package counts as changed)."""
    changed = []
    for name, digest in recorded.get("sources", {}).items():
        try:
            current = source_digest(name)
        except KeyError:
            current = None
        if current != digest:
            changed.append(name)
    return changed


if __name__ == "__main__":  # python -m yielding.provenance NAME...: each name's source files
    for arg in sys.argv[1:]:
        print(arg, source_digest(arg), *(str(p.relative_to(PACKAGE)) for p in source_files(arg)))
