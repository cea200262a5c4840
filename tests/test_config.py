"""Bad configurations are refused before any job, with a message naming the key and the value."""

import copy
import subprocess

import pytest
import yaml

from conftest import ROOT
from yielding import config as ycfg
from yielding.cli import main

CI = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())


def mutated(path, value):
    """ci.yaml with the entry at ``path`` (a tuple of keys) set to ``value``, or deleted if None."""
    config = copy.deepcopy(CI)
    node = config
    for key in path[:-1]:
        node = node[key]
    if value is None:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return config


BAD = {
    "negative temperature": (
        (("scenes", "pt_cuspy", "temperatures"), [0, -0.01]),
        ["temperatures[1]", "-0.01", "minimum", "must be a number >= 0"],
    ),
    "non-numeric temperature": (
        (("scenes", "pt_cuspy", "temperatures"), ["hot"]),
        ["temperatures[0]", "'hot'", "must be a number >= 0"],
    ),
    "empty temperatures": ((("scenes", "pt_cuspy", "temperatures"), []), ["temperatures = []", "at least 1 item"]),
    "empty grid": ((("scenes", "pt_cuspy", "gdot"), []), ["scenes.pt_cuspy.gdot", "[]", "at least 1 item"]),
    "duplicated grid": ((("scenes", "pt_cuspy", "gdot"), [0.01, 0.010000001]), ["scenes.pt_cuspy.gdot", "same point"]),
    "duplicated temperature": (
        (("scenes", "pt_cuspy", "temperatures"), [0, 0.01, 0.01]),
        ["temperatures", "0.01", "same point", "distinct"],
    ),
    "unknown scene key": ((("scenes", "pt_cuspy", "colour"), "red"), ["scenes.pt_cuspy", "colour"]),
    "unknown parameter": ((("scenes", "pt_cuspy", "params", "kappa"), 3), ["scenes.pt_cuspy.params", "kappa"]),
    "unknown model": ((("scenes", "pt_cuspy", "model"), "ising"), ["scenes.pt_cuspy.model", "'ising'"]),
    "unknown potential": ((("scenes", "pt_cuspy", "params", "potential"), "flat"), ["params.potential", "'flat'"]),
    "unknown hamiltonian potential": (
        (("scenes", "ham_cuspy", "params", "potential"), "omega"),
        ["ham_cuspy.params.potential", "'omega'", "['cuspy', 'smooth']"],
    ),
    "unknown accuracy key": ((("scenes", "pt_cuspy", "accuracy", "rel"), 0.1), ["pt_cuspy.accuracy", "'rel'"]),
    "unknown figure key": ((("figures", "fig06_1pla1", "colour"), "red"), ["figures.fig06_1pla1", "'colour'"]),
    "H outside (0, 1)": ((("scenes", "pt_cuspy", "params", "H"), 1.5), ["params.H", "1.5", "in (0, 1)"]),
    "H = 0": ((("scenes", "pt_cuspy", "params", "H"), 0.0), ["params.H", "0.0", "in (0, 1)"]),
    "eps <= 0": ((("scenes", "pt_cuspy", "params", "eps"), 0.0), ["params.eps", "0.0", "in (0, 0.1]"]),
    "alpha <= 0": ((("scenes", "epm_inst", "params", "alpha"), 0.0), ["epm_inst.params.alpha", "0.0", "in (0, 10]"]),
    "negative alpha": ((("scenes", "epm_inst", "params", "alpha"), -1.5), ["params.alpha", "-1.5", "in (0, 10]"]),
    "k0 with no sigma_c": (
        (("scenes", "pt_smooth", "params", "k0"), 7.0),
        ["params.k0", "7.0", "must be < ", "sigma_c"],
    ),
    "dt past stability": (
        (("scenes", "pt_smooth", "params", "dt"), 0.45),
        ["params.dt", "0.45", "must be < ", "stability"],
    ),
    "wrong type of seed": ((("scenes", "pt_cuspy", "seed"), 1.5), ["scenes.pt_cuspy.seed", "1.5", "integer"]),
    "figure names a missing scene": (
        (("figures", "fig06_1pla1", "scenes"), ["nope"]),
        ["fig06_1pla1.scenes[0]", "'nope'"],
    ),
    "figure without exponents": ((("figures", "fig06_1pla1", "psi"), None), ["figures.fig06_1pla1", "psi"]),
    "exponent in YAML 1.1 spelling": (
        (("scenes", "pt_cuspy", "gdot"), ["1e-5"]),
        ["gdot[0]", "'1e-5'", "decimal point"],
    ),
    "missing scenes": ((("scenes",), None), ["scenes"]),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_config_is_refused_with_key_and_value(case):
    (path, value), words = BAD[case]
    with pytest.raises(ycfg.ConfigError) as err:
        ycfg.validate(mutated(path, value))
    for word in words:
        assert word in str(err.value), f"{word!r} not in {err.value}"


def test_defaults_are_filled_in():
    config = ycfg.validate(CI)
    params = config["scenes"]["pt_cuspy"]["params"]
    assert params["H"] == pytest.approx(2 / 3)
    assert config["scenes"]["pt_tau"]["accuracy"]["rel_err"] == 0.01
    assert config["figures"]["fig06_1pla1"]["sigma_c"] == "fit"


def test_wildcards_are_formatted_never_reprs():
    points = ycfg.scene_points(ycfg.validate(CI), "pt_cuspy")
    assert {p.value_str for p in points} == {"0.01", "0.0177828", "0.0316228", "0.0562341", "0.1"}
    assert ycfg.fmt(0.1 + 0.2) == "0.3"
    assert ycfg.fmt(1e-5) == "1e-05"


@pytest.mark.parametrize(
    "case", ["negative temperature", "figure names a missing scene", "k0 with no sigma_c", "alpha <= 0"]
)
def test_workflow_refuses_bad_config_before_any_job(tmp_path, snakemake_exe, case):
    (path, value), words = BAD[case]
    cfg_file = tmp_path / "bad.yaml"
    cfg_file.write_text(yaml.safe_dump(mutated(path, value)))
    proc = subprocess.run(
        [snakemake_exe, "-n", "-s", str(ROOT / "Snakefile"), "--configfile", str(cfg_file), "-d", str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode != 0
    for word in words:
        assert word in proc.stdout + proc.stderr
    assert not (tmp_path / "results").exists()


def test_malformed_yaml_is_refused(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenes: {pt: [unclosed\n")
    assert main(["check-config", str(bad)]) == 2
    assert "not valid YAML" in capsys.readouterr().err


def test_cli_refuses_bad_point_arguments(tmp_path, capsys):
    out = str(tmp_path / "p.parquet")
    assert main(["simulate", "pt", "T=-1", "gdot=0.1", "--out", out]) == 2
    assert "T = -1" in capsys.readouterr().err
    assert main(["simulate", "pt", "gdot=0.1", "kappa=2", "--out", out]) == 2
    assert "'kappa' is unknown" in capsys.readouterr().err
    assert main(["simulate", "ising", "gdot=0.1", "--out", out]) == 2
    assert "ising" in capsys.readouterr().err
    for bad in ("T=nan", "gdot=inf"):
        point = [bad] if bad.startswith("gdot") else ["gdot=0.1", bad]  # a key given twice is refused as such
        assert main(["simulate", "pt", *point, "--out", out]) == 2
        assert f"{bad.replace('=', ' = ')}: must be a finite number" in capsys.readouterr().err
    assert not (tmp_path / "p.parquet").exists()


def test_simulate_help_lists_models_and_defaults(capsys):
    with pytest.raises(SystemExit):
        main(["simulate", "--help"])
    text = capsys.readouterr().out
    for word in ["pt:", "k0 [0.5]", "eps [1e-09]", "potential [cuspy]", "rel_err [0.01]"]:
        assert word in text


SECTIONS = {
    "pt_params": "### The Prandtl-Tomlinson model",
    "hamiltonian_params": "### The Hamiltonian model",
    "epm_params": "### The elasto-plastic model",
    "accuracy": "### Accuracy",
}


@pytest.mark.parametrize("group", sorted(SECTIONS))
def test_docs_parameter_tables_match_the_schema(group):
    """Every parameter is documented in its section of the docs' models page with the schema's default."""
    readme = (ROOT / "docs" / "models.md").read_text()
    section = readme[readme.index(SECTIONS[group]) :].split("\n### ")[0].split("\n## ")[0]
    for key, sub in ycfg.load_schema()["$defs"][group]["properties"].items():
        rows = [line for line in section.splitlines() if line.startswith(f"| `{key}` |")]
        assert rows, f"docs/models.md documents no {key} under {SECTIONS[group]}"
        shown = rows[0].split("|")[2].strip()
        default = sub["default"]
        assert (shown == default) if isinstance(default, str) else float(shown) == pytest.approx(default), key


def test_the_accuracy_defaults_are_the_schema_s():
    schema = ycfg.load_schema()["$defs"]["accuracy"]["properties"]
    assert ycfg.accuracy() == ycfg.accuracy(**{k: v["default"] for k, v in schema.items()})
    assert ycfg.accuracy(rel_err=0.5).rel_err == 0.5 and ycfg.accuracy().t_max == schema["t_max"]["default"]
    with pytest.raises(ycfg.ConfigError, match=r"unknown key\(s\) \['rel_error'\]"):
        ycfg.accuracy(rel_error=0.1)
