"""Bad input is refused before any job, naming the key, the value and what is allowed.

The single cases (one bad value each) are the ``BAD`` list of ``test_config.py``; this file
checks the schema's coverage (every parameter of every model has a range, and a value past
it is refused with that range in the message), what a schema cannot say (non-finite numbers,
ordered ranges), the lattice sizes the models accept, and the ``check-config`` command.
"""

import math
import subprocess
import sys

import numpy as np
import pytest
import yaml
from test_config import CI, mutated

from conftest import ROOT, model_defaults
from yielding import config as ycfg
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
    """A choice has an enum; a number has a bound at least (the others: SPEC, and the models' check_params)."""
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
        ({"type": "array", "minItems": 1, "items": {"type": "number", "exclusiveMinimum": 0}},
         "a list of at least 1 item, each a number > 0"),
        ({"enum": ["cuspy", "smooth"]}, "one of ['cuspy', 'smooth']"),
    ],
)  # fmt: skip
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
    "NaN temperature": ("scenes:\n  s: {model: pt, temperatures: [.nan], gdot: [0.1], seed: 1}\nfigures: {}\n",
                        ["scenes.s.temperatures[0] = nan", "finite"]),
    "malformed YAML": ("scenes: {pt: [unclosed\n", ["not valid YAML"]),
}  # fmt: skip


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


@pytest.mark.parametrize(("text", "words"), [("", ["(top level) = None", "a mapping"]), (None, ["cannot be read"])])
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
