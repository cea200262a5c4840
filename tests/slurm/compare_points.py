"""Whether two runs' points agree bit for bit: the same point files, each with the same measured
value and standard error (``sigma`` and ``sigma_err`` for PT, whatever its ``observable`` column
names for other models).

    python tests/slurm/compare_points.py LOCAL/results SLURM/results

Exits 0 and says how many points agree, or 1 listing each difference.
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd


def point_values(results: Path) -> dict[str, tuple[str, np.ndarray]]:
    """``points/SCENE/T=T/DRIVE=VALUE.parquet`` -> (its observable, [value, standard error] as float64)."""
    values = {}
    for path in sorted((results / "points").rglob("*.parquet")):
        row = pd.read_parquet(path).iloc[0]
        obs = row["observable"]
        values[path.relative_to(results).as_posix()] = (obs, np.array([row[obs], row[f"{obs}_err"]], dtype=np.float64))
    return values


def differences(a: Path, b: Path) -> list[str]:
    """Every way in which the points under ``a`` and ``b`` differ; empty if they agree bit for bit."""
    va, vb = point_values(a), point_values(b)
    problems = [f"{root}: no points" for root, values in ((a, va), (b, vb)) if not values]
    for name in sorted(va.keys() | vb.keys()):
        if name not in vb or name not in va:
            problems.append(f"{name}: only under {a if name in va else b}")
        elif va[name][0] != vb[name][0] or va[name][1].tobytes() != vb[name][1].tobytes():  # NaN == NaN, 0 != -0
            (obs, x), (other, y) = va[name], vb[name]
            problems.append(f"{name}: {obs}, {obs}_err = {x.tolist()} != {other}, {other}_err = {y.tolist()}")
    return problems


def main(argv: list[str]) -> int:
    a, b = (Path(p) for p in argv)
    problems = differences(a, b)
    for problem in problems:
        print(problem)
    if problems:
        print(f"{len(problems)} difference(s) between {a} and {b}")
        return 1
    print(f"{len(point_values(a))} points: value and standard error identical bit for bit in {a} and {b}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
