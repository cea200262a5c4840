"""Pages made from the schema and from a run's results, so that no number or default in the
docs can disagree with the code or with the run: the config reference (``config/README.md``)
and the results page (``docs/results.md``)."""

from pathlib import Path

import pandas as pd

from .analysis.summary import summary_markdown
from .config import load_schema

GROUPS = [("accuracy", "Accuracy (every model, key `accuracy`)"), ("pt_params", "Prandtl-Tomlinson (`model: pt`)"),
          ("hamiltonian_params", "Hamiltonian (`model: hamiltonian`)"),
          ("epm_params", "Elasto-plastic (`model: epm`)")]  # fmt: skip
BENCHMARKS = {
    "epm_instantaneous_size.parquet": ("Instantaneous EPM: sigma_c against L",
                                       "python benchmarks/epm_instantaneous.py --study size"),
    "epm_instantaneous_dt.parquet": ("Instantaneous EPM: the thermal branch against dt",
                                     "python benchmarks/epm_instantaneous.py --study dt"),
    "calibrate_errors.parquet": ("Error bars against the scatter of replicas", "python benchmarks/calibrate_errors.py"),
    "chain_scatter.parquet": ("Error bars against the scatter of a flow curve's points (config/ham_chains.yaml)",
                              "python benchmarks/chain_scatter.py results/ham_chains/flowcurves/ham_*.parquet"),
    "collapse_windows.parquet": ("The free collapse fit in windows T <= T_max (config/epm_lowT.yaml)",
                                 "python benchmarks/collapse_windows.py results/epm_lowT/flowcurves/epm_*.parquet"),
}  # fmt: skip


def _text(sub: dict, defs: dict | None = None) -> str:
    """A key's description, or that of the definition it refers to."""
    if "description" not in sub and defs and "$ref" in str(sub):
        ref = sub.get("$ref") or sub.get("additionalProperties", {}).get("$ref", "")
        sub = defs.get(ref.rsplit("/", 1)[-1], {})
    return " ".join(str(sub.get("description", "")).split()).replace("|", "\\|")


def _default(key: str, sub: dict, required) -> str:
    if "default" in sub:
        return f"`{sub['default']}`"
    return "(required)" if key in required else ""


def _table(properties: dict, required=(), defs: dict | None = None) -> list[str]:
    rows = ["| key | default | meaning |", "|---|---|---|"]
    return rows + [f"| `{k}` | {_default(k, sub, required)} | {_text(sub, defs)} |" for k, sub in properties.items()]


def config_reference() -> str:
    """The config keys, each with its default and meaning, from ``config.schema.yaml``."""
    schema = load_schema()
    defs = schema["$defs"]
    scene = defs["scene"]["properties"]
    out = ["# Config reference", "",
           "Made from `src/yielding/config.schema.yaml` by `yielding config-reference` (a test keeps this file",
           "current). A config is checked against the schema before any job, defaults filled in; "
           "`yielding check-config FILE` does the same by hand.", "",
           "## Top level", "", *_table(schema["properties"], schema["required"], defs), "",
           "## A scene (`scenes.NAME`)", "", _text(defs["scene"]), "",
           *_table(scene, defs["scene"].get("required", ()), defs), ""]  # fmt: skip
    for group, title in GROUPS:
        out += [f"## {title}", "", _text(defs[group]), "", *_table(defs[group]["properties"]), ""]
    figure = defs["figure"]
    out += ["## Figures (`figures.figNN_LABEL`)", "", *_table(figure["properties"], figure.get("required", ()), defs),
            "", "The keys of each kind:", ""]  # fmt: skip
    for case in defs["figure"]["allOf"]:
        kind = case["if"]["properties"]["kind"]["const"]
        props = {k: v for k, v in case["then"]["properties"].items() if v}
        out += [f"### `kind: {kind}`", "", *_table(props), ""]
    return "\n".join(out)


def _benchmark_sections(folder: Path) -> list[str]:
    out = []
    for name, (title, command) in BENCHMARKS.items():
        path = folder / name
        if path.exists():
            table = pd.read_parquet(path).drop(columns=["arguments"], errors="ignore")
            keep = [c for c in table.columns if not c.startswith(("yielding_", "python", "numpy", "numba", "host"))]
            out += [f"## {title}", "", f"`{command}`, as recorded in `{path}`:", "",
                    table[keep].to_markdown(index=False, floatfmt=".4g"), ""]  # fmt: skip
    return out


