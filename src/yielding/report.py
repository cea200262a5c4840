"""Pages made from the schema and from a run's results, so that no number or default in the
docs can disagree with the code or with the run: the config reference (``config/README.md``)
and the results page (``docs/results.md``)."""

from glob import glob
from pathlib import Path

import pandas as pd

from . import layout
from .analysis.records import record_of
from .analysis.summary import plus_minus, summary_markdown
from .analysis.verdict import criteria_text, verdict_markdown
from .config import load_schema
from .errors import Refused
from .figure_kinds import KINDS

IMAGES = "results_figures"  # the gallery's images, in a folder beside the page
GROUPS = [
    ("accuracy", "Accuracy (every model, key `accuracy`)"),
    ("pt_params", "Prandtl-Tomlinson (`model: pt`)"),
    ("hamiltonian_params", "Hamiltonian (`model: hamiltonian`)"),
    ("epm_params", "Elasto-plastic (`model: epm`)"),
]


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
    out = [
        "# Config reference",
        "",
        "Made from `src/yielding/config.schema.yaml` by `yielding config-reference` (a test keeps this file",
        "current). A config is checked against the schema before any job, defaults filled in; "
        "`yielding check-config FILE` does the same by hand.",
        "",
        "## Top level",
        "",
        *_table(schema["properties"], schema["required"], defs),
        "",
        "## A scene (`scenes.NAME`)",
        "",
        _text(defs["scene"]),
        "",
        *_table(scene, defs["scene"].get("required", ()), defs),
        "",
    ]
    for group, title in GROUPS:
        out += [f"## {title}", "", _text(defs[group]), "", *_table(defs[group]["properties"]), ""]
    figure = defs["figure"]
    out += [
        "## Figures (`figures.figNN_LABEL`)",
        "",
        *_table(figure["properties"], figure.get("required", ()), defs),
        "",
        "The keys of each kind:",
        "",
    ]
    for case in defs["figure"]["allOf"]:
        kind = case["if"]["properties"]["kind"]["const"]
        props = {k: v for k, v in case["then"]["properties"].items() if v}
        out += [f"### `kind: {kind}`", "", *_table(props), ""]
    return "\n".join(out)


def _measured(exponents: pd.DataFrame, scenes: list[str]) -> list[str]:
    """The summary's numbers behind a figure's verdict: one line per scene."""
    lines = []
    for _, r in exponents[exponents["scene"].isin(scenes)].iterrows():
        parts = [f"sigma_c (T = 0) = {plus_minus(r.get('sigma_c_T0'), r.get('sigma_c_T0_err'), 4)}"]
        if r.get("T0_shape") == "flat":
            parts.append("T = 0 curve flat")
        else:
            beta = plus_minus(r.get("beta_T0"), r.get("beta_T0_err"))
            parts.append(f"beta (T = 0) = {beta} (theory {r['theory_beta']:.4g})")
        for key, name in (("psi", "psi"), ("inv_alpha", "1/alpha")):
            window = r.get(f"{key}_window_sys", float("nan"))
            extra = f", window {window:.2g}" if pd.notna(window) else ""
            value = plus_minus(r.get(key), r.get(f"{key}_err"))
            parts.append(f"{name} = {value}{extra} (theory {r[f'theory_{key}']:.4g})")
        s_min, s_theory = r.get("S_min", float("nan")), r.get("theory_S", float("nan"))
        parts.append(f"S_min = {s_min:.3g}, S at the theory's exponents = {s_theory:.3g}")
        lines.append(f"- `{r['scene']}`: " + "; ".join(parts))
    return lines


def gallery(results: Path, tables: dict, images: str) -> list[str]:
    """The verdict table, the forest plot, then each judged figure: its image (``images/NAME.png``),
    the paper's claim, the summary's numbers, the verdict and its cause."""
    figures, exponents = tables.get("figures", pd.DataFrame()), tables.get("exponents", pd.DataFrame())
    if not len(figures):
        return []
    out = ["## Verdicts", "", verdict_markdown(figures, cause=False), "", criteria_text(), ""]
    if Path(layout.figure(results, "exponents", "png")).exists():
        image = f"![Exponents over the theory's]({images}/exponents.png)"
        out += ["## The exponents against the theory", "", image, ""]
    for _, f in figures.iterrows():
        out += [f"## {f['figure']}", ""]
        if Path(layout.figure(results, f["figure"], "png")).exists():
            out += [f"![{f['figure']}]({images}/{f['figure']}.png)", ""]
        if f.get("caption"):
            out += [f"*{f['caption']}*", ""]
        out += [f"**The paper:** {f['claim'] or '(no claim in the config)'}", ""]
        measured = _measured(exponents, f["scenes"].split(", ")) if len(exponents) else []
        if measured:
            out += ["**Measured:**", "", *measured, ""]
        out += [f"**Verdict: {f['verdict']}** ({int(f['held'])} of {int(f['criteria'])} criteria hold)."]
        if f["cause"]:
            out += [f"Cause: {f['cause']}."]
        out += [""]
    return out


def gallery_images(results: Path, tables: dict) -> list[Path]:
    """The PNGs the gallery links: the forest plot and each judged figure's, where they exist."""
    names = ["exponents", *tables.get("figures", pd.DataFrame({"figure": []}))["figure"]]
    return [p for p in (Path(layout.figure(results, n, "png")) for n in names) if p.exists()]


README_BLOCK = ("<!-- verdicts: begin -->", "<!-- verdicts: end -->")


