"""The results summary: every scene's fitted sigma_c, beta, psi and 1/alpha against the theory
and the paper, and the constants of the master-curve and Johnson-Samwer fits."""

import math

import numpy as np
import pandas as pd

from ..samples import spread
from . import verdict
from .records import CollapseFit, T0Fit, record_of

Z_MAX = 2.0  # theory lies inside our uncertainty when |fit - theory| <= Z_MAX standard errors (95.45 %)
# the same for (psi, 1/alpha) together: d2 <= D2_MAX, the region of a 2-dimensional normal law of the same
# probability P = erf(Z_MAX / sqrt 2), the chi2 (2 dof) quantile -2 ln(1 - P) (6.18 for Z_MAX = 2)
D2_MAX = -2.0 * math.log(math.erfc(Z_MAX / math.sqrt(2.0)))
JS_FORMS = {
    "js_log": ("Johnson-Samwer, log form", ["C0", "C", "C_prime"]),
    "js_regularised": ("Johnson-Samwer, regularised", ["C", "C_prime", "kappa"]),
}
NAMES = {"C0": "C0", "C": "C", "C_prime": "C'", "kappa": "kappa"}
PAPER_KEYS = {"js_log": "johnson_samwer_log", "js_regularised": "johnson_samwer_regularised"}


def pull(value, err, truth):
    """z = (value - truth) / err"""
    return (value - truth) / err


def _record(fits: pd.DataFrame, scene: str, record):
    """The scene's last row of this record's fit, as the record (None where there is none)."""
    rows = fits[(fits["scene"] == scene) & fits["fit"].isin(record.FIT)]
    return record.from_row(rows.iloc[-1]) if len(rows) else None


def d2(c: CollapseFit, psi: float, inv_alpha: float, window: bool = False) -> float:
    """Mahalanobis distance^2 of the theory's (psi, 1/alpha) from the collapse fit, with the
    bootstrap's errors and correlation (``window``: plus the covariance of the window's systematic
    errors, with the correlation of the variants' shifts)."""
    d = np.array([c.psi - psi, c.inv_alpha - inv_alpha])
    e, r = np.array([c.psi_err, c.inv_alpha_err]), c.psi_inv_alpha_corr
    cov = np.outer(e, e) * np.array([[1.0, r], [r, 1.0]])
    if window:
        w, r = np.array([c.psi_window_sys, c.inv_alpha_window_sys]), c.psi_inv_alpha_window_corr
        cov = cov + np.outer(w, w) * np.array([[1.0, r], [r, 1.0]])
    if not np.isfinite(cov).all() or not np.linalg.det(cov) > 0:
        return float("nan")  # no spread: the replicas all sat at one point (a corner of the box)
    return float(d @ np.linalg.solve(cov, d))


