"""Free fit of the thermal-rounding exponents: the (psi, 1/alpha, sigma_c) that minimise the
Houdayer-Hartmann measure of the collapse ``gdot = T^psi G((sigma - sigma_c) / T^(1/alpha))``,
with bootstrap uncertainties.

The collapse is measured in the variables in which the data are a function: the abscissa
``u`` comes from the imposed variable (exact), the ordinate ``v`` from the measured one
(with its error bar). Imposed gdot (``pt``): ``u = ln(gdot / T^psi)``,
``v = (sigma - sigma_c) / T^(1/alpha)``. Imposed sigma (``hamiltonian``):
``u = (sigma - sigma_c) / T^(1/alpha)``, ``v = ln(gdot / T^psi)``.
"""

import numpy as np
import pandas as pd
from scipy.optimize import minimize, minimize_scalar

from ..errors import Refused
from ..sources import njit
from .collapse_curves import Curves
from .least_squares import half_width

OVERLAP_FRACTION = 0.5  # at least this fraction of the points must lie inside another curve's range
PENALTY = 1e12
SIGMA_C_MARGIN = 0.25  # sigma_c is searched beyond the points' sigma range by this fraction of it on each side
WINDOW_FRACTION = 0.25  # a window variant leaves out this fraction of the imposed values (one at least) at one end


def window_variants(c: Curves) -> dict[str, Curves]:
    """The fit's points less one edge of their window: the highest or the lowest temperature, the
    top or the bottom ``WINDOW_FRACTION`` of the imposed values (one at least). A variant that
    leaves too little to fit (:meth:`Curves.kept`) is left out."""
    T, imposed = np.unique(c.T), np.unique(c.imposed)
    q = max(1, int(WINDOW_FRACTION * len(imposed)))
    masks = {
        "without the highest T": c.T < T[-1],
        "without the lowest T": c.T > T[0],
        "without the top imposed values": c.imposed < imposed[-q],
        "without the bottom imposed values": c.imposed > imposed[q - 1],
    }
    variants = {name: c.kept(keep) for name, keep in masks.items()}
    return {name: v for name, v in variants.items() if v is not None}


def scaling_variables(c: Curves, psi: float, inv_alpha: float, sigma_c: float):
    """x = (sigma - sigma_c) / T^(1/alpha), y = gdot / T^psi"""
    return (c.sigma - sigma_c) / c.T**inv_alpha, c.gdot / c.T**psi


@njit(cache=True)
def _quality(T, imposed, measured, err, sigma_measured, starts, psi, inv_alpha, sigma_c, n_min):
    """Houdayer-Hartmann ``S = (1/n) sum_i (v_i - V_i)^2 / (dv_i^2 + dV_i^2)`` and ``n``.

    (u, v, dv) as in the module docstring. The sum runs over the ``n`` points ``i`` that lie
    inside the range of at least one other curve (curve k is ``starts[k]:starts[k + 1]``, ``u``
    increasing along it). Each such curve gives a value at ``u_i``, the parabola through its
    bracketing pair and the next point nearer ``u_i`` (the line, on a two-point curve), with the
    variance of that weighted sum of its points; ``V_i`` is their inverse-variance mean and
    ``dV_i^2`` its variance. S is about 1 for a collapse within the error bars; ``PENALTY``
    where fewer than ``n_min`` points overlap. (The original measure's straight line through
    the bracketing points errs by O(h^2) on a grid of spacing h, which favours exponents at
    which the curves' grids align; the parabola errs by O(h^3).)
    """
    tx, ty = T**inv_alpha, T**psi
    if sigma_measured:
        u, v, dv = np.log(imposed / ty), (measured - sigma_c) / tx, err / tx
    else:
        u, v, dv = (imposed - sigma_c) / tx, np.log(measured / ty), err / measured
    total, n = 0.0, 0
    for i in range(len(u)):
        weight = mean = 0.0
        for k in range(len(starts) - 1):
            a, b = starts[k], starts[k + 1]
            if a <= i < b or u[i] < u[a] or u[i] >= u[b - 1]:
                continue
            lo, hi = a, b - 1
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if u[mid] <= u[i]:
                    lo = mid
                else:
                    hi = mid
            if b - a == 2:
                t = (u[i] - u[lo]) / (u[hi] - u[lo])
                value = (1 - t) * v[lo] + t * v[hi]
                var = (1 - t) ** 2 * dv[lo] ** 2 + t**2 * dv[hi] ** 2
            else:
                if lo == a or (hi < b - 1 and u[hi + 1] - u[i] < u[i] - u[lo - 1]):
                    m0, m1, m2 = lo, hi, hi + 1
                else:
                    m0, m1, m2 = lo - 1, lo, hi
                l0 = (u[i] - u[m1]) * (u[i] - u[m2]) / ((u[m0] - u[m1]) * (u[m0] - u[m2]))
                l1 = (u[i] - u[m0]) * (u[i] - u[m2]) / ((u[m1] - u[m0]) * (u[m1] - u[m2]))
                l2 = (u[i] - u[m0]) * (u[i] - u[m1]) / ((u[m2] - u[m0]) * (u[m2] - u[m1]))
                value = l0 * v[m0] + l1 * v[m1] + l2 * v[m2]
                var = (l0 * dv[m0]) ** 2 + (l1 * dv[m1]) ** 2 + (l2 * dv[m2]) ** 2
            weight += 1.0 / var
            mean += value / var
        if weight > 0.0:
            total += (v[i] - mean / weight) ** 2 / (dv[i] ** 2 + 1.0 / weight)
            n += 1
    if n < n_min or n == 0:
        return PENALTY, n
    return total / n, n


