"""The commands that turn points into flow curves, fits and the summary."""

import json

from ..errors import ConfigError
from ..io import provenance, read_parquets, write_bytes, write_parquet
from .args import json_object, positive, positives


def cmd_aggregate(args) -> None:
    from ..analysis.flowcurve import flow_curve

    write_parquet(flow_curve(read_parquets(args.inputs)), args.out)


def cmd_fit_t0(args) -> None:
    import pandas as pd

    from ..analysis.fits import fit_t0
    from ..analysis.records import T0Fit

    table = pd.read_parquet(args.flowcurve)
    fit = fit_t0(table, args.gdot_min, args.gdot_max, args.sigma_min, args.sigma_max, shape=args.shape)
    write_parquet(pd.DataFrame([{**T0Fit(**fit, scene=args.scene).to_row(), **provenance()}]), args.out)


def cmd_fit_collapse(args) -> None:
    import pandas as pd

    from ..analysis.collapse_curves import select
    from ..analysis.collapse_fit import fit_collapse, held_at
    from ..analysis.collapse_settings import arguments
    from ..analysis.records import CollapseFit

    selection, search = arguments(args.settings)
    theory = (args.theory_psi, args.theory_inv_alpha) if args.theory_psi else None
    if args.sigma_c_from:
        search |= held_at(read_parquets([args.sigma_c_from]).iloc[0])
    result, landscape = fit_collapse(select(pd.read_parquet(args.flowcurve), **selection), theory=theory, **search)
    row = CollapseFit(**result, selection=json.dumps(selection), scene=args.scene).to_row()
    write_parquet(pd.DataFrame([{**row, **provenance()}]), args.out)
    write_parquet(landscape.assign(scene=args.scene), args.landscape)


def cmd_fit_master_curve(args) -> None:
    import pandas as pd

    from ..analysis.master_curve import fit_master_curve, master_points
    from ..analysis.records import MasterCurveFit

    fit_T0 = pd.read_parquet(args.fit_t0).iloc[0]
    points = master_points(pd.read_parquet(args.flowcurve), fit_T0, args.psi, args.inv_alpha)
    fit = fit_master_curve(points["x"], points["y"], points["y_err"], args.inv_alpha)
    row = MasterCurveFit("master_curve", **fit, psi=args.psi, sigma_c=float(fit_T0["sigma_c"]), scene=args.scene)
    write_parquet(pd.DataFrame([{**row.to_row(), **provenance()}]), args.out)


def cmd_fit_johnson_samwer(args) -> None:
    import pandas as pd

    from ..analysis.johnson_samwer import fit_js_log, fit_js_regularised, sigma_at_gdot
    from ..analysis.records import JohnsonSamwerFit

    fit_T0 = pd.read_parquet(args.fit_t0).iloc[0]
    points = sigma_at_gdot(pd.read_parquet(args.flowcurve), [float(g) for g in args.gdot.split(",")])
    beta = args.psi / args.inv_alpha
    fits = [
        fit_js_log(points, float(fit_T0["sigma_c"]), args.psi, args.inv_alpha, beta),
        fit_js_regularised(points, fit_T0, args.psi, args.inv_alpha),
    ]
    rows = [JohnsonSamwerFit(**fit, gdot_levels=args.gdot, scene=args.scene).to_row() for fit in fits]
    write_parquet(pd.DataFrame(rows).assign(**provenance()), args.out)


def cmd_fit_flow_collapse(args) -> None:
    import pandas as pd

    from ..analysis.collapse_measure import flow_collapse_fits
    from ..analysis.records import FlowCollapseFit

    spec, table = args.spec, pd.read_parquet(args.flowcurve)
    if spec.get("sigma_c", "fit") != "fit":
        sigma_c = float(spec["sigma_c"])
    elif args.fit_t0:
        sigma_c = pd.read_parquet(args.fit_t0).iloc[0]["sigma_c"]
    else:
        raise ConfigError("--fit-t0: sigma_c = 'fit' (the --spec's) takes sigma_c from a T = 0 fit; none given")
    extra = [(c["psi"], c["inv_alpha"]) for c in spec.get("extra_collapses", [])]
    rows = flow_collapse_fits(table, sigma_c, spec["psi"], spec["inv_alpha"], extra, spec.get("effective_beta"))
    out = pd.DataFrame([FlowCollapseFit(**row, scene=args.scene).to_row() for row in rows])
    write_parquet(out.assign(**provenance()), args.out)


