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
import os
import tempfile

from harness import REPO, loop_totals, run_example, study_rows
from pareto import report
from sphgodunov.poiseuille import l2_error, profiles

POISEUILLE = os.path.join(REPO, "examples", "poiseuille")
T_OUT, NU = 0.2, 0.1
RKL2 = {"rkl2": 32, "cvisc": 0.5}

# name: input file, extra -var pairs, resolutions (fluid particles across the gap)
SETTINGS = {
    # rigid walls whose particles mirror the fluid's velocity: what a user without the
    # solution runs
    "single sum, noslip walls": ("in.poiseuille", {"hydro": "no"}, [16, 23, 32, 45, 64]),
    "single sum, spline, rkl2 32, dtmax 0.0005 t_nu, noslip walls": ("in.poiseuille",
     {"hydro": "no", "kernel": "spline", **RKL2, "dtmax": 0.005}, [16, 23, 32, 45, 64, 90]),
    "GSPH eos tait + single sum, rkl2 32, dtmax 0.002 t_nu, noslip walls": ("in.poiseuille",
     {**RKL2, "dtmax": 0.02}, [16, 23, 32, 45, 64]),
    "GSPH eos tait + single sum, spline, rkl2 32, dtmax 0.002 t_nu, noslip walls":
     ("in.poiseuille", {"kernel": "spline", **RKL2, "dtmax": 0.02}, [16, 23, 32, 45, 64]),
    # the blocks moving with the solution continued into them: the operators' own accuracy
    "single sum, exact walls": ("in.poiseuille", {"hydro": "no", "walls": "exact"},
     [16, 23, 32, 45]),
    "GSPH eos tait + single sum, rkl2 32, dtmax 0.002 t_nu, exact walls": ("in.poiseuille",
     {**RKL2, "dtmax": 0.02, "walls": "exact"}, [16, 23, 32, 45]),
    "LAMMPS sph/taitwater/morris": ("in.poiseuille.lammps-sph", {}, [16, 23, 32, 45, 64, 90]),
}


def run(setting, n):
    """(loop seconds, row fields) of one run of a setting at n particles across the gap."""
    input_file, variables = SETTINGS[setting][0], SETTINGS[setting][1]
    settings = {"n": n, "nu": NU, "tend": T_OUT}
    with tempfile.TemporaryDirectory() as out:
        seconds, atoms, steps = loop_totals(run_example(POISEUILLE, input_file,
                                                        {**settings, **variables}, out))
        error = l2_error(profiles(out)[T_OUT], T_OUT, NU)
    return seconds, {"atoms": atoms, "steps": steps, "error": error}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--quick", action="store_true", help="the three coarsest of each")
    parser.add_argument("--out", default=os.path.join(REPO, "docs", "figures"))
    parser.add_argument("--rows", help="a JSON-lines file of rows from an earlier run")
    parser.add_argument("--settings", nargs="+", help="run only the settings whose names "
                        "contain one of these words")
    args = parser.parse_args()
    # interleaved resolution by resolution, so that drift hits the settings alike
    levels = max(len(sizes) for _, _, sizes in SETTINGS.values())
    cells = [(name, sizes[level]) for level in range(3 if args.quick else levels)
             for name, (_, _, sizes) in SETTINGS.items() if level < len(sizes)
             if not args.settings or any(word in name for word in args.settings)]
    rows = study_rows(args.rows, cells, run, args.repeat)
    report(rows, [("setting", "setting", ""), ("n", "n", "d"), ("atoms", "atoms", "d"),
                  ("steps", "steps", "d"), ("loop s", "seconds", ".3g"),
                  ("rms error / vmax", "error", ".2e")],
           "LAMMPS sph/taitwater/morris", list(SETTINGS),
           os.path.join(args.out, "poiseuille_pareto.png"),
           "rms error of v_x against the series solution, in vmax",
           "Poiseuille flow, nu = 0.1, t = 0.2 t_nu (labels: n)")


if __name__ == "__main__":
    main()
