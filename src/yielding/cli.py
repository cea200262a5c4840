"""The ``yielding`` command: one simulation point, a trajectory, aggregation, fits and figures.

yielding simulate pt T=0.001 gdot=1e-3 seed=1 --out point.parquet
yielding simulate --help            # models, parameters, defaults
yielding check-config config/config.yaml

The commands that handle tables import pandas themselves: a simulation job, which writes one
record (:func:`yielding.io.write_record`), never imports it.
"""

import argparse
import gc
import hashlib
import json
import logging
import math
import re
import sys
import zipfile
from pathlib import Path

import jsonschema
import pyarrow

from . import __version__, layout, sources
from . import config as cfg
from .checkpoint import KEY as CHECKPOINT_KEY
from .checkpoint import Checkpoint, point_key
from .errors import BadState, NonFiniteState, Refused
from .io import load_state, provenance, read_parquets, save_state, write_bytes, write_parquet, write_record
from .models import MODELS

log = logging.getLogger("yielding")
LOG_LEVELS = ("DEBUG", "INFO", "WARNING", "ERROR", "CRITICAL")


class _Parser(argparse.ArgumentParser):
    """A parser whose every error is one line on stderr, ``yielding CMD: what is wrong``, and exit
    status 2 (argparse's own prints the usage first); subcommands' parsers are of this class too."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {' '.join(message.split())}\n")


def _integer(minimum: int):
    """An argparse type: an integer, at least ``minimum``."""

    def parse(text: str) -> int:
        if not re.fullmatch(r"[-+]?\d+", text.strip()) or int(text) < minimum:
            raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= {minimum}")
        return int(text)

    parse.minimum = minimum  # what tests/test_bad_input.py reads to derive the bad values
    return parse


def _positive(text: str) -> float:
    """An argparse type: a finite number > 0."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number > 0")
    return value


def _positives(text: str) -> str:
    """An argparse type: comma-separated finite numbers > 0 (the text, as given)."""
    try:
        [_positive(part) for part in text.split(",")]
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be comma-separated finite numbers > 0") from None
    return text


def _json_object(text: str) -> dict:
    """An argparse type: a JSON object."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise argparse.ArgumentTypeError(f"{text[:60]!r} is not JSON: {err}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"{text[:60]!r}: must be a JSON object {{...}}")
    return value


def _point_schema(model: str, extra: dict) -> dict:
    """Schema of the ``key=value`` arguments of one point of ``model``."""
    defs = cfg.load_schema()["$defs"]
    drive = MODELS[model].DRIVE
    scene = defs["scene"]["properties"]
    props = {
        "T": {**scene["temperatures"]["items"], "default": 0.0, "description": "temperature"},
        drive: {**defs["grid"]["oneOf"][0]["items"], "description": scene[drive]["description"]},
        "seed": {**scene["seed"], "default": 0},
        **({"threads": scene["threads"]} if MODELS[model].USES_FFT else {}),
        **defs[f"{model}_params"]["properties"],
        **extra,
    }
    return {"type": "object", "additionalProperties": False, "required": [drive], "properties": props}


def _parse_value(text: str):
    if re.fullmatch(r"[-+]?\d+", text):
        return int(text)
    try:
        return float(text)
    except ValueError:
        return text


def parse_assignments(model: str, assignments: list[str], extra: dict) -> dict:
    """Validated ``key=value`` arguments with defaults filled in; :class:`ConfigError` names the bad one."""
    if model not in MODELS:
        raise cfg.ConfigError(f"model {model!r} is unknown; models: {sorted(MODELS)}")
    values = {}
    for item in assignments:
        key, sep, text = item.partition("=")
        if not sep:
            raise cfg.ConfigError(f"argument {item!r} is not key=value")
        if key in values:
            raise cfg.ConfigError(f"key {key!r} given twice ({key}={values[key]!r}, then {item}): give it once")
        values[key] = _parse_value(text)
    cfg.check_finite(values)
    schema = _point_schema(model, extra)
    for key in schema["required"]:
        if key not in values:
            raise cfg.ConfigError(f"model {model}: the argument {key}=VALUE is required")
    for key in values:
        if key not in schema["properties"]:
            raise cfg.ConfigError(f"key {key!r} is unknown for model {model}; keys: {sorted(schema['properties'])}")
    for key, sub in schema["properties"].items():
        if key not in values and "default" in sub:
            values[key] = sub["default"]
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema).iter_errors(values))
    if error is not None:
        raise cfg.ConfigError(cfg.error_message(error))
    for key, sub in schema["properties"].items():
        if sub.get("type") == "number":
            values[key] = float(values[key])
    return values


def _split(model: str, values: dict, extra: dict):
    """(model parameters, point keys) of a validated assignment."""
    params_keys = cfg.load_schema()["$defs"][f"{model}_params"]["properties"]
    params = {k: values[k] for k in params_keys}
    for key, value, why in MODELS[model].check_params(params):
        raise cfg.ConfigError(f"key {key} = {value!r}: {why}")
    rest = {k: v for k, v in values.items() if k not in params_keys}
    return params, rest


def _parameter_help() -> str:
    defs = cfg.load_schema()["$defs"]
    lines = ["models and their parameters (key=value, default in brackets):"]
    for model, mod in MODELS.items():
        lines.append(f"\n  {model}: {defs[f'{model}_params']['description']}")
        lines.append(f"    {mod.DRIVE} (required): imposed {mod.DRIVE}; T [0]: temperature; seed [0]")
        for key, sub in defs[f"{model}_params"]["properties"].items():
            lines.append(f"    {key} [{sub.get('default')}]: {sub.get('description', '')}")
    lines.append("\n  accuracy (every model):")
    for key, sub in defs["accuracy"]["properties"].items():
        lines.append(f"    {key} [{sub.get('default')}]: {sub.get('description', '')}")
    return "\n".join(lines)


def parse_point(model: str, assignments: list[str]):
    """(values, params, rest, accuracy) of a point's ``key=value`` arguments, accuracy keys included."""
    acc_props = cfg.load_schema()["$defs"]["accuracy"]["properties"]
    values = parse_assignments(model, assignments, acc_props)
    params, rest = _split(model, values, acc_props)
    return values, params, rest, cfg.accuracy(**{k: rest.pop(k) for k in acc_props})


