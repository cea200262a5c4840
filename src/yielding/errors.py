"""Errors the models raise, defined once for all of them."""


class NonFiniteState(FloatingPointError):
    """A step produced a non-finite value; the run must stop and write nothing.

    The message names the step (or the last step before the check that caught it), the site
    where the lattice models found the first non-finite value, and the point's parameters.
    """


class Refused(ValueError):
    """The data cannot give what was asked (too few points, no overlap, no power law): the
    message says what is missing; the command exits with status 2 and writes nothing."""
