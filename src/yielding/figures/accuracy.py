"""The accuracy study of one scene: each headline number's error against the core-seconds it cost."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..study import MEASURES
from .output import save

LABELS = {
    "sigma_c_error": r"$|\sigma_c - \sigma_c^{\rm ref}| / \sigma_c^{\rm ref}$",
    "beta_error": r"$|\beta - \beta_{\rm theory}| / \beta_{\rm theory}$",
    "theory_S": r"$S$ at the theory's exponents",
}


def _stat_err(rows: pd.DataFrame, measure: str):
    """A measure's statistical error: the headline number's stated error in the measure's units."""
    if measure == "sigma_c_error":
        return rows["sigma_c_err"] / rows["sigma_c_ref"].abs()
    if measure == "beta_error":
        return rows["beta_err"] / rows["theory_beta"]
    return None


def accuracy(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """Per measure (sigma_c's error, beta's distance from the theory, S at the theory's
    exponents) one log-log panel against the variants' core-seconds: each knob in its own colour
    (value beside the point, the headline number's stated error as its bar), the scene's own
    config as a black star, the Pareto front ringed and joined by a step line, and the cost
    ``config/paper.yaml`` would take (estimated) as a dashed line.

    ``inputs``: the study table (``yielding study``); ``spec["scenes"][0]``: the scene shown.
    """
    base = spec["scenes"][0]
    rows = pd.read_parquet(inputs[0])
    rows = rows[rows["base"] == base]
    fig, axes = plt.subplots(1, len(MEASURES), figsize=(5 * len(MEASURES), 4.2), constrained_layout=True)
    knobs = [k for k in dict.fromkeys(rows["knob"]) if k != "default"]
    colors = {k: plt.get_cmap("tab10")(i) for i, k in enumerate(knobs)}
    for ax, measure in zip(axes, MEASURES, strict=True):
        shown = rows[np.isfinite(rows[measure]) & (rows[measure] > 0)]
        for knob, group in shown.groupby("knob", sort=False):
            if knob == "default":
                ax.errorbar(
                    group["seconds"],
                    group[measure],
                    yerr=_stat_err(group, measure),
                    fmt="*",
                    color="black",
                    ms=14,
                    label="this config",
                    zorder=3,
                )
                continue
            ax.errorbar(
                group["seconds"],
                group[measure],
                yerr=_stat_err(group, measure),
                fmt="o",
                color=colors[knob],
                label=knob,
            )
            for _, r in group.iterrows():
                ax.annotate(
                    str(r["value"]), (r["seconds"], r[measure]), fontsize=7, xytext=(3, 3), textcoords="offset points"
                )
        front = shown[shown[f"pareto_{measure}"]].sort_values("seconds")
        if len(front):
            ax.step(front["seconds"], front[measure], where="post", color="0.5", lw=1)
            ax.plot(front["seconds"], front[measure], "o", mfc="none", mec="0.3", ms=13, label="Pareto front")
        paper = rows["paper_seconds"].iloc[0] if len(rows) else np.nan
        if np.isfinite(paper):
            ax.axvline(paper, ls="--", color="0.3", lw=1, label=f"paper config (estimated, {paper:.3g} s)")
        if measure == "theory_S":
            ax.axhline(3, ls=":", color="red", lw=1, label="S = 3")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("core-seconds of the points")
        ax.set_ylabel(LABELS[measure])
        ax.legend(fontsize=7)
    fig.suptitle(f"Accuracy against cost: {base} (one knob at a time)")
    save(fig, rows, pdf)
