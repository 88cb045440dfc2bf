# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Benchmark (not a test): microseconds per particle per step of godunov/sph alone, the viscosity
alone, both (hybrid/overlay), standard SPH, and LAMMPS's own pair sph/idealgas (SPH package,
atom_style sph) on the same periodic particle set with the same neighbour radius, at about 1e4
and 4e4 particles, on 1 and 2 MPI ranks, all in one run.

usage: python benchmarks/bench_hydro.py [--sizes 100 200] [--steps 50] [--ranks 1 2]
Compare ratios within one run; the machine's load changes absolute numbers.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

LOOP = re.compile(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
NEIGHS = re.compile(r"Ave neighs/atom = ([\d.]+)")

COMMON = """
units lj
dimension 2
boundary p p p
comm_modify vel yes
lattice sq {density} origin 0.5 0.5 0.0
region box block 0 1 0 1 -0.5 0.5 units box
create_box 1 box
create_atoms 1 box
mass 1 {mass}
neighbor {skin} bin
variable vx atom 0.01*sin(2*PI*y)
velocity all set v_vx 0 0 units box
"""

OURS = """
atom_style atomic
""" + COMMON + """
fix sph all sph/godunov cutoff {rc} eta 1.0
set group all d_u 0.9
{pair}
fix int all sph/godunov/integrate adapt no
timestep {dt}
thermo 1000
run {steps}
"""

# LAMMPS's SPH package: Lucy kernel of support h = our neighbour radius, so both have the same
# neighbour lists; density by its continuity equation (fix sph integrates rho, e, v, x)
LAMMPS_SPH = """
atom_style sph
""" + COMMON + """
set group all sph/rho 1.0
set group all sph/e {esph}    # energy per particle: m u
pair_style sph/idealgas
pair_coeff * * 1.0 {rc}
fix int all sph
timestep {dt}
thermo 1000
run {steps}
"""

CASES = {
    "godunov/sph order 2": "pair_style godunov/sph order 2\npair_coeff * * 1.6666667",
    "godunov/sph order 1": "pair_style godunov/sph order 1\npair_coeff * * 1.6666667",
    "sph/viscous/double-sum": "pair_style sph/viscous/double-sum\npair_coeff * * 0.01",
    "godunov/sph + viscosity": ("pair_style hybrid/overlay godunov/sph order 2 sph/viscous/double-sum\n"
                                "pair_coeff * * godunov/sph 1.6666667\n"
                                "pair_coeff * * sph/viscous/double-sum 0.01"),
    "sph/standard": "pair_style sph/standard\npair_coeff * * 1.6666667",
    "LAMMPS sph/idealgas": None,
}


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
    neighs = NEIGHS.findall(out)
    return float(loop_time) * 1e6 / (int(steps) * int(atoms)), int(atoms), float(neighs[-1]) if neighs else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 200])
    parser.add_argument("--steps", type=int, default=50)
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    print(f"{'style':26} {'particles':>9} {'neighs':>7} " +
          " ".join(f"{f'us/p/step {r} rank':>17}" for r in args.ranks))
    for n in args.sizes:
        dx = 1.0 / n
        fields = dict(density=n * n, mass=dx * dx, esph=0.9 * dx * dx, skin=0.3 * dx, rc=3 * 2 ** 0.5 * dx * 1.02,
                      dt=0.1 * dx, steps=args.steps)
        for name, pair in CASES.items():
            text = (LAMMPS_SPH if pair is None else OURS).format(pair=pair, **fields)
            results = [run(text, r) for r in args.ranks]
            print(f"{name:26} {results[0][1]:9d} {results[0][2]:7.1f} " +
                  " ".join(f"{r[0]:17.3f}" for r in results), flush=True)


if __name__ == "__main__":
    main()