def cmd_simulate(args) -> None:
    from .simulate import simulate_point

    values, params, rest, accuracy = parse_point(args.model, args.assignments)
    drive = MODELS[args.model].DRIVE
    state = _read_state(args.state_in, "--state-in") if args.state_in else None
    threads = rest.pop("threads", 1)
    if threads == 1:
        values.pop("threads", None)  # a one-thread point's checkpoint key stays as it was before threads
    else:
        from .eshelby import set_threads

        set_threads(threads)
    wisdom = ""
    if args.fftw_wisdom:
        from .eshelby import import_wisdom

        data = Path(args.fftw_wisdom).read_bytes()
        try:
            import_wisdom(data, args.fftw_wisdom)
        except ValueError as err:
            raise cfg.ConfigError(f"--fftw-wisdom {err}") from None
        wisdom = hashlib.sha256(data).hexdigest()
    checkpoint = None
    if args.checkpoint:
        # what the point computes, from which start, code and FFT plans: a checkpoint of anything else is not resumed
        start = hashlib.sha256(Path(args.state_in).read_bytes()).hexdigest() if args.state_in else ""
        key = point_key(model=args.model, values=values, start=start, code=sources.digest(), wisdom=wisdom)
        checkpoint = Checkpoint(args.checkpoint, key, args.checkpoint_every)
        if Path(args.checkpoint).is_file() and CHECKPOINT_KEY not in _read_state(args.checkpoint, "--checkpoint"):
            raise cfg.ConfigError(f"--checkpoint {args.checkpoint}: not a checkpoint (no point key); not overwritten")
    try:
        row, final = simulate_point(
            args.model, params, rest["T"], rest[drive], rest["seed"], accuracy, state, checkpoint
        )
    except BadState as err:
        raise cfg.ConfigError(f"--state-in {args.state_in}: {err}") from None
    row["scene"] = args.scene
    row["initial_state"] = args.state_in or ""
    row["fftw_wisdom"] = wisdom[:16]  # digest of the FFT plans' wisdom, if the point's plans came from one
    row["threads"] = threads  # FFTW threads of the point's plans
    if args.state_out:
        save_state(final, args.state_out)
    write_record(row, args.out)
    if checkpoint is not None:
        checkpoint.remove()


def cmd_calibrate_errors(args) -> None:
    import pandas as pd

    from .calibration import calibrate

    _, params, rest, accuracy = parse_point(args.model, args.assignments)
    drive = MODELS[args.model].DRIVE
    seeds = range(args.first_seed, args.first_seed + args.replicas)
    summary, runs = calibrate(args.model, params, rest["T"], rest[drive], seeds, accuracy, args.jobs)
    summary |= {"point": " ".join([args.model, *args.assignments]), **provenance()}
    print(pd.DataFrame([summary]).drop(columns=list(provenance())).to_markdown(index=False, floatfmt=".4g"))
    write_parquet(pd.DataFrame([summary]), args.out)
    if args.replicas_out:
        write_parquet(runs, args.replicas_out)


