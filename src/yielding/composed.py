"""A config as the workflow and the command line use it, composed in one step: validated (schema
defaults filled in, then the physical checks), then its accuracy study's variant scenes, then
its scenes' disorder samples. Jobs look scenes up in :attr:`Composed.every`; targets and figures
name only the config's own."""

from dataclasses import dataclass

from . import config as cfg
from . import study
from .errors import ConfigError
from .scenes import sample_scenes


@dataclass(frozen=True)
class Composed:
    config: dict  # validated, defaults filled in
    study: dict  # the study's variant scenes, {name: {scene, base, knob, value}}
    every: dict  # config with the variants' and the samples' scenes among its own


def compose(config: dict, validate=cfg.validate) -> Composed:
    """``config`` composed; ``validate`` (config -> validated config, :class:`ConfigError`) is the
    workflow's Snakemake validator where it runs, :func:`yielding.config.validate` elsewhere."""
    config = validate(config)
    variants = study.variants(config)
    scenes = config["scenes"] | sample_scenes(config) | {n: v["scene"] for n, v in variants.items()}
    return Composed(config, variants, config | {"scenes": scenes})


def read(path) -> Composed:
    """The config in the YAML file ``path``, composed (:class:`ConfigError` naming the file)."""
    import yaml

    try:
        with open(path) as f:
            config = yaml.safe_load(f)
    except OSError as err:
        raise ConfigError(f"{path} cannot be read: {err.strerror}") from None
    except yaml.YAMLError as err:
        raise ConfigError(f"{path} is not valid YAML: {' '.join(str(err).split())}") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path} is not a text file: a config is YAML") from None
    if config is None:
        raise ConfigError(f"{path} is empty: a config is a YAML mapping (scenes:, figures:)")
    if not isinstance(config, dict):
        raise ConfigError(f"{path}: the top level is {type(config).__name__}, not a mapping (scenes:, figures:)")
    return compose(config)
