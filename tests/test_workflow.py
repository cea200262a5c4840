"""The Snakemake workflow: every config dry-runs, a figure target asks only for its own jobs,
and config/ci.yaml really runs, producing its figures with complete provenance."""

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from conftest import ROOT, snakemake_call
from yielding import config as ycfg
from yielding.cli import main
from yielding.samples import sample_scenes

CONFIGS = sorted((ROOT / "config").glob("*.yaml"))
CI_FIGURES = [
    "fig01_512parab",
    "fig03_epm_instantaneous",
    "fig04_epm_finiteduration",
    "fig05_epm_alpha1p5",
    "fig02_256smooth",
    "fig06_1pla1",
    "fig07_1pla2",
    "fig10_pt_tau",
    "fig11_1pla1intermedia",
    "fig08_JS_form",
    "fig09_log23",
    "fig12_collapse_pt_cuspy",
]


def snakemake(exe, *args, cwd):
    cmd, env = snakemake_call(exe, cwd, *args)
    return subprocess.run(cmd, capture_output=True, text=True, env=env)


def dry_run_outputs(exe, cwd, *args):
    proc = snakemake(exe, "-n", *args, cwd=cwd)
    assert proc.returncode == 0, proc.stderr + proc.stdout
    lines = re.findall(r"^\s+output: (.+)$", proc.stdout, flags=re.M)
    return [path for line in lines for path in line.split(", ")]


@pytest.mark.parametrize("config_file", CONFIGS, ids=lambda p: p.name)
def test_every_config_dry_runs(snakemake_exe, tmp_path, config_file):
    outputs = dry_run_outputs(snakemake_exe, tmp_path, "--configfile", str(config_file))
    config = ycfg.validate(yaml.safe_load(config_file.read_text()))
    res = config["results"]
    for fig in config["figures"]:
        assert any(f"{res}/figures/{fig}.pdf" in o for o in outputs)
    assert not any(f"{res}/study/" in o for o in outputs)  # the study is a target of its own
    depth = res.count("/") + 2  # the scene's part of RESULTS/points/SCENE/...
    scenes = {o.split("/")[depth] for o in outputs if o.startswith((f"{res}/points/", f"{res}/fits/"))}
    samples = set(sample_scenes(config))
    assert samples <= scenes <= set(config["scenes"]) | samples  # the disorder samples, no study variant


def test_the_accuracy_target_asks_only_for_the_study(snakemake_exe, tmp_path):
    """`snakemake accuracy`: the studied scene's and its variants' points and fits, the study;
    no figure, no summary; a variant of the lowest rate has no points of its own."""
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))
    outputs = dry_run_outputs(snakemake_exe, tmp_path, "accuracy", "--configfile", str(ROOT / "config" / "ci.yaml"))
    simulated = {o.split("/")[2] for o in outputs if o.startswith("results/points/")}
    fitted = {o.split("/")[2] for o in outputs if o.startswith("results/fits/")}
    assert simulated == {"pt_cuspy", "pt_cuspy__rel_err_0p04"}
    assert fitted == simulated | {"pt_cuspy__gdot_min_0p015"}
    assert not any(o.startswith(("results/figures/", "results/summary")) for o in outputs)
    points = sorted(o for o in outputs if o.startswith("results/points/"))
    assert len(points) == 2 * len(ycfg.scene_points(config, "pt_cuspy"))


def test_one_figure_target_runs_only_its_scene(snakemake_exe, tmp_path):
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))
    outputs = dry_run_outputs(
        snakemake_exe, tmp_path, "results/figures/fig07_1pla2.pdf", "--configfile", str(ROOT / "config" / "ci.yaml")
    )
    points = sorted(o for o in outputs if o.startswith("results/points/"))
    expected = sorted(f"results/points/{p.stem}.parquet" for p in ycfg.scene_points(config, "pt_smooth"))
    assert points == expected
    assert not any("trajectories" in o or "pt_cuspy" in o for o in outputs)


