"""The models of the pipeline, by the name a scene gives them."""

from . import pt

MODELS = {"pt": pt}
