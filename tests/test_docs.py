"""The docs: the config reference is the schema's, the site builds without a warning, and its
results page carries the numbers of the run it was made from."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from yielding.cli import main
from yielding.report import config_reference, results_page


def test_the_config_reference_is_the_schemas():
    """config/README.md is `yielding config-reference`'s output for the current schema."""
    assert (ROOT / "config" / "README.md").read_text() == config_reference() + "\n"


# Pages made from a run or the schema (`make docs`, `yielding report`); every other page under
# docs/ is written by hand and holds only what does not change with a run.
GENERATED = {"config.md", "results.md", "measurements.md"}
GENERATED_DIRS = {"gallery"}
# A commit hash: a word of 7 to 40 hex digits with at least one digit and one letter a-f.
HASH = re.compile(r"\b(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b")
# A measured value with its error bar: `0.81 +- 0.01`, `1.2 ± 0.1`, `(+- 0.0008)`.
ERROR_BAR = re.compile(r"(?:\+-|\+/-|±)\s*\d")
OUTSIDE = re.compile(r"\.\./shared")


def hand_written_pages() -> list[Path]:
    """README.md and the hand-written pages under docs/."""
    pages = [
        p
        for p in sorted((ROOT / "docs").rglob("*.md"))
        if p.name not in GENERATED and not GENERATED_DIRS & set(p.relative_to(ROOT / "docs").parts[:-1])
    ]
    return [ROOT / "README.md", *pages]


def commit_hashes(text: str) -> list[str]:
    return HASH.findall(text)


def error_bars(text: str) -> list[str]:
    return [text[max(0, m.start() - 12) : m.end() + 8] for m in ERROR_BAR.finditer(text)]


def outside_refs(text: str) -> list[str]:
    return OUTSIDE.findall(text)


def test_the_readme_is_short_and_names_the_commands():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 100
    assert all(command in text for command in ("make reproduce", "make test", "make docs"))
    assert not outside_refs(text) and "SPEC" not in text


def test_hand_written_pages_hold_no_commit_hash_and_no_error_bar():
    """A hash or a measured value with its error changes with a run: it belongs to the results
    page, the Measurements page or CHANGELOG.md, not to a page written by hand."""
    assert commit_hashes("the run at a50b91f gave") == ["a50b91f"]
    assert commit_hashes("fig06_1pla1, 1.0e-5, deadbeef, 0.8095, cafe, 2026-12-21") == []
    assert len(error_bars("psi = 0.81 +- 0.01, beta 1.2 ± 0.1")) == 2 and not error_bars("x += dt")
    pages = hand_written_pages()
    assert {p.name for p in pages} >= {"README.md", "index.md", "models.md", "statistics.md"}
    assert not {p.name for p in pages} & GENERATED
    found = {p.relative_to(ROOT).as_posix(): commit_hashes(p.read_text()) + error_bars(p.read_text()) for p in pages}
    assert not {k: v for k, v in found.items() if v}


def test_no_page_test_or_benchmark_refers_outside_the_repo():
    """Hand-written pages, tests and benchmarks cite nothing outside the repository."""
    outside = "/".join(["..", "shared"])  # spelt so that this file holds no such reference
    assert outside_refs(f"settled in `{outside}/SPEC.md` 1c") == [outside]
    git = ["git", "ls-files"]
    tracked = subprocess.run(git, cwd=ROOT, capture_output=True, text=True, check=True).stdout.splitlines()
    mine = {p.relative_to(ROOT).as_posix() for p in hand_written_pages()}
    files = [f for f in tracked if f in mine or f.startswith(("tests/", "benchmarks/"))]
    assert "tests/test_docs.py" in files and "docs/models.md" in files
    hits = [f for f in files if (ROOT / f).is_file() and outside_refs((ROOT / f).read_text(errors="replace"))]
    assert not hits


@pytest.mark.workflow
def test_the_results_page_carries_the_runs_numbers_and_the_site_builds(ci_run, tmp_path):
    """The results page of the CI run quotes its T = 0 fits and summary as they are in its
    files, and the site (pages, config reference, that results page with its images, the
    measurements page from reference/) builds with --strict."""
    page = results_page(ci_run)
    fit = pd.read_parquet(ci_run / "fits" / "pt_cuspy" / "T0.parquet").iloc[0]
    assert f"{fit['sigma_c']:.4g}" in page and f"{fit['beta']:.4g}" in page
    exponents = (ci_run / "summary.md").read_text().split("## Exponents\n", 1)[1].strip()[:200]
    assert exponents in page
    # the share of the simulate jobs' time spent simulating, from the jobs' and the points' own records
    job_s = sum(
        float(p.read_text().splitlines()[1].split("\t")[0])
        for p in (ci_run / "benchmarks" / "simulate").glob("**/*.tsv")
    )
    wall_s = sum(pd.read_parquet(p)["wall_s"].sum() for p in (ci_run / "points").glob("*/*/*.parquet"))
    assert f"{wall_s / job_s:.0%} of that was simulation" in page
    docs = tmp_path / "docs"
    generated = [*GENERATED, "results_figures", "measurements"]
    shutil.copytree(ROOT / "docs", docs, ignore=shutil.ignore_patterns(*generated))
    shutil.copy(ROOT / "config" / "README.md", docs / "config.md")
    assert main(["report", str(ci_run), "--out", str(docs / "results.md")]) == 0
    assert main(["measurements", "--reference", str(ROOT / "reference"), "--out", str(docs / "measurements.md")]) == 0
    settings = yaml.safe_load((ROOT / "mkdocs.yml").read_text())
    (tmp_path / "mkdocs.yml").write_text(yaml.safe_dump(settings | {"docs_dir": "docs", "site_dir": "site"}))
    mkdocs = Path(sys.executable).parent / "mkdocs"
    proc = subprocess.run(
        [str(mkdocs), "build", "--strict", "--quiet"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={"NO_MKDOCS_2_WARNING": "1", "PATH": "/usr/bin:/bin"},
    )
    assert proc.returncode == 0 and "WARNING" not in proc.stderr, proc.stderr
    assert (tmp_path / "site" / "results" / "index.html").exists()
