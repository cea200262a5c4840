"""The finite-size study: sigma_c, the T = 0 beta, psi and 1/alpha against 1/L, with the
extrapolation ``x(L) = x_inf + c L^-omega`` of each family and the theory's values."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ..analysis.finite_size import QUANTITIES
from .output import save

LABELS = {
    "sigma_c": r"$\sigma_c$ (T = 0)",
    "beta": r"$\beta$ (T = 0)",
    "psi": r"$\psi$ (free collapse)",
    "inv_alpha": r"$1/\alpha$ (free collapse)",
}


def sizes_figure(sizes: pd.DataFrame, extrapolation: pd.DataFrame, pdf) -> None:
    """:func:`draw`, written: the PDF, the PNG and ``sizes`` as the Parquet of the plotted numbers."""
    save(draw(sizes, extrapolation), sizes, pdf)


def draw(sizes: pd.DataFrame, extrapolation: pd.DataFrame) -> Figure:
    """One panel per quantity against ``1/L``: each family's values with their errors (one
    colour a family), its extrapolation as a line from the largest 1/L to 0 with ``x_inf`` and
    its error at 0 (open where the check without the smallest L fails), and the theory's value
    (the paper's for sigma_c) dashed in the family's colour."""
    fig = Figure(figsize=(4.2 * len(QUANTITIES), 4), layout="constrained")
    axes = fig.subplots(1, len(QUANTITIES))
    families = list(dict.fromkeys(sizes["family"]))
    colors = {f: plt.get_cmap("tab10")(i) for i, f in enumerate(families)}
    for ax, (name, (value, error, _)) in zip(axes, QUANTITIES.items(), strict=True):
        for family in families:
            rows = sizes[sizes["family"] == family]
            if value not in rows or not np.isfinite(rows[value].to_numpy(float)).any():
                continue
            color = colors[family]
            ax.errorbar(1 / rows["L"], rows[value], yerr=rows[error], fmt="o", color=color, label=family)
            fit = extrapolation[(extrapolation["family"] == family) & (extrapolation["quantity"] == name)]
            if len(fit) and np.isfinite(fit["x_inf"].iloc[0]):
                f = fit.iloc[0]
                x = np.linspace(0, 1 / rows["L"].min(), 50)
                ax.plot(x, f["x_inf"] + f["c"] * x ** f["omega"], "-", color=color, lw=1)
                ax.errorbar(
                    [0],
                    [f["x_inf"]],
                    yerr=[f["x_inf_err"]],
                    fmt="s",
                    color=color,
                    mfc=color if f["stable"] else "white",
                    capsize=3,
                )
            if np.isfinite(theory := float(fit["theory"].iloc[0]) if len(fit) else np.nan):
                ax.axhline(theory, ls="--", color=color, lw=1)
        ax.set_xlabel("1 / L")
        ax.set_ylabel(LABELS[name])
        ax.set_xlim(left=-0.002)
    axes[0].legend(fontsize=7)
    fig.suptitle("Finite size: values at each L, extrapolation x_inf + c / L^omega (squares), theory dashed")
    return fig