def measure(c: Curves, psi: float, inv_alpha: float, sigma_c: float, n_min: int = 0) -> tuple[float, int]:
    """The collapse measure S of :func:`_quality` at these exponents, and the points it counts."""
    return _quality(
        c.T,
        c.imposed,
        c.measured,
        c.err,
        c.measured_name == "sigma",
        c.starts,
        float(psi),
        float(inv_alpha),
        float(sigma_c),
        int(n_min),
    )


def overlap_minimum(c: Curves) -> int:
    """The points S must count for a parameter point to count: half of them, 3 at least."""
    return max(3, int(np.ceil(OVERLAP_FRACTION * len(c.T))))


def _objective(c: Curves, n_min: int):
    """S as a function of (psi, 1/alpha, sigma_c)."""

    def S(p):
        return measure(c, *p, n_min)[0]

    return S


def _best_sigma_c(S, psi, inv_alpha, bounds, scan: int = 21):
    """min over sigma_c of S(psi, inv_alpha, sigma_c): a scan, then Brent's method around its best."""
    grid = np.linspace(*bounds, scan)
    values = [S((psi, inv_alpha, sc)) for sc in grid]
    k = int(np.argmin(values))
    if values[k] >= PENALTY:
        return grid[k], PENALTY
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, scan - 1)]
    res = minimize_scalar(lambda sc: S((psi, inv_alpha, sc)), bounds=(lo, hi), method="bounded")
    return (res.x, res.fun) if res.fun < values[k] else (grid[k], values[k])


def _landscape(S, bounds, grid: int) -> pd.DataFrame:
    """``min_sigma_c S`` on a ``grid x grid`` mesh of (psi, 1/alpha)."""
    nodes = []
    for psi in np.linspace(*bounds[0], grid):
        for inv_alpha in np.linspace(*bounds[1], grid):
            nodes.append((psi, inv_alpha, *_best_sigma_c(S, psi, inv_alpha, bounds[2])))
    return pd.DataFrame(nodes, columns=["psi", "inv_alpha", "sigma_c", "S"])


def _global_min(S, bounds, grid: int):
    """The landscape, and Nelder-Mead from its best node: (landscape, best (psi, 1/alpha, sigma_c), S there)."""
    land = _landscape(S, bounds, grid)
    start = land.loc[land["S"].idxmin(), ["psi", "inv_alpha", "sigma_c"]].to_numpy(float)
    steps = 0.05 * np.array([hi - lo for lo, hi in bounds])
    simplex = np.clip(np.vstack([start, start + np.diag(steps)]), *np.transpose(bounds))
    res = minimize(
        S,
        start,
        method="Nelder-Mead",
        bounds=bounds,
        options={"initial_simplex": simplex, "xatol": 1e-5, "fatol": 1e-6, "maxfev": 3000},
    )
    return land, res.x, float(res.fun)