def results_page(results: Path) -> str:
    """The results page of the run in ``results``: its summary (exponents against the theory and
    the paper, master-curve and Johnson-Samwer constants), the T = 0 fits, the cost of its
    points by model, and the benchmark tables it holds."""
    results = Path(results)
    summary = pd.read_parquet(results / "summary.parquet")
    tables = {name: rows.drop(columns="table").dropna(axis=1, how="all") for name, rows in summary.groupby("table")}
    tables.setdefault("constants", pd.DataFrame())
    out = [
        "# Results of the run",
        "",
        f"Made by `yielding report {results}` from the run's own files; every number below is that run's.",
        "",
    ]
    fits = sorted((results / "fits").glob("*/T0.parquet"))
    if fits:
        t0 = pd.concat([pd.read_parquet(p) for p in fits], ignore_index=True)
        cols = ["scene", "shape", "sigma_c", "sigma_c_err", "beta", "beta_boot_err", "chi2_dof", "n_points",
                "gdot_min", "gdot_max", "range_rule"]  # fmt: skip
        out += ["## T = 0 fits", "", t0[[c for c in cols if c in t0]].to_markdown(index=False, floatfmt=".4g"), ""]
    out += [summary_markdown(tables).replace("# Summary:", "## Summary:", 1), ""]
    points = sorted((results / "points").glob("*/*/*.parquet"))
    if points:
        rows = pd.concat([pd.read_parquet(p, columns=["model", "scene", "wall_s"]) for p in points])
        cost = rows.groupby("model")["wall_s"].agg(points="size", wall_s="sum").reset_index()
        cost["share"] = cost["wall_s"] / cost["wall_s"].sum()
        out += ["## Where the simulation time went", "", "The points' own wall time (`wall_s`), by model:", "",
                cost.to_markdown(index=False, floatfmt=".3g"), ""]  # fmt: skip
        jobs = sorted((results / "benchmarks" / "simulate").glob("**/*.tsv"))
        if jobs:
            job_s = sum(float(pd.read_csv(p, sep="\t")["s"].iloc[0]) for p in jobs)
            out += [f"The simulate jobs ran {job_s:.0f} s in all (Snakemake's `benchmark` files); "
                    f"{cost['wall_s'].sum() / job_s:.0%} of that was simulation, the rest process start, "
                    "imports, compiled-code loads and FFT plans.", ""]  # fmt: skip
    out += _study_section(results / "study" / "accuracy.parquet")
    out += _benchmark_sections(results / "benchmarks")
    return "\n".join(out)


def _study_section(path: Path) -> list[str]:
    """The accuracy study's tables, where the run has one (``snakemake --cores 2 accuracy``)."""
    from .study import cheapest

    if not path.exists():
        return []
    study = pd.read_parquet(path)
    cols = ["base", "knob", "value", "seconds", "sigma_c", "sigma_c_err", "sigma_c_error", "beta", "beta_err",
            "beta_error", "theory_S", "pareto_beta_error", "paper_seconds"]  # fmt: skip
    return ["## The accuracy study", "",
            f"`snakemake --cores 2 accuracy`, as recorded in `{path}` (figures beside it). What a beta within "
            "10, 3 and 1 % of the theory's cost (core-seconds of the points), and the knob that moves beta most:",
            "", cheapest(study).to_markdown(index=False, floatfmt=".3g"), "",
            "Every variant (one knob at a time; `sigma_c_error` against the variant with the smallest stated "
            "error, `beta_error` against the theory):", "",
            study[cols].to_markdown(index=False, floatfmt=".4g"), ""]  # fmt: skip


def measured(numbers, fits) -> str:
    """What a figure measured, from its numbers (the S of each collapse panel) and its scenes'
    fits (the T = 0 fit's sigma_c and beta, the free collapse fit's psi and 1/alpha)."""
    parts = []
    table = pd.read_parquet(numbers)
    if {"S", "panel", "kind"} <= set(table.columns):  # the collapse panels of a flow_collapse figure
        for (panel, kind), rows in table.dropna(subset=["S"]).groupby(["panel", "kind"]):
            parts.append(f"({panel}) {kind}: S = {rows['S'].iloc[0]:.3g}")
    for path in fits:
        fit = pd.read_parquet(path).iloc[0]
        if fit["fit"] == "T0":
            beta = f"beta = {fit['beta']:.3g} +- {fit['beta_boot_err']:.2g}" if fit["shape"] != "flat" else "flat"
            parts.append(
                f"{fit['scene']} T = 0: sigma_c = {fit['sigma_c']:.4g} +- {fit['sigma_c_boot_err']:.2g}, {beta}"
            )
        elif fit["fit"] == "collapse":
            psi = f"psi = {fit['psi']:.3g} +- {fit['psi_err']:.2g}"
            inv_alpha = f"1/alpha = {fit['inv_alpha']:.3g} +- {fit['inv_alpha_err']:.2g}"
            parts.append(f"{fit['scene']} free collapse: {psi}, {inv_alpha}, S_min = {fit['S_min']:.3g}")
    return "; ".join(parts)
