"""The sources' digest and the compiled code's cache: set up on first use, never at import, and
one cache folder per version of the sources."""

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import yielding


def _run(code: str, **env) -> dict:
    environ = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"} | env
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=environ)
    return json.loads(out.stdout)


def test_importing_the_package_and_its_config_sets_nothing_up():
    code = (
        "import json, os, yielding, yielding.config, yielding.steady, yielding.sources as s\n"
        "print(json.dumps([os.environ.get('NUMBA_CACHE_DIR'), s.digest.cache_info().currsize]))"
    )
    assert _run(code) == [None, 0]


def test_the_first_compiled_module_puts_numba_s_cache_in_the_folder_of_this_digest(tmp_path):
    """The digest is SHA-256 over the package's .py files in path order (computed here
    independently), and numba's cache folder is XDG_CACHE_HOME/yielding/numba/DIGEST16."""
    sha = hashlib.sha256()
    for path in sorted(Path(yielding.__file__).parent.rglob("*.py")):
        sha.update(path.read_bytes())
    code = (
        "import json, numba.core.config as c, yielding.sources as s, yielding.models.ou_cell\n"
        "print(json.dumps([s.digest(), c.CACHE_DIR]))"
    )
    digest, folder = _run(code, XDG_CACHE_HOME=str(tmp_path))
    assert digest == sha.hexdigest()
    assert folder == str(tmp_path / "yielding" / "numba" / digest[:16])


def test_a_cache_folder_the_user_sets_wins(tmp_path):
    code = "import json, numba.core.config as c, yielding.models.ou_cell\nprint(json.dumps(c.CACHE_DIR))"
    assert _run(code, NUMBA_CACHE_DIR=str(tmp_path)) == str(tmp_path)
