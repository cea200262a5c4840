"""The one string form of a number in file names, wildcards and random-stream keys."""


def fmt(x: float) -> str:
    """``%.6g`` (``0.3``, ``1e-05``), never a float repr: the same value, the same key."""
    return f"{float(x):.6g}"
