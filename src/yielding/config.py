"""The pipeline's configuration: schema validation and physical checks (a scene's points: :mod:`.scenes`).

The JSON schema ``config.schema.yaml`` (next to this file) is the one source of every key,
type, range and default; the workflow validates with it through ``snakemake.utils.validate``
and the CLI through :func:`validate`. :func:`check` adds what a schema cannot say (a figure
that names a missing scene, values that collide once formatted, physical limits), and
:func:`error_message` turns a schema error into a message that names the key and the value.
"""

import copy
import re

import jsonschema
import numpy as np

from .checks import ordered
from .errors import ConfigError
from .figure_kinds import check_figures
from .keys import fmt
from .models import MODELS
from .scenes import Point, grid_values, model_defaults, variants
from .scenes import find_point as find_point  # the scene algebra's functions, as the workflow calls them
from .scenes import previous_point as previous_point
from .scenes import scene_points as scene_points
from .schema import SCHEMA_PATH as SCHEMA_PATH
from .schema import load_schema
from .steady import Accuracy


def accuracy(**overrides) -> Accuracy:
    """A steady-state run's accuracy: the schema's defaults, ``overrides`` on top."""
    props = load_schema()["$defs"]["accuracy"]["properties"]
    if unknown := sorted(set(overrides) - set(props)):
        raise ConfigError(f"accuracy: unknown key(s) {unknown}; allowed: {sorted(props)}")
    return Accuracy(**({k: v["default"] for k, v in props.items()} | overrides))


