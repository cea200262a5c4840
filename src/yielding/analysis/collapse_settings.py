"""A collapse_quality figure's config entry as the collapse fit's arguments: the keys that select
the flow curve's rows (:func:`yielding.analysis.collapse_curves.select`, same names) and those of the
search (:func:`yielding.analysis.collapse_fit.fit_collapse`, config key -> argument)."""

SELECTION = ("T_max", "sigma_min", "sigma_max", "gdot_min", "gdot_max", "min_snr")
SEARCH = {
    "psi_range": "psi_range",
    "inv_alpha_range": "inv_alpha_range",
    "grid": "grid",
    "bootstrap": "n_boot",
    "bootstrap_grid": "boot_grid",
    "seed": "seed",
    "window_bootstrap": "window_boot",
}


def arguments(settings: dict) -> tuple[dict, dict]:
    """(select's keyword arguments, fit_collapse's) of a figure's ``settings``."""
    selection = {k: settings[k] for k in SELECTION if k in settings}
    return selection, {arg: settings[k] for k, arg in SEARCH.items() if k in settings}
