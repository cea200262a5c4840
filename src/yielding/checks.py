"""Checks of a config entry's values that its schema cannot state, each raising
:class:`yielding.errors.ConfigError` with the key and the value."""

from .errors import ConfigError


def ordered(spec: dict, where: str, low: str, high: str) -> None:
    """``spec[low] < spec[high]`` where both are given."""
    if low in spec and high in spec and not spec[low] < spec[high]:
        raise ConfigError(
            f"config key {where}.{low} = {spec[low]!r}, {where}.{high} = {spec[high]!r}: must be {low} < {high}"
        )


def positive_range(spec: dict, where: str, key: str) -> None:
    """``0 < low < high`` of a [low, high] entry, where it is given."""
    lo, hi = spec.get(key, (1, 2))
    if not 0 < lo < hi:
        raise ConfigError(f"config key {where}.{key} = {spec[key]!r}: needs 0 < low < high")
