"""The tables the measurements page shows (:mod:`yielding.measurements`), what does not change
with a run: each one's name (``NAME.parquet``), title, what it measures and how, the command that
makes it, and its picture."""

from collections.abc import Callable
from dataclasses import dataclass

import pandas as pd

from .analysis.finite_size import SHOWN
from .figures.measured import (
    draw_calibrate_errors,
    draw_collapse_windows,
    draw_epm_size,
    draw_estimate_check,
    draw_finite_size,
    draw_pt_convergence,
    draw_pt_scaling_window,
)


@dataclass(frozen=True)
class Table:
    """A table's fixed part of the page: its file name (``NAME.parquet``), title, explanation,
    the command that makes it, and what to draw from the tables (``None``: no picture)."""

    name: str
    title: str
    text: str
    command: str
    draw: Callable | None = None
    summarise: Callable | None = None  # the rows shown, when the table itself is too long for the page


def summarise_estimate_check(df: pd.DataFrame) -> pd.DataFrame:
    """Per scene: points, fraction within a factor 1.5, predicted over actual total."""
    out = df.groupby("scene").agg(
        points=("ratio", "size"), within=("within", "mean"), predicted_s=("seconds", "sum"), actual_s=("wall_s", "sum")
    )
    return out.assign(total_ratio=out["predicted_s"] / out["actual_s"]).reset_index()