def exponents(fits: pd.DataFrame, theory: dict) -> pd.DataFrame:
    """One row per scene of ``theory``: the T = 0 fit (bootstrap errors; with the spread of
    sigma_c and beta over the scene's disorder samples, :func:`yielding.samples.spread`, which
    beta's pull counts too: ``z = (beta - theory) / sqrt(err^2 + spread^2)``, for the scene's
    sample stands for the model at its L), the
    collapse fit, the theory (``beta = psi / (1/alpha)``, alpha beta = psi), the paper, the
    pulls ``*_z``, and the joint test of (psi, 1/alpha): ``theory_d2`` with the statistical errors
    (``psi_inv_alpha_consistent``), ``theory_d2_window`` with the window's systematic errors
    added (``psi_inv_alpha_consistent_window``)."""
    out = []
    for scene, th in theory.items():
        beta_th = th["psi"] / th["inv_alpha"]
        row = {
            "scene": scene,
            "theory_psi": th["psi"],
            "theory_inv_alpha": th["inv_alpha"],
            "theory_beta": beta_th,
            "paper_sigma_c": th.get("paper", {}).get("sigma_c", np.nan),
            "paper_beta": th.get("paper", {}).get("beta", np.nan),
        }
        t0 = _record(fits, scene, T0Fit)
        if t0 is not None:
            row.update(
                sigma_c_T0=t0.sigma_c,
                sigma_c_T0_err=t0.sigma_c_boot_err,
                beta_T0=t0.beta,
                beta_T0_err=t0.beta_boot_err,
                T0_chi2_dof=t0.chi2_dof,
                T0_n_points=t0.n_points,
                T0_shape=t0.shape,
            )
            row.update(spread(fits, scene))
            samples = row["beta_spread"] if np.isfinite(row["beta_spread"]) else 0.0
            row.update(beta_T0_z=pull(t0.beta, np.hypot(t0.beta_boot_err, samples), beta_th))
        c = _record(fits, scene, CollapseFit)
        if c is not None:
            free = not c.at_bound  # a fit at the edge of its box constrains nothing: no pull
            for key, value, err, truth in (
                ("psi", c.psi, c.psi_err, th["psi"]),
                ("inv_alpha", c.inv_alpha, c.inv_alpha_err, th["inv_alpha"]),
                ("beta", c.beta, c.beta_err, beta_th),
            ):
                z = pull(value, err, truth) if free else np.nan
                row.update({key: value, f"{key}_err": err, f"{key}_z": z})
            row.update(
                sigma_c_collapse=c.sigma_c,
                sigma_c_collapse_err=c.sigma_c_err,
                S_min=c.S_min,
                theory_S=c.theory_S,
                collapse_at_bound=bool(c.at_bound),
                theory_d2=d2(c, th["psi"], th["inv_alpha"]),
                psi_window_sys=c.psi_window_sys,
                inv_alpha_window_sys=c.inv_alpha_window_sys,
                theory_d2_window=d2(c, th["psi"], th["inv_alpha"], window=True),
            )
        out.append(row)
    table = pd.DataFrame(out)
    for z in [k for k in table.columns if k.endswith("_z")]:
        table[z.removesuffix("_z") + "_consistent"] = table[z].abs() <= Z_MAX
    if "theory_d2" in table:
        table["psi_inv_alpha_consistent"] = table["theory_d2"] <= D2_MAX
        table["psi_inv_alpha_consistent_window"] = table["theory_d2_window"] <= D2_MAX
    return verdict.scene_criteria(table)


def constants(fits: pd.DataFrame, theory: dict) -> pd.DataFrame:
    """The master-curve and Johnson-Samwer fits: one row per scene and form, with the paper's
    constants (``paper_*``) where the scene's theory entry gives them."""
    out = []
    forms = {
        "master_curve": ("master curve y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha)", ["C", "C_prime", "kappa"]),
        **JS_FORMS,
    }
    for (scene, fit), rows in fits[fits["fit"].isin(list(forms))].groupby(["scene", "fit"], sort=False):
        r = record_of(rows.iloc[-1])
        label, keys = forms[fit]
        paper = theory.get(scene, {}).get("paper", {}).get(PAPER_KEYS.get(fit, fit), {})
        row = {"scene": scene, "fit": fit, "form": label}
        for k in keys:
            row.update({k: getattr(r, k), f"{k}_err": getattr(r, f"{k}_err"), f"paper_{k}": paper.get(k, np.nan)})
        row.update(chi2_dof=r.chi2 / r.dof if r.dof > 0 else np.nan, n_points=r.n_points, at_bound=bool(r.at_bound))
        out.append(row)
    return pd.DataFrame(out)


def summary_table(fits: pd.DataFrame, theory: dict, figures: dict | None = None) -> dict[str, pd.DataFrame]:
    """{"exponents": :func:`exponents` with the verdict's criteria, "constants": :func:`constants`,
    "figures": each paper figure's verdict (:func:`yielding.analysis.verdict.figure_verdicts`)}"""
    table = exponents(fits, theory)
    return {
        "exponents": table,
        "constants": constants(fits, theory),
        "figures": verdict.figure_verdicts(table, figures or {}),
    }


