"""The scene algebra: a scene's points and the scenes derived from it, from the config's entries.

A scene (``config["scenes"][NAME]``) gives a model, temperatures, a driving grid and a seed;
:func:`scene_points` are its simulation jobs, :func:`previous_point` the one a chained point
starts from. Two kinds of scenes are derived from a scene, each named ``SCENE__...`` (the
``SEPARATOR``): the accuracy study's variants (:func:`variants`, ``SCENE__KNOB_VALUE``, one
knob changed; :mod:`yielding.study` has the study's analysis) and the disorder samples
(:func:`samples_of`, ``SCENE__disorder_k``, the T = 0 chain at another disorder seed;
:mod:`yielding.samples` has their spread). This module validates nothing (:mod:`yielding.config`
does) and imports no table or schema library beyond the schema's YAML.
"""

import copy
import re
from dataclasses import dataclass

import numpy as np

from .errors import ConfigError
from .keys import fmt
from .layout import point_stem
from .models import MODELS
from .schema import load_schema

SEPARATOR = "__"  # a derived scene: SCENE__KNOB_VALUE (a study's variant), SCENE__disorder_k (a disorder sample)
TAG = "disorder_"  # sample scene: SCENE__disorder_k


def model_defaults(model: str) -> dict:
    """A model's parameters with the schema's defaults."""
    return {k: v["default"] for k, v in load_schema()["$defs"][f"{model}_params"]["properties"].items()}


def grid_values(spec) -> list[float]:
    """The values of a driving grid: a list, or ``{logspace: [first_exponent, last_exponent, count]}``."""
    if isinstance(spec, dict):
        start, stop, num = spec["logspace"]
        return [float(v) for v in np.logspace(start, stop, int(num))]
    return [float(v) for v in spec]


@dataclass(frozen=True)
class Point:
    """One simulation job: a scene at one temperature and one driving value."""

    scene: str
    model: str
    T: float
    drive: str  # name of the driving variable ("gdot")
    value: float

    @property
    def T_str(self) -> str:
        return fmt(self.T)

    @property
    def value_str(self) -> str:
        return fmt(self.value)

    @property
    def stem(self) -> str:
        """``SCENE/T=T/DRIVE=VALUE``: :func:`yielding.layout.point_stem`."""
        return point_stem(self.scene, self.T_str, self.drive, self.value_str)


def scene_points(config: dict, scene: str) -> list[Point]:
    spec = config["scenes"][scene]
    model = MODELS[spec["model"]]
    return [
        Point(scene, spec["model"], float(T), model.DRIVE, v)
        for T in spec["temperatures"]
        for v in grid_values(spec[model.DRIVE])
    ]


def previous_point(config: dict, p: Point) -> Point | None:
    """The point a chained point starts from: same T, the next larger driving value."""
    if config["scenes"][p.scene]["protocol"] != "chain":
        return None
    larger = [q for q in scene_points(config, p.scene) if q.T == p.T and q.value > p.value]
    return min(larger, key=lambda q: q.value) if larger else None


def find_point(config: dict, scene: str, T_str: str, value_str: str) -> Point:
    """The point whose formatted temperature and driving value are the given wildcards."""
    for p in scene_points(config, scene):
        if p.T_str == T_str and p.value_str == value_str:
            return p
    raise ConfigError(f"scene {scene!r} has no point T={T_str}, value={value_str}")


def _slug(value) -> str:
    """A value as scene-name characters: 0.05 -> 0p05, 1e-05 -> 1em05."""
    text = fmt(value) if isinstance(value, int | float) and not isinstance(value, bool) else str(value)
    return re.sub(r"[^A-Za-z0-9_]", "", text.replace(".", "p").replace("-", "m"))


