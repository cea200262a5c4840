"""Bad input is refused before any job, naming the key, the value and what is allowed.

The single cases (one bad value each) are the ``BAD`` list of ``test_config.py``; this file
checks the schema's coverage (every parameter of every model has a range, and a value past
it is refused with that range in the message), what a schema cannot say (non-finite numbers,
ordered ranges), the lattice sizes the models accept, and the ``check-config`` command.
"""

import argparse
import math
import subprocess
import sys

import numpy as np
import pytest
import yaml
from test_config import CI, mutated

from conftest import ROOT, model_defaults
from yielding import cli
from yielding import config as ycfg
from yielding.cli import args as cli_args
from yielding.cli import main
from yielding.eshelby import eshelby_kernel, self_term
from yielding.models import MODELS, epm
from yielding.models import hamiltonian as hm

SCHEMA = ycfg.load_schema()
GROUPS = {"pt_params": "pt_cuspy", "hamiltonian_params": "ham_cuspy", "epm_params": "epm_inst", "accuracy": "pt_cuspy"}


def where(group: str, key: str) -> tuple:
    part = "accuracy" if group == "accuracy" else "params"
    return ("scenes", GROUPS[group], part, key)


def refused(config) -> str:
    with pytest.raises(ycfg.ConfigError) as err:
        ycfg.validate(config)
    return str(err.value)


def test_every_model_has_its_parameter_group():
    assert {f"{m}_params" for m in MODELS} | {"accuracy"} == set(GROUPS)


@pytest.mark.parametrize("group", sorted(GROUPS))
def test_every_parameter_has_a_checked_range(group):
    """A choice has an enum; a number has a bound at least (the others: the models' check_params)."""
    for key, sub in SCHEMA["$defs"][group]["properties"].items():
        if sub.get("type") in ("number", "integer"):
            bounds = {"minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"} & set(sub)
            assert bounds, f"{group}.{key} has no range"
        else:
            assert "enum" in sub, f"{group}.{key} is neither a number with a range nor a choice"


def past_the_bounds(group: str):
    """(group, key, value) for a value just outside each bound of each parameter, and a bad choice."""
    for key, sub in SCHEMA["$defs"][group]["properties"].items():
        if "enum" in sub:
            yield group, key, "nope"
            continue
        step = 1 if sub["type"] == "integer" else 0.5
        if "exclusiveMinimum" in sub:
            yield group, key, sub["exclusiveMinimum"]
        if "minimum" in sub:
            yield group, key, sub["minimum"] - step
        if "exclusiveMaximum" in sub:
            yield group, key, sub["exclusiveMaximum"]
        if "maximum" in sub:
            yield group, key, sub["maximum"] + step
        yield group, key, "1.5x"  # not a number


@pytest.mark.parametrize(("group", "key", "value"), [c for g in sorted(GROUPS) for c in past_the_bounds(g)])
def test_a_value_past_its_range_is_refused_with_the_range(group, key, value):
    message = refused(mutated(where(group, key), value))
    sub = SCHEMA["$defs"][group]["properties"][key]
    assert f"config key {'.'.join(where(group, key))} = {value!r}:" in message
    rule = f"one of {sub['enum']}" if "enum" in sub else f"must be {ycfg.allowed(sub)}"
    assert rule in message


