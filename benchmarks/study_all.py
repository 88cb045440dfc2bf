# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Study (not a test): all the error-against-wall-time studies in one command, the start-up
Couette flow, the Poiseuille flow, the two layers, the sine shear, the Sod tube and the viscous ring, each printing
its Markdown tables (rows, ratios at equal time and equal error, orders of convergence) and
drawing its figure (error against wall time and against resolution; docs/studies.md), then
the headline of docs/accuracy-cost.md. Running them all takes hours on this machine; --from-rows redraws every
table and figure from benchmarks/results in about a minute.

usage: python benchmarks/study_all.py [--from-rows] [--out DIR] [--repeat 3]
"""

import argparse
import os
import subprocess
import sys

from harness import REPO

BENCHMARKS = os.path.join(REPO, "benchmarks")
STUDIES = ["study_couette", "study_poiseuille", "study_two_layers", "study_sine_shear", "study_sod", "study_ring"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from-rows", action="store_true",
                        help="read each study's rows from benchmarks/results instead of running")
    parser.add_argument("--out", default=os.path.join(REPO, "docs", "figures"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    for study in STUDIES:
        command = [sys.executable, os.path.join(BENCHMARKS, study + ".py"), "--out", args.out]
        if args.from_rows:
            command += ["--rows", os.path.join(BENCHMARKS, "results", study + ".jsonl")]
        else:
            command += ["--repeat", str(args.repeat)]
        print(f"## {study}\n", flush=True)
        subprocess.run(command, check=True)
        print(flush=True)
    print("## headline\n", flush=True)
    subprocess.run([sys.executable, os.path.join(BENCHMARKS, "headline.py")], check=True)


if __name__ == "__main__":
    main()