TRAJECTORY_KEYS = {
    "strain": {"type": "number", "exclusiveMinimum": 0, "default": 3.0, "description": "driver advance b gdot t"},
    "samples": {"type": "integer", "minimum": 10, "default": 2000, "description": "snapshots recorded"},
}


def cmd_trajectory(args) -> None:
    import pandas as pd

    from .models import pt
    from .noise import stream

    if args.model != "pt":
        raise cfg.ConfigError(f"model {args.model!r}: trajectories are recorded for pt only")
    values = parse_assignments(args.model, args.assignments, TRAJECTORY_KEYS)
    params, rest = _split(args.model, values, TRAJECTORY_KEYS)
    rng = stream(rest["seed"], rest["T"], rest["gdot"])
    data = pt.trajectory(params, rest["gdot"], rest["strain"], rest["samples"], rng, T=rest["T"])
    df = pd.DataFrame(data).assign(gdot=rest["gdot"], T=rest["T"], seed=rest["seed"], scene=args.scene, **params)
    write_parquet(df.assign(**provenance()), args.out)


def cmd_aggregate(args) -> None:
    from .analysis.flowcurve import flow_curve

    write_parquet(flow_curve(read_parquets(args.inputs)), args.out)


def cmd_fit_t0(args) -> None:
    import pandas as pd

    from .analysis.fits import fit_t0
    from .analysis.records import T0Fit

    table = pd.read_parquet(args.flowcurve)
    fit = fit_t0(table, args.gdot_min, args.gdot_max, args.sigma_min, args.sigma_max, shape=args.shape)
    write_parquet(pd.DataFrame([{**T0Fit(**fit, scene=args.scene).to_row(), **provenance()}]), args.out)


COLLAPSE_SELECTION = ("T_max", "sigma_min", "sigma_max", "gdot_min", "gdot_max", "min_snr")
COLLAPSE_SEARCH = {"psi_range": "psi_range", "inv_alpha_range": "inv_alpha_range", "grid": "grid",
                   "bootstrap": "n_boot", "bootstrap_grid": "boot_grid", "seed": "seed",
                   "window_bootstrap": "window_boot"}  # fmt: skip


def cmd_fit_collapse(args) -> None:
    import pandas as pd

    from .analysis.collapse_fit import fit_collapse, held_at, select
    from .analysis.records import CollapseFit

    settings = args.settings
    selection = {k: settings[k] for k in COLLAPSE_SELECTION if k in settings}
    search = {arg: settings[k] for k, arg in COLLAPSE_SEARCH.items() if k in settings}
    theory = (args.theory_psi, args.theory_inv_alpha) if args.theory_psi else None
    if args.sigma_c_from:
        search |= held_at(read_parquets([args.sigma_c_from]).iloc[0])
    result, landscape = fit_collapse(select(pd.read_parquet(args.flowcurve), **selection), theory=theory, **search)
    row = CollapseFit(**result, selection=json.dumps(selection), scene=args.scene).to_row()
    write_parquet(pd.DataFrame([{**row, **provenance()}]), args.out)
    write_parquet(landscape.assign(scene=args.scene), args.landscape)


def cmd_fit_master_curve(args) -> None:
    import pandas as pd

    from .analysis.master_curve import fit_master_curve, master_points
    from .analysis.records import MasterCurveFit

    fit_T0 = pd.read_parquet(args.fit_t0).iloc[0]
    points = master_points(pd.read_parquet(args.flowcurve), fit_T0, args.psi, args.inv_alpha)
    fit = fit_master_curve(points["x"], points["y"], points["y_err"], args.inv_alpha)
    row = MasterCurveFit("master_curve", **fit, psi=args.psi, sigma_c=float(fit_T0["sigma_c"]), scene=args.scene)
    write_parquet(pd.DataFrame([{**row.to_row(), **provenance()}]), args.out)


