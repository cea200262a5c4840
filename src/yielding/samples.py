"""Disorder samples of a scene: its T = 0 chain again at other disorder seeds, and the spread of
their T = 0 fits.

A scene with ``disorder_samples: K`` (a model with quenched disorder, whose ``disorder_seed``
parameter sets it) is sample 1. Sample k = 2, ..., K is the scene ``SCENE__disorder_k``: the
scene's T = 0 points with disorder seed ``d + k - 1``, ``d`` the scene's own (its
``disorder_seed``, or its seed where that is -1, as the model takes it), every other setting
kept. Each sample runs through the workflow's points, flow curve and T = 0 fit;
:func:`spread` gives the sample-to-sample standard deviation of sigma_c and beta over the K
fits, which the summary sets beside the scene's statistical errors.
"""

import numpy as np
import pandas as pd

from . import layout
from .scenes import SEPARATOR, TAG, sample_scenes, samples_of, with_samples


def estimate_inputs(config: dict, records: pd.DataFrame) -> tuple[dict, pd.DataFrame]:
    """For ``yielding estimate``: the config with its disorder samples, and the records, where a
    sample without records of its own borrows its scene's (the same points at another disorder
    seed)."""
    borrowed = [
        records[records["scene"] == base].assign(scene=name)
        for base, scene in config["scenes"].items()
        for name in samples_of(base, scene)
        if not (records["scene"] == name).any()
    ]
    return with_samples(config), pd.concat([records, *borrowed])


def sample_files(config: dict, results: str) -> list[str]:
    """The T = 0 fit files of the config's disorder samples, which the summary reads."""
    return [layout.fit(results, name, "T0") for name in sample_scenes(config)]


def spread(fits: pd.DataFrame, scene: str) -> dict:
    """``disorder_samples`` (K: the scene's own T = 0 fit and its samples'), and for sigma_c and
    beta their mean over the K fits (``*_sample_mean``) and standard deviation, ddof 1
    (``*_spread``, the sample-to-sample spread; NaN where K < 2)."""
    names = fits["scene"].astype(str)
    own = (names == scene) | names.str.startswith(f"{scene}{SEPARATOR}{TAG}")
    t0 = fits[own & (fits["fit"] == "T0")]
    K = len(t0)
    out = {"disorder_samples": K}
    for key in ("sigma_c", "beta"):
        values = t0[key].to_numpy(float) if K else np.array([np.nan])
        out[f"{key}_sample_mean"] = float(np.mean(values))
        out[f"{key}_spread"] = float(np.std(values, ddof=1)) if K >= 2 else float("nan")
    return out
