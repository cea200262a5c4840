"""The accuracy study: what each knob of a scene buys in its headline numbers, and at what cost.

A config's ``study`` entry, ``{SCENE: {knobs: {KNOB: [values]}, sigma_c: exact}}``, makes one
variant scene per knob value, every other setting kept at the scene's own (one knob at a
time). A knob is a key of the scene's model parameters (``L``, ``dt``, ``eps``, ``integrator``,
...), an accuracy key (``rel_err``, ``abs_err``, ``t_max``, ``min_eff``), or ``gdot_min`` /
``sigma_min`` (the lowest driving value: the scene's grid less the values below it; those
variants' points are the scene's own, so they cost no new simulation). Each variant runs
through the workflow as a scene does (points, flow curve, T = 0 fit, collapse fit), and
:func:`table` sets their headline numbers beside their cost:

- ``seconds``: the core-seconds of the variant's points (the sum of their ``wall_s``, one core
  each), and ``paper_seconds`` beside it, the scene's cost in ``config/paper.yaml`` as
  :func:`yielding.cost.predict` estimates it from these points;
- ``sigma_c_error``: ``|sigma_c - sigma_c_ref| / sigma_c_ref``, the reference being the
  entry's exact ``sigma_c`` where one is known, else the scene's variant with the smallest
  stated sigma_c error (``reference`` marks it; its own error is then 0 by construction);
- ``beta_error``: ``|beta - beta_theory| / beta_theory`` (the fidelity criterion's measure);
- ``theory_S``: the collapse measure at the theory's exponents (its best sigma_c);
- ``pareto_<measure>``: no other variant of the scene is at most as costly with at most that
  error, one of them strictly.
"""

import numpy as np
import pandas as pd

from . import scenes
from .analysis.records import T0Fit
from .config import validate
from .cost import as_records, predict
from .errors import ConfigError
from .scenes import point_scene as point_scene  # as the workflow and check-config call it

MEASURES = ("sigma_c_error", "beta_error", "theory_S")


def variants(config: dict) -> dict[str, dict]:
    """The study's variant scenes (:func:`yielding.scenes.variants`), each validated as a scene."""
    return scenes.variants(config, validate)


def with_variants(config: dict) -> dict:
    """``config`` with the study's variant scenes (:func:`variants`) among its scenes."""
    return scenes.with_variants(config, validate)


def variant_row(meta: dict, flow: pd.DataFrame, t0, collapse: dict, theory: dict) -> dict:
    """One row of the study from a variant's (or its base scene's) flow curve and fits (``t0``: its
    T = 0 fit's row, :class:`yielding.analysis.records.T0Fit`); ``meta``: its ``base``, ``knob`` and
    ``value``; ``theory``: the scene's psi and inv_alpha."""
    t0 = T0Fit.from_row(t0)
    return {
        "base": meta["base"],
        "knob": meta["knob"],
        "value": str(meta["value"]),
        "seconds": float(flow["wall_s"].sum()),
        "points": len(flow),
        "sigma_c": float(t0.sigma_c),
        "sigma_c_err": float(t0.sigma_c_boot_err),
        "beta": float(t0.beta),
        "beta_err": float(t0.beta_boot_err),
        "theory_beta": float(theory["psi"]) / float(theory["inv_alpha"]),
        "theory_S": float(collapse.get("theory_S", np.nan)),
    }


def paper_seconds(paper: dict | None, base: str, flow: pd.DataFrame) -> float:
    """The core-seconds of scene ``base`` in the (validated) ``paper`` config, predicted from the
    points in ``flow`` (:func:`yielding.cost.predict`); NaN where the paper config lacks it."""
    if paper is None or base not in paper["scenes"]:
        return float("nan")
    one = paper | {"scenes": {base: paper["scenes"][base]}}
    return float(predict(one, as_records(flow.assign(scene=base)))["seconds"].sum())


def estimate_inputs(config: dict, records: pd.DataFrame) -> tuple[dict, pd.DataFrame]:
    """For ``yielding estimate --study``: the variants with points of their own, as a config's
    scenes, and the records, where a variant without records of its own borrows its scene's
    (brought to the variant by the estimate's scaling laws)."""
    found = variants(config)
    own = {name: v for name, v in found.items() if point_scene(found, name) == name}
    borrowed = [
        records[records["scene"] == v["base"]].assign(scene=name)
        for name, v in own.items()
        if not (records["scene"] == name).any()
    ]
    return config | {"scenes": {n: v["scene"] for n, v in own.items()}}, pd.concat([records, *borrowed])


def pareto(cost, error) -> np.ndarray:
    """True where no other entry has cost <= and error <=, one strictly (NaN errors: False)."""
    cost, error = np.asarray(cost, float), np.asarray(error, float)
    ok = np.isfinite(cost) & np.isfinite(error)
    front = np.zeros(len(cost), bool)
    for i in np.flatnonzero(ok):
        no_worse = ok & (cost <= cost[i]) & (error <= error[i])
        better = no_worse & ((cost < cost[i]) | (error < error[i]))
        front[i] = not better.any()
    return front


