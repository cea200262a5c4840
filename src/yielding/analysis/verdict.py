"""The verdict on the paper's claims, computed from the summary's exponents.

Three criteria for each scene with a theory entry:

- ``T0_ok``: the T = 0 beta lies within ``REL_TOL`` of the theory's,
  ``|beta_T0 / beta_theory - 1| <= REL_TOL``. A flat T = 0 curve (the instantaneous EPM) has no
  beta: its plateau lies within ``SIGMA_C_TOL`` of the paper's sigma_c where the paper gives one,
  ``|sigma_c_T0 - sigma_c_paper| <= SIGMA_C_TOL``; else a flat curve is what is expected.
- ``collapse_ok``: the theory's exponents collapse the data nearly as well as the best ones do,
  ``S_theory <= S_RATIO_MAX S_min``, and the data collapse at all, ``S_min <= S_MIN_MAX``.
- ``free_fit_ok``: the free collapse fit lands on the theory: psi and 1/alpha each within
  ``REL_TOL`` of the theory's, the theory inside the fit's joint 2-sigma region with the window's
  systematic errors added (``psi_inv_alpha_consistent_window``), the fit not at the edge of its box.

A figure's verdict comes from its scenes' criteria: ``reproduced`` when every one holds, ``not
reproduced`` when none does, ``partly`` otherwise; ``not judged`` for a figure none of whose
scenes has a theory entry. A figure not fully reproduced gets a cause of one sentence: the
figure's own ``cause`` from the config where it gives one, else the failing criteria by name.
"""

import numpy as np
import pandas as pd

REL_TOL = 0.10
SIGMA_C_TOL = 0.005
S_RATIO_MAX = 2.0
S_MIN_MAX = 20.0
CRITERIA = {
    "T0_ok": "the T = 0 fit",
    "collapse_ok": "the collapse at the theory's exponents",
    "free_fit_ok": "the free collapse fit",
}
FAILURES = {
    "T0_ok": "the T = 0 beta lies off the theory's (beta_T0)",
    "T0_ok_flat": "the T = 0 plateau lies off the paper's sigma_c (sigma_c_T0)",
    "collapse_ok": "the theory's exponents collapse the data worse than the best ones do (theory_S, S_min)",
    "collapse_ok_none": "the data do not collapse at any exponents (S_min)",
    "free_fit_ok": "the free collapse fit lands off the theory (psi, inv_alpha, theory_d2_window)",
    "free_fit_ok_box": "the free collapse fit sits at the edge of its box (collapse_at_bound)",
}
VERDICTS = ("reproduced", "partly", "not reproduced", "not judged")


def _get(row: pd.Series, key: str) -> float:
    value = row.get(key, np.nan)
    return float(value) if value is not None and pd.notna(value) else np.nan


def _flat(row: pd.Series) -> bool:
    return row.get("T0_shape") == "flat"


def _at_bound(row: pd.Series) -> bool:
    flag = row.get("collapse_at_bound", False)
    return bool(flag) if pd.notna(flag) else False


def criteria(row: pd.Series) -> dict:
    """The three criteria of one scene's exponents row, and the numbers behind them: ``beta_T0_dev``
    (beta_T0 / beta_theory - 1), ``sigma_c_T0_dev`` (sigma_c_T0 - sigma_c_paper), ``S_ratio``
    (S_theory / S_min), ``psi_dev`` and ``inv_alpha_dev`` (the free fit over the theory, less 1).
    A criterion whose numbers are missing does not hold."""
    out = {
        "beta_T0_dev": _get(row, "beta_T0") / _get(row, "theory_beta") - 1,
        "sigma_c_T0_dev": _get(row, "sigma_c_T0") - _get(row, "paper_sigma_c"),
        "S_ratio": _get(row, "theory_S") / _get(row, "S_min"),
        "psi_dev": _get(row, "psi") / _get(row, "theory_psi") - 1,
        "inv_alpha_dev": _get(row, "inv_alpha") / _get(row, "theory_inv_alpha") - 1,
    }
    if _flat(row):
        dev = out["sigma_c_T0_dev"]
        has_paper = np.isfinite(_get(row, "paper_sigma_c"))
        out["T0_ok"] = bool(abs(dev) <= SIGMA_C_TOL) if has_paper else np.isfinite(_get(row, "sigma_c_T0"))
    else:
        out["T0_ok"] = bool(abs(out["beta_T0_dev"]) <= REL_TOL)
    s_min = _get(row, "S_min")
    out["collapse_ok"] = bool(out["S_ratio"] <= S_RATIO_MAX and s_min <= S_MIN_MAX)
    window = row.get("psi_inv_alpha_consistent_window", False)
    out["free_fit_ok"] = bool(
        abs(out["psi_dev"]) <= REL_TOL
        and abs(out["inv_alpha_dev"]) <= REL_TOL
        and bool(window if pd.notna(window) else False)
        and not _at_bound(row)
    )
    return out


