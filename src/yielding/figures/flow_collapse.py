"""Flow curves at several temperatures and their thermal-rounding collapse (Figs. 1-3, 5-7, 11)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..analysis.collapse import collapse
from ..analysis.fits import sigma_of_gdot
from .output import save, temperature_colors


def flow_collapse(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """(a) gdot against sigma, log-lin, one curve per T, with the T = 0 fit; (b) ``gdot / T^psi``
    against ``(sigma - sigma_c) / T^(1/alpha)`` with the figure's exponents.

    ``inputs``: the scene's flow-curve table, then (optionally) its T = 0 fit.
    """
    table = pd.read_parquet(inputs[0])
    fit = pd.read_parquet(inputs[1]).iloc[0] if len(inputs) > 1 else None
    sigma_c = fit["sigma_c"] if spec.get("sigma_c", "fit") == "fit" else float(spec["sigma_c"])
    psi, inv_alpha = spec["psi"], spec["inv_alpha"]
    colors = temperature_colors(table["T"])
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    numbers = []

    for T, rows in table.groupby("T"):
        ax_a.errorbar(
            rows["sigma"],
            rows["gdot"],
            xerr=rows.get("sigma_err"),
            yerr=rows.get("gdot_err"),
            fmt="o-" if T > 0 else "s-",
            ms=4,
            lw=1,
            color=colors[T],
            label=f"T = {T:g}",
        )
        numbers.append(
            pd.DataFrame(
                {
                    "panel": "a",
                    "T": T,
                    "x": rows["sigma"],
                    "y": rows["gdot"],
                    "x_err": rows.get("sigma_err", 0.0),
                    "y_err": rows.get("gdot_err", 0.0),
                }
            )
        )
    if fit is not None:
        g = np.geomspace(fit["gdot_min"], fit["gdot_max"], 100)
        s = sigma_of_gdot(g, fit["sigma_c"], fit["beta"], np.log(fit["A"]))
        ax_a.plot(
            s,
            g,
            "--",
            color="gray",
            lw=1.5,
            label=f"T = 0 fit: $\\sigma_c$ = {fit['sigma_c']:.4f}, $\\beta$ = {fit['beta']:.2f}",
        )
        numbers.append(pd.DataFrame({"panel": "a_fit", "T": 0.0, "x": s, "y": g, "x_err": 0.0, "y_err": 0.0}))
    ax_a.axvline(sigma_c, color="gray", ls=":", lw=1)
    ax_a.set_yscale("log")
    ax_a.set_xlabel(r"$\sigma$")
    ax_a.set_ylabel(r"$\dot\gamma$")
    ax_a.set_title("(a) flow curves")
    ax_a.legend(fontsize=7)

    scaled = collapse(table, sigma_c, psi, inv_alpha)
    for T, rows in scaled.groupby("T"):
        ax_b.errorbar(
            rows["x"],
            rows["y"],
            xerr=rows["x_err"],
            yerr=rows["y_err"],
            fmt="o",
            ms=4,
            color=colors[T],
            label=f"T = {T:g}",
        )
    numbers.append(scaled.assign(panel="b"))
    ax_b.set_yscale("log")
    ax_b.axvline(0.0, color="gray", ls=":", lw=1)
    ax_b.set_xlabel(rf"$(\sigma - \sigma_c) / T^{{{inv_alpha:.4g}}}$")
    ax_b.set_ylabel(rf"$\dot\gamma / T^{{{psi:.4g}}}$")
    ax_b.set_title(rf"(b) collapse, $\psi$ = {psi:.4g}, $1/\alpha$ = {inv_alpha:.4g}, $\sigma_c$ = {sigma_c:.4f}")
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name, sigma_c=sigma_c), pdf)
