"""The commands that check and plan: check-config, estimate, calibrate-kernels, and the tables
of the accuracy and finite-size studies. Each imports :mod:`yielding.composed` (and with it
pandas) itself: the parser that every simulation job builds imports this module."""

import json
from pathlib import Path

from ..errors import ConfigError
from ..io import provenance, write_bytes
from .args import integer, json_object, positive


def cmd_estimate(args) -> None:
    from .. import composed
    from ..estimate import report

    config = composed.read(args.config).config
    if not Path(args.results).is_dir():
        raise ConfigError(f"--results {args.results}: no such folder (a run's results, with its points/)")
    print(report(config, args.results, args.cores, args.speed, of_study=args.study))


def cmd_calibrate_kernels(args) -> None:
    import platform

    from ..cost import calibrate_kernels, calibration_path

    out = Path(args.out) if args.out else calibration_path(platform.node())
    seconds = calibrate_kernels()
    write_bytes(json.dumps({"host": platform.node(), "seconds": seconds, **provenance()}, indent=1).encode(), out)
    print(f"{out}: " + ", ".join(f"{k} {v:.3g} s" for k, v in seconds.items()))


def cmd_check_config(args) -> None:
    from .. import composed
    from ..scenes import point_scene, sample_scenes, scene_points

    found = composed.read(args.config)
    config, study, every = found.config, found.study, found.every
    n = sum(len(scene_points(config, s)) for s in config["scenes"])
    print(f"{args.config}: valid; {len(config['scenes'])} scenes, {n} points, {len(config['figures'])} figures")
    if samples := sample_scenes(config):
        extra = sum(len(scene_points(every, name)) for name in samples)
        print(f"disorder samples: {len(samples)} T = 0 chains more, {extra} points")
    if study:
        extra = sum(len(scene_points(every, name)) for name in study if point_scene(study, name) == name)
        print(f"study (snakemake accuracy): {len(study)} variants of {len(config['study'])} scenes, {extra} new points")


def cmd_study(args) -> None:
    from .. import composed, study
    from ..figures.accuracy import accuracy
    from ..provenance import write_table

    table = study.from_fits(args.spec, composed.read(args.paper).config if args.paper else None)
    out = Path(args.out)
    write_table(table, out, depends=("pt", "hamiltonian", "epm", "study"))
    write_bytes(study.markdown(table).encode(), out.with_suffix(".md"))
    for base in dict.fromkeys(table["base"]):
        accuracy(base, {"scenes": [base]}, [str(out)], str(out.with_name(f"{base}.pdf")))


def cmd_sizes(args) -> None:
    from ..analysis.finite_size import DEPENDS, extrapolations, markdown, size_table
    from ..figures.sizes import sizes_figure
    from ..provenance import provenance as made
    from ..provenance import write_table

    sizes = size_table(args.spec["members"])
    sizes.attrs["provenance"] = made(DEPENDS)  # the figure writes sizes as its Parquet, with it
    table = extrapolations(sizes, float(args.spec.get("omega", 1.0)))
    out = Path(args.out)
    write_table(table, out.with_name("extrapolation.parquet"), depends=DEPENDS)
    write_bytes(markdown(sizes, table).encode(), out.with_name("sizes.md"))
    sizes_figure(sizes, table, out.with_suffix(".pdf"))


def register(sub) -> None:
    """Their parsers."""
    p = sub.add_parser(
        "estimate",
        help="predict a config's cost: core-hours per scene and in all, wall time on N cores",
        description="Predict each point's wall time from the points of a run already made (--results), "
        "scaled to the config's accuracy and lattice size (yielding.cost), plus each job's start-up "
        "measured in that run; a scene without records gets its model's bound, a disorder sample its "
        "scene's records.",
    )
    p.add_argument("config", metavar="CONFIG.yaml")
    p.add_argument("--results", default="results", metavar="DIR", help="a run's results folder (its points, ...)")
    p.add_argument("--cores", type=integer(1), default=2, help="cores the wall time is given for")
    p.add_argument(
        "--study",
        action="store_true",
        help="the config's accuracy study instead (its variants' new points, from their scenes' records)",
    )
    p.add_argument(
        "--speed",
        type=positive,
        default=None,
        help="seconds here per second where the records ran (default: from both machines' "
        "calibrate-kernels, or 1 on the same machine)",
    )
    p.set_defaults(func=cmd_estimate)
    p = sub.add_parser("calibrate-kernels", help="time a fixed workload of each kernel on this machine (about 30 s)")
    p.add_argument(
        "--out", default="", metavar="OUT.json", help="default: the cache, ~/.cache/yielding/kernels/HOST.json"
    )
    p.set_defaults(func=cmd_calibrate_kernels)

    p = sub.add_parser(
        "study",
        help="the accuracy study's table (Parquet, Markdown) and a figure per scene, from its variants' fits",
    )
    p.add_argument(
        "--spec",
        required=True,
        type=json_object,
        help="JSON {variants: [{base, knob, value, flow, t0, collapse}], theory: {scene: {psi, inv_alpha}}, "
        "exact_sigma_c: {scene: value}}",
    )
    p.add_argument(
        "--paper",
        default="",
        metavar="CONFIG.yaml",
        help="the paper-scale config whose cost each figure marks (estimated)",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="OUT.parquet",
        help="the table; its .md and SCENE.pdf/.png/.parquet go beside it",
    )
    p.set_defaults(func=cmd_study)

    p = sub.add_parser("sizes", help="the finite-size study: the numbers at each L, their extrapolation, a figure")
    p.add_argument(
        "--spec",
        required=True,
        type=json_object,
        help="JSON {omega, members: [{family, scene, L, theory, t0, collapse}]} (collapse optional)",
    )
    p.add_argument(
        "--out",
        required=True,
        metavar="OUT.parquet",
        help="the table at each L; extrapolation.parquet, sizes.md and the figure (.pdf, .png) go beside it",
    )
    p.set_defaults(func=cmd_sizes)

    p = sub.add_parser("check-config", help="validate a config file and count its points")
    p.add_argument("config", metavar="CONFIG.yaml")
    p.set_defaults(func=cmd_check_config)