def variants(config: dict, validate=None) -> dict[str, dict]:
    """``{name: {"scene": variant scene, "base": SCENE, "knob": KNOB, "value": value}}`` of the
    config's study, each variant checked by ``validate`` (a config -> its validated copy, as
    :func:`yielding.config.validate`) where given; :class:`ConfigError` names the study key."""
    out = {}
    for base, entry in config.get("study", {}).items():
        if base not in config["scenes"]:
            raise ConfigError(f"config key study.{base}: no such scene (scenes: {sorted(config['scenes'])})")
        scene = config["scenes"][base]
        _check_studied(config, base)
        drive = MODELS[scene["model"]].DRIVE
        for knob, values in entry["knobs"].items():
            for i, value in enumerate(values):
                where = f"study.{base}.knobs.{knob}[{i}]"
                variant = _vary(scene, knob, value, drive, f"config key {where} = {value!r}")
                if variant == scene:
                    raise ConfigError(f"config key {where} = {value!r}: the scene's own setting; a variant differs")
                name = f"{base}{SEPARATOR}{knob}_{_slug(value)}"
                if name in out or name in config["scenes"]:
                    raise ConfigError(f"config key {where} = {value!r}: repeats a value (variant {name})")
                try:
                    if validate is not None:
                        validate({"scenes": {name: variant}, "figures": {}})
                except ConfigError as err:  # its reason, without the variant's own key
                    why = str(err).split(": ", 1)[-1] if str(err).startswith("config key") else str(err)
                    raise ConfigError(f"config key {where} = {value!r}: {why}") from None
                out[name] = {"scene": variant, "base": base, "knob": knob, "value": value}
    return out


def _check_studied(config: dict, base: str) -> None:
    """A studied scene has what its headline numbers need: T = 0 (sigma_c, beta), a theory
    (beta's error, S) and a collapse_quality figure (the collapse fit's settings)."""
    scene = config["scenes"][base]
    shown = any(f["kind"] == "collapse_quality" and base in f["scenes"] for f in config["figures"].values())
    for lacks, missing in (
        (0 not in scene["temperatures"], "T = 0 among its temperatures"),
        ("theory" not in scene, "a theory entry"),
        (not shown, "a collapse_quality figure that shows it"),
    ):
        if lacks:
            raise ConfigError(f"config key study.{base}: a studied scene needs {missing}")


def _vary(scene: dict, knob: str, value, drive: str, where: str) -> dict:
    """``scene`` with one knob set to ``value``."""
    from .analysis.fits import MIN_POINTS  # here, not at the top: a job that reads a config imports no SciPy

    variant = copy.deepcopy(scene)
    if knob in variant["accuracy"]:
        variant["accuracy"][knob] = value
    elif knob == f"{drive}_min":
        grid = [v for v in grid_values(scene[drive]) if v >= value * (1 - 1e-9)]
        if len(grid) == len(grid_values(scene[drive])):
            raise ConfigError(f"{where}: keeps every {drive} value, the scene's own setting; a variant differs")
        if len(grid) < MIN_POINTS:
            raise ConfigError(
                f"{where}: leaves {len(grid)} of the scene's {drive} values; the T = 0 fit needs {MIN_POINTS}"
            )
        variant[drive] = grid
    elif knob in model_defaults(scene["model"]):
        variant["params"][knob] = value
    else:
        raise ConfigError(
            f"{where}: not a knob; one of {', '.join(scene['accuracy'])}, {drive}_min or a {scene['model']} parameter "
            f"({', '.join(sorted(model_defaults(scene['model'])))})"
        )
    return variant


def with_variants(config: dict, validate=None) -> dict:
    """``config`` with the study's variant scenes among its scenes (the study's own is unchanged);
    ``validate``: as for :func:`variants`."""
    return config | {"scenes": config["scenes"] | {n: v["scene"] for n, v in variants(config, validate).items()}}


def point_scene(study: dict, name: str) -> str:
    """The scene whose point files hold ``name``'s points (``study``: :func:`variants`): a
    ``*_min`` variant's are its base scene's, the same points by the same seed."""
    meta = study.get(name)
    if meta is not None and meta["knob"].endswith("_min"):
        return meta["base"]
    return name


def samples_of(name: str, scene: dict) -> dict[str, dict]:
    """``{name__disorder_k: sample}`` of the scene ``name`` (none where ``disorder_samples`` is 1)."""
    own = scene.get("params", {}).get("disorder_seed", -1)
    own = scene["seed"] if own < 0 else own
    out = {}
    for k in range(2, scene.get("disorder_samples", 1) + 1):
        sample = copy.deepcopy(scene)
        sample["temperatures"] = [0]
        sample["params"]["disorder_seed"] = own + k - 1
        sample["disorder_samples"] = 1
        sample.pop("theory", None)  # a sample is not compared with the theory on its own
        out[f"{name}{SEPARATOR}{TAG}{k}"] = sample
    return out


def sample_scenes(config: dict) -> dict[str, dict]:
    """The disorder samples of every scene of ``config``, as :func:`samples_of` names them."""
    return {k: v for name, scene in config["scenes"].items() for k, v in samples_of(name, scene).items()}


def with_samples(config: dict) -> dict:
    """``config`` with its scenes' disorder samples among its scenes."""
    return config | {"scenes": config["scenes"] | sample_scenes(config)}
