"""The forest plot of a run's exponents: one row per scene, the T = 0 beta, psi and 1/alpha of
the free collapse fit over the theory's, with their statistical errors (thick) and, for psi and
1/alpha, the statistical and window-systematic errors added in quadrature (thin); the theory at 1
and the verdict's band ``1 +- REL_TOL`` shaded."""

import numpy as np
import pandas as pd

from ..analysis.verdict import REL_TOL
from .output import plt, save

PANELS = (
    ("beta_T0", "theory_beta", "T = 0 beta"),
    ("psi", "theory_psi", "psi"),
    ("inv_alpha", "theory_inv_alpha", "1/alpha"),
)


def forest_numbers(exponents: pd.DataFrame) -> pd.DataFrame:
    """One row per scene and exponent: ``value``, ``stat_err``, ``window_err`` (0 where none),
    ``theory``, and the ratios ``ratio = value / theory``, ``ratio_stat_err``, ``ratio_total_err``
    (statistical and window errors in quadrature, over the theory)."""
    rows = []
    for _, r in exponents.iterrows():
        for key, theory_key, label in PANELS:
            value, theory = r.get(key, np.nan), r.get(theory_key, np.nan)
            stat = r.get(f"{key}_err", np.nan)
            window = r.get(f"{key}_window_sys", np.nan)
            window = 0.0 if not np.isfinite(window) else window
            rows.append(
                {
                    "scene": r["scene"],
                    "exponent": label,
                    "value": value,
                    "stat_err": stat,
                    "window_err": window,
                    "theory": theory,
                }
            )
    out = pd.DataFrame(rows, columns=["scene", "exponent", "value", "stat_err", "window_err", "theory"])
    out["ratio"] = out["value"] / out["theory"]
    out["ratio_stat_err"] = out["stat_err"] / out["theory"]
    out["ratio_total_err"] = np.hypot(out["stat_err"], out["window_err"]) / out["theory"]
    return out


def forest(exponents: pd.DataFrame, pdf) -> None:
    """Draw the forest plot of the summary's ``exponents`` table into ``pdf`` (PNG and Parquet beside)."""
    numbers = forest_numbers(exponents)
    scenes = list(dict.fromkeys(numbers["scene"]))
    fig, axes = plt.subplots(1, len(PANELS), figsize=(11, 1.2 + 0.45 * len(scenes)), sharey=True)
    y = {scene: i for i, scene in enumerate(reversed(scenes))}
    for ax, (_, _, label) in zip(axes, PANELS, strict=True):
        rows = numbers[numbers["exponent"] == label]
        ax.axvspan(1 - REL_TOL, 1 + REL_TOL, color="0.9", zorder=0)
        ax.axvline(1.0, color="k", lw=0.8)
        shown = rows[np.isfinite(rows["ratio"])]
        ys = shown["scene"].map(y)
        ax.errorbar(shown["ratio"], ys, xerr=shown["ratio_total_err"].fillna(0), fmt="none", ecolor="C0", lw=0.8)
        ax.errorbar(shown["ratio"], ys, xerr=shown["ratio_stat_err"].fillna(0), fmt="o", color="C0", lw=2.5, ms=4)
        for _, r in rows[~np.isfinite(rows["ratio"])].iterrows():
            ax.text(1.0, y[r["scene"]], "not fitted", ha="center", va="center", fontsize=7, color="0.4")
        ax.set_title(f"{label} / theory")
        ax.set_xlabel("fit / theory")
    axes[0].set_yticks(list(y.values()), list(y.keys()))
    axes[0].set_ylim(-0.7, len(scenes) - 0.3)
    fig.suptitle(f"Exponents over the theory's: the band is the verdict's {REL_TOL:.0%}", fontsize=10)
    fig.tight_layout()
    save(fig, numbers, pdf)
