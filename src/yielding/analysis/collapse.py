"""Thermal-rounding collapse ``gdot = T^psi G((sigma - sigma_c) / T^(1/alpha))``."""

import numpy as np
import pandas as pd


def collapse(table: pd.DataFrame, sigma_c: float, psi: float, inv_alpha: float) -> pd.DataFrame:
    """Scaled variables of the T > 0 points: ``x = (sigma - sigma_c) / T^(1/alpha)``, ``y = gdot / T^psi``.

    The measured variable's error bar is scaled with it; the other one is exact.
    """
    rows = table[table["T"] > 0]
    T = rows["T"].to_numpy(float)
    sx, sy = T**inv_alpha, T**psi
    out = pd.DataFrame(
        {
            "T": T,
            "x": (rows["sigma"].to_numpy(float) - sigma_c) / sx,
            "y": rows["gdot"].to_numpy(float) / sy,
            "x_err": rows["sigma_err"].to_numpy(float) / sx if "sigma_err" in rows else np.zeros(len(rows)),
            "y_err": rows["gdot_err"].to_numpy(float) / sy if "gdot_err" in rows else np.zeros(len(rows)),
        }
    )
    return out.fillna({"x_err": 0.0, "y_err": 0.0})