def cmd_fit_johnson_samwer(args) -> None:
    import pandas as pd

    from .analysis.johnson_samwer import fit_js_log, fit_js_regularised, sigma_at_gdot
    from .analysis.records import JohnsonSamwerFit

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

    from .analysis.collapse_measure import flow_collapse_fits
    from .analysis.records import FlowCollapseFit

    spec, table = args.spec, pd.read_parquet(args.flowcurve)
    if spec.get("sigma_c", "fit") != "fit":
        sigma_c = float(spec["sigma_c"])
    elif args.fit_t0:
        sigma_c = pd.read_parquet(args.fit_t0).iloc[0]["sigma_c"]
    else:
        raise cfg.ConfigError("--fit-t0: sigma_c = 'fit' (the --spec's) takes sigma_c from a T = 0 fit; none given")
    extra = [(c["psi"], c["inv_alpha"]) for c in spec.get("extra_collapses", [])]
    rows = flow_collapse_fits(table, sigma_c, spec["psi"], spec["inv_alpha"], extra, spec.get("effective_beta"))
    out = pd.DataFrame([FlowCollapseFit(**row, scene=args.scene).to_row() for row in rows])
    write_parquet(out.assign(**provenance()), args.out)


def cmd_summary(args) -> None:
    import pandas as pd

    from .analysis.summary import summary_markdown, summary_table

    fits = read_parquets(args.fits) if args.fits else pd.DataFrame({"scene": [], "fit": []})
    tables = summary_table(fits, args.theory, args.figures)
    write_parquet(pd.concat(tables.values(), keys=tables.keys(), names=["table"]).reset_index(level=0), args.out)
    write_bytes(summary_markdown(tables).encode(), args.markdown)


def cmd_figure(args) -> None:
    from .figure_kinds import KINDS

    spec = args.spec
    if spec.get("kind") not in KINDS:
        raise cfg.ConfigError(f"--spec: kind = {spec.get('kind')!r}; one of {sorted(KINDS)}")
    KINDS[spec["kind"]].draw(args.name, spec, args.inputs, args.out)


def cmd_exponents(args) -> None:
    import pandas as pd

    from .figures.exponents import forest

    summary = pd.read_parquet(args.summary)
    forest(summary[summary["table"] == "exponents"].dropna(axis=1, how="all"), args.out)


def cmd_fftw_wisdom(args) -> None:
    from .eshelby import export_wisdom

    if args.threads < 1:
        raise cfg.ConfigError(f"--threads {args.threads}: must be an integer >= 1")
    write_bytes(export_wisdom(args.L, args.threads), args.out)


def cmd_show(args) -> None:
    table = read_parquets(args.files)
    if args.columns:
        columns = args.columns.split(",")
        if missing := [c for c in columns if c not in table]:
            raise cfg.ConfigError(f"--columns: no column {', '.join(map(repr, missing))}; columns: {list(table)}")
        table = table[columns]
    print(table.to_markdown(index=False, floatfmt=args.floatfmt))


REFERENCE_DEPENDS = ("pt", "hamiltonian", "epm", "analysis.summary")  # what a run's summary depends on


def cmd_report(args) -> None:
    import pandas as pd

    from .report import IMAGES, gallery_images, read_summary, readme_with_verdicts, results_page

    results = Path(args.results)
    if args.reference and not Path(args.reference).is_dir():
        raise cfg.ConfigError(f"--reference {args.reference}: no such folder")
    if not Path(layout.summary(results, "parquet")).exists():
        raise cfg.ConfigError(f"{layout.summary(results, 'parquet')} does not exist: run the workflow first")
    if args.reference:
        from .provenance import write_table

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
    from .measurements import write_page

    for option, folder in (("--reference", args.reference), ("--results", args.results)):
        if folder is not None and not Path(folder).is_dir():
            raise cfg.ConfigError(f"{option} {folder}: no such folder")
    write_page(args.out, args.reference, args.results)


def cmd_config_reference(args) -> None:
    from .report import config_reference

    write_bytes((config_reference() + "\n").encode(), args.out)


