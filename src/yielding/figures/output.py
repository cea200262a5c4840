"""Writing a figure: PDF, PNG and the Parquet of the plotted numbers, each whole or not at all."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from ..io import atomic_write, write_parquet  # noqa: E402


def save(fig, numbers: pd.DataFrame, pdf) -> None:
    """Write ``pdf``, the PNG beside it and the Parquet of the plotted ``numbers``."""
    pdf = Path(pdf)
    for suffix in (".pdf", ".png"):
        atomic_write(pdf.with_suffix(suffix), lambda tmp: fig.savefig(tmp, dpi=150), suffix)
    plt.close(fig)
    write_parquet(numbers, pdf.with_suffix(".parquet"))


def temperature_colors(temperatures):
    """One colour per T > 0 (viridis, cold to hot); T = 0 is black."""
    hot = sorted(T for T in set(temperatures) if T > 0)
    cmap = plt.get_cmap("viridis")
    colors = {T: cmap(i / max(1, len(hot) - 1) * 0.9) for i, T in enumerate(hot)}
    colors[0.0] = "black"
    return colors
