"""The ``yielding`` command: one simulation point, a trajectory, aggregation, fits and figures.

yielding simulate pt T=0.001 gdot=1e-3 seed=1 --out point.parquet
yielding simulate --help            # models, parameters, defaults
yielding check-config config/config.yaml
"""

import argparse
import gc
import logging
import sys

import pyarrow

from .. import __version__, sources
from ..errors import ConfigError, NonFiniteState, Refused
from . import fits, outputs, planning, points
from .args import Parser

log = logging.getLogger("yielding")
LOG_LEVELS = ("DEBUG", "INFO", "WARNING", "ERROR", "CRITICAL")


def build_parser() -> Parser:
    parser = Parser(prog="yielding", description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument(
        "--log-level", default="INFO", type=str.upper, choices=LOG_LEVELS, help="logging level (stderr)"
    )
    parser.add_argument(
        "--version", action="version", version=f"yielding {__version__} (sources {sources.digest()[:16]})"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for commands in (points, fits, planning, outputs):
        commands.register(sub)
    return parser


def main(argv=None) -> int:
    """Run the command line ``argv``: 0, or 2 for bad input (one line on stderr naming it), 3 for a
    run that went wrong; ``--help`` and ``--version`` exit (SystemExit 0)."""
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exit:  # argparse's one line (args.Parser.error) is printed
        if exit.code:
            return exit.code
        raise
    logging.basicConfig(level=args.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")

    def say(message) -> None:  # one line, whatever the message's own layout
        print(f"yielding {args.command}: {' '.join(str(message).split())}", file=sys.stderr)

    try:
        args.func(args)
    except (ConfigError, Refused) as err:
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