def scene_criteria(exponents: pd.DataFrame) -> pd.DataFrame:
    """``exponents`` with :func:`criteria`'s columns added, row by row."""
    if not len(exponents):
        return exponents.assign(**{k: pd.Series(dtype=bool) for k in CRITERIA})
    return pd.concat([exponents, exponents.apply(lambda r: pd.Series(criteria(r)), axis=1)], axis=1)


def _failure(row: pd.Series, key: str) -> str:
    if key == "T0_ok" and _flat(row):
        key = "T0_ok_flat"
    elif key == "collapse_ok" and not _get(row, "S_min") <= S_MIN_MAX:
        key = "collapse_ok_none"
    elif key == "free_fit_ok" and _at_bound(row):
        key = "free_fit_ok_box"
    return f"{row['scene']}: {FAILURES[key]}"


def figure_verdict(scenes: pd.DataFrame, cause: str = "") -> dict:
    """The verdict of a figure from its scenes' criteria rows (:func:`scene_criteria`): the word,
    the criteria held and counted, the failing ones and the cause."""
    if not len(scenes):
        cause = "none of its scenes has a theory entry"
        return {"verdict": "not judged", "held": 0, "criteria": 0, "failing": "", "cause": cause}
    flags = [(row, key, bool(row[key])) for _, row in scenes.iterrows() for key in CRITERIA]
    held = sum(ok for *_, ok in flags)
    failing = [_failure(row, key) for row, key, ok in flags if not ok]
    verdict = "reproduced" if held == len(flags) else "not reproduced" if held == 0 else "partly"
    why = "" if verdict == "reproduced" else (cause or "; ".join(failing))
    return {"verdict": verdict, "held": held, "criteria": len(flags), "failing": "; ".join(failing), "cause": why}


def figure_verdicts(exponents: pd.DataFrame, figures: dict) -> pd.DataFrame:
    """One row per figure of ``figures`` ({name: {scenes, caption, claim, cause}}, the paper's
    figures of a config), by name: its caption, claim and scenes, and :func:`figure_verdict`; ``exponents``
    with or without :func:`scene_criteria`'s columns."""
    judged = exponents if set(CRITERIA) <= set(exponents.columns) else scene_criteria(exponents)
    rows = []
    for name, spec in figures.items():
        scenes = judged[judged["scene"].isin(spec["scenes"])] if len(judged) else judged
        verdict = figure_verdict(scenes, spec.get("cause", ""))
        text = {k: spec.get(k, "") for k in ("caption", "claim")}
        rows.append({"figure": name, "scenes": ", ".join(spec["scenes"]), **text, **verdict})
    columns = ["figure", "scenes", "caption", "claim", "verdict", "held", "criteria", "failing", "cause"]
    return pd.DataFrame(rows, columns=columns).sort_values("figure", ignore_index=True)


def verdict_markdown(figures: pd.DataFrame, cause: bool = True) -> str:
    """The verdicts as a Markdown table: figure, the paper's claim, verdict (and the cause)."""
    columns = ["figure", "claim", "verdict"] + (["cause"] if cause else [])
    names = {"claim": "the paper's claim"}
    shown = figures[columns].fillna("").rename(columns=names)
    return shown.to_markdown(index=False)


def criteria_text() -> str:
    """The three criteria in words, with their thresholds."""
    return (
        f"T = 0: the T = 0 beta within {REL_TOL:.0%} of the theory's (a flat curve: its plateau within "
        f"{SIGMA_C_TOL:g} of the paper's sigma_c, where it gives one). Collapse: S at the theory's exponents "
        f"at most {S_RATIO_MAX:g} times S_min, and S_min at most {S_MIN_MAX:g}. Free fit: psi and 1/alpha each "
        f"within {REL_TOL:.0%} of the theory's, the theory inside the fit's 2-sigma region with the window's "
        "errors added, and the fit not at the edge of its box."
    )


def criteria_markdown(exponents: pd.DataFrame) -> str:
    """Each scene's three criteria, yes or no, with the numbers behind them ("not measured" where
    a number is missing)."""

    def word(r, key, template, *numbers):
        values = [_get(r, n) for n in numbers]
        text = template.format(*values) if all(np.isfinite(values)) else "not measured"
        return f"{'yes' if bool(r.get(key, False)) else 'no'} ({text})"

    rows = []
    for _, r in exponents.iterrows():
        if _flat(r):
            t0 = word(r, "T0_ok", "plateau {:+.2g} from the paper's sigma_c", "sigma_c_T0_dev")
            if not np.isfinite(_get(r, "paper_sigma_c")):
                t0 = word(r, "T0_ok", "flat, as expected; sigma_c {:.4g}", "sigma_c_T0")
        else:
            t0 = word(r, "T0_ok", "beta {:+.1%} from the theory's", "beta_T0_dev")
        rows.append(
            {
                "scene": r["scene"],
                "T = 0": t0,
                "collapse": word(r, "collapse_ok", "S_theory / S_min = {:.3g}, S_min = {:.3g}", "S_ratio", "S_min"),
                "free fit": word(r, "free_fit_ok", "psi {:+.1%}, 1/alpha {:+.1%}", "psi_dev", "inv_alpha_dev"),
            }
        )
    return pd.DataFrame(rows).to_markdown(index=False)
