# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Benchmark (not a test): two whole commands side by side. A and B run in turn, --pairs times
each, the one that goes first alternating, so that a machine whose speed drifts slows both
alike; prints each command's median, least and largest wall seconds (and CPU seconds of the
process and its children) and the median of the pairs' ratios A/B with its range.

usage: python benchmarks/paired_runs.py "COMMAND A" "COMMAND B" [--pairs 5] [--cwd DIR]
  e.g. python benchmarks/paired_runs.py "lmp -in in.ring -var lists cutoff" \\
           "lmp -in in.ring" --cwd examples/ring
"""

import argparse
import resource
import statistics
import subprocess
import time


def timed(command, cwd):
    """(wall seconds, CPU seconds) of one run of the shell command; stops on a failure"""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    result = subprocess.run(command, shell=True, cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        raise SystemExit(f"{command} failed ({result.returncode}): {result.stderr[-2000:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def summary(name, runs):
    walls = [w for w, _ in runs]
    return (f"{name}: wall median {statistics.median(walls):.3f} s ({min(walls):.3f} ... "
            f"{max(walls):.3f}), CPU median {statistics.median(c for _, c in runs):.3f} s")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--cwd", default=None, help="folder the commands run in")
    args = parser.parse_args(argv)
    runs = {"A": [], "B": []}
    for k in range(args.pairs):
        for name in ("A", "B") if k % 2 == 0 else ("B", "A"):
            runs[name].append(timed(args.a if name == "A" else args.b, args.cwd))
    ratios = [a[0] / b[0] for a, b in zip(runs["A"], runs["B"])]
    print(f"A = {args.a}\nB = {args.b}")
    print(summary("A", runs["A"]))
    print(summary("B", runs["B"]))
    print(f"A/B wall: median {statistics.median(ratios):.3f} ({min(ratios):.3f} ... "
          f"{max(ratios):.3f}), {args.pairs} pairs")
    return ratios


if __name__ == "__main__":
    main()
