"""Do the fits' stated errors cover the scatter between independent reproductions?

    python benchmarks/fit_coverage.py --scene pt --reproductions 12 [--jobs 2] [--out FILE.parquet]
    python benchmarks/fit_coverage.py --scene epm --reproductions 12 --jobs 2

Reproduces one cheap scene with the scene seeds 1, ..., R and fits each as the workflow does:
the T = 0 fit, then the free collapse with sigma_c held at the T = 0 fit's (each bootstrap
replica at a draw within its error; ``--exact-hold``: at the value itself). The scenes:

- ``pt``: cuspy, exact steps; T = 0, 3e-4, 1e-3, 3e-3; gdot 1e-3 to 0.1 (7 rates); rel_err 0.005;
  the T = 0 power law (sigma_c, beta);
- ``epm``: instantaneous events, alpha = 2, L = 32, dt = 0.1; T = 0, 0.003, 0.01, 0.03; gdot
  1e-4 to 1e-2 (5 rates); rel_err 0.003; the T = 0 curve is flat (sigma_c, its plateau; no beta).
- ``ham_smooth``, ``ham_cuspy``: the Hamiltonian model at L = 32, the default scene's
  temperatures, stresses and accuracy; each reproduction a disorder sample of its own (the disorder seed is the
  seed), each T a chain from the highest stress down; the collapse's sigma_c free, as the
  workflow fits it: does the fit's error, statistical and the window's, cover the spread over
  disorder samples when its points share one sample?

For each estimate it prints the scatter ratio std(estimates) / median(stated error) with its
95 % interval (chi2 law of R - 1 degrees of freedom; 1 for honest errors), and the leave-one-out
coverage: the fraction of reproductions within one combined error of the mean of the others
(68 % for honest errors). Each reproduction's row also holds the collapse's S_min and the error
scale its bootstrap used, ``sqrt(max(1, S_min))``, and its T = 0 points, whose own scatter
ratio it prints driving value by value.
"""

import argparse
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from typing import NamedTuple

import numpy as np
import pandas as pd

from yielding.analysis.collapse_curves import select
from yielding.analysis.collapse_fit import fit_collapse
from yielding.analysis.fits import fit_t0
from yielding.analysis.flowcurve import flow_curve
from yielding.calibration import scatter_ratio
from yielding.config import accuracy, model_defaults
from yielding.provenance import write_table
from yielding.simulate import simulate_point

DEPENDS = ("simulate", "analysis.flowcurve", "analysis.fits", "analysis.collapse_fit")  # and the scene's model


class Scene(NamedTuple):
    model: str
    params: dict
    temperatures: tuple
    rates: tuple  # the driving values: gdot, or sigma (run from the highest down, a chain per T)
    rel_err: float
    t0_shape: str  # the T = 0 fit's shape (yielding.analysis.fits.fit_t0)
    accuracy: dict = {}  # more of the accuracy than rel_err
    hold_sigma_c: bool = True  # the collapse holds sigma_c at the T = 0 fit's (else it is free)
    sigma_max: float = np.inf  # the fits' largest stress


HAM_ACCURACY = {"abs_err": 2e-5, "t_max": 1e4, "min_eff": 200}  # the default scenes'
SCENES = {
    "pt": Scene(
        "pt",
        {"potential": "cuspy", "integrator": "exact", "dt": 0.05, "dt_rate_exponent": 1 / 3},
        (0.0, 0.0003, 0.001, 0.003),
        tuple(np.logspace(-3, -1, 7)),
        0.005,
        "auto",
    ),
    "epm": Scene(
        "epm",
        {"L": 32, "alpha": 2.0, "events": "instantaneous", "dt": 0.1},
        (0.0, 0.003, 0.01, 0.03),
        tuple(np.logspace(-4, -2, 5)),
        0.003,
        "flat",
    ),
    "ham_smooth": Scene(
        "hamiltonian",
        {"potential": "smooth", "L": 32},
        (0.0, 0.001, 0.003, 0.01),
        tuple(np.round(np.arange(0.16, 0.035, -0.01), 2)),
        0.02,
        "auto",
        HAM_ACCURACY,
        False,
        0.15,
    ),
    "ham_cuspy": Scene(
        "hamiltonian",
        {"potential": "cuspy", "L": 32},
        (0.0, 0.0001, 0.0003, 0.001, 0.003),
        tuple(np.round(np.arange(0.68, 0.435, -0.02), 2)),
        0.02,
        "auto",
        HAM_ACCURACY,
        False,
        0.66,
    ),
}
ESTIMATES = {
    "sigma_c": ("T0", "sigma_c", "sigma_c_boot_err"),
    "beta": ("T0", "beta", "beta_boot_err"),
    "psi": ("collapse", "psi", "psi_err"),
    "inv_alpha": ("collapse", "inv_alpha", "inv_alpha_err"),
}


