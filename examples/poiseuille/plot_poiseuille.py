# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw the Poiseuille flow of in.poiseuille (or in.poiseuille.lammps-sph): v_x against y of
the fluid particles at each output time (points) with the series solution (lines), as Fig. 4
of Morris, Fox & Zhu (1997).

usage: python plot_poiseuille.py [--out out] [--png poiseuille.png]
It reads the run that the folder's run.txt records (its snapshots, nu and vmax).
"""

import argparse

from sphgodunov.analytic import poiseuille_velocity
from sphgodunov.plots import velocity_profiles
from sphgodunov.poiseuille import l2_error, profiles
from sphgodunov.runs import read_run


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--png", default="poiseuille.png")
    args = parser.parse_args()

    data = profiles(args.out)
    run = read_run(args.out)[0]
    nu, vmax = float(run["nu"]), float(run["vmax"])
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run stopped early")
    scheme = "LAMMPS's sph/taitwater/morris" if run["input"].endswith("lammps-sph") else \
        f"{run['viscous']} viscosity" + (" and GSPH, eos tait" if run["hydro"] == "yes" else "")
    velocity_profiles(
        data, lambda y, t: poiseuille_velocity(y, t / nu, nu, vmax=vmax),
        rf"Poiseuille flow, {scheme}, n = {run['n']}, $\nu$ = {nu:g}", 1.1 * vmax, args.png,
        lambda profile, t: f"t = {t:5.3f} t_nu: rms |v_x - series| = "
                           f"{l2_error(profile, t, nu, vmax):.3e} vmax")

if __name__ == "__main__":
    main()
