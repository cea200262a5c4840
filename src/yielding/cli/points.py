"""The commands that run a model: simulate, calibrate-errors, fftw-wisdom, trajectory.

The commands that handle tables import pandas themselves: a simulation job, which writes one
record (:func:`yielding.io.write_record`), never imports it.
"""

import hashlib
import zipfile
from pathlib import Path

from .. import sources
from ..assignments import parse_assignments, parse_point, split
from ..checkpoint import KEY as CHECKPOINT_KEY
from ..checkpoint import Checkpoint, point_key
from ..errors import BadState, ConfigError
from ..io import load_state, provenance, save_state, write_bytes, write_parquet, write_record
from ..models import MODELS
from .args import WithModelParameters, integer, positive


def cmd_simulate(args) -> None:
    from ..simulate import simulate_point

    values, params, rest, accuracy = parse_point(args.model, args.assignments)
    drive = MODELS[args.model].DRIVE
    state = read_state(args.state_in, "--state-in") if args.state_in else None
    threads = rest.pop("threads", 1)
    if threads == 1:
        values.pop("threads", None)  # a one-thread point's checkpoint key stays as it was before threads
    else:
        from ..eshelby import set_threads

        set_threads(threads)
    wisdom = ""
    if args.fftw_wisdom:
        from ..eshelby import import_wisdom

        data = Path(args.fftw_wisdom).read_bytes()
        try:
            import_wisdom(data, args.fftw_wisdom)
        except ValueError as err:
            raise ConfigError(f"--fftw-wisdom {err}") from None
        wisdom = hashlib.sha256(data).hexdigest()
    checkpoint = None
    if args.checkpoint:
        # what the point computes, from which start, code and FFT plans: a checkpoint of anything else is not resumed
        start = hashlib.sha256(Path(args.state_in).read_bytes()).hexdigest() if args.state_in else ""
        key = point_key(model=args.model, values=values, start=start, code=sources.digest(), wisdom=wisdom)
        checkpoint = Checkpoint(args.checkpoint, key, args.checkpoint_every)
        if Path(args.checkpoint).is_file() and CHECKPOINT_KEY not in read_state(args.checkpoint, "--checkpoint"):
            raise ConfigError(f"--checkpoint {args.checkpoint}: not a checkpoint (no point key); not overwritten")
    try:
        row, final = simulate_point(
            args.model, params, rest["T"], rest[drive], rest["seed"], accuracy, state, checkpoint
        )
    except BadState as err:
        raise ConfigError(f"--state-in {args.state_in}: {err}") from None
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

    from ..calibration import calibrate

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

    from ..models import pt
    from ..noise import stream

    if args.model != "pt":
        raise ConfigError(f"model {args.model!r}: trajectories are recorded for pt only")
    values = parse_assignments(args.model, args.assignments, TRAJECTORY_KEYS)
    params, rest = split(args.model, values, TRAJECTORY_KEYS)
    rng = stream(rest["seed"], rest["T"], rest["gdot"])
    data = pt.trajectory(params, rest["gdot"], rest["strain"], rest["samples"], rng, T=rest["T"])
    df = pd.DataFrame(data).assign(gdot=rest["gdot"], T=rest["T"], seed=rest["seed"], scene=args.scene, **params)
    write_parquet(df.assign(**provenance()), args.out)


def cmd_fftw_wisdom(args) -> None:
    from ..eshelby import export_wisdom

    if args.threads < 1:
        raise ConfigError(f"--threads {args.threads}: must be an integer >= 1")
    write_bytes(export_wisdom(args.L, args.threads), args.out)


def read_state(path, option: str) -> dict:
    """The arrays of the ``.npz`` file ``path`` (:class:`ConfigError` naming ``option`` and the file)."""
    if Path(path).is_file() and not zipfile.is_zipfile(path):
        raise ConfigError(f"{option} {path}: not a state file (an .npz, as --state-out writes)")
    try:
        return load_state(path)
    except (ValueError, EOFError, zipfile.BadZipFile) as err:
        raise ConfigError(f"{option} {path}: not a state file (an .npz, as --state-out writes): {err}") from None


def register(sub) -> None:
    """The commands that run a model: simulate, calibrate-errors, fftw-wisdom, trajectory."""
    p = sub.add_parser("simulate", help="run one point to its steady state", formatter_class=WithModelParameters)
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
        type=positive,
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
        formatter_class=WithModelParameters,
    )
    p.add_argument("model", metavar="MODEL")
    p.add_argument("assignments", nargs="*", metavar="key=value")
    p.add_argument("--replicas", type=integer(3), default=16, help="replicas (at least 3)")
    p.add_argument("--first-seed", type=integer(0), default=1)
    p.add_argument("--jobs", type=integer(1), default=1, help="processes at once")
    p.add_argument("--out", required=True, metavar="OUT.parquet", help="the summary (one row)")
    p.add_argument("--replicas-out", default="", metavar="OUT.parquet", help="the replicas' results (optional)")
    p.set_defaults(func=cmd_calibrate_errors)

    p = sub.add_parser("fftw-wisdom", help="measure the FFT plans of lattices of size L and write their FFTW wisdom")
    p.add_argument("L", type=integer(2), nargs="+", help="lattice sizes")
    p.add_argument(
        "--threads", type=integer(1), default=1, help="FFTW threads of the plans (wisdom plans this count only)"
    )
    p.add_argument("--out", required=True, metavar="OUT.wisdom", help="wisdom file (written atomically)")
    p.set_defaults(func=cmd_fftw_wisdom)

    p = sub.add_parser("trajectory", help="record x(t), w(t) of the pt model", formatter_class=WithModelParameters)
    p.add_argument("model", metavar="MODEL")
    p.add_argument("assignments", nargs="*", metavar="key=value")
    p.add_argument("--out", required=True, metavar="OUT.parquet")
    p.add_argument("--scene", default="", metavar="NAME")
    p.set_defaults(func=cmd_trajectory)