def test_chained_points_start_from_their_predecessors_state(snakemake_exe, tmp_path):
    """Hamiltonian scenes run the paper's protocol: at each T, from the largest stress down."""
    proc = snakemake(
        snakemake_exe,
        "-n",
        "results/figures/fig01_512parab.pdf",
        "--configfile",
        str(ROOT / "config" / "ci.yaml"),
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stderr
    jobs = {}
    for block in proc.stdout.split("rule simulate:")[1:]:
        out = re.search(r"output: results/points/(\S+)\.parquet", block).group(1)
        inp = re.search(r"input: results/states/(\S+)\.npz", block)
        jobs[out] = inp.group(1) if inp else None
    sigmas = [0.8, 0.7, 0.65, 0.6, 0.55, 0.5]
    for T in ("0", "0.002"):
        assert jobs[f"ham_cuspy/T={T}/sigma=0.8"] is None
        for hi, lo in zip(sigmas, sigmas[1:], strict=False):
            assert jobs[f"ham_cuspy/T={T}/sigma={lo:g}"] == f"ham_cuspy/T={T}/sigma={hi:g}"


def test_snakemake_lint_is_clean(snakemake_exe):
    proc = snakemake(snakemake_exe, "--lint", cwd=ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize(
    "command",
    [
        ["ruff", "check", "."],
        ["ruff", "format", "--check", "."],
        ["snakefmt", "--check", "Snakefile", "workflow/rules"],
    ],
    ids=lambda c: " ".join(c[:2]),
)
def test_code_is_linted_and_formatted(command):
    exe = Path(sys.executable).parent / command[0]
    proc = subprocess.run([str(exe), *command[1:]], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_conda_env_pins_match_requirements_and_installs_the_package():
    """The conda env has requirements.txt's pins and installs this checkout (pip resolves the
    path from the env file's folder), so its jobs need no PYTHONPATH."""
    pins = dict(line.split("==") for line in (ROOT / "requirements.txt").read_text().split() if "==" in line)
    pins = {k.lower(): v for k, v in pins.items()}
    folder = ROOT / "workflow" / "envs"
    env = yaml.safe_load((folder / "yielding.yaml").read_text())
    conda = [dep for dep in env["dependencies"] if isinstance(dep, str)]
    for dep in conda:
        name, _, version = dep.partition("=")
        if name not in ("python", "pip"):
            assert pins[name.lower()] == version, name
    (pip,) = [dep["pip"] for dep in env["dependencies"] if isinstance(dep, dict)]
    editable = [arg.removeprefix("--editable=") for arg in pip if arg.startswith("--editable=")]
    assert "--no-deps" in pip and [(folder / e).resolve() for e in editable] == [ROOT]
    assert "PYTHONPATH" not in "".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))


@pytest.mark.workflow
def test_ci_run_makes_its_figures(ci_run):
    for fig in CI_FIGURES:
        for ext in ("pdf", "png", "parquet"):
            path = ci_run / "figures" / f"{fig}.{ext}"
            assert path.stat().st_size > 0, path
    numbers = pd.read_parquet(ci_run / "figures" / "fig06_1pla1.parquet")
    assert {"panel", "T", "x", "y", "x_err", "y_err"} <= set(numbers.columns)
    assert set(numbers["panel"]) == {"a", "b"} and set(numbers["kind"]) == {"log", "collapse"}


@pytest.mark.workflow
def test_point_results_carry_their_provenance(ci_run):
    point = pd.read_parquet(ci_run / "points" / "pt_cuspy" / "T=0.01" / "gdot=0.1.parquet")
    assert len(point) == 1
    required = {
        "sigma",
        "sigma_err",
        "n_eff",
        "t_transient",
        "t_sim",
        "steps",
        "wall_s",
        "cpu_s",
        "seed",
        "rng_keys",
        "yielding_version",
        "yielding_source",
        "stop_reason",
        "tau_int",
        "T",
        "gdot",
        "potential",
        "k0",
        "a",
        "b",
        "H",
        "eps",
        "dt",
        "target_rel_err",
        "t_max",
        "scene",
    }
    assert required <= set(point.columns)
    row = point.iloc[0]
    assert row["stop_reason"] in ("rel_err", "abs_err", "t_max")
    if row["stop_reason"] == "rel_err":
        assert row["rel_err"] <= row["target_rel_err"]
    flow = pd.read_parquet(ci_run / "flowcurves" / "pt_cuspy.parquet")
    assert len(flow) == 3 * 5 and flow["T"].is_monotonic_increasing
    chain = pd.read_parquet(ci_run / "points" / "ham_cuspy" / "T=0" / "sigma=0.7.parquet").iloc[0]
    assert chain["initial_state"].endswith("ham_cuspy/T=0/sigma=0.8.npz")
    assert chain["observable"] == "gdot" and {"gdot", "gdot_err", "L", "amplitude"} <= set(chain.index)
    fit = pd.read_parquet(ci_run / "fits" / "pt_cuspy" / "T0.parquet").iloc[0]
    t0 = flow[flow["T"] == 0]
    assert fit["n_points"] == 5 and fit["sigma_c"] < (t0["sigma"] + 3 * t0["sigma_err"]).min()  # below every point


@pytest.mark.workflow
def test_cli_reproduces_a_workflow_point_bit_for_bit(ci_run, tmp_path):
    """The same arguments from the command line give the workflow's result exactly; another seed does not."""
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))
    point = ycfg.find_point(config, "pt_smooth", "0.01", "0.0464159")
    args = ycfg.point_arguments(config, point)
    ours = tmp_path / "p.parquet"
    assert main(["simulate", "pt", *args, "--out", str(ours)]) == 0
    theirs = pd.read_parquet(ci_run / "points" / f"{point.stem}.parquet").iloc[0]
    mine = pd.read_parquet(ours).iloc[0]
    for key in ("sigma", "sigma_err", "steps", "n_eff", "t_transient"):
        assert mine[key] == theirs[key], key
    other = tmp_path / "q.parquet"
    args = [a if not a.startswith("seed=") else "seed=99" for a in args]
    assert main(["simulate", "pt", *args, "--out", str(other)]) == 0
    assert pd.read_parquet(other).iloc[0]["sigma"] != theirs["sigma"]


