"""The measurements page's pictures (:mod:`yielding.measurements`): each takes the page's
tables by name and returns a matplotlib Figure."""

import numpy as np
import pandas as pd

from .sizes import draw

PAPER_EPM_SIGMA_C = 0.8095  # the paper's instantaneous EPM at L = 2048


def _figure(ncols: int = 1):
    """A figure of ``ncols`` panels side by side, and its axes."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.0 * ncols, 3.6), layout="constrained")
    return fig, fig.subplots(1, ncols, squeeze=False)[0]


def draw_pt_convergence(tables: dict):
    """sigma against dt^(1/3) for each jump law and point (the eta_H law's drift is linear in it)."""
    df = tables["pt_convergence"]
    df = df[df["vary"] == "dt"]
    fig, (ax,) = _figure()
    for (law, pot, T, gdot), g in df.groupby(["noise_law", "potential", "T", "gdot"]):
        g = g.sort_values("value")
        ax.errorbar(
            g["value"] ** (1 / 3),
            g["sigma"],
            g["sigma_err"],
            marker="o" if law == "stable" else "s",
            capsize=2,
            label=f"{law}: {pot}, T = {T:g}, gdot = {gdot:g}",
        )
    ax.set(xlabel="dt^(1/3)", ylabel="sigma")
    ax.legend(fontsize=7)
    return fig


def draw_pt_scaling_window(tables: dict):
    """The T = 0 mean pinning force sigma - b gdot against gdot, and its excess over sigma_c
    (log-log) with the theory's slope 2/3, per jump law and a."""
    points, fits = tables["pt_scaling_window_points"], tables.get("pt_scaling_window_fits")
    fig, (left, right) = _figure(2)
    keys = ["noise_law", "a", "k0"]
    sigma_c = fits.set_index(keys)["sigma_c"] if fits is not None and "sigma_c" in fits else pd.Series(dtype=float)
    top = []
    for key, g in points.groupby(keys):
        law, a, k0 = key
        g = g.sort_values("gdot")
        label = f"{law}, a = {a:g}" + (f", k0 = {k0:g}" if points["k0"].nunique() > 1 else "")
        style = {"marker": "o" if law == "stable" else "s", "capsize": 2, "label": label}
        left.errorbar(g["gdot"], g["sigma_minus_drift"], g["sigma_err"], **style)
        if np.isfinite(sigma_c.get(key, np.nan)):
            excess = g["sigma_minus_drift"] - sigma_c[key]
            keep = excess > 0
            right.errorbar(g["gdot"][keep], excess[keep], g["sigma_err"][keep], **style)
            top += list(excess[keep])
    if top:
        gdot = np.geomspace(points["gdot"].min(), points["gdot"].max(), 10)
        right.plot(gdot, 0.5 * max(top) * (gdot / gdot[-1]) ** (2 / 3), "k--", label="slope 2/3 (theory)")
    left.set(xscale="log", xlabel="gdot", ylabel="sigma - b gdot (T = 0)")
    right.set(xscale="log", yscale="log", xlabel="gdot", ylabel="sigma - b gdot - sigma_c (> 0 only)")
    left.legend(fontsize=7)
    right.legend(fontsize=7)
    return fig


def draw_epm_size(tables: dict):
    """The instantaneous EPM's T = 0 sigma_c against L, the paper's 0.8095 (L = 2048) marked."""
    df = tables["epm_instantaneous_size"].sort_values("L")
    fig, (ax,) = _figure()
    ax.errorbar(df["L"], df["sigma_c"], df["sigma_c_err"], marker="o", capsize=2, label="ours (T = 0 plateau)")
    ax.axhline(PAPER_EPM_SIGMA_C, color="k", ls="--", label="paper, L = 2048")
    ax.set(xscale="log", xlabel="L", ylabel="sigma_c")
    ax.set_xticks(df["L"], [str(L) for L in df["L"]])
    ax.minorticks_off()
    ax.legend()
    return fig


def draw_collapse_windows(tables: dict):
    """The free fit's psi and 1/alpha against T_max, per scene, the theory's values dashed."""
    df = tables["collapse_windows"]
    fig, axes = _figure(2)
    for scene, g in df.groupby("scene"):
        g = g.sort_values("T_max")
        for ax, col in zip(axes, ("psi", "inv_alpha"), strict=True):
            line = ax.errorbar(g["T_max"], g[col], g[f"{col}_err"], marker="o", capsize=2, label=scene)
            ax.axhline(g[f"theory_{col}"].iloc[0], color=line[0].get_color(), ls="--", lw=0.8)
    for ax, name in zip(axes, ("psi", "1/alpha"), strict=True):
        ax.set(xscale="log", xlabel="T_max", ylabel=name)
        ax.legend(fontsize=7)
    return fig


def draw_calibrate_errors(tables: dict):
    """Each point's ratio std(means) / median(stated error) with its 95 % interval; 1 is honest."""
    df = tables["calibrate_errors"]
    fig, (ax,) = _figure()
    y = np.arange(len(df))
    ax.errorbar(
        df["ratio"], y, xerr=[df["ratio"] - df["ratio_low"], df["ratio_high"] - df["ratio"]], fmt="o", capsize=3
    )
    ax.axvline(1.0, color="k", ls="--")
    ax.set_yticks(y, df["point"], fontsize=7)
    ax.set(xlabel="replica scatter / stated error (95 %)")
    return fig


def draw_estimate_check(tables: dict):
    """Predicted against actual wall time per point, the factor-1.5 band shaded."""
    df = tables["estimate_check"]
    fig, (ax,) = _figure()
    for scene, g in df.groupby("scene"):
        ax.scatter(g["wall_s"], g["seconds"], s=10, label=scene)
    lim = np.array([df[["wall_s", "seconds"]].min().min(), df[["wall_s", "seconds"]].max().max()])
    ax.plot(lim, lim, "k-", lw=0.8)
    ax.fill_between(lim, lim / 1.5, lim * 1.5, color="0.85", zorder=0)
    ax.set(xscale="log", yscale="log", xlabel="actual wall_s", ylabel="predicted s")
    ax.legend(fontsize=7)
    return fig


def draw_finite_size(tables: dict):
    """The finite-size study's numbers against 1/L with their extrapolations (:func:`.sizes.draw`)."""
    return draw(tables["finite_size"], tables["finite_size_extrapolation"])
