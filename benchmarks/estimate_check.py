"""How well `yielding estimate` predicts the wall time of points that were run.

    python benchmarks/estimate_check.py config/config.yaml --actual results
    python benchmarks/estimate_check.py config/config.yaml --actual results --records OTHER/results

Without --records, each point of the run in --actual is predicted from the other points of its
scene in that run (held out: the interpolation in gdot and T is what is tested); with
--records, from another run's points (run-to-run scatter included). Prints, per scene and in
all, the fraction of points predicted within a factor 1.5 and the predicted total over the
actual one, for the points' own wall time and for the jobs (start-up included).
"""

import argparse

import numpy as np
import pandas as pd

from yielding import composed
from yielding.cost import job_overhead, load_records, predict
from yielding.provenance import write_table

DEPENDS = ("cost",)  # the sources its table depends on (yielding.provenance)
FACTOR = 1.5


def held_out(config: dict, records: pd.DataFrame) -> pd.DataFrame:
    """Each recorded point predicted from its scene's other records."""
    out = []
    for i, row in records.iterrows():
        scene = config["scenes"].get(row["scene"])
        if scene is None:
            continue
        one = {**config, "scenes": {row["scene"]: scene | {"temperatures": [row["T"]], _drive(scene): [row["drive"]]}}}
        out.append(predict(one, records.drop(index=i)).iloc[0])
    return pd.DataFrame(out)


def _drive(scene: dict) -> str:
    return "gdot" if "gdot" in scene else "sigma"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config")
    parser.add_argument("--actual", required=True, help="the results folder of the run whose points are predicted")
    parser.add_argument("--records", default="", help="another run's results folder to predict from")
    parser.add_argument("--out", default="results/benchmarks/estimate_check.parquet", help="the points' table")
    args = parser.parse_args()
    config = composed.read(args.config).config
    actual = load_records(args.actual)
    if args.records:
        pred = predict(config, load_records(args.records))
        overhead = job_overhead(args.records)
    else:
        pred = held_out(config, actual)
        overhead = job_overhead(args.actual)
    key = ["scene", "T", "value"]
    joined = pred.merge(actual.rename(columns={"drive": "value"})[[*key, "wall_s"]], on=key)
    joined["ratio"] = joined["seconds"] / joined["wall_s"]
    joined["within"] = (joined["ratio"] <= FACTOR) & (joined["ratio"] >= 1 / FACTOR)
    table = joined.groupby("scene").agg(
        points=("ratio", "size"), within=("within", "mean"), total_ratio=("seconds", "sum"), actual_s=("wall_s", "sum")
    )
    table["total_ratio"] /= table["actual_s"]
    print(table.to_markdown(floatfmt=".3g"))
    jobs_pred = (joined["seconds"] + overhead).sum()
    jobs_actual = job_overhead(args.actual) * len(joined) + joined["wall_s"].sum()
    print(
        f"\nall {len(joined)} points: {joined['within'].mean():.0%} within a factor {FACTOR}; "
        f"predicted/actual total {joined['seconds'].sum() / joined['wall_s'].sum():.3f} (points), "
        f"{jobs_pred / jobs_actual:.3f} (jobs, start-up {overhead:.2g} s a job); "
        f"median ratio {np.median(joined['ratio']):.3f}"
    )
    columns = [*key, "seconds", "wall_s", "ratio", "within"]
    write_table(joined[columns].assign(overhead_s=overhead), args.out, depends=DEPENDS)


if __name__ == "__main__":
    main()