def plus_minus(value, err, digits: int = 3) -> str:
    if not np.isfinite(value):
        return ""
    return f"{value:.{digits}g} ± {err:.2g}" if np.isfinite(err) else f"{value:.{digits}g}"


def _verdict(table: pd.DataFrame, key: str) -> pd.Series:
    """yes/no (z = ...); "box edge" for a collapse fit at the edge of its box; "" where not fitted."""

    def one(r):
        flag = r.get("collapse_at_bound")
        if key != "beta_T0" and isinstance(flag, bool | np.bool_) and flag:
            return "box edge"
        z = r.get(f"{key}_z", np.nan)
        return "" if not np.isfinite(z) else f"{'yes' if r[f'{key}_consistent'] else 'no'} (z = {z:+.1f})"

    return table.apply(one, axis=1)


def _joint_verdict(table: pd.DataFrame) -> pd.Series:
    """yes/no (d2 = ...) of the statistical errors, then with the window's systematic errors."""

    def one(r):
        if bool(r.get("collapse_at_bound", False)) or not np.isfinite(r.get("theory_d2", np.nan)):
            return "box edge" if bool(r.get("collapse_at_bound", False)) else ""
        text = f"{'yes' if r['psi_inv_alpha_consistent'] else 'no'} (d2 = {r['theory_d2']:.3g})"
        if np.isfinite(r.get("theory_d2_window", np.nan)):
            text += (
                f"; with the window: {'yes' if r['psi_inv_alpha_consistent_window'] else 'no'} "
                f"(d2 = {r['theory_d2_window']:.3g})"
            )
        return text

    return table.apply(one, axis=1)