@pytest.mark.workflow
@pytest.mark.parametrize(("scene", "T", "value"), [("ham_cuspy", "0.002", "0.6"), ("epm_inst", "0.01", "0.01")])
def test_cli_reproduces_an_fft_point_bit_for_bit_from_the_workflows_wisdom(ci_run, tmp_path, scene, T, value):
    """An FFT model's point records the digest of the wisdom its plans came from, and another
    process planning from that wisdom gives the workflow's result exactly (measured plans
    alone differ from process to process, and with them the roundings)."""
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))
    point = ycfg.find_point(config, scene, T, value)
    wisdom = ci_run / "fftw" / f"L={config['scenes'][scene]['params']['L']}.wisdom"
    theirs = pd.read_parquet(ci_run / "points" / f"{point.stem}.parquet").iloc[0]
    assert theirs["fftw_wisdom"] == hashlib.sha256(wisdom.read_bytes()).hexdigest()[:16]
    args = ycfg.point_arguments(config, point)
    previous = ycfg.previous_point(config, point)
    start = ["--state-in", str(ci_run / "states" / f"{previous.stem}.npz")] if previous else []
    ours = tmp_path / "p.parquet"
    model = config["scenes"][scene]["model"]
    cmd = [sys.executable, "-m", "yielding", "simulate", model, *args, *start, "--fftw-wisdom", str(wisdom)]
    subprocess.run([*cmd, "--out", str(ours)], check=True, capture_output=True)
    mine = pd.read_parquet(ours).iloc[0]
    for key in (theirs["observable"], f"{theirs['observable']}_err", "steps", "n_eff"):
        assert mine[key] == theirs[key], key


@pytest.mark.workflow
def test_ci_run_summarises_every_theory_scene_and_the_analysis_fits(ci_run):
    config = ycfg.validate(yaml.safe_load((ROOT / "config" / "ci.yaml").read_text()))
    theory_scenes = sorted(s for s, spec in config["scenes"].items() if "theory" in spec)
    summary = pd.read_parquet(ci_run / "summary.parquet")
    exponents = summary[summary["table"] == "exponents"]
    assert sorted(exponents["scene"]) == theory_scenes
    assert exponents["beta_T0_err"].gt(0).all() and exponents["theory_beta"].notna().all()  # no flat scene here
    collapse = exponents.set_index("scene").loc["pt_cuspy"]
    assert collapse["psi_err"] > 0 and collapse["theory_psi"] == 0.75
    fits = summary[summary["table"] == "constants"]
    assert set(zip(fits["scene"], fits["fit"], strict=True)) == {
        ("ham_smooth", "js_log"),
        ("ham_smooth", "js_regularised"),
        ("pt_smooth", "master_curve"),
        ("ham_smooth", "master_curve"),
    }
    text = (ci_run / "summary.md").read_text()
    assert all(f"| {scene}" in text for scene in theory_scenes) and "Johnson-Samwer, regularised" in text
    landscape = pd.read_parquet(ci_run / "fits" / "pt_cuspy" / "collapse_landscape.parquet")
    assert (landscape["part"] == "grid").sum() == 9 * 9 and (landscape["part"] == "bootstrap").sum() <= 20
    fig9 = pd.read_parquet(ci_run / "figures" / "fig09_log23.parquet")
    assert list(dict.fromkeys(fig9["scene"])) == ["pt_smooth", "ham_smooth"] and set(fig9["panel"]) == {"a", "b"}


