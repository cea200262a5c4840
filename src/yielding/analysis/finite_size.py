"""Finite-size extrapolation of a number measured at several lattice sizes L.

The correction form, with a stated exponent omega (default 1, the leading 1/L correction):

    x(L) = x_inf + c L^-omega

fitted by weighted least squares, weights ``1 / err_L^2``: with ``X = [1, L^-omega]`` and
``W = diag(err^-2)``, ``(x_inf, c) = (X^T W X)^-1 X^T W x``, their covariance ``(X^T W X)^-1``.
The stated errors are taken as known, so that the error of ``x_inf`` has its nominal coverage
when they are right; ``chi2`` and its p-value say whether the form fits (a small p: the
correction is not of this form over these sizes, or the errors are too small).

The check: the same fit without the smallest L. Nested fits of one model differ by
``x_inf - x_inf' ~ N(0, var' - var)`` (the full fit is the more efficient), so
``z_drop = (x_inf - x_inf') / sqrt(var' - var)`` and ``stable = |z_drop| <= Z_STABLE``.
"""

import math

import numpy as np
import pandas as pd
from scipy import stats

from ..errors import ConfigError
from ..scenes import variants
from .summary import exponents
from .verdict import REL_TOL, SIGMA_C_TOL

DEPENDS = ("hamiltonian", "epm", "analysis.finite_size", "analysis.summary")  # its tables' sources (provenance)
Z_STABLE = 2.0
MIN_SIZES = 2  # two unknowns: at least two sizes for a fit (none left to check chi2)


def extrapolate(L, x, err, omega: float = 1.0) -> dict:
    """The fit of ``x(L) = x_inf + c L^-omega`` (module docstring) to the finite entries:
    ``x_inf, x_inf_err, c, c_err, corr, chi2, dof, p_value, n``; NaN with fewer than
    ``MIN_SIZES`` sizes."""
    L, x, err = (np.asarray(a, float) for a in (L, x, err))
    ok = np.isfinite(L) & np.isfinite(x) & np.isfinite(err) & (err > 0)
    L, x, err = L[ok], x[ok], err[ok]
    n = int(ok.sum())
    nan = dict.fromkeys(("x_inf", "x_inf_err", "c", "c_err", "corr", "chi2", "p_value"), math.nan)
    if len(np.unique(L)) < MIN_SIZES:
        return nan | {"dof": n - 2, "n": n, "omega": omega}
    X = np.column_stack([np.ones_like(L), L**-omega])
    w = err**-2.0
    cov = np.linalg.inv(X.T @ (w[:, None] * X))
    theta = cov @ X.T @ (w * x)
    chi2 = float(np.sum(w * (x - X @ theta) ** 2))
    dof = n - 2
    e = np.sqrt(np.diag(cov))
    return {
        "x_inf": float(theta[0]),
        "x_inf_err": float(e[0]),
        "c": float(theta[1]),
        "c_err": float(e[1]),
        "corr": float(cov[0, 1] / (e[0] * e[1])),
        "chi2": chi2,
        "dof": dof,
        "p_value": float(stats.chi2.sf(chi2, dof)) if dof > 0 else math.nan,
        "n": n,
        "omega": omega,
    }


def with_check(L, x, err, omega: float = 1.0) -> dict:
    """:func:`extrapolate` on all sizes, and on all but the smallest (``*_drop``), with
    ``z_drop`` and ``stable`` (module docstring)."""
    L, x, err = (np.asarray(a, float) for a in (L, x, err))
    full = extrapolate(L, x, err, omega)
    ok = np.isfinite(L) & np.isfinite(x) & np.isfinite(err)
    keep = ok & (L > np.min(L[ok])) if ok.any() else ok
    drop = extrapolate(L[keep], x[keep], err[keep], omega)
    var = drop["x_inf_err"] ** 2 - full["x_inf_err"] ** 2
    z = (full["x_inf"] - drop["x_inf"]) / math.sqrt(var) if var > 0 else math.nan
    return full | {
        "x_inf_drop": drop["x_inf"],
        "x_inf_drop_err": drop["x_inf_err"],
        "z_drop": z,
        "stable": bool(abs(z) <= Z_STABLE) if math.isfinite(z) else False,
    }