TABLES = (
    Table(
        "bench_pt",
        "Speed of the PT step",
        "Nanoseconds per step of the compiled stepper (`kernel`), of drawing the same random numbers and nothing "
        "else (`rng_only`), and of a plain Python loop of the same model, at gdot = 1e-3, for each potential and "
        "each combination of the two noises; the ratios come from one run, so compare rows of one table only. A "
        "point at T = 0 or with a = 0 runs a compiled variant without that effect (`kernel_over_deterministic` = "
        "1 is that variant). The driver's jumps are drawn in bulk by NumPy ufuncs, the thermal normals inside the "
        "loop from the same `numpy.random.Generator`; a stable draw costs more than an eta_H one, but lets dt grow "
        "tenfold at equal bias.",
        "python benchmarks/bench_pt.py",
    ),
    Table(
        "bench_hamiltonian",
        "Speed of the Hamiltonian step",
        "Microseconds per step at each L, one thread: our step (FFT pair, kernel multiply, fused pass; normals "
        "drawn in bulk at T > 0), its floor (the bare pyFFTW forward + inverse pair, plus at T > 0 the step's N "
        "normals drawn as the step draws them), and a plain NumPy step (NumPy FFTs, vectorised update, masked "
        "bookkeeping). Goals: at most 1.5 times the floor, at least 5 times faster than NumPy. What is left above "
        "the floor is the pass, the kernel multiply and a few microseconds of Python per step, which weigh most "
        "at small L.",
        "python benchmarks/bench_hamiltonian.py",
    ),
    Table(
        "bench_epm_fixed_step",
        "Speed of the EPM: the fixed step against its floor",
        "The fixed-step cost per step while sites are active (finite events at gdot = 1, every step an FFT pair) "
        "against its floor: the bare pyFFTW pair, plus at T > 0 the naive step's random numbers (a uniform and an "
        "exponential per site), which the exact sampler avoids. Goal: at most 1.5 times the floor. The host's "
        "timings move by about 10 % from run to run and up to twice while it is busy: read the load average.",
        "python benchmarks/bench_epm.py",
    ),
    Table(
        "bench_epm_speedup",
        "Speed of the EPM: event-driven against fixed steps",
        "The event-driven integrator's speed-up at equal accuracy (instantaneous events, the scenes' dt): both "
        "integrators run the same chain (bit for bit at T = 0), so a fixed-step run to the same target takes the "
        "event-driven run's steps at the fixed-step cost per step, measured from the same state. The speed-up is "
        "`steps_per_event * fixed_step_us / event_us`, bounded by the fixed steps between activations, which are "
        "the model's. Goal: 100 at gdot = 1e-5.",
        "python benchmarks/bench_epm.py",
    ),
    Table(
        "bench_epm_parts",
        "Speed of the EPM: the T = 0 step against its parts",
        "The T = 0 fixed step against its parts, timed inside the steps (the model's own functions in its loop's "
        "order): the activation pass, the renewal of the events that end, the update (the pair, adding the field, "
        "the sum), beside the bare pair, the draws a step must make, and a floor pass doing all the rest a step "
        "must do to its arrays (a bound on any implementation).",
        "python benchmarks/bench_epm.py --parts",
    ),
    Table(
        "bench_epm_crossover",
        "Speed of the EPM: real-space updates against the FFT pair",
        "An avalanche step's update by one source in real space against by the FFT pair, at L = 64 to 512, and the "
        "number of sources at which they break even, beside the rule the model uses (`3 floor(log2 L) - 12`).",
        "python benchmarks/bench_epm.py --crossover",
    ),
    Table(
        "calibrate_errors",
        "Error bars against the scatter of replicas",
        "For an easy and a hard point of each model, independent replicas (`yielding calibrate-errors`): the ratio "
        "std(means) / median(stated errors) is 1 for honest error bars; its 95 % interval comes from the chi2 law "
        "of the replicas' variance. The Hamiltonian points run at fixed disorder (the noise seed varied) and over "
        "disorder samples; only the first measures the error bar of one sample.",
        "python benchmarks/calibrate_errors.py",
        draw_calibrate_errors,
    ),
    Table(
        "chain_scatter",
        "Error bars against a flow curve's own scatter",
        "The pulls of a flow curve's order-k divided differences are N(0, 1) for honest independent errors once k "
        "is high enough that the curve's shape no longer shows; `ratio_k` is their root mean square, with the "
        "central 95 % interval of the error bars' scale from the law of the same ratio for honest errors.",
        "python benchmarks/chain_scatter.py results/flowcurves/*.parquet",
    ),
    Table(
        "collapse_windows",
        "The free collapse fit towards T -> 0",
        "The free collapse fit, sigma_c held at the scene's T = 0 plateau, in nested windows T <= T_max from the "
        "highest temperature down (two curves at least): psi and 1/alpha with their bootstrap errors and "
        "correlation, their distance d2 to the theory's point (`consistent`: inside the 95 % region), S_min and S "
        "at the theory's exponents. The scenes keep the widest window, the one the paper's collapses show: "
        "choosing a window by its verdict would be a choice made by the answer.",
        "snakemake --cores 2 --configfile config/epm_lowT.yaml; "
        "python benchmarks/collapse_windows.py results/epm_lowT/flowcurves/epm_*.parquet",
        draw_collapse_windows,
    ),
    Table(
        "epm_convergence",
        "EPM finite events: the time step",
        "Finite events integrate an ODE, so sigma(dt) should converge as dt -> 0: the flow-curve point at L = 32, "
        "T = 0.003, gdot = 0.01 at dt = 0.1 to 0.0125, each to the same relative error.",
        "python benchmarks/epm_convergence.py",
    ),
    Table(
        "epm_instantaneous_size",
        "Instantaneous EPM: sigma_c against L",
        "The T = 0 points at gdot = 1e-5 to 1e-3 for each L, and sigma_c as the pipeline's T = 0 fit takes it (the "
        "low-rate plateau, `fit_t0` with `shape: flat`), against the paper's 0.8095 at L = 2048. The CI test of "
        "the scene at L = 16 takes its allowance from this table.",
        "python benchmarks/epm_instantaneous.py --study size",
        draw_epm_size,
    ),
    Table(
        "epm_instantaneous_dt",
        "Instantaneous EPM: dt",
        "For instantaneous events dt is the time one avalanche generation takes, a physical parameter: the "
        "thermal branch at several dt, each point's shift from the smallest dt in units of their combined error. "
        "Where avalanches are fast against the loading a smaller dt changes nothing the figures show.",
        "python benchmarks/epm_instantaneous.py --study dt",
    ),
    Table(
        "epm_relaxation",
        "EPM: relaxation from the start",
        "The mean stress over independent replicas started at zero stress with fresh thresholds, in windows of "
        "strain, against the last window: the model's burn-in must cover the strain by which they agree.",
        "python benchmarks/epm_relaxation.py",
    ),
    Table(
        "estimate_check",
        "How well `yielding estimate` predicts a point's time",
        "Each point of a run predicted from the other points of its scene (held out: the interpolation in gdot "
        "and T is what is tested), or from another run's points (`--records`: run-to-run scatter included); per "
        "scene, the fraction of points within a factor 1.5 and the predicted over the actual total. Goal: 80 % "
        "within 1.5, the total within 20 %. Held out, the misses are where the cost has a feature between its "
        "neighbours and at the ends of a curve.",
        "python benchmarks/estimate_check.py config/config.yaml --actual results",
        draw_estimate_check,
        summarise_estimate_check,
    ),
    Table(
        "fit_coverage",
        "Fit errors against independent reproductions",
        "One cheap scene reproduced with seeds 1 to R and fitted as the workflow does (the T = 0 fit, then the "
        "free collapse with sigma_c held): per reproduction its estimates and stated errors, S_min and the error "
        "scale its bootstrap used; the scatter ratio over the reproductions is 1 for honest errors.",
        "python benchmarks/fit_coverage.py --scene pt --reproductions 12 --jobs 2",
    ),
    Table(
        "long_memory",
        "Long memory of one point",
        "One long sample stream of a point after its burn-in, cut into blocks of B samples: the block means' "
        "variance times B over the stream's is the integrated autocorrelation time that blocks of B resolve "
        "(Flyvbjerg & Petersen). A tau that keeps growing with B is long memory, which a run of length t cannot "
        "see beyond about t/10; `segment_ratio` sets the scatter of segments of a run's length beside their "
        "stated errors.",
        "python benchmarks/long_memory.py epm L=16 T=0.01 gdot=0.01 --time 480000 --segment 2400",
    ),
    Table(
        "pt_convergence",
        "PT: the time step, the jump law and eps",
        "sigma at a few (potential, T, gdot) points run to a fixed relative error at several dt for each noise law, "
        "and at several eps, with each row's shift from the reference (the smallest dt, or eps = 1e-12) in "
        "combined standard errors and its CPU time. With the paper's eta_H each step the smooth potential drifts "
        "about as dt^(1/3) (the jump law's correction); the stable law's jumps do not move sigma with dt.",
        "python benchmarks/pt_convergence.py --laws stable eta_h",
        draw_pt_convergence,
    ),
    Table(
        "pt_exact_cost",
        "PT: what the exact stepper buys",
        "Per strain rate and temperature, the cuspy potential's exact stepper (dt = 0.05 gdot^(-1/3)) runs to the "
        "target error; the Euler code (dt = 0.01) is timed over a stretch of the same point and its CPU seconds "
        "for the whole point are that cost times the simulated time.",
        "python benchmarks/pt_exact.py --study cost",
    ),
    Table(
        "pt_exact_dt",
        "PT: the exact stepper's step",
        "sigma at T = 0 as the exact stepper's fixed dt grows (the driver's noise jumps every dt, so dt is part of "
        "the model's discretisation), and with the default rule dt = 0.05 gdot^(-1/3), which keeps dt gdot^(1/3) "
        "fixed.",
        "python benchmarks/pt_exact.py --study dt --gdot 1e-3 1e-2 --dt 0.01 0.03 0.1 0.3 1 --rel-err 3e-3",
    ),
    Table(
        "pt_integrator_error",
        "PT: the Euler integrator's own error",
        "Runs at T = 0 sharing one path of the driver's stable jumps (a step m times longer takes m^(-H) times the "
        "sum of each m fine jumps, which has the stable law exactly): the shift of sigma from the finest step is "
        "the integrator's error on that path, with the noise's scatter mostly cancelled; errors from 20 batch "
        "means. It is small against what the jump law did, so no higher-order scheme.",
        "python benchmarks/pt_integrator_error.py --t 4e5",
    ),
    Table(
        "pt_scaling_window_points",
        "The PT pinning force: the T = 0 scaling window",
        "The T = 0 points at each noise amplitude a (b = 1) and spring k0, each also less the driver's drift b gdot "
        "(sigma = b gdot + <V'(x)>: what is left is the mean pinning force). The theory's regime is where the "
        "noise's share of sigma - sigma_c, growing as gdot^(2/3) for the cuspy potential, dominates the drift; "
        "the picture sets that slope beside the pinning force's excess over sigma_c.",
        "python benchmarks/pt_scaling_window.py --potential cuspy --exact --a 0.4 1 4 "
        "--gdot 3e-4 1e-3 3e-3 1e-2 3e-2 1e-1 --rel-err 0.003 --t-max 1e10 --noise-law stable eta_h",
        draw_pt_scaling_window,
    ),
    Table(
        "pt_scaling_window_fits",
        "The PT pinning force: fits of the scaling window",
        "The pipeline's T = 0 fit (range rule included) over each curve of the scaling window's points: sigma_c "
        "and beta with its bootstrap error, against the theory's beta.",
        "python benchmarks/pt_scaling_window.py (as above)",
    ),
    Table(
        "accuracy",
        "The accuracy study",
        "What each knob buys, at what cost, for the headline numbers: each value of a knob makes a variant scene "
        "run through the same rules as a scene (points, T = 0 fit, collapse fit); the measures are sigma_c's "
        "error against the variant with the smallest stated error, beta's distance from the theory's, and S at "
        "the theory's exponents, each against the core-seconds of the variant's points, with the Pareto front.",
        "snakemake --cores 2 accuracy",
    ),
    Table(
        "finite_size",
        "Finite size: the numbers at each L",
        "The three scenes whose collapse misses the paper's (the cuspy and the smooth Hamiltonian model, the "
        "finite-event EPM), each at four lattice sizes with every other setting as in the default: at each L "
        "the T = 0 sigma_c and beta, the free collapse "
        "fit's psi and 1/alpha with their errors, and the verdict's criteria. The picture sets each against 1/L, "
        "with its extrapolation (squares at 1/L = 0, open where the check without the smallest L fails) and the "
        "theory's value dashed.",
        "snakemake sizes --cores 2 --configfile config/sizes.yaml",
        draw_finite_size,
        lambda df: df[[c for c in SHOWN if c in df]],
    ),
    Table(
        "finite_size_extrapolation",
        "Finite size: towards L = infinity, and what the trend says",
        "Each number extrapolated as x(L) = x_inf + c L^-omega with omega = 1 (the leading 1/L correction), "
        "weighted by the stated errors. z_drop compares the limit with that of the fit without the smallest L, "
        "z_theory with the theory (the paper's sigma_c). The answer, if the trend holds: within (the largest L "
        "run already lies within the verdict's tolerance, 10 % of an exponent or 0.005 of sigma_c), approaches "
        "(the limit does, from L_within on), misses (the limit lies beyond the tolerance by more than two of its "
        "errors: finite size is not what holds it back), undecided (within two errors of the tolerance), "
        "not judged (the sigma_c of a family whose T = 0 curve is not flat, which the verdict does not judge "
        "either). "
        "form_ok is false where the correction form itself is in doubt over these sizes (the fit without the "
        "smallest L disagrees, or chi2's p-value is below 0.01).",
        "snakemake sizes --cores 2 --configfile config/sizes.yaml",
        summarise=lambda df: df[[c for c in ANSWERED if c in df]],
    ),
)
ANSWERED = [
    "family",
    "quantity",
    "sizes",
    "at_L_max",
    "x_inf",
    "x_inf_err",
    "theory",
    "z_theory",
    "z_drop",
    "form_ok",
    "answer",
    "L_within",
]
# The tables a results folder holds outside its benchmarks/ folders, by the name the page gives them
RESULT_TABLES = {
    "study/accuracy.parquet": "accuracy",
    "finite_size/sizes.parquet": "finite_size",
    "finite_size/extrapolation.parquet": "finite_size_extrapolation",
}


def title(name: str) -> str:
    """The page's title of the table ``name`` (the name itself for a table :data:`TABLES` lacks)."""
    return next((t.title for t in TABLES if t.name == name), name)
