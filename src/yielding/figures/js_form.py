"""Fig. 8: sigma against T at fixed strain rates, with the two Johnson-Samwer fits."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..analysis.johnson_samwer import js_log, js_regularised, sigma_at_gdot
from ..analysis.records import JohnsonSamwerFit
from .output import save


def js_form(name: str, spec: dict, inputs: list[str], pdf: str) -> None:
    """sigma(gdot, T) against T at each strain rate of the figure's ``gdot``, read off the flow
    curves with their interpolation errors; dashed: Eq. (interpolacion) with its fitted C0, C, C',
    drawn where its log is positive, T >= (gdot/C')^(1/psi); full: Eq. (interpolacion_full) with its
    fitted C, C', kappa.

    ``inputs``: the scene's flow curve, its T = 0 fit, its Johnson-Samwer fits.
    """
    table = pd.read_parquet(inputs[0])
    fit_T0 = pd.read_parquet(inputs[1]).iloc[0]
    fits = {row["fit"]: JohnsonSamwerFit.from_row(row) for _, row in pd.read_parquet(inputs[2]).iterrows()}
    log, full = fits["js_log"], fits["js_regularised"]
    levels = [float(g) for g in log.gdot_levels.split(",")]
    points = sigma_at_gdot(table, levels)
    psi, inv_alpha = log.psi, log.inv_alpha
    fig, ax = plt.subplots(figsize=(6.5, 4.8), constrained_layout=True)
    cmap = plt.get_cmap("plasma")
    T = np.linspace(0.0, 1.05 * points["T"].max(), 300)
    numbers = [points.assign(curve="data")]
    for i, g in enumerate(levels):
        color = cmap(0.85 * i / max(1, len(levels) - 1))
        pts = points[points["gdot"] == g]
        ax.errorbar(
            pts["T"], pts["sigma"], yerr=pts["sigma_err"], fmt="o", ms=4, color=color, label=rf"$\dot\gamma$ = {g:g}"
        )
        T_log = T[T >= (g / log.C_prime) ** (1.0 / psi)]
        s_log = js_log(T_log, g, log.sigma_c, log.C0, log.C, log.C_prime, psi, inv_alpha, log.beta)
        s_full = js_regularised(T, g, fit_T0, full.C, full.C_prime, full.kappa, psi, inv_alpha)
        ax.plot(T_log, s_log, "--", color="red", lw=1)
        ax.plot(T, s_full, "-", color="gray", lw=1.2)
        numbers += [
            pd.DataFrame({"curve": "js_log", "gdot": g, "T": T_log, "sigma": s_log}),
            pd.DataFrame({"curve": "js_regularised", "gdot": g, "T": T, "sigma": s_full}),
        ]
    ax.plot(
        [],
        [],
        "--",
        color="red",
        label=f"Johnson-Samwer, log form: C0 = {log.C0:.3g}, C = {log.C:.3g}, C' = {log.C_prime:.3g}",
    )
    ax.plot(
        [],
        [],
        "-",
        color="gray",
        label=f"Johnson-Samwer, regularised: C = {full.C:.3g}, "
        rf"C' = {full.C_prime:.3g}, $\kappa$ = {full.kappa:.3g}",
    )
    ax.set_xlabel("$T$")
    ax.set_ylabel(r"$\sigma$")
    ax.set_title(
        rf"$\psi$ = {psi:.4g}, $1/\alpha$ = {inv_alpha:.4g}, $\sigma_c$ = {log.sigma_c:.4g} (T = 0 fit)", fontsize=9
    )
    ax.legend(fontsize=6)
    fig.suptitle(spec.get("caption", name), fontsize=9)
    save(fig, pd.concat(numbers, ignore_index=True).assign(figure=name, scene=log.scene), pdf)
