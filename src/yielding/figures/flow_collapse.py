"""Flow curves at several temperatures and their thermal-rounding collapse (Figs. 1-3, 5-7, 11)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..analysis.collapse import collapse
from ..analysis.fits import sigma_T0
from ..analysis.records import FlowCollapseFit
from .output import save, temperature_colors

TITLES = {"lin": "flow curves", "log": "flow curves, log-lin", "collapse": "collapse"}


def _flow_panel(ax, table, fit, sigma_c, colors, log: bool) -> list[pd.DataFrame]:
    numbers = []
    for T, rows in table.groupby("T"):
        if log:
            rows = rows[rows["gdot"] > 0]  # arrested points (gdot = 0) have no place on a log axis
        ax.errorbar(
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
        s = sigma_T0(g, fit)
        shape = "flat, no $\\beta$" if fit.get("shape") == "flat" else f"$\\beta$ = {fit['beta']:.2f}"
        label = f"T = 0 fit: $\\sigma_c$ = {fit['sigma_c']:.4f}, {shape}"
        ax.plot(s, g, "--", color="gray", lw=1.5, label=label)
        numbers.append(pd.DataFrame({"T": 0.0, "x": s, "y": g, "x_err": 0.0, "y_err": 0.0, "curve": "fit"}))
    ax.axvline(sigma_c, color="gray", ls=":", lw=1)
    if log:
        ax.set_yscale("log")
    ax.set_xlabel(r"$\sigma$")
    ax.set_ylabel(r"$\dot\gamma$")
    ax.legend(fontsize=7)
    return numbers


def _collapse_panel(ax, table, sigma_c, psi, inv_alpha, colors, fontsize=10) -> pd.DataFrame:
    """gdot / T^psi against (sigma - sigma_c) / T^(1/alpha) of the flowing T > 0 points."""
    scaled = collapse(table[table["gdot"] > 0], sigma_c, psi, inv_alpha)
    for T, rows in scaled.groupby("T"):
        ax.errorbar(
            rows["x"],
            rows["y"],
            xerr=rows["x_err"],
            yerr=rows["y_err"],
            fmt="o",
            ms=4,
            color=colors[T],
            label=f"T = {T:g}",
        )
    ax.set_yscale("log")
    ax.axvline(0.0, color="gray", ls=":", lw=1)
    ax.set_xlabel(rf"$(\sigma - \sigma_c) / T^{{{inv_alpha:.4g}}}$", fontsize=fontsize)
    ax.set_ylabel(rf"$\dot\gamma / T^{{{psi:.4g}}}$", fontsize=fontsize)
    return scaled


def _effective_beta_inset(ax, table, eff: FlowCollapseFit, colors) -> pd.DataFrame:
    """Inset: the collapse at the effective beta of the T = 0 points over [dsigma_min, dsigma_max] of
    sigma - sigma_c, alpha kept and ``psi = beta_eff / alpha`` (Fig. 4)."""
    inset = ax.inset_axes([0.55, 0.08, 0.42, 0.42])
    scaled = _collapse_panel(inset, table, eff.sigma_c, eff.psi, eff.inv_alpha, colors, fontsize=6)
    inset.tick_params(labelsize=6)
    inset.set_title(
        rf"$\beta_{{eff}}$ = {eff.beta_eff:.3g} ± {eff.beta_eff_err:.2g} over "
        f"[{eff.dsigma_min:g}, {eff.dsigma_max:g}]",
        fontsize=6,
    )
    return scaled.assign(kind="collapse_effective_beta", beta_eff=eff.beta_eff, psi=eff.psi)


def flow_collapse(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """Panels named by ``spec["panels"]``: gdot against sigma on linear (``lin``) or
    log (``log``) axes, one curve per T with the T = 0 fit, and ``collapse``:
    ``gdot / T^psi`` against ``(sigma - sigma_c) / T^(1/alpha)`` with the figure's exponents, and
    with ``effective_beta``, an inset at the effective beta of the T = 0 points (Fig. 4); then one
    more collapse panel for each of ``extra_collapses`` (Fig. 5's wrong exponents).

    ``inputs``: the scene's flow-curve table, the figure's fit (:class:`FlowCollapseFit`: sigma_c,
    S of each collapse, the effective beta), then (optionally) the scene's T = 0 fit.
    """
    table = pd.read_parquet(inputs[0])
    rows = [FlowCollapseFit.from_row(r) for _, r in pd.read_parquet(inputs[1]).iterrows()]
    fit = pd.read_parquet(inputs[2]).iloc[0] if len(inputs) > 2 else None
    main = next(r for r in rows if r.collapse == "collapse")
    extras = [r for r in rows if r.collapse == "extra"]
    effective = [r for r in rows if r.collapse == "effective_beta"]
    sigma_c = main.sigma_c
    extra = spec.get("extra_collapses", [])
    panels = spec.get("panels", ["log", "collapse"]) + ["extra"] * len(extra)
    colors = temperature_colors(table["T"])
    fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4.2), constrained_layout=True, squeeze=False)
    numbers = []
    for label, (ax, panel) in zip("abcdef", zip(axes[0], panels, strict=True), strict=False):
        if panel in ("collapse", "extra"):
            shown = main if panel == "collapse" else extras.pop(0)
            what = "collapse" if panel == "collapse" else extra.pop(0).get("title", "collapse")
            p, ia, S = shown.psi, shown.inv_alpha, shown.S
            parts = [_collapse_panel(ax, table, sigma_c, p, ia, colors).assign(S=S)]
            ax.legend(fontsize=7)
            title = rf"{what}, $\psi$ = {p:.4g}, $1/\alpha$ = {ia:.4g}, $\sigma_c$ = {sigma_c:.4f}: S = {S:.3g}"
            if panel == "collapse" and effective:
                parts.append(_effective_beta_inset(ax, table, effective[0], colors))
        else:
            parts = _flow_panel(ax, table, fit, sigma_c, colors, log=panel == "log")
            title = TITLES[panel]
        ax.set_title(f"({label}) {title}", fontsize=9)
        numbers += [p.assign(panel=label, kind=p.get("kind", panel)) for p in parts]
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name, sigma_c=sigma_c), pdf)
