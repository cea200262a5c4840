"""The flow curves a collapse fit reads (:mod:`.collapse_fit`): the T > 0 rows a figure's
selection keeps, refused when too few to measure a collapse, as arrays per curve."""

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import pandas as pd

from ..errors import Refused

MIN_TEMPERATURES = 2
MIN_PER_CURVE = 2
MIN_POINTS = 6


@dataclass(frozen=True)
class Curves:
    """Flow-curve points at T > 0, sorted by T then by the imposed variable."""

    T: np.ndarray
    imposed: np.ndarray
    measured: np.ndarray
    err: np.ndarray
    measured_name: str  # "sigma" (gdot imposed) or "gdot" (sigma imposed)

    @property
    def sigma(self) -> np.ndarray:
        return self.measured if self.measured_name == "sigma" else self.imposed

    @property
    def gdot(self) -> np.ndarray:
        return self.imposed if self.measured_name == "sigma" else self.measured

    @cached_property
    def starts(self) -> np.ndarray:
        """Index of each curve's first point, and the number of points."""
        return np.flatnonzero(np.r_[True, np.diff(self.T) != 0, True])

    def resampled(self, rng: np.random.Generator, scale: float) -> "Curves":
        """The same points with the measured values redrawn within ``scale`` times their error
        bars (gdot in ln gdot, where its error is ``err / gdot``)."""
        z = scale * rng.standard_normal(len(self.T))
        if self.measured_name == "sigma":
            measured = self.measured + self.err * z
        else:
            measured = self.measured * np.exp(self.err / self.measured * z)
        return Curves(self.T, self.imposed, measured, self.err, self.measured_name)

    def kept(self, keep: np.ndarray) -> "Curves | None":
        """The points where ``keep`` holds, on curves that keep 2 or more of them; None where that
        leaves fewer than 2 curves or 6 points (as :func:`selected_rows` refuses)."""
        T = self.T[keep]
        values, counts = np.unique(T, return_counts=True)
        keep = keep & np.isin(self.T, values[counts >= MIN_PER_CURVE])
        if len(np.unique(self.T[keep])) < MIN_TEMPERATURES or keep.sum() < MIN_POINTS:
            return None
        return Curves(self.T[keep], self.imposed[keep], self.measured[keep], self.err[keep], self.measured_name)


def selected_rows(
    table: pd.DataFrame,
    T_max: float = np.inf,
    sigma_min: float = -np.inf,
    sigma_max: float = np.inf,
    gdot_min: float = 0.0,
    gdot_max: float = np.inf,
    min_snr: float = 3.0,
) -> pd.DataFrame:
    """The flow-curve rows a collapse fit uses: ``0 < T <= T_max``, sigma and gdot inside their
    bounds, a measured gdot at least ``min_snr`` times its error (its logarithm is taken), on
    curves of 2 or more such points. Refuses data that cannot constrain the fit: fewer than 2
    such curves, or fewer than 6 points."""
    g, s = table["gdot"], table["sigma"]
    keep = (table["T"] > 0) & (table["T"] <= T_max) & (g > 0) & (g >= gdot_min) & (g <= gdot_max)
    keep &= (s >= sigma_min) & (s <= sigma_max)
    if table["observable"].iloc[0] == "gdot":
        keep &= g >= min_snr * table["gdot_err"]
    rows = table[keep]
    counts = rows.groupby("T").size()
    rows = rows[rows["T"].isin(counts.index[counts >= MIN_PER_CURVE])]
    if rows["T"].nunique() < MIN_TEMPERATURES:
        raise Refused(
            f"collapse fit: needs flow curves at {MIN_TEMPERATURES} or more temperatures T > 0 with "
            f"{MIN_PER_CURVE} or more points each; the selection (T <= {T_max:g}, {sigma_min:g} <= sigma <= "
            f"{sigma_max:g}, {gdot_min:g} <= gdot <= {gdot_max:g}) has points per T {counts.to_dict()}"
        )
    if len(rows) < MIN_POINTS:
        raise Refused(f"collapse fit: {len(rows)} points selected; at least {MIN_POINTS} needed")
    return rows


def select(table: pd.DataFrame, **selection) -> Curves:
    """The :class:`Curves` of :func:`selected_rows` (same keywords)."""
    rows = selected_rows(table, **selection)
    measured = rows["observable"].iloc[0]
    imposed = "gdot" if measured == "sigma" else "sigma"
    rows = rows.sort_values(["T", imposed])
    return Curves(
        rows["T"].to_numpy(float),
        rows[imposed].to_numpy(float),
        rows[measured].to_numpy(float),
        rows[f"{measured}_err"].to_numpy(float),
        measured,
    )
