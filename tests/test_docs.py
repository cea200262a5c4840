"""The docs: the config reference is the schema's, the site builds without a warning, and its
results page carries the numbers of the run it was made from."""

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from yielding.report import config_reference, results_page


def test_the_config_reference_is_the_schemas():
    """config/README.md is `yielding config-reference`'s output for the current schema."""
    assert (ROOT / "config" / "README.md").read_text() == config_reference() + "\n"


def test_the_readme_is_short_and_points_to_the_docs():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 150 and "make reproduce" in text and "make docs" in text
    assert "../shared" not in text and "SPEC" not in text


@pytest.mark.workflow
def test_the_results_page_carries_the_runs_numbers_and_the_site_builds(ci_run, tmp_path):
    """The results page of the CI run quotes its T = 0 fits and summary as they are in its
    files, and the site (pages, config reference, that results page) builds with --strict."""
    page = results_page(ci_run)
    fit = pd.read_parquet(ci_run / "fits" / "pt_cuspy" / "T0.parquet").iloc[0]
    assert f"{fit['sigma_c']:.4g}" in page and f"{fit['beta']:.4g}" in page
    assert (ci_run / "summary.md").read_text().split("\n", 2)[2].strip()[:200] in page
    # the share of the simulate jobs' time spent simulating, from the jobs' and the points' own records
    job_s = sum(
        float(p.read_text().splitlines()[1].split("\t")[0])
        for p in (ci_run / "benchmarks" / "simulate").glob("**/*.tsv")
    )
    wall_s = sum(pd.read_parquet(p)["wall_s"].sum() for p in (ci_run / "points").glob("*/*/*.parquet"))
    assert f"{wall_s / job_s:.0%} of that was simulation" in page
    docs = tmp_path / "docs"
    shutil.copytree(ROOT / "docs", docs, ignore=shutil.ignore_patterns("config.md", "results.md"))
    shutil.copy(ROOT / "config" / "README.md", docs / "config.md")
    (docs / "results.md").write_text(page)
    settings = yaml.safe_load((ROOT / "mkdocs.yml").read_text())
    (tmp_path / "mkdocs.yml").write_text(yaml.safe_dump(settings | {"docs_dir": "docs", "site_dir": "site"}))
    mkdocs = Path(sys.executable).parent / "mkdocs"
    proc = subprocess.run([str(mkdocs), "build", "--strict", "--quiet"], cwd=tmp_path, capture_output=True, text=True,
                          env={"NO_MKDOCS_2_WARNING": "1", "PATH": "/usr/bin:/bin"})  # fmt: skip
    assert proc.returncode == 0 and "WARNING" not in proc.stderr, proc.stderr
    assert (tmp_path / "site" / "results" / "index.html").exists()
