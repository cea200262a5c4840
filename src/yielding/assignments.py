"""A point's ``key=value`` arguments (``yielding simulate pt T=0.001 gdot=1e-3``): checked
against the schema of the model's parameters and the accuracy keys, defaults filled in; a bad
one raises :class:`ConfigError` naming it."""

import re

import jsonschema

from . import config as cfg
from .models import MODELS


def point_schema(model: str, extra: dict) -> dict:
    """Schema of the ``key=value`` arguments of one point of ``model``."""
    defs = cfg.load_schema()["$defs"]
    drive = MODELS[model].DRIVE
    scene = defs["scene"]["properties"]
    props = {
        "T": {**scene["temperatures"]["items"], "default": 0.0, "description": "temperature"},
        drive: {**defs["grid"]["oneOf"][0]["items"], "description": scene[drive]["description"]},
        "seed": {**scene["seed"], "default": 0},
        **({"threads": scene["threads"]} if MODELS[model].USES_FFT else {}),
        **defs[f"{model}_params"]["properties"],
        **extra,
    }
    return {"type": "object", "additionalProperties": False, "required": [drive], "properties": props}


def _parse_value(text: str):
    """An integer, a number, or the text itself."""
    if re.fullmatch(r"[-+]?\d+", text):
        return int(text)
    try:
        return float(text)
    except ValueError:
        return text


def parse_assignments(model: str, assignments: list[str], extra: dict) -> dict:
    """Validated ``key=value`` arguments with defaults filled in; :class:`ConfigError` names the bad one."""
    if model not in MODELS:
        raise cfg.ConfigError(f"model {model!r} is unknown; models: {sorted(MODELS)}")
    values = {}
    for item in assignments:
        key, sep, text = item.partition("=")
        if not sep:
            raise cfg.ConfigError(f"argument {item!r} is not key=value")
        if key in values:
            raise cfg.ConfigError(f"key {key!r} given twice ({key}={values[key]!r}, then {item}): give it once")
        values[key] = _parse_value(text)
    cfg.check_finite(values)
    schema = point_schema(model, extra)
    for key in schema["required"]:
        if key not in values:
            raise cfg.ConfigError(f"model {model}: the argument {key}=VALUE is required")
    for key in values:
        if key not in schema["properties"]:
            raise cfg.ConfigError(f"key {key!r} is unknown for model {model}; keys: {sorted(schema['properties'])}")
    for key, sub in schema["properties"].items():
        if key not in values and "default" in sub:
            values[key] = sub["default"]
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema).iter_errors(values))
    if error is not None:
        raise cfg.ConfigError(cfg.error_message(error))
    for key, sub in schema["properties"].items():
        if sub.get("type") == "number":
            values[key] = float(values[key])
    return values


def split(model: str, values: dict, extra: dict):
    """(model parameters, point keys) of a validated assignment."""
    params_keys = cfg.load_schema()["$defs"][f"{model}_params"]["properties"]
    params = {k: values[k] for k in params_keys}
    for key, value, why in MODELS[model].check_params(params):
        raise cfg.ConfigError(f"key {key} = {value!r}: {why}")
    rest = {k: v for k, v in values.items() if k not in params_keys}
    return params, rest


def parameter_help() -> str:
    """Every model's parameters and the accuracy keys, with their defaults (the help of simulate)."""
    defs = cfg.load_schema()["$defs"]
    lines = ["models and their parameters (key=value, default in brackets):"]
    for model, mod in MODELS.items():
        lines.append(f"\n  {model}: {defs[f'{model}_params']['description']}")
        lines.append(f"    {mod.DRIVE} (required): imposed {mod.DRIVE}; T [0]: temperature; seed [0]")
        for key, sub in defs[f"{model}_params"]["properties"].items():
            lines.append(f"    {key} [{sub.get('default')}]: {sub.get('description', '')}")
    lines.append("\n  accuracy (every model):")
    for key, sub in defs["accuracy"]["properties"].items():
        lines.append(f"    {key} [{sub.get('default')}]: {sub.get('description', '')}")
    return "\n".join(lines)


def parse_point(model: str, assignments: list[str]):
    """(values, params, rest, accuracy) of a point's ``key=value`` arguments, accuracy keys included."""
    acc_props = cfg.load_schema()["$defs"]["accuracy"]["properties"]
    values = parse_assignments(model, assignments, acc_props)
    params, rest = split(model, values, acc_props)
    return values, params, rest, cfg.accuracy(**{k: rest.pop(k) for k in acc_props})