@pytest.mark.parametrize(
    ("schema", "words"),
    [
        ({"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1}, "a number in (0, 1)"),
        ({"type": "number", "exclusiveMinimum": 0, "maximum": 10}, "a number in (0, 10]"),
        ({"type": "number", "minimum": 0}, "a number >= 0"),
        ({"type": "number", "exclusiveMinimum": 0}, "a number > 0"),
        ({"type": "integer", "minimum": 2, "maximum": 8192}, "an integer in [2, 8192]"),
        (
            {"type": "array", "minItems": 1, "items": {"type": "number", "exclusiveMinimum": 0}},
            "a list of at least 1 item, each a number > 0",
        ),
        ({"enum": ["cuspy", "smooth"]}, "one of ['cuspy', 'smooth']"),
    ],
)
def test_allowed_values_in_words(schema, words):
    assert ycfg.allowed(schema) == words


NON_FINITE = {
    "NaN temperature": (("scenes", "pt_cuspy", "temperatures"), [0, math.nan], "temperatures[1] = nan"),
    "infinite temperature": (("scenes", "pt_cuspy", "temperatures"), [0, math.inf], "temperatures[1] = inf"),
    "infinite strain rate": (("scenes", "pt_cuspy", "gdot"), [0.01, math.inf], "pt_cuspy.gdot[1] = inf"),
    "infinite noise amplitude": (("scenes", "pt_cuspy", "params", "a"), math.inf, "params.a = inf"),
    "NaN flow stress": (("scenes", "ham_cuspy", "params", "flow_sigma"), math.nan, "params.flow_sigma = nan"),
    "infinite t_max": (("scenes", "epm_inst", "accuracy", "t_max"), math.inf, "accuracy.t_max = inf"),
    "infinite psi": (("figures", "fig06_1pla1", "psi"), math.inf, "fig06_1pla1.psi = inf"),
}


@pytest.mark.parametrize("case", sorted(NON_FINITE))
def test_non_finite_numbers_are_refused(case):
    """A schema's minimum lets NaN (YAML .nan) through, and a maximum-less key lets .inf through."""
    path, value, words = NON_FINITE[case]
    message = refused(mutated(path, value))
    assert words in message and "must be a finite number" in message


OTHER = {
    "logspace past the float range": (
        (("scenes", "pt_cuspy", "gdot"), {"logspace": [-2, 400, 3]}),
        ["gdot.logspace[1] = 400", "in [-300, 300]"],
    ),
    "logspace of no points": (
        (("scenes", "pt_cuspy", "gdot"), {"logspace": [-2, -1, 0]}),
        ["gdot.logspace[2] = 0", "an integer >= 1"],
    ),
    "logspace of one value repeated": (
        (("scenes", "pt_cuspy", "gdot"), {"logspace": [-2, -2, 3]}),
        ["scenes.pt_cuspy.gdot", "same point", "distinct"],
    ),
    "zero stress in a stress grid": (
        (("scenes", "ham_cuspy", "sigma"), [0.5, 0.0]),
        ["ham_cuspy.sigma[1] = 0.0", "a number > 0"],
    ),
    "duplicated stress": ((("scenes", "ham_cuspy", "sigma"), [0.5, 0.6, 0.5]), ["ham_cuspy.sigma", "same point"]),
    "integer-valued duplicate temperature": (
        (("scenes", "pt_cuspy", "temperatures"), [0, 0.0, 0.01]),
        ["pt_cuspy.temperatures", "same point (0)"],
    ),
    "fit range upside down": (
        (("scenes", "pt_cuspy", "fit_T0"), {"gdot_min": 0.1, "gdot_max": 0.01}),
        ["fit_T0.gdot_min = 0.1", "fit_T0.gdot_max = 0.01", "must be gdot_min < gdot_max"],
    ),
    "collapse fit range upside down": (
        (
            ("figures", "fig12_collapse_pt_cuspy"),
            {**CI["figures"]["fig12_collapse_pt_cuspy"], "sigma_min": 0.7, "sigma_max": 0.6},
        ),
        ["fig12_collapse_pt_cuspy.sigma_min = 0.7", "sigma_max = 0.6", "must be sigma_min < sigma_max"],
    ),
    "unknown key in theory": ((("scenes", "pt_cuspy", "theory", "omega"), 1.0), ["pt_cuspy.theory", "'omega'"]),
    "unknown kind of figure": ((("figures", "fig06_1pla1", "kind"), "bars"), ["fig06_1pla1.kind = 'bars'", "one of"]),
    "second scene of a figure missing": (
        (("figures", "fig09_log23", "scenes"), ["pt_smooth", "nope"]),
        ["fig09_log23.scenes[1] = 'nope'", "no such scene", "'pt_smooth'"],
    ),
    "figure of no scenes": ((("figures", "fig06_1pla1", "scenes"), []), ["fig06_1pla1.scenes = []", "at least 1"]),
    "bad scene name": ((("scenes", "2pt"), CI["scenes"]["pt_cuspy"]), ["'2pt' does not match"]),
    "a mapping where params belong": ((("scenes", "pt_cuspy", "params"), [1.0]), ["pt_cuspy.params", "a mapping"]),
    "stable jumps with H <= 1/2": (
        (("scenes", "pt_cuspy", "params", "H"), 0.4),
        ["pt_cuspy.params.H = 0.4", "must be > 1/2 for noise_law stable"],
    ),
    "exponent in YAML 1.1 spelling in params": (
        (("scenes", "pt_cuspy", "params", "eps"), "1e-9"),
        ["params.eps = '1e-9'", "decimal point", "in (0, 0.1]"],
    ),
}


@pytest.mark.parametrize("case", sorted(OTHER))
def test_other_bad_input_is_refused(case):
    (path, value), words = OTHER[case]
    message = refused(mutated(path, value))
    for word in words:
        assert word in message, f"{word!r} not in {message}"


# Lattices: both lattice models use FFTs of any size (pyFFTW), and the kernel's conventions
# hold for odd L and L = 2, 3 (tests/test_eshelby.py). L = 1 has no q != 0 mode, so no
# Eshelby kernel at all: refused for both.


@pytest.mark.parametrize("scene", ["ham_cuspy", "epm_inst"])
def test_a_one_site_lattice_is_refused(scene):
    message = refused(mutated(("scenes", scene, "params", "L"), 1))
    assert f"scenes.{scene}.params.L = 1" in message and "an integer in [2, 8192]" in message


@pytest.mark.parametrize("L", [2, 3, 5, 6, 7, 12])
def test_small_odd_and_non_power_of_two_lattices_are_accepted(L):
    config = mutated(("scenes", "ham_cuspy", "params", "L"), L)
    config["scenes"]["epm_inst"]["params"]["L"] = L
    ycfg.validate(config)


@pytest.mark.parametrize("potential", ["cuspy", "smooth"])
@pytest.mark.parametrize("L", [2, 3, 5])
def test_small_and_odd_hamiltonian_lattices_step_as_the_reference(L, potential):
    """The compiled pass (blocks of 64 sites, pyFFTW) agrees with the plain-NumPy step."""
    p = {**model_defaults("hamiltonian"), "L": L, "potential": potential}
    system = hm.make_system(p, 0.0, 0.6, seed=3)
    e, el, er, k = system.e.copy(), system.el.copy(), system.er.copy(), system.k.copy()
    G = eshelby_kernel(L)
    ref = np.mean([hm.numpy_step(e, el, er, k, system.key, p, 0.6, G) for _ in range(40)])
    mean_f, _ = system.run(40)
    np.testing.assert_allclose(system.e, e, atol=1e-10)
    assert np.array_equal(system.k, k)
    assert mean_f == pytest.approx(ref, abs=1e-10)


@pytest.mark.parametrize("L", [2, 3, 5])
def test_small_and_odd_epm_lattices_are_one_chain_for_both_integrators(L):
    """g0 > 0 from the kernel's self term, and at T = 0 the event-driven integrator is the
    fixed-step one bit for bit, as at L = 16 (tests/test_epm.py)."""
    out = {}
    for integrator in ("fixed", "event"):
        p = {**model_defaults("epm"), "L": L, "integrator": integrator}
        system = epm.make_system(p, 0.0, 1e-2, seed=1)
        assert system.g0 == pytest.approx(-self_term(eshelby_kernel(L, q0=-1.0), L)) and system.g0 > 0
        out[integrator] = system.advance(400)
        assert system.events > 0
    assert np.array_equal(out["fixed"], out["event"])


# The command line: `python -m yielding check-config FILE`, in a process of its own.


def check_config(path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "yielding", "check-config", str(path)], capture_output=True, text=True, cwd=ROOT
    )


CLI_CASES = {
    "negative temperature": (
        yaml.safe_dump(mutated(("scenes", "pt_cuspy", "temperatures"), [0, -0.01])),
        ["scenes.pt_cuspy.temperatures[1] = -0.01", "must be a number >= 0"],
    ),
    "alpha <= 0": (
        yaml.safe_dump(mutated(("scenes", "epm_inst", "params", "alpha"), 0.0)),
        ["scenes.epm_inst.params.alpha = 0.0", "in (0, 10]"],
    ),
    "NaN temperature": (
        "scenes:\n  s: {model: pt, temperatures: [.nan], gdot: [0.1], seed: 1}\nfigures: {}\n",
        ["scenes.s.temperatures[0] = nan", "finite"],
    ),
    "malformed YAML": ("scenes: {pt: [unclosed\n", ["not valid YAML"]),
}


@pytest.mark.parametrize("case", sorted(CLI_CASES))
def test_check_config_refuses_bad_files(tmp_path, case):
    text, words = CLI_CASES[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    proc = check_config(path)
    assert proc.returncode == 2 and proc.stdout == ""
    assert "Traceback" not in proc.stderr
    for word in words:
        assert word in proc.stderr, f"{word!r} not in {proc.stderr}"


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", ["bad.yaml is empty", "mapping"]),
        ("- a\n- b\n", ["bad.yaml: the top level is list, not a mapping"]),
        (None, ["bad.yaml cannot be read"]),
    ],
)
def test_check_config_refuses_empty_and_missing_files(tmp_path, capsys, text, words):
    path = tmp_path / "bad.yaml"
    if text is not None:
        path.write_text(text)
    assert main(["check-config", str(path)]) == 2
    err = capsys.readouterr().err
    assert all(word in err for word in words), err


