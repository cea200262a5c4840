"""The numbers a flow_collapse figure shows beside its data: the collapse measure S at stated
exponents (not fitted), and the effective beta of its T = 0 points (Fig. 4's inset)."""

import pandas as pd

from ..errors import Refused
from .collapse_curves import select
from .collapse_fit import PENALTY, measure, overlap_minimum
from .fits import effective_beta


def collapse_S(table: pd.DataFrame, sigma_c: float, psi: float, inv_alpha: float) -> float:
    """The collapse measure S (:func:`yielding.analysis.collapse_fit.measure`) of the flowing
    T > 0 points at these exponents and sigma_c, or NaN where the curves do not overlap enough."""
    try:
        c = select(table)
    except Refused:
        return float("nan")
    S, _ = measure(c, psi, inv_alpha, sigma_c, overlap_minimum(c))
    return S if S < PENALTY else float("nan")


def flow_collapse_fits(
    table: pd.DataFrame, sigma_c: float, psi: float, inv_alpha: float, extra=(), dsigma=None
) -> list[dict]:
    """The rows of :class:`yielding.analysis.records.FlowCollapseFit`: S at (psi, 1/alpha), then at
    each (psi, 1/alpha) of ``extra``; with ``dsigma`` = [low, high], beta_eff of the T = 0 points
    with sigma - sigma_c in that range (:func:`yielding.analysis.fits.effective_beta`), alpha kept
    and ``psi = beta_eff / alpha``."""

    def row(collapse, psi, inv_alpha, **values):
        return {
            "fit": "flow_collapse",
            "collapse": collapse,
            "psi": psi,
            "inv_alpha": inv_alpha,
            "sigma_c": sigma_c,
            **values,
        }

    rows = [row("collapse", psi, inv_alpha, S=collapse_S(table, sigma_c, psi, inv_alpha))]
    rows += [row("extra", p, ia, S=collapse_S(table, sigma_c, p, ia)) for p, ia in extra]
    if dsigma is not None:
        eff = effective_beta(table, sigma_c, *dsigma)
        rows.append(
            row(
                "effective_beta",
                eff["beta_eff"] * inv_alpha,
                inv_alpha,
                beta_eff=eff["beta_eff"],
                beta_eff_err=eff["beta_eff_err"],
                dsigma_min=dsigma[0],
                dsigma_max=dsigma[1],
            )
        )
    return rows
