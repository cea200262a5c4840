# Config loading and validation, and the helpers that turn a config into target lists.
import functools
import json
import shlex
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.settings.types import DeploymentMethod
from snakemake.utils import validate

SRC = Path(workflow.basedir) / "src"
sys.path.insert(0, str(SRC))

import dataclasses  # noqa: E402
import jsonschema  # noqa: E402
import yielding.analysis.finite_size as yfinite  # noqa: E402
import yielding.composed as ycomposed  # noqa: E402
import yielding.config as ycfg  # noqa: E402
import yielding.figure_kinds as ykinds  # noqa: E402
import yielding.layout as layout  # noqa: E402
import yielding.samples as ysamples  # noqa: E402
import yielding.study as ystudy  # noqa: E402


def _validated(config):
    """Schema (with defaults) through snakemake.utils.validate, then the physical checks."""
    try:
        validate(config, schema=str(ycfg.SCHEMA_PATH))
    except WorkflowError as err:
        if not isinstance(err.__context__, jsonschema.ValidationError):
            raise
        raise WorkflowError(ycfg.error_message(err.__context__)) from None
    try:
        ycfg.check(config)
    except ycfg.ConfigError as err:
        raise WorkflowError(str(err)) from None
    return config


# The config composed (yielding.composed): validated in place, the variant scenes of the
# accuracy study (rules in study.smk), and every scene a job may name, the variants' and the
# disorder samples' (T = 0 points at other disorder seeds, whose T = 0 fits the summary reads)
# included; the default target and the figures only ever name the config's own.
COMPOSED = ycomposed.compose(config, validate=_validated)
RESULTS = config["results"]
STUDY = COMPOSED.study
WITH_STUDY = COMPOSED.every
# The rules' `python` is the interpreter that runs Snakemake, not whatever `python` comes first
# on PATH (a shell function in every job's bash, before the rule's command); with
# `--sdm conda` it is the job's conda environment's, which installs the package itself.
if DeploymentMethod.CONDA not in workflow.deployment_settings.deployment_method:
    # braces doubled: Snakemake formats the prefix as it formats commands
    shell.prefix(
        "set -euo pipefail; python() {{ " + shlex.quote(sys.executable) + ' "$@"; }}; '
    )


wildcard_constraints:
    scene=r"[A-Za-z][A-Za-z0-9_]*",
    fig="|".join(config["figures"]),  # a figure the config does not define has no rule
    T=r"[0-9.e+-]+",
    drive=r"gdot|sigma",
    value=r"[0-9.e+-]+",


@functools.cache
def runtimes():
    """Every point's time limit in minutes, computed once (it reads the runtime_from run)."""
    from yielding.cost import runtime_minutes

    return runtime_minutes(WITH_STUDY)


def point_file(p):
    return layout.point(RESULTS, p.scene, p.T_str, p.drive, p.value_str)


def scene_point_files(scene):
    """The scene's point files; a study variant of its lowest driving value has its scene's."""
    source = ystudy.point_scene(STUDY, scene)
    return [
        point_file(dataclasses.replace(p, scene=source))
        for p in ycfg.scene_points(WITH_STUDY, scene)
    ]


def state_file(p):
    return layout.state(RESULTS, p.scene, p.T_str, p.drive, p.value_str)


def point_inputs(wildcards):
    """{"state": file} of the point a chained point starts from (none for a chain's first), and
    {"wisdom": file} of the FFT plans of a model that makes them (the same plans in every job).
    """
    p = ycfg.find_point(WITH_STUDY, wildcards.scene, wildcards.T, wildcards.value)
    q = ycfg.previous_point(WITH_STUDY, p)
    scene = WITH_STUDY["scenes"][wildcards.scene]
    inputs = {"state": state_file(q)} if q else {}
    if ycfg.MODELS[scene["model"]].USES_FFT:
        inputs["wisdom"] = layout.wisdom(
            RESULTS, scene["params"]["L"], scene.get("threads", 1)
        )
    return inputs


def simulate_args(wildcards):
    p = ycfg.find_point(WITH_STUDY, wildcards.scene, wildcards.T, wildcards.value)
    return " ".join(shlex.quote(a) for a in ycfg.point_arguments(WITH_STUDY, p))


def trajectory_args(wildcards):
    scene = figure_spec(wildcards.fig)["scenes"][0]
    p = ycfg.find_point(config, scene, "0", wildcards.value)
    return " ".join(
        shlex.quote(a) for a in ycfg.point_arguments(config, p, with_accuracy=False)
    )


def fit_range_args(wildcards):
    """--gdot-min 0.0 --gdot-max ... from the scene's fit_T0 entry."""
    fit = WITH_STUDY["scenes"][wildcards.scene]["fit_T0"]
    return " ".join(
        f"--{key.replace('_', '-')}={value!r}" for key, value in fit.items()
    )


def figure_spec(fig):
    if fig not in config["figures"]:
        raise WorkflowError(
            f"figure {fig!r} is not in the config; its figures: {', '.join(config['figures'])}"
        )
    return config["figures"][fig]


def all_figures():
    return [
        path for fig in config["figures"] for path in layout.figure_files(RESULTS, fig)
    ]