def readme_with_verdicts(readme: str, tables: dict) -> str:
    """``readme`` with the text between its :data:`README_BLOCK` markers replaced by the verdict
    table (figure, claim, verdict) of the summary ``tables``."""
    begin, end = README_BLOCK
    if begin not in readme or end not in readme:
        raise Refused(f"the README has no verdict block ({begin} ... {end})")
    head, rest = readme.split(begin, 1)
    table = verdict_markdown(tables["figures"], cause=False)
    return f"{head}{begin}\n{table}\n{end}{rest.split(end, 1)[1]}"


def read_summary(results: Path) -> dict[str, pd.DataFrame]:
    """The run's summary tables by name, each without its all-NaN columns."""
    summary = pd.read_parquet(layout.summary(results, "parquet"))
    tables = {name: rows.drop(columns="table").dropna(axis=1, how="all") for name, rows in summary.groupby("table")}
    tables.setdefault("constants", pd.DataFrame())
    return tables


def results_page(results: Path, images: str = IMAGES) -> str:
    """The results page of the run in ``results``: the gallery (verdicts, the forest plot, each
    paper figure with its claim, numbers and verdict), then its summary (exponents against the
    theory and the paper, master-curve and Johnson-Samwer constants), the T = 0 fits, the cost of
    its points by model and its accuracy study. Images are linked as ``images/NAME.png``; the
    benchmarks' tables are on the measurements page (:mod:`yielding.measurements`)."""
    results = Path(results)
    tables = read_summary(results)
    out = [
        "# Results of the run",
        "",
        f"Made by `yielding report {results}` from the run's own files; every number below is that run's.",
        "",
        *gallery(results, tables, images),
    ]
    fits = sorted(glob(layout.fit(results, "*", "T0")))
    if fits:
        t0 = pd.concat([pd.read_parquet(p) for p in fits], ignore_index=True)
        cols = [
            "scene",
            "shape",
            "sigma_c",
            "sigma_c_err",
            "beta",
            "beta_boot_err",
            "chi2_dof",
            "n_points",
            "gdot_min",
            "gdot_max",
            "range_rule",
        ]
        out += ["## T = 0 fits", "", t0[[c for c in cols if c in t0]].to_markdown(index=False, floatfmt=".4g"), ""]
    summary = summary_markdown({k: v for k, v in tables.items() if k != "figures"})
    out += ["#" + line if line.startswith("#") else line for line in summary.splitlines()] + [""]
    points = sorted(glob(layout.point(results, "*", "*", "*", "*")))
    if points:
        rows = pd.concat([pd.read_parquet(p, columns=["model", "scene", "wall_s"]) for p in points])
        cost = rows.groupby("model")["wall_s"].agg(points="size", wall_s="sum").reset_index()
        cost["share"] = cost["wall_s"] / cost["wall_s"].sum()
        out += [
            "## Where the simulation time went",
            "",
            "The points' own wall time (`wall_s`), by model:",
            "",
            cost.to_markdown(index=False, floatfmt=".3g"),
            "",
        ]
        jobs = sorted(glob(layout.benchmark(results, "simulate", "**/*"), recursive=True))
        if jobs:
            job_s = sum(float(pd.read_csv(p, sep="\t")["s"].iloc[0]) for p in jobs)
            out += [
                f"The simulate jobs ran {job_s:.0f} s in all (Snakemake's `benchmark` files); "
                f"{cost['wall_s'].sum() / job_s:.0%} of that was simulation, the rest process start, "
                "imports, compiled-code loads and FFT plans.",
                "",
            ]
    out += _study_section(Path(layout.study(results, "accuracy.parquet")))
    return "\n".join(out)


def _study_section(path: Path) -> list[str]:
    """The accuracy study's tables, where the run has one (``snakemake --cores 2 accuracy``)."""
    from .study import cheapest

    if not path.exists():
        return []
    study = pd.read_parquet(path)
    cols = [
        "base",
        "knob",
        "value",
        "seconds",
        "sigma_c",
        "sigma_c_err",
        "sigma_c_error",
        "beta",
        "beta_err",
        "beta_error",
        "theory_S",
        "pareto_beta_error",
        "paper_seconds",
    ]
    return [
        "## The accuracy study",
        "",
        f"`snakemake --cores 2 accuracy`, as recorded in `{path}` (figures beside it). What a beta within "
        "10, 3 and 1 % of the theory's cost (core-seconds of the points), and the knob that moves beta most:",
        "",
        cheapest(study).to_markdown(index=False, floatfmt=".3g"),
        "",
        "Every variant (one knob at a time; `sigma_c_error` against the variant with the smallest stated "
        "error, `beta_error` against the theory):",
        "",
        study[cols].to_markdown(index=False, floatfmt=".4g"),
        "",
    ]


def measured(kind: str, inputs: list[str]) -> str:
    """What a figure measured: each row, among the fit tables of its ``inputs``, of the records its
    kind reports (:attr:`yielding.figure_kinds.FigureKind.reports`): a flow_collapse figure's S
    and effective beta, the T = 0 fit's sigma_c and beta, the free collapse fit's psi and 1/alpha."""
    reported = {name for record in KINDS[kind].reports for name in record.FIT}
    parts = []
    for path in inputs:
        table = pd.read_parquet(path)
        if "fit" in table:
            parts += [record_of(row).describe() for _, row in table.iterrows() if row["fit"] in reported]
    return "; ".join(parts)