def cmd_estimate(args) -> None:
    import platform

    from .cost import calibration_path, job_overhead, load_records, makespan, predict, speeds

    config = _read_config(args.config)
    if not Path(args.results).is_dir():
        raise cfg.ConfigError(f"--results {args.results}: no such folder (a run's results, with its points/)")
    records = load_records(args.results)
    if args.study:
        from .study import estimate_inputs
    else:
        from .samples import estimate_inputs
    config, records = estimate_inputs(config, records)
    here, hosts = platform.node(), sorted(set(records["host"].dropna()))
    if args.speed is not None:
        speed, how = args.speed, f"speed {args.speed:g} as given"
    elif not hosts or hosts == [here]:
        speed, how = 1.0, f"recorded on this machine ({here})" if hosts else "no records"
    else:
        calibrations = {h: calibration_path(h) for h in (here, hosts[0])}
        found = {h: json.loads(f.read_text())["seconds"] for h, f in calibrations.items() if f.exists()}
        speed = speeds(config, found.get(here), found.get(hosts[0]))
        missing = [str(f) for h, f in calibrations.items() if h not in found]
        how = (f"speeds from {', '.join(str(f) for f in calibrations.values())}" if not missing
               else f"speed 1: no calibration {', '.join(missing)} (`yielding calibrate-kernels` there)")  # fmt: skip
        if len(hosts) > 1:
            how += f"; the records come from {len(hosts)} hosts, all taken at {hosts[0]}'s speed"
    overhead = job_overhead(args.results)
    pred = predict(config, records, speed=speed)
    factor = pred["scene"].map(speed) if isinstance(speed, dict) else speed
    pred["job_s"] = pred["seconds"] + overhead * factor
    pred["core_s"] = pred["job_s"] * pred["threads"]  # a job of a scene's `threads` holds that many cores
    table = pred.groupby("scene", sort=False).agg(
        points=("job_s", "size"), from_records=("basis", lambda b: int((b != "bound").sum())),
        core_hours=("core_s", lambda s: s.sum() / 3600), longest_s=("job_s", "max"))  # fmt: skip
    bound = int((pred["basis"] == "bound").sum())
    if bound:  # said first: these are not measurements
        which = "no records: upper bounds" if bound == len(pred) else f"{bound} of {len(pred)} points upper bounds"
        print(
            f"{which}: {bound} of them without a record of their scene in {Path(args.results) / 'points'}, each "
            "counts its model's upper bound (t_max reached), far above a real run; --results RUN reads a run's "
            "records\n"
        )
    print(table.to_markdown(floatfmt=".3g"))
    wall = makespan(pred["job_s"], args.cores, pred["threads"]) / 60
    at_most = "at most " if bound else ""
    print(
        f"\n{len(pred)} points: {at_most}{pred['core_s'].sum() / 3600:.3g} core-hours, {overhead:.2g} s of start-up a "
        f"job included (measured in {args.results}); {how}"
    )
    print(f"wall time on {args.cores} cores {at_most or 'about '}{wall:.3g} min")


def cmd_calibrate_kernels(args) -> None:
    import platform

    from .cost import calibrate_kernels, calibration_path

    out = Path(args.out) if args.out else calibration_path(platform.node())
    seconds = calibrate_kernels()
    write_bytes(json.dumps({"host": platform.node(), "seconds": seconds, **provenance()}, indent=1).encode(), out)
    print(f"{out}: " + ", ".join(f"{k} {v:.3g} s" for k, v in seconds.items()))


def _read_config(path) -> dict:
    """The validated config in the YAML file ``path`` (:class:`ConfigError` naming the file)."""
    import yaml

    try:
        with open(path) as f:
            config = yaml.safe_load(f)
    except OSError as err:
        raise cfg.ConfigError(f"{path} cannot be read: {err.strerror}") from None
    except yaml.YAMLError as err:
        raise cfg.ConfigError(f"{path} is not valid YAML: {' '.join(str(err).split())}") from None
    except UnicodeDecodeError:
        raise cfg.ConfigError(f"{path} is not a text file: a config is YAML") from None
    if config is None:
        raise cfg.ConfigError(f"{path} is empty: a config is a YAML mapping (scenes:, figures:)")
    if not isinstance(config, dict):
        raise cfg.ConfigError(f"{path}: the top level is {type(config).__name__}, not a mapping (scenes:, figures:)")
    return cfg.validate(config)


def _read_state(path, option: str) -> dict:
    """The arrays of the ``.npz`` file ``path`` (:class:`ConfigError` naming ``option`` and the file)."""
    if Path(path).is_file() and not zipfile.is_zipfile(path):
        raise cfg.ConfigError(f"{option} {path}: not a state file (an .npz, as --state-out writes)")
    try:
        return load_state(path)
    except (ValueError, EOFError, zipfile.BadZipFile) as err:
        raise cfg.ConfigError(f"{option} {path}: not a state file (an .npz, as --state-out writes): {err}") from None


