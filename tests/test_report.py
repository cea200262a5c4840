"""The results page's gallery, made from the CI run: an entry for every paper figure the run
makes, each with its verdict, and every image it links present beside the page."""

import re

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from yielding.cli import main
from yielding.errors import Refused
from yielding.report import read_summary, readme_with_verdicts


@pytest.mark.workflow
def test_the_gallery_has_every_figure_of_the_run_and_its_images_exist(ci_run, tmp_path):
    out = tmp_path / "docs" / "results.md"
    assert main(["report", str(ci_run), "--out", str(out)]) == 0
    page = out.read_text()
    config = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    judged = [name for name, spec in config["figures"].items() if spec["kind"] != "collapse_quality"]
    made = {p.stem for p in (ci_run / "figures").glob("fig*.png")}
    assert set(judged) <= made  # the run made them all
    verdicts = pd.read_parquet(ci_run / "summary.parquet").query("table == 'figures'").set_index("figure")
    for name in judged:
        section = page.split(f"\n## {name}\n", 1)[1].split("\n## ", 1)[0]
        assert f"![{name}](" in section
        assert f"**Verdict: {verdicts.loc[name, 'verdict']}**" in section
    links = re.findall(r"!\[[^]]*\]\(([^)]+)\)", page)
    assert len(links) == len(judged) + 1  # every figure and the forest plot
    assert all((out.parent / link).is_file() for link in links), links
    table = page.split("## Verdicts", 1)[1]
    assert all(f"| {name} " in table for name in judged)


def test_the_readmes_verdicts_are_those_of_the_reference_run():
    """README.md's verdict table is the one `yielding report reference --readme README.md`
    writes from the committed reference summary (reference/summary.parquet)."""
    readme = (ROOT / "README.md").read_text()
    assert readme_with_verdicts(readme, read_summary(ROOT / "reference")) == readme


def test_the_verdict_block_is_rewritten_in_place_and_a_readme_without_one_is_refused():
    figures = pd.DataFrame([{"figure": "fig01_x", "claim": "c", "verdict": "partly"}])
    text = "# T\n\n<!-- verdicts: begin -->\nold\n<!-- verdicts: end -->\n\nmore\n"
    new = readme_with_verdicts(text, {"figures": figures})
    assert new.startswith("# T\n\n<!-- verdicts: begin -->\n| figure ") and new.endswith(
        "<!-- verdicts: end -->\n\nmore\n"
    )
    assert "| fig01_x  | c                   | partly    |" in new and "old" not in new
    with pytest.raises(Refused, match="no verdict block"):
        readme_with_verdicts("# T\n", {"figures": figures})