# The numbers extrapolated, as the summary's exponents table names them: (value, error, theory or paper)
QUANTITIES = {
    "sigma_c": ("sigma_c_T0", "sigma_c_T0_err", "paper_sigma_c"),
    "beta": ("beta_T0", "beta_T0_err", "theory_beta"),
    "psi": ("psi", "psi_err", "theory_psi"),
    "inv_alpha": ("inv_alpha", "inv_alpha_err", "theory_inv_alpha"),
}


def extrapolations(sizes: pd.DataFrame, omega: float = 1.0) -> pd.DataFrame:
    """One row per model (``family``) and quantity of :data:`QUANTITIES`: the extrapolation with its
    check (:func:`with_check`) over the family's sizes, the theory's value (or the paper's, for
    sigma_c), ``z_theory = (x_inf - theory) / x_inf_err``, the value at the largest size, and
    what the trend says of it (:func:`answer`; ``not judged`` for the sigma_c of a family whose
    T = 0 curve is not flat, which the verdict does not judge either). ``sizes``: one row per family and
    L with the summary's exponent columns (:func:`yielding.analysis.summary.exponents`)."""
    out = []
    for family, group in sizes.groupby("family", sort=False):
        for name, (value, error, truth) in QUANTITIES.items():
            if value not in group or error not in group:
                continue
            fit = with_check(group["L"], group[value], group[error], omega)
            if fit["n"] == 0:  # not measured in this family (the flat T = 0 curve has no beta)
                continue
            theory = float(group[truth].iloc[0]) if truth in group else math.nan
            z = (fit["x_inf"] - theory) / fit["x_inf_err"] if fit["x_inf_err"] > 0 else math.nan
            row = {"family": family, "quantity": name, **fit, "theory": theory, "z_theory": z}
            last = group.dropna(subset=[value]).sort_values("L").iloc[-1]
            row |= {"L_max": int(last["L"]), "at_L_max": float(last[value])}
            row |= answer(row, row["L_max"], row["at_L_max"])
            if name == "sigma_c" and not (group.get("T0_shape", pd.Series(dtype=str)) == "flat").all():
                row |= {"answer": "not judged", "L_within": math.nan}  # as the verdict: only a flat curve's sigma_c
            out.append(row | {"sizes": " ".join(str(int(v)) for v in group["L"])})
    return pd.DataFrame(out)


L_GRID = np.geomspace(8.0, 1e6, 2001)  # the sizes at which a trend is read, for "within REL_TOL from L"


def tolerance(quantity: str, theory: float) -> float:
    """How near the theory a quantity must lie, as the verdict asks: ``SIGMA_C_TOL`` for sigma_c
    (against the paper's), ``REL_TOL |theory|`` for an exponent."""
    return SIGMA_C_TOL if quantity == "sigma_c" else REL_TOL * abs(theory)


def answer(row: dict, L_max: float, x_at_L_max: float) -> dict:
    """What one extrapolation (a row of :func:`extrapolations`) says of its quantity against the
    theory, if the trend ``x_inf + c L^-omega`` holds: ``answer`` is ``within`` (the largest size
    run, ``L_max``, already lies within :func:`tolerance` of it), ``approaches`` (the limit does,
    from ``L_within``), ``misses`` (the limit lies beyond the tolerance by more than 2 errors),
    ``undecided`` (beyond, but within 2 errors) or ``unknown`` (no fit or no theory); ``gap`` is
    ``|x_inf / theory - 1|``; ``form_ok``: the fit without the smallest L agrees and chi2's p-value
    is at least 0.01 (else the trend itself is in doubt)."""
    theory, x_inf, err = row["theory"], row["x_inf"], row["x_inf_err"]
    form_ok = bool(row["stable"]) and not (row["p_value"] < 0.01)
    out = {"answer": "unknown", "L_within": math.nan, "gap": math.nan, "form_ok": form_ok}
    if not (math.isfinite(theory) and math.isfinite(x_inf) and theory != 0):
        return out
    tol = tolerance(row["quantity"], theory)
    out["gap"] = abs(x_inf / theory - 1)
    if abs(x_inf - theory) <= tol:
        outside = np.abs(x_inf + row["c"] * L_GRID ** -row["omega"] - theory) > tol
        out["L_within"] = float(L_GRID[np.flatnonzero(outside)[-1] + 1]) if outside.any() else float(L_GRID[0])
        done = abs(x_at_L_max - theory) <= tol and out["L_within"] <= L_max
        return out | {"answer": "within" if done else "approaches"}
    return out | {"answer": "misses" if abs(x_inf - theory) > tol + 2 * err else "undecided"}