def cmd_check_config(args) -> None:
    config = _read_config(args.config)
    from .samples import sample_scenes, with_samples
    from .study import point_scene, variants, with_variants

    n = sum(len(cfg.scene_points(config, s)) for s in config["scenes"])
    print(f"{args.config}: valid; {len(config['scenes'])} scenes, {n} points, {len(config['figures'])} figures")
    if samples := sample_scenes(config):
        every = with_samples(config)
        extra = sum(len(cfg.scene_points(every, name)) for name in samples)
        print(f"disorder samples: {len(samples)} T = 0 chains more, {extra} points")
    if study := variants(config):
        every = with_variants(config)
        extra = sum(len(cfg.scene_points(every, name)) for name in study if point_scene(study, name) == name)
        print(f"study (snakemake accuracy): {len(study)} variants of {len(config['study'])} scenes, {extra} new points")


def cmd_study(args) -> None:
    import pandas as pd

    from . import study
    from .figures.accuracy import accuracy
    from .provenance import write_table

    spec = args.spec
    for key in ("variants", "theory"):
        if key not in spec:
            raise cfg.ConfigError(f"--spec: the key {key!r} is missing (keys: variants, theory, exact_sigma_c)")
    paper = _read_config(args.paper) if args.paper else None
    rows, paper_s = [], {}
    for v in spec["variants"]:
        flow = pd.read_parquet(v["flow"])
        t0, collapse = pd.read_parquet(v["t0"]).iloc[0], pd.read_parquet(v["collapse"]).iloc[0]
        rows.append(study.variant_row(v, flow, t0, collapse, spec["theory"][v["base"]]))
        if v["knob"] == "default":
            paper_s[v["base"]] = study.paper_seconds(paper, v["base"], flow)
    table = study.table(pd.DataFrame(rows), spec.get("exact_sigma_c"))
    table["paper_seconds"] = table["base"].map(paper_s)
    out = Path(args.out)
    write_table(table, out, depends=("pt", "hamiltonian", "epm", "study"))
    text = ["# The accuracy study", "", study.cheapest(table).to_markdown(index=False, floatfmt=".3g"), "",
            table.to_markdown(index=False, floatfmt=".4g"), ""]  # fmt: skip
    write_bytes("\n".join(text).encode(), out.with_suffix(".md"))
    for base in dict.fromkeys(table["base"]):
        accuracy(base, {"scenes": [base]}, [str(out)], str(out.with_name(f"{base}.pdf")))


def cmd_sizes(args) -> None:
    import pandas as pd

    from .analysis.finite_size import extrapolations
    from .analysis.summary import exponents
    from .figures.sizes import sizes_figure

    rows = []
    for m in args.spec["members"]:
        fits = pd.concat([pd.read_parquet(m[k]).assign(scene=m["scene"]) for k in ("t0", "collapse") if k in m])
        row = exponents(fits, {m["scene"]: m["theory"]})
        rows.append(row.assign(family=m["family"], L=int(m["L"])))
    sizes = pd.concat(rows, ignore_index=True)
    table = extrapolations(sizes, float(args.spec.get("omega", 1.0)))
    out = Path(args.out)
    write_parquet(table, out.with_name("extrapolation.parquet"))
    shown = ["family", "L", "sigma_c_T0", "sigma_c_T0_err", "beta_T0", "beta_T0_err", "psi", "psi_err"]
    shown += ["inv_alpha", "inv_alpha_err", "T0_ok", "collapse_ok", "free_fit_ok"]
    text = ["# The finite-size study", "", "At each L, with the verdict's criteria:", ""]
    text += [sizes[[c for c in shown if c in sizes]].to_markdown(index=False, floatfmt=".4g"), ""]
    text += ["Extrapolated, x(L) = x_inf + c L^-omega (z_drop: the fit without the smallest L against it;"]
    text += ["z_theory: x_inf against the theory, or the paper for sigma_c):", ""]
    text += [table.to_markdown(index=False, floatfmt=".4g"), ""]
    write_bytes("\n".join(text).encode(), out.with_name("sizes.md"))
    sizes_figure(sizes, table, out.with_suffix(".pdf"))


def _user_doc() -> str:
    """The module's docstring up to its notes for developers (the paragraph that starts "The commands")."""
    return __doc__.split("\n\nThe commands that handle tables", 1)[0] + "\n"