def fit_collapse(
    c: Curves,
    psi_range=(0.25, 2.5),
    inv_alpha_range=(0.2, 1.0),
    grid: int = 25,
    n_boot: int = 200,
    boot_grid: int = 9,
    seed: int = 0,
    theory: tuple[float, float] | None = None,
    sigma_c: float | None = None,
    sigma_c_err: float = 0.0,
    window_boot: int = 50,
) -> tuple[dict, pd.DataFrame]:
    """Minimise S over psi in ``psi_range``, 1/alpha in ``inv_alpha_range`` and sigma_c in the
    selected points' sigma range widened by ``SIGMA_C_MARGIN`` of it on each side (sigma_c may
    lie above every thermal point), or held at ``sigma_c`` if given (each bootstrap replica
    then holds it at a draw from N(sigma_c, sigma_c_err^2), so that its error reaches psi and
    1/alpha): the landscape
    ``min_sigma_c S`` on a ``grid x grid`` mesh, then Nelder-Mead from its best node. A parameter
    point counts only where at least half the points lie inside another curve's range; where
    none does, the fit is refused.

    Uncertainties: half the central 68 % range of ``n_boot`` replicas, each the same global search
    (on a ``boot_grid`` mesh) over the points redrawn within their error bars times
    ``sqrt(max(1, S_min))``. With ``window_boot > 0`` the same fit (``window_boot`` replicas) of
    each :func:`window_variants` gives the exponents' systematic error from the window
    (:func:`window_systematic`). Returns the result (a dict) and a long table of the landscape
    (``part = grid``), the replicas (``part = bootstrap``) and the variants' fits (``part = window``).
    """
    n_min = overlap_minimum(c)
    lo, hi = float(c.sigma.min()), float(c.sigma.max())
    margin = SIGMA_C_MARGIN * (hi - lo)
    window = (lo - margin, hi + margin) if sigma_c is None else (sigma_c, sigma_c)
    bounds = [tuple(psi_range), tuple(inv_alpha_range), window]
    land, best, S_min = _global_min(_objective(c, n_min), bounds, grid)
    if S_min >= PENALTY:
        raise Refused(
            f"collapse fit: the scaled ranges of the curves do not overlap (fewer than {n_min} of "
            f"{len(c.T)} points inside another curve's range) anywhere in psi in {list(psi_range)}, "
            f"1/alpha in {list(inv_alpha_range)}, sigma_c in {list(bounds[2])}"
        )
    scale = float(np.sqrt(max(1.0, S_min)))
    boot = _bootstrap(c, bounds, n_min, scale, n_boot, boot_grid, seed, sigma_c_err if sigma_c is not None else 0.0)
    result = _record(c, best, S_min, scale, bounds, boot, sigma_c is not None)
    if theory is not None:
        sigma_c, value = _best_sigma_c(_objective(c, n_min), *theory, bounds[2])
        result.update(
            theory_psi=theory[0],
            theory_inv_alpha=theory[1],
            theory_sigma_c=sigma_c,
            theory_S=value if value < PENALTY else float("nan"),
        )
    parts = [land.assign(part="grid"), boot.assign(part="bootstrap")]
    if window_boot > 0:
        search = {
            "psi_range": psi_range,
            "inv_alpha_range": inv_alpha_range,
            "grid": grid,
            "n_boot": window_boot,
            "boot_grid": boot_grid,
            "seed": seed,
            "sigma_c": sigma_c,
            "sigma_c_err": sigma_c_err,
            "window_boot": 0,
        }
        variants = _window_fits(c, search)
        result.update(window_systematic(result, variants))
        parts.append(variants.assign(part="window"))
    return result, pd.concat(parts, ignore_index=True)


def held_at(fit_T0: pd.Series) -> dict:
    """The keywords of :func:`fit_collapse` that hold sigma_c at a T = 0 fit's (its bootstrap
    replicas at draws within that fit's bootstrap error)."""
    return {"sigma_c": float(fit_T0["sigma_c"]), "sigma_c_err": float(fit_T0["sigma_c_boot_err"])}


def _window_fits(c: Curves, search: dict) -> pd.DataFrame:
    """The fit of each of :func:`window_variants` (a row each; one that the fit refuses left out)."""
    rows = []
    for name, variant in window_variants(c).items():
        try:
            fit, _ = fit_collapse(variant, **search)
        except Refused:
            continue
        rows.append(
            {
                "variant": name,
                **{
                    k: fit[k]
                    for k in (
                        "psi",
                        "psi_err",
                        "inv_alpha",
                        "inv_alpha_err",
                        "sigma_c",
                        "S_min",
                        "n_points",
                        "at_bound",
                    )
                },
            }
        )
    return pd.DataFrame(
        rows,
        columns=["variant", "psi", "psi_err", "inv_alpha", "inv_alpha_err", "sigma_c", "S_min", "n_points", "at_bound"],
    )


