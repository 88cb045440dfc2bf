# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Benchmark (not a test): two runs side by side in turns of a few steps. Two LAMMPS processes
are set up from their inputs, then take turns at --steps steps each, --chunks times (which one
goes first alternates); prints the median of the chunks' time ratios A/B with its quartiles.
On a machine whose speed swings between whole runs, turns of a second or two see the same
machine (docs/benchmarks.md). Times are the processes' CPU seconds of the steps alone.

A and B are each a case of bench_hydro.py on its periodic shear lattice (its CASES, its
FIXED_H_CASES with `fix sph/godunov hfixed dx`, or a LAMMPS_CASES name) or a LAMMPS input file (its run lines are dropped), optionally followed by @PLUGIN to load
that build of the plugin instead of the installed one (to compare two builds).

usage: python benchmarks/bench_alternate.py A B [--chunks 30] [--steps 20] [--size 200]
  e.g. "godunov/sph + viscosity hfixed" "LAMMPS sph/idealgas"
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile

import bench_hydro

WORKER = r'''
import sys, time
import sphgodunov
from lammps import lammps
L = lammps(cmdargs=["-log", "none", "-nocite", "-screen", "none"])
if sys.argv[2]:
    L.command("plugin clear")
    L.command("plugin load " + sys.argv[2])
L.commands_string("\n".join(l for l in open(sys.argv[1]).read().splitlines()
                            if not l.lstrip().startswith("run")))
L.command("run 0 post no")
print("ready", flush=True)
for line in sys.stdin:
    start = time.process_time()
    L.command(f"run {int(line)} pre no post no")
    print(time.process_time() - start, flush=True)
'''


def lattice_input(case, n, workdir):
    """bench_hydro's input of one case on the n x n lattice, written to workdir."""
    texts = dict(bench_hydro.case_inputs(n, 0))
    if case not in texts:
        sys.exit(f"bench_alternate: {case!r} is neither an input file nor a case of "
                 f"bench_hydro.py: {', '.join(texts)}")
    path = os.path.join(workdir, f"{len(os.listdir(workdir))}.in")
    with open(path, "w") as f:
        f.write(texts[case])
    return path


def start(spec, n, workdir):
    what, _, plugin = spec.partition("@")
    path = what if os.path.isfile(what) else lattice_input(what, n, workdir)
    worker = subprocess.Popen([sys.executable, "-c", WORKER, os.path.abspath(path),
                               os.path.abspath(plugin) if plugin else ""],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                              cwd=os.path.dirname(os.path.abspath(path)))
    if worker.stdout.readline().strip() != "ready":
        sys.exit(f"bench_alternate: {spec} did not set up")
    return worker


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--chunks", type=int, default=30)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--size", type=int, default=200, help="lattice particles per side")
    args = parser.parse_args()
    if args.chunks < 2:
        parser.error(f"--chunks must be at least 2 for the quartiles, not {args.chunks}")
    with tempfile.TemporaryDirectory() as workdir:
        workers = [start(args.a, args.size, workdir), start(args.b, args.size, workdir)]
        seconds = ([], [])
        for chunk in range(args.chunks):
            for w in ((0, 1) if chunk % 2 == 0 else (1, 0)):
                workers[w].stdin.write(f"{args.steps}\n")
                workers[w].stdin.flush()
                seconds[w].append(float(workers[w].stdout.readline()))
        for worker in workers:
            worker.stdin.close()
            worker.wait()
    ratios = [a / b for a, b in zip(*seconds)]
    low, _, high = statistics.quantiles(ratios, n=4)
    print(f"A = {args.a}\nB = {args.b}\nA/B median {statistics.median(ratios):.3f} "
          f"(quartiles {low:.3f} ... {high:.3f}), {args.chunks} chunks of {args.steps} steps; "
          f"A {sum(seconds[0]):.1f} s, B {sum(seconds[1]):.1f} s")


if __name__ == "__main__":
    main()
