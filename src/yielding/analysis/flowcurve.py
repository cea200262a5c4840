"""Flow-curve tables: the points of one scene, one row each, in (T, driving value) order."""

import pandas as pd

from ..errors import Refused

COLUMNS = ["T", "gdot", "sigma"]


def flow_curve(points: pd.DataFrame) -> pd.DataFrame:
    """Every point row of a scene, sorted by temperature then strain rate.

    Each row has ``T``, ``gdot`` and ``sigma``, the measured one of the two with its
    standard error (``sigma_err`` or ``gdot_err``), and the point's provenance.
    """
    missing = [c for c in COLUMNS if c not in points]
    if missing:
        raise Refused(f"point tables lack columns {missing}")
    return points.sort_values(["T", "gdot", "sigma"], kind="stable").reset_index(drop=True)
