"""Fig. 9: the master curves of several scenes, a panel each, with their fits."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..analysis.master_curve import master_points, master_y
from ..analysis.records import MasterCurveFit
from .output import save, temperature_colors


def master_curve(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """One panel per scene, in the figure's order: ``y = [sigma(gdot, 0) - sigma(gdot, T)] / T^(1/alpha)``
    against ``x = gdot / T^psi`` (log-log; points with y <= 0 are in the table only), a colour per T,
    and the fit ``y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha)``, with the theory's exponents.

    ``inputs``: for each scene, its flow curve, its T = 0 fit and its master-curve fit.
    """
    n = len(inputs) // 3
    fig, axes = plt.subplots(1, n, figsize=(5 * n, 4.3), constrained_layout=True, squeeze=False)
    numbers = []
    for k, ax in enumerate(axes[0]):
        label = "abcdefgh"[k]
        table = pd.read_parquet(inputs[3 * k])
        fit_T0 = pd.read_parquet(inputs[3 * k + 1]).iloc[0]
        fit = MasterCurveFit.from_row(pd.read_parquet(inputs[3 * k + 2]).iloc[0])
        points = master_points(table, fit_T0, fit.psi, fit.inv_alpha)
        colors = temperature_colors(points["T"])
        for T, pts in points.groupby("T"):
            pts = pts[pts["y"] > 0]
            ax.errorbar(pts["x"], pts["y"], yerr=pts["y_err"], fmt="o", ms=4, color=colors[T], label=f"T = {T:g}")
        x = np.geomspace(points["x"].min(), points["x"].max(), 200)
        y = master_y(x, fit.C, fit.C_prime, fit.kappa, fit.inv_alpha)
        ax.plot(
            x,
            y,
            "-",
            color="gray",
            lw=1.5,
            label=f"C = {fit.C:.3g}, C' = {fit.C_prime:.3g}, $\\kappa$ = {fit.kappa:.3g}",
        )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(rf"$x = \dot\gamma / T^{{{fit.psi:.4g}}}$")
        ax.set_ylabel(rf"$y = [\sigma(\dot\gamma, 0) - \sigma] / T^{{{fit.inv_alpha:.4g}}}$")
        ax.set_title(f"({label}) {fit.scene}, chi2/dof = {fit.chi2 / max(fit.dof, 1):.3g}", fontsize=9)
        ax.legend(fontsize=6)
        numbers += [
            points.assign(panel=label, scene=fit.scene, curve="data"),
            pd.DataFrame({"panel": label, "scene": fit.scene, "curve": "fit", "x": x, "y": y}),
        ]
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name), pdf)
