"""Where each file of a run lives under its results folder: one function per kind of file.

The workflow's rules, the report, the cost estimate and the disorder samples take their paths
from here and nowhere else. Every argument may be a value or a Snakemake wildcard (``"{scene}"``),
so the same function names a rule's output pattern and the file one job writes:

    points/SCENE/T=T/DRIVE=VALUE.parquet     one steady-state point (states/ the same, .npz)
    flowcurves/SCENE.parquet                 a scene's points gathered
    fits/SCENE/NAME.parquet                  a scene's fit (T0, collapse, master_curve, ...)
    fits/SCENE/FIG.parquet                   a figure's own fit of its scene (a flow_collapse's S)
    figures/NAME.{pdf,png,parquet}           a figure and its numbers
    trajectories/FIG/gdot=VALUE.parquet      the trajectory figure's runs
    checkpoints/SCENE/T=T/DRIVE=VALUE.npz    a running point's checkpoint
    fftw/L=L[_threads=N].wisdom              FFTW plans of one lattice size (and thread count)
    logs/RULE/..., benchmarks/RULE/...       each job's log and Snakemake benchmark
    summary.{md,parquet}, study/NAME.EXT     the summary, the accuracy study
    finite_size/NAME.EXT                     the finite-size study
"""

FIGURE_FORMATS = ("pdf", "png", "parquet")


def point_stem(scene, T, drive, value) -> str:
    """``SCENE/T=T/DRIVE=VALUE``, a point's place in points/, states/, logs/ and benchmarks/."""
    return f"{scene}/T={T}/{drive}={value}"


def point(results, scene, T, drive, value) -> str:
    return f"{results}/points/{point_stem(scene, T, drive, value)}.parquet"


def state(results, scene, T, drive, value) -> str:
    return f"{results}/states/{point_stem(scene, T, drive, value)}.npz"


def checkpoint(results, scene, T, drive, value) -> str:
    return f"{results}/checkpoints/{point_stem(scene, T, drive, value)}.npz"


def flowcurve(results, scene) -> str:
    return f"{results}/flowcurves/{scene}.parquet"


def fit(results, scene, name) -> str:
    return f"{results}/fits/{scene}/{name}.parquet"


def figure_fit(results, scene, fig) -> str:
    """The fit that takes a figure's own settings (a flow_collapse figure's S and effective beta)."""
    return fit(results, scene, fig)


def figure(results, name, ext="pdf") -> str:
    return f"{results}/figures/{name}.{ext}"


def figure_files(results, name) -> list[str]:
    """A figure's PDF, PNG and the Parquet of its numbers."""
    return [figure(results, name, ext) for ext in FIGURE_FORMATS]


def trajectory(results, fig, value) -> str:
    return f"{results}/trajectories/{fig}/gdot={value}.parquet"


def wisdom(results, L, threads=1) -> str:
    """FFTW wisdom of size L; a thread count other than 1 is part of the name (plans differ)."""
    suffix = "" if str(threads) == "1" else f"_threads={threads}"
    return f"{results}/fftw/L={L}{suffix}.wisdom"


def log(results, rule, name) -> str:
    return f"{results}/logs/{rule}/{name}.log"


def benchmark(results, rule, name) -> str:
    return f"{results}/benchmarks/{rule}/{name}.tsv"


def summary(results, ext) -> str:
    return f"{results}/summary.{ext}"


def study(results, name) -> str:
    return f"{results}/study/{name}"


def finite_size(results, name) -> str:
    return f"{results}/finite_size/{name}"


def patterns(results) -> dict[str, str]:
    """Every kind of file, as the path its function gives with wildcards for its arguments."""
    stem = ("{scene}", "{T}", "{drive}", "{value}")
    return {
        "point": point(results, *stem),
        "state": state(results, *stem),
        "checkpoint": checkpoint(results, *stem),
        "flowcurve": flowcurve(results, "{scene}"),
        "fit": fit(results, "{scene}", "{name}"),
        "figure": figure(results, "{name}", "{ext}"),
        "trajectory": trajectory(results, "{fig}", "{value}"),
        "wisdom": wisdom(results, "{L}"),
        "wisdom_threads": wisdom(results, "{L}", "{threads}"),
        "log": log(results, "{rule}", "{name}"),
        "benchmark": benchmark(results, "{rule}", "{name}"),
        "summary": summary(results, "{ext}"),
        "study": study(results, "{name}"),
        "finite_size": finite_size(results, "{name}"),
    }