def size_table(members: list[dict]) -> pd.DataFrame:
    """One row per member ``{family, scene, L, theory, t0, collapse}`` (``collapse`` optional): the
    summary's exponent columns of its fits (the files ``t0``, ``collapse``), with family and L."""
    rows = []
    for m in members:
        fits = pd.concat([pd.read_parquet(m[k]).assign(scene=m["scene"]) for k in ("t0", "collapse") if k in m])
        rows.append(exponents(fits, {m["scene"]: m["theory"]}).assign(family=m["family"], L=int(m["L"])))
    return pd.concat(rows, ignore_index=True)


SHOWN = [
    "family",
    "L",
    "sigma_c_T0",
    "sigma_c_T0_err",
    "beta_T0",
    "beta_T0_err",
    "psi",
    "psi_err",
    "inv_alpha",
    "inv_alpha_err",
    "T0_ok",
    "collapse_ok",
    "free_fit_ok",
]


def markdown(sizes: pd.DataFrame, table: pd.DataFrame) -> str:
    """The study's page: the numbers at each L with the verdict's criteria, then their
    extrapolations (:func:`extrapolations`)."""
    text = ["# The finite-size study", "", "At each L, with the verdict's criteria:", ""]
    text += [sizes[[c for c in SHOWN if c in sizes]].to_markdown(index=False, floatfmt=".4g"), ""]
    text += ["Extrapolated, x(L) = x_inf + c L^-omega (z_drop: the fit without the smallest L against it;"]
    text += ["z_theory: x_inf against the theory, or the paper for sigma_c; answer: what the trend says,"]
    text += ["within the verdict's tolerance from L_within on):", ""]
    text += [table.to_markdown(index=False, floatfmt=".4g"), ""]
    return "\n".join(text)


def families(config: dict) -> dict[str, list[tuple[str, int]]]:
    """``{family: [(scene, L), ...]}`` by increasing L, of a validated config: each scene the study
    varies in L, with its L variants (the family takes the scene's name), then the config's
    ``finite_size.families``; :class:`ConfigError` names a bad entry (an unknown scene, two
    scenes of one L, scenes of two models, a scene without T = 0)."""
    found = variants(config)
    out = {}
    for base in config.get("study", {}):
        members = [(base, config["scenes"][base]["params"].get("L"))]
        members += [(name, v["value"]) for name, v in found.items() if v["base"] == base and v["knob"] == "L"]
        if len(members) > 1:
            out[base] = sorted(members, key=lambda m: m[1])
    for family, names in config.get("finite_size", {}).get("families", {}).items():
        where = f"config key finite_size.families.{family}"
        if family in out:
            raise ConfigError(f"{where}: the study's L variants of scene {family} already make this family")
        for i, name in enumerate(names):
            if name not in config["scenes"]:
                raise ConfigError(f"{where}[{i}] = {name!r}: no such scene (scenes: {sorted(config['scenes'])})")
        scenes = [config["scenes"][n] for n in names]
        if len({s["model"] for s in scenes}) > 1 or scenes[0]["model"] == "pt":
            raise ConfigError(f"{where}: its scenes must be of one lattice model (hamiltonian or epm)")
        sizes = [s["params"].get("L", 64) for s in scenes]
        if len(set(sizes)) < len(sizes):
            raise ConfigError(f"{where}: two of its scenes have one L ({sizes}); each must be its own size")
        for name, s in zip(names, scenes, strict=True):
            if 0 not in s["temperatures"]:
                raise ConfigError(f"{where}: scene {name} has no T = 0, which the study's sigma_c and beta need")
        out[family] = sorted(zip(names, sizes, strict=True), key=lambda m: m[1])
    return out
