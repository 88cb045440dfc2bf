# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Fig. 1 of Cha & Wood: v_x against y of the fluid particles at each output time of
in.couette (points) with eq. (26) (lines).

usage: python plot_couette.py [--out out] [--png couette.png]
It reads the run that the folder's run.txt records (its snapshots, nu and v0): the run of
in.couette or of in.couette.lammps-sph that last wrote there.
"""

import argparse

from sphgodunov.analytic import couette_velocity
from sphgodunov.couette import l2_error, profiles, run_parameters
from sphgodunov.plots import velocity_profiles


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="folder of the profile dumps")
    parser.add_argument("--png", default="couette.png")
    args = parser.parse_args()

    data = profiles(args.out)
    run = run_parameters(args.out)
    nu, v0 = float(run["nu"]), float(run["v0"])
    if not data:
        raise SystemExit(f"{args.out}/run.txt names no snapshot: the run stopped early")
    scheme = "LAMMPS's sph/taitwater/morris" if run["input"].endswith("lammps-sph") else \
        f"{run.get('viscous', '')} viscosity" + (" and GSPH" if run.get("hydro") == "yes" else "")
    velocity_profiles(
        data, lambda y, t: couette_velocity(y, t / nu, nu, v0=v0),
        rf"Couette flow, {scheme}, n = {run['n']}, $\nu$ = {nu:g}", 1.05 * v0, args.png,
        lambda profile, t: f"t = {t:5.3f} t_nu: rms |v_x - eq. (26)| = "
                           f"{l2_error(profile, t, nu, v0=v0):.3e} v0")

if __name__ == "__main__":
    main()