@pytest.mark.parametrize("name", ["config.yaml", "ci.yaml", "paper.yaml"])
def test_shipped_configs_stay_valid(name):
    ycfg.validate(yaml.safe_load((ROOT / "config" / name).read_text()))


def test_check_config_accepts_the_ci_config():
    proc = check_config(ROOT / "config" / "ci.yaml")
    assert proc.returncode == 0 and "valid" in proc.stdout


# Every command: bad input gets one line on stderr naming the key, value or file, and status 2.

MINIMAL = "scenes:\n  s: {model: pt, temperatures: [0], gdot: [0.01], seed: 1}\nfigures: {}\n"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Inputs of each kind, valid and not: a Parquet table, a config, a state, a text file, a folder."""
    import pandas as pd

    from yielding.io import save_state

    root = tmp_path_factory.mktemp("inputs")
    pd.DataFrame({"T": [0.0], "gdot": [0.01], "sigma": [0.5], "sigma_c": [0.4]}).to_parquet(root / "table.parquet")
    (root / "config.yaml").write_text(MINIMAL)
    (root / "text.txt").write_text("hello\n")
    save_state({"foo": np.zeros(2)}, root / "other.npz")
    (root / "empty").mkdir()
    return root


def one_line(capsys) -> str:
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    return lines[0]


def bad_case(files, argv: list[str], words: list[str], capsys):
    argv = [str(a).replace("@", str(files) + "/") for a in argv]
    assert main(argv) == 2
    line = one_line(capsys)
    for word in words:
        assert word.replace("@", str(files) + "/") in line, f"{word!r} not in {line!r}"


SIM = ["simulate", "pt", "gdot=0.1", "--out", "@out.parquet"]
CASES = {
    "unknown log level": (["--log-level", "bogus", "check-config", "@config.yaml"], ["--log-level", "'BOGUS'"]),
    "unknown column": (["show", "@table.parquet", "--columns", "T,nope"], ["--columns", "'nope'", "'T'"]),
    "a text file as the start state": ([*SIM, "--state-in", "@text.txt"], ["--state-in @text.txt", "not a state"]),
    "another model's state": ([*SIM, "--state-in", "@other.npz"], ["not a state of this pt point"]),
    "a text file as the checkpoint": ([*SIM, "--checkpoint", "@text.txt"], ["--checkpoint @text.txt"]),
    "a text file as FFTW wisdom": ([*SIM, "--fftw-wisdom", "@text.txt"], ["--fftw-wisdom", "@text.txt"]),
    "zero cores": (["estimate", "@config.yaml", "--results", "@empty", "--cores", "0"], ["--cores", "'0'"]),
    "negative cores": (["estimate", "@config.yaml", "--results", "@empty", "--cores", "-3"], ["--cores", "'-3'"]),
    "no results folder": (["estimate", "@config.yaml", "--results", "/nonexistent"], ["--results /nonexistent"]),
    "a file as the results folder": (["estimate", "@config.yaml", "--results", "@text.txt"], ["--results @text"]),
    "negative checkpoint period": ([*SIM, "--checkpoint-every", "-5"], ["--checkpoint-every", "'-5'"]),
    "zero checkpoint period": ([*SIM, "--checkpoint-every", "0"], ["--checkpoint-every", "'0'"]),
    "a key given twice": (["simulate", "pt", "T=0.01", "T=0.02", *SIM[2:]], ["'T' given twice", "T=0.01", "T=0.02"]),
    "an empty config": (["estimate", "@text.txt"], ["@text.txt: the top level is str, not a mapping"]),
    "a config of no text": (["check-config", "@table.parquet"], ["@table.parquet is not a text file"]),
    "not JSON": (["summary", "--theory", "{nope", "--out", "@o.parquet", "--markdown", "@o.md"], ["--theory"]),
    "an unknown figure": (
        ["figure", "f", "@table.parquet", "--spec", '{"kind": "bars"}', "--out", "@f.pdf"],
        ["--spec", "'bars'"],
    ),
    "zero inverse alpha": (
        [
            "fit-master-curve",
            "@table.parquet",
            "@table.parquet",
            "--psi",
            "1",
            "--inv-alpha",
            "0",
            "--out",
            "@o.parquet",
        ],
        ["--inv-alpha", "'0'"],
    ),
    "a bad number format": (["show", "@table.parquet", "--floatfmt", "zz"], ["--floatfmt", "'zz'"]),
    "a missing argument": (["simulate", "pt", "gdot=0.1"], ["yielding simulate:", "--out"]),
    "an output under a file": (["config-reference", "--out", "@text.txt/ref.md"], ["@text.txt"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_gets_one_line_and_status_2(files, capsys, case):
    argv, words = CASES[case]
    bad_case(files, argv, words, capsys)


def test_an_estimate_without_records_says_so_first(files, capsys):
    assert main(["estimate", str(files / "config.yaml"), "--results", str(files / "empty")]) == 0
    out = capsys.readouterr().out
    assert out.startswith("no records: upper bounds")
    assert "at most" in out and "about" not in out.split("\n\n", 1)[1]


def test_the_help_is_for_users(capsys):
    with pytest.raises(SystemExit) as exit:
        main(["--help"])
    assert exit.value.code == 0
    out = capsys.readouterr().out
    assert "yielding simulate pt" in out and "import" not in out and ":func:" not in out


# The generated test: every option of every subcommand of build_parser(), a bad value derived
# from the parser (its type, choices or metavar), in a command line whose other arguments are
# valid placeholders. `@` stands for the folder of the `files` fixture.

VALID = {  # a placeholder of each kind: the command gets past it to the option under test
    ".parquet": "@table.parquet",
    ".yaml": "@config.yaml",
    "DIR": "@empty",
    "JSON": "{}",
    "MODEL": "pt",
    "key=value": "gdot=0.1",
    "NAME": "s",
    "OUT": "@out/file",
    "number": "1",
}
PLACEHOLDERS = {  # where the kind's placeholder does not get the command as far as the option's use
    ("figure", "spec"): '{"kind": "trajectory"}',  # reads its inputs first
    ("study", "spec"): '{"variants": [], "theory": {}}',
    ("fftw-wisdom", "L"): "4",
}
BAD = {  # the bad values of each kind of input
    ".parquet": ["@missing.parquet", "@text.txt"],  # no such file; a file that is not Parquet
    ".npz": ["@missing.npz", "@text.txt", "@other.npz"],  # ... not an .npz; an .npz of another model
    ".yaml": ["@missing.yaml", "@text.txt", "@table.parquet"],  # ... not a mapping; not text
    "DIR": ["@missing", "@text.txt"],  # no such folder; a file
    "WISDOM": ["@missing.wisdom", "@text.txt"],
    "JSON": ["{nope", "[1]"],  # not JSON; not an object
    "MODEL": ["ising"],
    "key=value": ["nope", "gdot=0.1 kappa=1", "gdot=0.1 gdot=0.2"],  # not key=value; unknown key; a key twice
    "choice": ["bogus"],
}
FREE_TEXT = {  # options of no type, choices or kind of file: their bad value, or None where any text is fine
    ("fit-t0", "shape"): "nope",  # one of fits.SHAPES, checked by the fit
    ("show", "columns"): "T,nope",
    ("show", "floatfmt"): "zz",
}
ALLOWED = {  # values the command accepts, each for a reason; the test checks that argparse takes them
    # selection bounds on the data: any number (sigma may be negative; a bound past the data selects all)
    **{
        ("fit-t0", f"{v}_{end}", x): "a selection bound"
        for v in ("gdot", "sigma")
        for end in ("min", "max")
        for x in ("0", "-3")
    },
    ("calibrate-errors", "first_seed", "0"): "seeds start at 0",
    ("simulate", "checkpoint", "@missing.npz"): "no checkpoint yet: a fresh start (written while running)",
}
NOT_REACHED = {  # options read only after work that placeholders cannot get through: each tested elsewhere
    ("report", "readme"): "read after the results page is made from a whole run's folder",
}
# Options whose every value is fine: names recorded with a result (NAME), and the files written
# (OUT...): a path that cannot be written fails at the end of the work, with one line (CASES above:
# "an output under a file"), so the generated test does not run the work to get there.
ANY_VALUE = ("NAME", "OUT")
UNCLASSIFIED = "<an option of no known kind>"


def kind(action) -> str:
    """The kind of input an option takes, from the parser: its metavar, type or choices."""
    metavar = action.metavar or ""
    if action.choices is not None:
        return "choice"
    for k in ("OUT", "NAME", "MODEL", "key=value", "DIR", "JSON", "WISDOM"):  # written, a label, ...
        if metavar.startswith(k):
            return k
    for k in (".parquet", ".npz", ".yaml"):  # files read
        if metavar.endswith(k):
            return k
    if action.type is cli_args.json_object:
        return "JSON"
    if action.type in (int, float, cli_args.positive, cli_args.positives) or hasattr(action.type, "minimum"):
        return "number"
    return "free"


def bad_numbers(action) -> list[str]:
    if hasattr(action.type, "minimum"):  # cli_args.integer(minimum): counts, cores, replicas, lattice sizes
        return sorted({str(action.type.minimum - 1), "0", "-3", "1.5", "x1"})
    return ["0", "-3", "x1", *(["0.1,x"] if action.type is cli_args.positives else [])]


def subcommands():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {"": parser, **sub.choices}


def options(parser):
    return [a for a in parser._actions if a.nargs != 0 and not isinstance(a, argparse._SubParsersAction)]


def placeholder(command: str, action) -> list[str]:
    value = PLACEHOLDERS.get((command, action.dest), VALID.get(kind(action), "x"))
    return [value]


def command_line(command: str, parser, target, values: list[str]) -> list[str]:
    """Valid placeholders for every required argument of ``command``, ``values`` for ``target``."""
    if command == "":  # the top-level options, before a cheap valid command
        return [target.option_strings[0], *values, "check-config", "@config.yaml"]
    positional, optional = [], []
    for action in options(parser):
        given = values if action is target else placeholder(command, action) if action.required else None
        if given is None:
            continue
        if action.option_strings:
            optional += [action.option_strings[0], *given]
        else:
            positional += given
    return [command, *positional, *optional]


def generated_cases():
    for command, parser in subcommands().items():
        for action in options(parser):
            k = kind(action)
            if k in ANY_VALUE or (command, action.dest) in NOT_REACHED:
                continue
            if k == "number":
                bad = bad_numbers(action)
            elif k == "free":
                bad = [FREE_TEXT.get((command, action.dest), UNCLASSIFIED)]
            else:
                bad = BAD[k]
            for value in bad:
                yield pytest.param(command, action.dest, value, id=f"{command or 'yielding'}-{action.dest}={value}")


GENERATED = list(generated_cases())


@pytest.mark.parametrize(("command", "dest", "value"), GENERATED)
def test_every_option_refuses_a_bad_value_in_one_line(files, capsys, command, dest, value):
    assert value != UNCLASSIFIED, (
        f"yielding {command} {dest}: give it a type, choices or a metavar (FILE.parquet, STATE.npz, CONFIG.yaml, "
        "DIR, JSON, NAME, OUT...), or a bad value in FREE_TEXT"
    )
    parser = subcommands()[command]
    action = next(a for a in options(parser) if a.dest == dest)
    values = value.split(" ") if action.nargs in ("*", "+") else [value]
    argv = [a.replace("@", f"{files}/") for a in command_line(command, parser, action, values)]
    if (command, dest, value) in ALLOWED:
        parser.parse_args(argv[1:] if command else argv)  # taken, for the reason ALLOWED gives
        return
    assert main(argv) == 2, argv
    line = one_line(capsys)
    names = [*action.option_strings, action.dest, action.metavar or "", value.replace("@", f"{files}/")]
    names += [f"'{value.split()[-1].split('=')[0]}'"] if "=" in value else []  # key=value: the last key, quoted
    assert any(n and n in line for n in names) or repr(value) in line, (argv, line)


def test_the_generated_test_covers_every_subcommand():
    covered = {c for c, _, _ in (p.values for p in GENERATED)}
    assert covered >= set(subcommands()) - {"calibrate-kernels", "config-reference"}  # their one option is an OUT
