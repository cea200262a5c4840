"""The results layout: every file a run writes is at a path that yielding.layout names, and the
functions name the paths the docs give."""

import re

import pytest

from yielding import layout


def matcher(results) -> re.Pattern:
    """One regular expression for every pattern of :func:`layout.patterns` (a wildcard matches a
    path segment; a log's or a benchmark's name may hold several)."""
    parts = []
    for pattern in layout.patterns(str(results)).values():
        text = re.escape(pattern)
        text = re.sub(r"\\\{name\\\}", "[^/]+(?:/[^/]+)*", text)
        text = re.sub(r"\\\{[A-Za-z_]+\\\}", "[^/]+", text)
        parts.append(f"(?:{text})")
    return re.compile("|".join(parts))


def test_the_functions_give_the_documented_paths():
    assert layout.point("r", "pt_cuspy", "0.001", "gdot", "0.01") == "r/points/pt_cuspy/T=0.001/gdot=0.01.parquet"
    assert layout.state("r", "s", "0", "sigma", "0.5") == "r/states/s/T=0/sigma=0.5.npz"
    assert layout.fit("r", "s", "T0") == "r/fits/s/T0.parquet"
    assert layout.figure_files("r", "fig01_x") == [
        "r/figures/fig01_x.pdf",
        "r/figures/fig01_x.png",
        "r/figures/fig01_x.parquet",
    ]
    assert (
        layout.wisdom("r", 64) == "r/fftw/L=64.wisdom" and layout.wisdom("r", 64, 2) == "r/fftw/L=64_threads=2.wisdom"
    )
    pattern = matcher("r")
    assert pattern.fullmatch("r/logs/simulate/s/T=0/gdot=0.1.log")
    assert not pattern.fullmatch("r/fit/s/T0.parquet") and not pattern.fullmatch("r/points/s.parquet")


@pytest.mark.workflow
def test_every_file_of_the_ci_run_is_where_layout_says(ci_run):
    files = [p for p in ci_run.rglob("*") if p.is_file()]
    pattern = matcher(ci_run)
    stray = [str(p) for p in files if not pattern.fullmatch(str(p))]
    assert files and not stray, stray[:10]
    kinds = {
        kind
        for kind, p in layout.patterns(str(ci_run)).items()
        if any(re.fullmatch(re.sub(r"\\\{[A-Za-z_]+\\\}", "[^/]+", re.escape(p)), str(f)) for f in files)
    }
    assert {"point", "state", "flowcurve", "fit", "figure", "trajectory", "wisdom", "log", "summary"} <= kinds
