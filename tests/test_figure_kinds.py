"""The figure kinds' records: one per kind of the schema (its enum and its allOf branches), the
fits each draws made by a fit rule, the inputs the workflow feeds each figure of config/ci.yaml
named by layout, and each kind's check refusing a scene that cannot give its figure."""

import copy
import re

import pytest
import yaml

from conftest import ROOT
from yielding import config as ycfg
from yielding import layout
from yielding.errors import ConfigError
from yielding.figure_kinds import KINDS
from yielding.schema import load_schema

CI = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))


def test_the_records_are_the_schemas_kinds():
    figure = load_schema()["$defs"]["figure"]
    assert list(KINDS) == figure["properties"]["kind"]["enum"]
    assert [case["if"]["properties"]["kind"]["const"] for case in figure["allOf"]] == list(KINDS)
    assert all(name == kind.name for name, kind in KINDS.items())


def test_each_kind_draws_with_its_own_module():
    """``FigureKind.draw`` calls ``yielding.figures.KIND.KIND``: each kind has that function, and
    the config check, which every job runs, has not imported a figure module or matplotlib."""
    import importlib
    import subprocess
    import sys

    for name in KINDS:
        assert callable(getattr(importlib.import_module(f"yielding.figures.{name}"), name))
    probe = "import sys, yielding.config; print(sorted(m for m in sys.modules if 'matplotlib' in m or '.figures' in m))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_fit_a_kind_draws_is_a_fit_rules_output():
    rules = (ROOT / "workflow" / "rules" / "fit.smk").read_text()
    made = set(re.findall(r'layout\.fit\(RESULTS, "\{scene\}", "(\w+)"\)', rules))
    assert made and {name for kind in KINDS.values() for name in kind.fits} <= made


def test_each_ci_figure_is_fed_layout_paths_with_its_kinds_fits():
    pattern = re.compile("|".join(re.sub(r"\\\{\w+\\\}", "[^/]+", re.escape(p)) for p in layout.patterns("r").values()))
    kinds = set()
    for fig, spec in CI["figures"].items():
        kind = KINDS[spec["kind"]]
        inputs = kind.inputs("r", fig, spec, CI["scenes"])
        assert inputs and all(pattern.fullmatch(p) for p in inputs), fig
        for scene in spec["scenes"]:
            assert {layout.fit("r", scene, name) for name in kind.fits} <= set(inputs), fig
        kinds.add(kind.name)
    assert kinds == set(KINDS)
    assert layout.figure_fit("r", "pt_cuspy", "fig06_1pla1") in KINDS["flow_collapse"].inputs(
        "r", "fig06_1pla1", CI["figures"]["fig06_1pla1"], CI["scenes"]
    )


# A scene change that each kind's check refuses, on a figure of that kind in config/ci.yaml.
BREAKS = {
    "flow_collapse": ("fig06_1pla1", lambda scene: scene.update(temperatures=[0])),
    "trajectory": ("fig10_pt_tau", lambda scene: scene["params"].update(a=1.0)),
    "collapse_quality": ("fig12_collapse_pt_cuspy", lambda scene: scene.update(temperatures=[0, 0.01])),
    "js_form": ("fig08_JS_form", lambda scene: scene.pop("theory")),
    "master_curve": ("fig09_log23", lambda scene: scene.pop("theory")),
}


@pytest.mark.parametrize("kind", list(KINDS))
def test_each_kinds_check_refuses_a_scene_that_cannot_give_its_figure(kind):
    assert set(BREAKS) == set(KINDS)
    fig, brake = BREAKS[kind]
    spec = CI["figures"][fig]
    assert spec["kind"] == kind
    scenes = copy.deepcopy(CI["scenes"])
    KINDS[kind].check(fig, spec, scenes)
    brake(scenes[spec["scenes"][0]])
    with pytest.raises(ConfigError, match=f"figures.{fig}"):
        KINDS[kind].check(fig, spec, scenes)
