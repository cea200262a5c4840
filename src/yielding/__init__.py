"""Thermal rounding of the yielding transition: models, steady states, fits and figures."""

__version__ = "0.1.0"
