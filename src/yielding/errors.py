"""Errors the models and the pipeline raise, defined once for all of them."""


class ConfigError(ValueError):
    """Input the pipeline refuses (a configuration, a command's argument or file), with the
    offending key, value or file in the message; the command exits with status 2."""


class BadState(ConfigError):
    """A start state a model's system cannot take (another model's, another lattice's)."""


class NonFiniteState(FloatingPointError):
    """A step produced a non-finite value; the run must stop and write nothing.

    The message names the step (or the last step before the check that caught it), the site
    where the lattice models found the first non-finite value, and the point's parameters.
    """


class Refused(ValueError):
    """The data cannot give what was asked (too few points, no overlap, no power law): the
    message says what is missing; the command exits with status 2 and writes nothing."""
