# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Benchmark (not a test): the cost of godunov/sph alone, the viscosity alone (double and single
sum), both (hybrid/overlay; also order 1 with HLLC and the single sum),
standard SPH, the viscous styles and GSPH with one fixed h (fix sph/godunov hfixed),
and LAMMPS's own SPH package (pair sph/idealgas and the viscous
sph/taitwater/morris, atom_style sph) on the same periodic particle set, at about
1e4 and 4e4 particles, on 1 and 2 MPI ranks, all in one run. Like for like: every style's pairs
are counted in a half list (each pair once: the hub's vector [7] for ours, LAMMPS's half list
for the SPH package), each cell is the median of --repeat runs (in rounds that run every cell
once, so that the machine's drift shifts all cells alike), and LAMMPS's styles run both
with our neighbour radius (3 sqrt2 dx) and with the kernel of its own examples (h = 3 dx).
Columns: pairs per particle, us per particle per step, ns per pair (the first rank count).

usage: python benchmarks/bench_hydro.py [--sizes 100 200] [--steps 50] [--ranks 1 2]
                                        [--repeat 3] [--cases WORD ...] [--dimension 2|3]
(--dimension 3 --sizes 22 34: about 1e4 and 4e4 particles on a cubic lattice)
Compare ratios within one run; the machine's load changes absolute numbers.
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

from harness import FIXED_STEP_RUN, LOOP, SHEAR_LATTICE, shear_lattice

NEIGHS = re.compile(r"Ave neighs/atom = ([\d.]+)")
PAIRS = re.compile(r"^\s*\d+\s+([\d.eE+-]+)\s*$", re.M)    # thermo: step f_sph[7]

# ours report the pairs of their half list (the hub's vector [7])
OURS = SHEAR_LATTICE + FIXED_STEP_RUN

# LAMMPS's SPH package: Lucy kernel of support h (our neighbour radius, or 3 dx as in its
# examples); density by its continuity equation (fix sph integrates rho, e, v, x)
LAMMPS_SPH = SHEAR_LATTICE + """
set group all sph/rho 1.0
set group all sph/e {esph}    # energy per particle: m u
{pair}
fix int all sph
timestep {dt}
thermo {steps}
run {steps}
"""

CASES = {
    "godunov/sph order 2": "pair_style godunov/sph order 2\npair_coeff * * 1.6666667",
    "godunov/sph order 2 centring hancock": ("pair_style godunov/sph order 2 centring hancock\n"
                                             "pair_coeff * * 1.6666667"),
    "godunov/sph order 1": "pair_style godunov/sph order 1\npair_coeff * * 1.6666667",
    "sph/viscous/double-sum": "pair_style sph/viscous/double-sum\npair_coeff * * 0.01",
    "godunov/sph + viscosity": ("pair_style hybrid/overlay godunov/sph order 2 sph/viscous/double-sum\n"
                                "pair_coeff * * godunov/sph 1.6666667\n"
                                "pair_coeff * * sph/viscous/double-sum 0.01"),
    "godunov/sph order 1 hllc + single sum": (
        "pair_style hybrid/overlay godunov/sph order 1 solver hllc sph/viscous/single-sum\n"
        "pair_coeff * * godunov/sph 1.6666667\n"
        "pair_coeff * * sph/viscous/single-sum 0.01"),
    "sph/viscous/single-sum": "pair_style sph/viscous/single-sum\npair_coeff * * 0.01",
    "sph/standard": "pair_style sph/standard\npair_coeff * * 1.6666667",
}
# the same styles with fix sph/godunov hfixed dx: one h for all, as LAMMPS's SPH package has
FIXED_H_CASES = {
    "sph/viscous/single-sum hfixed": CASES["sph/viscous/single-sum"],
    "sph/viscous/double-sum hfixed": CASES["sph/viscous/double-sum"],
    "godunov/sph + viscosity hfixed": CASES["godunov/sph + viscosity"],
    # the cheaper settings of GSPH + viscosity
    "godunov/sph order 2 + single sum hfixed": (
        "pair_style hybrid/overlay godunov/sph order 2 sph/viscous/single-sum\n"
        "pair_coeff * * godunov/sph 1.6666667\n"
        "pair_coeff * * sph/viscous/single-sum 0.01"),
    "godunov/sph order 1 + single sum hfixed": (
        "pair_style hybrid/overlay godunov/sph order 1 sph/viscous/single-sum\n"
        "pair_coeff * * godunov/sph 1.6666667\n"
        "pair_coeff * * sph/viscous/single-sum 0.01"),
    "godunov/sph order 1 hllc + single sum hfixed": CASES["godunov/sph order 1 hllc + single sum"],
}
# LAMMPS's styles: (name, pair lines with {h}, the kernel's support as a multiple of dx or
# None for our neighbour radius)
LAMMPS_CASES = [
    ("LAMMPS sph/idealgas", "pair_style sph/idealgas\npair_coeff * * 1.0 {h}", None),
    ("LAMMPS sph/idealgas (h = 3 dx)", "pair_style sph/idealgas\npair_coeff * * 1.0 {h}", 3.0),
    ("LAMMPS sph/taitwater/morris", "pair_style sph/taitwater/morris\n"
                                    "pair_coeff * * 1.0 1.0 0.01 {h}", None),
    ("LAMMPS sph/taitwater/morris (h = 3 dx)", "pair_style sph/taitwater/morris\n"
                                               "pair_coeff * * 1.0 1.0 0.01 {h}", 3.0),
]


def case_inputs(n, steps, dims=2):
    """The input of every case on the n^dims lattice, in order: (name, text)."""
    dx = 1.0 / n
    fields = dict(shear_lattice(n, dims=dims), esph=0.9 * dx ** dims, dt=0.1 * dx, steps=steps)
    ours = [(name, pair, "") for name, pair in CASES.items()] + \
        [(name, pair, f"hfixed {dx}") for name, pair in FIXED_H_CASES.items()]
    texts = [(name, OURS.format(pair=pair, extra="thermo_style custom step f_sph[7]",
                                **{**fields, "hub": hub})) for name, pair, hub in ours]
    fields["atom_style"] = "sph"
    texts += [(name, LAMMPS_SPH.format(pair=pair.format(h=fields["rc"] if width is None else width * dx),
                                       **fields)) for name, pair, width in LAMMPS_CASES]
    return texts


def run(script_text, ranks):
    with tempfile.NamedTemporaryFile("w", suffix=".in", delete=False) as f:
        f.write(script_text)
        path = f.name
    lmp = os.path.join(os.path.dirname(sys.executable), "lmp")
    cmd = [lmp, "-in", path, "-log", "none", "-nocite"]
    if ranks > 1:
        cmd = [os.path.join(os.path.dirname(sys.executable), "mpirun"), "-np", str(ranks)] + cmd
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    os.unlink(path)
    loop_time, _, steps, atoms = LOOP.findall(out)[-1]
    # pairs per particle, each once: the hub's [7] (ours) or LAMMPS's half list (its styles)
    ours = PAIRS.findall(out)
    pairs = float(ours[-1]) if ours else float(NEIGHS.findall(out)[-1])
    return float(loop_time) * 1e6 / (int(steps) * int(atoms)), int(atoms), pairs


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 200])
    parser.add_argument("--steps", type=int, default=50)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cases", nargs="+", help="only the styles whose names contain one of these")
    parser.add_argument("--dimension", type=int, choices=[2, 3], default=2,
                        help="3: a cubic lattice of n^3 particles in the periodic unit cube")
    args = parser.parse_args()
    width = max(len(name) for name, _ in case_inputs(1, 0))
    print(f"{'style':{width}} {'particles':>9} {'pairs':>6} " +
          " ".join(f"{f'us/p/step {r} rank':>17}" for r in args.ranks) + f" {'ns/pair':>8}")
    for n in args.sizes:
        texts = [(name, text) for name, text in case_inputs(n, args.steps, args.dimension)
                 if not args.cases or any(word in name for word in args.cases)]
        # the cells interleaved: each round runs every style once, so that the machine's drift
        # over the minutes of a size shifts every cell alike instead of the last ones
        runs = {(name, ranks): [] for name, _ in texts for ranks in args.ranks}
        for _ in range(args.repeat):
            for name, text in texts:
                for ranks in args.ranks:
                    runs[name, ranks].append(run(text, ranks))
        for name, _ in texts:
            cells = [(statistics.median(r[0] for r in runs[name, ranks]), runs[name, ranks][0][1],
                      runs[name, ranks][0][2]) for ranks in args.ranks]
            cost, atoms, pairs = cells[0]
            print(f"{name:{width}} {atoms:9d} {pairs:6.1f} " +
                  " ".join(f"{c[0]:17.3f}" for c in cells) + f" {1e3 * cost / pairs:8.1f}",
                  flush=True)


if __name__ == "__main__":
    main()