def window_systematic(fit: dict, variants: pd.DataFrame) -> dict:
    """The exponents' systematic error from the fit's window: for p = psi, 1/alpha,
    ``sys^2 = mean_v max(0, (p_v - p)^2 - max(0, err_v^2 - err^2))`` over the variants not at the
    edge of the box: how far leaving out an edge moves the fit beyond what the smaller data set
    explains (the variance of the difference of two nested estimates is ``err_v^2 - err^2``,
    Hausman 1978), and the correlation of the two shifts ``mean(d psi d(1/alpha)) / rms rms``.
    NaN without a variant."""
    v = variants[~variants["at_bound"].astype(bool)]
    out = {"n_window_variants": len(v)}
    shifts = {key: v[key].to_numpy(float) - fit[key] for key in ("psi", "inv_alpha")}
    for key, d in shifts.items():
        excess = d**2 - np.maximum(0.0, v[f"{key}_err"].to_numpy(float) ** 2 - fit[f"{key}_err"] ** 2)
        out[f"{key}_window_sys"] = float(np.sqrt(np.maximum(0.0, excess).mean())) if len(v) else float("nan")
    rms = np.sqrt(np.mean(shifts["psi"] ** 2) * np.mean(shifts["inv_alpha"] ** 2)) if len(v) else 0.0
    out["psi_inv_alpha_window_corr"] = float(np.mean(shifts["psi"] * shifts["inv_alpha"]) / rms) if rms > 0 else 0.0
    return out


def _bootstrap(
    c: Curves, bounds, n_min: int, scale: float, n_boot: int, grid: int, seed: int, sigma_c_err: float = 0.0
) -> pd.DataFrame:
    """The global search's best (psi, 1/alpha, sigma_c, S, beta) on ``n_boot`` replicas of the
    curves redrawn within their error bars times ``scale`` (replicas without overlap dropped);
    with ``sigma_c_err > 0`` (sigma_c held), each replica holds sigma_c at its own draw."""
    rng = np.random.default_rng(seed)
    reps = []
    for _ in range(n_boot):
        box = bounds
        if sigma_c_err > 0:
            held = bounds[2][0] + sigma_c_err * rng.standard_normal()
            box = [bounds[0], bounds[1], (held, held)]
        _, p, value = _global_min(_objective(c.resampled(rng, scale), n_min), box, grid)
        reps.append((*p, value))
    boot = pd.DataFrame(reps, columns=["psi", "inv_alpha", "sigma_c", "S"])
    return boot[boot["S"] < PENALTY].assign(beta=lambda b: b["psi"] / b["inv_alpha"])


def _record(c: Curves, best, S_min: float, scale: float, bounds, boot: pd.DataFrame, fixed: bool) -> dict:
    """The collapse fit's record: the best point, its bootstrap errors, and the data it saw."""
    names = ["psi", "inv_alpha", "sigma_c", "beta"]
    err = dict(zip(names, half_width(boot[names].to_numpy()), strict=True))
    x, y = scaling_variables(c, *best)
    return {
        "fit": "collapse",
        "psi": best[0],
        "psi_err": err["psi"],
        "inv_alpha": best[1],
        "inv_alpha_err": err["inv_alpha"],
        "sigma_c": best[2],
        "sigma_c_err": err["sigma_c"],
        "beta": best[0] / best[1],
        "beta_err": err["beta"],
        "psi_inv_alpha_corr": float(np.corrcoef(boot["psi"], boot["inv_alpha"])[0, 1]),
        "S_min": S_min,
        "error_scale": scale,
        "at_bound": bool(any(np.isclose(best[k], bounds[k][j]) for k in range(2) for j in range(2))),
        "sigma_c_fixed": fixed,
        "n_points": len(c.T),
        "n_overlap": measure(c, *best)[1],
        "n_temperatures": len(c.starts) - 1,
        "T_min": float(c.T.min()),
        "T_max": float(c.T.max()),
        "x_min": float(x.min()),
        "x_max": float(x.max()),
        "y_min": float(y.min()),
        "y_max": float(y.max()),
        "n_boot": len(boot),
        "measured": c.measured_name,
    }
