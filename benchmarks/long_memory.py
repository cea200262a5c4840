"""Can a run see its own correlations? One long sample stream of a point (after the model's
burn-in), cut into blocks of B samples: the variance of the block means times B over the
stream's variance is the integrated autocorrelation time that blocks of B resolve (Flyvbjerg &
Petersen 1989). A tau that keeps growing with B is long memory, which no estimate from a single
run of length t can see beyond about t/10. The last line cuts the stream into segments of the
length a point's run keeps and sets the scatter of their means beside the median error
:func:`yielding.steady.estimate` states for them (1 for honest errors).

    python benchmarks/long_memory.py epm L=16 T=0.01 gdot=0.01 --time 480000 --segment 2400
"""

import argparse

import numpy as np
import pandas as pd

from yielding.assignments import parse_point
from yielding.config import model_defaults
from yielding.models import MODELS
from yielding.provenance import write_table
from yielding.steady import estimate

DEPENDS = ("steady",)  # the sources its table depends on (yielding.provenance), with the point's model


def stream(model: str, assignments: list[str], time: float) -> tuple[np.ndarray, float]:
    """The samples of ``time`` units after the burn-in of one run of the point, and the sample time."""
    _, params, rest, _ = parse_point(model, assignments)
    mod = MODELS[model]
    system = mod.make_system(model_defaults(model) | params, rest["T"], rest[mod.DRIVE], rest["seed"])
    sample_time = system.sample_steps * system.dt
    system.advance(int(np.ceil(system.burn_in / sample_time)))
    n, chunk = int(time / sample_time), 1 << 18
    return np.concatenate([system.advance(min(chunk, n - k)) for k in range(0, n, chunk)]), sample_time


def block_taus(y: np.ndarray, min_blocks: int = 16) -> pd.DataFrame:
    """tau resolved by blocks of B samples, B doubling while at least ``min_blocks`` blocks remain."""
    var, rows, B = y.var(), [], 1
    while len(y) // B >= min_blocks:
        means = y[: len(y) // B * B].reshape(-1, B).mean(axis=1)
        tau = means.var(ddof=1) * B / var
        rows.append({"block": B, "blocks": len(means), "tau": tau, "tau_err": tau * np.sqrt(2 / (len(means) - 1))})
        B *= 2
    return pd.DataFrame(rows)


def segment_ratio(y: np.ndarray, length: int) -> tuple[int, float]:
    """(segments, scatter of the segments' means over their median stated error)."""
    segments = y[: len(y) // length * length].reshape(-1, length)
    errors = [estimate(s).stderr for s in segments]
    return len(segments), float(segments.mean(axis=1).std(ddof=1) / np.median(errors))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("model", choices=sorted(MODELS))
    ap.add_argument("assignments", nargs="*", help="key=value of the point, as for yielding simulate")
    ap.add_argument("--time", type=float, required=True, help="model time recorded after the burn-in")
    ap.add_argument("--segment", type=float, required=True, help="model time of a segment (what a run keeps)")
    ap.add_argument("--out", default="results/benchmarks/long_memory.parquet")
    args = ap.parse_args()
    y, sample_time = stream(args.model, args.assignments, args.time)
    table = block_taus(y).assign(block_time=lambda d: d["block"] * sample_time)
    print(table.to_markdown(index=False, floatfmt=".3g"))
    n, ratio = segment_ratio(y, int(round(args.segment / sample_time)))
    print(f"\n{n} segments of {args.segment:g}: scatter of their means / median stated error = {ratio:.2f}")
    table = table.assign(point=" ".join([args.model, *args.assignments]), segments=n, segment_ratio=ratio)
    write_table(table, args.out, depends=(args.model, *DEPENDS))


if __name__ == "__main__":
    main()
