"""The free collapse fit of one scene: its quality landscape over (psi, 1/alpha) and its collapse."""

import json

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from scipy.stats import chi2

from ..analysis.collapse import collapse
from ..analysis.collapse_curves import selected_rows
from ..analysis.records import CollapseFit
from .output import save, temperature_colors


def _ellipse(samples: pd.DataFrame, level: float, n: int = 200) -> np.ndarray:
    """The ``level`` region of a normal law with the replicas' mean and covariance:
    ``(p - mean)^T cov^-1 (p - mean) = chi2_2^-1(level)``, as (n, 2) points."""
    mean = samples.mean().to_numpy()
    vals, vecs = np.linalg.eigh(np.cov(samples.to_numpy().T))
    phi = np.linspace(0, 2 * np.pi, n)
    circle = np.stack([np.cos(phi), np.sin(phi)]) * np.sqrt(chi2.ppf(level, 2) * np.clip(vals, 0, None))[:, None]
    return (vecs @ circle).T + mean


def _landscape_panel(ax, fit, land) -> list[pd.DataFrame]:
    grid = land[land["part"] == "grid"].pivot(index="inv_alpha", columns="psi", values="S")
    boot = land[land["part"] == "bootstrap"]
    shown = np.ma.masked_greater_equal(np.log10(grid.to_numpy()), 11.0)  # no overlap: masked
    mesh = ax.pcolormesh(grid.columns, grid.index, shown, shading="nearest", cmap="viridis")
    plt.colorbar(mesh, ax=ax, label=r"$\log_{10} S$ (min over $\sigma_c$)")
    ax.plot(boot["psi"], boot["inv_alpha"], ".", color="white", ms=2, alpha=0.6, label="bootstrap replicas")
    curves = []
    for level, ls in ((0.6827, "-"), (0.9545, "--")):
        e = _ellipse(boot[["psi", "inv_alpha"]], level)
        ax.plot(e[:, 0], e[:, 1], ls, color="white", lw=1, label=f"{100 * level:.0f} % region")
        curves.append(pd.DataFrame({"curve": f"region_{level:g}", "psi": e[:, 0], "inv_alpha": e[:, 1]}))
    label = (
        rf"fit: $\psi$ = {fit.psi:.3g} ± {fit.psi_err:.2g}, "
        rf"$1/\alpha$ = {fit.inv_alpha:.3g} ± {fit.inv_alpha_err:.2g}"
    )
    ax.plot(fit.psi, fit.inv_alpha, "*", color="red", ms=12, label=label)
    window = land[land["part"] == "window"]
    if len(window):
        sys = rf" (window ± {fit.psi_window_sys:.2g}, ± {fit.inv_alpha_window_sys:.2g})"
        ax.plot(
            window["psi"],
            window["inv_alpha"],
            "D",
            mfc="none",
            color="orange",
            ms=6,
            label="fits less one edge of the window" + sys,
        )
    if np.isfinite(fit.theory_psi):
        theory = rf"theory: $\psi$ = {fit.theory_psi:.4g}, $1/\alpha$ = {fit.theory_inv_alpha:.4g}"
        ax.plot(fit.theory_psi, fit.theory_inv_alpha, "X", color="magenta", ms=10, label=theory)
    ax.set_xlim(grid.columns.min(), grid.columns.max())
    ax.set_ylim(grid.index.min(), grid.index.max())
    ax.set_xlabel(r"$\psi$")
    ax.set_ylabel(r"$1/\alpha$")
    ax.legend(fontsize=6, loc="upper left", facecolor="0.6")
    return [land.rename(columns={"part": "curve"}), *curves]


def collapse_quality(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """(a) log10 of the Houdayer-Hartmann measure S, minimised over sigma_c, over (psi, 1/alpha),
    with the best fit, the bootstrap replicas, their 68 % and 95 % regions, the fits less one
    edge of the window (the systematic error's variants) and the theory;
    (b) the collapse ``gdot / T^psi`` against ``(sigma - sigma_c) / T^(1/alpha)`` at the fitted
    exponents and sigma_c: the points the fit used in colour, the others grey.

    ``inputs``: the scene's flow curve, its collapse fit, the fit's landscape.
    """
    table = pd.read_parquet(inputs[0])
    fit = CollapseFit.from_row(pd.read_parquet(inputs[1]).iloc[0])
    land = pd.read_parquet(inputs[2])
    fig, (ax_s, ax_c) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    numbers = [p.assign(panel="a") for p in _landscape_panel(ax_s, fit, land)]
    ax_s.set_title(f"(a) collapse measure, S_min = {fit.S_min:.3g} at {fit.n_overlap} points", fontsize=9)
    flowing = table[(table["T"] > 0) & (table["gdot"] > 0)]
    used = selected_rows(table, **json.loads(fit.selection))
    colors = temperature_colors(table["T"])
    for rows, faded in ((flowing.drop(used.index), True), (used, False)):
        scaled = collapse(rows, fit.sigma_c, fit.psi, fit.inv_alpha)
        for T, pts in scaled.groupby("T"):
            ax_c.errorbar(
                pts["x"],
                pts["y"],
                xerr=pts["x_err"],
                yerr=pts["y_err"],
                fmt="o",
                ms=4,
                color="lightgray" if faded else colors[T],
                label=None if faded else f"T = {T:g}",
            )
        numbers.append(scaled.assign(panel="b", curve="unused" if faded else "used"))
    ax_c.set_yscale("log")
    ax_c.axvline(0.0, color="gray", ls=":", lw=1)
    ax_c.set_xlabel(rf"$(\sigma - \sigma_c) / T^{{{fit.inv_alpha:.3g}}}$")
    ax_c.set_ylabel(rf"$\dot\gamma / T^{{{fit.psi:.3g}}}$")
    title = rf"(b) collapse at the fit, $\sigma_c$ = {fit.sigma_c:.4g} ± {fit.sigma_c_err:.2g}"
    ax_c.set_title(title, fontsize=9)
    ax_c.legend(fontsize=7)
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name, scene=fit.scene), pdf)