def cmd_summary(args) -> None:
    import pandas as pd

    from ..analysis.summary import summary_markdown, summary_table

    fits = read_parquets(args.fits) if args.fits else pd.DataFrame({"scene": [], "fit": []})
    tables = summary_table(fits, args.theory, args.figures)
    write_parquet(pd.concat(tables.values(), keys=tables.keys(), names=["table"]).reset_index(level=0), args.out)
    write_bytes(summary_markdown(tables).encode(), args.markdown)


def register(sub) -> None:
    """The commands that turn points into flow curves, fits and the summary."""
    p = sub.add_parser("aggregate", help="collect points into a flow-curve table")
    p.add_argument("inputs", nargs="+", metavar="POINT.parquet")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.set_defaults(func=cmd_aggregate)

    p = sub.add_parser("fit-t0", help="fit gdot = A (sigma - sigma_c)^beta to the T = 0 flow curve")
    p.add_argument("flowcurve", metavar="FLOW.parquet")
    p.add_argument("--gdot-min", type=float, default=0.0)
    p.add_argument("--gdot-max", type=float, default=float("inf"))
    p.add_argument("--sigma-min", type=float, default=-float("inf"))
    p.add_argument("--sigma-max", type=float, default=float("inf"))
    p.add_argument(
        "--shape",
        default="auto",
        help="auto (flat, sigma_c and no beta, when sigma does not rise with gdot; else the power law), "
        "flat (the low-rate plateau) or power_law",
    )
    p.add_argument("--scene", default="", metavar="NAME")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.set_defaults(func=cmd_fit_t0)

    p = sub.add_parser("fit-collapse", help="fit psi, 1/alpha and sigma_c to the T > 0 flow curves (collapse measure)")
    p.add_argument("flowcurve", metavar="FLOW.parquet")
    p.add_argument(
        "--settings", default="{}", type=json_object, metavar="JSON", help="a collapse_quality figure's config entry"
    )
    p.add_argument("--theory-psi", type=positive, default=None, help="theory's psi, to report the measure there")
    p.add_argument("--theory-inv-alpha", type=positive, default=None)
    p.add_argument(
        "--sigma-c-from", default="", metavar="T0.parquet", help="a T = 0 fit whose sigma_c the fit holds fixed"
    )
    p.add_argument("--scene", default="", metavar="NAME")
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the fit (one row)")
    p.add_argument(
        "--landscape", required=True, metavar="OUT.parquet", help="the measure on the grid and the bootstrap replicas"
    )
    p.set_defaults(func=cmd_fit_collapse)

    for name, func, what in (
        ("fit-master-curve", cmd_fit_master_curve, "fit y = [C^-1 ln(C'/x^kappa + 1)]^(1/alpha) to the master curve"),
        (
            "fit-johnson-samwer",
            cmd_fit_johnson_samwer,
            "fit sigma(gdot, T) at fixed gdot by the Johnson-Samwer forms (log, regularised)",
        ),
    ):
        p = sub.add_parser(name, help=what)
        p.add_argument("flowcurve", metavar="FLOW.parquet")
        p.add_argument("fit_t0", metavar="T0.parquet", help="the scene's T = 0 fit")
        p.add_argument("--psi", type=positive, required=True)
        p.add_argument("--inv-alpha", type=positive, required=True)
        if func is cmd_fit_johnson_samwer:
            p.add_argument(
                "--gdot", required=True, type=positives, help="comma-separated strain rates at which sigma(T) is read"
            )
        p.add_argument("--scene", default="", metavar="NAME")
        p.add_argument("--out", required=True, metavar="OUT.parquet")
        p.set_defaults(func=func)

    p = sub.add_parser(
        "fit-flow-collapse", help="the collapse measure S at a flow_collapse figure's exponents, its effective beta"
    )
    p.add_argument("flowcurve", metavar="FLOW.parquet")
    p.add_argument("--spec", required=True, type=json_object, metavar="JSON", help="the figure's config entry")
    p.add_argument("--fit-t0", default="", metavar="T0.parquet", help="the T = 0 fit (for sigma_c: fit)")
    p.add_argument("--scene", default="", metavar="NAME")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.set_defaults(func=cmd_fit_flow_collapse)

    p = sub.add_parser("summary", help="every scene's fitted exponents against the theory, as Parquet and Markdown")
    p.add_argument("fits", nargs="*", metavar="FIT.parquet", help="fit tables (T0, collapse, master_curve, ...)")
    p.add_argument("--theory", required=True, type=json_object, help="JSON {scene: its config's theory entry}")
    p.add_argument(
        "--figures", default="{}", type=json_object, help="JSON {figure: {scenes, claim, cause}}: the figures to judge"
    )
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the tables")
    p.add_argument("--markdown", required=True, metavar="OUT.md", help="the tables in Markdown")
    p.set_defaults(func=cmd_summary)