def table(rows: pd.DataFrame, exact_sigma_c: dict[str, float] | None = None) -> pd.DataFrame:
    """The study table from one row per scene or variant: ``base``, ``knob``, ``value`` (the base
    scene's own row: knob ``default``), ``seconds``, ``sigma_c``, ``sigma_c_err``, ``beta``,
    ``beta_err``, ``theory_beta``, ``theory_S``; adds the error measures, ``reference`` and the
    Pareto flags (module docstring). ``exact_sigma_c``: the known sigma_c of a base scene."""
    exact_sigma_c = exact_sigma_c or {}
    out = []
    for base, group in rows.groupby("base", sort=False):
        group = group.copy()
        if base in exact_sigma_c:
            ref = float(exact_sigma_c[base])
            group["reference"] = False
        else:
            best = group["sigma_c_err"].idxmin()
            ref = float(group.loc[best, "sigma_c"])
            group["reference"] = group.index == best
        group["sigma_c_ref"] = ref
        group["sigma_c_error"] = (group["sigma_c"] - ref).abs() / abs(ref)
        group["beta_error"] = (group["beta"] - group["theory_beta"]).abs() / group["theory_beta"]
        for measure in MEASURES:
            group[f"pareto_{measure}"] = pareto(group["seconds"], group[measure])
        out.append(group)
    return pd.concat(out, ignore_index=True)


def from_fits(spec: dict, paper: dict | None) -> pd.DataFrame:
    """:func:`table` of the variants in ``spec``, ``{variants: [{base, knob, value, flow, t0,
    collapse}], theory: {scene: {psi, inv_alpha}}, exact_sigma_c: {scene: value}}`` (the files
    of each variant's flow curve and fits), with each scene's ``paper_seconds`` in ``paper``."""
    for key in ("variants", "theory"):
        if key not in spec:
            raise ConfigError(f"--spec: the key {key!r} is missing (keys: variants, theory, exact_sigma_c)")
    rows, paper_s = [], {}
    for v in spec["variants"]:
        flow = pd.read_parquet(v["flow"])
        t0, collapse = pd.read_parquet(v["t0"]).iloc[0], pd.read_parquet(v["collapse"]).iloc[0]
        rows.append(variant_row(v, flow, t0, collapse, spec["theory"][v["base"]]))
        if v["knob"] == "default":
            paper_s[v["base"]] = paper_seconds(paper, v["base"], flow)
    out = table(pd.DataFrame(rows), spec.get("exact_sigma_c"))
    out["paper_seconds"] = out["base"].map(paper_s)
    return out


def markdown(study: pd.DataFrame) -> str:
    """The study's page: the cheapest variant per error level (:func:`cheapest`), then every one."""
    text = [
        "# The accuracy study",
        "",
        cheapest(study).to_markdown(index=False, floatfmt=".3g"),
        "",
        study.to_markdown(index=False, floatfmt=".4g"),
        "",
    ]
    return "\n".join(text)


def cheapest(study: pd.DataFrame, levels=(0.10, 0.03, 0.01)) -> pd.DataFrame:
    """Per base scene and level: the cheapest variant whose beta is within that relative distance
    of the theory's together with its error (``(|beta - theory| + beta_err) / theory <= level``:
    a beta known only to 8 % cannot show 3 %; none: ``seconds`` NaN), what limits the closest
    variant (``bias``, its distance, or ``statistics``, its error), and the knob whose values
    move beta most."""
    out = []
    for base, group in study.groupby("base", sort=False):
        bound = group["beta_error"] + group["beta_err"] / group["theory_beta"]
        varied = group[group["knob"] != "default"]
        spread = varied.groupby("knob")["beta"].agg(lambda b: b.max() - b.min()) if len(varied) else pd.Series()
        closest = group.loc[bound.idxmin()] if bound.notna().any() else None
        for level in levels:
            ok = group[bound <= level]
            row = ok.loc[ok["seconds"].idxmin()] if len(ok) else None
            out.append(
                {
                    "base": base,
                    "level": level,
                    "seconds": float(row["seconds"]) if row is not None else float("nan"),
                    "variant": _label(row) if row is not None else "not reached",
                    "closest": _label(closest) if closest is not None else "",
                    "closest_bound": float(bound.min()),
                    "limited_by": (
                        "statistics" if closest["beta_err"] / closest["theory_beta"] > closest["beta_error"] else "bias"
                    )
                    if closest is not None
                    else "",
                    "knob_moving_beta_most": str(spread.idxmax()) if spread.notna().any() else "",
                }
            )
    return pd.DataFrame(out)


def _label(row) -> str:
    return "the scene's own" if row["knob"] == "default" else f"{row['knob']} = {row['value']}"