def key_path(path) -> str:
    """``scenes.pt.temperatures[0]`` from a jsonschema path."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(top level)"


def _leaf(error: jsonschema.ValidationError) -> jsonschema.ValidationError:
    """The most specific cause of a ``oneOf``/``anyOf`` failure."""
    while error.context:
        error = max(error.context, key=lambda e: (len(e.absolute_path), -len(e.context)))
    return error


TYPE_WORDS = {
    "number": "a number",
    "integer": "an integer",
    "string": "a string",
    "object": "a mapping",
    "array": "a list",
    "boolean": "true or false",
}
RANGE_VALIDATORS = {
    "minimum",
    "maximum",
    "exclusiveMinimum",
    "exclusiveMaximum",
    "type",
    "minItems",
    "maxItems",
    "const",
    "multipleOf",
}


def allowed(schema) -> str:
    """What a schema accepts, in words: ``a number in (0, 1)``, ``an integer >= 2``, ``one of [...]``."""
    if not isinstance(schema, dict):
        return ""
    if "enum" in schema:
        return f"one of {schema['enum']}"
    if "const" in schema:
        return repr(schema["const"])
    words = TYPE_WORDS.get(schema.get("type"), "")
    lo = ("(", schema["exclusiveMinimum"]) if "exclusiveMinimum" in schema else ("[", schema.get("minimum"))
    hi = (")", schema["exclusiveMaximum"]) if "exclusiveMaximum" in schema else ("]", schema.get("maximum"))
    if lo[1] is not None and hi[1] is not None:
        words += f" in {lo[0]}{lo[1]}, {hi[1]}{hi[0]}"
    elif lo[1] is not None:
        words += f" {'>' if lo[0] == '(' else '>='} {lo[1]}"
    elif hi[1] is not None:
        words += f" {'<' if hi[0] == ')' else '<='} {hi[1]}"
    if schema.get("type") == "array":
        n_min, n_max = schema.get("minItems"), schema.get("maxItems")
        if n_min is not None and n_min == n_max:
            words += f" of {n_min} items"
        elif n_min is not None:
            words += f" of at least {n_min} item{'s' if n_min > 1 else ''}"
        elif n_max is not None:
            words += f" of at most {n_max} items"
        if isinstance(schema.get("items"), dict) and (item := allowed(schema["items"])):
            words += f", each {item}"
    return words.strip()


def error_message(error: jsonschema.ValidationError) -> str:
    """``config key KEY = VALUE: what is wrong; must be WHAT IS ALLOWED [the key's description]``."""
    error = _leaf(error)
    where = key_path(error.absolute_path)
    value = error.instance
    if error.validator == "required":
        missing = sorted(set(error.validator_value) - set(value)) if isinstance(value, dict) else []
        return f"config key {where}: missing {', '.join(repr(k) for k in missing) or error.message} (required)"
    if error.validator == "additionalProperties":
        keys = sorted(error.schema.get("properties", {}))
        unknown = sorted(set(value) - set(keys)) if isinstance(value, dict) else value
        return f"config key {where}: unknown key(s) {unknown}; allowed: {keys}"
    hint = ""
    if isinstance(value, str) and re.fullmatch(r"[-+]?\d+(\.\d*)?[eE][-+]?\d+", value):
        hint = f" (YAML reads {value} as a string: write it with a decimal point, e.g. 1.0e-5)"
    rule = allowed(error.schema) if error.validator in RANGE_VALIDATORS else ""
    rule = f"; must be {rule}" if rule else ""
    desc = error.schema.get("description") if isinstance(error.schema, dict) else None
    return f"config key {where} = {value!r}: {error.message}{rule}{hint}" + (f" [{desc.strip()}]" if desc else "")


def validate(config: dict) -> dict:
    """A copy of ``config`` with defaults filled in, or :class:`ConfigError` (schema, then :func:`check`)."""
    config = copy.deepcopy(config)
    schema = load_schema()
    validator_cls = jsonschema.validators.validator_for(schema)

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for key, sub in properties.items():
                if isinstance(sub, dict) and "default" in sub:
                    instance.setdefault(key, copy.deepcopy(sub["default"]))
        yield from validator_cls.VALIDATORS["properties"](validator, properties, instance, schema)

    filling = jsonschema.validators.extend(validator_cls, {"properties": set_defaults})
    error = jsonschema.exceptions.best_match(filling(schema).iter_errors(config))
    if error is not None:
        raise ConfigError(error_message(error))
    check(config)
    return config


def _unique_formatted(values, where: str) -> None:
    seen = {}
    for i, v in enumerate(values):
        s = fmt(v)
        if s in seen:
            raise ConfigError(
                f"config key {where}: values {values[seen[s]]!r} and {v!r} are the same point ({s}); "
                "must be distinct in 6 significant digits"
            )
        seen[s] = i


def check_finite(node, path: str = "") -> None:
    """Every number is finite: a schema's minimum and maximum let NaN (YAML ``.nan``) and inf through."""
    if isinstance(node, dict):
        for key, sub in node.items():
            check_finite(sub, f"{path}.{key}" if path else str(key))
    elif isinstance(node, list):
        for i, sub in enumerate(node):
            check_finite(sub, f"{path}[{i}]")
    elif isinstance(node, float) and not np.isfinite(node):
        raise ConfigError(f"config key {path} = {node!r}: must be a finite number")


def check(config: dict) -> None:
    """What the schema cannot say; raises :class:`ConfigError` naming the key and value."""
    check_finite(config)
    scenes = config["scenes"]
    drives = {mod.DRIVE for mod in MODELS.values()}
    for name, scene in scenes.items():
        model = MODELS[scene["model"]]
        _unique_formatted(scene["temperatures"], f"scenes.{name}.temperatures")
        drive = model.DRIVE
        for other in sorted(drives - {drive} & set(scene)):
            raise ConfigError(
                f"config key scenes.{name}.{other}: the {scene['model']} model is driven by {drive}, not {other}"
            )
        _unique_formatted(grid_values(scene[drive]), f"scenes.{name}.{drive}")
        for low, high in (("gdot_min", "gdot_max"), ("sigma_min", "sigma_max")):
            ordered(scene.get("fit_T0", {}), f"scenes.{name}.fit_T0", low, high)
        for key, value, why in model.check_params(scene["params"]):
            raise ConfigError(f"config key scenes.{name}.params.{key} = {value!r}: {why}")
        if scene.get("threads", 1) != 1 and not model.USES_FFT:
            raise ConfigError(
                f"config key scenes.{name}.threads = {scene['threads']!r}: the {scene['model']} model has no "
                "FFTs to thread (1 only)"
            )
        _check_samples(scene, name)
    check_figures(config)
    variants(config, validate)  # the study's variants are scenes: each is checked as one
    if config.get("finite_size", {}).get("families"):
        from .analysis.finite_size import families

        families(config)


def _check_samples(scene: dict, name: str) -> None:
    """Disorder samples need quenched disorder (a ``disorder_seed`` parameter) and T = 0."""
    K = scene.get("disorder_samples", 1)
    if K == 1:
        return
    where = f"config key scenes.{name}.disorder_samples = {K}"
    if "disorder_seed" not in model_defaults(scene["model"]):
        raise ConfigError(f"{where}: the {scene['model']} model has no quenched disorder (no disorder_seed)")
    if 0 not in scene["temperatures"]:
        raise ConfigError(f"{where}: the samples rerun the T = 0 points, and the scene has none")


def point_arguments(config: dict, p: Point, with_accuracy: bool = True) -> list[str]:
    """The ``key=value`` arguments of ``yielding simulate`` for one point (exact values, repr)."""
    spec = config["scenes"][p.scene]
    accuracy = spec["accuracy"] if with_accuracy else {}
    args = {**spec["params"], **accuracy, "T": p.T, p.drive: p.value, "seed": spec["seed"]}
    if spec.get("threads", 1) != 1:  # one thread, the default, is left out: the arguments stay as before threads
        args["threads"] = spec["threads"]
    return [f"{k}={v!r}" if isinstance(v, float) else f"{k}={v}" for k, v in args.items()]
