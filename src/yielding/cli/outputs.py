"""The commands that draw, show and document: figure, exponents, show, report, measurements,
config-reference."""

from pathlib import Path

from .. import layout
from ..errors import ConfigError
from ..io import read_parquets, write_bytes
from .args import float_format, json_object


def cmd_figure(args) -> None:
    from ..figure_kinds import KINDS

    spec = args.spec
    if spec.get("kind") not in KINDS:
        raise ConfigError(f"--spec: kind = {spec.get('kind')!r}; one of {sorted(KINDS)}")
    KINDS[spec["kind"]].draw(args.name, spec, args.inputs, args.out)


def cmd_exponents(args) -> None:
    import pandas as pd

    from ..figures.exponents import forest

    summary = pd.read_parquet(args.summary)
    forest(summary[summary["table"] == "exponents"].dropna(axis=1, how="all"), args.out)


def cmd_show(args) -> None:
    table = read_parquets(args.files)
    if args.columns:
        columns = args.columns.split(",")
        if missing := [c for c in columns if c not in table]:
            raise ConfigError(f"--columns: no column {', '.join(map(repr, missing))}; columns: {list(table)}")
        table = table[columns]
    print(table.to_markdown(index=False, floatfmt=args.floatfmt))


REFERENCE_DEPENDS = ("pt", "hamiltonian", "epm", "analysis.summary")  # what a run's summary depends on


def cmd_report(args) -> None:
    import pandas as pd

    from ..report import IMAGES, gallery_images, read_summary, readme_with_verdicts, results_page

    results = Path(args.results)
    if args.reference and not Path(args.reference).is_dir():
        raise ConfigError(f"--reference {args.reference}: no such folder")
    if not Path(layout.summary(results, "parquet")).exists():
        raise ConfigError(f"{layout.summary(results, 'parquet')} does not exist: run the workflow first")
    if args.reference:
        from ..provenance import write_table

        summary = pd.read_parquet(layout.summary(results, "parquet"))
        write_table(summary, layout.summary(args.reference, "parquet"), depends=REFERENCE_DEPENDS)
    if args.readme:
        readme = Path(args.readme)
        write_bytes(readme_with_verdicts(readme.read_text(), read_summary(results)).encode(), readme)
    if args.out:
        out = Path(args.out)
        write_bytes(results_page(results, images=IMAGES).encode(), out)
        for image in gallery_images(results, read_summary(results)):
            write_bytes(image.read_bytes(), out.parent / IMAGES / image.name)


def cmd_measurements(args) -> None:
    from ..measurements import write_page

    for option, folder in (("--reference", args.reference), ("--results", args.results)):
        if folder is not None and not Path(folder).is_dir():
            raise ConfigError(f"{option} {folder}: no such folder")
    write_page(args.out, args.reference, args.results)


def cmd_config_reference(args) -> None:
    from ..report import config_reference

    write_bytes((config_reference() + "\n").encode(), args.out)


def register(sub) -> None:
    """Their parsers."""
    p = sub.add_parser("figure", help="draw one figure (PDF, PNG and the Parquet of its numbers)")
    p.add_argument("name", metavar="NAME", help="figNN_LABEL")
    p.add_argument("inputs", nargs="+", metavar="INPUT.parquet")
    p.add_argument("--spec", required=True, type=json_object, metavar="JSON", help="the figure's config entry")
    p.add_argument("--out", required=True, metavar="OUT.pdf", help="the PDF; the PNG and Parquet go beside it")
    p.set_defaults(func=cmd_figure)

    p = sub.add_parser("exponents", help="the forest plot of a summary's exponents against the theory's")
    p.add_argument("summary", metavar="SUMMARY.parquet", help="summary.parquet of a run")
    p.add_argument(
        "--out", required=True, metavar="OUT.pdf", help="the PDF; its PNG and the Parquet of its numbers go beside it"
    )
    p.set_defaults(func=cmd_exponents)

    p = sub.add_parser("show", help="print Parquet results as a Markdown table")
    p.add_argument("files", nargs="+", metavar="FILE.parquet")
    p.add_argument("--columns", default="", help="comma-separated columns to show")
    p.add_argument("--floatfmt", default=".4g", type=float_format, help="format of the numbers (default .4g)")
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("report", help="the docs' results page, made from a run's results folder")
    p.add_argument("results", metavar="DIR", help="the run's results folder (with summary.parquet)")
    p.add_argument("--out", metavar="OUT.md", help="Markdown file (written atomically), its images beside it")
    p.add_argument("--readme", metavar="README.md", help="rewrite this file's verdict table from the run's summary")
    p.add_argument("--reference", metavar="DIR", help="keep the run's summary there, with its provenance (reference/)")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("measurements", help="the docs' measurements page, made from the reference and benchmark tables")
    p.add_argument("--reference", default="reference", metavar="DIR", help="the folder of committed reference tables")
    p.add_argument(
        "--results", default=None, metavar="DIR", help="a results folder whose benchmark tables win when newer"
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="OUT.md",
        help="Markdown file (its pictures in the folder beside it of its name)",
    )
    p.set_defaults(func=cmd_measurements)

    p = sub.add_parser("config-reference", help="the config reference (config/README.md), made from the schema")
    p.add_argument("--out", required=True, metavar="OUT.md", help="Markdown file (written atomically)")
    p.set_defaults(func=cmd_config_reference)
