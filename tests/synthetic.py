"""Synthetic flow curves built from the formulas the fits assume, with Gaussian noise of known size."""

import dataclasses

import numpy as np
import pandas as pd

ONE_SIGMA = 0.6827
TWO_SIGMA = 0.9545


def coverage_band(n: int, rate: float = ONE_SIGMA, z: float = 3.5) -> tuple[float, float]:
    """Where the fraction of n independent intervals covering the truth lies, but for a 1 in 4000 chance."""
    half = z * np.sqrt(rate * (1 - rate) / n)
    return rate - half, rate + half


def fit_row(record, **values) -> dict:
    """A row of ``record``'s fit table: ``values``, the record's defaults, NaN for the other fields."""
    fields = dataclasses.fields(record)
    return {f.name: np.nan if f.default is dataclasses.MISSING else f.default for f in fields} | values


def flow_table(T, gdot, sigma, measured: str, err) -> pd.DataFrame:
    """A flow-curve table as the workflow writes it: the measured variable carries ``err``."""
    table = pd.DataFrame({"T": T, "gdot": gdot, "sigma": sigma, "observable": measured})
    return table.assign(**{f"{measured}_err": err})


def power_law_T0(rng, sigma_c=0.5, beta=1.5, A=2.0, measured="sigma", rel_err=0.01, n=10) -> pd.DataFrame:
    """T = 0 points of gdot = A (sigma - sigma_c)^beta: imposed gdot with sigma measured
    (absolute error rel_err * sigma_c), or imposed sigma with gdot measured (relative error rel_err)."""
    if measured == "sigma":
        gdot = np.geomspace(1e-4, 1e-1, n)
        sigma = sigma_c + (gdot / A) ** (1 / beta)
        err = np.full(n, rel_err * sigma_c)
        return flow_table(0.0, gdot, sigma + err * rng.standard_normal(n), "sigma", err)
    sigma = sigma_c + np.geomspace(0.01, 0.2, n)
    gdot = A * (sigma - sigma_c) ** beta
    err = rel_err * gdot
    return flow_table(0.0, gdot + err * rng.standard_normal(n), sigma, "gdot", err)


def scaling_function(x, beta, width=0.5):
    """G(x) = [w ln(1 + e^(x/w))]^beta: activated below 0, G ~ x^beta above."""
    return (width * np.logaddexp(0.0, x / width)) ** beta


def collapsing_curves(
    rng, psi=4 / 3, inv_alpha=2 / 3, sigma_c=0.1, measured="gdot", temps=(0.001, 0.003, 0.01), n=16, noise=0.02
) -> pd.DataFrame:
    """Flow curves obeying gdot = T^psi G((sigma - sigma_c) / T^(1/alpha)) exactly, G of
    :func:`scaling_function` with beta = psi / (1/alpha), then noisy: imposed sigma with gdot
    measured (relative error ``noise``), or imposed gdot with sigma measured (absolute error ``noise / 20``)."""
    beta = psi / inv_alpha
    parts = []
    for T in temps:
        if measured == "gdot":
            sigma = np.linspace(sigma_c - 0.05, sigma_c + 0.1, n)
            gdot = T**psi * scaling_function((sigma - sigma_c) / T**inv_alpha, beta)
            err = noise * gdot
            parts.append(flow_table(T, gdot * np.exp(noise * rng.standard_normal(n)), sigma, "gdot", err))
        else:
            gdot = np.geomspace(1e-4, 1e-1, n)
            g = (gdot / T**psi) ** (1 / beta) / 0.5
            x = 0.5 * (g + np.log(-np.expm1(-g)))  # the inverse of scaling_function
            err = np.full(n, noise / 20)
            parts.append(flow_table(T, gdot, sigma_c + T**inv_alpha * x + err * rng.standard_normal(n), "sigma", err))
    return pd.concat(parts, ignore_index=True)
