"""The command line's parser class and its argument types: each bad value is one line naming it."""

import argparse
import json
import math
import re

from ..assignments import parameter_help


class Parser(argparse.ArgumentParser):
    """A parser whose every error is one line on stderr, ``yielding CMD: what is wrong``, and exit
    status 2 (argparse's own prints the usage first); subcommands' parsers are of this class too."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {' '.join(message.split())}\n")


def integer(minimum: int):
    """An argparse type: an integer, at least ``minimum``."""

    def parse(text: str) -> int:
        if not re.fullmatch(r"[-+]?\d+", text.strip()) or int(text) < minimum:
            raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= {minimum}")
        return int(text)

    parse.minimum = minimum  # what tests/test_bad_input.py reads to derive the bad values
    return parse


def positive(text: str) -> float:
    """An argparse type: a finite number > 0."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number > 0")
    return value


def positives(text: str) -> str:
    """An argparse type: comma-separated finite numbers > 0 (the text, as given)."""
    try:
        [positive(part) for part in text.split(",")]
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be comma-separated finite numbers > 0") from None
    return text


def json_object(text: str) -> dict:
    """An argparse type: a JSON object."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as err:
        raise argparse.ArgumentTypeError(f"{text[:60]!r} is not JSON: {err}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"{text[:60]!r}: must be a JSON object {{...}}")
    return value


def float_format(text: str) -> str:
    """An argparse type: a format of a number (``.4g``, ``.3f``)."""
    try:
        format(1.5, text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: not a number format (.4g, .3f, e)") from None
    return text


class WithModelParameters(argparse.RawDescriptionHelpFormatter):
    """A subcommand's help with every model's parameters after it, built only when help is
    asked for (it imports every model; a job imports only its own)."""

    def format_help(self) -> str:
        return super().format_help() + "\n" + parameter_help() + "\n"
