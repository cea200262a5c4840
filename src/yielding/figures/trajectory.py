"""Fig. 10: the Prandtl-Tomlinson particle at T = 0, a = 0, slowly and quickly driven."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..models.pt import potential_energy
from .output import save


def trajectory(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """Left: the periodic part of the potential, ``V(x) - <V'> x``, rotated by 90 degrees.
    Right: ``x`` and ``w`` against the driver's advance ``b gdot t``, slowest drive in black.

    ``inputs``: one trajectory table per strain rate.
    """
    runs = sorted((pd.read_parquet(p) for p in inputs), key=lambda df: df["gdot"].iloc[0])
    fig, (ax_v, ax_t) = plt.subplots(
        1, 2, figsize=(8, 4.2), sharey=True, gridspec_kw={"width_ratios": [1, 3]}, constrained_layout=True
    )
    first = runs[0]
    potential, omega = first["potential"].iloc[0], first["omega"].iloc[0]
    top = max(float(df["w"].max()) for df in runs)
    x = np.linspace(0.0, np.ceil(top), 2000)
    period_avg = potential_energy(1.0, potential, omega)  # V(1) - V(0) = -<-V'> over a period
    v = potential_energy(x, potential, omega) - period_avg * x
    ax_v.plot(v, x, color="gray")
    ax_v.set_xlabel(r"$V(x) - \langle V' \rangle x$")
    ax_v.set_ylabel("position")
    numbers = [pd.DataFrame({"curve": "V", "gdot": np.nan, "strain": v, "position": x})]
    for df, color in zip(runs, ["black", "tab:red", "tab:blue", "tab:green"], strict=False):
        g = df["gdot"].iloc[0]
        ax_t.plot(df["strain"], df["x"], color=color, lw=1.2, label=rf"$x$, $\dot\gamma$ = {g:g}")
        ax_t.plot(df["strain"], df["w"], color=color, lw=0.8, ls="--", label=rf"$w$, $\dot\gamma$ = {g:g}")
        for curve in ("x", "w"):
            numbers.append(pd.DataFrame({"curve": curve, "gdot": g, "strain": df["strain"], "position": df[curve]}))
    ax_t.set_xlabel(r"$b \dot\gamma t$")
    ax_t.legend(fontsize=7)
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name), pdf)
