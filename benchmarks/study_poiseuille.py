# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Study (not a test): error against wall time on the Poiseuille flow between plates (Morris,
Fox & Zhu 1997; nu = 0.1, steady peak speed 0.1, rms error of v_x against the series solution
at t = 0.2 t_nu, during the approach to the steady parabola), our settings against LAMMPS's
sph/taitwater/morris (examples/poiseuille/in.poiseuille.lammps-sph), each over resolution,
interleaved in one invocation on one rank, each time the median of --repeat runs (LAMMPS's
loop time: the set-up is not counted for anyone). Writes a Markdown table and the Pareto plot
(docs/figures/poiseuille_pareto.png).

usage: python benchmarks/study_poiseuille.py [--repeat 1] [--quick] [--out DIR]
"""

import argparse
import json
import os
import tempfile

from harness import REPO, loop_totals, run_example, timed
from pareto import report
from sphgodunov.poiseuille import l2_error, profiles

POISEUILLE = os.path.join(REPO, "examples", "poiseuille")
T_OUT, NU = 0.2, 0.1
RKL2 = {"rkl2": 32, "cvisc": 0.5}

# name, input file, extra -var pairs, resolutions (fluid particles across the gap)
SETTINGS = [
    # rigid walls whose particles mirror the fluid's velocity: what a user without the
    # solution runs
    ("single sum, noslip walls", "in.poiseuille", {"hydro": "no"}, [16, 23, 32, 45, 64]),
    ("single sum, spline, rkl2 32, dtmax 0.0005 t_nu, noslip walls", "in.poiseuille",
     {"hydro": "no", "kernel": "spline", **RKL2, "dtmax": 0.005}, [16, 23, 32, 45, 64, 90]),
    ("GSPH eos tait + single sum, rkl2 32, dtmax 0.002 t_nu, noslip walls", "in.poiseuille",
     {**RKL2, "dtmax": 0.02}, [16, 23, 32, 45, 64]),
    ("GSPH eos tait + single sum, spline, rkl2 32, dtmax 0.002 t_nu, noslip walls",
     "in.poiseuille", {"kernel": "spline", **RKL2, "dtmax": 0.02}, [16, 23, 32, 45, 64]),
    # the blocks moving with the solution continued into them: the operators' own accuracy
    ("single sum, exact walls", "in.poiseuille", {"hydro": "no", "walls": "exact"},
     [16, 23, 32, 45]),
    ("GSPH eos tait + single sum, rkl2 32, dtmax 0.002 t_nu, exact walls", "in.poiseuille",
     {**RKL2, "dtmax": 0.02, "walls": "exact"}, [16, 23, 32, 45]),
    ("LAMMPS sph/taitwater/morris", "in.poiseuille.lammps-sph", {}, [16, 23, 32, 45, 64, 90]),
]


def run(input_file, n, variables):
    """Loop seconds, atoms, steps and the fluid profile at T_OUT of one run."""
    settings = {"n": n, "nu": NU, "tend": T_OUT}
    with tempfile.TemporaryDirectory() as out:
        seconds, atoms, steps = loop_totals(run_example(POISEUILLE, input_file,
                                                        {**settings, **variables}, out))
        profile = profiles(out)[T_OUT]
    return seconds, atoms, steps, profile


def split_time(result):
    return result[0], result[1:]


def study(repeat, quick, only):
    rows = []
    # interleave the settings resolution by resolution, so that drift hits them alike
    for level in range(max(len(s[3]) for s in SETTINGS)):
        for name, input_file, variables, sizes in SETTINGS:
            if level >= len(sizes) or (quick and level > 2):
                continue
            if only and not any(word in name for word in only):
                continue
            n = sizes[level]
            seconds, (atoms, steps, profile) = timed(
                lambda: split_time(run(input_file, n, variables)), repeat)
            row = {"setting": name, "n": n, "atoms": atoms, "steps": steps,
                   "seconds": seconds, "error": l2_error(profile, T_OUT, NU)}
            rows.append(row)
            print(json.dumps(row), flush=True)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--quick", action="store_true", help="the three coarsest of each")
    parser.add_argument("--out", default=os.path.join(REPO, "docs", "figures"))
    parser.add_argument("--rows", help="a JSON-lines file of rows from an earlier run")
    parser.add_argument("--settings", nargs="+", help="run only the settings whose names "
                        "contain one of these words")
    args = parser.parse_args()
    if args.rows:
        with open(args.rows) as f:
            rows = [json.loads(line) for line in f if line.startswith("{")]
    else:
        rows = study(args.repeat, args.quick, args.settings)
    report(rows, [("setting", "setting", ""), ("n", "n", "d"), ("atoms", "atoms", "d"),
                  ("steps", "steps", "d"), ("loop s", "seconds", ".3g"),
                  ("rms error / vmax", "error", ".2e")],
           "LAMMPS sph/taitwater/morris", [s[0] for s in SETTINGS],
           os.path.join(args.out, "poiseuille_pareto.png"),
           "rms error of v_x against the series solution, in vmax",
           "Poiseuille flow, nu = 0.1, t = 0.2 t_nu (labels: n)")


if __name__ == "__main__":
    main()