def summary_markdown(tables: dict[str, pd.DataFrame]) -> str:
    """The summary as Markdown: the exponents' table, then the constants'."""
    e = tables["exponents"]
    nan = pd.Series(np.nan, index=e.index)

    def pm(key, digits=3):
        return [plus_minus(v, d, digits) for v, d in zip(e.get(key, nan), e.get(f"{key}_err", nan), strict=True)]

    def pm_window(key):
        return [
            text + (f" (window ± {w:.2g})" if np.isfinite(w) and text else "")
            for text, w in zip(pm(key), e.get(f"{key}_window_sys", nan), strict=True)
        ]

    shown = pd.DataFrame(
        {
            "scene": e["scene"],
            "sigma_c (T = 0 fit)": pm("sigma_c_T0", 4),
            "beta (T = 0 fit)": pm("beta_T0"),
            "sigma_c (collapse)": pm("sigma_c_collapse", 4),
            "psi": pm_window("psi"),
            "1/alpha": pm_window("inv_alpha"),
            "beta = psi alpha": pm("beta"),
            "S_min (theory)": [
                f"{s:.3g} ({t:.3g})" if np.isfinite(s) else ""
                for s, t in zip(e.get("S_min", nan), e.get("theory_S", nan), strict=True)
            ],
            "theory beta, psi, 1/alpha": [
                f"{b:.4g}, {p:.4g}, {a:.4g}"
                for b, p, a in zip(e["theory_beta"], e["theory_psi"], e["theory_inv_alpha"], strict=True)
            ],
            "paper sigma_c, beta": [
                ", ".join(f"{v:.4g}" if np.isfinite(v) else "-" for v in pair)
                for pair in zip(e.get("paper_sigma_c", nan), e.get("paper_beta", nan), strict=True)
            ],
            "beta (T = 0) fits theory": _verdict(e, "beta_T0"),
            "psi fits theory": _verdict(e, "psi"),
            "1/alpha fits theory": _verdict(e, "inv_alpha"),
            "(psi, 1/alpha) fits theory": _joint_verdict(e),
        }
    )
    lines = ["# Summary: fitted exponents against the theory", ""]
    f = tables.get("figures", pd.DataFrame())
    if len(f):
        intro = "Each paper figure's verdict from its scenes' three criteria (below): reproduced when all hold, "
        intro += "not reproduced when none does, partly otherwise."
        lines += ["## Verdicts", "", intro, "", verdict.verdict_markdown(f), ""]
    if len(e) and "T0_ok" in e:
        lines += ["## The criteria of each scene", "", verdict.criteria_text(), "", verdict.criteria_markdown(e), ""]
    lines += [
        "## Exponents",
        "",
        "Uncertainties are one standard error (bootstrap: half the central 68 % range). The T = 0 fit is",
        "`gdot = A (sigma - sigma_c)^beta`; the collapse fit is the free (psi, 1/alpha, sigma_c) of the",
        "Houdayer-Hartmann measure S, with parabolic interpolation (about 1 for a collapse within the",
        "error bars; in brackets, S at the theory's exponents). Theory fits when it lies within",
        f"{Z_MAX:g} standard errors, z = (fit - theory) / error (for the T = 0 beta of a scene with",
        "disorder samples, the error and their spread added in quadrature); (psi, 1/alpha) together when the",
        f"squared Mahalanobis distance d2 (bootstrap errors and correlation) is at most {D2_MAX:.3g} (95.45 %),",
        "and again with the window's systematic errors added: how far the free fit moves when one edge",
        "of its window (the highest or lowest T, the top or bottom quarter of the imposed values) is left",
        "out, beyond what the smaller data set explains (in brackets after psi and 1/alpha). The theory's",
        "beta is psi / (1/alpha).",
        "",
        shown.to_markdown(index=False),
        "",
    ]
    if "collapse_at_bound" in e and e["collapse_at_bound"].fillna(False).astype(bool).any():
        flagged = ", ".join(e.loc[e["collapse_at_bound"].fillna(False).astype(bool), "scene"])
        lines += [
            f"Collapse fits with psi or 1/alpha at the edge of the searched box (box edge: the data "
            f"do not constrain them there, and no pull is given): {flagged}.",
            "",
        ]
    if "disorder_samples" in e and (e["disorder_samples"] > 1).any():
        d = e[e["disorder_samples"] > 1]
        samples = {"scene": d["scene"], "disorder samples": d["disorder_samples"].astype(int)}
        for key, digits in (("sigma_c", 4), ("beta", 3)):
            samples[f"{key}: mean of the samples"] = [f"{m:.{digits}g}" for m in d[f"{key}_sample_mean"]]
            samples[f"{key}: error, spread"] = [
                f"{a:.2g}, {b:.2g}" for a, b in zip(d[f"{key}_T0_err"], d[f"{key}_spread"], strict=True)
            ]
        lines += [
            "## Disorder samples",
            "",
            "The T = 0 fit's statistical error (one disorder sample, the scene's own) beside the",
            "standard deviation of sigma_c and beta over the scene's disorder samples, and their mean:",
            "",
            pd.DataFrame(samples).to_markdown(index=False),
            "",
        ]
    c = tables["constants"]
    if len(c):
        rows = []
        for _, r in c.iterrows():
            keys = [k for k in ("C0", "C", "C_prime", "kappa") if k in r and np.isfinite(r[k])]
            rows.append(
                {
                    "scene": r["scene"],
                    "form": r["form"],
                    "constants": ", ".join(f"{NAMES[k]} = {plus_minus(r[k], r[f'{k}_err'])}" for k in keys)
                    + (" (at a bound)" if r["at_bound"] else ""),
                    "paper": ", ".join(
                        f"{NAMES[k]} = {r[f'paper_{k}']:.4g}" for k in keys if np.isfinite(r.get(f"paper_{k}", np.nan))
                    ),
                    "chi2/dof": f"{r['chi2_dof']:.3g}",
                    "points": int(r["n_points"]),
                }
            )
        lines += ["## Master-curve and Johnson-Samwer constants", "", pd.DataFrame(rows).to_markdown(index=False), ""]
    return "\n".join(lines)