@pytest.mark.workflow
def test_ci_disorder_sample_reruns_the_T0_chain_and_the_summary_gives_the_spread(ci_run):
    """config/ci.yaml's ham_cuspy has 2 disorder samples: the second is its T = 0 chain alone, at
    disorder seed 6 (the scene's seed 5, moved by 1; the scene's own points say -1, the seed),
    another disorder and so other strain rates where it flows; the summary's spread of two fits is
    |a - b| / sqrt(2), the standard deviation (ddof 1) of two values."""
    own = pd.read_parquet(ci_run / "flowcurves" / "ham_cuspy.parquet").query("T == 0").sort_values("sigma")
    sample = pd.read_parquet(ci_run / "flowcurves" / "ham_cuspy__disorder_2.parquet").sort_values("sigma")
    assert set(sample["T"]) == {0.0} and list(sample["sigma"]) == list(own["sigma"])
    assert set(sample["disorder_seed"]) == {6} and set(own["disorder_seed"]) == {-1}
    flowing = own["gdot"].to_numpy() > 0  # an arrested point is at gdot = 0 in any disorder
    assert flowing.sum() >= 4 and (sample["gdot"].to_numpy() != own["gdot"].to_numpy())[flowing].all()
    a, b = (pd.read_parquet(ci_run / "fits" / s / "T0.parquet").iloc[0] for s in ("ham_cuspy", "ham_cuspy__disorder_2"))
    summary = pd.read_parquet(ci_run / "summary.parquet")
    row = summary[(summary["table"] == "exponents") & (summary["scene"] == "ham_cuspy")].iloc[0]
    assert row["disorder_samples"] == 2
    assert row["sigma_c_spread"] == pytest.approx(abs(a["sigma_c"] - b["sigma_c"]) / 2**0.5)
    assert row["beta_sample_mean"] == pytest.approx((a["beta"] + b["beta"]) / 2)
    assert "## Disorder samples" in (ci_run / "summary.md").read_text()


@pytest.mark.workflow
def test_ci_instantaneous_epm_has_the_papers_sigma_c(ci_run):
    """The instantaneous EPM's T = 0 curve is flat: sigma_c, its low-rate plateau, and no beta.
    Its value is the paper's 0.8095 up to finite size: ``python benchmarks/epm_instantaneous.py
    --study size`` gives 0.8100 to 0.8105 for L = 32 to 256 and 0.8116 at L = 16 (errors 1e-4),
    so at L = 16 it lies within 0.002 of 0.81, plus 3 of its stated errors (a false failure
    rate of 0.3 %). The other release rule (the site to 0) gives 0.577."""
    fit = pd.read_parquet(ci_run / "fits" / "epm_inst" / "T0.parquet").iloc[0]
    assert fit["shape"] == "flat" and pd.isna(fit["beta"])
    assert abs(fit["sigma_c"] - 0.81) <= 0.002 + 3 * fit["sigma_c_err"]
    assert fit["sigma_c_err"] < 0.002  # the test has the power to tell 0.81 from 0.80


@pytest.mark.workflow
def test_report_gathers_every_figure_with_its_caption(snakemake_exe, ci_run):
    work = ci_run.parent
    proc = snakemake(
        snakemake_exe, "--configfile", str(ROOT / "config" / "ci.yaml"), "--report", "report.html", cwd=work
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    html = (work / "report.html").read_text()
    for fig in CI_FIGURES:
        assert f"{fig}.png" in html, fig
    assert "Kind <tt" in html and "summary.md" in html and "collapse_quality" in html
    # each figure's labels, read from the run when the report is made: what it measured
    fit = pd.read_parquet(ci_run / "fits" / "pt_cuspy" / "T0.parquet").iloc[0]
    assert f"pt_cuspy T = 0: sigma_c = {fit['sigma_c']:.4g}" in html and "collapse: S = " in html


@pytest.mark.workflow
def test_ci_accuracy_study_runs_its_variants_only(snakemake_exe, ci_run):
    """After the CI run, `snakemake accuracy` runs the variants (the scene's own points are
    there) and tabulates them: the lowest-rate variant's points are the scene's, so its cost is
    theirs and less than the scene's; the looser target's sigma_c error is the larger."""
    before = {p: p.stat().st_mtime_ns for p in (ci_run / "points" / "pt_cuspy").rglob("*.parquet")}
    proc = snakemake(
        snakemake_exe, "accuracy", "--configfile", str(ROOT / "config" / "ci.yaml"), "--cores", "2", cwd=ci_run.parent
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert before == {p: p.stat().st_mtime_ns for p in (ci_run / "points" / "pt_cuspy").rglob("*.parquet")}
    table = pd.read_parquet(ci_run / "study" / "accuracy.parquet").set_index("knob")
    assert list(table.index) == ["default", "rel_err", "gdot_min"]
    own = pd.read_parquet(ci_run / "flowcurves" / "pt_cuspy.parquet")
    assert table.loc["default", "seconds"] == pytest.approx(own["wall_s"].sum())
    assert table.loc["gdot_min", "seconds"] == pytest.approx(own.loc[own["gdot"] >= 0.015, "wall_s"].sum())
    assert table.loc["rel_err", "sigma_c_err"] > table.loc["default", "sigma_c_err"]
    assert (ci_run / "study" / "pt_cuspy.png").stat().st_size > 0