def _float_format(text: str) -> str:
    """An argparse type: a format of a number (``.4g``, ``.3f``)."""
    try:
        format(1.5, text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: not a number format (.4g, .3f, e)") from None
    return text


class _WithModelParameters(argparse.RawDescriptionHelpFormatter):
    """A subcommand's help with every model's parameters after it, built only when help is
    asked for (it imports every model; a job imports only its own)."""

    def format_help(self) -> str:
        return super().format_help() + "\n" + _parameter_help() + "\n"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="yielding", description=_user_doc(), formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument(
        "--log-level", default="INFO", type=str.upper, choices=LOG_LEVELS, help="logging level (stderr)"
    )
    parser.add_argument(
        "--version", action="version", version=f"yielding {__version__} (sources {sources.digest()[:16]})"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    _point_commands(sub)
    _fit_commands(sub)
    _output_commands(sub)
    return parser


def _point_commands(sub) -> None:
    """The commands that run a model: simulate, calibrate-errors, fftw-wisdom, trajectory."""
    p = sub.add_parser("simulate", help="run one point to its steady state", formatter_class=_WithModelParameters)
    p.add_argument("model", metavar="MODEL", help=f"one of {sorted(MODELS)}")
    p.add_argument("assignments", nargs="*", metavar="key=value")
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the result (written atomically)")
    p.add_argument("--scene", default="", metavar="NAME", help="scene name recorded with the result")
    p.add_argument(
        "--state-in", default="", metavar="STATE.npz", help="start from this state instead of the model's own start"
    )
    p.add_argument("--state-out", default="", metavar="OUT.npz", help="write the final physical state here")
    p.add_argument(
        "--checkpoint",
        default="",
        metavar="CHECKPOINT.npz",
        help="resume from this checkpoint if it holds this point; write it while running",
    )
    p.add_argument(
        "--checkpoint-every",
        type=_positive,
        default=300.0,
        metavar="SECONDS",
        help="wall seconds between checkpoints (default 300, as the config)",
    )
    p.add_argument(
        "--fftw-wisdom",
        default="",
        metavar="WISDOM",
        help="plan the FFTs from this wisdom only (`yielding fftw-wisdom`): the same plans and results in every run",
    )
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser(
        "calibrate-errors",
        help="run R independent replicas of one point: their scatter against their stated errors",
        description="Run --replicas independent replicas of one point (seeds --first-seed, ...) and report the "
        "scatter ratio std(means) / median(stated errors), 1 for honest error bars, with its 95 % interval, and "
        "the replicas' chi2/dof. Point arguments as for simulate.",
        formatter_class=_WithModelParameters,
    )
    p.add_argument("model", metavar="MODEL")
    p.add_argument("assignments", nargs="*", metavar="key=value")
    p.add_argument("--replicas", type=_integer(3), default=16, help="replicas (at least 3)")
    p.add_argument("--first-seed", type=_integer(0), default=1)
    p.add_argument("--jobs", type=_integer(1), default=1, help="processes at once")
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the summary (one row)")
    p.add_argument("--replicas-out", default="", metavar="OUT.parquet", help="the replicas' results (optional)")
    p.set_defaults(func=cmd_calibrate_errors)

    p = sub.add_parser("fftw-wisdom", help="measure the FFT plans of lattices of size L and write their FFTW wisdom")
    p.add_argument("L", type=_integer(2), nargs="+", help="lattice sizes")
    p.add_argument(
        "--threads", type=_integer(1), default=1, help="FFTW threads of the plans (wisdom plans this count only)"
    )
    p.add_argument("--out", required=True, metavar="OUT.wisdom", help="wisdom file (written atomically)")
    p.set_defaults(func=cmd_fftw_wisdom)

    p = sub.add_parser("trajectory", help="record x(t), w(t) of the pt model", formatter_class=_WithModelParameters)
    p.add_argument("model", metavar="MODEL")
    p.add_argument("assignments", nargs="*", metavar="key=value")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.add_argument("--scene", default="", metavar="NAME")
    p.set_defaults(func=cmd_trajectory)


def _fit_commands(sub) -> None:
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
        "--settings", default="{}", type=_json_object, metavar="JSON", help="a collapse_quality figure's config entry"
    )
    p.add_argument("--theory-psi", type=_positive, default=None, help="theory's psi, to report the measure there")
    p.add_argument("--theory-inv-alpha", type=_positive, default=None)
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
        p.add_argument("--psi", type=_positive, required=True)
        p.add_argument("--inv-alpha", type=_positive, required=True)
        if func is cmd_fit_johnson_samwer:
            p.add_argument(
                "--gdot", required=True, type=_positives, help="comma-separated strain rates at which sigma(T) is read"
            )
        p.add_argument("--scene", default="", metavar="NAME")
        p.add_argument("--out", required=True, metavar="OUT.parquet")
        p.set_defaults(func=func)

    p = sub.add_parser(
        "fit-flow-collapse", help="the collapse measure S at a flow_collapse figure's exponents, its effective beta"
    )
    p.add_argument("flowcurve", metavar="FLOW.parquet")
    p.add_argument("--spec", required=True, type=_json_object, metavar="JSON", help="the figure's config entry")
    p.add_argument("--fit-t0", default="", metavar="T0.parquet", help="the T = 0 fit (for sigma_c: fit)")
    p.add_argument("--scene", default="", metavar="NAME")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.set_defaults(func=cmd_fit_flow_collapse)

    p = sub.add_parser("summary", help="every scene's fitted exponents against the theory, as Parquet and Markdown")
    p.add_argument("fits", nargs="*", metavar="FIT.parquet", help="fit tables (T0, collapse, master_curve, ...)")
    p.add_argument("--theory", required=True, type=_json_object, help="JSON {scene: its config's theory entry}")
    p.add_argument(
        "--figures", default="{}", type=_json_object, help="JSON {figure: {scenes, claim, cause}}: the figures to judge"
    )
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the tables")
    p.add_argument("--markdown", required=True, metavar="OUT.md", help="the tables in Markdown")
    p.set_defaults(func=cmd_summary)


def _output_commands(sub) -> None:
    """The commands that draw, show, document, check and estimate."""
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
    p.add_argument("--cores", type=_integer(1), default=2, help="cores the wall time is given for")
    p.add_argument("--study", action="store_true",
                   help="the config's accuracy study instead (its variants' new points, from their scenes' "
                   "records)")  # fmt: skip
    p.add_argument("--speed", type=_positive, default=None,
                   help="seconds here per second where the records ran (default: from both machines' "
                   "calibrate-kernels, or 1 on the same machine)")  # fmt: skip
    p.set_defaults(func=cmd_estimate)
    p = sub.add_parser("calibrate-kernels", help="time a fixed workload of each kernel on this machine (about 30 s)")
    p.add_argument(
        "--out", default="", metavar="OUT.json", help="default: the cache, ~/.cache/yielding/kernels/HOST.json"
    )
    p.set_defaults(func=cmd_calibrate_kernels)

    p = sub.add_parser("figure", help="draw one figure (PDF, PNG and the Parquet of its numbers)")
    p.add_argument("name", metavar="NAME", help="figNN_LABEL")
    p.add_argument("inputs", nargs="+", metavar="INPUT.parquet")
    p.add_argument("--spec", required=True, type=_json_object, metavar="JSON", help="the figure's config entry")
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
    p.add_argument("--floatfmt", default=".4g", type=_float_format, help="format of the numbers (default .4g)")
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

    p = sub.add_parser(
        "study",
        help="the accuracy study's table (Parquet, Markdown) and a figure per scene, from its variants' fits",
    )
    p.add_argument("--spec", required=True, type=_json_object,
                   help="JSON {variants: [{base, knob, value, flow, t0, collapse}], theory: {scene: {psi, inv_alpha}}, "
                   "exact_sigma_c: {scene: value}}")  # fmt: skip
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
        type=_json_object,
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


def main(argv=None) -> int:
    """Run the command line ``argv``: 0, or 2 for bad input (one line on stderr naming it), 3 for a
    run that went wrong; ``--help`` and ``--version`` exit (SystemExit 0)."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exit:  # argparse's one line (_Parser.error) is printed
        if exit.code:
            return exit.code
        raise
    logging.basicConfig(level=args.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")

    def say(message) -> None:  # one line, whatever the message's own layout
        print(f"yielding {args.command}: {' '.join(str(message).split())}", file=sys.stderr)

    try:
        args.func(args)
    except (cfg.ConfigError, Refused) as err:
        say(err)
        return 2
    except (FileNotFoundError, IsADirectoryError, NotADirectoryError) as err:  # an input file the command was given
        say(f"no such file: {err.filename or err}")
        return 2
    except pyarrow.ArrowInvalid as err:  # an input that is not a Parquet file
        say(f"not a readable Parquet file: {str(err).splitlines()[0]}")
        return 2
    except OSError as err:  # a path that cannot be read or written
        if err.filename is None:
            raise
        say(f"{err.filename}: {err.strerror}")
        return 2
    except NonFiniteState as err:  # the run went wrong: say where, write nothing
        say(err)
        return 3
    return 0


def entry() -> None:
    """The command line as a process of its own: :func:`main`, then an exit whose last garbage
    collection skips the objects Numba built, which it would otherwise trace at every job's end."""
    status = main()
    gc.freeze()
    sys.exit(status)


if __name__ == "__main__":
    entry()
