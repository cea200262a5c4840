"""The JSON schema of the configuration, ``config.schema.yaml`` next to this file: the one source
of every key, type, range and default (:mod:`yielding.config` validates with it)."""

import copy
import functools
from pathlib import Path

import yaml

SCHEMA_PATH = Path(__file__).with_name("config.schema.yaml")


def load_schema() -> dict:
    """The schema, parsed once a process (libyaml's parser where present); a copy per call."""
    return copy.deepcopy(_parsed_schema())


@functools.cache
def _parsed_schema() -> dict:
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    return yaml.load(SCHEMA_PATH.read_text(), Loader=loader)
