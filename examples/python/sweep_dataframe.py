"""A sweep of wave heights and PID gains into a pandas DataFrame, the cases run in parallel
processes (as `towsim sweep`, without the folder of files).

    python3 examples/python/sweep_dataframe.py [--jobs 2] [--csv cases.csv]
"""

import argparse
import itertools
from pathlib import Path

import towsim

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "paper_head_waves.yaml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--csv", help="also write the table here")
    args = ap.parse_args()
    cases = [{"waves.height": h, "controller.kd": kd}
             for h, kd in itertools.product([0.25, 0.5, 1.0], [-8.5, -5.0])]
    table = towsim.sweep(SCENE, cases, jobs=args.jobs)
    cols = ["waves.height", "controller.kd", "complete", "iae_ms", "max_dev_pct",
            "stage_1.vehicle_z_m.amplitude", "stage_1.tension_towpoint_N.max"]
    print(table[cols].to_string(index=False))
    if args.csv:
        table.to_csv(args.csv, index=False)


if __name__ == "__main__":  # the worker processes import this file: keep the run under here
    main()