def _points(scene: Scene, seed: int) -> list[dict]:
    """The scene's points; a Hamiltonian chain hands each point's state on to the next."""
    params = model_defaults(scene.model) | scene.params
    acc = accuracy(**({"rel_err": scene.rel_err, "t_max": 1e9} | scene.accuracy))
    chain = scene.model == "hamiltonian"
    rows = []
    for T in scene.temperatures:
        state = None
        for drive in scene.rates:
            row, end = simulate_point(scene.model, params, T, drive, seed, acc, state)
            rows.append(row)
            state = end if chain else None
    return rows


def reproduce(scene: Scene, seed: int, exact_hold: bool = False) -> dict:
    """One reproduction of ``scene``: its T = 0 fit and its collapse fit, as one row; with
    ``exact_hold`` the collapse holds sigma_c at the T = 0 value without its error."""
    rows = _points(scene, seed)
    curves = flow_curve(pd.DataFrame(rows).assign(scene="s"))
    t0 = fit_t0(curves, sigma_max=scene.sigma_max, shape=scene.t0_shape)
    hold = {"sigma_c": t0["sigma_c"], "sigma_c_err": 0.0 if exact_hold else t0["sigma_c_boot_err"]}
    collapse, _ = fit_collapse(
        select(curves, sigma_max=scene.sigma_max),
        grid=15,
        n_boot=100,
        boot_grid=7,
        window_boot=30,
        **(hold if scene.hold_sigma_c else {}),
    )
    fits = {"T0": t0, "collapse": collapse}
    estimates = {
        f"{name}{suffix}": fits[fit][key]
        for name, (fit, *keys) in ESTIMATES.items()
        for suffix, key in zip(("", "_err"), keys, strict=True)
    }
    points = {
        f"T0_{name}_{j}": row[k]
        for j, row in enumerate(r for r in rows if r["T"] == 0)
        for name, k in (("value", row["observable"]), ("err", f"{row['observable']}_err"))
    }
    window = {f"{k}_window_sys": collapse[f"{k}_window_sys"] for k in ("psi", "inv_alpha")}
    return {
        "seed": seed,
        **estimates,
        **window,
        "S_min": collapse["S_min"],
        "error_scale": collapse["error_scale"],
        **points,
    }


def coverage(table: pd.DataFrame) -> pd.DataFrame:
    """Per estimate: scatter ratio with its 95 % interval, and leave-one-out coverage; for psi and
    1/alpha also with the window's systematic error added (``+ window``)."""
    out = []
    R = len(table)
    errors = {name: table[f"{name}_err"] for name in ESTIMATES}
    errors |= {
        f"{k} + window": np.hypot(table[f"{k}_err"], table[f"{k}_window_sys"])
        for k in ("psi", "inv_alpha")
        if f"{k}_window_sys" in table
    }
    for name, stated in errors.items():
        x, err = table[name.removesuffix(" + window")].to_numpy(float), stated.to_numpy(float)
        if not np.isfinite(x).all():
            continue  # not estimated by this scene (beta of a flat T = 0 curve)
        r = scatter_ratio(x, err)
        others = (x.sum() - x) / (R - 1)
        spread_others = np.array([np.median(np.delete(err, i)) for i in range(R)]) / np.sqrt(R - 1)
        within = np.abs(x - others) <= np.sqrt(err**2 + spread_others**2)
        out.append(
            {
                "estimate": name,
                "mean": x.mean(),
                "std": r["scatter"],
                "median_err": np.median(err),
                "ratio": r["ratio"],
                "ratio_lo": r["ratio_low"],
                "ratio_hi": r["ratio_high"],
                "coverage": within.mean(),
            }
        )
    return pd.DataFrame(out)


def point_scatter(table: pd.DataFrame, rates) -> pd.DataFrame:
    """The T = 0 points' own scatter ratio over the reproductions, driving value by value (where
    every reproduction has an error: not at stresses below sigma_c, where gdot is 0)."""
    return pd.DataFrame(
        [
            {"drive": g} | scatter_ratio(table[f"T0_value_{j}"], table[f"T0_err_{j}"])
            for j, g in enumerate(rates)
            if (table[f"T0_err_{j}"] > 0).all()
        ]
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scene", choices=sorted(SCENES), default="pt")
    parser.add_argument("--reproductions", type=int, default=8)
    parser.add_argument("--exact-hold", action="store_true", help="hold sigma_c without its error (as before)")
    parser.add_argument("--jobs", type=int, default=1, help="reproductions run at once")
    parser.add_argument("--out", default="")
    args = parser.parse_args()
    run = partial(reproduce, SCENES[args.scene], exact_hold=args.exact_hold)
    with ProcessPoolExecutor(args.jobs) as pool:
        table = pd.DataFrame(pool.map(run, range(1, args.reproductions + 1)))
    print(table.drop(columns=[c for c in table if c.startswith("T0_")]).to_markdown(index=False, floatfmt=".4g"))
    print(coverage(table).to_markdown(index=False, floatfmt=".3g"))
    columns = ["drive", "ratio", "ratio_low", "ratio_high", "chi2_dof", "mean", "scatter"]
    print(point_scatter(table, SCENES[args.scene].rates)[columns].to_markdown(index=False, floatfmt=".3g"))
    if args.out:
        write_table(table, args.out, depends=(SCENES[args.scene].model, *DEPENDS))


if __name__ == "__main__":
    main()
