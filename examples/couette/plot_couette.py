# Copyright (2026) the SPH-GODUNOV developers. GPL-2.0-or-later: see LICENSE.
"""Draw Fig. 1 of Cha & Wood: v_x against y of the fluid particles at each output time of
in.couette (points) with eq. (26) (lines).

usage: python plot_couette.py [--out out] [--png couette.png]
It reads the run that the folder's run.txt records (its snapshots, nu and v0): the run of
in.couette or of in.couette.lammps-sph that last wrote there.
"""

import argparse

import numpy as np

from sphgodunov.analytic import couette_velocity
from sphgodunov.couette import l2_error, profiles, run_parameters
from sphgodunov.plots import plt, save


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
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    y_line = np.linspace(0.0, 1.0, 400)
    for t, profile in data.items():
        ax.plot(profile["vx"], profile["y"], "k.", ms=1.5)
        ax.plot(couette_velocity(y_line, t / nu, nu, v0=v0), y_line, "r-", lw=1)
        err = l2_error(profile, t, nu, v0=v0)
        print(f"t = {t:5.3f} t_nu: rms |v_x - eq. (26)| = {err:.3e} v0")
    ax.set_xlabel(r"$v_x$")
    ax.set_ylabel(r"$y$")
    scheme = "LAMMPS's sph/taitwater/morris" if run["input"].endswith("lammps-sph") else \
        f"{run.get('viscous', '')} viscosity" + (" and GSPH" if run.get("hydro") == "yes" else "")
    ax.set_title(rf"Couette flow, {scheme}, n = {run['n']}, $\nu$ = {nu:g}" + "\n"
                 r"particles (points) and eq. (26) (lines) at $t/t_\nu$ = "
                 + ", ".join(f"{t:g}" for t in data), fontsize=9)
    ax.set_xlim(0.0, 1.05 * v0)
    ax.set_ylim(0.0, 1.0)
    save(fig, args.png, dpi=150)


if __name__ == "__main__":
    main()
